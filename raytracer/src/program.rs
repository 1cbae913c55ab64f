//! El programa final, genérico en la escena: lo que hace `raytracer` con
//! cualquier escena que extienda la del cuaderno.

use std::borrow::Borrow;
use std::ffi::OsString;
use std::path::PathBuf;
use std::process::ExitCode;

use practica2_color::save_png_rgb8;
use practica4_escena::SceneKeywords;
use practica5_trazado::Raytracer;
use proyecto1::{cli, cli::ExtraUsage, cli::Options};
use tema3_paralelo::{
    DEFAULT_MEMORY_MIB, Tile, TileInfo, check_tile_output, load_tile, merge_tiles, parse_threads,
    save_tile, start_budget,
};

use crate::{FinalScene, entrada, estimate, fingerprint, tracer, world};

fn extra() -> ExtraUsage<'static> {
    ExtraUsage {
        synopsis: " [--threads N] [--tile I/N] [--memoria MiB] [--sin-limite]",
        forms: "raytracer --unir SALIDA TROZO...\n",
        options: "  \
--threads N          cuántos hilos renderizan (1 a 1024); gana sobre la línea\n                       \
`threads N` de la escena. Por omisión, los núcleos de la máquina\n  \
--tile I/N           renderiza sólo el trozo I de N (franjas horizontales de\n                       \
filas, de arriba abajo) en un PNG propio. Sin -o, el trozo va a\n                       \
ESCENA con extensión .trozo-I-de-N.png\n  \
--memoria MiB        la memoria que puede usar el render (por omisión 1024 MiB);\n                       \
se revisa antes de reservarla\n  \
--sin-limite         renderiza aunque la prueba piloto estime más de un día\n  \
--unir SALIDA TROZO...\n                       \
junta en SALIDA los trozos de una imagen, en cualquier orden\n",
    }
}

/// Lo que este programa añade a las opciones comunes.
#[derive(Debug)]
struct Flags {
    threads: Option<usize>,
    tile: Option<Tile>,
    memory_mib: u64,
    unlimited: bool,
}

impl Default for Flags {
    fn default() -> Flags {
        Flags {
            threads: None,
            tile: None,
            memory_mib: DEFAULT_MEMORY_MIB,
            unlimited: false,
        }
    }
}

impl Flags {
    fn option(
        &mut self,
        flag: &str,
        args: &mut dyn Iterator<Item = OsString>,
    ) -> Result<bool, String> {
        let mut value = |what: &str| {
            args.next()
                .map(|v| v.to_string_lossy().into_owned())
                .ok_or_else(|| format!("a la opción {flag} le falta {what}"))
        };
        match flag {
            "--threads" => self.threads = Some(parse_threads(&value("el número de hilos")?)?),
            "--tile" => self.tile = Some(value("el trozo I/N")?.parse()?),
            "--memoria" => {
                let text = value("los MiB")?;
                self.memory_mib = text.parse::<u64>().ok().filter(|m| *m > 0).ok_or_else(|| {
                    format!("--memoria lleva un número entero de MiB, se encontró «{text}»")
                })?;
            }
            "--sin-limite" => self.unlimited = true,
            "--unir" => {
                return Err("--unir va primero, sin ESCENA: --unir SALIDA TROZO...".to_string());
            }
            _ => return Ok(false),
        }
        Ok(true)
    }
}

/// El programa final entero —opciones, `--threads`, `--tile`, `--unir`,
/// `--memoria`, la prueba piloto— para la escena `S`: la del cuaderno
/// ([`FinalScene`]) o una que la extienda con palabras clave y primitivas
/// nuevas ([`SceneObject`](tema1_mallas::SceneObject)). Es todo el `main` del programa
/// `raytracer`; una crate que añade una primitiva escribe el suyo en tres
/// líneas:
///
/// ```no_run
/// fn main() -> std::process::ExitCode {
///     raytracer::run::<raytracer::FinalScene>("raytracer", "El raytracer del cuaderno.")
/// }
/// ```
pub fn run<S>(program: &str, about: &str) -> ExitCode
where
    S: SceneKeywords + Borrow<FinalScene>,
{
    let args: Vec<OsString> = std::env::args_os().skip(1).collect();
    if args.first().is_some_and(|a| a == "--unir") {
        return merge(program, about, &args[1..]);
    }
    let mut flags = Flags::default();
    let parsed = cli::parse_or_exit(program, about, &extra(), &mut |flag, rest| {
        flags.option(flag, rest)
    });
    let mut options = match parsed {
        Ok(options) => options,
        Err(code) => return code,
    };
    if let Some(tile) = flags.tile {
        if !args.iter().any(|a| a == "-o" || a == "--salida") {
            options.output = options
                .scene
                .with_extension(format!("trozo-{}-de-{}.png", tile.index, tile.count));
        }
        if let Err(message) = check_tile_output(&options.output) {
            return cli::usage_error(program, about, &extra(), &message);
        }
    }
    let result = render::<S>(&options, &flags).map_err(entrada::safe);
    cli::finish(program, &options.output, result)
}

