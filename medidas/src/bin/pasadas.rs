//! `cargo run --release -p medidas --bin pasadas -- ESCENA [PASADAS]`: la BVH
//! del tema 4.4 (`cuaderno`) y el mundo rápido (`rapido`) sobre los mismos
//! rayos, en pasadas **intercaladas** (cuaderno, rápido, cuaderno, …) en un
//! hilo, para compararlos en una máquina compartida: la carga de los otros
//! procesos cae sobre los dos por igual. Dos clases de rayos:
//! - los primarios, uno por píxel, en el orden de las filas;
//! - los de sombra, uno por choque y por luz puntual, como los traza
//!   `calculate_shadow` (desde `shadow_origin`, hasta la luz).
//!
//! Imprime, por mundo y clase, la mejor pasada en segundos de procesador
//! del hilo (`*_mrayos_cpu_s`), la mediana (`*_mediana_mrayos_cpu_s`) y
//! cuántos rayos chocaron o quedaron en sombra (iguales en los dos mundos).

use std::path::PathBuf;
use std::process::ExitCode;

use practica5_trazado::{Ray, World};
use practica6_luces::{LightType, calculate_shadow, shadow_origin};
use raytracer::FinalScene;

/// Los segundos de procesador del hilo que tarda `f`.
fn cpu_of(f: impl FnOnce()) -> f64 {
    medidas::timed(f).1
}

/// Los rayos primarios y de sombra de la escena, con el mundo `w`: cuántos
/// chocan (primarios) y cuántos no ven la luz (sombra).
fn primary(w: &dyn World, rays: &[Ray]) -> u64 {
    rays.iter()
        .map(|r| u64::from(w.closest_hit(&mut r.clone()).is_some()))
        .sum()
}

fn shadows(w: &dyn World, rays: &[(practica1_vector::Vector3, practica1_vector::Vector3)]) -> u64 {
    rays.iter()
        .map(|&(o, l)| u64::from(calculate_shadow(w, o, l) < 1.0))
        .sum()
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let Some(path) = args.first() else {
        eprintln!("uso: pasadas ESCENA [PASADAS]");
        return ExitCode::from(2);
    };
    let passes: usize = args.get(1).and_then(|s| s.parse().ok()).unwrap_or(5).max(1);
    let scene: FinalScene = match proyecto1::cli::load_file(&PathBuf::from(path)) {
        Ok(scene) => scene,
        Err(why) => {
            eprintln!("pasadas: error: {why}");
            return ExitCode::FAILURE;
        }
    };
    let notebook = tema4_estructuras::StructuredWorld::auto(tema1_mallas::MeshWorld::new(&scene));
    let fast = rapido::FastWorld::new(tema1_mallas::MeshWorld::new(&scene));
    let camera = &scene.camera;
    let rays: Vec<Ray> = medidas::primary_rays(camera).collect();
    // Los rayos de sombra salen de los choques del cuaderno.
    let mut shadow_rays = Vec::new();
    for r in &rays {
        let mut r = *r;
        if let Some(hit) = notebook.closest_hit(&mut r) {
            let origin = shadow_origin(&hit, -r.direction);
            for l in scene.lights.iter().filter(|l| l.kind == LightType::Point) {
                shadow_rays.push((origin, l.position));
            }
        }
    }
    let worlds: [(&str, &dyn World); 2] = [("cuaderno", &notebook), ("rapido", &fast)];
    let mut times = vec![(Vec::new(), Vec::new()); 2];
    let mut counts = [(0u64, 0u64); 2];
    for _ in 0..passes {
        for (k, (_, w)) in worlds.iter().enumerate() {
            let mut n = 0;
            times[k].0.push(cpu_of(|| n = primary(*w, &rays)));
            let mut s = 0;
            times[k].1.push(cpu_of(|| s = shadows(*w, &shadow_rays)));
            counts[k] = (n, s);
        }
    }
    println!("rayos={}", rays.len());
    println!("rayos_sombra={}", shadow_rays.len());
    for (k, (name, _)) in worlds.iter().enumerate() {
        let (p, s) = &times[k];
        let rate = |n: usize, t: f64| n as f64 / t / 1e6;
        let best = |v: &[f64]| v.iter().copied().fold(f64::INFINITY, f64::min);
        println!("{name}_choques={}", counts[k].0);
        println!("{name}_en_sombra={}", counts[k].1);
        println!("{name}_mrayos_cpu_s={:.3}", rate(rays.len(), best(p)));
        println!(
            "{name}_mediana_mrayos_cpu_s={:.3}",
            rate(rays.len(), median(p.clone()))
        );
        println!(
            "{name}_sombra_mrayos_cpu_s={:.3}",
            rate(shadow_rays.len(), best(s))
        );
        println!(
            "{name}_sombra_mediana_mrayos_cpu_s={:.3}",
            rate(shadow_rays.len(), median(s.clone()))
        );
    }
    let same = counts[0] == counts[1];
    println!("iguales={same}");
    if same {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    }
}
