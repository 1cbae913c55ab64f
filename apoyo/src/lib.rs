//! Lo que las pruebas de todas las prácticas usan y ningún estudiante
//! escribe: los mensajes de las tablas ([`check`]), la comparación con las
//! imágenes de referencia ([`golden`]), el `#[test]` de las pruebas que se
//! califican ([`test`], con [`registro`]) y los mensajes en español de las
//! leyes de `proptest` ([`leyes`]).
//!
//! Es una dependencia de desarrollo de cada práctica: al calificar, el taller
//! siempre lo toma de este repositorio, nunca de la entrega.

#![deny(unsafe_code)]

pub mod check;
pub mod golden;
pub mod leyes;
pub mod registro;

/// El `#[test]` de las pruebas que se califican (`use apoyo::test;` al
/// principio del archivo): el de libtest, con el cuerpo dentro de
/// [`registro::prueba`].
pub use apoyo_macros::test;
