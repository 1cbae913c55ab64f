//! `cargo run --release -p medidas --bin estructuras -- [MALLA.obj[.gz] …]`
//!
//! La gráfica «Estructuras: tiempo contra primitivas» del libro: para cada
//! escena (las de la tesis, la sphereflake de Haines de niveles 1 a 5, la
//! tetera, el conejo y el dragón de `tema1-mallas/datos/`, y las mallas que
//! se den en la línea de órdenes) y cada estructura (ninguna, el octree de
//! la tesis, la BVH, el árbol k-d con SAH), el tiempo de construcción, la
//! memoria de la estructura y los rayos primarios por segundo en un hilo
//! (sólo `closest_hit`). En las mallas, además, la BVH de una biblioteca:
//! la CWBVH de [`obvhs`] (ocho hijos por nodo, comprimida, prueba de nodos
//! con SIMD, en `f32`), construida con `medium_build` y recorrida con los
//! mismos rayos; sus distancias se comparan con las nuestras. Escribe
//! `docs/libro/estructuras/datos.csv`, `obvhs.csv` y `grafica.svg`.
//!
//! Cada medición recorre los 65 536 rayos una y otra vez durante un tiempo
//! fijo y da la pasada más rápida (la que menos sufrió lo que corra en los
//! otros núcleos): 1 s la BVH, el árbol k-d y obvhs; 0.3 s la fuerza bruta y
//! el octree, que con 10⁵ primitivas no terminan ni una pasada (sin
//! estructura, un rayo tarda milisegundos) y se miden con los rayos que
//! quepan, al menos 16.

use std::fmt::Write as _;
use std::io::Read;
use std::path::{Path, PathBuf};
use std::time::Instant;

use tema4_estructuras::{
    Mesh, MeshWorld, Object, Placement, Ray, Scene, Shapes, Sphere, Structure, StructuredWorld,
    Vector3, World, bounded_count, load_obj, parse_scene, practica4,
};

/// Rayos por escena: una rejilla de `SIDE × SIDE` desde la cámara.
const SIDE: usize = 256;

struct Row {
    scene: String,
    primitives: usize,
    structure: &'static str,
    build_s: f64,
    memory_mb: f64,
    mrays: f64,
}

/// La sphereflake de Haines (SPD, `balls`) de nivel `level`: una esfera y,
/// alrededor de cada una, nueve de un tercio del radio, recursivamente.
fn sphereflake(level: usize) -> Vec<Object> {
    fn grow(out: &mut Vec<Object>, c: Vector3, r: f64, up: Vector3, level: usize) {
        out.push(Object::Sphere(
            Sphere::new(0, c, r).expect("radio positivo"),
        ));
        if level == 0 {
            return;
        }
        let (a, b) = basis(up);
        let child = r / 3.0;
        for k in 0..9 {
            let (theta, phi): (f64, f64) = if k < 6 {
                (std::f64::consts::TAU * k as f64 / 6.0, 0.3)
            } else {
                (std::f64::consts::TAU * (k as f64 + 0.25) / 3.0, 1.1)
            };
            let dir = (a * theta.cos() + b * theta.sin()) * phi.cos() + up * phi.sin();
            grow(out, c + dir * (r + child), child, dir, level - 1);
        }
    }
    let mut out = Vec::new();
    grow(&mut out, Vector3::ZERO, 1.0, Vector3::Z, level);
    out
}

fn basis(n: Vector3) -> (Vector3, Vector3) {
    let t = if n.x.abs() < 0.9 {
        Vector3::X
    } else {
        Vector3::Y
    };
    let a = n.cross(t).normalize();
    (a, n.cross(a))
}

