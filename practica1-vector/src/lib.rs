#![doc = include_str!("../README.md")]

use std::fmt;
use std::ops::{Add, Div, Mul, Neg, Sub};

use approx::{AbsDiffEq, RelativeEq, UlpsEq};

/// Un vector (o un punto) del espacio de tres dimensiones, con componentes `f64`.
///
/// Es un tipo de valor: se copia al asignarlo y ninguna operación lo modifica
/// (la tesis usa `normalize!`, que cambia el objeto; aquí `normalize` devuelve
/// un vector nuevo).
#[derive(Clone, Copy, PartialEq, Default)]
pub struct Vector3 {
    /// Componente x.
    pub x: f64,
    /// Componente y.
    pub y: f64,
    /// Componente z.
    pub z: f64,
}

impl fmt::Debug for Vector3 {
    /// Como el `Debug` derivado, `Vector3 { x: …, y: …, z: … }`, pero
    /// siempre en una línea (también con `{:#?}`): así una prueba de
    /// `proptest` que falla muestra su entrada en una línea por valor.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "Vector3 {{ x: {:?}, y: {:?}, z: {:?} }}",
            self.x, self.y, self.z
        )
    }
}

impl Vector3 {
    /// El vector cero.
    pub const ZERO: Vector3 = Vector3::new(0.0, 0.0, 0.0);
    /// El eje x unitario, x̂.
    pub const X: Vector3 = Vector3::new(1.0, 0.0, 0.0);
    /// El eje y unitario, ŷ.
    pub const Y: Vector3 = Vector3::new(0.0, 1.0, 0.0);
    /// El eje z unitario, ẑ.
    pub const Z: Vector3 = Vector3::new(0.0, 0.0, 1.0);

    /// Construye el vector (x, y, z).
    pub const fn new(x: f64, y: f64, z: f64) -> Vector3 {
        Vector3 { x, y, z }
    }

    // ANCHOR: dot
    /// Producto escalar (punto): `a·b = ax·bx + ay·by + az·bz`.
    pub fn dot(self, v: Vector3) -> f64 {
        self.x * v.x + self.y * v.y + self.z * v.z
    }
    // ANCHOR_END: dot

    // ANCHOR: cross
    /// Producto vectorial (cruz): un vector perpendicular a `self` y a `v`,
    /// orientado por la regla de la mano derecha (x̂ × ŷ = ẑ).
    ///
    /// Fe de erratas I-3: el ANEXO 1 calcula otra cosa y refleja todas las imágenes.
    pub fn cross(self, v: Vector3) -> Vector3 {
        Vector3::new(
            self.y * v.z - self.z * v.y,
            self.z * v.x - self.x * v.z,
            self.x * v.y - self.y * v.x,
        )
    }
    // ANCHOR_END: cross

    // ANCHOR: module
    /// Módulo (magnitud, norma euclidiana): `√(v·v)`.
    pub fn module(self) -> f64 {
        self.dot(self).sqrt()
    }
    // ANCHOR_END: module

    // ANCHOR: normalize
    /// El vector unitario con la dirección de `self`: `v / |v|`.
    ///
    /// Contrato (fe de erratas I-5): si el módulo es cero o no es finito, el
    /// resultado no es un número (componentes NaN) en vez de un vector
    /// engañoso. Para decidir qué hacer con ese caso usa [`Vector3::try_normalize`].
    pub fn normalize(self) -> Vector3 {
        self / self.module()
    }
    // ANCHOR_END: normalize

    // ANCHOR: try_normalize
    /// La forma falible de [`Vector3::normalize`]: `None` si el vector es cero
    /// (o tan pequeño que su módulo no se puede invertir) o no es finito.
    pub fn try_normalize(self) -> Option<Vector3> {
        let m = self.module();
        if m.is_finite() && m > 0.0 && (1.0 / m).is_finite() {
            Some(self / m)
        } else {
            None
        }
    }
    // ANCHOR_END: try_normalize

    /// La mayor de las componentes en valor absoluto (norma infinito).
    pub fn max_abs(self) -> f64 {
        self.x.abs().max(self.y.abs()).max(self.z.abs())
    }

    /// `true` si las tres componentes son finitas (ni NaN ni ±∞).
    pub fn is_finite(self) -> bool {
        self.x.is_finite() && self.y.is_finite() && self.z.is_finite()
    }
}

// ANCHOR: operators
impl Add for Vector3 {
    type Output = Vector3;
    /// Suma componente a componente.
    fn add(self, v: Vector3) -> Vector3 {
        Vector3::new(self.x + v.x, self.y + v.y, self.z + v.z)
    }
}

impl Sub for Vector3 {
    type Output = Vector3;
    /// Resta componente a componente.
    fn sub(self, v: Vector3) -> Vector3 {
        Vector3::new(self.x - v.x, self.y - v.y, self.z - v.z)
    }
}

impl Mul<f64> for Vector3 {
    type Output = Vector3;
    /// Producto por un escalar: `v * k`.
    fn mul(self, k: f64) -> Vector3 {
        Vector3::new(self.x * k, self.y * k, self.z * k)
    }
}

impl Neg for Vector3 {
    type Output = Vector3;
    /// El vector opuesto, `-v`.
    fn neg(self) -> Vector3 {
        Vector3::new(-self.x, -self.y, -self.z)
    }
}

impl Mul<Vector3> for f64 {
    type Output = Vector3;
    /// Producto por un escalar escrito a la izquierda: `k * v`.
    fn mul(self, v: Vector3) -> Vector3 {
        v * self
    }
}

impl Div<f64> for Vector3 {
    type Output = Vector3;
    /// División entre un escalar: `v / k`.
    fn div(self, k: f64) -> Vector3 {
        Vector3::new(self.x / k, self.y / k, self.z / k)
    }
}
// ANCHOR_END: operators

impl fmt::Display for Vector3 {
    /// Formato `(x, y, z)`; respeta la precisión pedida (`{:.3}`).
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match f.precision() {
            Some(p) => write!(f, "({:.p$}, {:.p$}, {:.p$})", self.x, self.y, self.z),
            None => write!(f, "({:?}, {:?}, {:?})", self.x, self.y, self.z),
        }
    }
}

impl AbsDiffEq for Vector3 {
    type Epsilon = f64;
    fn default_epsilon() -> f64 {
        f64::default_epsilon()
    }
    fn abs_diff_eq(&self, other: &Self, epsilon: f64) -> bool {
        self.x.abs_diff_eq(&other.x, epsilon)
            && self.y.abs_diff_eq(&other.y, epsilon)
            && self.z.abs_diff_eq(&other.z, epsilon)
    }
}

impl RelativeEq for Vector3 {
    fn default_max_relative() -> f64 {
        f64::default_max_relative()
    }
    fn relative_eq(&self, other: &Self, epsilon: f64, max_relative: f64) -> bool {
        self.x.relative_eq(&other.x, epsilon, max_relative)
            && self.y.relative_eq(&other.y, epsilon, max_relative)
            && self.z.relative_eq(&other.z, epsilon, max_relative)
    }
}

impl UlpsEq for Vector3 {
    fn default_max_ulps() -> u32 {
        f64::default_max_ulps()
    }
    fn ulps_eq(&self, other: &Self, epsilon: f64, max_ulps: u32) -> bool {
        self.x.ulps_eq(&other.x, epsilon, max_ulps)
            && self.y.ulps_eq(&other.y, epsilon, max_ulps)
            && self.z.ulps_eq(&other.z, epsilon, max_ulps)
    }
}
