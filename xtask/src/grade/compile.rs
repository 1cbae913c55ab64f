//! Compilar las pruebas oficiales contra el código del taller.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::Duration;

use super::run::{bwrap_args, run_with_limit};
use crate::practicas;

/// Tiempo máximo de una compilación (la primera incluye las dependencias).
const BUILD_TIME_LIMIT: Duration = Duration::from_secs(1800);

/// Un ejecutable de pruebas compilado.
#[derive(Debug, Clone)]
pub struct Artifact {
    pub crate_name: String,
    /// El nombre de la prueba de integración (`tabla_2_1_1`, `golden`…).
    pub target: String,
    pub path: PathBuf,
}

/// El resultado de una compilación con `--keep-going`.
#[derive(Debug, Default)]
pub struct Build {
    pub artifacts: Vec<Artifact>,
    /// El primer error de cada crate de [`practicas()`] que no compiló, con su
    /// lugar.
    pub errors: Vec<(String, String)>,
    /// Si cargo falló sin un error del compilador: lo último que dijo.
    pub failure: Option<String>,
}

impl Build {
    pub fn error(&self, crate_name: &str) -> Option<&str> {
        self.errors
            .iter()
            .find(|(c, _)| c == crate_name)
            .map(|(_, e)| e.as_str())
    }

    pub fn executable(&self, crate_name: &str, target: &str) -> Option<&Path> {
        self.artifacts
            .iter()
            .find(|a| a.crate_name == crate_name && a.target == target)
            .map(|a| a.path.as_path())
    }
}

/// Cargo y rustc de la cadena de herramientas con que corre xtask, y el
/// registro de cargo (las dependencias ya descargadas).
struct Toolchain {
    cargo: PathBuf,
    bin: PathBuf,
    home: PathBuf,
}

impl Toolchain {
    fn find() -> Result<Toolchain, String> {
        let cargo = std::env::var_os("CARGO")
            .map(PathBuf::from)
            .ok_or("falta la variable CARGO: ejecuta el calificador con `cargo xtask`")?;
        let cargo = cargo
            .canonicalize()
            .map_err(|e| format!("{}: {e}", cargo.display()))?;
        let bin = cargo.parent().ok_or("CARGO sin carpeta")?.to_path_buf();
        let home = std::env::var_os("CARGO_HOME")
            .map(PathBuf::from)
            .or_else(|| std::env::var_os("HOME").map(|h| PathBuf::from(h).join(".cargo")))
            .ok_or("no se encontró CARGO_HOME")?;
        Ok(Toolchain { cargo, bin, home })
    }
}

