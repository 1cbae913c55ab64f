//! Tabla 3.4.1 («pruebas») de la tesis: «aplicar oversampling a un diseño
//! para observar los cambios: oversampling 1 (referencia) y 3 (mayor
//! calidad)». La tesis no da valores (y su pseudocódigo no traza nada, fe de
//! erratas IX-3); aquí se prueba:
//!
//! - dónde caen las muestras de un píxel (fe de erratas §10, IX-1, IX-2);
//! - que el promedio de un píxel cortado por un borde recto converge a la
//!   fracción cubierta, y es exacto para medio píxel con N par;
//! - la palabra clave `oversampling` (errores y el aviso de muchos rayos);
//! - la Fig. 3.5.5: la escena final con `oversampling 1` y `4`, en dos
//!   imágenes de referencia; la de 4 tiene menos energía de alta frecuencia.

use std::cell::RefCell;
use std::path::Path;

use approx::assert_abs_diff_eq;
use practica9_oversampling::golden::check_golden;
use practica9_oversampling::{
    Camera, Color, Image, MAX_OVERSAMPLING, Oversampled, Ray, Raycaster, Raytracer, Scene,
    SceneKeywords, Vector3, Whitted, parse_scene, practica4,
};
use proptest::prelude::*;

fn load<S: SceneKeywords>(text: &str) -> S {
    parse_scene::<S>(text, "t.txt")
        .unwrap_or_else(|e| panic!("la escena de prueba no carga: {e}"))
        .scene
}

/// Las muestras del píxel (x, y) con N×N muestras (el trazador interior no
/// importa para las posiciones).
fn samples(x: usize, y: usize, n: u32) -> Vec<(f64, f64)> {
    Oversampled { inner: (), n }
        .sample_positions(x, y)
        .collect()
}

/// Las muestras en la rejilla N veces más fina, la que usa la fe de erratas.
fn on_fine_grid(samples: &[(f64, f64)], n: u32) -> Vec<(f64, f64)> {
    let n = f64::from(n);
    samples.iter().map(|&(x, y)| (x * n, y * n)).collect()
}

fn assert_points(found: &[(f64, f64)], expected: &[(f64, f64)]) {
    assert_eq!(found.len(), expected.len(), "{found:?}");
    for (f, e) in found.iter().zip(expected) {
        assert_abs_diff_eq!(f.0, e.0, epsilon = 1e-12);
        assert_abs_diff_eq!(f.1, e.1, epsilon = 1e-12);
    }
}

// ---------------------------------------------------------------------------
// Dónde caen las muestras del píxel (2, 3)

#[test]
fn muestras_n1_el_centro() {
    assert_eq!(samples(2, 3, 1), vec![(2.5, 3.5)]);
}

#[test]
fn muestras_n2_los_centros_de_las_cuatro_subceldas() {
    let s = samples(2, 3, 2);
    // En unidades de píxel (las que recibe `Camera::direction`)…
    assert_eq!(
        s,
        vec![(2.25, 3.25), (2.25, 3.75), (2.75, 3.25), (2.75, 3.75)]
    );
    // …y en la rejilla dos veces más fina, como las da la fe de erratas (§10).
    assert_eq!(
        on_fine_grid(&s, 2),
        vec![(4.5, 6.5), (4.5, 7.5), (5.5, 6.5), (5.5, 7.5)]
    );
}

#[test]
fn muestras_n3_nueve_centros() {
    let s = samples(2, 3, 3);
    let third = 1.0 / 3.0;
    let mut expected = Vec::new();
    for i in 0..3 {
        for j in 0..3 {
            expected.push((
                2.0 + (i as f64 + 0.5) * third,
                3.0 + (j as f64 + 0.5) * third,
            ));
        }
    }
    assert_points(&s, &expected);
    // En la rejilla tres veces más fina: x en 6.5, 7.5, 8.5 y y en 9.5, 10.5, 11.5.
    let fine: Vec<(f64, f64)> = [6.5, 7.5, 8.5]
        .iter()
        .flat_map(|&x| [9.5, 10.5, 11.5].map(|y| (x, y)))
        .collect();
    assert_points(&on_fine_grid(&s, 3), &fine);
}

