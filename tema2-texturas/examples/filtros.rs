//! `cargo run --release -p tema2-texturas --example filtros` (320×200 píxeles)
//!
//! El caso clásico de aliasing: un tablero que se aleja hasta el horizonte.
//! Para cada uno de los seis filtros y cada sobremuestreo N (1 a 8), el
//! error (RMSE de los canales, entre 0 y 1) contra una referencia
//! convergida (NEAREST con 32×32 muestras por píxel: el promedio exacto de
//! la textura sobre el píxel, hasta el ruido) y el tiempo del render en un
//! hilo. Escribe `docs/libro/texturas/filtros.csv`, `filtros.md` y
//! `filtros.svg`.

use std::fmt::Write as _;
use std::path::Path;
use std::time::Instant;

use tema2_texturas::{
    Color, Filter, Image, LitScene, MeshWorld, Oversampled, Scene, Texture, Textured, Whitted,
    load_scene, render_with,
};

const SIZES: [u32; 6] = [1, 2, 3, 4, 6, 8];
const REFERENCE: u32 = 32;

struct Point {
    filter: &'static str,
    n: u32,
    seconds: f64,
    rmse: f64,
}

fn main() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let work = root.join("../target/filtros");
    std::fs::create_dir_all(&work).unwrap();
    // Un tablero de 8×8 casillas de 32 texels.
    let mut board = Image::new(256, 256);
    for y in 0..256 {
        for x in 0..256 {
            board.data[y * 256 + x] = if (x / 32 + y / 32) % 2 == 0 {
                Color::WHITE
            } else {
                Color::BLACK
            };
        }
    }
    board.save(&work.join("tablero.png")).unwrap();
    let text = "image_size 320 200\nfield_of_view 60\n\
        camera_position 0 -2 1\ncamera_look 0 20 0\ncamera_up 0 0 1\n\
        material 1 1 1  0 0 1  0 0 1\nplane 0  0 0 1  0\n\
        texture 0 image tablero.png scale 0.125 0.125\n\
        light ambient 0 0 0  1 1 1\ndepth 0\n";
    std::fs::write(work.join("horizonte.txt"), text).unwrap();
    let scene = load_scene::<Scene>(&work.join("horizonte.txt"))
        .unwrap()
        .scene;
    let render = |filter: Filter, n: u32| -> (Image, f64) {
        let mut scene = scene.clone();
        if let Some((_, Texture::Image { filter: f, .. })) = scene.textures.first_mut() {
            *f = filter;
        }
        scene.oversampling = n;
        let world = Textured::new(MeshWorld::new(&scene), &scene, &scene.camera);
        let lit = LitScene {
            world: &world,
            lights: &scene.lights,
            camera: &scene.camera,
        };
        let tracer = Oversampled {
            inner: Whitted::from_lit(lit, 0),
            n,
        };
        let start = Instant::now();
        let image = render_with(&tracer, &mut |_, _| {});
        (image, start.elapsed().as_secs_f64())
    };
    let (reference, _) = render(Filter::Nearest, REFERENCE);
    reference.save(&work.join("referencia.png")).unwrap();
    let mut points = Vec::new();
    for (filter, name) in Filter::ALL {
        for n in SIZES {
            // El mejor de tres, para que el ruido de la máquina pese menos.
            let mut best = f64::INFINITY;
            let mut image = None;
            for _ in 0..3 {
                let (i, t) = render(filter, n);
                best = best.min(t);
                image = Some(i);
            }
            let image = image.unwrap();
            let rmse = rmse(&image, &reference);
            println!("{name:<24} N = {n}: {rmse:.4} en {best:.3} s");
            if n == 1 {
                image
                    .save(&work.join(format!("{}.png", name.to_lowercase())))
                    .unwrap();
            }
            points.push(Point {
                filter: name,
                n,
                seconds: best,
                rmse,
            });
        }
    }
    let out = root.join("../docs/libro/texturas");
    std::fs::create_dir_all(&out).unwrap();
    let mut csv = String::from("filtro,n,segundos,rmse\n");
    for p in &points {
        let _ = writeln!(csv, "{},{},{:.5},{:.5}", p.filter, p.n, p.seconds, p.rmse);
    }
    std::fs::write(out.join("filtros.csv"), csv).unwrap();
    let mut table = String::from("| Filtro |");
    for n in SIZES {
        let _ = write!(table, " N = {n} |");
    }
    table.push_str("\n|---|");
    table.push_str(&"---|".repeat(SIZES.len()));
    table.push('\n');
    for (_, name) in Filter::ALL {
        let _ = write!(table, "| `{name}` |");
        for p in points.iter().filter(|p| p.filter == name) {
            let _ = write!(table, " {:.3} ({:.0} ms) |", p.rmse, p.seconds * 1e3);
        }
        table.push('\n');
    }
    std::fs::write(out.join("filtros.md"), table).unwrap();
    std::fs::write(out.join("filtros.svg"), chart(&points)).unwrap();
    println!("escrito {}", out.join("filtros.{csv,md,svg}").display());
}

/// La raíz del error cuadrático medio de los canales, recortados a [0, 1].
fn rmse(a: &Image, b: &Image) -> f64 {
    let clamp = |v: f64| v.clamp(0.0, 1.0);
    let sum: f64 = a
        .data
        .iter()
        .zip(&b.data)
        .map(|(x, y)| {
            [(x.r, y.r), (x.g, y.g), (x.b, y.b)]
                .iter()
                .map(|(p, q)| (clamp(*p) - clamp(*q)).powi(2))
                .sum::<f64>()
        })
        .sum();
    (sum / (3 * a.data.len()) as f64).sqrt()
}

