//! Las herramientas de medición dicen lo que deben: la traducción a POV-Ray
//! de la escena del Apéndice 2 (instantánea) y la diferencia entre imágenes.

use image::{Rgb, RgbImage};
use medidas::{difference, povray};
use raytracer::FinalScene;

#[test]
fn la_escena_del_apendice_en_pov_ray() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../escenas/apendice2-1920x1200.txt"
    );
    let scene: FinalScene = proyecto1::cli::load_file(std::path::Path::new(path)).unwrap();
    insta::assert_snapshot!(povray(&scene));
}

#[test]
fn la_diferencia_de_dos_imagenes() {
    let a = RgbImage::from_pixel(2, 2, Rgb([100, 100, 100]));
    assert_eq!(difference(&a, &a), (0.0, 0.0));
    let mut b = a.clone();
    b.put_pixel(0, 0, Rgb([109, 100, 100])); // 9 niveles: lejano
    b.put_pixel(1, 0, Rgb([100, 92, 100])); // 8 niveles: no
    let (rmse, far) = difference(&a, &b);
    assert!(
        (rmse - ((81.0 + 64.0) / 12.0f64).sqrt()).abs() < 1e-12,
        "{rmse}"
    );
    assert_eq!(far, 25.0);
}
