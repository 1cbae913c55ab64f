//! Comparación con imágenes de referencia («golden images») para las pruebas.
//!
//! Cuando una imagen no coincide con su referencia, [`check_golden`] escribe
//! dos PNG bajo la carpeta `target/` del espacio de trabajo, en
//! `target/referencias-fallidas/`, con la misma ruta que la referencia:
//! la imagen obtenida (`….obtenida.png`) y la diferencia
//! (`….diferencia.png`), y el mensaje dice dónde. Por ejemplo, para
//! `practica8-reflexion/tests/golden/figura-3.5.4.png`:
//!
//! ```text
//! target/referencias-fallidas/practica8-reflexion/tests/golden/figura-3.5.4.obtenida.png
//! target/referencias-fallidas/practica8-reflexion/tests/golden/figura-3.5.4.diferencia.png
//! ```

use std::path::{Path, PathBuf};

use practica2_color::{Color, Image};

use crate::check::Show;
use crate::registro;

/// Cuánto difieren dos imágenes del mismo tamaño, a 8 bits por canal.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Difference {
    /// Píxeles en los que algún canal difiere en más de 1 nivel.
    pub pixels: usize,
    /// La mayor diferencia en un canal, en niveles (0–255).
    pub max_level: u8,
    /// Píxeles en total.
    pub total: usize,
}

/// Un color a 8 bits por canal, como `Color::to_rgb8` de la Práctica II,
/// pero con el código de este crate: lo que el estudiante escribe no decide
/// si su imagen se parece a la referencia.
fn rgb8(c: Color) -> [u8; 3] {
    // `as u8` satura y convierte NaN en 0.
    let channel = |v: f64| (v.clamp(0.0, 1.0) * 255.0).round() as u8;
    [channel(c.r), channel(c.g), channel(c.b)]
}

/// La mayor diferencia, en niveles de 8 bits, entre los canales de dos colores.
fn level_difference(a: Color, b: Color) -> u8 {
    rgb8(a)
        .iter()
        .zip(rgb8(b))
        .map(|(x, y)| x.abs_diff(y))
        .max()
        .unwrap_or(0)
}

/// Lee un PNG (la referencia) con el código de este crate.
pub fn load_png(path: &Path) -> Result<Image, String> {
    let img = image::open(path)
        .map_err(|e| format!("{}: {e}", path.display()))?
        .to_rgb8();
    let (w, h) = img.dimensions();
    let data = img
        .pixels()
        .map(|p| {
            let [r, g, b] = p.0.map(|v| f64::from(v) / 255.0);
            Color { r, g, b }
        })
        .collect();
    Ok(Image {
        width: w as usize,
        height: h as usize,
        data,
    })
}

/// Una imagen como PNG, con el código de este crate.
fn to_png(image: &Image) -> Result<Vec<u8>, String> {
    let bytes: Vec<u8> = image.data.iter().flat_map(|c| rgb8(*c)).collect();
    let mut out = Vec::new();
    let encoder = image::codecs::png::PngEncoder::new(&mut out);
    image::ImageEncoder::write_image(
        encoder,
        &bytes,
        image.width as u32,
        image.height as u32,
        image::ExtendedColorType::Rgb8,
    )
    .map_err(|e| e.to_string())?;
    Ok(out)
}

/// Comparar una imagen con otra: `image.difference(&reference)`.
pub trait Compare {
    /// Compara a 8 bits con otra imagen del mismo tamaño (`None` si el tamaño difiere).
    fn difference(&self, other: &Image) -> Option<Difference>;
    /// La imagen de la diferencia con `reference` (del mismo tamaño): en rojo
    /// los píxeles que difieren en más de un nivel (más claro cuanto más
    /// difieren), y la referencia en gris oscuro en los demás, para ver
    /// dónde están.
    fn difference_image(&self, reference: &Image) -> Image;
}

impl Compare for Image {
    fn difference(&self, other: &Image) -> Option<Difference> {
        if (self.width, self.height) != (other.width, other.height) {
            return None;
        }
        let mut pixels = 0;
        let mut max_level = 0;
        for (a, b) in self.data.iter().zip(&other.data) {
            let d = level_difference(*a, *b);
            max_level = max_level.max(d);
            pixels += usize::from(d > 1);
        }
        Some(Difference {
            pixels,
            max_level,
            total: self.data.len(),
        })
    }

    fn difference_image(&self, reference: &Image) -> Image {
        let data = self
            .data
            .iter()
            .zip(&reference.data)
            .map(|(a, b)| {
                let d = level_difference(*a, *b);
                if d > 1 {
                    Color {
                        r: 0.5 + f64::from(d) / 510.0,
                        g: 0.0,
                        b: 0.0,
                    }
                } else {
                    let [r, g, b] = rgb8(*b);
                    let luma = (0.299 * f64::from(r) + 0.587 * f64::from(g) + 0.114 * f64::from(b))
                        / 255.0;
                    let v = 0.3 * luma;
                    Color { r: v, g: v, b: v }
                }
            })
            .collect();
        Image {
            width: self.width,
            height: self.height,
            data,
        }
    }
}

/// La tolerancia de las pruebas de imagen: como mucho esta fracción de los
/// píxeles puede diferir en más de un nivel (los píxeles de borde, donde un
/// rayo roza una silueta y el último bit de una operación decide).
pub const GOLDEN_TOLERANCE: f64 = 0.001;

