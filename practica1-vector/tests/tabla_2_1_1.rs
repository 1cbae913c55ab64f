//! Tabla 2.1.1 de la tesis (L843–L852) con los valores correctos, más las
//! pruebas que añade la fe de erratas (I-6) y unas leyes algebraicas
//! comprobadas con `proptest`.
//!
//! Cada renglón de la tabla es su propio `#[test]`.

use apoyo::check::{Row, Show};
use apoyo::test;
use practica1_vector::Vector3;
use proptest::prelude::*;

fn v(x: f64, y: f64, z: f64) -> Vector3 {
    Vector3::new(x, y, z)
}

/// v1 de la tabla.
const V1: Vector3 = Vector3::new(1.0, 2.0, 3.0);
/// v2 de la tabla.
const V2: Vector3 = Vector3::new(1.0, 1.0, 1.0);

/// La fila `n` de la tabla (las filas 1 a 5 son las de la tesis; las demás
/// las añade la fe de erratas).
fn fila(n: u32, what: &str) -> Row {
    Row::new("Tabla 2.1.1", n, what)
}

// ---------------------------------------------------------------------------
// Tabla 2.1.1, renglón por renglón
// ---------------------------------------------------------------------------

#[test]
fn fila_01_modulo() {
    let m = V1.module();
    // √14 = 3.7416573867739413…; la tesis imprime el mismo número cortado a
    // 9 decimales, 3.741657386.
    let row = fila(1, "módulo |v1|");
    row.close(m, 14f64.sqrt(), f64::EPSILON, 1e-15);
    row.near(m, 3.741657386, 1e-9);
}

#[test]
fn fila_02_producto_escalar() {
    // 1·1 + 2·1 + 3·1 = 6.
    fila(2, "producto escalar v1 · v2").eq(V1.dot(V2), 6.0);
}

#[test]
fn fila_03_producto_vectorial() {
    // (2·1 − 3·1, 3·1 − 1·1, 1·1 − 2·1) = (−1, 2, −1).
    fila(3, "producto vectorial v1 × v2")
        .printed("(−2, 2, −1)", "I-1")
        .eq(V1.cross(V2), v(-1.0, 2.0, -1.0));
}

#[test]
fn fila_04_suma() {
    fila(4, "suma v1 + v2").eq(V1 + V2, v(2.0, 3.0, 4.0));
}

#[test]
fn fila_05_normalizacion() {
    // |v2| = √3, así que cada componente es 1/√3 = 0.5773502691896258. La
    // tesis imprime (0.801924, 0.534530, 0.267265), que ni siquiera es
    // normalize(3, 2, 1).
    let row = fila(5, "normalizar v2").printed("(0.801924, 0.534530, 0.267265)", "I-2");
    let u = V2.normalize();
    let k = 1.0 / 3f64.sqrt();
    row.close(u, v(k, k, k), f64::EPSILON, 1e-15);
    row.near(u.x, 0.5773502692, 1e-10);
}

// ---------------------------------------------------------------------------
// Fe de erratas I-6: pruebas que la tesis no tiene
// ---------------------------------------------------------------------------

#[test]
fn fila_06_producto_vectorial_x_por_y_es_z() {
    fila(6, "x̂ × ŷ")
        .erratum("I-6")
        .eq(Vector3::X.cross(Vector3::Y), Vector3::Z);
}

#[test]
fn fila_07_producto_vectorial_y_por_z_es_x() {
    fila(7, "ŷ × ẑ")
        .erratum("I-6")
        .eq(Vector3::Y.cross(Vector3::Z), Vector3::X);
}

#[test]
fn fila_08_producto_vectorial_z_por_x_es_y() {
    fila(8, "ẑ × x̂")
        .erratum("I-6")
        .eq(Vector3::Z.cross(Vector3::X), Vector3::Y);
}