fn unpack(path: &Path, work: &Path) -> PathBuf {
    if path.extension().is_some_and(|e| e == "gz") {
        let out = work.join(path.file_stem().expect("nombre"));
        if !out.exists() {
            let file =
                std::fs::File::open(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
            let mut text = Vec::new();
            flate2::read::GzDecoder::new(file)
                .read_to_end(&mut text)
                .expect("gzip válido");
            std::fs::write(&out, text).expect("se puede escribir");
        }
        out
    } else {
        path.to_path_buf()
    }
}

/// Rayos primarios: una rejilla de píxeles desde un ojo que mira el centro
/// de la caja `(lo, hi)` a 2.2 tamaños, en diagonal.
fn camera_rays(lo: Vector3, hi: Vector3) -> Vec<Ray> {
    let centre = lo * 0.5 + hi * 0.5;
    let size = (hi - lo).max_abs();
    let back = Vector3::new(0.45, -0.75, 0.5).normalize();
    let eye = centre + back * (2.2 * size);
    let w = (centre - eye).normalize();
    let (u, v) = basis(w);
    let mut rays = Vec::with_capacity(SIDE * SIDE);
    for j in 0..SIDE {
        for i in 0..SIDE {
            let x = (i as f64 + 0.5) / SIDE as f64 - 0.5;
            let y = (j as f64 + 0.5) / SIDE as f64 - 0.5;
            rays.push(Ray::new(eye, w + u * (0.7 * x) + v * (0.7 * y)));
        }
    }
    rays
}

/// Millones de rayos por segundo de `world` con los rayos `rays` (ver
/// [`rate`]).
fn trace_rate(world: &dyn World, rays: &[Ray], budget: f64) -> f64 {
    rate(rays, budget, |r| {
        let mut r = *r;
        world.closest_hit(&mut r).is_some()
    })
}

/// Millones de rayos por segundo de `cast` (que dice si el rayo chocó): se
/// recorren los rayos una y otra vez durante `budget` segundos (al menos
/// 16 rayos) y se da la pasada más rápida. Con el otro núcleo ocupado, la
/// mejor pasada es la que menos interrupciones sufrió; una estructura lenta
/// (la fuerza bruta) no termina ni una pasada y se mide con los rayos que
/// quepan.
fn rate(rays: &[Ray], budget: f64, mut cast: impl FnMut(&Ray) -> bool) -> f64 {
    let start = Instant::now();
    let mut best = 0.0f64;
    let mut hits = 0usize;
    loop {
        let pass = Instant::now();
        let mut n = 0;
        // En un orden que recorre toda la imagen (7919 es primo con 2¹⁶):
        // una medición cortada por tiempo no ve sólo las filas de arriba.
        for k in 0..rays.len() {
            hits += usize::from(cast(&rays[(k * 7919) % rays.len()]));
            n += 1;
            if n >= 16 && start.elapsed().as_secs_f64() > budget {
                break;
            }
        }
        best = best.max(n as f64 / pass.elapsed().as_secs_f64() / 1e6);
        if start.elapsed().as_secs_f64() > budget {
            break;
        }
    }
    std::hint::black_box(hits);
    best
}

fn print_row(row: &Row) {
    println!(
        "{:<28} {:>8} {:<13} construcción {:>9.4} s  memoria {:>8.2} MB  {:>8.4} M rayos/s",
        row.scene, row.primitives, row.structure, row.build_s, row.memory_mb, row.mrays
    );
}

fn measure(name: &str, brute: MeshWorld<'_>, rays: &[Ray], rows: &mut Vec<Row>) {
    let primitives = bounded_count(&brute);
    let structures = [
        Structure::None,
        Structure::Octree(None),
        Structure::Bvh,
        Structure::KdTree,
    ];
    for structure in structures {
        let start = Instant::now();
        let world = StructuredWorld::new(brute, structure);
        let build_s = start.elapsed().as_secs_f64();
        let budget = if matches!(structure, Structure::Bvh | Structure::KdTree) {
            FAST_BUDGET
        } else {
            0.3
        };
        let mrays = trace_rate(&world, rays, budget);
        let row = Row {
            scene: name.to_string(),
            primitives,
            structure: structure.name(),
            build_s,
            memory_mb: world.memory_bytes() as f64 / 1e6,
            mrays,
        };
        print_row(&row);
        rows.push(row);
    }
}

/// Los segundos de rayos de las estructuras rápidas (BVH, árbol k-d, obvhs).
const FAST_BUDGET: f64 = 1.0;

/// El nombre de la serie de obvhs.
const OBVHS: &str = "obvhs (CWBVH)";

/// Cuántos rayos de la malla dan lo mismo con obvhs y con nuestra BVH.
struct Agreement {
    scene: String,
    compared: usize,
    /// Los dos fallan, o los dos chocan a distancias que difieren en menos
    /// de 10⁻⁴ relativo (obvhs calcula en `f32`).
    agree: usize,
    /// Uno choca y el otro no.
    hit_mismatch: usize,
    /// La diferencia relativa de distancia más grande entre los que chocan.
    max_relative: f64,
}

/// La CWBVH de obvhs sobre la malla `mesh`: construcción (sin contar el
/// paso de nuestros triángulos a los suyos), rayos por segundo con los
/// mismos rayos `rays` en un hilo, y la comparación con la distancia de
/// `ours` (nuestra BVH) en una muestra de rayos.
fn measure_obvhs(
    name: &str,
    mesh: &Mesh,
    rays: &[Ray],
    ours: &dyn World,
    rows: &mut Vec<Row>,
    agreements: &mut Vec<Agreement>,
) {
    let peer = medidas::Obvhs::build((0..mesh.triangles.len()).map(|i| mesh.vertices(i)));
    let build_s = peer.build_s;
    let memory = peer.memory_bytes();
    let cast = |r: &Ray| peer.cast(r);
    // La misma medición que `trace_rate`, con el mismo tiempo.
    let mrays = rate(rays, FAST_BUDGET, |r| cast(r).is_some());
    let row = Row {
        scene: name.to_string(),
        primitives: mesh.triangles.len(),
        structure: OBVHS,
        build_s,
        memory_mb: memory as f64 / 1e6,
        mrays,
    };
    print_row(&row);
    rows.push(row);
    // La comparación: uno de cada cuatro rayos de la imagen.
    let mut a = Agreement {
        scene: name.to_string(),
        compared: 0,
        agree: 0,
        hit_mismatch: 0,
        max_relative: 0.0,
    };
    for r in rays.iter().step_by(4) {
        let mut mine = *r;
        let t_ours = ours.closest_hit(&mut mine).map(|h| h.distance);
        a.compared += 1;
        match (t_ours, cast(r)) {
            (None, None) => a.agree += 1,
            (Some(x), Some(y)) => {
                let rel = (x - f64::from(y)).abs() / x;
                a.max_relative = a.max_relative.max(rel);
                a.agree += usize::from(rel < 1e-4);
            }
            _ => a.hit_mismatch += 1,
        }
    }
    println!(
        "{:<28} obvhs y nuestra BVH: {} de {} rayos iguales, {} chocan sólo en una, diferencia relativa máxima {:.2e}",
        a.scene, a.agree, a.compared, a.hit_mismatch, a.max_relative
    );
    agreements.push(a);
}

fn main() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let mut rows = Vec::new();
    for scene in [
        "escenas/proyecto2-figura-3.5.6.txt",
        "escenas/apendice2-1920x1200.txt",
    ] {
        let text = std::fs::read_to_string(root.join(scene)).expect("la escena existe");
        let s = parse_scene::<Scene>(&text, scene)
            .expect("escena válida")
            .scene;
        let cam = &s.camera;
        let rays: Vec<Ray> = (0..SIDE * SIDE)
            .map(|k| {
                let (x, y) = ((k % SIDE) as f64 + 0.5, (k / SIDE) as f64 + 0.5);
                let (sx, sy) = (s.width as f64 / SIDE as f64, s.height as f64 / SIDE as f64);
                Ray::from_unit(s.cam_pos, cam.direction(x * sx, y * sy))
            })
            .collect();
        let name = Path::new(scene).file_stem().unwrap().to_string_lossy();
        measure(&name, MeshWorld::new(&s), &rays, &mut rows);
    }
    for level in 1..=5 {
        let mut base = practica4::Scene::default();
        base.objects = sphereflake(level);
        let (lo, hi) = (Vector3::new(-2.0, -2.0, -2.0), Vector3::new(2.0, 2.0, 2.0));
        let none = Shapes::default();
        let world = MeshWorld {
            base: &base,
            shapes: &none,
        };
        measure(
            &format!("sphereflake nivel {level}"),
            world,
            &camera_rays(lo, hi),
            &mut rows,
        );
    }
    let mut paths: Vec<PathBuf> = ["teapot.obj", "bunny.obj", "dragon_res4.obj"]
        .iter()
        .map(|m| root.join("tema1-mallas/datos").join(m))
        .collect();
    paths.extend(std::env::args().skip(1).map(PathBuf::from));
    let work = root.join("target/estructuras");
    std::fs::create_dir_all(&work).expect("se puede crear target/estructuras");
    let base = practica4::Scene::default();
    let mut agreements = Vec::new();
    for path in &paths {
        let obj = unpack(path, &work);
        let mesh: Mesh = load_obj(&obj, 0, &Placement::default(), false).expect("OBJ válido");
        let rays = camera_rays(mesh.bounds.0, mesh.bounds.1);
        let meshes = Shapes::from_objects([mesh]);
        let world = MeshWorld {
            base: &base,
            shapes: &meshes,
        };
        let name = obj.file_stem().unwrap().to_string_lossy().into_owned();
        measure(&name, world, &rays, &mut rows);
        let ours = StructuredWorld::new(world, Structure::Bvh);
        measure_obvhs(
            &name,
            meshes.of::<Mesh>().next().unwrap(),
            &rays,
            &ours,
            &mut rows,
            &mut agreements,
        );
    }
    let out = root.join("docs/libro/estructuras");
    std::fs::create_dir_all(&out).expect("se puede crear docs/libro/estructuras");
    let mut csv = String::from("escena,primitivas,estructura,construccion_s,memoria_mb,mrayos_s\n");
    for r in &rows {
        let _ = writeln!(
            csv,
            "{},{},{},{:.6},{:.3},{:.6}",
            r.scene, r.primitives, r.structure, r.build_s, r.memory_mb, r.mrays
        );
    }
    std::fs::write(out.join("datos.csv"), csv).expect("se puede escribir el CSV");
    let mut csv = String::from("malla,rayos,iguales,choca_solo_uno,diferencia_relativa_max\n");
    for a in &agreements {
        let _ = writeln!(
            csv,
            "{},{},{},{},{:.3e}",
            a.scene, a.compared, a.agree, a.hit_mismatch, a.max_relative
        );
    }
    std::fs::write(out.join("obvhs.csv"), csv).expect("se puede escribir el CSV");
    std::fs::write(out.join("grafica.svg"), svg(&rows)).expect("se puede escribir el SVG");
    println!("\nEscrito en {}", out.display());
}