/// El ciclo de `render_pixel` del ANEXO (L4423–L4458), reconstruido: `y` no
/// se reinicia en cada columna y las muestras van en las esquinas de las
/// subceldas. Devuelve las posiciones en la rejilla N veces más fina.
fn anexo_samples(x: usize, y: usize, os: usize) -> Vec<(usize, usize)> {
    let (mut x, mut y) = (x * os, y * os);
    let mut out = Vec::new();
    for _ in 0..os {
        for _ in 0..os {
            out.push((x, y));
            y += 1;
        }
        x += 1;
    }
    out
}

#[test]
fn las_muestras_de_la_tesis_se_salen_del_pixel() {
    // Fe de erratas §10, muestras de la tesis para el píxel (2, 3), en la
    // rejilla N veces más fina:
    //
    // | N | ANEXO                                                       | subceldas del píxel |
    // |---|-------------------------------------------------------------|---------------------|
    // | 1 | (2,3)                                                       | x = 2, y = 3        |
    // | 2 | (4,6) (4,7) (5,8) (5,9)                                     | x 4–5, y 6–7        |
    // | 3 | (6,9) (6,10) (6,11) (7,12) (7,13) (7,14) (8,15) (8,16) (8,17) | x 6–8, y 9–11     |
    //
    // La escalera baja N − 1 píxeles (IX-1) y las muestras están en las
    // esquinas, no en los centros (IX-2).
    assert_eq!(anexo_samples(2, 3, 1), [(2, 3)]);
    assert_eq!(anexo_samples(2, 3, 2), [(4, 6), (4, 7), (5, 8), (5, 9)]);
    assert_eq!(
        anexo_samples(2, 3, 3),
        [
            (6, 9),
            (6, 10),
            (6, 11),
            (7, 12),
            (7, 13),
            (7, 14),
            (8, 15),
            (8, 16),
            (8, 17)
        ]
    );
    let outside = |os: usize| {
        anexo_samples(2, 3, os)
            .iter()
            .filter(|&&(_, y)| y / os != 3)
            .count()
    };
    assert_eq!(
        outside(2),
        2,
        "la mitad de las muestras de N = 2 son del píxel de abajo"
    );
    assert_eq!(outside(3), 6);
    // Las de este cuaderno, todas dentro.
    for n in 1..=3 {
        assert!(
            samples(2, 3, n)
                .iter()
                .all(|&(x, y)| x.floor() == 2.0 && y.floor() == 3.0)
        );
    }
}

proptest! {
    /// Para cualquier píxel y cualquier N: N² muestras distintas, todas
    /// estrictamente dentro del píxel, en una rejilla regular cuyo centro de
    /// masa es el centro del píxel.
    #[test]
    fn toda_muestra_cae_dentro_de_su_pixel(x in 0usize..10_000, y in 0usize..10_000, n in 1u32..=16) {
        let s = samples(x, y, n);
        prop_assert_eq!(s.len(), (n * n) as usize);
        let (x0, y0) = (x as f64, y as f64);
        for &(sx, sy) in &s {
            prop_assert!(sx > x0 && sx < x0 + 1.0 && sy > y0 && sy < y0 + 1.0, "({sx}, {sy}) fuera del píxel ({x}, {y})");
            // En la rejilla fina, cada muestra está en el centro de su subcelda.
            let (fx, fy) = (sx * f64::from(n), sy * f64::from(n));
            prop_assert!((fx - fx.floor() - 0.5).abs() < 1e-6 && (fy - fy.floor() - 0.5).abs() < 1e-6);
        }
        let mut cells: Vec<(i64, i64)> = on_fine_grid(&s, n).iter().map(|&(a, b)| (a.floor() as i64, b.floor() as i64)).collect();
        cells.sort_unstable();
        cells.dedup();
        prop_assert_eq!(cells.len(), (n * n) as usize, "una muestra por subcelda");
        let mean_x = s.iter().map(|p| p.0).sum::<f64>() / s.len() as f64;
        let mean_y = s.iter().map(|p| p.1).sum::<f64>() / s.len() as f64;
        prop_assert!((mean_x - (x0 + 0.5)).abs() < 1e-9 && (mean_y - (y0 + 0.5)).abs() < 1e-9);
    }
}