#[test]
fn fila_09_producto_vectorial_asimetrico() {
    // (2·6 − 3·5, 3·4 − 1·6, 1·5 − 2·4) = (−3, 6, −3).
    fila(9, "(1, 2, 3) × (4, 5, 6)")
        .anexo("(3, −6, −7)", "I-3")
        .eq(v(1.0, 2.0, 3.0).cross(v(4.0, 5.0, 6.0)), v(-3.0, 6.0, -3.0));
}

#[test]
fn fila_10_producto_vectorial_anticonmutativo() {
    // v2 × v1: el opuesto del renglón 3.
    fila(10, "v2 × v1").eq(V2.cross(V1), v(1.0, -2.0, 1.0));
}

#[test]
fn fila_11_suma_asimetrica() {
    // Con v2 = (1,1,1) un error que confunda componentes no se ve.
    fila(11, "(1, 2, 3) + (4, 5, 7)").eq(v(1.0, 2.0, 3.0) + v(4.0, 5.0, 7.0), v(5.0, 7.0, 10.0));
}

#[test]
fn fila_12_resta() {
    fila(12, "v1 − v2").eq(V1 - V2, v(0.0, 1.0, 2.0));
}

#[test]
fn fila_13_producto_por_escalar() {
    fila(13, "v1 · 2").eq(V1 * 2.0, v(2.0, 4.0, 6.0));
    fila(13, "2 · v1").eq(2.0 * V1, v(2.0, 4.0, 6.0));
}

#[test]
fn fila_14_division_entre_escalar() {
    fila(14, "(2, 4, 6) / 2").eq(v(2.0, 4.0, 6.0) / 2.0, V1);
}

#[test]
fn fila_15_negacion() {
    fila(15, "−v1").eq(-V1, v(-1.0, -2.0, -3.0));
    fila(15, "−(0, 0, 0)").eq(-Vector3::ZERO, Vector3::ZERO);
}

#[test]
fn fila_16_normalizacion_falible_del_cero_es_none() {
    // Fe de erratas I-5: la tesis divide entre cero; Ruby devuelve (0,0,0).
    // Un vector infinito o con NaN tampoco tiene dirección.
    let row = fila(16, "try_normalize de (0, 0, 0), (∞, 0, 0) y (NaN, 1, 0)").erratum("I-5");
    row.eq(Vector3::ZERO.try_normalize(), None);
    row.eq(v(f64::INFINITY, 0.0, 0.0).try_normalize(), None);
    row.eq(v(f64::NAN, 1.0, 0.0).try_normalize(), None);
}

#[test]
fn fila_17_normalizacion_falible_de_un_vector_valido() {
    // |(0, 3, 4)| = 5: (0, 3/5, 4/5).
    let row = fila(17, "try_normalize de (0, 3, 4)");
    let u = row.some(v(0.0, 3.0, 4.0).try_normalize(), "Some((0, 0.6, 0.8))");
    row.close(u, v(0.0, 0.6, 0.8), f64::EPSILON, 1e-15);
}

#[test]
fn fila_18_normalizacion_del_cero_da_nan() {
    // El contrato documentado (fe de erratas I-5): no un vector engañoso.
    let row = fila(18, "normalize de (0, 0, 0)").erratum("I-5");
    let u = Vector3::ZERO.normalize();
    row.holds(
        u.x.is_nan() && u.y.is_nan() && u.z.is_nan(),
        "(NaN, NaN, NaN)",
        u.show(),
    );
    row.eq(u.is_finite(), false);
}

#[test]
fn fila_19_normalizacion_de_un_vector_infinito_no_es_finita() {
    let u = v(f64::INFINITY, 1.0, 0.0).normalize();
    fila(19, "normalize de (∞, 1, 0)").holds(!u.is_finite(), "un vector no finito", u.show());
}

#[test]
fn fila_20_normalizacion_conserva_la_direccion() {
    // |(0, −3, 4)| = 5: (0, −3/5, 4/5).
    let u = v(0.0, -3.0, 4.0).normalize();
    fila(20, "normalize de (0, −3, 4)").close(u, v(0.0, -0.6, 0.8), f64::EPSILON, 1e-15);
}

