//! La costura del programa final, probada desde fuera: la crate `disco`
//! (`tests/disco`, fuera del workspace, ~100 líneas) añade la palabra clave
//! `disc` y su primitiva, y con `raytracer::run` obtiene el programa entero.
//! Aquí se construye y se usa como lo usaría una persona: sus discos entran
//! en la BVH, se renderizan en dos hilos, en dos trozos que se unen igual que
//! la imagen entera, bajo `--memoria`, y cuentan en la huella de los trozos.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::sync::OnceLock;

/// La carpeta de la crate `disco`.
fn fixture() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/disco")
}

/// Construye `disco` (una vez) y da la carpeta de sus programas.
fn binaries() -> &'static Path {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        let target = Path::new(env!("CARGO_MANIFEST_DIR")).join("../target/disco");
        let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
        let status = Command::new(cargo)
            .args(["build", "--locked", "--offline", "--manifest-path"])
            .arg(fixture().join("Cargo.toml"))
            .env("CARGO_TARGET_DIR", &target)
            .status()
            .expect("se puede ejecutar cargo");
        assert!(status.success(), "la crate disco no compila");
        target.join("debug")
    })
}

fn run(program: &str, args: &[&str], dir: &Path) -> Output {
    let out = Command::new(binaries().join(program))
        .args(args)
        .current_dir(dir)
        .output()
        .expect("se puede ejecutar el programa");
    assert!(
        out.status.success(),
        "{program} {args:?} falló:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

/// Una carpeta de trabajo con la escena y el cubo.
fn workdir(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("disco-{name}"));
    std::fs::create_dir_all(&dir).unwrap();
    for file in ["escena.txt", "cubo.obj"] {
        std::fs::copy(fixture().join(file), dir.join(file)).unwrap();
    }
    dir
}

#[test]
#[ignore = "construye una crate aparte (minutos la primera vez): .ci/run la ejecuta con --ignored"]
fn los_discos_entran_en_la_bvh_y_el_rayo_del_centro_ve_el_rojo() {
    let dir = workdir("bvh");
    let out = run("disco-estructura", &["escena.txt"], &dir);
    // Objetos: el plano y las dos esferas (0–2), luego lo añadido en el
    // orden del archivo: el cubo (3) y el disco rojo (4), tres discos más.
    assert_eq!(String::from_utf8_lossy(&out.stdout).trim(), "BVH Some(4) 8");
}

#[test]
#[ignore = "construye una crate aparte (minutos la primera vez): .ci/run la ejecuta con --ignored"]
fn dos_hilos_dos_trozos_y_memoria_dan_la_misma_imagen() {
    let dir = workdir("trozos");
    run(
        "disco",
        &[
            "escena.txt",
            "-o",
            "entera.png",
            "--threads",
            "2",
            "--memoria",
            "64",
        ],
        &dir,
    );
    let image = image::open(dir.join("entera.png")).unwrap().to_rgb8();
    let centre = image.get_pixel(48, 36);
    assert!(
        centre[0] > 120 && centre[1] < 60 && centre[2] < 60,
        "el centro debía ser el disco rojo, es {centre:?}"
    );
    for tile in ["1/2", "2/2"] {
        let name = format!("trozo-{}.png", &tile[..1]);
        run(
            "disco",
            &["escena.txt", "--tile", tile, "-o", &name, "--threads", "2"],
            &dir,
        );
    }
    run(
        "disco",
        &["--unir", "unida.png", "trozo-1.png", "trozo-2.png"],
        &dir,
    );
    let joined = image::open(dir.join("unida.png")).unwrap().to_rgb8();
    assert!(
        joined == image,
        "los dos trozos unidos no son la imagen entera"
    );
}

#[test]
#[ignore = "construye una crate aparte (minutos la primera vez): .ci/run la ejecuta con --ignored"]
fn un_disco_distinto_cambia_la_huella_de_los_trozos() {
    let dir = workdir("huella");
    run(
        "disco",
        &["escena.txt", "--tile", "1/2", "-o", "a.png"],
        &dir,
    );
    let scene = std::fs::read_to_string(dir.join("escena.txt")).unwrap();
    let changed = scene.replace(
        "disc 2 0.0 -1.5 0.2 0.0 0.0 1.0 0.2",
        "disc 2 0.0 -1.5 0.2 0.0 0.0 1.0 0.25",
    );
    assert_ne!(scene, changed);
    std::fs::write(dir.join("escena.txt"), changed).unwrap();
    run(
        "disco",
        &["escena.txt", "--tile", "2/2", "-o", "b.png"],
        &dir,
    );
    let out = Command::new(binaries().join("disco"))
        .args(["--unir", "c.png", "a.png", "b.png"])
        .current_dir(&dir)
        .output()
        .unwrap();
    assert!(
        !out.status.success(),
        "unió trozos de dos escenas distintas"
    );
    assert!(!dir.join("c.png").exists());
}
