//! `cargo run --release -p grafica -- [CARPETA] [--tamano N] [--corridas R]`
//! (o `cargo xtask grafica`): la gráfica error contra tiempo del libro.
//!
//! Renderiza tres escenas fijas con cada método de muestreo y de recursión,
//! mide el tiempo de cada render completo (mediana de R corridas, un hilo,
//! compilación `--release`) y su error contra una referencia convergida
//! (RMSE, relMSE con +0.01 y FLIP medio), y escribe en CARPETA (por omisión
//! `docs/libro/grafica`) `datos.csv`, las gráficas (`grafica.svg` y
//! `grafica-recursion.svg` con el RMSE, `grafica-flip.svg` y
//! `grafica-flip-recursion.svg` con FLIP) y `resumen.txt` (comparaciones a
//! igual tiempo y a igual número de muestras, pendientes ajustadas y el
//! frente de Pareto).
//!
//! Con `--desde-csv` no mide nada: vuelve a dibujar las gráficas a partir
//! del `datos.csv` que ya está en CARPETA (para cambiar el dibujo sin
//! cambiar los números).

mod experiment;
mod metrics;
mod plot;
mod report;
mod scenes;

use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

/// Lo que se puede cambiar desde la línea de órdenes.
pub struct Options {
    /// Dónde se escriben los resultados.
    pub out: PathBuf,
    /// Lado de las imágenes, en píxeles.
    pub size: usize,
    /// Corridas por configuración (la mediana del tiempo; las semillas de
    /// los métodos aleatorios).
    pub runs: u32,
    /// Muestras por lado de la referencia estratificada.
    pub reference_n: u32,
    /// Sólo redibujar las gráficas desde `datos.csv`.
    pub from_csv: bool,
}

const USAGE: &str = "\
Uso: grafica [CARPETA] [--tamano N] [--corridas R] [--referencia N]
       grafica [CARPETA] --desde-csv
  CARPETA         dónde escribir datos.csv, las gráficas (grafica*.svg) y
                  resumen.txt (por omisión docs/libro/grafica)
  --desde-csv     no mide: redibuja las gráficas con el datos.csv de CARPETA
  --tamano N      lado de las imágenes en píxeles (por omisión 128)
  --corridas R    corridas por configuración, R ≥ 3 para la mediana (por omisión 5)
  --referencia N  N×N muestras estratificadas por píxel en la referencia (por omisión 64)
";

fn parse_args() -> Result<Options, String> {
    let mut options = Options {
        out: PathBuf::from("docs/libro/grafica"),
        size: 128,
        runs: 5,
        reference_n: 64,
        from_csv: false,
    };
    let mut args = std::env::args().skip(1);
    while let Some(arg) = args.next() {
        let mut number = |name: &str| -> Result<u64, String> {
            let text = args.next().ok_or(format!("a {name} le falta el número"))?;
            text.parse()
                .map_err(|_| format!("{name}: «{text}» no es un número"))
        };
        match arg.as_str() {
            "--tamano" | "--tamaño" => options.size = number("--tamano")?.max(8) as usize,
            "--corridas" => options.runs = number("--corridas")?.max(1) as u32,
            "--referencia" => options.reference_n = number("--referencia")?.max(1) as u32,
            "--desde-csv" => options.from_csv = true,
            "-h" | "--help" => return Err(String::new()),
            s if s.starts_with('-') => return Err(format!("opción desconocida «{s}»")),
            s => options.out = PathBuf::from(s),
        }
    }
    Ok(options)
}

fn main() -> ExitCode {
    let options = match parse_args() {
        Ok(o) => o,
        Err(message) => {
            if !message.is_empty() {
                eprintln!("grafica: error: {message}\n");
            }
            eprint!("{USAGE}");
            return if message.is_empty() {
                ExitCode::SUCCESS
            } else {
                ExitCode::FAILURE
            };
        }
    };
    let start = Instant::now();
    match run(&options) {
        Ok(()) => {
            eprintln!(
                "grafica: listo en {:.0} s; resultados en {}",
                start.elapsed().as_secs_f64(),
                options.out.display()
            );
            ExitCode::SUCCESS
        }
        Err(message) => {
            eprintln!("grafica: error: {message}");
            ExitCode::FAILURE
        }
    }
}

/// Las cuatro gráficas de `figures` en `options.out`.
fn draw(figures: &[plot::Figure], options: &Options) -> Result<(), String> {
    use experiment::Panel;
    for (name, panel, metric) in [
        ("grafica.svg", Panel::Sampling, plot::Metric::Rmse),
        (
            "grafica-recursion.svg",
            Panel::Recursion,
            plot::Metric::Rmse,
        ),
        ("grafica-flip.svg", Panel::Sampling, plot::Metric::Flip),
        (
            "grafica-flip-recursion.svg",
            Panel::Recursion,
            plot::Metric::Flip,
        ),
    ] {
        plot::chart(figures, panel, metric, &options.out.join(name))?;
    }
    Ok(())
}

/// Redibuja las gráficas con el `datos.csv` de `options.out`.
fn redraw(options: &Options) -> Result<(), String> {
    let path = options.out.join("datos.csv");
    let text = std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    let cases = scenes::cases(16)?;
    let scenes: Vec<(&str, &str, u32)> = cases
        .iter()
        .map(|c| (c.id, c.title, c.scene.oversampling))
        .collect();
    draw(&plot::from_csv(&text, &scenes)?, options)
}

fn run(options: &Options) -> Result<(), String> {
    if options.from_csv {
        return redraw(options);
    }
    if cfg!(debug_assertions) {
        eprintln!("grafica: aviso: compilación sin --release; los tiempos no son representativos");
    }
    std::fs::create_dir_all(&options.out).map_err(|e| format!("{}: {e}", options.out.display()))?;
    let cases = scenes::cases(options.size)?;
    let mut studies = Vec::new();
    for case in &cases {
        studies.push(experiment::study(case, options));
    }
    let write = |name: &str, text: String| {
        let path = options.out.join(name);
        std::fs::write(&path, text).map_err(|e| format!("{}: {e}", path.display()))
    };
    write("datos.csv", report::csv(&studies))?;
    let summary = report::summary(&studies, options);
    print!("{summary}");
    write("resumen.txt", summary)?;
    let figures: Vec<plot::Figure> = studies.iter().map(plot::Figure::from_study).collect();
    draw(&figures, options)
}
