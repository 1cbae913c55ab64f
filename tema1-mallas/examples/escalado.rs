//! `cargo run --release -p tema1-mallas --example escalado -- [MALLA.obj|MALLA.obj.gz …]`
//!
//! Cuánto cuesta una malla sin estructura de aceleración: para cada malla
//! (por omisión las tres de `datos/`; los dragones grandes de
//! `shared/datos/mallas/` se dan en la línea de órdenes), el tiempo de
//! leerla y el de renderizarla en un hilo a 96×72 píxeles, con una luz (un
//! rayo de cámara y uno de sombra por píxel), vista de frente. Escribe
//! `docs/libro/mallas/escalado.csv`, `escalado.md` (la tabla) y
//! `escalado.svg` (la gráfica, log-log).

use std::fmt::Write as _;
use std::io::Read;
use std::path::{Path, PathBuf};
use std::time::Instant;

use tema1_mallas::{
    LitScene, MeshWorld, Oversampled, Parallel, Placement, Scene, Whitted, load_obj, parse_scene,
};

const WIDTH: usize = 96;
const HEIGHT: usize = 72;

struct Row {
    name: String,
    triangles: usize,
    load: f64,
    render: f64,
}

fn main() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut paths: Vec<PathBuf> = ["teapot.obj", "bunny.obj", "dragon_res4.obj"]
        .iter()
        .map(|m| root.join("datos").join(m))
        .collect();
    paths.extend(std::env::args().skip(1).map(PathBuf::from));
    let work = root.join("../target/escalado");
    std::fs::create_dir_all(&work).expect("no se pudo crear target/escalado");
    let mut rows = Vec::new();
    for path in &paths {
        let obj = unpack(path, &work);
        let mesh = match load_obj(&obj, 0, &Placement::default(), false) {
            Ok(mesh) => mesh,
            Err(e) => {
                eprintln!("escalado: {e}");
                std::process::exit(1);
            }
        };
        let (lo, hi) = mesh.bounds;
        let centre = (lo + hi) * 0.5;
        let size = (hi - lo).max_abs();
        let eye = centre + tema1_mallas::Vector3::new(0.0, 0.0, 2.2 * size);
        let text = format!(
            "image_size {WIDTH} {HEIGHT}\nfield_of_view 40\n\
             camera_position {} {} {}\ncamera_look {} {} {}\ncamera_up 0 1 0\n\
             material 0.9 0.6 0.3  0.9 0.3 20  0 0 1\nmesh 0 {}\n\
             light point {} {} {}  1 1 1\ndepth 0\n",
            eye.x,
            eye.y,
            eye.z,
            centre.x,
            centre.y,
            centre.z,
            obj.display(),
            eye.x + size,
            eye.y + size,
            eye.z,
        );
        let start = Instant::now();
        let scene = parse_scene::<Scene>(&text, "escalado.txt")
            .unwrap_or_else(|e| panic!("{e}"))
            .scene;
        let load = start.elapsed().as_secs_f64();
        let world = MeshWorld::new(&scene);
        let lit = LitScene {
            world: &world,
            lights: &scene.lights,
            camera: &scene.camera,
        };
        let tracer = Parallel {
            inner: Oversampled {
                inner: Whitted::from_lit(lit, 0),
                n: 1,
            },
            threads: 1,
            engine: tema1_mallas::Engine::Scoped,
        };
        let start = Instant::now();
        let image = tracer.render_lines(0..HEIGHT, &|_, _| {});
        let render = start.elapsed().as_secs_f64();
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        let triangles = scene.meshes().next().unwrap().triangles.len();
        let lit_pixels = image.data.iter().filter(|c| c.r > 0.0).count();
        println!(
            "{name}: {triangles} triángulos, leer {load:.3} s, renderizar {render:.3} s ({lit_pixels} píxeles con la malla)"
        );
        rows.push(Row {
            name,
            triangles,
            load,
            render,
        });
    }
    let out = root.join("../docs/libro/mallas");
    std::fs::create_dir_all(&out).unwrap();
    let mut csv = String::from("malla,triangulos,leer_s,renderizar_s\n");
    let mut table = String::from(
        "| Malla | Triángulos | Leer (s) | Renderizar 96×72, un hilo (s) | µs por rayo de cámara |\n|---|---|---|---|---|\n",
    );
    for r in &rows {
        let _ = writeln!(
            csv,
            "{},{},{:.4},{:.4}",
            r.name, r.triangles, r.load, r.render
        );
        let _ = writeln!(
            table,
            "| `{}` | {} | {:.3} | {:.3} | {:.1} |",
            r.name,
            r.triangles,
            r.load,
            r.render,
            r.render * 1e6 / (WIDTH * HEIGHT) as f64
        );
    }
    std::fs::write(out.join("escalado.csv"), csv).unwrap();
    std::fs::write(out.join("escalado.md"), table).unwrap();
    std::fs::write(out.join("escalado.svg"), chart(&rows)).unwrap();
    println!("escrito {}", out.join("escalado.{csv,md,svg}").display());
}

