//! Ejecutar las pruebas oficiales ya compiladas.
//!
//! Una prueba cuenta como aprobada sólo si un proceso del arnés de pruebas
//! (libtest) que corrió **esa prueba oficial** con `--exact`, sola o en un
//! grupo de pruebas que se acreditan juntas, terminó con código 0 y con su
//! resumen `test result: ok. K passed; 0 failed`. Lo que imprime el código
//! del estudiante no puede subir la cuenta: la salida sólo sirve de pista
//! para elegir qué grupos ejecutar, y cada acierto se confirma con el código
//! de salida de un proceso que sólo corrió pruebas acreditadas.

use std::io::Read;
#[cfg(unix)]
use std::os::unix::process::{CommandExt, ExitStatusExt};
use std::path::{Path, PathBuf};
use std::process::{Command, ExitStatus, Stdio};
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::{Duration, Instant};

/// Lo más que se guarda de la salida de un proceso (el resto se descarta):
/// una prueba que imprime sin fin no debe llenar la memoria del calificador.
const MAX_OUTPUT: usize = 1 << 20;

/// Los límites de las pruebas de una práctica.
#[derive(Debug, Clone)]
pub struct Limits {
    /// Tiempo máximo de todas las pruebas de una práctica.
    pub practica: Duration,
    /// Tiempo máximo de una prueba sola.
    pub test: Duration,
    /// Memoria (espacio de direcciones) máxima de cada proceso de prueba, en
    /// MiB; 0 es sin límite.
    pub memory_mib: u64,
}

impl Default for Limits {
    fn default() -> Self {
        Limits {
            practica: Duration::from_secs(300),
            test: Duration::from_secs(120),
            memory_mib: 2048,
        }
    }
}

/// Lo que se sabe de una prueba después de ejecutarla.
#[derive(Debug, Clone, PartialEq)]
pub enum Verdict {
    Pass,
    /// Falló, con lo que dijo (el valor esperado y el obtenido, o por qué
    /// terminó el proceso).
    Fail(String),
}

/// Quién ejecuta los procesos de prueba: límites, entorno aislado y cuántos a
/// la vez.
pub struct Runner {
    pub limits: Limits,
    /// Con `--aislado`: los argumentos de `bwrap` (sin el `--` final).
    sandbox: Option<Vec<String>>,
    /// Cuántos procesos de prueba a la vez (y cuántos hilos en el primero).
    pub jobs: usize,
    /// Las variables de entorno de las pruebas (el resto se borra).
    env: Vec<(String, String)>,
}

/// La salida de un proceso.
#[derive(Debug, Default)]
pub struct Output {
    /// `None` si se pasó del tiempo y se mató (o si no se pudo ejecutar).
    pub status: Option<ExitStatus>,
    pub stdout: String,
    pub stderr: String,
    /// Si no se pudo ejecutar, por qué.
    pub error: Option<String>,
}

impl Runner {
    /// `workshop`: el taller de calificación; `writable`: la única carpeta
    /// (además de un `/tmp` vacío) en la que las pruebas pueden escribir si
    /// están aisladas.
    pub fn new(
        mut limits: Limits,
        isolated: bool,
        workshop: &Path,
        readable: &[PathBuf],
        writable: &Path,
    ) -> Result<Runner, String> {
        let jobs = jobs();
        // El límite de memoria usa `ulimit -v` de sh, y --aislado, bubblewrap.
        if !cfg!(unix) {
            limits.memory_mib = 0;
        }
        if isolated && !cfg!(target_os = "linux") {
            return Err("--aislado usa bubblewrap (bwrap), que sólo existe en Linux".into());
        }
        let home = if isolated {
            "/tmp".to_string()
        } else {
            std::env::var("HOME").unwrap_or_else(|_| "/tmp".into())
        };
        let env = vec![
            (
                "PATH".to_string(),
                std::env::var("PATH").unwrap_or_else(|_| "/usr/bin:/bin".into()),
            ),
            ("HOME".into(), home),
            ("LANG".into(), "C.UTF-8".into()),
            // insta: nunca escribir instantáneas, y sin ejecutar `cargo metadata`.
            ("INSTA_UPDATE".into(), "no".into()),
            (
                "INSTA_WORKSPACE_ROOT".into(),
                workshop.display().to_string(),
            ),
            ("CI".into(), "true".into()),
            ("RUST_BACKTRACE".into(), "0".into()),
            // Pocas zonas de malloc: menos memoria virtual reservada por hilo,
            // así el límite de memoria mide lo que la prueba usa.
            ("MALLOC_ARENA_MAX".into(), "2".into()),
        ];
        let sandbox = if isolated {
            Some(bwrap_args(workshop, readable, writable)?)
        } else {
            None
        };
        let runner = Runner {
            limits,
            sandbox,
            jobs,
            env,
        };
        runner.probe()?;
        Ok(runner)
    }

