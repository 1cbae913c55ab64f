//! `cargo run --release -p medidas --bin comparar -- A.png B.png`: cuánto
//! difieren dos imágenes del mismo tamaño, en niveles de 8 bits: la raíz del
//! error cuadrático medio (RMSE) y qué fracción de los píxeles difiere en
//! más de 8 niveles en algún canal.

use std::process::ExitCode;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [a, b] = args.as_slice() else {
        eprintln!("uso: comparar A.png B.png");
        return ExitCode::from(2);
    };
    let open = |p: &str| image::open(p).map(|i| i.to_rgb8());
    let (a, b) = match (open(a), open(b)) {
        (Ok(a), Ok(b)) if a.dimensions() == b.dimensions() => (a, b),
        (Ok(_), Ok(_)) => {
            eprintln!("comparar: error: las imágenes no tienen el mismo tamaño");
            return ExitCode::FAILURE;
        }
        (Err(e), _) | (_, Err(e)) => {
            eprintln!("comparar: error: {e}");
            return ExitCode::FAILURE;
        }
    };
    let (rmse, far) = medidas::difference(&a, &b);
    println!("rmse={rmse:.3}");
    println!("lejanos_pct={far:.3}");
    ExitCode::SUCCESS
}
