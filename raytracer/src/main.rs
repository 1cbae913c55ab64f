//! `raytracer ESCENA [-o SALIDA] [--threads N] [--tile I/N]` y
//! `raytracer --unir SALIDA TROZO…`: el programa final del cuaderno.

use std::process::ExitCode;

fn main() -> ExitCode {
    raytracer::run::<raytracer::FinalScene>(
        "raytracer",
        "El raytracer del cuaderno: el de Whitted del Proyecto II, en paralelo (tema 4.3).",
    )
}
