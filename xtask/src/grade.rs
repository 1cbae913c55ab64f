//! `calificar`: las pruebas oficiales contra el `src/` de cada estudiante.
//!
//! - [`items`]: qué se califica (las tablas y las figuras de los proyectos);
//! - [`workshop`]: el taller de calificación (este repositorio con el `src/`
//!   del estudiante);
//! - [`compile`]: compilar las pruebas oficiales en el taller;
//! - [`run`]: ejecutarlas dentro de bubblewrap, con límites sobre todo el
//!   árbol de procesos, y recoger lo que registran por su canal;
//! - [`judge`]: juzgar, en este proceso, lo que registró cada prueba contra
//!   lo que registró la solución;
//! - [`suspicious`]: lo que conviene leer a mano, del árbol sintáctico;
//! - [`verify`]: `cargo xtask verificar`.

mod compile;
mod items;
mod judge;
mod run;
mod suspicious;
mod verify;
mod workshop;

use std::collections::{BTreeMap, HashMap};
use std::fmt::Write as _;
use std::fs;
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::time::{Duration, Instant};

pub use compile::json_string;
pub use verify::verificar;

use crate::{practica_index, practicas, root};
use items::Graded;
use judge::Verdict;
use run::{Limits, Runner, TestRun};

/// El resultado de una práctica.
#[derive(Debug, Clone, Default)]
pub struct Score {
    pub passed: usize,
    /// Las pruebas oficiales, aunque no compile.
    pub total: usize,
    /// Las pruebas aprobadas (para `--esperar 0`).
    pub passing: Vec<String>,
    /// La primera prueba fallida y lo que dijo.
    pub first_failure: Option<(String, String)>,
    /// Si no compiló, falta o no se pudo ejecutar.
    pub problem: Option<String>,
    /// Las prácticas anteriores que se tomaron de la solución para compilar
    /// ésta (porque las del estudiante no compilan o faltan).
    pub with_solution_of: Vec<&'static str>,
    /// Pruebas que el ejecutable lista y las fuentes oficiales no declaran (no
    /// cuentan).
    pub unknown: Vec<String>,
}

/// Un estudiante calificado.
#[derive(Debug, Clone)]
pub struct Row {
    pub name: String,
    pub scores: Vec<Score>,
    /// Lo que conviene revisar a mano en su código.
    pub warnings: Vec<String>,
    /// Si se calificó dentro de bubblewrap.
    pub isolated: bool,
}

/// Las opciones de `calificar`.
#[derive(Debug, Clone)]
pub struct Options {
    pub dir: PathBuf,
    pub csv: Option<PathBuf>,
    /// Para la integración continua: exige 100 % (la solución) o 0 % (el esqueleto).
    pub expect: Option<u32>,
    /// Sólo estas prácticas (para la integración continua).
    pub only: Option<Vec<String>>,
    /// Las prácticas anteriores a ésta (índice en [`practicas()`]) se dan
    /// resueltas: no se califican y se toman de este repositorio.
    pub desde: usize,
    pub limits: Limits,
    pub isolated: bool,
}

impl Options {
    pub fn new(dir: PathBuf) -> Options {
        Options {
            dir,
            csv: None,
            expect: None,
            only: None,
            desde: 0,
            limits: Limits::default(),
            isolated: true,
        }
    }
}

