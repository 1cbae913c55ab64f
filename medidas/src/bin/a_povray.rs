//! `cargo run --release -p medidas --bin a_povray -- ESCENA SALIDA.pov`:
//! la misma escena en el lenguaje de POV-Ray, para medirlo al lado del
//! programa final (`cargo xtask rendimiento`).
//!
//! La cámara se escribe con sus vectores (`direction`, `right`, `up`), así
//! que los rayos primarios son los mismos que los del programa final. Los
//! materiales se traducen a `finish` de POV-Ray (`diffuse`, `phong`,
//! `reflection`, `interior { ior }`): la iluminación es parecida, no la
//! misma, y sirve para comparar la velocidad, no los píxeles.

use std::fmt::Write as _;
use std::path::PathBuf;
use std::process::ExitCode;

use raytracer::{Color, FinalScene, LightType, Material, Object, Vector3};

fn v(p: Vector3) -> String {
    format!("<{}, {}, {}>", p.x, p.y, p.z)
}

fn rgb(c: Color) -> String {
    format!("<{}, {}, {}>", c.r, c.g, c.b)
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

fn povray(scene: &FinalScene) -> String {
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
    for t in &scene.triangles {
        let _ = writeln!(
            s,
            "triangle {{ {}, {}, {} {} }}",
            v(t.v0),
            v(t.v1),
            v(t.v2),
            mat(t.material)
        );
    }
    for m in &scene.meshes {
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