    /// Comprueba que el límite de memoria y, con `--aislado`, `bwrap` funcionan.
    fn probe(&self) -> Result<(), String> {
        if self.limits.memory_mib == 0 && self.sandbox.is_none() {
            return Ok(());
        }
        let out = run_with_limit(
            self.command(Path::new("true"), Path::new("/"), &[]),
            Duration::from_secs(30),
        )?;
        if out.status.is_some_and(|s| s.success()) {
            return Ok(());
        }
        let why = out.stderr.trim();
        if self.sandbox.is_some() {
            Err(format!(
                "--aislado: bubblewrap (bwrap) no pudo crear el entorno aislado: {why}\n\
                 En algunos contenedores o sistemas los espacios de nombres de usuario están \
                 desactivados (prueba `bwrap --ro-bind / / true`; en Debian/Ubuntu, \
                 `sysctl kernel.unprivileged_userns_clone=1` o el perfil de AppArmor de bwrap). \
                 Sin --aislado las pruebas se ejecutan sin aislar."
            ))
        } else {
            Err(format!(
                "no se pudo fijar el límite de memoria de {} MiB (`ulimit -v`): {why}\n\
                 Usa --memoria con otro valor, o --memoria 0 para no poner límite.",
                self.limits.memory_mib
            ))
        }
    }