/// Lee la escena, revisa que el render cabe en memoria y en tiempo, lo hace
/// en paralelo (toda la imagen o un trozo) y lo guarda.
///
/// Todo lo que puede fallar se revisa antes de renderizar: que la salida se
/// puede escribir, que la escena y la imagen caben en `--memoria` y que la
/// prueba piloto no estima más de un día.
fn render<S>(options: &Options, flags: &Flags) -> Result<(), String>
where
    S: SceneKeywords + Borrow<FinalScene>,
{
    cli::check_output_writable(&options.output)?;
    // Leer las mallas y construir la BVH usan los hilos de rayon: los de
    // `--threads`, o los de la máquina (el render, los que resuelve la
    // escena). Si ya estaban creados, se quedan como estaban.
    let _ = rayon::ThreadPoolBuilder::new()
        .num_threads(flags.threads.unwrap_or(0))
        .build_global();
    let loaded: S = entrada::load_final_scene(&options.scene, flags.memory_mib)?;
    let scene: &FinalScene = loaded.borrow();
    let world = world(scene);
    let raytracer = tracer(scene, &world, scene.resolve(flags.threads));
    let camera = raytracer.camera();
    let rows = match flags.tile {
        Some(tile) => tile.rows(camera.height)?,
        None => 0..camera.height,
    };
    entrada::reserve_image(camera.width as u64 * rows.len() as u64)?;
    let work = estimate(scene, &world, rows.clone());
    if let Some(warning) = work.verdict(raytracer.threads, flags.unlimited)? {
        eprintln!("{}: aviso: {warning}", options.scene.display());
    }
    let png = options
        .output
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("png"));
    match flags.tile {
        // Un PNG: cada fila se cuantiza al terminar (3 bytes por píxel en
        // memoria, no 24); el archivo es el mismo byte por byte.
        None if png => {
            let image = raytracer.render_lines_rgb8_with_bar(rows.clone());
            if let Some(at) = image.first_non_finite {
                return Err(entrada::non_finite(at, image.width, &world, camera, rows));
            }
            save_png_rgb8(&options.output, image.width, image.height, &image.rgb)
                .map_err(|e| e.to_string())
        }
        None => {
            let image = raytracer.render();
            entrada::check_finite(&image, &world, camera, rows)?;
            image.save(&options.output).map_err(|e| e.to_string())
        }
        Some(tile) => {
            let info = TileInfo {
                tile,
                width: camera.width,
                height: camera.height,
                scene: fingerprint(scene),
            };
            let image = raytracer.render_lines_with_bar(rows.clone());
            entrada::check_finite(&image, &world, camera, rows)?;
            save_tile(&image, &info, &options.output)
        }
    }
}

/// `--unir SALIDA TROZO…`: junta los trozos y guarda la imagen.
fn merge(program: &str, about: &str, args: &[OsString]) -> ExitCode {
    let Some((output, tiles)) = args.split_first().filter(|(_, tiles)| !tiles.is_empty()) else {
        return cli::usage_error(
            program,
            about,
            &extra(),
            "--unir lleva la imagen SALIDA y después los TROZOS",
        );
    };
    let output = PathBuf::from(output);
    if let Err(message) = cli::check_output_format(&output) {
        return cli::usage_error(program, about, &extra(), &message);
    }
    let tiles: Vec<PathBuf> = tiles.iter().map(PathBuf::from).collect();
    let result = if load_tile(&output).is_ok() {
        Err(format!(
            "la SALIDA «{}» es un trozo: el primer nombre tras --unir es la imagen que se escribe",
            output.display()
        ))
    } else {
        start_budget(DEFAULT_MEMORY_MIB);
        merge_tiles(&tiles).and_then(|image| image.save(&output).map_err(|e| e.to_string()))
    };
    cli::finish(program, &output, result.map_err(entrada::safe))
}
