//! Las entradas del capítulo 4 ante un usuario hostil: cada
//! defecto encontrado, con su número, como prueba que fallaba antes del
//! arreglo. Las mallas, texturas y trozos se escriben en una carpeta
//! temporal; el programa se ejecuta de verdad.

#[path = "../../proyecto1/tests/comun/mod.rs"]
mod comun;

use std::fmt::Write as _;
use std::path::Path;
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

use comun::{run, stderr, temp_dir};
use practica2_color::{Image, Material};
use practica4_escena::parse_scene;
use practica5_trazado::{Hit, Ray, Raytracer, World};
use practica6_luces::LitScene;
use practica8_reflexion::Whitted;
use raytracer::{estimate, world};
use tema2_texturas::Scene;
use tema3_paralelo::{Tile, TileInfo, save_tile};

const EXE: &str = env!("CARGO_BIN_EXE_raytracer");
const CUBE: &str = include_str!("../../tema1-mallas/tests/cubo.obj");

/// Una escena pequeña con un plano, una esfera y lo que diga `extra`.
fn scene(extra: &str) -> String {
    format!(
        "image_size 16 12\ncamera_position 0 -5 1\ncamera_look 0 0 0.5\n\
         material 0.8 0.8 0.8  1 0 1  0 0 1\nmaterial 1 0.3 0.1  0.8 0.4 20  0 0 1\n\
         plane 0  0 0 1  0\nsphere 1  0 0 0.5  0.5\nlight point 3 -3 5  1 1 1\n{extra}\n"
    )
}

/// Escribe `files` en una carpeta nueva y ejecuta el programa con `args`.
fn program(name: &str, files: &[(&str, &[u8])], args: &[&str]) -> (Output, std::path::PathBuf) {
    let dir = temp_dir("entradas", name);
    for (file, bytes) in files {
        std::fs::write(dir.join(file), bytes).unwrap();
    }
    (run(EXE, &dir, args), dir)
}

/// Falla (exit 1), sin imagen, con un mensaje que contiene `expected`.
fn assert_refused(out: &Output, dir: &Path, expected: &[&str]) -> String {
    let err = stderr(out);
    assert_eq!(out.status.code(), Some(1), "{err}");
    for e in expected {
        assert!(err.contains(e), "se esperaba «{e}» en:\n{err}");
    }
    assert!(!dir.join("salida.png").exists(), "quedó una imagen");
    err
}

/// Un OBJ de una rejilla de `n × n` cuadrados (2n² triángulos).
fn grid_obj(n: usize) -> String {
    let mut out = String::new();
    for y in 0..=n {
        for x in 0..=n {
            let _ = writeln!(out, "v {} {} 0", x as f64 / n as f64, y as f64 / n as f64);
        }
    }
    for y in 0..n {
        for x in 0..n {
            let a = y * (n + 1) + x + 1;
            let _ = writeln!(
                out,
                "f {a} {} {}\nf {a} {} {}",
                a + 1,
                a + n + 2,
                a + n + 2,
                a + n + 1
            );
        }
    }
    out
}

/// Un PNG negro de `w × h`.
fn png(w: usize, h: usize) -> Vec<u8> {
    static COUNT: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    let n = COUNT.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let path =
        std::env::temp_dir().join(format!("entradas-{w}x{h}-{}-{n}.png", std::process::id()));
    Image::new(w, h).save(&path).unwrap();
    let bytes = std::fs::read(&path).unwrap();
    let _ = std::fs::remove_file(&path);
    bytes
}

/// El CRC-32 de los fragmentos PNG.
fn crc32(bytes: &[u8]) -> u32 {
    let mut crc = !0u32;
    for &b in bytes {
        crc ^= u32::from(b);
        for _ in 0..8 {
            crc = if crc & 1 == 1 {
                (crc >> 1) ^ 0xEDB8_8320
            } else {
                crc >> 1
            };
        }
    }
    !crc
}

/// `png` con un fragmento `kind` de contenido `data` tras la cabecera.
fn with_chunk(png: &[u8], kind: &[u8; 4], data: &[u8]) -> Vec<u8> {
    let mut chunk = (data.len() as u32).to_be_bytes().to_vec();
    let mut body = kind.to_vec();
    body.extend_from_slice(data);
    chunk.extend_from_slice(&body);
    chunk.extend_from_slice(&crc32(&body).to_be_bytes());
    let ihdr_end = 8 + 25;
    [&png[..ihdr_end], &chunk, &png[ihdr_end..]].concat()
}