/// `path`, o su versión sin comprimir en `work` si termina en `.gz`.
fn unpack(path: &Path, work: &Path) -> PathBuf {
    if path.extension().is_none_or(|e| e != "gz") {
        return path.to_path_buf();
    }
    let bytes = std::fs::read(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut text = Vec::new();
    flate2::read::GzDecoder::new(&bytes[..])
        .read_to_end(&mut text)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let out = work.join(path.file_stem().unwrap());
    std::fs::write(&out, text).unwrap();
    out
}

/// La gráfica log-log del tiempo contra los triángulos, en SVG.
fn chart(rows: &[Row]) -> String {
    let (w, h, left, bottom, top, right) = (720.0, 440.0, 80.0, 60.0, 50.0, 160.0);
    let xs = |n: f64| left + (n.log10() - 2.0) / 5.0 * (w - left - right);
    let ys = |s: f64| h - bottom - (s.log10() + 4.0) / 7.0 * (h - bottom - top);
    let mut svg = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" font-family=\"sans-serif\" font-size=\"13\">\n\
         <rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n\
         <text x=\"{}\" y=\"24\" text-anchor=\"middle\" font-size=\"15\">Sin estructura: el tiempo crece con los triángulos</text>\n",
        w / 2.0
    );
    for k in 2..=7 {
        let x = xs(10f64.powi(k));
        let _ = writeln!(
            svg,
            "<line x1=\"{x}\" y1=\"{top}\" x2=\"{x}\" y2=\"{}\" stroke=\"#ddd\"/><text x=\"{x}\" y=\"{}\" text-anchor=\"middle\">10^{k}</text>",
            h - bottom,
            h - bottom + 18.0
        );
    }
    for k in -4..=3 {
        let y = ys(10f64.powi(k));
        let _ = writeln!(
            svg,
            "<line x1=\"{left}\" y1=\"{y}\" x2=\"{}\" y2=\"{y}\" stroke=\"#ddd\"/><text x=\"{}\" y=\"{}\" text-anchor=\"end\">10^{k} s</text>",
            w - right,
            left - 6.0,
            y + 4.0
        );
    }
    let _ = writeln!(
        svg,
        "<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">triángulos de la malla</text>",
        (left + w - right) / 2.0,
        h - 14.0
    );
    for (series, colour, value) in [
        ("renderizar 96×72", "#c0392b", 0),
        ("leer el OBJ", "#2471a3", 1),
    ] {
        let points: Vec<(f64, f64)> = rows
            .iter()
            .map(|r| {
                let v = if value == 0 { r.render } else { r.load };
                (xs(r.triangles as f64), ys(v.max(1e-4)))
            })
            .collect();
        let path: Vec<String> = points
            .iter()
            .map(|(x, y)| format!("{x:.1},{y:.1}"))
            .collect();
        let _ = writeln!(
            svg,
            "<polyline points=\"{}\" fill=\"none\" stroke=\"{colour}\" stroke-width=\"2\"/>",
            path.join(" ")
        );
        for ((x, y), r) in points.iter().zip(rows) {
            let shape = if value == 0 {
                format!("<circle cx=\"{x:.1}\" cy=\"{y:.1}\" r=\"5\" fill=\"{colour}\"/>")
            } else {
                format!(
                    "<rect x=\"{:.1}\" y=\"{:.1}\" width=\"9\" height=\"9\" fill=\"{colour}\"/>",
                    x - 4.5,
                    y - 4.5
                )
            };
            let _ = writeln!(svg, "{shape}");
            if value == 0 {
                let _ = writeln!(
                    svg,
                    "<text x=\"{:.1}\" y=\"{:.1}\" font-size=\"11\">{}</text>",
                    x + 7.0,
                    y - 7.0,
                    r.name.trim_end_matches(".obj").trim_end_matches(".obj.gz")
                );
            }
        }
        let ly = if value == 0 { 60.0 } else { 80.0 };
        let _ = writeln!(
            svg,
            "<line x1=\"{}\" y1=\"{ly}\" x2=\"{}\" y2=\"{ly}\" stroke=\"{colour}\" stroke-width=\"3\"/><text x=\"{}\" y=\"{}\">{series}</text>",
            w - right + 10.0,
            w - right + 30.0,
            w - right + 36.0,
            ly + 4.0
        );
    }
    svg.push_str("</svg>\n");
    svg
}
