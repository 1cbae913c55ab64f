#![doc = include_str!("../README.md")]

use std::panic::{self, AssertUnwindSafe};

use raytracer::{
    FinalScene, check_memory, estimate, parse_scene, practica4::Scene as Geometry, tracer, world,
};

/// Las escenas de la tesis (`escenas/`), tal cual: el punto de partida.
pub const SEEDS: &[&str] = &[
    include_str!("../../escenas/practica4-tabla-2.4.1.txt"),
    include_str!("../../escenas/practica7-figura-3.2.3.txt"),
    include_str!("../../escenas/proyecto1-figura-2.6.3.txt"),
    include_str!("../../escenas/proyecto1-figura-2.6.4.txt"),
    include_str!("../../escenas/proyecto2-figura-3.5.2.txt"),
    include_str!("../../escenas/proyecto2-figura-3.5.3.txt"),
    include_str!("../../escenas/proyecto2-figura-3.5.4.txt"),
    include_str!("../../escenas/proyecto2-figura-3.5.6.txt"),
    include_str!("../../escenas/apendice2-1920x1200.txt"),
];

/// Las variantes de la tesis y líneas difíciles escritas a mano.
const TRICKY: &[&str] = &[
    "cameraPos 0 -5 1",
    "cameraLook 0 0 1",
    "cameraUp 0 0 1",
    "size 64 48",
    "vision 45",
    "Material 1 0 0 1 0 0 0 0 1",
    "material 1 0 0 1 0 0 0 0 1 0",
    "light 0 0 10 1 1 1 point",
    "light ambient 0 0 0 0.1 0.1 0.1",
    "light point 0 0 1e308 1e308 1e308 1e308",
    "material 1e308 1e308 1e308 1e308 1e308 1e308 0.9 0.9 1.5",
    "material 1 1 1 1 1 -1 0 0 1",
    "material 1 1 1 1 1 1 1e300 1e300 0",
    "plane 0 0 0 0 0",
    "plane 0 1e-300 0 1e300 1",
    "sphere 0 1e300 1e300 1e300 1e-300",
    "depth 64",
    "oversampling 256",
    "threads 1024",
    "image_size 16384 16384",
    "image_size 8192 8192",
    "field_of_view 179.9999",
    "camera_up 0 0 0",
    "\u{feff}image_size 4 4",
    "sphere 0 0 0 1 1 # comentario",
    "sphere 0\t0 0 1 1\r",
    "triangle 0 0 0 0 1 0 0 0 1 0",
    "triangle 0 0 0 0 0 0 0 0 0 0",
    "triangle 0 1e308 0 0 -1e308 0 0 0 1e308 0",
    "mesh 0 no-existe.obj",
    "mesh 0 x.obj scale 0",
    "mesh 0 x.obj smooth smooth",
    "texture 0 checker 1 1 1 0 0 0 scale 4",
    "texture 0 marble 1 1 1 0 0 0 scale 1e300",
    "texture 0 bricks 1e308 1 1 0 0 0",
    "texture 0 image no-existe.png filter LINEAR",
    "texture 9 checker 1 1 1 0 0 0",
];

/// Valores con los que se reemplaza un número.
const VALUES: &[&str] = &[
    "0",
    "-0",
    "1",
    "-1",
    "0.5",
    "2",
    "1e308",
    "-1e308",
    "1e-320",
    "1e999",
    "nan",
    "NaN",
    "inf",
    "-inf",
    "infinity",
    "99999999999999999999999",
    "18446744073709551616",
    "4294967296",
    "1,5",
    "1.",
    ".5",
    "+3",
    "\u{2212}1",
    "0x10",
    "1_000",
    "uno",
    "ñ",
    "",
    "#",
    "0 0",
];

/// Un generador pseudoaleatorio pequeño y reproducible (splitmix64).
#[derive(Debug, Clone)]
pub struct Rng(u64);

impl Rng {
    /// El generador de la semilla `seed`.
    pub fn new(seed: u64) -> Rng {
        Rng(seed)
    }

    /// El siguiente número de 64 bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// Un entero en `0..n` (`n > 0`).
    pub fn below(&mut self, n: usize) -> usize {
        (self.next_u64() % n.max(1) as u64) as usize
    }

    fn pick<'a>(&mut self, items: &[&'a str]) -> &'a str {
        items[self.below(items.len())]
    }
}

/// Las líneas de todas las semillas y de las líneas difíciles, más las del
/// catálogo de errores de la Práctica IV (los textos entre comillas de sus
/// pruebas), para injertarlas en otras escenas.
pub fn line_pool() -> Vec<String> {
    let catalogue = include_str!("../../practica4-escena/tests/varias/errores.rs");
    let quoted = catalogue
        .lines()
        .filter_map(|l| {
            l.split_once("(\"")
                .and_then(|(_, rest)| rest.split_once("\")"))
        })
        .map(|(text, _)| text.replace("\\n", "\n"))
        .flat_map(|t| t.lines().map(str::to_string).collect::<Vec<_>>());
    SEEDS
        .iter()
        .flat_map(|s| s.lines())
        .chain(TRICKY.iter().copied())
        .map(str::to_string)
        .chain(quoted)
        .filter(|l| !l.trim().is_empty())
        .collect()
}

