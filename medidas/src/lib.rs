#![doc = include_str!("../README.md")]

use std::fmt::Write as _;

use practica1_vector::Vector3;
use practica2_color::{Color, Material};
use practica3_primitivas::Object;
use practica6_luces::LightType;
use raytracer::FinalScene;

/// El pico de memoria residente de este proceso, en MiB (`VmHWM` de
/// `/proc/self/status`), o `None` fuera de Linux.
pub fn peak_memory_mib() -> Option<f64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kib: f64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kib / 1024.0)
}

/// Cuánto difieren dos imágenes RGB de 8 bits del mismo tamaño: la raíz del
/// error cuadrático medio por canal, en niveles, y el porcentaje de píxeles
/// que difieren en más de 8 niveles en algún canal.
pub fn difference(a: &image::RgbImage, b: &image::RgbImage) -> (f64, f64) {
    let (mut sum, mut far) = (0.0f64, 0u64);
    for (p, q) in a.pixels().zip(b.pixels()) {
        let mut worst = 0;
        for k in 0..3 {
            let d = i32::from(p[k]) - i32::from(q[k]);
            sum += f64::from(d * d);
            worst = worst.max(d.abs());
        }
        far += u64::from(worst > 8);
    }
    let n = (u64::from(a.width()) * u64::from(a.height())).max(1);
    ((sum / (3 * n) as f64).sqrt(), 100.0 * far as f64 / n as f64)
}

