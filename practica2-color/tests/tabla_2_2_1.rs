//! Tabla 2.2.1 de la tesis (L1030–L1033) sustituida por pruebas que se pueden
//! comprobar (fe de erratas II-8): el PPM exacto de una imagen de 3×2, la
//! conversión a 8 bits, las operaciones de color y la escritura de archivos.

use std::fs;
use std::path::{Path, PathBuf};

use apoyo::check::Row;
use apoyo::test;
use practica2_color::{Color, Image, ImageError, Material};

/// La imagen de 3×2 que sustituye a la prueba de la tesis (fe de erratas II-8):
/// rojo, verde, azul / blanco, negro, gris (0.5, 0.5, 0.5).
fn imagen_3x2() -> Image {
    let mut img = Image::new(3, 2);
    img.set(0, 0, Color::new(1.0, 0.0, 0.0));
    img.set(1, 0, Color::new(0.0, 1.0, 0.0));
    img.set(2, 0, Color::new(0.0, 0.0, 1.0));
    img.set(0, 1, Color::WHITE);
    img.set(1, 1, Color::BLACK);
    img.set(2, 1, Color::gray(0.5));
    img
}

/// Un directorio temporal propio de cada prueba que se borra al terminar.
struct DirTemporal(PathBuf);

impl DirTemporal {
    fn new(nombre: &str) -> DirTemporal {
        let dir =
            std::env::temp_dir().join(format!("practica2-color-{}-{}", nombre, std::process::id()));
        let _ = fs::remove_dir_all(&dir);
        fs::create_dir_all(&dir).expect("crear el directorio temporal");
        DirTemporal(dir)
    }

    fn path(&self, archivo: &str) -> PathBuf {
        self.0.join(archivo)
    }

    fn archivos(&self) -> Vec<String> {
        fs::read_dir(&self.0)
            .expect("leer el directorio temporal")
            .map(|e| {
                e.expect("entrada")
                    .file_name()
                    .to_string_lossy()
                    .into_owned()
            })
            .collect()
    }
}

impl Drop for DirTemporal {
    fn drop(&mut self) {
        let _ = fs::remove_dir_all(&self.0);
    }
}

/// La fila `n` de la tabla de este cuaderno (la tesis sólo tiene la fila
/// «NA → test.ppm», fe de erratas II-8).
fn fila(n: u32, what: &str) -> Row {
    Row::new("Tabla 2.2.1", n, what)
}

// ---------------------------------------------------------------------------
// El PPM de texto (P3)
// ---------------------------------------------------------------------------

#[test]
fn fila_01_generacion_de_un_archivo_ppm() {
    // El cuaderno REDONDEA (0.5 · 255 = 127.5 → 128); la tesis trunca con
    // `to_i` y escribe `127 127 127` en el último píxel (fe de erratas II-2).
    let ppm = imagen_3x2().to_ppm();
    fila(1, "el PPM de la imagen de 3×2")
        .anexo("«… 127 127 127» en la última fila", "II-2")
        .eq(
            ppm.as_str(),
            "P3\n3 2\n255\n255 0 0 0 255 0 0 0 255\n255 255 255 0 0 0 128 128 128\n",
        );
    insta::assert_snapshot!("generacion_de_un_archivo_ppm", ppm);
}

#[test]
fn fila_02_ppm_de_una_imagen_nueva_es_negro() {
    // Fe de erratas II-3: la tesis crea la imagen vacía y `to_PPM` falla.
    fila(2, "el PPM de Image::new(2, 2)").erratum("II-3").eq(
        Image::new(2, 2).to_ppm().as_str(),
        "P3\n2 2\n255\n0 0 0 0 0 0\n0 0 0 0 0 0\n",
    );
}

/// Una imagen de 40×2 con valores de 1, 2 y 3 cifras.
fn imagen_ancha() -> Image {
    let mut img = Image::new(40, 2);
    for y in 0..2 {
        for x in 0..40 {
            let t = (x + 40 * y) as f64 / 79.0;
            img.set(x, y, Color::new(t, 1.0 - t, (t * 7.0) % 1.0));
        }
    }
    img
}