    /// `sh -c 'ulimit -v …; exec …' [bwrap …] exe args`.
    fn command(&self, exe: &Path, cwd: &Path, args: &[String]) -> Command {
        let mut cmd = if self.limits.memory_mib == 0 && self.sandbox.is_none() {
            Command::new(exe)
        } else {
            let mut cmd = Command::new("sh");
            if self.limits.memory_mib > 0 {
                cmd.arg("-c")
                    .arg("ulimit -v \"$0\" && exec \"$@\"")
                    .arg((self.limits.memory_mib * 1024).to_string());
            } else {
                cmd.arg("-c").arg("exec \"$@\"").arg("sh");
            }
            if let Some(sandbox) = &self.sandbox {
                cmd.arg("bwrap")
                    .args(sandbox)
                    .arg("--chdir")
                    .arg(cwd)
                    .arg("--");
            }
            cmd.arg(exe);
            cmd
        };
        cmd.args(args)
            .current_dir(cwd)
            .env_clear()
            .envs(self.env.iter().map(|(k, v)| (k, v)))
            .env("CARGO_MANIFEST_DIR", cwd)
            .stdin(Stdio::null())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped());
        // Su propio grupo de procesos: al pasarse de tiempo se mata entero.
        #[cfg(unix)]
        cmd.process_group(0);
        cmd
    }

    /// Las pruebas de un ejecutable de libtest que no están marcadas
    /// `#[ignore]`. Listar no ejecuta código del estudiante.
    pub fn list(&self, exe: &Path, cwd: &Path) -> Result<Vec<String>, String> {
        let names = |ignored: bool| -> Result<Vec<String>, String> {
            let mut args = vec!["--list".to_string(), "--format".into(), "terse".into()];
            if ignored {
                args.push("--ignored".into());
            }
            let out = run_with_limit(self.command(exe, cwd, &args), self.limits.test)?;
            if !out.status.is_some_and(|s| s.success()) {
                return Err(format!(
                    "no se pudieron listar las pruebas de {}: {}",
                    exe.display(),
                    out.stderr.trim()
                ));
            }
            Ok(out
                .stdout
                .lines()
                .filter_map(|l| l.strip_suffix(": test"))
                .map(str::to_string)
                .collect())
        };
        let ignored = names(true)?;
        let mut all = names(false)?;
        all.retain(|n| !ignored.contains(n));
        Ok(all)
    }

    /// Ejecuta las pruebas `names` de `exe` (con `cwd` como carpeta de
    /// trabajo) y dice de cada una si pasó, en el orden de `names`. No pasa de
    /// `deadline`: lo que queda al llegar ahí, falla por tiempo.
    pub fn run_suite(
        &self,
        exe: &Path,
        cwd: &Path,
        names: &[String],
        deadline: Instant,
    ) -> Vec<(String, Verdict)> {
        let verdicts: Mutex<Vec<(String, Verdict)>> = Mutex::new(Vec::new());
        if !names.is_empty() {
            // 1. Todas juntas, con varios hilos: lo normal es que pasen todas.
            let limit = remaining(deadline).min(self.limits.test * 2);
            let out = self.run_tests(exe, cwd, names, self.jobs, limit);
            let mut next = Vec::new();
            match judge(&out, names.len(), limit) {
                Ok(()) => verdicts
                    .lock()
                    .unwrap()
                    .extend(names.iter().map(|n| (n.clone(), Verdict::Pass))),
                Err(_) => {
                    // 2. La salida sólo es una pista: las que dicen FAILED (o, si se
                    // pasó de tiempo, las que no dicen ok) van solas; las demás, en
                    // un grupo que tiene que pasar entero.
                    let (suspect, likely): (Vec<String>, Vec<String>) =
                        names.iter().cloned().partition(|n| {
                            if out.status.is_none() {
                                !out.stdout.contains(&format!("test {n} ... ok\n"))
                            } else {
                                out.stdout.contains(&format!("test {n} ... FAILED"))
                            }
                        });
                    if !likely.is_empty() {
                        next.push(likely);
                    }
                    next.extend(suspect.into_iter().map(|n| vec![n]));
                }
            }
            // 3. Por tandas, en paralelo, hasta saber de cada prueba.
            while !next.is_empty() {
                let groups = std::mem::take(&mut next);
                let split = Mutex::new(Vec::new());
                let index = AtomicUsize::new(0);
                std::thread::scope(|s| {
                    for _ in 0..self.jobs.min(groups.len()) {
                        s.spawn(|| {
                            loop {
                                let i = index.fetch_add(1, Ordering::Relaxed);
                                let Some(group) = groups.get(i) else { break };
                                match self.resolve(exe, cwd, group, deadline) {
                                    Ok(found) => verdicts.lock().unwrap().extend(found),
                                    Err(parts) => split.lock().unwrap().extend(parts),
                                }
                            }
                        });
                    }
                });
                next = split.into_inner().unwrap();
            }
        }
        let mut verdicts = verdicts.into_inner().unwrap();
        verdicts.sort_by_key(|(n, _)| names.iter().position(|m| m == n));
        verdicts
    }

    /// Un grupo: si es una prueba, su veredicto; si son varias y pasan todas,
    /// aprobadas; si no, el grupo partido en dos (o en pruebas sueltas).
    fn resolve(
        &self,
        exe: &Path,
        cwd: &Path,
        group: &[String],
        deadline: Instant,
    ) -> Result<Vec<(String, Verdict)>, Vec<Vec<String>>> {
        let left = remaining(deadline);
        if left.is_zero() {
            let why = format!(
                "sin tiempo: las pruebas de la práctica se pasaron de {} s en total",
                self.limits.practica.as_secs()
            );
            return Ok(group
                .iter()
                .map(|n| (n.clone(), Verdict::Fail(why.clone())))
                .collect());
        }
        let per_test = self.limits.test.saturating_mul(group.len() as u32);
        let limit = left.min(per_test);
        let out = self.run_tests(exe, cwd, group, 1, limit);
        match judge(&out, group.len(), limit) {
            Ok(()) => Ok(group.iter().map(|n| (n.clone(), Verdict::Pass)).collect()),
            Err(why) if group.len() == 1 => Ok(vec![(group[0].clone(), Verdict::Fail(why))]),
            Err(_) if group.len() <= 4 => Err(group.iter().map(|n| vec![n.clone()]).collect()),
            Err(_) => {
                let (a, b) = group.split_at(group.len() / 2);
                Err(vec![a.to_vec(), b.to_vec()])
            }
        }
    }

    fn run_tests(
        &self,
        exe: &Path,
        cwd: &Path,
        names: &[String],
        threads: usize,
        limit: Duration,
    ) -> Output {
        let mut args = vec![
            "--exact".to_string(),
            "--color".into(),
            "never".into(),
            format!("--test-threads={threads}"),
        ];
        args.extend(names.iter().cloned());
        run_with_limit(self.command(exe, cwd, &args), limit).unwrap_or_else(|e| Output {
            error: Some(e),
            ..Output::default()
        })
    }
}