pub fn calificar(args: &[String]) -> Result<(), String> {
    let mut dir = None;
    let mut opts = Options::new(PathBuf::new());
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--csv" => {
                opts.csv = Some(PathBuf::from(
                    it.next().ok_or("a --csv le falta el ARCHIVO")?,
                ))
            }
            "--desde" => {
                opts.desde = practica_index(it.next().ok_or("a --desde le falta la práctica")?)?;
            }
            "--memoria" => {
                opts.limits.memory_mib = it.next().and_then(|v| v.parse().ok()).ok_or(
                    "--memoria lleva los MiB de todos los procesos de una prueba (0: sin límite)",
                )?;
            }
            "--tiempo" => {
                opts.limits.row_min = it
                    .next()
                    .and_then(|v| v.parse().ok())
                    .map(Duration::from_secs_f64)
                    .ok_or("--tiempo lleva los segundos mínimos de cada prueba")?;
            }
            // Ya es lo normal.
            "--aislado" => opts.isolated = true,
            "--sin-aislar" => opts.isolated = false,
            "--esperar" => {
                opts.expect = Some(
                    it.next()
                        .and_then(|v| v.parse().ok())
                        .filter(|v| *v == 0 || *v == 100)
                        .ok_or("--esperar lleva 0 o 100")?,
                );
            }
            "--solo" => {
                let list = it.next().ok_or("a --solo le faltan los crates")?;
                opts.only = Some(list.split(',').map(str::to_string).collect());
            }
            s if s.starts_with('-') => return Err(format!("opción desconocida «{s}»")),
            s => dir = Some(PathBuf::from(s)),
        }
    }
    opts.dir = dir.ok_or("falta DIR: un taller, o una carpeta con un taller por estudiante")?;
    let (graded, rows) = grade(&opts)?;
    if let Some(csv) = &opts.csv {
        fs::write(csv, csv_text(&graded, &rows)).map_err(|e| format!("{}: {e}", csv.display()))?;
        println!("\nCSV escrito en {}", csv.display());
    }
    let defects = defects(&opts, &graded, &rows);
    if !defects.is_empty() {
        return Err(format!(
            "la calificación no es la esperada:\n  {}",
            defects.join("\n  ")
        ));
    }
    Ok(())
}

/// Califica cada taller de `opts.dir` e imprime su tabla.
pub fn grade(opts: &Options) -> Result<(Vec<Graded>, Vec<Row>), String> {
    let dir = &opts.dir;
    let students: Vec<PathBuf> = if dir.join("Cargo.toml").exists() {
        vec![dir.clone()]
    } else {
        let mut v: Vec<PathBuf> = fs::read_dir(dir)
            .map_err(|e| format!("{}: {e}", dir.display()))?
            .flatten()
            .map(|e| e.path())
            .filter(|p| p.join("Cargo.toml").exists())
            .collect();
        v.sort();
        v
    };
    if students.is_empty() {
        return Err(format!(
            "{}: no hay ningún taller (carpeta con Cargo.toml)",
            dir.display()
        ));
    }
    let root = root();
    let work = root.join("target/calificar");
    let workshop = work.join("taller");
    let target = work.join("target");
    let index = |c: &str| practicas().iter().position(|(p, _)| *p == c);
    if let Some(only) = &opts.only {
        if let Some(bad) = only.iter().find(|c| index(c).is_none()) {
            return Err(format!("--solo: «{bad}» no es una práctica"));
        }
    }
    let graded: Vec<Graded> = items::graded(&root)?
        .into_iter()
        .filter(|g| index(g.crate_name).is_some_and(|i| i >= opts.desde))
        .filter(|g| {
            opts.only
                .as_ref()
                .is_none_or(|o| o.iter().any(|c| c == g.crate_name))
        })
        .collect();
    fs::create_dir_all(&workshop).map_err(|e| format!("{}: {e}", workshop.display()))?;
    fs::create_dir_all(&target).map_err(|e| format!("{}: {e}", target.display()))?;
    let runner = Runner::new(
        opts.limits.clone(),
        opts.isolated,
        &workshop,
        std::slice::from_ref(&target),
        &work.join("canales"),
    )?;
    let memory = match runner.limits.memory_mib {
        0 => "sin límite".to_string(),
        m => format!("{m} MiB entre todos los procesos de una prueba"),
    };
    println!(
        "Calificando {} taller(es). Hilos de prueba por proceso: {}; memoria: {memory}; \
         a lo más {} procesos; cada prueba, {:.0} s más {} veces lo que tarda la solución; {}.",
        students.len(),
        runner.jobs,
        runner.limits.processes,
        runner.limits.row_min.as_secs_f64(),
        runner.limits.factor,
        isolation(opts.isolated)
    );
    let reference = reference(&root, &workshop, &target, &runner)?;
    let ctx = Ctx {
        root: &root,
        workshop: &workshop,
        target: &target,
        graded: &graded,
        desde: opts.desde,
        runner: &runner,
        reference: &reference,
    };
    let mut rows = Vec::new();
    for student in &students {
        let name = student
            .canonicalize()
            .ok()
            .and_then(|p| p.file_name().map(|n| n.to_string_lossy().into_owned()))
            .unwrap_or_else(|| student.display().to_string());
        let start = Instant::now();
        let (scores, warnings) = ctx.grade_student(student)?;
        let row = Row {
            name,
            scores,
            warnings,
            isolated: opts.isolated,
        };
        print_row(&graded, &row, start.elapsed());
        rows.push(row);
    }
    Ok((graded, rows))
}