// ---------------------------------------------------------------------------
// `render_pixel`: promedio de N×N rayos, alrededor de cualquier trazador

/// Un trazador que apunta cada rayo que recibe y devuelve un color que
/// depende del rayo (su componente x), para ver que se promedia bien.
struct Probe<'a> {
    camera: &'a Camera,
    rays: RefCell<Vec<(Ray, u32)>>,
}

impl Raytracer for Probe<'_> {
    fn camera(&self) -> &Camera {
        self.camera
    }

    fn trace(&self, ray: &mut Ray, depth: u32) -> Color {
        self.rays.borrow_mut().push((*ray, depth));
        Color::new(ray.direction.x, 1.0, 0.0)
    }
}

const SMALL: &str = "\
image_size 6 5
camera_position 0 0 0
camera_look 0 1 0
";

#[test]
fn render_pixel_promedia_n_por_n_rayos_primarios() {
    let scene = load::<practica4::Scene>(SMALL);
    for n in [1, 2, 3, 5] {
        let probe = Probe {
            camera: &scene.camera,
            rays: RefCell::new(Vec::new()),
        };
        let over = Oversampled { inner: probe, n };
        let color = over.render_pixel(2, 3);
        let rays = over.inner.rays.take();
        assert_eq!(rays.len(), (n * n) as usize);
        let mut sum_x = 0.0;
        for ((ray, depth), (sx, sy)) in rays.iter().zip(over.sample_positions(2, 3)) {
            assert_eq!(*depth, 0, "cada muestra es un rayo primario");
            assert_eq!(ray.origin, scene.camera.position);
            assert_abs_diff_eq!(
                ray.direction,
                scene.camera.direction(sx, sy),
                epsilon = 1e-15
            );
            sum_x += ray.direction.x;
        }
        let expected = Color::new(sum_x / f64::from(n * n), 1.0, 0.0);
        assert_abs_diff_eq!(color, expected, epsilon = 1e-15);
    }
}

#[test]
fn oversampling_1_es_el_trazador_de_siempre() {
    let text = std::fs::read_to_string(FINAL).unwrap();
    let scene = load::<Scene>(&resize(&text, 48, 48, 1));
    let plain = Whitted::new(&scene).render();
    let over = Oversampled::new(&scene);
    assert_eq!(over.n, 1);
    assert_eq!(
        over.render(),
        plain,
        "N = 1: un rayo por el centro, igual que la Práctica VIII"
    );
    // `trace` es el del trazador envuelto.
    let mut a = Ray::new(scene.camera.position, Vector3::new(-1.0, -1.0, -1.0));
    let mut b = a;
    assert_eq!(over.trace(&mut a, 0), over.inner.trace(&mut b, 0));
}

// ---------------------------------------------------------------------------
// Un píxel cortado por un borde recto: el promedio tiende a la fracción cubierta

/// Un plano blanco infinito z = 0 visto desde z = 1 con el trazador plano del
/// Proyecto I (blanco si el rayo lo toca, negro si no). El horizonte es una
/// recta en la imagen: el rayo hacia el punto (x, y) de la rejilla choca si
/// su componente z es negativa, `vhor.z·x + vver.z·y + vp.z < 0`, una
/// desigualdad lineal en (x, y).
fn horizon(size: usize, look: Vector3, up: Vector3) -> practica4::Scene {
    load::<practica4::Scene>(&format!(
        "image_size {size} {size}\n\
         camera_position 0 0 1\n\
         camera_look {} {} {}\n\
         camera_up {} {} {}\n\
         material 1 1 1 1 0 0 0 0 1\n\
         plane 0 0 0 1 0\n",
        look.x, look.y, look.z, up.x, up.y, up.z
    ))
}