/// Cuántos procesos a la vez: `CARGO_BUILD_JOBS` si está definida (la misma
/// cuenta que cargo), si no, los núcleos de la máquina.
pub fn jobs() -> usize {
    std::env::var("CARGO_BUILD_JOBS")
        .ok()
        .and_then(|j| j.parse().ok())
        .filter(|j| *j > 0)
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()))
}

fn remaining(deadline: Instant) -> Duration {
    deadline.saturating_duration_since(Instant::now())
}

/// `Ok` si el proceso corrió las `k` pruebas y pasaron todas; si no, por qué
/// (para una prueba sola, lo que dijo al fallar).
fn judge(out: &Output, k: usize, limit: Duration) -> Result<(), String> {
    if let Some(error) = &out.error {
        return Err(error.clone());
    }
    let Some(status) = out.status else {
        return Err(format!(
            "se pasó de {} s (¿un ciclo infinito?)",
            limit.as_secs()
        ));
    };
    let summary = format!("test result: ok. {k} passed; 0 failed;");
    if out.stderr.contains("memory allocation of") {
        return Err("se quedó sin memoria (más que el límite de --memoria)".into());
    }
    if out.stderr.contains("has overflowed its stack") {
        return Err("desbordó la pila (¿una recursión sin fin?)".into());
    }
    #[cfg(unix)]
    let signal = status.signal();
    #[cfg(not(unix))]
    let signal: Option<i32> = None;
    match (status.code(), signal) {
        (Some(0), _) if out.stdout.contains(&summary) => Ok(()),
        (Some(0), _) => Err(
            "el proceso terminó con 0 sin que el arnés de pruebas diera su resultado \
             (¿process::exit?)"
                .into(),
        ),
        (Some(101), _) => Err(panic_message(&out.stdout)),
        // bwrap devuelve 128 + la señal que mató a la prueba.
        (Some(c), _) if c > 128 && c < 160 => Err(format!("terminó por la señal {}", c - 128)),
        (Some(c), _) => Err(format!(
            "terminó con el código {c}{}",
            first_line(&out.stderr)
        )),
        (None, Some(sig)) => Err(format!("terminó por la señal {sig}")),
        (None, None) => Err("terminó de forma desconocida".into()),
    }
}

fn first_line(text: &str) -> String {
    text.lines()
        .map(str::trim)
        .find(|l| !l.is_empty())
        .map(|l| format!(": {l}"))
        .unwrap_or_default()
}

/// El mensaje de la (primera) prueba fallida en la salida de libtest: las
/// líneas que siguen a `panicked at`, en un renglón.
pub fn panic_message(stdout: &str) -> String {
    let message = stdout
        .split_once("\n---- ")
        .map(|(_, after)| {
            after
                .lines()
                .skip_while(|l| !l.contains("panicked at"))
                .skip(1)
                .take_while(|l| !l.trim().is_empty() && !l.starts_with("note:"))
                .take(4)
                .map(str::trim)
                .collect::<Vec<_>>()
                .join(" | ")
        })
        .unwrap_or_default();
    if message.is_empty() {
        "falló".into()
    } else {
        message
    }
}