/// Lo que no cambia de un estudiante a otro.
struct Ctx<'a> {
    root: &'a Path,
    workshop: &'a Path,
    target: &'a Path,
    graded: &'a [Graded],
    desde: usize,
    runner: &'a Runner,
    reference: &'a Reference,
}

/// Lo que registró la solución en cada prueba calificada: (crate, prueba de
/// integración) → (las pruebas oficiales, en orden; lo que registró cada una).
#[derive(Debug, Clone, Default)]
pub struct Reference {
    suites: HashMap<(String, String), SuiteReference>,
}

/// Las pruebas oficiales de una prueba de integración, en orden, y lo que
/// registró la solución en cada una.
type SuiteReference = (Vec<String>, BTreeMap<String, TestRun>);

/// La referencia de esta ejecución del calificador (la misma semilla para
/// todos): se calcula la primera vez.
static REFERENCE: Mutex<Option<Reference>> = Mutex::new(None);

fn isolation(isolated: bool) -> &'static str {
    if isolated {
        "aislados con bubblewrap (sin red, sin el repositorio del docente)"
    } else {
        "SIN AISLAR (--sin-aislar): el código de la entrega vio este repositorio y tu entorno"
    }
}

/// Compila la solución (este repositorio) en el taller, copia sus
/// ejecutables de pruebas aparte y los ejecuta: lo que registran es lo
/// esperado de cada prueba, y cuánto tardan fija el tiempo de cada una.
fn reference(
    root: &Path,
    workshop: &Path,
    target: &Path,
    runner: &Runner,
) -> Result<Reference, String> {
    let mut cached = REFERENCE.lock().unwrap_or_else(|e| e.into_inner());
    if let Some(r) = cached.as_ref() {
        return Ok(r.clone());
    }
    let start = Instant::now();
    println!("Ejecutando la solución para tener lo esperado de cada prueba…");
    let graded = items::graded(root)?;
    workshop::prepare(root, root, workshop, &|_| true)?;
    let tests: Vec<(&str, &str)> = graded
        .iter()
        .flat_map(|g| g.suites.iter().map(|s| (g.crate_name, s.target.as_str())))
        .collect();
    let build = compile::build(workshop, target, &tests, runner.isolated())?;
    // Dentro de la carpeta de compilación: el entorno aislado la ve.
    let copies = target.join("solucion");
    fs::create_dir_all(&copies).map_err(|e| format!("{}: {e}", copies.display()))?;
    let mut reference = Reference::default();
    for g in &graded {
        if let Some(e) = build.error(g.crate_name) {
            return Err(format!("la solución de {} no compila: {e}", g.crate_name));
        }
        let crate_dir = workshop.join(g.crate_name);
        for suite in &g.suites {
            let exe = build
                .executable(g.crate_name, &suite.target)
                .ok_or_else(|| {
                    format!(
                        "la solución: no se compiló {}/tests/{}.rs: {}",
                        g.crate_name,
                        suite.target,
                        build.failure.as_deref().unwrap_or("")
                    )
                })?;
            let copy = copies.join(format!("{}-{}", g.crate_name, suite.target));
            fs::copy(exe, &copy).map_err(|e| format!("{}: {e}", copy.display()))?;
            let listing = runner.list(&copy, &crate_dir)?;
            let (names, _) = items::official_names(&listing, suite, &g.sources);
            let runs = runner.run_suite(&copy, &crate_dir, &names, &|_| Duration::from_secs(600));
            for name in &names {
                let run = runs.get(name);
                if !run.is_some_and(|r| r.end.as_ref().is_some_and(|(ok, _)| *ok)) {
                    let why = run
                        .and_then(|r| r.why.clone().or(r.end.as_ref().map(|e| e.1.clone())))
                        .unwrap_or_else(|| {
                            "no avisó que empezaba: ¿le falta `use apoyo::test;` a su archivo?"
                                .into()
                        });
                    return Err(format!(
                        "la solución no pasa {}/tests/{}.rs: {name}: {why}",
                        g.crate_name, suite.target
                    ));
                }
            }
            reference.suites.insert(
                (g.crate_name.to_string(), suite.target.clone()),
                (names, runs),
            );
        }
    }
    println!(
        "La solución pasa sus {} pruebas ({:.1} s).",
        reference
            .suites
            .values()
            .map(|(n, _)| n.len())
            .sum::<usize>(),
        start.elapsed().as_secs_f64()
    );
    *cached = Some(reference.clone());
    Ok(reference)
}