/// Error contra tiempo, log-log, una serie por filtro con su marca.
fn chart(points: &[Point]) -> String {
    let (w, h, left, bottom, top, right) = (760.0, 460.0, 80.0, 60.0, 50.0, 240.0);
    let (t0, t1) = (-3.0, 1.0); // 1 ms a 10 s
    let (e0, e1) = (-3.0, 0.0); // 0.001 a 1
    let xs = |s: f64| left + (s.log10() - t0) / (t1 - t0) * (w - left - right);
    let ys = |e: f64| h - bottom - (e.max(1e-3).log10() - e0) / (e1 - e0) * (h - bottom - top);
    let mut svg = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" font-family=\"sans-serif\" font-size=\"13\">\n\
         <rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n\
         <text x=\"{}\" y=\"26\" text-anchor=\"middle\" font-size=\"15\">Tablero hasta el horizonte: error contra tiempo</text>\n",
        (left + w - right) / 2.0
    );
    for k in -3..=1 {
        let x = xs(10f64.powi(k));
        let label = ["1 ms", "10 ms", "0.1 s", "1 s", "10 s"][(k + 3) as usize];
        let _ = writeln!(
            svg,
            "<line x1=\"{x}\" y1=\"{top}\" x2=\"{x}\" y2=\"{}\" stroke=\"#ddd\"/><text x=\"{x}\" y=\"{}\" text-anchor=\"middle\">{label}</text>",
            h - bottom,
            h - bottom + 18.0
        );
    }
    for k in -3..=0 {
        let y = ys(10f64.powi(k));
        let label = ["0.001", "0.01", "0.1", "1"][(k + 3) as usize];
        let _ = writeln!(
            svg,
            "<line x1=\"{left}\" y1=\"{y}\" x2=\"{}\" y2=\"{y}\" stroke=\"#ddd\"/><text x=\"{}\" y=\"{}\" text-anchor=\"end\">{label}</text>",
            w - right,
            left - 6.0,
            y + 4.0
        );
    }
    let _ = writeln!(
        svg,
        "<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">tiempo del render (un hilo)</text>",
        (left + w - right) / 2.0,
        h - 16.0
    );
    let _ = writeln!(
        svg,
        "<text x=\"18\" y=\"{}\" transform=\"rotate(-90 18 {})\" text-anchor=\"middle\">RMSE contra la referencia</text>",
        (top + h - bottom) / 2.0,
        (top + h - bottom) / 2.0
    );
    let colours = [
        "#c0392b", "#e67e22", "#8e44ad", "#2471a3", "#16a085", "#2c3e50",
    ];
    for (k, (_, name)) in Filter::ALL.iter().enumerate() {
        let colour = colours[k];
        let series: Vec<&Point> = points.iter().filter(|p| p.filter == *name).collect();
        let line: Vec<String> = series
            .iter()
            .map(|p| format!("{:.1},{:.1}", xs(p.seconds), ys(p.rmse)))
            .collect();
        let dash = if name.starts_with("NEAREST") {
            " stroke-dasharray=\"5 3\""
        } else {
            ""
        };
        let _ = writeln!(
            svg,
            "<polyline points=\"{}\" fill=\"none\" stroke=\"{colour}\" stroke-width=\"2\"{dash}/>",
            line.join(" ")
        );
        for p in &series {
            let (x, y) = (xs(p.seconds), ys(p.rmse));
            let mark = match k % 3 {
                0 => format!("<circle cx=\"{x:.1}\" cy=\"{y:.1}\" r=\"4\" fill=\"{colour}\"/>"),
                1 => format!(
                    "<rect x=\"{:.1}\" y=\"{:.1}\" width=\"8\" height=\"8\" fill=\"{colour}\"/>",
                    x - 4.0,
                    y - 4.0
                ),
                _ => format!(
                    "<polygon points=\"{:.1},{:.1} {:.1},{:.1} {:.1},{:.1}\" fill=\"{colour}\"/>",
                    x,
                    y - 5.0,
                    x - 5.0,
                    y + 4.0,
                    x + 5.0,
                    y + 4.0
                ),
            };
            let _ = writeln!(svg, "{mark}");
            if matches!(p.filter, "NEAREST" | "LINEAR_MIPMAP_LINEAR") {
                let _ = writeln!(
                    svg,
                    "<text x=\"{:.1}\" y=\"{:.1}\" font-size=\"10\" fill=\"{colour}\">N={}</text>",
                    x + 6.0,
                    y - 6.0,
                    p.n
                );
            }
        }
        let ly = top + 10.0 + 20.0 * k as f64;
        let _ = writeln!(
            svg,
            "<line x1=\"{}\" y1=\"{ly}\" x2=\"{}\" y2=\"{ly}\" stroke=\"{colour}\" stroke-width=\"3\"{dash}/><text x=\"{}\" y=\"{}\" font-size=\"12\">{name}</text>",
            w - right + 12.0,
            w - right + 36.0,
            w - right + 42.0,
            ly + 4.0
        );
    }
    svg.push_str("</svg>\n");
    svg
}