// 1. Un presupuesto de memoria que cuenta las mallas, las texturas (con lo
// comprimido de su cabecera), los trozos y la imagen.

#[test]
fn d1_una_malla_que_no_cabe_en_memoria_se_rechaza_antes_de_leerla() {
    let obj = grid_obj(150); // 45 000 triángulos: unos 14 MiB
    let text = scene("mesh 1 rejilla.obj");
    let files: &[(&str, &[u8])] = &[("e.txt", text.as_bytes()), ("rejilla.obj", obj.as_bytes())];
    let (out, dir) = program(
        "malla-grande",
        files,
        &["e.txt", "-o", "salida.png", "--memoria", "8"],
    );
    let err = assert_refused(
        &out,
        &dir,
        &["rejilla.obj (45000 triángulos", "--memoria 64"],
    );
    assert!(err.contains("e.txt:9:"), "con la línea de la escena: {err}");
    let (out, _) = program(
        "malla-grande-cabe",
        files,
        &["e.txt", "-o", "salida.png", "--memoria", "64"],
    );
    assert!(out.status.success(), "{}", stderr(&out));
}

#[test]
fn d1_diez_texturas_cuentan_juntas_con_sus_mipmaps() {
    let texture = png(1024, 1024);
    let mut text = String::new();
    let mut files: Vec<(String, Vec<u8>)> = Vec::new();
    for i in 0..10 {
        let _ = writeln!(
            text,
            "material 1 1 1  1 0 1  0 0 1\ntexture {} image t{i}.png",
            i + 2
        );
        files.push((format!("t{i}.png"), texture.clone()));
    }
    let text = scene(&text);
    files.push(("e.txt".to_string(), text.into_bytes()));
    let refs: Vec<(&str, &[u8])> = files
        .iter()
        .map(|(n, b)| (n.as_str(), b.as_slice()))
        .collect();
    let (out, dir) = program(
        "diez-texturas",
        &refs,
        &["e.txt", "-o", "salida.png", "--memoria", "256"],
    );
    assert_refused(
        &out,
        &dir,
        &[
            "la textura t5.png (1024×1024 texels",
            "--memoria 320 (o más)",
        ],
    );
}

#[test]
fn d1_un_fragmento_iccp_enorme_cuenta_antes_de_decodificar() {
    // 1×1 texel con un perfil de color comprimido de 1 MB: inflado, hasta 1 GiB.
    let mut data = b"perfil\0\0".to_vec();
    data.resize(1 << 20, 0x78);
    let bomb = with_chunk(&png(1, 1), b"iCCP", &data);
    let text = scene("texture 1 image bomba.png");
    let files: &[(&str, &[u8])] = &[("e.txt", text.as_bytes()), ("bomba.png", &bomb)];
    let start = Instant::now();
    let (out, dir) = program(
        "iccp",
        files,
        &["e.txt", "-o", "salida.png", "--memoria", "64"],
    );
    assert_refused(
        &out,
        &dir,
        &["la textura bomba.png (1×1 texels", "--memoria 1088"],
    );
    assert!(start.elapsed() < Duration::from_secs(20));
}

#[test]
fn d1_la_imagen_cuenta_con_lo_que_ya_se_leyo() {
    let obj = grid_obj(100); // 20 000 triángulos
    let text = scene("mesh 1 rejilla.obj").replace("image_size 16 12", "image_size 1600 1200");
    let files: &[(&str, &[u8])] = &[("e.txt", text.as_bytes()), ("rejilla.obj", obj.as_bytes())];
    let (out, dir) = program(
        "imagen-y-malla",
        files,
        &["e.txt", "-o", "salida.png", "--memoria", "60"],
    );
    assert_refused(
        &out,
        &dir,
        &["la imagen (1920000 píxeles)", "MiB ya reservados"],
    );
}

// 2. La prueba piloto cuenta cada luz: a 3× o mejor de los rayos reales.

/// El mundo, contando cada consulta (un rayo de cámara, secundario o de sombra).
struct Counting<'a, W> {
    world: &'a W,
    rays: std::cell::Cell<u64>,
}

