#![doc = include_str!("../README.md")]

use std::ops::Range;

use practica2_color::Color;
use practica4_escena::Camera;
use practica5_trazado::{Ray, Raytracer};
use practica6_luces::LitScene;
use practica8_reflexion::Whitted;
use practica9_oversampling::Oversampled;
use rapido::CompiledScene;
use tema1_mallas::MeshWorld;
use tema2_texturas::{Texture, Textured};
use tema3_paralelo::{Engine, Parallel, WorkEstimate, estimate_work, scene_fingerprint};
use tema4_estructuras::{Structure, StructuredWorld};

pub mod entrada;
mod program;
pub use program::run;

/// La escena que lee el programa final: la del último tema del cuaderno.
pub type FinalScene = tema2_texturas::Scene;

/// El mundo que recorre el programa final para una escena: esferas, planos,
/// triángulos y mallas, como [`World`](practica5_trazado::World), con la
/// estructura de datos que conviene a la escena (tema 4.4) y sus texturas
/// ([`Textured`], tema 4.2).
pub type FinalWorld<'a> = Textured<'a, StructuredWorld<'a>>;

/// El mundo de `scene` (ver [`FinalWorld`]): sin estructura si tiene pocas
/// primitivas acotadas (las cinco de la tesis se prueban todas), con una BVH
/// desde [`tema4_estructuras::BVH_THRESHOLD`] (una malla, muchas esferas).
/// Los planos, que no tienen caja, se prueban siempre, fuera del árbol. La
/// estructura no cambia la imagen: da exactamente los choques de la fuerza
/// bruta.
pub fn world(scene: &FinalScene) -> FinalWorld<'_> {
    Textured::new(StructuredWorld::auto(MeshWorld::new(scene)), scene)
}

/// El trazador del programa final: Whitted con sobremuestreo sobre el
/// [`FinalWorld`] de la escena o, si la escena sólo tiene lo de la tesis
/// (esferas, planos, luces, sin mallas ni texturas), la misma escena
/// compilada para la máquina ([`CompiledScene`], del *crate* `rapido`),
/// que da los mismos colores bit por bit con menos trabajo por muestra.
#[derive(Debug)]
pub enum FinalTracer<'a> {
    /// La escena de la tesis compilada.
    Compiled(Box<CompiledScene>),
    /// El camino general: cualquier escena, sobre su mundo.
    General(Oversampled<Whitted<'a, FinalWorld<'a>>>),
}

impl Raytracer for FinalTracer<'_> {
    fn camera(&self) -> &Camera {
        match self {
            FinalTracer::Compiled(c) => c.camera(),
            FinalTracer::General(g) => g.camera(),
        }
    }

    fn trace(&self, ray: &mut Ray, depth: u32) -> Color {
        match self {
            FinalTracer::Compiled(c) => c.trace(ray, depth),
            FinalTracer::General(g) => g.trace(ray, depth),
        }
    }

    fn render_pixel(&self, x: usize, y: usize) -> Color {
        match self {
            FinalTracer::Compiled(c) => c.render_pixel(x, y),
            FinalTracer::General(g) => g.render_pixel(x, y),
        }
    }

    fn render_line(&self, y: usize, row: &mut [Color]) {
        match self {
            FinalTracer::Compiled(c) => c.render_line(y, row),
            FinalTracer::General(g) => g.render_line(y, row),
        }
    }
}

/// El trazador completo del programa final sobre `world`: Whitted con
/// sobremuestreo, en `threads` hilos. Si `world` no usa estructura de
/// datos y la escena sólo tiene lo de la tesis, va por la escena compilada
/// ([`FinalTracer::Compiled`]): la misma imagen, bit por bit.
pub fn tracer<'a>(
    scene: &'a FinalScene,
    world: &'a FinalWorld<'a>,
    threads: usize,
) -> Parallel<FinalTracer<'a>> {
    let compiled = (world.inner.structure() == Structure::None)
        .then(|| CompiledScene::compile(scene))
        .flatten();
    let inner = match compiled {
        Some(c) => FinalTracer::Compiled(Box::new(c)),
        None => FinalTracer::General(Oversampled::over_world(world, scene)),
    };
    Parallel {
        inner,
        threads,
        engine: Engine::Scoped,
    }
}

/// La prueba piloto del programa final sobre las filas `rows` (ver
/// [`estimate_work`]).
pub fn estimate(scene: &FinalScene, world: &FinalWorld<'_>, rows: Range<usize>) -> WorkEstimate {
    let lit = LitScene {
        world,
        lights: &scene.lights,
        camera: &scene.camera,
    };
    estimate_work(lit, scene.depth, scene.oversampling, rows)
}

/// La huella de lo que determina la imagen: la de [`scene_fingerprint`]
/// (cámara, materiales, esferas y planos, luces, `depth`, `oversampling`),
/// la descripción de cada objeto añadido en su orden
/// ([`SceneObject::describe`](tema1_mallas::SceneObject::describe): un
/// objeto de cualquier crate entra solo, porque describirse es parte del
/// rasgo) y las texturas. No
/// entra lo que no cambia la imagen: comentarios, espacios, cómo se
/// escribió un número, el nombre de un archivo.
pub fn fingerprint(scene: &FinalScene) -> u64 {
    let mut hash = scene_fingerprint(scene);
    let mut mix = |value: f64| {
        hash = (hash ^ value.to_bits()).wrapping_mul(0x0000_0100_0000_01b3);
    };
    for object in scene.shapes.iter() {
        object.kind().bytes().for_each(|b| mix(f64::from(b)));
        object.describe(&mut mix);
    }
    // Las texturas: su descripción, y los texels de cada imagen.
    for (material, texture) in &scene.textures {
        mix(*material as f64);
        if let Texture::Image { image, .. } = texture {
            for c in &image.levels[0].texels {
                [c.r, c.g, c.b].into_iter().for_each(&mut mix);
            }
        }
        let text = match texture {
            Texture::Image {
                filter,
                wrap,
                scale,
                ..
            } => format!("{filter:?} {wrap:?} {scale:?}"),
            other => format!("{other:?}"),
        };
        text.bytes().for_each(|b| mix(f64::from(b)));
    }
    hash
}
