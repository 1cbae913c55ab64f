//! Los programas del cuaderno en un taller sin terminar.
//!
//! En el esqueleto (`cargo xtask esqueleto`), cada función por escribir es
//! un `todo!("Práctica N (crate): escribe `f` (región «r»; …)")`. Un
//! programa como `proyecto1` usa las funciones de varias prácticas; si una
//! sigue vacía, en vez de un pánico a media lectura de la escena el programa
//! dice qué prácticas necesita y cuáles faltan:
//!
//! - [`open_practicas`] lo averigua antes de empezar, leyendo los `src/` de
//!   las prácticas del taller (el programa sabe dónde está al compilarse);
//! - [`run_guarded`] atrapa, por si acaso, el pánico de un `todo!()` que se
//!   escape (un taller movido de lugar, una función a medio escribir) y lo
//!   convierte en el mismo mensaje.

use std::fmt::Write as _;
use std::panic::{self, AssertUnwindSafe};
use std::path::Path;
use std::process::ExitCode;
use std::sync::{Arc, Mutex};

/// Las prácticas de las que depende el Proyecto I, en orden: (crate, nombre).
pub const PROYECTO_I: &[(&str, &str)] = &[
    ("practica1-vector", "Práctica I"),
    ("practica2-color", "Práctica II"),
    ("practica3-primitivas", "Práctica III"),
    ("practica4-escena", "Práctica IV"),
    ("practica5-trazado", "Práctica V"),
];

/// Lo que falta de una práctica: su nombre, su crate y las funciones vacías
/// (la primera con su archivo, para empezar por ahí).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Open {
    /// «Práctica IV».
    pub label: String,
    /// «practica4-escena».
    pub crate_name: String,
    /// Las funciones por escribir, como las nombra su `todo!`:
    /// (`` `Scene::parse_keyword` ``, archivo relativo al crate).
    pub functions: Vec<(String, String)>,
}

/// Las prácticas de `needed` que todavía tienen funciones del esqueleto
/// (`todo!("Práctica …: escribe …")`) en `root/<crate>/src/`. Una práctica
/// cuya carpeta no existe (un taller hecho con `--sin-resueltas`, o un
/// programa copiado a otra parte) no se cuenta.
pub fn open_practicas(root: &Path, needed: &[(&str, &str)]) -> Vec<Open> {
    let mut open = Vec::new();
    for (crate_name, label) in needed {
        let src = root.join(crate_name).join("src");
        let mut functions = Vec::new();
        for file in rust_files(&src) {
            let Ok(text) = std::fs::read_to_string(&file) else {
                continue;
            };
            let relative = file
                .strip_prefix(root.join(crate_name))
                .unwrap_or(&file)
                .display()
                .to_string()
                .replace('\\', "/");
            for line in text.lines() {
                if let Some(name) = skeleton_function(line) {
                    functions.push((name, relative.clone()));
                }
            }
        }
        if !functions.is_empty() {
            open.push(Open {
                label: label.to_string(),
                crate_name: crate_name.to_string(),
                functions,
            });
        }
    }
    open
}

/// El nombre de la función de un `todo!` del esqueleto (`` `Vector3::dot` ``),
/// o `None` si la línea no es uno.
fn skeleton_function(line: &str) -> Option<String> {
    let rest = line.trim_start().strip_prefix("todo!(\"Práctica ")?;
    let after = rest.split_once(": escribe ")?.1;
    let name = after.split(" (región").next()?;
    Some(name.to_string())
}