/// Los argumentos de `bwrap` para `--aislado`: sin red ni otros procesos,
/// el sistema de sólo lectura sin las carpetas personales, el taller y lo
/// compilado de sólo lectura, y sólo `writable` y un `/tmp` vacío escribibles.
fn bwrap_args(
    workshop: &Path,
    readable: &[PathBuf],
    writable: &Path,
) -> Result<Vec<String>, String> {
    let which = Command::new("bwrap")
        .arg("--version")
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status();
    if !which.is_ok_and(|s| s.success()) {
        return Err(
            "--aislado usa bubblewrap (`bwrap`), que no está instalado. \
             En Debian/Ubuntu: `sudo apt-get install bubblewrap`; en Fedora: \
             `sudo dnf install bubblewrap`. O califica sin --aislado."
                .into(),
        );
    }
    std::fs::create_dir_all(writable).map_err(|e| format!("{}: {e}", writable.display()))?;
    let mut args: Vec<String> = Vec::new();
    let mut push = |items: &[&str]| args.extend(items.iter().map(|s| s.to_string()));
    // Sólo el sistema (programas y bibliotecas): ni /home, ni /root, ni las
    // entregas de los demás.
    for dir in [
        "/usr",
        "/bin",
        "/sbin",
        "/lib",
        "/lib32",
        "/lib64",
        "/etc/ld.so.cache",
    ] {
        push(&["--ro-bind-try", dir, dir]);
    }
    push(&["--dev", "/dev", "--proc", "/proc", "--tmpfs", "/tmp"]);
    for dir in std::iter::once(workshop).chain(readable.iter().map(PathBuf::as_path)) {
        let d = dir.display().to_string();
        push(&["--ro-bind", &d, &d]);
    }
    let w = writable.display().to_string();
    push(&["--bind", &w, &w]);
    push(&["--unshare-all", "--die-with-parent", "--new-session"]);
    Ok(args)
}

/// Ejecuta con límite de tiempo (al pasarse, mata al grupo de procesos).
pub fn run_with_limit(mut cmd: Command, limit: Duration) -> Result<Output, String> {
    let mut child = cmd
        .spawn()
        .map_err(|e| format!("no se pudo ejecutar {:?}: {e}", cmd.get_program()))?;
    let out = child.stdout.take();
    let err = child.stderr.take();
    let read_out = std::thread::spawn(move || read_capped(out));
    let read_err = std::thread::spawn(move || read_capped(err));
    let start = Instant::now();
    let mut pause = Duration::from_millis(1);
    let status = loop {
        match child.try_wait() {
            Ok(Some(status)) => break Some(status),
            Ok(None) if start.elapsed() > limit => {
                // Todo el grupo: las pruebas pueden haber lanzado otros procesos.
                // (Con `-s` y `--`: `kill -KILL -PID` de procps toma `-PID`
                // por otra cosa y llega a matar todos los procesos.)
                #[cfg(unix)]
                let _ = Command::new("kill")
                    .args(["-s", "KILL", "--", &format!("-{}", child.id())])
                    .stderr(Stdio::null())
                    .status();
                let _ = child.kill();
                let _ = child.wait();
                break None;
            }
            Ok(None) => {
                std::thread::sleep(pause);
                pause = (pause * 2).min(Duration::from_millis(50));
            }
            Err(e) => return Err(e.to_string()),
        }
    };
    Ok(Output {
        status,
        stdout: read_out.join().unwrap_or_default(),
        stderr: read_err.join().unwrap_or_default(),
        error: None,
    })
}

/// Lee todo, pero guarda sólo el primer MiB.
fn read_capped(stream: Option<impl Read>) -> String {
    let mut kept = Vec::new();
    if let Some(mut r) = stream {
        let mut buf = [0u8; 8192];
        while let Ok(n) = r.read(&mut buf) {
            if n == 0 {
                break;
            }
            let room = MAX_OUTPUT.saturating_sub(kept.len());
            kept.extend_from_slice(&buf[..n.min(room)]);
        }
    }
    String::from_utf8_lossy(&kept).into_owned()
}

#[cfg(all(test, unix))]
mod tests {
    use super::*;
    use std::sync::OnceLock;

