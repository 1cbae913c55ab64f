//! `cargo run --release -p medidas --bin malla -- ESCENA`: lectura,
//! construcción y rayos primarios del programa final, en un hilo, y los
//! mismos rayos con la CWBVH de obvhs sobre los triángulos de las mallas
//! (ver el README del *crate*).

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
    // El pico de memoria del programa final, antes de construir lo de obvhs.
    let peak = medidas::peak_memory_mib();
    let rays_of = |f: &mut dyn FnMut(Ray)| {
        for y in 0..camera.height {
            for x in 0..camera.width {
                let direction = camera.direction(x as f64 + 0.5, y as f64 + 0.5);
                f(Ray::from_unit(camera.position, direction));
            }
        }
    };

    // El mundo rápido (issue 20) sobre la misma escena: construcción, rayos
    // por segundo y, en uno de cada 16 rayos, si da exactamente el mismo
    // choque que el programa final.
    let start = Instant::now();
    let fast = rapido::FastWorld::new(raytracer::MeshWorld::new(&scene));
    let fast_build_s = start.elapsed().as_secs_f64();
    let mut fast_hits = 0u64;
    let start = Instant::now();
    rays_of(&mut |mut r| fast_hits += u64::from(fast.closest_hit(&mut r).is_some()));
    let fast_s = start.elapsed().as_secs_f64();
    let (mut fast_same, mut fast_compared, mut k) = (0u64, 0u64, 0u64);
    rays_of(&mut |r| {
        k += 1;
        if k % 16 != 0 {
            return;
        }
        fast_compared += 1;
        let (mut a, mut b) = (r, r);
        fast_same += u64::from(world.closest_hit(&mut a) == fast.closest_hit(&mut b) && a == b);
    });

    // obvhs sobre los triángulos de las mallas (sin esferas ni planos), con
    // los mismos rayos: construcción (sin el paso de nuestros triángulos a
    // los suyos), rayos por segundo y cuántos rayos dan lo mismo.
    let peer = medidas::Obvhs::build(
        scene
            .meshes
            .iter()
            .flat_map(|m| (0..m.triangles.len()).map(move |i| m.vertices(i))),
    );
    let obvhs_build_s = peer.build_s;
    let cast = |r: &Ray| peer.cast(r);
    let mut obvhs_hits = 0u64;
    let start = Instant::now();
    rays_of(&mut |r| obvhs_hits += u64::from(cast(&r).is_some()));
    let obvhs_s = start.elapsed().as_secs_f64();
    let (mut same, mut compared) = (0u64, 0u64);
    let mut k = 0u64;
    rays_of(&mut |r| {
        k += 1;
        if k % 16 != 0 {
            return;
        }
        compared += 1;
        let mut mine = r;
        let ours = world.closest_hit(&mut mine).map(|h| h.distance);
        same += u64::from(match (ours, cast(&r)) {
            (None, None) => true,
            (Some(a), Some(b)) => (a - f64::from(b)).abs() <= 1e-4 * a,
            _ => false,
        });
    });
    let triangles: usize = scene.meshes.iter().map(|m| m.triangles.len()).sum();
    println!("triangulos={}", triangles + scene.triangles.len());
    println!("lectura_s={read_s:.3}");
    println!("construccion_s={build_s:.3}");
    println!("rayos={rays}");
    println!("choques={hits}");
    println!("trazado_s={trace_s:.3}");
    println!("mrayos_s={:.3}", rays as f64 / trace_s / 1e6);
    println!("rapido_construccion_s={fast_build_s:.3}");
    println!("rapido_choques={fast_hits}");
    println!("rapido_mrayos_s={:.3}", rays as f64 / fast_s / 1e6);
    println!(
        "rapido_iguales_pct={:.3}",
        100.0 * fast_same as f64 / fast_compared.max(1) as f64
    );
    println!("obvhs_construccion_s={obvhs_build_s:.3}");
    println!("obvhs_choques={obvhs_hits}");
    println!("obvhs_mrayos_s={:.3}", rays as f64 / obvhs_s / 1e6);
    println!(
        "iguales_pct={:.3}",
        100.0 * same as f64 / compared.max(1) as f64
    );
    if let Some(mib) = peak {
        println!("pico_mib={mib:.0}");
    }
    ExitCode::SUCCESS
}
