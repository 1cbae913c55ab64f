#![doc = include_str!("../README.md")]

use std::ops::Range;

/// Todo lo anterior, por su nombre: `raytracer::tema3_paralelo::Tile`.
pub use tema3_paralelo;
pub use tema3_paralelo::*;

/// La escena que lee el programa final: la del último tema del cuaderno.
pub type FinalScene = tema3_paralelo::Scene;

/// El mundo que recorre el programa final para una escena: sus objetos y
/// materiales, como [`World`].
pub type FinalWorld = practica4::Scene;

/// El mundo de `scene` (ver [`FinalWorld`]).
pub fn world(scene: &FinalScene) -> &FinalWorld {
    scene.world()
}

/// El trazador completo del programa final sobre `world`: Whitted con
/// sobremuestreo, en `threads` hilos.
pub fn tracer<'a>(
    scene: &'a FinalScene,
    world: &'a FinalWorld,
    threads: usize,
) -> Parallel<Oversampled<Whitted<'a, FinalWorld>>> {
    let lit = LitScene {
        world,
        lights: &scene.lights,
        camera: &scene.camera,
    };
    Parallel {
        inner: Oversampled {
            inner: Whitted::from_lit(lit, scene.depth),
            n: scene.oversampling,
        },
        threads,
        engine: Engine::Scoped,
    }
}

/// La prueba piloto del programa final sobre las filas `rows` (ver
/// [`estimate_work`]).
pub fn estimate(scene: &FinalScene, world: &FinalWorld, rows: Range<usize>) -> WorkEstimate {
    let lit = LitScene {
        world,
        lights: &scene.lights,
        camera: &scene.camera,
    };
    estimate_work(lit, scene.depth, scene.oversampling, rows)
}

/// La huella de lo que determina la imagen (ver [`scene_fingerprint`]).
pub fn fingerprint(scene: &FinalScene) -> u64 {
    scene_fingerprint(scene)
}
