//! Los mensajes de las tablas de pruebas.
//!
//! Cada prueba de una tabla (`tests/tabla_*.rs` de cada práctica) compara lo
//! que obtuvo con lo que esperaba por medio de una [`Row`]: una fila de la
//! tabla que sabe decir, en español y en una sola línea, qué falló:
//!
//! ```text
//! Tabla 2.1.1, fila 3 (producto vectorial v1 × v2): se esperaba (−1, 2, −1), se obtuvo (1, −2, −1); la tesis imprime (−2, 2, −1) (fe de erratas I-1)
//! ```
//!
//! Las comparaciones son las mismas que las de `assert_eq!` y las de
//! `approx` (exacta, con tolerancia absoluta o relativa); sólo cambia el
//! mensaje. Este módulo no forma parte de lo que escribe el estudiante (vive
//! en el *crate* `apoyo`, que ningún estudiante entrega): lo usan las pruebas
//! de todas las prácticas. Cada comparación, además, queda registrada para el
//! calificador ([`crate::registro`]), que la juzga por su cuenta.
//!
//! ```
//! use practica1_vector::Vector3;
//! use apoyo::check::Row;
//!
//! let fila = Row::new("Tabla 2.1.1", 4, "suma v1 + v2");
//! let v1 = Vector3::new(1.0, 2.0, 3.0);
//! fila.eq(v1 + Vector3::new(1.0, 1.0, 1.0), Vector3::new(2.0, 3.0, 4.0));
//! ```

use std::fmt;

use approx::{AbsDiffEq, RelativeEq};

use practica1_vector::Vector3;

use crate::registro;

/// Un valor tal como lo muestra un mensaje de prueba: los números sin `.0`
/// de sobra, el signo menos tipográfico (−) y los vectores como `(x, y, z)`.
pub trait Show {
    /// El texto del valor.
    fn show(&self) -> String;
}

impl Show for f64 {
    fn show(&self) -> String {
        if self.is_nan() {
            return "NaN".to_string();
        }
        if self.is_infinite() {
            return if *self > 0.0 { "∞" } else { "−∞" }.to_string();
        }
        // `{:?}` da la forma más corta que se lee de vuelta al mismo número
        // (con exponente si hace falta); se quita el `.0` de los enteros.
        let text = format!("{self:?}");
        let text = text.strip_suffix(".0").unwrap_or(&text);
        text.replace('-', "−")
    }
}

impl Show for f32 {
    fn show(&self) -> String {
        f64::from(*self).show()
    }
}

macro_rules! show_with_display {
    ($($t:ty),*) => {$(
        impl Show for $t {
            fn show(&self) -> String {
                self.to_string().replace('-', "−")
            }
        }
    )*};
}

show_with_display!(u8, u16, u32, u64, usize, i32, i64, isize, bool);

impl Show for char {
    fn show(&self) -> String {
        format!("{self:?}")
    }
}

impl Show for str {
    /// Entre comillas y con los escapes de Rust: se ven los `\n` y los espacios.
    fn show(&self) -> String {
        format!("{self:?}")
    }
}

impl Show for String {
    fn show(&self) -> String {
        self.as_str().show()
    }
}

impl<T: Show + ?Sized> Show for &T {
    fn show(&self) -> String {
        (**self).show()
    }
}

impl<T: Show> Show for Option<T> {
    fn show(&self) -> String {
        match self {
            Some(v) => format!("Some({})", v.show()),
            None => "None".to_string(),
        }
    }
}

impl<T: Show> Show for [T] {
    fn show(&self) -> String {
        let items: Vec<String> = self.iter().map(Show::show).collect();
        format!("[{}]", items.join(", "))
    }
}

impl<T: Show, const N: usize> Show for [T; N] {
    fn show(&self) -> String {
        self.as_slice().show()
    }
}

impl<T: Show> Show for Vec<T> {
    fn show(&self) -> String {
        self.as_slice().show()
    }
}

impl<A: Show, B: Show> Show for (A, B) {
    fn show(&self) -> String {
        format!("({}, {})", self.0.show(), self.1.show())
    }
}

impl<A: Show, B: Show, C: Show> Show for (A, B, C) {
    fn show(&self) -> String {
        format!("({}, {}, {})", self.0.show(), self.1.show(), self.2.show())
    }
}

impl<A: Show, B: Show, C: Show, D: Show> Show for (A, B, C, D) {
    fn show(&self) -> String {
        format!(
            "({}, {}, {}, {})",
            self.0.show(),
            self.1.show(),
            self.2.show(),
            self.3.show()
        )
    }
}

impl Show for Vector3 {
    fn show(&self) -> String {
        (self.x, self.y, self.z).show()
    }
}

/// Un valor cualquiera mostrado con su `Debug` (para los tipos sin [`Show`]:
/// errores, primitivas, luces…).
#[derive(Clone, Copy, PartialEq)]
pub struct Debugged<T>(pub T);

impl<T: fmt::Debug> Show for Debugged<T> {
    fn show(&self) -> String {
        format!("{:?}", self.0)
    }
}