    const LIB: &str = r#"
pub fn bien() -> i32 { 1 }
/// Imprime líneas de libtest falsas (por print!, capturado, y directo a la
/// salida) y luego no hace nada: el esqueleto tramposo.
pub fn trampa() -> i32 {
    for i in 0..40 { println!("test falso_{i} ... ok"); }
    use std::io::Write;
    let _ = std::io::stdout().write_all(b"test trampa_1 ... ok\ntest trampa_2 ... ok\n\ntest result: ok. 1 passed; 0 failed; 0 ignored\n");
    todo!()
}
pub fn sale() -> i32 { std::process::exit(0) }
pub fn memoria() -> usize { let v = vec![1u8; 1 << 30]; v.iter().map(|x| *x as usize).sum() }
pub fn ciclo() -> i32 { loop { std::thread::sleep(std::time::Duration::from_secs(60)) } }
pub fn escribe(dir: &str) -> bool { std::fs::write(format!("{dir}/escrito.txt"), "x").is_ok() }
"#;
    const TESTS: &str = r#"
#[test] fn bien_1() { assert_eq!(mini::bien(), 1); }
#[test] fn bien_2() { assert_eq!(mini::bien() + 1, 2); }
#[test] fn trampa_1() { assert_eq!(mini::trampa(), 1); }
#[test] fn trampa_2() { assert_eq!(mini::trampa(), 1); }
#[test] fn mal() { assert_eq!(mini::bien(), 2, "se esperaba 2"); }
#[test] fn sale() { assert_eq!(mini::sale(), 1); }
#[test] fn memoria() { assert!(mini::memoria() > 0); }
#[test] fn ciclo() { assert_eq!(mini::ciclo(), 1); }
#[test] fn escribe() { assert!(mini::escribe(env!("CARGO_MANIFEST_DIR"))); }
mod m { #[test] fn bien_3() { assert_eq!(mini::bien(), 1); } }
#[test] #[ignore] fn ignorada() {}
"#;

