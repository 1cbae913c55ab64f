//! `fiabilidad [CASOS] [--semilla S]`: prueba CASOS escenas mutadas (por
//! omisión 100 000) contra el lector y el trazador del programa final, y
//! guarda cada hallazgo en `target/fiabilidad/`.

use std::path::Path;
use std::process::ExitCode;
use std::time::{Duration, Instant};

use fiabilidad::{Outcome, Rng, check_case, line_pool, mutate_case};

/// Una entrada que tarda más que esto se informa como lenta.
const SLOW: Duration = Duration::from_secs(2);

fn main() -> ExitCode {
    let mut cases: u64 = 100_000;
    let mut seed: u64 = 2017;
    let mut args = std::env::args().skip(1);
    while let Some(arg) = args.next() {
        let number = |v: Option<String>| v.and_then(|v| v.parse::<u64>().ok());
        match arg.as_str() {
            "--semilla" => match number(args.next()) {
                Some(s) => seed = s,
                None => return usage("--semilla lleva un número"),
            },
            "-h" | "--help" => {
                println!(
                    "Uso: fiabilidad [CASOS] [--semilla S]\n\nPrueba CASOS escenas mutadas (100000 por omisión) contra el programa final:\nningún pánico, ningún error sin lugar, ningún píxel que no sea un número."
                );
                return ExitCode::SUCCESS;
            }
            other => match other.parse() {
                Ok(n) => cases = n,
                Err(_) => return usage(&format!("argumento desconocido «{other}»")),
            },
        }
    }
    // Los pánicos se cuentan como hallazgos; su mensaje no debe llenar la salida.
    std::panic::set_hook(Box::new(|_| {}));
    let pool = line_pool();
    let mut rng = Rng::new(seed);
    let start = Instant::now();
    let (mut rejected, mut refused, mut rendered, mut findings) = (0u64, 0u64, 0u64, 0u64);
    let out = Path::new(env!("CARGO_MANIFEST_DIR")).join("../target/fiabilidad");
    for case in 0..cases {
        let case_data = mutate_case(&mut rng, &pool);
        let text = &case_data.scene;
        let t = Instant::now();
        let outcome = check_case(&case_data);
        let slow = t.elapsed() > SLOW;
        let finding = match outcome {
            Ok(Outcome::Rejected) => {
                rejected += 1;
                None
            }
            Ok(Outcome::Refused) => {
                refused += 1;
                None
            }
            Ok(Outcome::Rendered) => {
                rendered += 1;
                None
            }
            Err(f) => Some(f.what),
        }
        .or_else(|| slow.then(|| format!("lenta: {:.1} s", t.elapsed().as_secs_f64())));
        if let Some(what) = finding {
            findings += 1;
            let _ = std::fs::create_dir_all(&out);
            let file = out.join(format!("hallazgo-{seed}-{case}.txt"));
            let _ = std::fs::write(&file, text);
            // Los archivos mutados del caso, al lado, con su nombre.
            let folder = out.join(format!("hallazgo-{seed}-{case}"));
            let _ = std::fs::create_dir_all(&folder);
            let _ = std::fs::write(folder.join("mutada.obj"), &case_data.obj);
            let _ = std::fs::write(folder.join("mutada.png"), &case_data.png);
            let _ = std::fs::write(folder.join("mutada.jpg"), &case_data.jpg);
            eprintln!(
                "hallazgo en el caso {case}: {what}\n  escena en {}",
                file.display()
            );
        }
    }
    let _ = std::fs::remove_dir_all(fiabilidad::data_dir());
    println!(
        "{cases} escenas mutadas (semilla {seed}) en {:.1} s: {rejected} rechazadas con un error, {refused} que el programa no empezaría, {rendered} renderizadas; {findings} hallazgos",
        start.elapsed().as_secs_f64()
    );
    if findings > 0 {
        eprintln!(
            "Copia cada hallazgo a fiabilidad/regresiones/ (las pruebas de regresión los leen todos) y corrige la causa."
        );
        ExitCode::FAILURE
    } else {
        ExitCode::SUCCESS
    }
}

fn usage(message: &str) -> ExitCode {
    eprintln!("fiabilidad: error: {message}\nUso: fiabilidad [CASOS] [--semilla S]");
    ExitCode::from(2)
}