impl<W: World> World for Counting<'_, W> {
    fn materials(&self) -> &[Material] {
        self.world.materials()
    }
    fn material_at(&self, hit: &Hit) -> Material {
        self.world.material_at(hit)
    }
    fn closest_hit(&self, ray: &mut Ray) -> Option<Hit> {
        self.rays.set(self.rays.get() + 1);
        self.world.closest_hit(ray)
    }
    fn for_each_blocker(&self, ray: &Ray, visit: &mut dyn FnMut(usize) -> bool) {
        self.rays.set(self.rays.get() + 1);
        self.world.for_each_blocker(ray, visit);
    }
}

#[test]
fn d2_el_piloto_cuenta_las_luces_a_menos_de_3_veces() {
    let lights = |n: usize| {
        (0..n)
            .map(|i| format!("light point {} -3 {} 0.001 0.001 0.001\n", i % 7, 1 + i % 5))
            .collect::<String>()
    };
    let mirrors = "material 0.5 0.5 0.5  1 0 1  0.5 0.5 1.5\nplane 2 0 1 0 -3\ndepth 6\n";
    let cases = [
        ("una luz", scene("")),
        ("200 luces", scene(&lights(200))),
        ("20 000 luces", scene(&lights(20_000))),
        (
            "espejos y 300 luces",
            scene(&format!("{mirrors}{}", lights(300))),
        ),
    ];
    for (name, text) in cases {
        let text = text.replace("image_size 16 12", "image_size 24 16");
        let scene = parse_scene::<Scene>(&text, "e.txt").unwrap().scene;
        let world = world(&scene);
        let pilot = estimate(&scene, &world, 0..scene.camera.height);
        let counting = Counting {
            world: &world,
            rays: std::cell::Cell::new(0),
        };
        let lit = LitScene {
            world: &counting,
            lights: &scene.lights,
            camera: &scene.camera,
        };
        let tracer = Whitted::from_lit(lit, scene.depth);
        let camera = &scene.camera;
        for y in 0..camera.height {
            for x in 0..camera.width {
                let d = camera.direction(x as f64 + 0.5, y as f64 + 0.5);
                tracer.trace(&mut Ray::from_unit(camera.position, d), 0);
            }
        }
        let real = counting.rays.get() as f64 / (camera.width * camera.height) as f64;
        let ratio = pilot.rays_per_sample / real;
        eprintln!(
            "{name}: piloto {:.1}, real {real:.1} rayos por muestra",
            pilot.rays_per_sample
        );
        assert!(
            (1.0 / 3.0..=3.0).contains(&ratio),
            "{name}: el piloto estima {:.1} rayos por muestra y son {real:.1}",
            pilot.rays_per_sample
        );
    }
}

// 3. Ningún NaN llega a un píxel en silencio.

#[test]
fn d3_una_escala_que_desborda_se_rechaza_con_su_cota() {
    for (name, line) in [
        ("imagen", "texture 1 image t.png scale 1e308"),
        ("marmol", "texture 1 marble 1 1 1 0 0 0 scale 1e308"),
    ] {
        let text = scene(line);
        let files: &[(&str, &[u8])] = &[("e.txt", text.as_bytes()), ("t.png", &png(4, 4))];
        let (out, dir) = program(
            &format!("escala-{name}"),
            files,
            &["e.txt", "-o", "salida.png"],
        );
        assert_refused(&out, &dir, &["e.txt:9:", "va hasta 1e6"]);
    }
}

#[test]
fn d3_una_vt_enorme_se_rechaza_con_su_cota() {
    let obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1e100 0\nvt 0 1\nf 1/1 2/2 3/3\n";
    let text = scene("texture 1 image t.png\nmesh 1 m.obj");
    let files: &[(&str, &[u8])] = &[
        ("e.txt", text.as_bytes()),
        ("t.png", &png(4, 4)),
        ("m.obj", obj.as_bytes()),
    ];
    let (out, dir) = program("vt-enorme", files, &["e.txt", "-o", "salida.png"]);
    assert_refused(&out, &dir, &["m.obj:5:", "1e6"]);
}