/// Las leyes algebraicas, con entradas aleatorias acotadas y finitas. Van
/// después de las filas de la tabla (los nombres `propiedades::…` se ordenan
/// tras los `fila_…`).
mod propiedades {
    use super::*;
    use apoyo::test;

    // ---------------------------------------------------------------------------
    // Leyes algebraicas con entradas aleatorias acotadas y finitas
    // ---------------------------------------------------------------------------

    fn vector() -> impl Strategy<Value = Vector3> {
        (-1e3..1e3f64, -1e3..1e3f64, -1e3..1e3f64).prop_map(|(x, y, z)| v(x, y, z))
    }

    /// Tolerancia relativa para errores de redondeo de unas pocas operaciones.
    const TOL: f64 = 1e-12;

    proptest! {
        // Sin archivo de regresiones (proptest no encuentra `lib.rs` desde
        // `tests/`): un fallo se copia a mano como prueba fija.
        #![proptest_config(ProptestConfig { failure_persistence: None, ..ProptestConfig::default() })]

        #[test]
        fn ley_anticonmutativa(a in vector(), b in vector()) {
            // Cada componente es una diferencia de dos productos: el resultado
            // es exactamente el opuesto, sin redondeo distinto.
            let ab = a.cross(b);
            let ba = b.cross(a);
            prop_assert_eq!(ab, -ba);
        }

        #[test]
        fn producto_vectorial_perpendicular(a in vector(), b in vector()) {
            let escala = a.dot(a) * b.module();
            let d1 = a.dot(a.cross(b));
            let d2 = b.dot(a.cross(b));
            prop_assert!(d1.abs() <= TOL * escala + f64::MIN_POSITIVE, "a·(a×b) = {d1}");
            let escala_b = b.dot(b) * a.module();
            prop_assert!(d2.abs() <= TOL * escala_b + f64::MIN_POSITIVE, "b·(a×b) = {d2}");
        }

        #[test]
        fn modulo_de_la_normalizacion_es_uno(a in vector()) {
            prop_assume!(a.module() > 1e-3);
            let m = a.normalize().module();
            prop_assert!((m - 1.0).abs() <= 1e-12, "|normalize({a})| = {m}");
            let u = a.try_normalize().expect("vector no nulo");
            prop_assert_eq!(u, a.normalize());
        }

        #[test]
        fn distributiva_producto_vectorial(a in vector(), b in vector(), c in vector()) {
            let izq = a.cross(b + c);
            let der = a.cross(b) + a.cross(c);
            let escala = a.module() * (b.module() + c.module());
            let dif = (izq - der).max_abs();
            prop_assert!(dif <= TOL * escala + f64::MIN_POSITIVE, "{izq} ≠ {der}");
        }

        #[test]
        fn distributiva_producto_escalar(a in vector(), b in vector(), c in vector()) {
            let izq = a.dot(b + c);
            let der = a.dot(b) + a.dot(c);
            let escala = a.module() * (b.module() + c.module());
            prop_assert!((izq - der).abs() <= TOL * escala + f64::MIN_POSITIVE, "{izq} ≠ {der}");
        }

        #[test]
        fn identidad_de_lagrange(a in vector(), b in vector()) {
            // |a×b|² = |a|²·|b|² − (a·b)²: descarta un producto vectorial nulo o
            // mal escalado, que las dos leyes anteriores no verían.
            let izq = a.cross(b).dot(a.cross(b));
            let der = a.dot(a) * b.dot(b) - a.dot(b) * a.dot(b);
            let escala = a.dot(a) * b.dot(b);
            prop_assert!((izq - der).abs() <= TOL * escala + f64::MIN_POSITIVE, "{izq} ≠ {der}");
        }

        #[test]
        fn producto_escalar_es_el_cuadrado_del_modulo(a in vector()) {
            let m = a.module();
            prop_assert!((a.dot(a) - m * m).abs() <= TOL * a.dot(a) + f64::MIN_POSITIVE);
        }
    }
}