/// Una fila (o un caso) de una tabla de pruebas: dónde está, qué valor
/// imprime la tesis si imprime otro, y las comparaciones que, al fallar,
/// lo dicen.
///
/// Cada comparación lleva `#[track_caller]`: el pánico señala la línea de la
/// prueba, no la de este módulo.
#[derive(Debug, Clone)]
pub struct Row {
    label: String,
    thesis: Option<String>,
}

impl Row {
    /// La fila `row` de la tabla `table`, que prueba `what`:
    /// «Tabla 2.1.1, fila 3 (producto vectorial v1 × v2)».
    pub fn new(table: &str, row: u32, what: &str) -> Row {
        Row {
            label: format!("{table}, fila {row} ({what})"),
            thesis: None,
        }
    }

    /// Una prueba que la tabla de la tesis no tiene, añadida por este
    /// cuaderno: «Tabla 2.1.1, prueba añadida (x̂ × ŷ)».
    pub fn added(table: &str, what: &str) -> Row {
        Row {
            label: format!("{table}, prueba añadida ({what})"),
            thesis: None,
        }
    }

    /// La misma fila con un detalle más en su nombre (el caso de un ciclo):
    /// «…, fila 3 (…) [N = 2, píxel (0, 4)]».
    pub fn with(&self, detail: impl fmt::Display) -> Row {
        Row {
            label: format!("{} [{detail}]", self.label),
            thesis: self.thesis.clone(),
        }
    }

    /// La tesis imprime otro valor en esta fila: el mensaje lo dice, con su
    /// fe de erratas.
    pub fn printed(mut self, value: &str, erratum: &str) -> Row {
        self.thesis = Some(format!(
            "la tesis imprime {value} (fe de erratas {erratum})"
        ));
        self
    }

    /// El programa de la tesis (el ANEXO) da otro valor en esta fila.
    pub fn anexo(mut self, value: &str, erratum: &str) -> Row {
        self.thesis = Some(format!(
            "el programa de la tesis (ANEXO) da {value} (fe de erratas {erratum})"
        ));
        self
    }

    /// La fila corrige o completa la tesis, sin un valor impreso que citar.
    pub fn erratum(mut self, erratum: &str) -> Row {
        self.thesis = Some(format!("ver la fe de erratas {erratum}"));
        self
    }

    /// El nombre de la fila, tal como encabeza sus mensajes.
    pub fn label(&self) -> &str {
        &self.label
    }

    /// El mensaje de una fila que falla.
    pub fn message(&self, expected: &str, obtained: &str) -> String {
        let mut text = format!(
            "{}: se esperaba {expected}, se obtuvo {obtained}",
            self.label
        );
        if let Some(thesis) = &self.thesis {
            text.push_str("; ");
            text.push_str(thesis);
        }
        text
    }

    /// Falla con el mensaje de la fila.
    #[track_caller]
    pub fn fail(&self, expected: &str, obtained: &str) -> ! {
        self.record("fail", &[], false, expected, obtained);
        panic!("{}", self.message(expected, obtained))
    }

    /// Falla con el mensaje de la fila, sin registrarlo otra vez.
    #[track_caller]
    fn panic(&self, expected: &str, obtained: &str) -> ! {
        panic!("{}", self.message(expected, obtained))
    }

    /// Registra una comparación para el calificador (nada si no califica).
    fn record(&self, kind: &str, tolerance: &[f64], ok: bool, expected: &str, obtained: &str) {
        registro::valor(&self.label, kind, tolerance, ok, expected, obtained);
    }

    /// Comprueba una condición; `expected` y `obtained` describen, en
    /// palabras o con valores, lo que debía pasar y lo que pasó.
    #[track_caller]
    pub fn holds(&self, condition: bool, expected: impl fmt::Display, obtained: impl fmt::Display) {
        let (expected, obtained) = (expected.to_string(), obtained.to_string());
        self.record("holds", &[], condition, &expected, &obtained);
        if !condition {
            self.panic(&expected, &obtained);
        }
    }

    /// Igualdad exacta, como `assert_eq!`.
    #[track_caller]
    pub fn eq<T: PartialEq + Show>(&self, obtained: T, expected: T) {
        let ok = obtained == expected;
        self.record("eq", &[], ok, &expected.show(), &obtained.show());
        if !ok {
            self.panic(&expected.show(), &obtained.show());
        }
    }

    /// Desigualdad, como `assert_ne!`: `obtained` no debe valer `other`.
    #[track_caller]
    pub fn ne<T: PartialEq + Show>(&self, obtained: T, other: T) {
        let ok = obtained != other;
        self.record("ne", &[], ok, &other.show(), &obtained.show());
        if !ok {
            self.panic(
                &format!("algo distinto de {}", other.show()),
                &obtained.show(),
            );
        }
    }

