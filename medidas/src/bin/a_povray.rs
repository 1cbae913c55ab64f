//! `cargo run --release -p medidas --bin a_povray -- ESCENA SALIDA.pov`:
//! la misma escena en el lenguaje de POV-Ray, para medirlo al lado del
//! programa final (`cargo xtask rendimiento`).
//!
//! La cámara se escribe con sus vectores (`direction`, `right`, `up`), así
//! que los rayos primarios son los mismos que los del programa final. Los
//! materiales se traducen a `finish` de POV-Ray (`diffuse`, `phong`,
//! `reflection`, `interior { ior }`): la iluminación es parecida, no la
//! misma, y sirve para comparar la velocidad, no los píxeles.

use std::path::PathBuf;
use std::process::ExitCode;

use medidas::povray;
use raytracer::FinalScene;

fn main() -> ExitCode {
    let args: Vec<PathBuf> = std::env::args_os().skip(1).map(PathBuf::from).collect();
    let [scene, out] = args.as_slice() else {
        eprintln!("uso: a_povray ESCENA SALIDA.pov");
        return ExitCode::from(2);
    };
    let loaded: FinalScene = match proyecto1::cli::load_file(scene) {
        Ok(s) => s,
        Err(why) => {
            eprintln!("a_povray: error: {why}");
            return ExitCode::FAILURE;
        }
    };
    if let Err(e) = std::fs::write(out, povray(&loaded)) {
        eprintln!("a_povray: error: {}: {e}", out.display());
        return ExitCode::FAILURE;
    }
    ExitCode::SUCCESS
}