/// Una escena mutada: una semilla con entre una y ocho mutaciones.
pub fn mutate(rng: &mut Rng, pool: &[String]) -> String {
    let seed = SEEDS[rng.below(SEEDS.len())];
    let mut lines: Vec<String> = seed.lines().map(str::to_string).collect();
    for _ in 0..1 + rng.below(8) {
        let at = rng.below(lines.len() + 1);
        match rng.below(10) {
            // Quitar, repetir o cambiar de lugar una línea.
            0 if !lines.is_empty() => {
                lines.remove(at.min(lines.len() - 1));
            }
            1 if !lines.is_empty() => {
                let line = lines[at.min(lines.len() - 1)].clone();
                lines.insert(at, line);
            }
            2 if lines.len() > 1 => {
                let (i, other) = (at.min(lines.len() - 1), rng.below(lines.len()));
                lines.swap(i, other);
            }
            // Injertar una línea de otra escena o del catálogo.
            3 | 4 => lines.insert(at, pool[rng.below(pool.len())].clone()),
            // Cambiar una palabra por un valor difícil.
            5 | 6 if !lines.is_empty() => {
                let i = at.min(lines.len() - 1);
                let mut words: Vec<String> = lines[i].split(' ').map(str::to_string).collect();
                let w = rng.below(words.len());
                words[w] = rng.pick(VALUES).to_string();
                lines[i] = words.join(" ");
            }
            // Quitar o añadir un valor al final de una línea.
            7 if !lines.is_empty() => {
                let i = at.min(lines.len() - 1);
                if rng.below(2) == 0 {
                    let cut = lines[i].rfind(' ').unwrap_or(0);
                    lines[i].truncate(cut);
                } else {
                    let value = rng.pick(VALUES);
                    lines[i].push(' ');
                    lines[i].push_str(value);
                }
            }
            // Cortar un carácter, o meter uno raro, en cualquier parte.
            8 if !lines.is_empty() => {
                let i = at.min(lines.len() - 1);
                let chars: Vec<char> = lines[i].chars().collect();
                let c = rng.below(chars.len() + 1);
                let odd = [
                    '\0', '\r', '\t', '\u{feff}', '#', 'é', '\u{2013}', ',', '-', '.',
                ];
                let mut out: String = chars[..c].iter().collect();
                if rng.below(2) == 0 {
                    out.push(odd[rng.below(odd.len())]);
                    out.extend(&chars[c..]);
                } else {
                    out.extend(chars.iter().skip(c + 1));
                }
                lines[i] = out;
            }
            // Un número muy largo.
            _ => lines.insert(
                at,
                format!("sphere 0 0 0 {} 1", "9".repeat(1 + rng.below(5000))),
            ),
        }
    }
    lines.join("\n")
}

/// Lo que encontró una entrada que no debía pasar.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Finding {
    /// Qué pasó (el mensaje del pánico, o lo que no se cumple).
    pub what: String,
}

/// Cómo le fue a una entrada.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Outcome {
    /// La escena se rechazó con un error claro.
    Rejected,
    /// Se leyó, pero el programa no la renderizaría (memoria o tiempo).
    Refused,
    /// Se leyó y se renderizó en miniatura.
    Rendered,
}

/// Lee `text` como la escena del programa final y, si es válida, la
/// renderiza en miniatura (a lo más 6×4 píxeles, oversampling 2, depth 4),
/// con las mismas revisiones de memoria y de trabajo que el programa. Un
/// pánico, un error sin lugar en el archivo o un píxel que no es un número
/// son un [`Finding`].
pub fn check(text: &str) -> Result<Outcome, Finding> {
    let result = panic::catch_unwind(AssertUnwindSafe(|| check_inner(text)));
    match result {
        Ok(outcome) => outcome,
        Err(payload) => {
            let what = payload
                .downcast_ref::<String>()
                .cloned()
                .or_else(|| payload.downcast_ref::<&str>().map(|s| s.to_string()))
                .unwrap_or_else(|| "pánico sin mensaje".to_string());
            Err(Finding {
                what: format!("pánico: {what}"),
            })
        }
    }
}

fn check_inner(text: &str) -> Result<Outcome, Finding> {
    let mut scene = match parse_scene::<FinalScene>(text, "fuzz.txt") {
        Ok(loaded) => loaded.scene,
        Err(e) => {
            if e.location.file != "fuzz.txt" || e.message.is_empty() || e.message.len() > 2000 {
                return Err(Finding {
                    what: format!("error mal formado: {e}"),
                });
            }
            return Ok(Outcome::Rejected);
        }
    };
    let (w, h) = (scene.width.min(6), scene.height.min(4));
    let geometry: &mut Geometry = &mut scene;
    if muestreo::resize(geometry, w, h).is_err() {
        return Err(Finding {
            what: "una cámara válida dejó de serlo al achicar la imagen".to_string(),
        });
    }
    scene.oversampling = scene.oversampling.min(2);
    scene.depth = scene.depth.min(4);
    if check_memory(text.len() as u64, (w * h) as u64, 1024).is_err() {
        return Ok(Outcome::Refused);
    }
    let world = world(&scene);
    if estimate(&scene, &world, 0..h).verdict(1, false).is_err() {
        return Ok(Outcome::Refused);
    }
    let image = tracer(&scene, &world, 1).render_lines(0..h, &|_, _| {});
    if let Some(c) = image
        .data
        .iter()
        .find(|c| !(c.r.is_finite() && c.g.is_finite() && c.b.is_finite()))
    {
        return Err(Finding {
            what: format!("un píxel no es un número: {c:?}"),
        });
    }
    Ok(Outcome::Rendered)
}