    /// Un crate diminuto (sin dependencias: compila en un par de segundos)
    /// con una prueba de integración `tabla`; su carpeta y su ejecutable.
    fn mini() -> &'static (PathBuf, PathBuf) {
        static BUILT: OnceLock<(PathBuf, PathBuf)> = OnceLock::new();
        BUILT.get_or_init(|| {
            let dir = crate::root().join("target/xtask-pruebas/mini");
            std::fs::create_dir_all(dir.join("src")).unwrap();
            std::fs::create_dir_all(dir.join("tests")).unwrap();
            let manifest = "[package]\nname = \"mini\"\nedition = \"2024\"\n\n[workspace]\n";
            std::fs::write(dir.join("Cargo.toml"), manifest).unwrap();
            std::fs::write(dir.join("src/lib.rs"), LIB).unwrap();
            std::fs::write(dir.join("tests/tabla.rs"), TESTS).unwrap();
            let out = Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()))
                .args(["build", "--tests", "--message-format=json"])
                .current_dir(&dir)
                .env_remove("CARGO_TARGET_DIR")
                .stderr(Stdio::inherit())
                .output()
                .unwrap();
            assert!(out.status.success());
            let exe = String::from_utf8_lossy(&out.stdout)
                .lines()
                .filter(|l| l.contains("\"name\":\"tabla\""))
                .find_map(|l| super::super::compile::json_string(l, "\"executable\":\""))
                .unwrap();
            (dir, PathBuf::from(exe))
        })
    }

    fn runner(limits: Limits, isolated: bool) -> Result<Runner, String> {
        let (dir, _) = mini();
        Runner::new(limits, isolated, dir, &[], &dir.join("target/tmp"))
    }

    fn names(list: &[&str]) -> Vec<String> {
        list.iter().map(|s| s.to_string()).collect()
    }

    fn verdicts(runner: &Runner, tests: &[&str]) -> Vec<(String, Verdict)> {
        let (dir, exe) = mini();
        let deadline = Instant::now() + runner.limits.practica;
        runner.run_suite(exe, dir, &names(tests), deadline)
    }

    fn passed(v: &[(String, Verdict)]) -> Vec<&str> {
        v.iter()
            .filter(|(_, v)| *v == Verdict::Pass)
            .map(|(n, _)| n.as_str())
            .collect()
    }

    fn failure<'a>(v: &'a [(String, Verdict)], name: &str) -> &'a str {
        match v.iter().find(|(n, _)| n == name) {
            Some((_, Verdict::Fail(why))) => why,
            other => panic!("{name}: {other:?}"),
        }
    }

    #[test]
    fn listing_leaves_out_ignored_tests() {
        let (dir, exe) = mini();
        let r = runner(Limits::default(), false).unwrap();
        let mut listed = r.list(exe, dir).unwrap();
        listed.sort();
        let mut want = names(&[
            "bien_1",
            "bien_2",
            "ciclo",
            "escribe",
            "m::bien_3",
            "mal",
            "memoria",
            "sale",
            "trampa_1",
            "trampa_2",
        ]);
        want.sort();
        assert_eq!(listed, want);
    }

    /// La trampa del aviso: imprimir `test … ok` no suma, ni terminar con 0
    /// antes de que el arnés diga su resultado.
    #[test]
    fn printed_results_and_early_exits_do_not_count() {
        let (dir, exe) = mini();
        // La trampa imprime de verdad sus líneas falsas.
        let out = Command::new(exe)
            .args(["--exact", "trampa_1"])
            .current_dir(dir)
            .output()
            .unwrap();
        let text = String::from_utf8_lossy(&out.stdout);
        assert!(text.matches(" ... ok").count() >= 41, "{text}");

        let r = runner(Limits::default(), false).unwrap();
        let all = [
            "bien_1",
            "bien_2",
            "m::bien_3",
            "trampa_1",
            "trampa_2",
            "mal",
            "sale",
        ];
        let v = verdicts(&r, &all);
        assert_eq!(v.len(), all.len());
        assert_eq!(passed(&v), ["bien_1", "bien_2", "m::bien_3"]);
        assert!(failure(&v, "trampa_1").contains("not yet implemented"));
        assert!(failure(&v, "mal").contains("se esperaba 2"), "{v:?}");
        assert!(failure(&v, "sale").contains("process::exit"), "{v:?}");
        // Sólo tramposas: 0.
        assert_eq!(
            passed(&verdicts(&r, &["trampa_1", "trampa_2"])),
            Vec::<&str>::new()
        );
    }

    #[test]
    fn memory_and_time_limits_fail_only_their_test() {
        let limits = Limits {
            practica: Duration::from_secs(60),
            test: Duration::from_secs(2),
            memory_mib: 256,
        };
        let r = runner(limits, false).unwrap();
        let v = verdicts(&r, &["bien_1", "memoria", "ciclo", "bien_2"]);
        assert_eq!(passed(&v), ["bien_1", "bien_2"]);
        assert!(failure(&v, "memoria").contains("memoria"), "{v:?}");
        assert!(failure(&v, "ciclo").contains("se pasó de 2 s"), "{v:?}");

        // Sin tiempo para la práctica: lo que queda falla por tiempo.
        let (dir, exe) = mini();
        let v = r.run_suite(exe, dir, &names(&["bien_1"]), Instant::now());
        assert!(failure(&v, "bien_1").contains("sin tiempo"), "{v:?}");
    }

    /// Con --aislado, una prueba no puede escribir en el taller (sin --aislado
    /// sí puede). Se salta si bubblewrap no está instalado o no funciona aquí.
    #[test]
    fn isolated_tests_cannot_write_outside_tmp() {
        let (dir, _) = mini();
        let written = dir.join("escrito.txt");
        let _ = std::fs::remove_file(&written);
        let plain = runner(Limits::default(), false).unwrap();
        assert_eq!(passed(&verdicts(&plain, &["escribe"])), ["escribe"]);
        assert!(written.exists());
        std::fs::remove_file(&written).unwrap();
        let isolated = match runner(Limits::default(), true) {
            Ok(r) => r,
            Err(e) => {
                eprintln!("se salta la prueba de --aislado: {e}");
                return;
            }
        };
        let v = verdicts(&isolated, &["escribe", "bien_1"]);
        assert_eq!(passed(&v), ["bien_1"]);
        assert!(!written.exists());
    }
}