#[test]
fn fila_03_ppm_lineas_de_a_lo_mas_70_caracteres() {
    let row = fila(
        3,
        "líneas de a lo más 70 caracteres, sin espacios sobrantes",
    )
    .erratum("II-4");
    let img = imagen_ancha();
    let ppm = img.to_ppm();
    let lineas: Vec<&str> = ppm.lines().collect();
    row.eq(&lineas[..3], &["P3", "40 2", "255"][..]);
    for (i, l) in lineas.iter().enumerate() {
        let row = row.with(format!("línea {i}"));
        row.holds(
            l.len() <= 70,
            "a lo más 70 caracteres",
            format!("{} en {l:?}", l.len()),
        );
        row.holds(
            !l.starts_with(' ') && !l.ends_with(' '),
            "ningún espacio al principio ni al final",
            format!("{l:?}"),
        );
    }
    // 240 valores (de 1 a 3 cifras y un espacio) no caben en 2 líneas de 70
    // caracteres: hubo cortes.
    row.holds(
        lineas.len() > 3 + 2 * 2,
        "más de 7 líneas (la cabecera y filas cortadas)",
        format!("{} líneas", lineas.len()),
    );
}

#[test]
fn fila_04_ppm_conserva_todos_los_valores_en_orden() {
    let row = fila(4, "los 240 valores del PPM de 40×2, en orden");
    let img = imagen_ancha();
    let ppm = img.to_ppm();
    let valores: Vec<u8> = ppm
        .lines()
        .skip(3)
        .flat_map(str::split_whitespace)
        .map(|t| {
            t.parse()
                .unwrap_or_else(|_| row.fail("números de 0 a 255", &format!("{t:?}")))
        })
        .collect();
    row.eq(valores.len(), 40 * 2 * 3);
    row.eq(&valores[..], &img.to_rgb8()[..]);
    // Y no son todos iguales: la prueba vería un orden equivocado. El píxel
    // (0, 0) es (0, 1, 0) → 0 255 0; el (1, 0), con t = 1/79, es
    // (0.0127, 0.987, 0.0886) → 3 252 23.
    row.eq(&valores[..6], &[0, 255, 0, 3, 252, 23][..]);
}

#[test]
fn fila_05_ppm_cada_fila_empieza_en_una_linea_nueva() {
    // Las líneas cortadas de la fila 0 deben sumar exactamente sus 120
    // valores: la fila 1 no puede empezar a media línea.
    let row = fila(5, "cada fila de la imagen empieza en una línea nueva");
    let ppm = imagen_ancha().to_ppm();
    let mut acumulado = 0;
    let mut finales = Vec::new();
    for linea in ppm.lines().skip(3) {
        acumulado += linea.split_whitespace().count();
        finales.push(acumulado);
    }
    row.holds(
        finales.contains(&120),
        "una línea que termine justo en el valor 120 (el fin de la fila 0)",
        format!("líneas que terminan en los valores {finales:?}"),
    );
    row.eq(finales.last(), Some(&240));
}

// ---------------------------------------------------------------------------
// El PPM binario (P6)
// ---------------------------------------------------------------------------

#[test]
fn fila_06_ppm_binario() {
    let mut img = Image::new(2, 1);
    img.set(0, 0, Color::new(1.0, 0.5, 0.0));
    img.set(1, 0, Color::new(0.2, 0.4, 0.6));
    let mut esperado = b"P6\n2 1\n255\n".to_vec();
    // 0.2·255 = 51, 0.4·255 = 102, 0.6·255 = 153 (exactos tras redondear).
    esperado.extend_from_slice(&[255, 128, 0, 51, 102, 153]);
    fila(6, "el PPM binario de 2×1").eq(img.to_ppm_binary(), esperado);
}

// ---------------------------------------------------------------------------
// Conversión a 8 bits: recortar a [0, 1], multiplicar por 255, redondear
// ---------------------------------------------------------------------------

#[test]
fn fila_07_color_a_8_bits_redondea() {
    // 0.5 · 255 = 127.5 → 128.
    fila(7, "(0, 0.5, 1) a 8 bits")
        .anexo("[0, 127, 255]", "II-2")
        .eq(Color::new(0.0, 0.5, 1.0).to_rgb8(), [0, 128, 255]);
}

#[test]
fn fila_08_color_a_8_bits_recorta() {
    // 1.2 → 1 → 255, −0.1 → 0, 0.999 · 255 = 254.745 → 255.
    fila(8, "(1.2, −0.1, 0.999) a 8 bits")
        .anexo("[255, 0, 254]", "II-2")
        .eq(Color::new(1.2, -0.1, 0.999).to_rgb8(), [255, 0, 255]);
}