impl Ctx<'_> {
    /// Califica cada práctica por su cuenta: si una no compila (o falta), las
    /// siguientes se compilan con la solución de ésa, en otra vuelta.
    fn grade_student(&self, student: &Path) -> Result<(Vec<Score>, Vec<String>), String> {
        let given = |c: &str| practicas()[..self.desde].iter().any(|(p, _)| *p == c);
        let missing = workshop::prepare(self.root, student, self.workshop, &given)?;
        let mut warnings = Vec::new();
        for (c, _) in &practicas()[self.desde..] {
            if !missing.contains(c) && workshop::has_anchors(self.root, c) {
                let src = self.workshop.join(c).join("src");
                let official = self.root.join(c).join("src");
                warnings.extend(suspicious::report(&src, &official, c));
            }
        }
        // Las prácticas con el src/ de la solución, y por qué no se califican.
        let mut replaced: Vec<(&'static str, String)> = missing
            .iter()
            .map(|c| (*c, format!("falta {c}/src/lib.rs en la entrega")))
            .collect();
        let mut scores: Vec<Option<Score>> = vec![None; self.graded.len()];
        while scores.iter().any(Option::is_none) {
            // Las que tienen la solución en esta compilación.
            let in_build: Vec<&str> = replaced.iter().map(|(c, _)| *c).collect();
            let tests: Vec<(&str, &str)> = self
                .graded
                .iter()
                .zip(&scores)
                .filter(|(_, s)| s.is_none())
                .flat_map(|(g, _)| g.suites.iter().map(|s| (g.crate_name, s.target.as_str())))
                .collect();
            let build = compile::build(self.workshop, self.target, &tests, self.runner.isolated())?;
            // Una práctica que no compila: sólo la primera de cada vuelta es
            // seguro culpa suya; las siguientes se vuelven a compilar con la
            // solución de ella.
            let mut changed = false;
            for (i, (crate_name, _)) in practicas().iter().enumerate() {
                let replaced_now = replaced.iter().any(|(c, _)| c == crate_name);
                if let Some(error) = build.error(crate_name) {
                    if changed {
                        continue;
                    }
                    changed = true;
                    if !replaced_now && i >= self.desde {
                        replaced.push((crate_name, format!("no compila: {error}")));
                        workshop::use_solution(self.root, self.workshop, crate_name)?;
                    } else {
                        // La solución no compila con lo anterior del estudiante (que
                        // cambió algo que ésta usa): la solución de todo lo anterior.
                        let before: Vec<&str> = practicas()[..i]
                            .iter()
                            .map(|(c, _)| *c)
                            .filter(|c| !replaced.iter().any(|(r, _)| r == c))
                            .filter(|c| !given(c))
                            .collect();
                        if before.is_empty() {
                            return Err(format!("la solución de {crate_name} no compila: {error}"));
                        }
                        for c in before {
                            let why =
                                format!("{c} no es compatible con la solución de {crate_name}");
                            replaced.push((c, why));
                            workshop::use_solution(self.root, self.workshop, c)?;
                        }
                    }
                    continue;
                }
                let Some(g) = self.graded.iter().position(|g| g.crate_name == *crate_name) else {
                    continue;
                };
                if scores[g].is_some() {
                    continue;
                }
                let exes: Option<Vec<&Path>> = self.graded[g]
                    .suites
                    .iter()
                    .map(|s| build.executable(crate_name, &s.target))
                    .collect();
                match exes {
                    Some(exes) => {
                        let problem = replaced
                            .iter()
                            .find(|(c, _)| c == crate_name)
                            .map(|(_, why)| why.clone());
                        let with_solution_of = in_build
                            .iter()
                            .copied()
                            .filter(|c| index_of(c) < i)
                            .collect();
                        let mut score = self.run(&self.graded[g], &exes, problem.is_none())?;
                        score.problem = problem;
                        score.with_solution_of = with_solution_of;
                        scores[g] = Some(score);
                    }
                    None if changed => {}
                    None => {
                        // Cargo falló sin un error del compilador: la culpa es del
                        // crate que nombra su mensaje, si es del estudiante.
                        let failure = build.failure.as_deref().unwrap_or("(cargo no dijo nada)");
                        let culprit = practicas()[self.desde..]
                            .iter()
                            .map(|(c, _)| *c)
                            .filter(|c| !replaced.iter().any(|(r, _)| r == c))
                            .find(|c| failure.contains(&format!("/{c}/")));
                        let Some(culprit) = culprit else {
                            return Err(format!(
                                "las pruebas de {crate_name} no se compilaron, sin un error del \
                                 compilador:\n{failure}"
                            ));
                        };
                        let last = failure.lines().rfind(|l| l.starts_with("error"));
                        let why = format!("no compila: {}", last.unwrap_or("cargo falló"));
                        replaced.push((culprit, why));
                        workshop::use_solution(self.root, self.workshop, culprit)?;
                        changed = true;
                    }
                }
            }
        }
        Ok((scores.into_iter().flatten().collect(), warnings))
    }

    /// Ejecuta las pruebas oficiales de cada ejecutable y las juzga contra
    /// la referencia (sin `execute`, sólo cuenta el total: la práctica no se
    /// califica).
    fn run(&self, graded: &Graded, exes: &[&Path], execute: bool) -> Result<Score, String> {
        let crate_dir = self.workshop.join(graded.crate_name);
        let mut score = Score::default();
        for (suite, exe) in graded.suites.iter().zip(exes) {
            let key = (graded.crate_name.to_string(), suite.target.clone());
            let Some((names, solution)) = self.reference.suites.get(&key) else {
                return Err(format!("sin referencia para {}/{}", key.0, key.1));
            };
            score.total += names.len();
            if !execute {
                continue;
            }
            let limits = &self.runner.limits;
            let limit =
                |name: &str| limits.row(solution.get(name).map_or(Duration::ZERO, |r| r.elapsed));
            let runs = self.runner.run_suite(exe, &crate_dir, names, &limit);
            let nothing = TestRun::default();
            for name in names {
                let expected = solution.get(name).unwrap_or(&nothing);
                match judge::judge(expected, runs.get(name).unwrap_or(&nothing)) {
                    Verdict::Pass => {
                        score.passed += 1;
                        score.passing.push(name.clone());
                    }
                    Verdict::Fail(why) => {
                        if score.first_failure.is_none() {
                            score.first_failure = Some((name.clone(), why));
                        }
                    }
                }
            }
        }
        Ok(score)
    }
}