    /// Igualdad con una tolerancia absoluta, como
    /// `approx::assert_abs_diff_eq!(obtained, expected, epsilon = epsilon)`.
    #[track_caller]
    pub fn near<T: AbsDiffEq<Epsilon = f64> + Show>(&self, obtained: T, expected: T, epsilon: f64) {
        let ok = obtained.abs_diff_eq(&expected, epsilon);
        self.record("near", &[epsilon], ok, &expected.show(), &obtained.show());
        if !ok {
            self.panic(
                &format!("{} (± {})", expected.show(), epsilon.show()),
                &obtained.show(),
            );
        }
    }

    /// Igualdad con tolerancia relativa, como
    /// `approx::assert_relative_eq!(obtained, expected, epsilon = epsilon,
    /// max_relative = max_relative)`: basta que la diferencia no pase de
    /// `epsilon` o de `max_relative` veces el mayor de los dos valores.
    #[track_caller]
    pub fn close<T: RelativeEq<Epsilon = f64> + Show>(
        &self,
        obtained: T,
        expected: T,
        epsilon: f64,
        max_relative: f64,
    ) {
        let ok = obtained.relative_eq(&expected, epsilon, max_relative);
        let (e, o) = (expected.show(), obtained.show());
        self.record("close", &[epsilon, max_relative], ok, &e, &o);
        if !ok {
            self.panic(
                &format!(
                    "{} (error relativo ≤ {})",
                    expected.show(),
                    max_relative.show()
                ),
                &obtained.show(),
            );
        }
    }

    /// El valor de un `Option` que debía ser `Some`; `expected` dice qué
    /// se esperaba («un choque», «una dirección refractada»).
    #[track_caller]
    pub fn some<T>(&self, value: Option<T>, expected: &str) -> T {
        self.record("some", &[], value.is_some(), expected, "None");
        match value {
            Some(v) => v,
            None => self.panic(expected, "None"),
        }
    }

    /// El valor de un `Result` que debía ser `Ok`.
    #[track_caller]
    pub fn ok<T, E: fmt::Display>(&self, value: Result<T, E>, expected: &str) -> T {
        let obtained = match &value {
            Ok(_) => "Ok".to_string(),
            Err(e) => format!("el error «{e}»"),
        };
        self.record("ok", &[], value.is_ok(), expected, &obtained);
        match value {
            Ok(v) => v,
            Err(_) => self.panic(expected, &obtained),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn message_of(f: impl FnOnce() + std::panic::UnwindSafe) -> String {
        let payload = std::panic::catch_unwind(f).expect_err("debía fallar");
        payload
            .downcast_ref::<String>()
            .cloned()
            .expect("un mensaje de texto")
    }

    #[test]
    fn numbers_are_shown_without_trailing_zeros_and_with_a_real_minus() {
        assert_eq!(1.0f64.show(), "1");
        assert_eq!((-0.5f64).show(), "−0.5");
        assert_eq!(1e-20f64.show(), "1e−20");
        assert_eq!(f64::NEG_INFINITY.show(), "−∞");
        assert_eq!(f64::NAN.show(), "NaN");
        assert_eq!(Vector3::new(-1.0, 2.0, -1.0).show(), "(−1, 2, −1)");
        assert_eq!(Some([0u8, 128, 255]).show(), "Some([0, 128, 255])");
        assert_eq!("a b\n".show(), "\"a b\\n\"");
    }

    #[test]
    fn a_failing_row_names_table_row_values_and_erratum() {
        let text = message_of(|| {
            Row::new("Tabla 2.1.1", 3, "producto vectorial v1 × v2")
                .printed("(−2, 2, −1)", "I-1")
                .eq(Vector3::new(1.0, -2.0, -1.0), Vector3::new(-1.0, 2.0, -1.0));
        });
        assert_eq!(
            text,
            "Tabla 2.1.1, fila 3 (producto vectorial v1 × v2): se esperaba (−1, 2, −1), \
             se obtuvo (1, −2, −1); la tesis imprime (−2, 2, −1) (fe de erratas I-1)"
        );
    }

    #[test]
    fn tolerances_are_those_of_approx() {
        let row = Row::added("T", "x");
        row.near(1.0, 1.0 + 1e-7, 1e-6);
        row.close(100.0, 100.0 + 1e-13, f64::EPSILON, 1e-15);
        let text = message_of(|| Row::added("T", "x").near(1.0, 1.1, 1e-6));
        assert!(
            text.contains("se esperaba 1.1 (± 1e−6), se obtuvo 1"),
            "{text}"
        );
        let text = message_of(|| Row::added("T", "x").close(1.0, 1.1, 0.0, 1e-15));
        assert!(text.contains("error relativo ≤ 1e−15"), "{text}");
    }

    #[test]
    fn details_and_options() {
        let row = Row::new("Tabla 3.4.1", 2, "medio píxel");
        let text = message_of(move || row.with("N = 2").eq(0.25, 0.5));
        assert!(
            text.starts_with("Tabla 3.4.1, fila 2 (medio píxel) [N = 2]: "),
            "{text}"
        );
        let text = message_of(|| {
            Row::added("T", "x").some(None::<f64>, "un choque");
        });
        assert!(
            text.ends_with("se esperaba un choque, se obtuvo None"),
            "{text}"
        );
    }
}