#[test]
fn fila_09_color_a_8_bits_valores_pequenos() {
    // 0.51 → 1, 1.02 → 1, 127.9845 → 128.
    fila(9, "(0.002, 0.004, 0.5019) a 8 bits")
        .anexo("[0, 1, 127]", "II-2")
        .eq(Color::new(0.002, 0.004, 0.5019).to_rgb8(), [1, 1, 128]);
}

#[test]
fn fila_10_color_a_8_bits_nan_e_infinitos() {
    // NaN → 0; +∞ se recorta a 1 → 255; −∞ a 0.
    fila(10, "(NaN, ∞, −∞) a 8 bits").eq(
        Color::new(f64::NAN, f64::INFINITY, f64::NEG_INFINITY).to_rgb8(),
        [0, 255, 0],
    );
}

#[test]
fn fila_11_color_a_8_bits_frontera_del_redondeo() {
    // 1.49/255 → 1.49 → 1 y 1.51/255 → 1.51 → 2.
    fila(11, "(1.49/255, 1.51/255, 0) a 8 bits").eq(
        Color::new(1.49 / 255.0, 1.51 / 255.0, 0.0).to_rgb8(),
        [1, 2, 0],
    );
}

#[test]
fn fila_12_imagen_a_8_bits_fila_por_fila() {
    fila(12, "la imagen de 3×2 a 8 bits").eq(
        imagen_3x2().to_rgb8(),
        vec![
            255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255, 0, 0, 0, 128, 128, 128,
        ],
    );
}

// ---------------------------------------------------------------------------
// Operaciones de color
// ---------------------------------------------------------------------------

#[test]
fn fila_13_suma_de_colores() {
    // 0.1 + 0.4 = 0.5, 0.2 + 0.5 = 0.7, 0.3 + 0.9 = 1.2 (con el redondeo de
    // f64: se compara con tolerancia).
    let c = Color::new(0.1, 0.2, 0.3) + Color::new(0.4, 0.5, 0.9);
    fila(13, "(0.1, 0.2, 0.3) + (0.4, 0.5, 0.9)").near(c, Color::new(0.5, 0.7, 1.2), 1e-15);
    let mut d = Color::new(0.25, 0.0, 1.0);
    d += Color::new(0.25, 0.5, 0.5);
    fila(13, "(0.25, 0, 1) += (0.25, 0.5, 0.5)").eq(d, Color::new(0.5, 0.5, 1.5));
}

#[test]
fn fila_14_color_por_escalar() {
    fila(14, "(0.25, 0.5, 1) · 2").eq(Color::new(0.25, 0.5, 1.0) * 2.0, Color::new(0.5, 1.0, 2.0));
    fila(14, "2 · (0.25, 0.5, 1)").eq(2.0 * Color::new(0.25, 0.5, 1.0), Color::new(0.5, 1.0, 2.0));
    fila(14, "(0.5, 1, 2) / 2").eq(Color::new(0.5, 1.0, 2.0) / 2.0, Color::new(0.25, 0.5, 1.0));
}

#[test]
fn fila_15_color_por_color_canal_a_canal() {
    // Producto de Hadamard (fe de erratas II-7): luz blanca tenue sobre
    // una superficie roja refleja sólo rojo.
    let luz = Color::new(0.5, 0.5, 0.25);
    let superficie = Color::new(1.0, 0.0, 0.5);
    fila(15, "(0.5, 0.5, 0.25) ⊙ (1, 0, 0.5)")
        .erratum("II-7")
        .eq(luz * superficie, Color::new(0.5, 0.0, 0.125));
}

#[test]
fn fila_16_suma_de_muchos_colores() {
    let total: Color = [
        Color::new(0.25, 0.0, 0.0),
        Color::new(0.0, 0.5, 0.0),
        Color::WHITE,
    ]
    .into_iter()
    .sum();
    fila(16, "la suma (.sum()) de tres colores").eq(total, Color::new(1.25, 1.5, 1.0));
}

// ---------------------------------------------------------------------------
// La imagen
// ---------------------------------------------------------------------------