/// Un panel: título, décadas mínima y máxima, y el valor que dibuja.
type Panel = (&'static str, f64, f64, fn(&Row) -> f64);

/// Dos paneles log-log contra las primitivas: rayos por segundo y tiempo de
/// construcción, una serie por estructura.
fn svg(rows: &[Row]) -> String {
    let (w, h, pad) = (900.0, 380.0, 60.0);
    let panel = (w - 3.0 * pad) / 2.0;
    let series = [
        ("fuerza bruta", "#c0392b"),
        ("octree", "#2980b9"),
        ("BVH", "#27ae60"),
        ("árbol k-d", "#8e44ad"),
        (OBVHS, "#7f8c8d"),
    ];
    let x_of = |n: f64| pad + (n.max(1.0).log10() / 6.5) * panel;
    let mut s = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
    );
    let panels: [Panel; 2] = [
        ("M rayos/s (un hilo)", -4.0, 2.0, |r| r.mrays),
        ("construcción (s)", -7.0, 1.0, |r| r.build_s),
    ];
    for (p, (title, lo, hi, value)) in panels.iter().enumerate() {
        let x0 = pad + p as f64 * (panel + pad);
        let shift = x0 - pad;
        let y_of = |v: f64| {
            let l = v.max(10f64.powf(*lo)).log10();
            h - pad - (l - lo) / (hi - lo) * (h - 2.0 * pad)
        };
        let _ = writeln!(
            s,
            "<rect x=\"{x0}\" y=\"{pad}\" width=\"{panel}\" height=\"{}\" fill=\"none\" stroke=\"#999\"/>\n<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">{title}</text>",
            h - 2.0 * pad,
            x0 + panel / 2.0,
            pad - 10.0
        );
        for e in (*lo as i32)..=(*hi as i32) {
            let y = y_of(10f64.powi(e));
            let _ = writeln!(
                s,
                "<line x1=\"{x0}\" x2=\"{}\" y1=\"{y}\" y2=\"{y}\" stroke=\"#eee\"/><text x=\"{}\" y=\"{}\" text-anchor=\"end\">1e{e}</text>",
                x0 + panel,
                x0 - 4.0,
                y + 4.0
            );
        }
        for e in 0..=6 {
            let x = x_of(10f64.powi(e)) + shift;
            let _ = writeln!(
                s,
                "<text x=\"{x}\" y=\"{}\" text-anchor=\"middle\">1e{e}</text>",
                h - pad + 16.0
            );
        }
        let _ = writeln!(
            s,
            "<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">primitivas</text>",
            x0 + panel / 2.0,
            h - pad + 34.0
        );
        for (name, colour) in series {
            let mut pts: Vec<(f64, f64)> = rows
                .iter()
                .filter(|r| r.structure == name)
                .map(|r| (x_of(r.primitives as f64) + shift, y_of(value(r))))
                .collect();
            pts.sort_by(|a, b| a.0.total_cmp(&b.0));
            let line: Vec<String> = pts.iter().map(|(x, y)| format!("{x:.1},{y:.1}")).collect();
            let _ = writeln!(
                s,
                "<polyline points=\"{}\" fill=\"none\" stroke=\"{colour}\" stroke-width=\"1.5\"/>",
                line.join(" ")
            );
            for (x, y) in pts {
                let _ = writeln!(
                    s,
                    "<circle cx=\"{x:.1}\" cy=\"{y:.1}\" r=\"3\" fill=\"{colour}\"/>"
                );
            }
        }
    }
    for (k, (name, colour)) in series.iter().enumerate() {
        let x = pad + k as f64 * 150.0;
        let _ = writeln!(
            s,
            "<rect x=\"{x}\" y=\"{}\" width=\"12\" height=\"12\" fill=\"{colour}\"/><text x=\"{}\" y=\"{}\">{name}</text>",
            h - 18.0,
            x + 16.0,
            h - 8.0
        );
    }
    s.push_str("</svg>\n");
    s
}
