#![doc = include_str!("libro/introduccion.md")]
//!
//! ---
//!
//! Este *crate* no tiene código: es el libro del curso (`docs/libro/`, un
//! mdBook). Cada página escrita a mano se incluye aquí como documentación de
//! un módulo vacío, de modo que `cargo test -p docs` ejecuta como doctests
//! todos sus bloques de Rust con la API de `proyecto2`. Los capítulos de las
//! prácticas no se incluyen: son la página de documentación de cada *crate*
//! (su `README.md`), y se prueban con `cargo test --doc -p <crate>`.

#[doc = include_str!("libro/primeros-pasos.md")]
pub mod primeros_pasos {}

#[doc = include_str!("libro/erratas.md")]
pub mod erratas {}

#[doc = include_str!("libro/galeria.md")]
pub mod galeria {}

#[doc = include_str!("libro/glosario.md")]
pub mod glosario {}

#[doc = include_str!("libro/docentes.md")]
pub mod docentes {}

#[doc = include_str!("libro/muestreo.md")]
pub mod muestreo {}

#[doc = include_str!("libro/estructuras.md")]
pub mod estructuras {}

/// El capítulo «Estabilidad numérica»: una página por riesgo.
pub mod estabilidad {
    #[doc = include_str!("libro/estabilidad/introduccion.md")]
    pub mod introduccion {}

    #[doc = include_str!("libro/estabilidad/esfera.md")]
    pub mod esfera {}

    #[doc = include_str!("libro/estabilidad/acne.md")]
    pub mod acne {}

    #[doc = include_str!("libro/estabilidad/sombras.md")]
    pub mod sombras {}

    #[doc = include_str!("libro/estabilidad/refraccion.md")]
    pub mod refraccion {}

    #[doc = include_str!("libro/estabilidad/camara.md")]
    pub mod camara {}

    #[doc = include_str!("libro/estabilidad/plano.md")]
    pub mod plano {}

    #[doc = include_str!("libro/estabilidad/nan.md")]
    pub mod nan {}
}
