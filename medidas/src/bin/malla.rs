//! `cargo run --release -p medidas --bin malla -- ESCENA [RAYOS]`: lectura,
//! construcción y rayos primarios con la BVH del tema 4.4, en un hilo; los
//! mismos rayos con el mundo rápido (`rapido`, que el programa final no
//! usa para las mallas) y con la CWBVH de obvhs
//! sobre los triángulos de las mallas (ver el README del *crate*). Con
//! `RAYOS`, escribe además los rayos para `medidas/embree.py` (en `f32`,
//! little-endian: el origen y después cada dirección).
//!
//! Cada rayos/s sale dos veces: con el reloj (`mrayos_s`) y con los
//! segundos de procesador del hilo (`mrayos_cpu_s`), que no cuentan lo que
//! el hilo esperó a otro proceso en una máquina compartida.

use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

use practica5_trazado::{Ray, World};
use raytracer::FinalScene;

fn main() -> ExitCode {
    let args: Vec<PathBuf> = std::env::args_os().skip(1).map(PathBuf::from).collect();
    let Some(path) = args.first() else {
        eprintln!("uso: malla ESCENA [RAYOS]");
        return ExitCode::from(2);
    };
    let start = Instant::now();
    let scene: FinalScene = match proyecto1::cli::load_file(path) {
        Ok(scene) => scene,
        Err(why) => {
            eprintln!("malla: error: {why}");
            return ExitCode::FAILURE;
        }
    };
    let read_s = start.elapsed().as_secs_f64();
    let start = Instant::now();
    // La BVH del tema 4.4 tal cual (el programa final usa ahora el mundo
    // rápido: se mide aparte, abajo).
    let world = tema2_texturas::Textured::new(
        tema4_estructuras::StructuredWorld::auto(tema1_mallas::MeshWorld::new(&scene)),
        &scene,
    );
    let build_s = start.elapsed().as_secs_f64();
    let camera = &scene.camera;
    let rays_of = |f: &mut dyn FnMut(Ray)| medidas::primary_rays(camera).for_each(f);
    let rays = (camera.width * camera.height) as u64;
    let mut hits = 0u64;
    let ours = medidas::timed(|| {
        rays_of(&mut |mut r| hits += u64::from(world.closest_hit(&mut r).is_some()))
    });
    // El pico de memoria del programa final, antes de construir lo demás.
    let peak = medidas::peak_memory_mib();

    if let Some(out) = args.get(1) {
        let mut bytes = Vec::with_capacity(12 * (rays as usize + 1));
        let mut put = |v: practica1_vector::Vector3| {
            for c in [v.x, v.y, v.z] {
                bytes.extend_from_slice(&(c as f32).to_le_bytes());
            }
        };
        put(camera.position);
        rays_of(&mut |r| put(r.direction));
        if let Err(why) = std::fs::write(out, bytes) {
            eprintln!("malla: {}: {why}", out.display());
            return ExitCode::FAILURE;
        }
    }

    // El mundo rápido sobre la misma escena: construcción, rayos por
    // segundo y, en uno de cada 16 rayos, si da exactamente el mismo choque
    // que el programa final.
    let start = Instant::now();
    let fast = rapido::FastWorld::new(tema1_mallas::MeshWorld::new(&scene));
    let fast_build_s = start.elapsed().as_secs_f64();
    let mut fast_hits = 0u64;
    let fast_t = medidas::timed(|| {
        rays_of(&mut |mut r| fast_hits += u64::from(fast.closest_hit(&mut r).is_some()))
    });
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
            .meshes()
            .flat_map(|m| (0..m.triangles.len()).map(move |i| m.vertices(i))),
    );
    let cast = |r: &Ray| peer.cast(r);
    let mut obvhs_hits = 0u64;
    let obvhs_t = medidas::timed(|| rays_of(&mut |r| obvhs_hits += u64::from(cast(&r).is_some())));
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
    let triangles: usize = scene.meshes().map(|m| m.triangles.len()).sum();
    let rate = |t: f64| rays as f64 / t / 1e6;
    println!("triangulos={}", triangles + scene.triangles().count());
    println!("lectura_s={read_s:.3}");
    println!("construccion_s={build_s:.3}");
    println!("rayos={rays}");
    println!("choques={hits}");
    println!("trazado_s={:.3}", ours.0);
    println!("mrayos_s={:.3}", rate(ours.0));
    println!("mrayos_cpu_s={:.3}", rate(ours.1));
    let pct = |same: u64, of: u64| 100.0 * same as f64 / of.max(1) as f64;
    for (prefix, build, found, (wall, cpu), equal, equal_key) in [
        (
            "rapido_",
            fast_build_s,
            fast_hits,
            fast_t,
            pct(fast_same, fast_compared),
            "rapido_iguales_pct",
        ),
        (
            "obvhs_",
            peer.build_s,
            obvhs_hits,
            obvhs_t,
            pct(same, compared),
            "iguales_pct",
        ),
    ] {
        println!("{prefix}construccion_s={build:.3}");
        println!("{prefix}choques={found}");
        println!("{prefix}mrayos_s={:.3}", rate(wall));
        println!("{prefix}mrayos_cpu_s={:.3}", rate(cpu));
        println!("{equal_key}={equal:.3}");
    }
    if let Some(mib) = peak {
        println!("pico_mib={mib:.0}");
    }
    ExitCode::SUCCESS
}