/// Un número con seis decimales a lo más (la cámara sale de una tangente,
/// cuyo último bit puede cambiar de una plataforma a otra).
fn num(x: f64) -> String {
    let s = format!("{x:.6}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" { "0".into() } else { s.into() }
}

fn v(p: Vector3) -> String {
    format!("<{}, {}, {}>", num(p.x), num(p.y), num(p.z))
}

fn rgb(c: Color) -> String {
    format!("<{}, {}, {}>", num(c.r), num(c.g), num(c.b))
}

/// El `texture` y el `interior` de un material.
fn material(m: &Material) -> String {
    let mut s = format!(
        "texture {{ pigment {{ rgbt <{}, {}, {}, {}> }} finish {{ ambient 1 diffuse {} phong {} phong_size {} reflection {} }} }}",
        m.color.r, m.color.g, m.color.b, m.transmit, m.diffuse, m.specular, m.shininess, m.reflect
    );
    if m.transmit > 0.0 && m.ior > 0.0 {
        let _ = write!(s, " interior {{ ior {} }}", m.ior);
    }
    s
}

/// La escena `scene` en el lenguaje de escenas de POV-Ray 3.7 (ver
/// `src/bin/a_povray.rs`).
pub fn povray(scene: &FinalScene) -> String {
    let c = &scene.camera;
    let (w, h) = (c.width as f64, c.height as f64);
    let forward = c.look.normalize();
    let mut s =
        String::from("// Escrito por medidas/a_povray a partir de una escena del cuaderno.\n");
    let ambient = scene
        .lights
        .iter()
        .filter(|l| l.kind == LightType::Ambient)
        .fold(Color::BLACK, |a, l| a + l.color);
    let _ = writeln!(
        s,
        "global_settings {{ max_trace_level {} ambient_light rgb {} assumed_gamma 1 }}",
        scene.depth + 1,
        rgb(ambient)
    );
    // POV-Ray: rayo = direction + x·right + y·up con x, y en [−½, ½] e y
    // hacia arriba; `vver` de la tesis apunta hacia abajo en la imagen.
    let _ = writeln!(
        s,
        "camera {{ perspective location {} direction {} right {} up {} }}",
        v(c.position),
        v(forward * c.f1),
        v(c.vhor * w),
        v(c.vver * -h)
    );
    for l in scene.lights.iter().filter(|l| l.kind == LightType::Point) {
        let _ = writeln!(
            s,
            "light_source {{ {} color rgb {} }}",
            v(l.position),
            rgb(l.color)
        );
    }
    let mat = |i: usize| scene.materials.get(i).map(material).unwrap_or_default();
    for o in &scene.objects {
        match o {
            Object::Sphere(sp) => {
                let _ = writeln!(
                    s,
                    "sphere {{ {}, {} {} }}",
                    v(sp.center),
                    sp.radius,
                    mat(sp.material)
                );
            }
            Object::Plane(p) => {
                let _ = writeln!(
                    s,
                    "plane {{ {}, {} {} }}",
                    v(p.normal),
                    -p.distance,
                    mat(p.material)
                );
            }
        }
    }
    for t in scene.triangles() {
        let _ = writeln!(
            s,
            "triangle {{ {}, {}, {} {} }}",
            v(t.v0),
            v(t.v1),
            v(t.v2),
            mat(t.material)
        );
    }
    for m in scene.meshes() {
        let _ = writeln!(s, "mesh2 {{\n  vertex_vectors {{ {},", m.positions.len());
        for p in &m.positions {
            let _ = writeln!(s, "    {},", v(*p));
        }
        let _ = writeln!(s, "  }}\n  face_indices {{ {},", m.triangles.len());
        for [a, b, c] in &m.triangles {
            let _ = writeln!(s, "    <{a}, {b}, {c}>,");
        }
        let _ = writeln!(s, "  }}\n  {}\n}}", mat(m.material));
    }
    s
}

/// La CWBVH de la biblioteca obvhs sobre unos triángulos (en `f32`, con
/// sus triángulos en el orden de sus hojas, como en sus ejemplos): para
/// medirla al lado de la BVH del tema 4.4 con los mismos rayos.
pub struct Obvhs {
    bvh: obvhs::cwbvh::CwBvh,
    ordered: Vec<obvhs::triangle::Triangle>,
    /// Los segundos de la construcción (sin el paso de nuestros triángulos a
    /// los suyos).
    pub build_s: f64,
}

fn to_f32(v: Vector3) -> glam::Vec3A {
    glam::Vec3A::new(v.x as f32, v.y as f32, v.z as f32)
}

impl Obvhs {
    /// La CWBVH de esos triángulos, con la construcción `medium_build` en
    /// un hilo.
    pub fn build(triangles: impl Iterator<Item = [Vector3; 3]>) -> Obvhs {
        let tris: Vec<obvhs::triangle::Triangle> = triangles
            .map(|[a, b, c]| obvhs::triangle::Triangle {
                v0: to_f32(a),
                v1: to_f32(b),
                v2: to_f32(c),
            })
            .collect();
        let start = std::time::Instant::now();
        let bvh = obvhs::cwbvh::builder::build_cwbvh_from_tris(
            &tris,
            obvhs::BvhBuildParams::medium_build(),
            &mut std::time::Duration::default(),
        );
        let ordered = bvh
            .primitive_indices
            .iter()
            .map(|&i| tris[i as usize])
            .collect();
        Obvhs {
            bvh,
            ordered,
            build_s: start.elapsed().as_secs_f64(),
        }
    }

    /// Los bytes de sus nodos, sus índices y sus triángulos.
    pub fn memory_bytes(&self) -> usize {
        std::mem::size_of_val(self.bvh.nodes.as_slice())
            + self.bvh.primitive_indices.len() * 4
            + std::mem::size_of_val(self.ordered.as_slice())
    }

    /// La distancia del choque más cercano del rayo, si toca algo.
    pub fn cast(&self, r: &practica5_trazado::Ray) -> Option<f32> {
        let ray = obvhs::ray::Ray::new(to_f32(r.origin), to_f32(r.direction), 0.0, f32::INFINITY);
        let mut hit = obvhs::ray::RayHit::none();
        self.bvh
            .ray_traverse(ray, &mut hit, |ray, id| self.ordered[id].intersect(ray))
            .then_some(hit.t)
    }
}

/// Los segundos de procesador que lleva este hilo (el primer campo de
/// `/proc/thread-self/schedstat`, en nanosegundos), o `None` fuera de
/// Linux: en una máquina compartida no cuenta el tiempo que el hilo
/// esperó a que otro proceso soltara el núcleo.
pub fn thread_cpu_s() -> Option<f64> {
    let text = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    let ns: f64 = text.split_whitespace().next()?.parse().ok()?;
    Some(ns / 1e9)
}

/// Los segundos de reloj y de procesador de este hilo ([`thread_cpu_s`])
/// que tarda `f`.
pub fn timed(f: impl FnOnce()) -> (f64, f64) {
    let cpu = || thread_cpu_s().unwrap_or(f64::NAN);
    let (start, start_cpu) = (std::time::Instant::now(), cpu());
    f();
    (start.elapsed().as_secs_f64(), cpu() - start_cpu)
}

/// Los rayos primarios de la cámara, uno por píxel por su centro, en el
/// orden de las filas.
pub fn primary_rays(
    camera: &practica4_escena::Camera,
) -> impl Iterator<Item = practica5_trazado::Ray> + '_ {
    (0..camera.height).flat_map(move |y| {
        (0..camera.width).map(move |x| {
            let direction = camera.direction(x as f64 + 0.5, y as f64 + 0.5);
            practica5_trazado::Ray::from_unit(camera.position, direction)
        })
    })
}
