//! Ejecutar las pruebas oficiales ya compiladas, dentro de bubblewrap.
//!
//! El proceso de pruebas (libtest enlazado con el código del estudiante) sólo
//! calcula. Lo que cuenta llega por un canal (un FIFO en el descriptor 3, ver
//! `apoyo::registro`) que el código del estudiante no puede escribir: cuándo
//! empieza y cómo termina cada prueba oficial, y cada comparación que hace
//! (lo esperado, lo obtenido, la tolerancia). La salida estándar, el código
//! de salida y lo que diga libtest no se leen: un proceso que termina antes,
//! que se cae o que imprime otra cosa no gana las pruebas que no respondió.
//! Quien decide es [`super::judge`], en este proceso.
//!
//! Límites sobre todo el árbol de procesos: la memoria de todos juntos, el
//! número de procesos y el tiempo de cada prueba (no de la práctica); al
//! pasarse, se mata el árbol entero (con `--unshare-pid`, al morir bubblewrap
//! muere todo lo que lanzó la prueba).

use std::collections::{BTreeMap, HashMap};
use std::fs::{File, OpenOptions};
use std::io::Read;
#[cfg(unix)]
use std::os::unix::fs::OpenOptionsExt;
#[cfg(unix)]
use std::os::unix::process::{CommandExt, ExitStatusExt};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, ExitStatus, Stdio};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::{Duration, Instant};

/// Lo más que se guarda de la salida de cargo (el resto se descarta).
const MAX_OUTPUT: usize = 1 << 20;

/// Los límites de las pruebas.
#[derive(Debug, Clone)]
pub struct Limits {
    /// Memoria residente de todo el árbol de procesos de una ejecución, en
    /// MiB (cada proceso, además, no puede reservar más que el doble); 0: sin
    /// límite.
    pub memory_mib: u64,
    /// Procesos a la vez en el árbol.
    pub processes: usize,
    /// Tiempo de una prueba: este mínimo más [`Limits::factor`] veces lo que
    /// tardó la solución en la misma prueba.
    pub row_min: Duration,
    pub factor: u32,
}

impl Default for Limits {
    fn default() -> Self {
        Limits {
            memory_mib: 3072,
            processes: 32,
            row_min: Duration::from_secs(3),
            factor: 10,
        }
    }
}

impl Limits {
    /// El tiempo de una prueba que a la solución le llevó `solution`.
    pub fn row(&self, solution: Duration) -> Duration {
        self.row_min + solution * self.factor
    }
}

/// Una comparación registrada por `apoyo` (una línea `V`).
#[derive(Debug, Clone, PartialEq)]
pub struct Value {
    pub label: String,
    pub kind: String,
    pub tolerance: Vec<f64>,
    /// El veredicto del proceso de pruebas (sólo se usa en las clases que
    /// no comparan valores: `holds`, `some`, `ok`, `golden`).
    pub ok: bool,
    pub expected: String,
    pub obtained: String,
}

/// Lo que se supo de una prueba en una ejecución.
#[derive(Debug, Clone, Default)]
pub struct TestRun {
    pub values: Vec<Value>,
    /// Si terminó: si pasó (en el proceso de pruebas) y su mensaje.
    pub end: Option<(bool, String)>,
    /// Cuánto tardó (o lo que llevaba al matarla).
    pub elapsed: Duration,
    /// Por qué no terminó (tiempo, memoria, el proceso se cayó…).
    pub why: Option<String>,
}

/// Quién ejecuta los procesos de prueba.
pub struct Runner {
    pub limits: Limits,
    /// Los argumentos de `bwrap` (sin el `--` final); `None`: sin aislar.
    sandbox: Option<Vec<String>>,
    /// Hilos de libtest por proceso.
    pub jobs: usize,
    /// Las variables de entorno de las pruebas (el resto se borra).
    env: Vec<(String, String)>,
    /// Donde se crean los FIFO de los canales (fuera del entorno aislado).
    fifo_dir: PathBuf,
    /// La semilla de `proptest` de esta calificación (nueva en cada una).
    pub seed: u64,
}