#[test]
fn fila_17_imagen_nueva_reservada_en_negro() {
    // Fe de erratas II-3.
    let row = fila(17, "Image::new(4, 3)").erratum("II-3");
    let img = Image::new(4, 3);
    row.eq((img.width, img.height), (4, 3));
    row.eq(img.data.len(), 12);
    row.eq(img.data.iter().all(|&c| c == Color::BLACK), true);
}

#[test]
fn fila_18_imagen_guarda_por_filas() {
    let row = fila(18, "el píxel (x, y) está en data[y · ancho + x]");
    let mut img = Image::new(3, 2);
    let c = Color::new(0.1, 0.2, 0.3);
    img.set(2, 1, c);
    row.eq(img.get(2, 1), c);
    row.eq(img.data[img.width + 2], c); // y · ancho + x
    row.eq(img.get(1, 1), Color::BLACK);
    row.eq(img.get(2, 0), Color::BLACK);
}

// ---------------------------------------------------------------------------
// Archivos
// ---------------------------------------------------------------------------

#[test]
fn fila_19_png_ida_y_vuelta() {
    let row = fila(19, "guardar un PNG y leerlo");
    let dir = DirTemporal::new("png");
    let ruta = dir.path("prueba.png");
    let img = imagen_ancha();
    row.ok(img.save(&ruta), "guardar el PNG sin error");
    let leida = row.ok(Image::load_png(&ruta), "leer el PNG");
    row.eq((leida.width, leida.height), (40, 2));
    row.eq(leida.to_rgb8(), img.to_rgb8());
    // No queda el temporal de la escritura atómica.
    row.eq(dir.archivos(), vec!["prueba.png".to_string()]);
}

#[test]
fn fila_20_guardar_ppm_escribe_el_p3() {
    // La extensión se reconoce sin importar mayúsculas: `.PPM` es un PPM.
    let row = fila(20, "guardar «prueba.PPM»");
    let dir = DirTemporal::new("ppm");
    let ruta = dir.path("prueba.PPM");
    let img = imagen_3x2();
    row.ok(img.save(&ruta), "guardar el PPM sin error");
    let texto = row.ok(fs::read_to_string(&ruta), "leer el archivo");
    row.eq(texto, img.to_ppm());
    row.eq(dir.archivos(), vec!["prueba.PPM".to_string()]);
}

#[test]
fn fila_21_guardar_con_extension_desconocida_falla() {
    let dir = DirTemporal::new("formato");
    for nombre in ["prueba.jpg", "prueba", "prueba.ppm.txt"] {
        let row = fila(21, "guardar con una extensión que no es .png ni .ppm").with(nombre);
        let ruta = dir.path(nombre);
        match imagen_3x2().save(&ruta) {
            Err(ImageError::Format(p)) => row.holds(
                p == ruta,
                format!("Err(ImageError::Format({}))", ruta.display()),
                format!("Err(ImageError::Format({}))", p.display()),
            ),
            otro => row.fail("Err(ImageError::Format(…))", &format!("{otro:?}")),
        }
        row.holds(
            !Path::new(&ruta).exists(),
            "que no se cree el archivo",
            "el archivo existe",
        );
    }
    fila(21, "guardar con una extensión que no es .png ni .ppm").eq(dir.archivos(), Vec::new());
}

// ---------------------------------------------------------------------------
// Material
// ---------------------------------------------------------------------------

#[test]
fn fila_22_material_predeterminado() {
    // Blanco mate: diffuse 1, sin brillo, reflejo ni transparencia, e ior 1
    // (el aire). La tesis usa ior = 0.0, que apaga la refracción.
    let row = fila(22, "Material::default()");
    let m = Material::default();
    row.clone().anexo("ior = 0", "VIII-6").eq(m.ior, 1.0);
    row.eq(m.color, Color::WHITE);
    row.eq(
        (m.diffuse, m.specular, m.reflect, m.transmit),
        (1.0, 0.0, 0.0, 0.0),
    );
    row.eq(m.shininess, 0.0);
}

#[test]
fn fila_23_material_mate() {
    let row = fila(23, "Material::flat(rojo)");
    let rojo = Color::new(1.0, 0.0, 0.0);
    let m = Material::flat(rojo);
    row.eq(m.color, rojo);
    row.eq(m.ior, 1.0);
    row.eq(m.diffuse, 1.0);
    row.eq(
        (m.specular, m.shininess, m.reflect, m.transmit),
        (0.0, 0.0, 0.0, 0.0),
    );
}
