//! `cargo run --release -p medidas --bin malla -- ESCENA`: lectura,
//! construcción y rayos primarios del programa final, en un hilo (ver el
//! README del *crate*).

use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

use raytracer::{FinalScene, Ray, World, world};

fn main() -> ExitCode {
    let Some(path) = std::env::args_os().nth(1).map(PathBuf::from) else {
        eprintln!("uso: malla ESCENA");
        return ExitCode::from(2);
    };
    let start = Instant::now();
    let scene: FinalScene = match proyecto1::cli::load_file(&path) {
        Ok(scene) => scene,
        Err(why) => {
            eprintln!("malla: error: {why}");
            return ExitCode::FAILURE;
        }
    };
    let read_s = start.elapsed().as_secs_f64();
    let start = Instant::now();
    let world = world(&scene);
    let build_s = start.elapsed().as_secs_f64();
    let camera = &scene.camera;
    let (mut rays, mut hits) = (0u64, 0u64);
    let start = Instant::now();
    for y in 0..camera.height {
        for x in 0..camera.width {
            let direction = camera.direction(x as f64 + 0.5, y as f64 + 0.5);
            let mut ray = Ray::from_unit(camera.position, direction);
            rays += 1;
            hits += u64::from(world.closest_hit(&mut ray).is_some());
        }
    }
    let trace_s = start.elapsed().as_secs_f64();
    let triangles: usize = scene.meshes.iter().map(|m| m.triangles.len()).sum();
    println!("triangulos={}", triangles + scene.triangles.len());
    println!("lectura_s={read_s:.3}");
    println!("construccion_s={build_s:.3}");
    println!("rayos={rays}");
    println!("choques={hits}");
    println!("trazado_s={trace_s:.3}");
    println!("mrayos_s={:.3}", rays as f64 / trace_s / 1e6);
    if let Some(mib) = medidas::peak_memory_mib() {
        println!("pico_mib={mib:.0}");
    }
    ExitCode::SUCCESS
}