/// El área de la parte del píxel [x, x+1]×[y, y+1] donde a·u + b·v + c < 0:
/// el cuadrado recortado por el semiplano (Sutherland–Hodgman) y la fórmula
/// del área de un polígono.
fn coverage(a: f64, b: f64, c: f64, x: f64, y: f64) -> f64 {
    let square = [(x, y), (x + 1.0, y), (x + 1.0, y + 1.0), (x, y + 1.0)];
    let f = |(u, v): (f64, f64)| a * u + b * v + c;
    let mut poly = Vec::new();
    for k in 0..4 {
        let (p, q) = (square[k], square[(k + 1) % 4]);
        let (fp, fq) = (f(p), f(q));
        if fp < 0.0 {
            poly.push(p);
        }
        if (fp < 0.0) != (fq < 0.0) {
            let t = fp / (fp - fq);
            poly.push((p.0 + t * (q.0 - p.0), p.1 + t * (q.1 - p.1)));
        }
    }
    let mut area = 0.0;
    for k in 0..poly.len() {
        let (p, q) = (poly[k], poly[(k + 1) % poly.len()]);
        area += p.0 * q.1 - q.0 * p.1;
    }
    area.abs() / 2.0
}

/// La recta del horizonte de la cámara, a·x + b·y + c = 0, en unidades de píxel.
fn horizon_line(camera: &Camera) -> (f64, f64, f64) {
    (camera.vhor.z, camera.vver.z, camera.vp.z)
}

#[test]
fn medio_pixel_cubierto_con_n_par_da_exactamente_un_medio() {
    // Cámara horizontal y 9 filas: el horizonte pasa por y = 4.5, a la mitad
    // de la fila 4. Con N par hay N/2 filas de muestras de cada lado.
    let scene = horizon(9, Vector3::new(10.0, 0.0, 1.0), Vector3::Z);
    // Con la cámara girada 90° (arriba = +y) el horizonte es vertical, x = 4.5.
    let rolled = horizon(9, Vector3::new(10.0, 0.0, 1.0), Vector3::Y);
    for n in [2, 4, 6, 8, 16] {
        for x in 0..9 {
            let flat = Oversampled {
                inner: Raycaster::new(&scene),
                n,
            };
            assert_eq!(
                flat.render_pixel(x, 4),
                Color::gray(0.5),
                "N = {n}, píxel ({x}, 4)"
            );
            assert_eq!(
                flat.render_pixel(x, 3),
                Color::BLACK,
                "arriba del horizonte"
            );
            assert_eq!(flat.render_pixel(x, 5), Color::WHITE, "abajo, el plano");
            let side = Oversampled {
                inner: Raycaster::new(&rolled),
                n,
            };
            let half = side.render_pixel(4, x).r;
            assert_eq!(
                half, 0.5,
                "N = {n}, píxel (4, {x}) con el horizonte vertical"
            );
        }
    }
    // Sin sobremuestreo, el rayo del centro pasa justo por el horizonte: todo
    // o nada, nunca el medio.
    let one = Raycaster::new(&scene).render_pixel(0, 4).r;
    assert!(one == 0.0 || one == 1.0);
}

#[test]
fn un_borde_inclinado_converge_a_la_fraccion_cubierta() {
    // Varias inclinaciones del horizonte (girando `camera_up`) y de la vista
    // (hacia abajo, para que no pase por el centro de la imagen).
    let mut checked = 0;
    for (roll, tilt) in [
        (7.0f64, 0.03),
        (23.0, -0.11),
        (45.0, 0.2),
        (62.0, 0.07),
        (81.0, -0.05),
    ] {
        let r = roll.to_radians();
        let scene = horizon(
            11,
            Vector3::new(10.0, 0.0, 1.0 - 10.0 * tilt),
            Vector3::new(0.0, r.sin(), r.cos()),
        );
        let (a, b, c) = horizon_line(&scene.camera);
        for y in 0..11 {
            for x in 0..11 {
                let cov = coverage(a, b, c, x as f64, y as f64);
                if !(0.02..=0.98).contains(&cov) {
                    continue; // el borde no cruza este píxel
                }
                checked += 1;
                let mut errors = Vec::new();
                for n in (1..=8).chain([16, 32]) {
                    let value = Oversampled {
                        inner: Raycaster::new(&scene),
                        n,
                    }
                    .render_pixel(x, y)
                    .r;
                    let error = (value - cov).abs();
                    assert!(
                        error <= 1.0 / f64::from(n),
                        "giro {roll}°, píxel ({x}, {y}), N = {n}: {value} frente a {cov}"
                    );
                    errors.push(error);
                }
                // Con 32×32 muestras, a menos de 1/32 de la fracción exacta.
                assert!(errors[9] <= 1.0 / 32.0);
            }
        }
    }
    assert!(checked >= 30, "sólo {checked} píxeles de borde");
}

