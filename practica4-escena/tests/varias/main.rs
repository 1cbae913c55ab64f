//! Las pruebas de esta práctica que no son su tabla, en un solo ejecutable.
//!
//! `cargo test` ejecuta los archivos de `tests/` en orden alfabético y se
//! detiene en el primero que falla: por eso éstas viven en `tests/varias/`,
//! que va después de `tests/tabla_*.rs`. Así la tabla de la práctica corre
//! primero y dice qué fila falla; para ver también éstas aunque la tabla
//! falle, `cargo test -p practica4-escena --no-fail-fast`.

mod camara;
mod errores;
mod sin_panico;