/// Los archivos `.rs` bajo `dir`, en orden.
fn rust_files(dir: &Path) -> Vec<std::path::PathBuf> {
    let mut out = Vec::new();
    let Ok(entries) = std::fs::read_dir(dir) else {
        return out;
    };
    for entry in entries.flatten() {
        let path = entry.path();
        if path.is_dir() {
            out.extend(rust_files(&path));
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
    out.sort();
    out
}

/// «proyecto1: el Proyecto I usa el código que escribes en las Prácticas I a V».
fn needs(program: &str, what: &str, needed: &[(&str, &str)]) -> String {
    let number = |label: &str| label.trim_start_matches("Práctica ").to_string();
    let range = match needed {
        [] => "otras prácticas".to_string(),
        [(_, only)] => format!("la {only}"),
        [(_, first), .., (_, last)] => {
            format!("las Prácticas {} a {}", number(first), number(last))
        }
    };
    format!("{program}: {what} usa el código que escribes en {range}")
}

/// El mensaje para quien ejecuta `program` (que es `what`, por ejemplo «el
/// Proyecto I») y necesita `needed`, cuando faltan las prácticas `open`.
pub fn message(program: &str, what: &str, needed: &[(&str, &str)], open: &[Open]) -> String {
    let mut text = format!(
        "{}, y todavía faltan funciones por escribir:\n",
        needs(program, what, needed)
    );
    for o in open {
        let Some((first, file)) = o.functions.first() else {
            continue;
        };
        let n = o.functions.len();
        let count = if n == 1 {
            "1 función".to_string()
        } else {
            format!("{n} funciones")
        };
        let _ = writeln!(
            text,
            "  {} ({}): {count}, por ejemplo {first} en {}/{file}",
            o.label, o.crate_name, o.crate_name
        );
    }
    let first = open
        .first()
        .map_or("practica1-vector", |o| o.crate_name.as_str());
    let _ = write!(
        text,
        "Escríbelas en orden y comprueba cada práctica con sus pruebas (cargo test -p {first}); \
         `cargo xtask progreso` dice qué sigue."
    );
    text
}

/// Ejecuta `run` (el programa completo) si no falta ninguna práctica de
/// `needed` en el taller `root`; si faltan, o si `run` se detiene en un
/// `todo!()` del esqueleto, escribe en stderr qué prácticas necesita y
/// cuáles faltan, y termina con el código 1.
pub fn run_guarded(
    program: &str,
    what: &str,
    root: &Path,
    needed: &[(&str, &str)],
    run: impl FnOnce() -> ExitCode,
) -> ExitCode {
    let open = open_practicas(root, needed);
    if !open.is_empty() {
        eprintln!("{}", message(program, what, needed, &open));
        return ExitCode::FAILURE;
    }
    match catch_todo(run) {
        Ok(code) => code,
        Err(todo) => {
            eprintln!(
                "{}, y se detuvo en una función sin escribir:\n  {todo}",
                needs(program, what, needed)
            );
            ExitCode::FAILURE
        }
    }
}

/// Ejecuta `f`; si entra en pánico por un `todo!()` («not yet implemented:
/// …»), devuelve su mensaje en vez de dejar que el pánico se imprima. Los
/// demás pánicos siguen como siempre.
pub fn catch_todo<T>(f: impl FnOnce() -> T) -> Result<T, String> {
    let caught: Arc<Mutex<Option<String>>> = Arc::new(Mutex::new(None));
    let previous = Arc::new(panic::take_hook());
    {
        let caught = Arc::clone(&caught);
        let previous = Arc::clone(&previous);
        panic::set_hook(Box::new(move |info| {
            let text = info
                .payload()
                .downcast_ref::<String>()
                .cloned()
                .or_else(|| info.payload().downcast_ref::<&str>().map(|s| s.to_string()))
                .unwrap_or_default();
            match text.strip_prefix("not yet implemented: ") {
                Some(todo) => {
                    *caught.lock().unwrap_or_else(|e| e.into_inner()) = Some(todo.to_string())
                }
                None => (*previous)(info),
            }
        }));
    }
    let result = panic::catch_unwind(AssertUnwindSafe(f));
    // El gancho de antes vuelve a su lugar.
    let _ = panic::take_hook();
    if let Ok(previous) = Arc::try_unwrap(previous) {
        panic::set_hook(previous);
    }
    match result {
        Ok(value) => Ok(value),
        Err(payload) => match caught.lock().unwrap_or_else(|e| e.into_inner()).take() {
            Some(todo) => Err(todo),
            None => panic::resume_unwind(payload),
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn skeleton_todos_are_found_and_named() {
        let root = std::env::temp_dir().join(format!("pendientes-{}", std::process::id()));
        let src = root.join("practica2-color/src");
        std::fs::create_dir_all(&src).unwrap();
        std::fs::write(
            src.join("color.rs"),
            "fn a() {\n        todo!(\"Práctica II (practica2-color): escribe `Color::to_rgb8` (región «to_rgb8»; sigue …)\")\n}\nfn b() { todo!() }\n",
        )
        .unwrap();
        std::fs::create_dir_all(root.join("practica1-vector/src")).unwrap();
        std::fs::write(root.join("practica1-vector/src/lib.rs"), "fn dot() {}\n").unwrap();
        let open = open_practicas(&root, &PROYECTO_I[..2]);
        std::fs::remove_dir_all(&root).unwrap();
        assert_eq!(
            open,
            vec![Open {
                label: "Práctica II".into(),
                crate_name: "practica2-color".into(),
                functions: vec![("`Color::to_rgb8`".into(), "src/color.rs".into())],
            }]
        );
        let text = message("proyecto1", "el Proyecto I", PROYECTO_I, &open);
        assert!(
            text.starts_with("proyecto1: el Proyecto I usa el código que escribes en las Prácticas I a V, y todavía faltan funciones por escribir:\n  Práctica II (practica2-color): 1 función, por ejemplo `Color::to_rgb8` en practica2-color/src/color.rs\n"),
            "{text}"
        );
    }

    #[test]
    fn a_todo_panic_becomes_a_message_and_other_panics_stay_panics() {
        let r = catch_todo(|| -> u8 { todo!("Práctica IV (practica4-escena): escribe `f`") });
        assert_eq!(
            r,
            Err("Práctica IV (practica4-escena): escribe `f`".to_string())
        );
        assert_eq!(catch_todo(|| 3), Ok(3));
        let other = panic::catch_unwind(|| catch_todo(|| -> u8 { panic!("otro") }));
        assert!(other.is_err());
    }
}
