//! La comparación con imágenes de referencia que usan las pruebas de imagen
//! de todas las prácticas (`practica2_color::golden`): cuando una imagen no
//! coincide, quedan la obtenida y la diferencia bajo `target/`.

use std::path::Path;

use apoyo::golden::{check_golden, failure_dir, failure_paths};
use practica2_color::{Color, Image};

/// Una imagen negra de `w × h`, sin `Image::new` (que escribe el estudiante).
fn black(w: usize, h: usize) -> Image {
    Image {
        width: w,
        height: h,
        data: vec![Color::BLACK; w * h],
    }
}

#[test]
fn las_imagenes_fallidas_van_bajo_target_con_la_ruta_de_la_referencia() {
    let (obtained, diff) = failure_paths(Path::new(
        "/x/repo/practica8-reflexion/tests/golden/figura-3.5.4.png",
    ));
    let text = obtained.display().to_string().replace('\\', "/");
    assert!(
        text.ends_with(
            "/referencias-fallidas/practica8-reflexion/tests/golden/figura-3.5.4.obtenida.png"
        ),
        "{text}"
    );
    assert_eq!(diff.file_name().unwrap(), "figura-3.5.4.diferencia.png");
    assert_eq!(failure_dir().file_name().unwrap(), "referencias-fallidas");
    // Las pruebas corren desde target/<perfil>/deps/: la carpeta queda en target/.
    assert!(
        failure_dir().parent().unwrap().join("debug").is_dir()
            || failure_dir().parent().unwrap().join("release").is_dir()
    );
}

#[test]
fn una_diferencia_escribe_la_imagen_obtenida_y_la_diferencia() {
    let dir = std::env::temp_dir().join(format!("golden-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let reference = dir.join("referencia-de-prueba.png");
    std::fs::write(&reference, black(4, 4).to_png().unwrap()).unwrap();
    let mut image = black(4, 4);
    image.data[0] = Color::WHITE;
    let message = check_golden(&image, &reference).unwrap_err();
    let (obtained, diff) = failure_paths(&reference);
    assert!(
        message.contains(&obtained.display().to_string()),
        "{message}"
    );
    assert!(message.contains(&diff.display().to_string()), "{message}");
    assert_eq!(Image::load_png(&obtained).unwrap(), image);
    // En rojo el píxel que cambió; en gris oscuro (la referencia, negra) los demás.
    let d = Image::load_png(&diff).unwrap();
    assert_eq!(d.data[0].to_rgb8(), [255, 0, 0]);
    assert_eq!(d.data[1].to_rgb8(), [0, 0, 0]);
    let _ = std::fs::remove_dir_all(&dir);
    let _ = std::fs::remove_file(&obtained);
    let _ = std::fs::remove_file(&diff);
}
