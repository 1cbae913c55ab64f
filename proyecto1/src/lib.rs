#![doc = include_str!("../README.md")]

pub mod cli;
pub mod unfinished;

/// La práctica anterior: `proyecto1::practica5::Raycaster`.
pub use practica5_trazado as practica5;
pub use practica5_trazado::*;
