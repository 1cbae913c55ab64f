#![doc = include_str!("../README.md")]

mod color;
mod image;
mod material;

pub use color::Color;
pub use image::{Image, ImageError, describe_io_error};
pub use material::Material;

/// La práctica anterior, para quien quiera nombrarla: `practica2_color::practica1::Vector3`.
pub use practica1_vector as practica1;
pub use practica1_vector::Vector3;
