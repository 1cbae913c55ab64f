//! El canal con el calificador.
//!
//! Al calificar (`cargo xtask calificar`), el proceso de pruebas recibe un
//! canal en el descriptor que nombra la variable `APOYO_CANAL`. Antes de que
//! corra el cuerpo de la primera prueba, este módulo lo toma (lo duplica con
//! `FD_CLOEXEC` y cierra el original): desde ese momento ningún código del
//! estudiante puede escribir en él, porque Rust seguro no abre descriptores
//! por número, el entorno aislado no tiene `/proc`, y los procesos hijos ya
//! no lo heredan. Por el canal van, una por línea:
//!
//! - `I\tprueba`: empieza una prueba (de [`prueba`], el `#[test]` de `apoyo`);
//! - `V\tprueba\tfila\tclase\ttolerancias\tbien\tesperado\tobtenido`: una
//!   comparación de [`crate::check::Row`] o de [`crate::golden`];
//! - `F\tprueba\tok|fallo\tmensaje`: la prueba terminó (si el proceso termina
//!   antes, no hay línea `F` y la prueba no cuenta).
//!
//! El calificador no cree el veredicto de este proceso: vuelve a comparar lo
//! obtenido con lo que registró la solución para la misma fila, con sus
//! tolerancias. Sin `APOYO_CANAL` (con `cargo test`) no se registra nada.

use std::cell::RefCell;
use std::fs::File;
use std::io::Write;
use std::sync::{Mutex, Once, OnceLock};

static CANAL: OnceLock<Option<Mutex<File>>> = OnceLock::new();

thread_local! {
    static CURRENT: RefCell<Option<&'static str>> = const { RefCell::new(None) };
}

/// Toma el canal la primera vez (ver el módulo).
fn canal() -> Option<&'static Mutex<File>> {
    CANAL
        .get_or_init(|| {
            let fd: i32 = std::env::var("APOYO_CANAL").ok()?.parse().ok()?;
            if fd < 3 {
                return None;
            }
            open(fd).map(Mutex::new)
        })
        .as_ref()
}

/// El descriptor `fd`, duplicado con `FD_CLOEXEC`; el original se cierra.
#[allow(unsafe_code)]
fn open(fd: i32) -> Option<File> {
    use std::os::fd::FromRawFd;
    // SAFETY: el calificador abre `fd` para este proceso y nada más en él lo
    // usa: el código de las pruebas no corre antes de esta llamada.
    let original = unsafe { File::from_raw_fd(fd) };
    match original.try_clone() {
        Ok(copy) => {
            drop(original);
            Some(copy)
        }
        // No está abierto (un proceso que lanzó una prueba hereda la variable,
        // no el descriptor): no se cierra lo que no es de nadie.
        Err(_) => {
            std::mem::forget(original);
            None
        }
    }
}

/// Quita tabuladores y saltos de línea (el formato es de una línea).
fn clean(text: &str) -> String {
    let mut out: String = text
        .chars()
        .map(|c| {
            if c == '\t' || c == '\n' || c == '\r' {
                ' '
            } else {
                c
            }
        })
        .collect();
    if out.len() > 2000 {
        let mut end = 2000;
        while !out.is_char_boundary(end) {
            end -= 1;
        }
        out.truncate(end);
        out.push('…');
    }
    out
}

fn send(line: String) {
    if let Some(canal) = canal() {
        let mut file = canal.lock().unwrap_or_else(|e| e.into_inner());
        let _ = file.write_all(line.as_bytes());
    }
}

/// Registra una comparación de la prueba que corre en este hilo.
pub fn valor(label: &str, kind: &str, tolerance: &[f64], ok: bool, expected: &str, obtained: &str) {
    if canal().is_none() {
        return;
    }
    let test = CURRENT.with(|c| *c.borrow()).unwrap_or("?");
    let tolerance: Vec<String> = tolerance.iter().map(|t| format!("{t:?}")).collect();
    send(format!(
        "V\t{test}\t{}\t{kind}\t{}\t{}\t{}\t{}\n",
        clean(label),
        tolerance.join(","),
        u8::from(ok),
        clean(expected),
        clean(obtained)
    ));
}

/// Lo que devuelve una prueba: `()` o un `Result`.
pub trait Outcome {
    /// Si la prueba pasó.
    fn passed(&self) -> bool;
}

impl Outcome for () {
    fn passed(&self) -> bool {
        true
    }
}

impl<E> Outcome for Result<(), E> {
    fn passed(&self) -> bool {
        self.is_ok()
    }
}

/// El texto de un pánico.
fn payload_text(payload: &(dyn std::any::Any + Send)) -> String {
    payload
        .downcast_ref::<String>()
        .cloned()
        .or_else(|| payload.downcast_ref::<&str>().map(|s| s.to_string()))
        .unwrap_or_else(|| "(pánico sin mensaje)".to_string())
}

/// El cuerpo de una prueba: avisa al calificador que empieza y cómo termina,
/// y dice en español por qué falló una ley de `proptest`.
pub fn prueba<R: Outcome>(name: &'static str, body: impl FnOnce() -> R) -> R {
    static HOOK: Once = Once::new();
    HOOK.call_once(quiet_proptest_hook);
    // Sin nombre de crate, como lo lista libtest.
    let name = name.split_once("::").map_or(name, |(_, rest)| rest);
    let canal = canal().is_some();
    if canal {
        send(format!("I\t{name}\n"));
    }
    CURRENT.with(|c| *c.borrow_mut() = Some(name));
    let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(body));
    CURRENT.with(|c| *c.borrow_mut() = None);
    match result {
        Ok(value) => {
            if canal {
                let verdict = if value.passed() { "ok" } else { "fallo" };
                send(format!("F\t{name}\t{verdict}\t\n"));
            }
            value
        }
        Err(payload) => {
            let text = payload_text(&*payload);
            let spanish = crate::leyes::en_espanol(name, &text);
            if canal {
                let shown = spanish.as_deref().unwrap_or(&text);
                send(format!("F\t{name}\tfallo\t{}\n", clean(shown)));
            }
            match spanish {
                Some(text) => panic!("{text}"),
                None => std::panic::resume_unwind(payload),
            }
        }
    }
}

/// Un pánico en una línea, `archivo:línea: mensaje` (sin el «thread … panicked
/// at» ni la nota sobre `RUST_BACKTRACE` de cada prueba: libtest ya dice cuál
/// falló), salvo el mensaje en inglés con que `proptest` termina una ley que
/// falla, que [`prueba`] vuelve a lanzar en español. Con `RUST_BACKTRACE`, el
/// gancho de siempre.
fn quiet_proptest_hook() {
    let previous = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        let text = payload_text(info.payload());
        if text.starts_with("Test failed: ") {
            return;
        }
        if std::env::var_os("RUST_BACKTRACE").is_some_and(|v| v != "0") {
            previous(info);
            return;
        }
        match info.location() {
            Some(at) => eprintln!("{}:{}: {text}", at.file(), at.line()),
            None => eprintln!("{text}"),
        }
    }));
}