impl Runner {
    /// `workshop` y `readable`: lo único que las pruebas ven (de sólo
    /// lectura), además del sistema y un `/tmp` vacío.
    pub fn new(
        limits: Limits,
        isolated: bool,
        workshop: &Path,
        readable: &[PathBuf],
        fifo_dir: &Path,
    ) -> Result<Runner, String> {
        if !cfg!(target_os = "linux") {
            return Err("el calificador usa bubblewrap y /proc: sólo funciona en Linux".into());
        }
        std::fs::create_dir_all(fifo_dir).map_err(|e| format!("{}: {e}", fifo_dir.display()))?;
        let env = vec![
            ("PATH".to_string(), "/usr/bin:/bin".to_string()),
            ("HOME".into(), "/tmp".into()),
            ("LANG".into(), "C.UTF-8".into()),
            // insta: nunca escribir instantáneas, y sin ejecutar `cargo metadata`.
            ("INSTA_UPDATE".into(), "no".into()),
            (
                "INSTA_WORKSPACE_ROOT".into(),
                workshop.display().to_string(),
            ),
            ("CI".into(), "true".into()),
            ("RUST_BACKTRACE".into(), "0".into()),
            // Pocas zonas de malloc: menos memoria virtual reservada por hilo.
            ("MALLOC_ARENA_MAX".into(), "2".into()),
            ("APOYO_CANAL".into(), "3".into()),
        ];
        let sandbox = if isolated {
            let mut dirs = vec![workshop.to_path_buf()];
            dirs.extend(readable.iter().cloned());
            Some(bwrap_args(&dirs, &[], false)?)
        } else {
            None
        };
        let runner = Runner {
            limits,
            sandbox,
            jobs: jobs().max(4),
            env,
            fifo_dir: fifo_dir.to_path_buf(),
            seed: fresh_seed(),
        };
        runner.probe()?;
        Ok(runner)
    }

    pub fn isolated(&self) -> bool {
        self.sandbox.is_some()
    }

    /// Comprueba que el entorno aislado funciona.
    fn probe(&self) -> Result<(), String> {
        let mut cmd = self.command(Path::new("/bin/true"), Path::new("/"), &[], None);
        cmd.stdout(Stdio::null()).stderr(Stdio::piped());
        let out = run_with_limit(cmd, Duration::from_secs(30))?;
        if out.status.is_some_and(|s| s.success()) {
            return Ok(());
        }
        Err(format!(
            "bubblewrap (bwrap) no pudo crear el entorno aislado: {}\n\
             En algunos contenedores los espacios de nombres de usuario están desactivados \
             (prueba `bwrap --ro-bind / / true`; en Debian/Ubuntu, \
             `sysctl kernel.unprivileged_userns_clone=1`). Sólo si confías en el código: \
             --sin-aislar (el informe lo dirá).",
            out.stderr.trim()
        ))
    }

    /// `sh -c 'exec 3>FIFO; ulimit -v …; exec "$@"' [bwrap …] exe args`.
    fn command(&self, exe: &Path, cwd: &Path, args: &[String], fifo: Option<&Path>) -> Command {
        let mut script = String::new();
        if fifo.is_some() {
            script.push_str("exec 3>\"$0\" || exit 120; ");
        }
        if self.limits.memory_mib > 0 {
            // Cada proceso, a lo más el doble del límite del árbol en espacio de
            // direcciones (lo reservado no es lo usado): lo que vale es la
            // memoria residente de todos juntos, que mide [`tree_usage`].
            script.push_str(&format!(
                "ulimit -v {} || exit 121; ",
                self.limits.memory_mib * 2 * 1024
            ));
        }
        script.push_str("exec \"$@\"");
        let mut cmd = Command::new("/bin/sh");
        cmd.arg("-c").arg(script);
        cmd.arg(fifo.map_or_else(|| PathBuf::from("sh"), Path::to_path_buf));
        if let Some(sandbox) = &self.sandbox {
            cmd.arg("bwrap")
                .args(sandbox)
                .arg("--chdir")
                .arg(cwd)
                .arg("--");
        }
        cmd.arg(exe)
            .args(args)
            .current_dir(cwd)
            .env_clear()
            .envs(self.env.iter().map(|(k, v)| (k, v)))
            .env("CARGO_MANIFEST_DIR", cwd)
            .env("PROPTEST_RNG_SEED", self.seed.to_string())
            .stdin(Stdio::null())
            .stdout(Stdio::null())
            .stderr(Stdio::null());
        // Su propio grupo de procesos: al pasarse, se mata entero.
        #[cfg(unix)]
        cmd.process_group(0);
        cmd
    }