/// Compila, en una sola llamada a cargo (así aprovecha todos los núcleos),
/// las pruebas de integración `(crate, prueba)` del taller; sigue aunque un
/// crate no compile. Con `isolated`, cargo corre dentro de bubblewrap: ve
/// el taller, la cadena de herramientas y el registro (de sólo lectura) y
/// escribe sólo en `target_dir`; sin red, sin el repositorio del docente, sin
/// la carpeta personal y sin sus variables de entorno (un `include_str!` o un
/// `option_env!` no encuentran nada que filtrar).
pub fn build(
    workshop: &Path,
    target_dir: &Path,
    tests: &[(&str, &str)],
    isolated: bool,
) -> Result<Build, String> {
    let tools = Toolchain::find()?;
    let mut cmd = if isolated {
        std::fs::create_dir_all(target_dir).map_err(|e| e.to_string())?;
        let mut args = bwrap_args(&[], &[], true)?;
        let home = tools.home.display().to_string();
        let registry = tools.home.join("registry").display().to_string();
        let toolchain = tools
            .bin
            .parent()
            .unwrap_or(&tools.bin)
            .display()
            .to_string();
        let (w, t) = (
            workshop.display().to_string(),
            target_dir.display().to_string(),
        );
        // Cargo.lock: el taller no tiene el libro, y cargo lo anota ahí.
        let lock = workshop.join("Cargo.lock").display().to_string();
        for a in [
            "--tmpfs",
            &home,
            "--ro-bind",
            &registry,
            &registry,
            "--ro-bind",
            &toolchain,
            &toolchain,
            "--ro-bind",
            &w,
            &w,
            "--bind",
            &lock,
            &lock,
            "--bind",
            &t,
            &t,
            "--chdir",
            &w,
            "--",
        ] {
            args.push(a.to_string());
        }
        let mut cmd = Command::new("bwrap");
        cmd.args(args).arg(&tools.cargo);
        cmd
    } else {
        Command::new(&tools.cargo)
    };
    let path = format!("{}:/usr/bin:/bin", tools.bin.display());
    cmd.env_clear()
        .env("PATH", path)
        .env(
            "HOME",
            if isolated {
                "/tmp".into()
            } else {
                std::env::var("HOME").unwrap_or_default()
            },
        )
        .env("CARGO_HOME", &tools.home)
        .env("RUSTC", tools.bin.join("rustc"))
        .env("RUSTDOC", tools.bin.join("rustdoc"))
        .env("LANG", "C.UTF-8");
    cmd.current_dir(workshop).args([
        "build",
        "--offline",
        "--keep-going",
        "--message-format=json",
    ]);
    let mut crates: Vec<&str> = tests.iter().map(|(c, _)| *c).collect();
    crates.sort_unstable();
    crates.dedup();
    for c in crates {
        cmd.args(["-p", c]);
    }
    for (_, t) in tests {
        cmd.args(["--test", t]);
    }
    cmd.env("CARGO_TARGET_DIR", target_dir)
        .env("CARGO_INCREMENTAL", "0")
        // Sin información de depuración ni optimizar los crates del cuaderno
        // (las dependencias siguen con opt-level 3): cada estudiante recompila
        // en la mitad de tiempo y las pruebas tardan un par de segundos más.
        // Las pruebas no dependen de la optimización (Rust no reordena el punto
        // flotante): `verificar` exige que la solución apruebe así todas.
        .env("CARGO_PROFILE_DEV_DEBUG", "0")
        .env("CARGO_PROFILE_DEV_OPT_LEVEL", "0")
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped());
    let out = run_with_limit(cmd, BUILD_TIME_LIMIT)?;
    let Some(status) = out.status else {
        return Err(format!(
            "la compilación se pasó de {} s",
            BUILD_TIME_LIMIT.as_secs()
        ));
    };
    let mut build = Build::default();
    for line in out.stdout.lines() {
        let Some(package) = json_string(line, "\"package_id\":\"") else {
            continue;
        };
        let Some((crate_name, _)) = practicas().iter().find(|(c, _)| {
            package.contains(&format!("/{c}#")) || package.contains(&format!("#{c}@"))
        }) else {
            continue;
        };
        if line.starts_with("{\"reason\":\"compiler-artifact\"") {
            let (Some(exe), Some(target)) = (
                json_string(line, "\"executable\":\""),
                json_string(line, "\"name\":\""),
            ) else {
                continue;
            };
            build.artifacts.push(Artifact {
                crate_name: crate_name.to_string(),
                target,
                path: PathBuf::from(exe),
            });
        } else if line.starts_with("{\"reason\":\"compiler-message\"")
            && build.error(crate_name).is_none()
        {
            // El texto del mensaje (el primero no nulo es el del error mismo).
            let rendered = json_string(line, "\"rendered\":\"").unwrap_or_default();
            if rendered.starts_with("error") {
                build
                    .errors
                    .push((crate_name.to_string(), summarize(&rendered)));
            }
        }
    }
    if !status.success() && build.errors.is_empty() {
        let tail: Vec<&str> = out.stderr.lines().rev().take(15).collect();
        build.failure = Some(tail.into_iter().rev().collect::<Vec<_>>().join("\n"));
    }
    Ok(build)
}

/// La primera línea de un error del compilador y su lugar:
/// `error[E0061]: … (practica2-color/src/color.rs:33:9)`.
fn summarize(rendered: &str) -> String {
    let mut lines = rendered.lines();
    let first = lines.next().unwrap_or_default().trim();
    let place = lines
        .find(|l| l.trim_start().starts_with("-->"))
        .map(|l| format!(" ({})", l.trim_start().trim_start_matches("--> ")))
        .unwrap_or_default();
    format!("{first}{place}")
}

/// El texto de un campo de cadena de una línea JSON de cargo (el primero
/// con esa clave).
pub fn json_string(line: &str, key: &str) -> Option<String> {
    let start = line.find(key)? + key.len();
    let mut out = String::new();
    let mut chars = line[start..].chars();
    while let Some(c) = chars.next() {
        match c {
            '"' => return Some(out),
            '\\' => match chars.next()? {
                'n' => out.push('\n'),
                't' => out.push('\t'),
                'r' => out.push('\r'),
                'u' => {
                    let hex: String = chars.by_ref().take(4).collect();
                    let c = u32::from_str_radix(&hex, 16)
                        .ok()
                        .and_then(char::from_u32)
                        .unwrap_or(char::REPLACEMENT_CHARACTER);
                    out.push(c);
                }
                other => out.push(other),
            },
            c => out.push(c),
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn json_strings_are_unescaped() {
        let line = r#"{"a":"x\"y\\z\n\u00e9","executable":null}"#;
        assert_eq!(json_string(line, "\"a\":\"").unwrap(), "x\"y\\z\né");
        assert_eq!(json_string(line, "\"executable\":\""), None);
    }

    #[test]
    fn compiler_errors_keep_the_first_line_and_the_place() {
        let rendered = "error[E0061]: this function takes 3 arguments but 2 arguments were supplied\n  --> practica2-color/src/color.rs:33:9\n   |\n33 |         Color::new(v, v)\n";
        assert_eq!(
            summarize(rendered),
            "error[E0061]: this function takes 3 arguments but 2 arguments were supplied (practica2-color/src/color.rs:33:9)"
        );
    }
}