#[test]
fn d3_un_pixel_sin_numero_es_un_error_que_lo_nombra() {
    let image = Image {
        width: 2,
        height: 1,
        data: vec![
            practica2_color::Color::BLACK,
            practica2_color::Color::new(f64::NAN, 0.0, 0.0),
        ],
    };
    let scene = parse_scene::<Scene>(&scene(""), "e.txt").unwrap().scene;
    let world = world(&scene);
    let err = raytracer::entrada::check_finite(&image, &world, &scene.camera, 5..6).unwrap_err();
    assert!(
        err.starts_with("el píxel (1, 5) salió sin valor numérico"),
        "{err}"
    );
    assert!(err.contains("objeto"), "{err}");
}

// 4. `--unir` no le cree a la marca de un trozo.

#[test]
fn d4_un_trozo_que_dice_ser_de_millones_de_filas_se_rechaza() {
    for (name, count) in [("4e9", 4_000_000_000usize), ("2e7", 20_000_000)] {
        let dir = temp_dir("entradas", &format!("trozo-{name}"));
        let info = TileInfo {
            tile: Tile { index: 1, count },
            width: 1,
            height: count,
            scene: 0,
        };
        save_tile(&Image::new(1, 1), &info, &dir.join("t.png")).unwrap();
        let start = Instant::now();
        let out = run(EXE, &dir, &["--unir", "salida.png", "t.png"]);
        let err = assert_refused(
            &out,
            &dir,
            &["t.png: la marca del trozo dice que la imagen completa mide 1×"],
        );
        assert!(err.len() < 1000, "{} bytes", err.len());
        assert!(start.elapsed() < Duration::from_secs(10));
    }
}

// 5 y 6. Un dispositivo o una FIFO se rechazan por su tipo, sin abrirlos.