    /// Las pruebas de un ejecutable de libtest (de la solución: listar no se
    /// le pide al código del estudiante) que no están marcadas `#[ignore]`.
    pub fn list(&self, exe: &Path, cwd: &Path) -> Result<Vec<String>, String> {
        let names = |ignored: bool| -> Result<Vec<String>, String> {
            let mut args = vec!["--list".to_string(), "--format".into(), "terse".into()];
            if ignored {
                args.push("--ignored".into());
            }
            let mut cmd = self.command(exe, cwd, &args, None);
            cmd.stdout(Stdio::piped()).stderr(Stdio::piped());
            let out = run_with_limit(cmd, Duration::from_secs(60))?;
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

    /// Ejecuta las pruebas `names` de `exe` y dice lo que se supo de cada
    /// una; `limit` da el tiempo de cada prueba. Una prueba cortada porque
    /// otra del mismo proceso lo tumbó se vuelve a ejecutar sola; sola, lo
    /// que le pase es suyo.
    pub fn run_suite(
        &self,
        exe: &Path,
        cwd: &Path,
        names: &[String],
        limit: &dyn Fn(&str) -> Duration,
    ) -> BTreeMap<String, TestRun> {
        let mut results = BTreeMap::new();
        let mut pending: Vec<String> = names.to_vec();
        let mut tries: HashMap<String, u32> = HashMap::new();
        while !pending.is_empty() {
            let batch: Vec<String> = match pending.iter().find(|n| tries.contains_key(*n)) {
                Some(n) => vec![n.clone()],
                None => pending.clone(),
            };
            let threads = if batch.len() == 1 { 1 } else { self.jobs };
            let (mut runs, why) = self.run_once(exe, cwd, &batch, threads, limit);
            let any_started = runs.values().any(|_| true);
            for name in &batch {
                let alone = batch.len() == 1;
                let run = runs.remove(name);
                let done = match run {
                    Some(t) if t.end.is_some() => Some(t),
                    Some(t) if t.why.is_some() => Some(t),
                    Some(mut t) if alone => {
                        t.why = Some(why.clone());
                        Some(t)
                    }
                    None if alone => Some(TestRun {
                        why: Some(format!("no empezó: {why}")),
                        ..TestRun::default()
                    }),
                    // Cortada (o sin empezar, si ninguna empezó): otra vez, sola.
                    Some(_) => {
                        tries.insert(name.clone(), 1);
                        None
                    }
                    None if !any_started => {
                        tries.insert(name.clone(), 1);
                        None
                    }
                    None => None,
                };
                if let Some(t) = done {
                    pending.retain(|n| n != name);
                    results.insert(name.clone(), t);
                }
            }
        }
        results
    }

    /// Una ejecución del proceso de pruebas; lo que se supo de cada prueba
    /// que empezó y, si el proceso terminó mal, por qué.
    fn run_once(
        &self,
        exe: &Path,
        cwd: &Path,
        names: &[String],
        threads: usize,
        limit: &dyn Fn(&str) -> Duration,
    ) -> (BTreeMap<String, TestRun>, String) {
        let mut runs: BTreeMap<String, TestRun> = BTreeMap::new();
        static COUNT: AtomicUsize = AtomicUsize::new(0);
        let fifo = self.fifo_dir.join(format!(
            "canal-{}-{}",
            std::process::id(),
            COUNT.fetch_add(1, Ordering::Relaxed)
        ));
        let _ = std::fs::remove_file(&fifo);
        let made = Command::new("mkfifo")
            .arg("-m")
            .arg("600")
            .arg(&fifo)
            .status();
        if !made.is_ok_and(|s| s.success()) {
            return (runs, format!("no se pudo crear el FIFO {}", fifo.display()));
        }
        // Lectura y escritura (así abrirlo no espera al otro extremo), sin
        // bloquear (O_NONBLOCK).
        let mut options = OpenOptions::new();
        options.read(true).write(true);
        #[cfg(unix)]
        options.custom_flags(0o4000);
        let mut channel = match options.open(&fifo) {
            Ok(f) => f,
            Err(e) => return (runs, format!("{}: {e}", fifo.display())),
        };
        let mut args = vec![
            "--exact".to_string(),
            "--color".into(),
            "never".into(),
            format!("--test-threads={threads}"),
        ];
        args.extend(names.iter().cloned());
        let mut cmd = self.command(exe, cwd, &args, Some(&fifo));
        let mut child = match cmd.spawn() {
            Ok(c) => c,
            Err(e) => {
                let _ = std::fs::remove_file(&fifo);
                return (runs, format!("no se pudo ejecutar: {e}"));
            }
        };
        let mut started: HashMap<String, Instant> = HashMap::new();
        let mut buffer = Vec::new();
        let mut why = String::new();
        let total: Duration = names.iter().map(|n| limit(n)).sum();
        let begin = Instant::now();
        let mut last_tree = Instant::now();
        let status: Option<ExitStatus> = loop {
            read_channel(&mut channel, &mut buffer, &mut runs, &mut started);
            match child.try_wait() {
                Ok(Some(status)) => break Some(status),
                Ok(None) => {}
                Err(e) => {
                    why = e.to_string();
                    kill_tree(&mut child);
                    break None;
                }
            }
            // La memoria y los procesos de todo el árbol, antes que el tiempo.
            if last_tree.elapsed() > Duration::from_millis(40) {
                last_tree = Instant::now();
                let (rss, count) = tree_usage(child.id());
                let limit_bytes = self.limits.memory_mib << 20;
                if self.limits.memory_mib > 0 && rss > limit_bytes {
                    why = format!(
                        "usó más de {} MiB entre todos sus procesos",
                        self.limits.memory_mib
                    );
                    kill_tree(&mut child);
                    break None;
                }
                if count > self.limits.processes {
                    why = format!("lanzó más de {} procesos", self.limits.processes);
                    kill_tree(&mut child);
                    break None;
                }
            }
            // El tiempo de cada prueba que corre.
            let now = Instant::now();
            let mut running = 0;
            let mut hung = 0;
            for (name, t0) in &started {
                let run = runs.entry(name.clone()).or_default();
                if run.end.is_some() {
                    continue;
                }
                running += 1;
                if run.why.is_some() {
                    hung += 1;
                    continue;
                }
                let allowed = limit(name);
                if now - *t0 > allowed {
                    hung += 1;
                    run.elapsed = now - *t0;
                    run.why = Some(format!(
                        "se pasó de {:.1} s (¿un ciclo infinito?)",
                        allowed.as_secs_f64()
                    ));
                }
            }
            // Sólo quedan pruebas colgadas (o se acabó el tiempo de todas).
            if (running > 0 && hung == running) || now - begin > total + Duration::from_secs(5) {
                why = "se mató: sus pruebas se pasaron de tiempo".into();
                kill_tree(&mut child);
                break None;
            }
            std::thread::sleep(Duration::from_millis(5));
        };
        read_channel(&mut channel, &mut buffer, &mut runs, &mut started);
        drop(channel);
        let _ = std::fs::remove_file(&fifo);
        if let Some(status) = status {
            why = describe_exit(status);
        }
        // Lo que llevaba cada prueba que no terminó, y por qué.
        for (name, t0) in &started {
            let run = runs.entry(name.clone()).or_default();
            if run.end.is_none() && run.why.is_none() {
                run.elapsed = t0.elapsed();
            }
        }
        (runs, why)
    }
}

/// Cómo terminó el proceso de pruebas, en palabras.
fn describe_exit(status: ExitStatus) -> String {
    #[cfg(unix)]
    let signal = status.signal();
    #[cfg(not(unix))]
    let signal: Option<i32> = None;
    match (status.code(), signal) {
        (Some(0), _) => "el proceso terminó (con código 0) a media prueba (¿process::exit?)".into(),
        (Some(101), _) => "el proceso terminó con pruebas fallidas".into(),
        (Some(120), _) => "no se pudo abrir el canal con el calificador".into(),
        (Some(134), _) | (None, Some(6)) => {
            "el proceso abortó (¿sin memoria, o desbordó la pila?)".into()
        }
        (Some(c), _) if c > 128 && c < 160 => format!("terminó por la señal {}", c - 128),
        (Some(c), _) => format!("el proceso terminó con el código {c}"),
        (None, Some(sig)) => format!("terminó por la señal {sig}"),
        (None, None) => "terminó de forma desconocida".into(),
    }
}

/// Lee lo que haya en el canal y lo anota.
fn read_channel(
    channel: &mut File,
    buffer: &mut Vec<u8>,
    runs: &mut BTreeMap<String, TestRun>,
    started: &mut HashMap<String, Instant>,
) {
    let mut chunk = [0u8; 65536];
    loop {
        match channel.read(&mut chunk) {
            Ok(0) => break,
            Ok(n) => buffer.extend_from_slice(&chunk[..n]),
            Err(_) => break,
        }
        if buffer.len() > 64 << 20 {
            buffer.clear();
        }
    }
    while let Some(end) = buffer.iter().position(|b| *b == b'\n') {
        let line: Vec<u8> = buffer.drain(..=end).collect();
        let line = String::from_utf8_lossy(&line[..line.len() - 1]).into_owned();
        let fields: Vec<&str> = line.split('\t').collect();
        match fields.as_slice() {
            ["I", name] => {
                started.insert(name.to_string(), Instant::now());
                runs.entry(name.to_string()).or_default();
            }
            ["V", name, label, kind, tolerance, ok, expected, obtained] => {
                let run = runs.entry(name.to_string()).or_default();
                run.values.push(Value {
                    label: label.to_string(),
                    kind: kind.to_string(),
                    tolerance: tolerance
                        .split(',')
                        .filter_map(|t| t.parse().ok())
                        .collect(),
                    ok: *ok == "1",
                    expected: expected.to_string(),
                    obtained: obtained.to_string(),
                });
            }
            ["F", name, verdict, message] => {
                let run = runs.entry(name.to_string()).or_default();
                if run.end.is_none() && run.why.is_none() {
                    run.end = Some((*verdict == "ok", message.to_string()));
                    if let Some(t0) = started.get(*name) {
                        run.elapsed = t0.elapsed();
                    }
                }
            }
            _ => {}
        }
    }
}

/// La memoria residente (bytes) y el número de procesos del árbol que
/// empieza en `pid` (con los hijos de los hijos, por `/proc`).
fn tree_usage(pid: u32) -> (u64, usize) {
    let mut parent: HashMap<u32, u32> = HashMap::new();
    let Ok(dir) = std::fs::read_dir("/proc") else {
        return (0, 0);
    };
    for entry in dir.flatten() {
        let Some(p) = entry
            .file_name()
            .to_str()
            .and_then(|s| s.parse::<u32>().ok())
        else {
            continue;
        };
        let Ok(stat) = std::fs::read_to_string(format!("/proc/{p}/stat")) else {
            continue;
        };
        // pid (comm) estado ppid …: el nombre puede tener espacios y paréntesis.
        let Some(after) = stat.rfind(')').map(|i| &stat[i + 1..]) else {
            continue;
        };
        if let Some(ppid) = after.split_whitespace().nth(1).and_then(|s| s.parse().ok()) {
            parent.insert(p, ppid);
        }
    }
    let mut tree = vec![pid];
    let mut i = 0;
    while i < tree.len() {
        let p = tree[i];
        tree.extend(parent.iter().filter(|(_, pp)| **pp == p).map(|(c, _)| *c));
        i += 1;
    }
    let rss: u64 = tree
        .iter()
        .filter_map(|p| std::fs::read_to_string(format!("/proc/{p}/statm")).ok())
        .filter_map(|s| s.split_whitespace().nth(1)?.parse::<u64>().ok())
        .sum::<u64>()
        * 4096;
    (rss, tree.len())
}

/// Mata el grupo de procesos de `child` (y con él, bubblewrap y todo su
/// espacio de procesos).
fn kill_tree(child: &mut Child) {
    #[cfg(unix)]
    let _ = Command::new("kill")
        .args(["-s", "KILL", "--", &format!("-{}", child.id())])
        .stderr(Stdio::null())
        .status();
    let _ = child.kill();
    let _ = child.wait();
}

/// Una semilla nueva en cada calificación (de la que `std` usa para sus
/// tablas hash, que viene del sistema operativo).
fn fresh_seed() -> u64 {
    use std::hash::{BuildHasher, Hasher};
    let mut h = std::collections::hash_map::RandomState::new().build_hasher();
    h.write_u128(
        std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map_or(0, |d| d.as_nanos()),
    );
    h.finish() >> 1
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

/// Que `bwrap` esté instalado.
fn check_bwrap() -> Result<(), String> {
    let which = Command::new("bwrap")
        .arg("--version")
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status();
    if which.is_ok_and(|s| s.success()) {
        Ok(())
    } else {
        Err(
            "el calificador aísla las entregas con bubblewrap (`bwrap`), que no está instalado. \
             En Debian/Ubuntu: `apt-get install bubblewrap` (lo instala `.ci/run`); en Fedora: \
             `dnf install bubblewrap`. Sólo si confías en el código: --sin-aislar."
                .into(),
        )
    }
}

/// Los argumentos de `bwrap`: sin red, sin las carpetas personales ni el
/// repositorio del docente; el sistema, `readable` de sólo lectura,
/// `writable` escribibles, un `/tmp` vacío; `/proc` sólo con `proc` (al
/// compilar: rustc lo usa; al ejecutar las pruebas no hay `/proc`, así que el
/// código del estudiante no alcanza los descriptores del proceso).
pub fn bwrap_args(
    readable: &[PathBuf],
    writable: &[PathBuf],
    proc: bool,
) -> Result<Vec<String>, String> {
    check_bwrap()?;
    let mut args: Vec<String> = Vec::new();
    let mut push = |items: &[&str]| args.extend(items.iter().map(|s| s.to_string()));
    for dir in [
        "/usr",
        "/bin",
        "/sbin",
        "/lib",
        "/lib32",
        "/lib64",
        "/etc/ld.so.cache",
        "/etc/alternatives",
    ] {
        push(&["--ro-bind-try", dir, dir]);
    }
    push(&["--dev", "/dev", "--tmpfs", "/tmp"]);
    if proc {
        push(&["--proc", "/proc"]);
    }
    for dir in readable {
        let d = dir.display().to_string();
        push(&["--ro-bind", &d, &d]);
    }
    for dir in writable {
        std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
        let d = dir.display().to_string();
        push(&["--bind", &d, &d]);
    }
    push(&[
        "--unshare-all",
        "--die-with-parent",
        "--new-session",
        "--hostname",
        "calificador",
    ]);
    Ok(args)
}

/// La salida de un proceso.
#[derive(Debug, Default)]
pub struct Output {
    /// `None` si se pasó del tiempo y se mató.
    pub status: Option<ExitStatus>,
    pub stdout: String,
    pub stderr: String,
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
                kill_tree(&mut child);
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