#[test]
fn el_error_medio_en_los_bordes_baja_con_n() {
    // Promediando sobre todos los píxeles de borde, el error baja al crecer N
    // (notas de estabilidad, riesgo 9: en una rejilla regular, más o menos
    // como N^-0.8 para bordes inclinados).
    let r = 31f64.to_radians();
    let scene = horizon(
        15,
        Vector3::new(10.0, 0.0, 0.4),
        Vector3::new(0.0, r.sin(), r.cos()),
    );
    let (a, b, c) = horizon_line(&scene.camera);
    let mean_error = |n: u32| {
        let tracer = Oversampled {
            inner: Raycaster::new(&scene),
            n,
        };
        let mut total = 0.0;
        let mut count = 0;
        for y in 0..15 {
            for x in 0..15 {
                let cov = coverage(a, b, c, x as f64, y as f64);
                if cov > 0.0 && cov < 1.0 {
                    total += (tracer.render_pixel(x, y).r - cov).abs();
                    count += 1;
                }
            }
        }
        total / f64::from(count)
    };
    let e: Vec<f64> = [1, 2, 4, 8, 16].map(mean_error).to_vec();
    for w in e.windows(2) {
        assert!(w[1] < w[0], "el error medio debe bajar: {e:?}");
    }
    assert!(
        e[4] < e[0] / 8.0,
        "de N = 1 a N = 16 baja más de 8 veces: {e:?}"
    );
}

// ---------------------------------------------------------------------------
// La palabra clave `oversampling`

fn with(line: &str) -> String {
    format!("camera_position 5 5 5\ncamera_look 0 0 0\n{line}\n")
}