fn index_of(crate_name: &str) -> usize {
    practicas()
        .iter()
        .position(|(c, _)| *c == crate_name)
        .unwrap_or(usize::MAX)
}

/// El renglón de la tabla de un estudiante: la columna de la derecha.
fn status(score: &Score) -> String {
    let mut parts = Vec::new();
    if !score.with_solution_of.is_empty() {
        parts.push(format!(
            "(con {} de la solución)",
            score.with_solution_of.join(", ")
        ));
    }
    match (&score.problem, &score.first_failure) {
        (Some(p), _) => parts.push(p.clone()),
        (None, Some((test, message))) => parts.push(format!("{test}: {message}")),
        (None, None) => {}
    }
    parts.join(" ")
}

fn print_row(graded: &[Graded], row: &Row, elapsed: Duration) {
    println!("\n== {}", row.name);
    println!(
        "{:<24} {:>10}  primera prueba fallida",
        "práctica", "aprobadas"
    );
    for (g, score) in graded.iter().zip(&row.scores) {
        println!(
            "{:<24} {:>10}  {}",
            g.crate_name,
            format!("{}/{}", score.passed, score.total),
            status(score)
        );
    }
    let (passed, total) = sums(&row.scores);
    println!(
        "{:<24} {:>10}  {:.1} % (calificado en {:.1} s, {})",
        "total",
        format!("{passed}/{total}"),
        percent(passed, total),
        elapsed.as_secs_f64(),
        if row.isolated {
            "aislado"
        } else {
            "SIN AISLAR"
        }
    );
    for (g, score) in graded.iter().zip(&row.scores) {
        if !score.unknown.is_empty() {
            println!(
                "aviso: {}: el ejecutable lista pruebas que las fuentes oficiales no declaran (no cuentan): {}",
                g.crate_name,
                score.unknown.join(", ")
            );
        }
    }
    if !row.warnings.is_empty() {
        println!("construcciones sospechosas (léelas: pueden traer código o datos de fuera):");
        for w in &row.warnings {
            println!("  {w}");
        }
    }
}