/// La carpeta donde se escriben las imágenes de una comparación fallida:
/// `target/referencias-fallidas/` del espacio de trabajo (la carpeta de
/// compilación de las pruebas; la temporal del sistema si no se encuentra).
pub fn failure_dir() -> PathBuf {
    // El ejecutable de una prueba vive en target/<perfil>/deps/.
    std::env::current_exe()
        .ok()
        .and_then(|exe| {
            let deps = exe.parent()?;
            (deps.file_name()? == "deps").then_some(())?;
            Some(deps.parent()?.parent()?.join("referencias-fallidas"))
        })
        .unwrap_or_else(|| std::env::temp_dir().join("referencias-fallidas"))
}

/// Dónde se guardan la imagen obtenida y la diferencia de la referencia
/// `path`: la ruta de la referencia desde la carpeta del *crate* (la que
/// contiene `tests/`), dentro de [`failure_dir`].
pub fn failure_paths(path: &Path) -> (PathBuf, PathBuf) {
    let parts: Vec<_> = path.components().collect();
    let from = parts
        .iter()
        .rposition(|c| c.as_os_str() == "tests")
        .map_or(parts.len().saturating_sub(1), |i| i.saturating_sub(1));
    let mut relative: PathBuf = parts[from..].iter().collect();
    relative.set_extension("");
    let base = failure_dir().join(relative);
    let with = |suffix: &str| {
        let mut name = base.as_os_str().to_owned();
        name.push(suffix);
        PathBuf::from(name)
    };
    (with(".obtenida.png"), with(".diferencia.png"))
}

/// Escribe `image` como PNG en `path`, creando las carpetas.
fn write_png(image: &Image, path: &Path) -> Result<(), String> {
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    }
    let bytes = to_png(image)?;
    std::fs::write(path, bytes).map_err(|e| format!("{}: {e}", path.display()))
}

/// Escribe la imagen obtenida y, si hay referencia del mismo tamaño, la
/// diferencia con ella, en las rutas de [`failure_paths`] para la referencia
/// `path`; devuelve el final del mensaje de la prueba, que dice dónde quedaron.
pub fn write_failure_images(image: &Image, reference: Option<&Image>, path: &Path) -> String {
    let (obtained, diff_path) = failure_paths(path);
    let mut text = match write_png(image, &obtained) {
        Ok(()) => format!("; la imagen obtenida quedó en {}", obtained.display()),
        Err(e) => return format!(" (la imagen obtenida no se pudo escribir: {e})"),
    };
    let same_size = |r: &&Image| (r.width, r.height) == (image.width, image.height);
    if let Some(reference) = reference.filter(same_size) {
        match write_png(&image.difference_image(reference), &diff_path) {
            Ok(()) => text.push_str(&format!(
                " y la diferencia (en rojo lo que cambia) en {}",
                diff_path.display()
            )),
            Err(e) => text.push_str(&format!(" (la diferencia no se pudo escribir: {e})")),
        }
    }
    text
}

/// Compara `image` con la referencia PNG `path`; un mensaje si no coinciden
/// dentro de [`GOLDEN_TOLERANCE`]. Si no coinciden, escribe la imagen obtenida
/// y la diferencia (ver [`failure_paths`]) y el mensaje dice dónde.
///
/// Con la variable de entorno `ACTUALIZAR_REFERENCIAS=1`, en vez de comparar
/// escribe la referencia (y hay que mirarla antes de confirmarla).
pub fn check_golden(image: &Image, path: &Path) -> Result<(), String> {
    let result = compare_golden(image, path);
    let label = format!("imagen {}", path.display());
    let obtained = result.as_ref().err().cloned().unwrap_or_default();
    registro::valor(&label, "golden", &[], result.is_ok(), "", &obtained);
    result
}

fn compare_golden(image: &Image, path: &Path) -> Result<(), String> {
    if std::env::var_os("ACTUALIZAR_REFERENCIAS").is_some_and(|v| v == "1") {
        return write_png(image, path);
    }
    let golden = load_png(path).map_err(|e| {
        format!("{e} (¿falta la referencia? genérala con ACTUALIZAR_REFERENCIAS=1)")
    })?;
    let Some(diff) = image.difference(&golden) else {
        return Err(format!(
            "{}: la referencia mide {}×{} y la imagen {}×{}{}",
            path.display(),
            golden.width,
            golden.height,
            image.width,
            image.height,
            write_failure_images(image, None, path)
        ));
    };
    let allowed = (diff.total as f64 * GOLDEN_TOLERANCE).floor() as usize;
    if diff.pixels > allowed {
        return Err(format!(
            "{}: se esperaban a lo más {allowed} de {} píxeles con más de 1 nivel de diferencia, se obtuvieron {}; la mayor diferencia es de {} niveles{}",
            path.display(),
            diff.total,
            diff.pixels,
            diff.max_level,
            write_failure_images(image, Some(&golden), path)
        ));
    }
    Ok(())
}

/// [`check_golden`] dentro de una prueba: falla con su mensaje.
#[track_caller]
pub fn assert_golden(image: &Image, path: &Path) {
    if let Err(message) = check_golden(image, path) {
        panic!("{message}");
    }
}

impl Show for Color {
    fn show(&self) -> String {
        (self.r, self.g, self.b).show()
    }
}
