use std::ops::{Add, AddAssign, Div, Mul};

use approx::AbsDiffEq;

/// Un color RGB con componentes reales; 0 es nada de luz y 1 es el máximo que
/// una imagen de 8 bits puede mostrar.
///
/// Los cálculos de iluminación pueden pasar de 1 (dos luces sobre el mismo
/// punto): el color sólo se recorta al convertirlo a 8 bits ([`Color::to_rgb8`]).
#[derive(Clone, Copy, PartialEq, Default)]
pub struct Color {
    /// Rojo.
    pub r: f64,
    /// Verde.
    pub g: f64,
    /// Azul.
    pub b: f64,
}

impl std::fmt::Debug for Color {
    /// Como el `Debug` derivado, `Color { r: …, g: …, b: … }`, pero
    /// siempre en una línea (también con `{:#?}`): así una prueba de
    /// `proptest` que falla muestra su entrada en una línea por valor.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "Color {{ r: {:?}, g: {:?}, b: {:?} }}",
            self.r, self.g, self.b
        )
    }
}

impl Color {
    /// Negro, (0, 0, 0): el color de fondo.
    pub const BLACK: Color = Color::new(0.0, 0.0, 0.0);
    /// Blanco, (1, 1, 1).
    pub const WHITE: Color = Color::new(1.0, 1.0, 1.0);

    /// Construye el color (r, g, b).
    pub const fn new(r: f64, g: f64, b: f64) -> Color {
        Color { r, g, b }
    }

    /// Un gris (v, v, v).
    pub const fn gray(v: f64) -> Color {
        Color::new(v, v, v)
    }

    // ANCHOR: to_rgb8
    /// Convierte a 8 bits por canal.
    ///
    /// Regla: cada canal se recorta a [0, 1], se multiplica por 255 y se
    /// **redondea** al entero más cercano (0.5 → 128). Un NaN da 0. La tesis
    /// trunca (`to_i`, 0.5 → 127; fe de erratas II-2). Redondeando, cada
    /// canal guardado está a lo más a medio nivel (0.5/255) del valor
    /// calculado, y un error de cálculo menor que medio nivel mueve el canal
    /// a lo más un nivel (y sólo cerca de la frontera entre dos niveles).
    pub fn to_rgb8(self) -> [u8; 3] {
        // `as u8` satura y convierte NaN en 0.
        let channel = |v: f64| (v.clamp(0.0, 1.0) * 255.0).round() as u8;
        [channel(self.r), channel(self.g), channel(self.b)]
    }
    // ANCHOR_END: to_rgb8

    /// El color de un píxel de 8 bits por canal (cada nivel entre 255): lo
    /// que se lee de un PNG, sea una imagen de referencia, una textura o un
    /// trozo de un render.
    pub fn from_rgb8(p: [u8; 3]) -> Color {
        Color::new(
            f64::from(p[0]) / 255.0,
            f64::from(p[1]) / 255.0,
            f64::from(p[2]) / 255.0,
        )
    }

    /// `true` si los tres canales son finitos.
    pub fn is_finite(self) -> bool {
        self.r.is_finite() && self.g.is_finite() && self.b.is_finite()
    }

    /// El canal de mayor valor.
    pub fn max_channel(self) -> f64 {
        self.r.max(self.g).max(self.b)
    }
}

// ANCHOR: operators
impl Add for Color {
    type Output = Color;
    /// Suma canal a canal (dos luces que se suman).
    fn add(self, c: Color) -> Color {
        Color::new(self.r + c.r, self.g + c.g, self.b + c.b)
    }
}

impl Mul<f64> for Color {
    type Output = Color;
    /// Escala los tres canales.
    fn mul(self, k: f64) -> Color {
        Color::new(self.r * k, self.g * k, self.b * k)
    }
}

impl Mul for Color {
    type Output = Color;
    /// Producto canal a canal (de Hadamard): la luz `self` que refleja una
    /// superficie de color `c` (fe de erratas II-7).
    fn mul(self, c: Color) -> Color {
        Color::new(self.r * c.r, self.g * c.g, self.b * c.b)
    }
}
// ANCHOR_END: operators

impl Mul<Color> for f64 {
    type Output = Color;
    /// Escalar por la izquierda: `k * c`.
    fn mul(self, c: Color) -> Color {
        c * self
    }
}

impl Div<f64> for Color {
    type Output = Color;
    /// Divide los tres canales (el promedio de varias muestras).
    fn div(self, k: f64) -> Color {
        Color::new(self.r / k, self.g / k, self.b / k)
    }
}

impl AddAssign for Color {
    fn add_assign(&mut self, c: Color) {
        *self = *self + c;
    }
}

impl std::iter::Sum for Color {
    fn sum<I: Iterator<Item = Color>>(iter: I) -> Color {
        iter.fold(Color::BLACK, Add::add)
    }
}

impl AbsDiffEq for Color {
    type Epsilon = f64;
    fn default_epsilon() -> f64 {
        f64::default_epsilon()
    }
    fn abs_diff_eq(&self, other: &Self, epsilon: f64) -> bool {
        self.r.abs_diff_eq(&other.r, epsilon)
            && self.g.abs_diff_eq(&other.g, epsilon)
            && self.b.abs_diff_eq(&other.b, epsilon)
    }
}
