#![doc = include_str!("../README.md")]

/// La práctica anterior: `proyecto2::practica9::Oversampled`.
pub use practica9_oversampling as practica9;
pub use practica9_oversampling::*;

/// Las prácticas de las que depende el Proyecto II, en orden: (crate, nombre)
/// (ver [`unfinished`]).
pub const PROYECTO_II: &[(&str, &str)] = &[
    ("practica1-vector", "Práctica I"),
    ("practica2-color", "Práctica II"),
    ("practica3-primitivas", "Práctica III"),
    ("practica4-escena", "Práctica IV"),
    ("practica5-trazado", "Práctica V"),
    ("practica6-luces", "Práctica VI"),
    ("practica7-phong", "Práctica VII"),
    ("practica8-reflexion", "Práctica VIII"),
    ("practica9-oversampling", "Práctica IX"),
];