fn error(text: &str) -> String {
    match parse_scene::<Scene>(text, "t.txt") {
        Ok(_) => panic!("la escena debía dar error:\n{text}"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn oversampling_por_omision_es_1() {
    assert_eq!(load::<Scene>(&with("")).oversampling, 1);
    assert_eq!(load::<Scene>(&with("oversampling 4")).oversampling, 4);
    let max = format!("oversampling {MAX_OVERSAMPLING}");
    assert_eq!(load::<Scene>(&with(&max)).oversampling, 256);
    // Las palabras clave de las prácticas anteriores siguen funcionando.
    let scene = load::<Scene>(&with("depth 5\noversampling 2\nlight ambient 0 0 0 1 1 1"));
    assert_eq!((scene.depth, scene.lights.len()), (5, 1));
    let tracer = Oversampled::new(&scene);
    assert_eq!((tracer.n, tracer.inner.depth), (2, 5));
}

#[test]
fn oversampling_fuera_de_rango_es_error() {
    insta::assert_snapshot!("oversampling_0", error(&with("oversampling 0")));
    insta::assert_snapshot!("oversampling_100000", error(&with("oversampling 100000")));
    insta::assert_snapshot!("oversampling_negativo", error(&with("oversampling -2")));
    insta::assert_snapshot!("oversampling_no_entero", error(&with("oversampling 2.5")));
    assert!(error(&with("oversampling 257")).contains("de 1 a 256"));
}

#[test]
fn muchos_rayos_dan_un_aviso() {
    // 8192 × 8192 píxeles × 8 × 8 muestras = 4 294 967 296 rayos primarios.
    let loaded =
        parse_scene::<Scene>(&with("image_size 8192 8192\noversampling 8"), "t.txt").unwrap();
    let text: Vec<String> = loaded.warnings.iter().map(ToString::to_string).collect();
    // (la escena de `with` no tiene luces: el primer aviso lo dice)
    assert!(text[0].contains("no tiene luces"), "{text:?}");
    let loaded = parse_scene::<Scene>(
        &with("image_size 8192 8192\noversampling 8\nlight ambient 0 0 0 1 1 1"),
        "t.txt",
    )
    .unwrap();
    let text: Vec<String> = loaded.warnings.iter().map(ToString::to_string).collect();
    insta::assert_snapshot!("muchos_rayos", text.join("\n"));
    assert!(text[0].contains("4294967296"));
    // La escena de referencia (640 × 640 × 2 × 2) no avisa, ni la del
    // Apéndice 2 más grande (3840 × 2400 × 4 × 4).
    for file in [FINAL, APENDICE] {
        let text = std::fs::read_to_string(file).unwrap();
        let loaded = parse_scene::<Scene>(&text, file).unwrap();
        assert!(loaded.warnings.is_empty(), "{:?}", loaded.warnings);
    }
}

// ---------------------------------------------------------------------------
// La imagen: Fig. 3.5.5

/// La tesis dice que la Fig. 3.5.5 «fue generada con la referencia de la
/// implementación final (figura 3.5.6)» (L2946–L2947): es la escena final,
/// no la de la Fig. 3.5.4, con oversampling 1 (izquierda) y 4 (derecha).
const FINAL: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../escenas/proyecto2-figura-3.5.6.txt"
);
const APENDICE: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../escenas/apendice2-3840x2400.txt"
);

/// El texto de la escena con otro tamaño y otro sobremuestreo.
fn resize(text: &str, width: usize, height: usize, oversampling: u32) -> String {
    let mut out: String = text
        .lines()
        .filter(|l| !l.starts_with("image_size") && !l.starts_with("oversampling"))
        .map(|l| format!("{l}\n"))
        .collect();
    out.push_str(&format!(
        "image_size {width} {height}\noversampling {oversampling}\n"
    ));
    out
}

/// La energía de alta frecuencia de la imagen a 8 bits: la suma de los
/// cuadrados de las diferencias entre píxeles vecinos (horizontales y
/// verticales), en los tres canales. Los escalones de un borde con dientes
/// de sierra la suben; un borde suavizado reparte el salto en varios píxeles
/// y la baja.
fn edge_energy(image: &Image) -> f64 {
    let rgb = image.to_rgb8();
    let (w, h) = (image.width, image.height);
    let at = |x: usize, y: usize, c: usize| f64::from(rgb[(y * w + x) * 3 + c]);
    let mut energy = 0.0;
    for y in 0..h {
        for x in 0..w {
            for c in 0..3 {
                if x + 1 < w {
                    energy += (at(x + 1, y, c) - at(x, y, c)).powi(2);
                }
                if y + 1 < h {
                    energy += (at(x, y + 1, c) - at(x, y, c)).powi(2);
                }
            }
        }
    }
    energy
}

#[test]
fn figura_3_5_5_oversampling_1_y_4() {
    // A 320 × 320 (la mitad de lado de la Fig. 3.5.6) para que la prueba sea
    // rápida; los dientes de sierra se ven igual.
    let text = std::fs::read_to_string(FINAL).expect("falta escenas/proyecto2-figura-3.5.6.txt");
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/golden");
    let mut images = Vec::new();
    for os in [1, 4] {
        let scene = load::<Scene>(&resize(&text, 320, 320, os));
        assert_eq!(scene.oversampling, os);
        let image = Oversampled::new(&scene).render();
        assert!(image.data.iter().all(|c| c.is_finite()), "ningún píxel NaN");
        check_golden(&image, &dir.join(format!("figura-3.5.5-os{os}.png"))).unwrap();
        images.push(image);
    }
    let (e1, e4) = (edge_energy(&images[0]), edge_energy(&images[1]));
    eprintln!("ENERGIA {e1} {e4}");
    assert!(e4 < 0.8 * e1, "energía de bordes: os 1 = {e1}, os 4 = {e4}");
    // Lejos de los bordes la imagen casi no cambia: el sobremuestreo no
    // cambia la luz de la escena, sólo suaviza.
    let mean =
        |i: &Image| i.data.iter().map(|c| c.r + c.g + c.b).sum::<f64>() / i.data.len() as f64;
    assert_abs_diff_eq!(mean(&images[0]), mean(&images[1]), epsilon = 0.01);
}