fn sums(scores: &[Score]) -> (usize, usize) {
    (
        scores.iter().map(|s| s.passed).sum(),
        scores.iter().map(|s| s.total).sum(),
    )
}

fn percent(passed: usize, total: usize) -> f64 {
    100.0 * passed as f64 / total.max(1) as f64
}

/// Un renglón por estudiante: `aprobadas/total` de cada práctica, el
/// porcentaje (cada prueba vale lo mismo) y las notas.
fn csv_text(graded: &[Graded], rows: &[Row]) -> String {
    let quote = |s: &str| format!("\"{}\"", s.replace('"', "\"\""));
    let mut text = String::from("alumno");
    for g in graded {
        let _ = write!(text, ",{}", g.crate_name);
    }
    text.push_str(",porcentaje,notas\n");
    for row in rows {
        let _ = write!(text, "{}", quote(&row.name));
        for s in &row.scores {
            let _ = write!(text, ",{}/{}", s.passed, s.total);
        }
        let (passed, total) = sums(&row.scores);
        let mut notes: Vec<String> = graded
            .iter()
            .zip(&row.scores)
            .filter_map(|(g, s)| {
                let st = status(&Score {
                    first_failure: None,
                    ..s.clone()
                });
                (!st.is_empty()).then(|| format!("{}: {st}", g.crate_name))
            })
            .collect();
        notes.extend(row.warnings.iter().map(|w| format!("revisar {w}")));
        if !row.isolated {
            notes.push("calificado SIN AISLAR (--sin-aislar)".into());
        }
        let _ = writeln!(
            text,
            ",{:.1},{}",
            percent(passed, total),
            quote(&notes.join("; "))
        );
    }
    text
}

/// Lo que no cumple `--esperar`.
fn defects(opts: &Options, graded: &[Graded], rows: &[Row]) -> Vec<String> {
    let mut defects = Vec::new();
    for row in rows {
        let name = &row.name;
        if opts.expect == Some(100) && !row.warnings.is_empty() {
            defects.push(format!("{name}: avisos en la solución: {:?}", row.warnings));
        }
        for (g, s) in graded.iter().zip(&row.scores) {
            let (label, c) = (g.label, g.crate_name);
            match opts.expect {
                Some(100)
                    if s.passed != s.total
                        || s.total == 0
                        || s.problem.is_some()
                        || !s.unknown.is_empty() =>
                {
                    defects.push(format!(
                        "{name}: {label} ({c}) aprueba {}/{}: {}",
                        s.passed,
                        s.total,
                        status(s)
                    ))
                }
                Some(0) if s.passed > 0 => defects.push(format!(
                    "{name}: {label} ({c}): estas pruebas pasan sin escribir nada: {}",
                    s.passing.join(", ")
                )),
                _ => {}
            }
        }
    }
    defects
}