/// Ejecuta el programa con un tope de tiempo: no debe quedarse esperando.
fn run_with_timeout(dir: &Path, args: &[&str]) -> Output {
    let mut child = Command::new(EXE)
        .args(args)
        .current_dir(dir)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let start = Instant::now();
    while child.try_wait().unwrap().is_none() {
        if start.elapsed() > Duration::from_secs(20) {
            let _ = child.kill();
            panic!("el programa se quedó esperando con {args:?}");
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    child.wait_with_output().unwrap()
}

#[cfg(unix)]
#[test]
fn d5_dev_zero_como_escena_o_malla_se_rechaza() {
    let (_, dir) = program(
        "dev-zero",
        &[("e.txt", scene("mesh 1 /dev/zero").as_bytes())],
        &["--version"],
    );
    let out = run_with_timeout(&dir, &["/dev/zero", "-o", "salida.png"]);
    assert_refused(&out, &dir, &["/dev/zero: no es un archivo normal"]);
    let out = run_with_timeout(&dir, &["e.txt", "-o", "salida.png"]);
    assert_refused(
        &out,
        &dir,
        &["e.txt:9:", "/dev/zero: no es un archivo normal"],
    );
}

#[cfg(unix)]
#[test]
fn d6_una_fifo_como_escena_malla_textura_o_trozo_no_se_queda_esperando() {
    let text = scene("");
    let (_, dir) = program(
        "fifo",
        &[("malla.txt", scene("mesh 1 tubo").as_bytes())],
        &["--version"],
    );
    std::fs::write(dir.join("textura.txt"), scene("texture 1 image tubo")).unwrap();
    let made = Command::new("mkfifo").arg(dir.join("tubo")).status();
    if !made.is_ok_and(|s| s.success()) {
        eprintln!("sin mkfifo: no se prueba");
        return;
    }
    drop(text);
    for args in [
        &["tubo", "-o", "salida.png"][..],
        &["malla.txt", "-o", "salida.png"],
        &["textura.txt", "-o", "salida.png"],
        &["--unir", "salida.png", "tubo"],
    ] {
        let out = run_with_timeout(&dir, args);
        assert_refused(&out, &dir, &["tubo: no es un archivo normal (es una FIFO"]);
    }
}

// 7. Un nombre enorme se resume en el mensaje.

#[test]
fn d7_un_nombre_de_malla_enorme_da_un_mensaje_corto() {
    let name = format!("{}.obj", "m".repeat(1_000_000));
    let text = scene(&format!("mesh 1 {name}"));
    let (out, dir) = program(
        "nombre-enorme",
        &[("e.txt", text.as_bytes())],
        &["e.txt", "-o", "salida.png"],
    );
    let err = assert_refused(&out, &dir, &["caracteres)"]);
    assert!(err.len() < 2000, "el mensaje mide {} bytes", err.len());
}

// 8. Un JPEG cortado es un error.

#[test]
fn d8_un_jpeg_cortado_a_la_mitad_es_un_error() {
    let mut jpeg = Vec::new();
    let pixels: Vec<u8> = (0..64 * 64 * 3).map(|i| (i * 7 % 251) as u8).collect();
    image::codecs::jpeg::JpegEncoder::new(&mut jpeg)
        .encode(&pixels, 64, 64, image::ExtendedColorType::Rgb8)
        .unwrap();
    let text = scene("texture 1 image t.jpg");
    let files: &[(&str, &[u8])] = &[("e.txt", text.as_bytes()), ("t.jpg", &jpeg)];
    let (out, _) = program("jpeg-entero", files, &["e.txt", "-o", "salida.png"]);
    assert!(out.status.success(), "{}", stderr(&out));
    let half = &jpeg[..jpeg.len() / 2];
    let files: &[(&str, &[u8])] = &[("e.txt", text.as_bytes()), ("t.jpg", half)];
    let (out, dir) = program("jpeg-cortado", files, &["e.txt", "-o", "salida.png"]);
    assert_refused(
        &out,
        &dir,
        &["t.jpg: la imagen está dañada o incompleta (el JPEG está cortado"],
    );
}

// 9. Una ruta con espacios, entre comillas.

#[test]
fn d9_una_ruta_con_espacios_va_entre_comillas() {
    let text = scene("mesh 1 \"mi cubo.obj\" scale 0.5\ntexture 1 image \"mi textura.png\"");
    let files: &[(&str, &[u8])] = &[
        ("e.txt", text.as_bytes()),
        ("mi cubo.obj", CUBE.as_bytes()),
        ("mi textura.png", &png(4, 4)),
    ];
    let (out, _) = program("comillas", files, &["e.txt", "-o", "salida.png"]);
    assert!(out.status.success(), "{}", stderr(&out));
    let parsed = parse_scene::<Scene>("mesh 0 \"a b # c.obj\" smooth\n", "e.txt");
    let err = parsed.unwrap_err().to_string();
    assert!(
        err.contains("a b # c.obj: no se pudo leer la malla"),
        "{err}"
    );
}

// 10. Un OBJ con BOM no pierde su primer vértice.

#[test]
fn d10_un_obj_con_bom_se_lee_entero() {
    // Sin comentario al principio: la marca va pegada a la primera «v».
    let obj = "\u{feff}v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    let text = scene("mesh 1 cubo.obj");
    let files: &[(&str, &[u8])] = &[("e.txt", text.as_bytes()), ("cubo.obj", obj.as_bytes())];
    let (out, _) = program("bom", files, &["e.txt", "-o", "salida.png"]);
    assert!(out.status.success(), "{}", stderr(&out));
}

// 11. Una sola regla para las opciones repetidas y las mayúsculas.

#[test]
fn d11_una_opcion_repetida_es_un_error_y_los_nombres_no_distinguen_mayusculas() {
    let dir = temp_dir("entradas", "opciones");
    std::fs::write(dir.join("t.png"), png(4, 4)).unwrap();
    let file = dir.join("e.txt").to_string_lossy().into_owned();
    let read = |line: &str| {
        parse_scene::<Scene>(&scene(line), &file)
            .map(|_| ())
            .map_err(|e| e.to_string())
    };
    for line in [
        "texture 1 image t.png filter LINEAR filter NEAREST",
        "texture 1 image t.png wrap clamp wrap repeat",
        "texture 1 checker 1 1 1 0 0 0 scale 2 scale 3",
        "mesh 1 cubo.obj smooth smooth",
    ] {
        let err = read(line).unwrap_err();
        assert!(err.contains("ya apareció en esta línea"), "{line}: {err}");
    }
    for line in [
        "texture 1 image t.png wrap CLAMP filter linear",
        "texture 1 image t.png wrap Mirror",
    ] {
        read(line).unwrap_or_else(|e| panic!("{line}: {e}"));
    }
    let err = read("texture 1 image t.png Filter LINEAR").unwrap_err();
    assert!(err.contains("se escriben en minúsculas"), "{err}");
}

// 12. Lo que dicen las bibliotecas, en español y con el lugar.

#[test]
fn d12_los_errores_de_tobj_del_decodificador_y_del_sistema_en_espanol() {
    let english = [
        "Invalid",
        "signature",
        "os error",
        "Memory limit",
        "out of bounds",
        "failed",
        "No such",
    ];
    let colours = "v 0 0 0 1 0 0\nv 1 0 0\nv 0 1 0 0 0 1\nf 1 2 3\n";
    let cases: [(&str, &[u8], &str); 4] = [
        (
            "colores.obj",
            colours.as_bytes(),
            "colores.obj:2: este vértice no lleva color",
        ),
        (
            "falso.png",
            b"\x89PNG\r\n\x1a\x0bno soy",
            "falso.png: no es una imagen",
        ),
        (
            "corto.png",
            &png(8, 8)[..40],
            "corto.png: la imagen está dañada o incompleta",
        ),
        (
            "falta.png",
            b"",
            "no existe el archivo o la carpeta (error 2 del sistema)",
        ),
    ];
    for (file, bytes, expected) in cases {
        let line = if file.ends_with(".obj") {
            format!("mesh 1 {file}")
        } else {
            format!("texture 1 image {}", file.replace("falta", "no-esta"))
        };
        let text = scene(&line);
        let files: &[(&str, &[u8])] = &[("e.txt", text.as_bytes()), (file, bytes)];
        let (out, dir) = program(
            &format!("ingles-{file}"),
            files,
            &["e.txt", "-o", "salida.png"],
        );
        let err = assert_refused(&out, &dir, &["e.txt:9:", expected]);
        for word in english {
            assert!(!err.contains(word), "inglés «{word}» en: {err}");
        }
    }
    let (out, dir) = program(
        "ingles-trozo",
        &[("falso.png", b"no soy un PNG")],
        &["--unir", "x.png", "falso.png"],
    );
    let err = stderr(&out);
    assert!(err.contains("falso.png: no es un PNG válido"), "{err}");
    assert!(
        !err.contains("signature") && !dir.join("x.png").exists(),
        "{err}"
    );
}

// 13. Los caracteres de control del archivo no llegan crudos a la terminal.

#[test]
fn d13_los_caracteres_de_control_se_escapan() {
    let text = scene("mesh 1 \u{1b}]0;titulo\u{7}\u{1b}[2J.obj\nsphere 1 0 0 0 1 \0");
    let (out, dir) = program(
        "control",
        &[("e.txt", text.as_bytes())],
        &["e.txt", "-o", "salida.png"],
    );
    assert_eq!(out.status.code(), Some(1));
    assert!(
        !out.stderr.iter().any(|&b| b < 0x20 && b != b'\n'),
        "{:?}",
        stderr(&out)
    );
    assert!(stderr(&out).contains("\\u{1b}"), "{}", stderr(&out));
    assert!(!dir.join("salida.png").exists());
}

// Las caras sin área se omiten al leer, con un solo aviso.

#[test]
fn las_caras_sin_area_se_omiten_con_un_aviso_que_las_cuenta() {
    let obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 2 0 0\nv 3 3 3\nf 1 2 3\nf 1 2 4\nf 1 1 3\nf 5 5 5\n";
    let text = scene("mesh 1 m.obj");
    let files: &[(&str, &[u8])] = &[("e.txt", text.as_bytes()), ("m.obj", obj.as_bytes())];
    let (out, _) = program("sin-area", files, &["e.txt", "-o", "salida.png"]);
    let err = stderr(&out);
    assert!(out.status.success(), "{err}");
    assert_eq!(err.matches("aviso").count(), 1, "{err}");
    assert!(
        err.contains("se omiten 3 de sus 4 triángulos, que no tienen área"),
        "{err}"
    );
    let all = "v 0 0 0\nv 1 1 1\nv 2 2 2\nf 1 2 3\nf 3 2 1\n";
    let files: &[(&str, &[u8])] = &[("e.txt", text.as_bytes()), ("m.obj", all.as_bytes())];
    let (out, dir) = program("todas-sin-area", files, &["e.txt", "-o", "salida.png"]);
    assert_refused(&out, &dir, &["ninguna de sus 2 caras tiene área"]);
}

#[test]
fn las_coordenadas_del_obj_se_leen_en_f64() {
    let dir = temp_dir("entradas", "f64");
    std::fs::write(dir.join("m.obj"), "v 0.1 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").unwrap();
    let file = dir.join("e.txt").to_string_lossy().into_owned();
    let scene = parse_scene::<Scene>(&scene("mesh 1 m.obj"), &file)
        .unwrap()
        .scene;
    assert_eq!(scene.meshes().next().unwrap().positions[0].x, 0.1);
}

#[test]
fn d3_una_coordenada_enorme_no_desborda_y_una_infinita_no_se_esconde() {
    use practica1_vector::Vector3;
    use practica2_color::Color;
    use tema2_texturas::{Filter, Level, MipMap, Texture, Wrap};

    let level = Level {
        width: 2,
        height: 1,
        texels: vec![Color::new(1.0, 0.0, 0.0), Color::new(0.0, 1.0, 0.0)],
    };
    for wrap in [Wrap::Repeat, Wrap::Clamp, Wrap::Mirror] {
        let texture = Texture::Image {
            image: std::sync::Arc::new(MipMap::new(level.clone())),
            filter: Filter::LinearMipmapLinear,
            wrap,
            scale: [2.0, 2.0],
        };
        let c = texture.color([1e300, 0.25], Vector3::ZERO, 0.01);
        assert!(c.r.is_finite() && c.g.is_finite(), "{wrap:?}: {c:?}");
        let c = texture.color([f64::INFINITY, 0.25], Vector3::ZERO, 0.01);
        assert!(
            c.r.is_nan(),
            "{wrap:?}: un infinito no debe volverse un color: {c:?}"
        );
    }
}

// Texturas BMP y TGA, con el mismo trato que un PNG, y una
// textura de una sola fila (una rampa de color a lo largo de u).

#[test]
fn bmp_y_tga_se_leen_y_cortados_son_un_error() {
    let pixels: Vec<u8> = (0..8 * 4 * 3).map(|i| (i * 11 % 256) as u8).collect();
    for (ext, format) in [
        ("bmp", image::ImageFormat::Bmp),
        ("tga", image::ImageFormat::Tga),
    ] {
        let mut bytes = std::io::Cursor::new(Vec::new());
        image::RgbImage::from_raw(8, 4, pixels.clone())
            .unwrap()
            .write_to(&mut bytes, format)
            .unwrap();
        let bytes = bytes.into_inner();
        let file = format!("t.{ext}");
        let text = scene(&format!("texture 1 image {file}"));
        let files: &[(&str, &[u8])] = &[("e.txt", text.as_bytes()), (&file, &bytes)];
        let (out, _) = program(
            &format!("{ext}-entero"),
            files,
            &["e.txt", "-o", "salida.png"],
        );
        assert!(out.status.success(), "{ext}: {}", stderr(&out));
        let half = &bytes[..bytes.len() / 2];
        let files: &[(&str, &[u8])] = &[("e.txt", text.as_bytes()), (&file, half)];
        let (out, dir) = program(
            &format!("{ext}-cortado"),
            files,
            &["e.txt", "-o", "salida.png"],
        );
        assert_refused(
            &out,
            &dir,
            &[&format!("t.{ext}: la imagen está dañada o incompleta")],
        );
    }
}

#[test]
fn una_textura_de_una_fila_es_una_rampa_a_lo_largo_de_u() {
    let dir = temp_dir("entradas", "rampa");
    let ramp = Image {
        width: 4,
        height: 1,
        data: (0..4)
            .map(|i| practica2_color::Color::new(i as f64 / 3.0, 0.0, 0.0))
            .collect(),
    };
    ramp.save(&dir.join("rampa.png")).unwrap();
    let level = tema2_texturas::load_image(&dir.join("rampa.png")).unwrap();
    let mip = tema2_texturas::MipMap::new(level);
    assert_eq!(format!("{mip:?}"), "MipMap(4×1 → 2×1 → 1×1)");
    for (u, expected) in [(0.1, 0.0), (0.4, 1.0 / 3.0), (0.6, 2.0 / 3.0), (0.9, 1.0)] {
        for v in [0.0, 0.5, 0.99] {
            let c = mip.sample(
                u,
                v,
                0.0,
                tema2_texturas::Filter::Nearest,
                tema2_texturas::Wrap::Repeat,
            );
            assert!((c.r - expected).abs() < 1e-2, "u {u}, v {v}: {c:?}");
        }
    }
}
