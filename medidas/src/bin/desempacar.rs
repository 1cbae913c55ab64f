//! `cargo run --release -p medidas --bin desempacar -- ORIGEN.obj.gz DESTINO.obj`:
//! descomprime una malla (los dragones grandes vienen en gzip). No hace nada
//! si el destino ya existe.

use std::io::Read;
use std::process::ExitCode;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [from, to] = args.as_slice() else {
        eprintln!("uso: desempacar ORIGEN.obj.gz DESTINO.obj");
        return ExitCode::from(2);
    };
    if std::path::Path::new(to).exists() {
        return ExitCode::SUCCESS;
    }
    let result = std::fs::File::open(from).and_then(|file| {
        let mut text = Vec::new();
        flate2::read::GzDecoder::new(file).read_to_end(&mut text)?;
        let partial = format!("{to}.parcial");
        std::fs::write(&partial, text)?;
        std::fs::rename(&partial, to)
    });
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("desempacar: error: {from}: {e}");
            ExitCode::FAILURE
        }
    }
}
