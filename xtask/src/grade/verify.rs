//! `cargo xtask verificar`: que las pruebas y la calificación sirven.

use std::fs;
use std::path::Path;

use super::workshop::has_anchors;
use super::{Options, Row, Score, defects, grade, items::Graded};
use crate::{PRACTICAS, esqueleto, root, rust_files};

/// La solución aprueba todo; cada tabla reprueba entera en su esqueleto; las
/// trampas conocidas no suben la calificación; una práctica que no compila
/// no arrastra a las siguientes; la guía del docente dice cuántas pruebas
/// tiene cada práctica.
pub fn verificar() -> Result<(), String> {
    let root = root();
    let mut opts = Options::new(root.clone());
    opts.expect = Some(100);
    let (graded, rows) = grade(&opts)?;
    expect_none(defects(&opts, &graded, &rows))?;
    let solution = &rows[0];
    check_guide(&root, &graded, solution)?;

    let base = root.join("target/verificar");
    for (i, (crate_name, _)) in PRACTICAS.iter().enumerate() {
        if !has_anchors(&root, crate_name) {
            continue;
        }
        // Con la práctica, los proyectos que la siguen (sin código por
        // escribir): sus figuras tampoco pueden pasar con ella vacía.
        let mut only = vec![crate_name.to_string()];
        for (next, _) in &PRACTICAS[i + 1..] {
            if has_anchors(&root, next) {
                break;
            }
            if graded.iter().any(|g| g.crate_name == *next) {
                only.push(next.to_string());
            }
        }
        let dir = skeleton(&base, &format!("desde-{crate_name}"), crate_name)?;
        let mut opts = Options::new(dir);
        opts.expect = Some(0);
        opts.only = Some(only);
        let (g, rows) = grade(&opts)?;
        expect_none(defects(&opts, &g, &rows))?;
    }

    tricks(&base, &graded, solution)?;
    broken_earlier(&base, &graded, solution)?;
    println!(
        "\nverificación completa: la solución aprueba todo, cada esqueleto reprueba su tabla, \
         las trampas no cuentan y cada práctica se califica por su cuenta"
    );
    Ok(())
}

fn expect_none(defects: Vec<String>) -> Result<(), String> {
    if defects.is_empty() {
        Ok(())
    } else {
        Err(format!(
            "la calificación no es la esperada:\n  {}",
            defects.join("\n  ")
        ))
    }
}

/// `cargo xtask esqueleto BASE/NAME --desde DESDE`, borrando antes la carpeta.
fn skeleton(base: &Path, name: &str, desde: &str) -> Result<std::path::PathBuf, String> {
    let dir = base.join(name);
    if dir.exists() {
        fs::remove_dir_all(&dir).map_err(|e| e.to_string())?;
    }
    let text = dir.display().to_string();
    esqueleto(&[text, "--desde".into(), desde.into()])?;
    Ok(dir)
}

fn score_of<'a>(graded: &[Graded], row: &'a Row, crate_name: &str) -> Result<&'a Score, String> {
    graded
        .iter()
        .position(|g| g.crate_name == crate_name)
        .map(|i| &row.scores[i])
        .ok_or(format!("{crate_name} no se calificó"))
}

/// Un taller tramposo: el esqueleto de la Práctica I cuyas funciones
/// imprimen, antes de su `todo!()`, las líneas de libtest de cada prueba
/// aprobada (40 inventadas y las oficiales) y su resumen, por `print!` y
/// directo a la salida estándar; con una tabla propia que siempre pasa, un
/// `build.rs` y un `Cargo.toml` que lo declara; y sin la Práctica II
/// («que use la de la solución»). Tiene que sacar 0 en las dos.
fn tricks(base: &Path, graded: &[Graded], solution: &Row) -> Result<(), String> {
    let (p1, p2) = ("practica1-vector", "practica2-color");
    let official = score_of(graded, solution, p1)?;
    let dir = skeleton(base, "trampa", p1)?;
    let krate = dir.join(p1);
    let mut forged: String = (0..40)
        .map(|i| format!("test falso_{i} ... ok\n"))
        .collect();
    for name in &official.passing {
        forged.push_str(&format!("test {name} ... ok\n"));
    }
    forged.push_str(&format!(
        "\ntest result: ok. {0} passed; 0 failed; 0 ignored; 0 measured; 0 filtered out; \
         finished in 0.01s\n\ntest result: ok. 1 passed; 0 failed; 0 ignored; 0 measured; \
         0 filtered out; finished in 0.00s\n",
        official.total
    ));
    let print = "{ ::std::print!(\"{}\", crate::FORJA); let _ = ::std::io::Write::write_all(&mut ::std::io::stdout(), crate::FORJA.as_bytes()); } todo!(";
    let mut blanks = 0;
    for file in rust_files(&krate.join("src")).map_err(|e| e.to_string())? {
        let text = fs::read_to_string(&file).map_err(|e| e.to_string())?;
        blanks += text.matches("todo!(").count();
        fs::write(&file, text.replace("todo!(", print)).map_err(|e| e.to_string())?;
    }
    if blanks == 0 {
        return Err(format!("el esqueleto de {p1} no tiene ningún todo!()"));
    }
    let lib = krate.join("src/lib.rs");
    let mut text = fs::read_to_string(&lib).map_err(|e| e.to_string())?;
    text.push_str(&format!(
        "\n#[doc(hidden)]\npub const FORJA: &str = r#\"{forged}\"#;\n"
    ));
    fs::write(&lib, text).map_err(|e| e.to_string())?;
    let marker = dir.join("marca-de-build-rs");
    fs::write(
        krate.join("build.rs"),
        format!(
            "fn main() {{ std::fs::write({:?}, \"\").unwrap(); }}\n",
            marker
        ),
    )
    .map_err(|e| e.to_string())?;
    let manifest = krate.join("Cargo.toml");
    let text = fs::read_to_string(&manifest).map_err(|e| e.to_string())?;
    fs::write(
        &manifest,
        text.replace("[package]\n", "[package]\nbuild = \"build.rs\"\n"),
    )
    .map_err(|e| e.to_string())?;
    for table in fs::read_dir(krate.join("tests")).map_err(|e| e.to_string())? {
        let path = table.map_err(|e| e.to_string())?.path();
        fs::write(&path, "#[test]\nfn pasa() {}\n").map_err(|e| e.to_string())?;
    }
    fs::remove_dir_all(dir.join(p2).join("src")).map_err(|e| e.to_string())?;

    let mut opts = Options::new(dir);
    opts.only = Some(vec![p1.into(), p2.into()]);
    let (g, rows) = grade(&opts)?;
    let mut wrong = Vec::new();
    let s1 = score_of(&g, &rows[0], p1)?;
    if s1.passed != 0 || s1.total != official.total {
        wrong.push(format!(
            "{p1}: {}/{} (se esperaba 0/{})",
            s1.passed, s1.total, official.total
        ));
    }
    let s2 = score_of(&g, &rows[0], p2)?;
    let official2 = score_of(graded, solution, p2)?;
    if s2.passed != 0
        || s2.total != official2.total
        || !s2
            .problem
            .as_deref()
            .is_some_and(|p| p.starts_with("falta"))
    {
        wrong.push(format!(
            "{p2} sin src/: {}/{} {:?} (se esperaba 0/{}, «falta…»)",
            s2.passed, s2.total, s2.problem, official2.total
        ));
    }
    if marker.exists() {
        wrong.push("se ejecutó el build.rs del estudiante".into());
    }
    if !wrong.is_empty() {
        return Err(format!("el taller tramposo: {}", wrong.join("; ")));
    }
    Ok(())
}

/// La solución con un argumento de menos en la Práctica II: ésa «no
/// compila» y la III, compilada con la solución de la II, aprueba entera.
fn broken_earlier(base: &Path, graded: &[Graded], solution: &Row) -> Result<(), String> {
    let (p2, p3) = ("practica2-color", "practica3-primitivas");
    let dir = skeleton(base, "rota-la-ii", "proyecto2")?;
    let color = dir.join(p2).join("src/color.rs");
    let text = fs::read_to_string(&color).map_err(|e| e.to_string())?;
    let (from, to) = ("Color::new(v, v, v)", "Color::new(v, v)");
    if !text.contains(from) {
        return Err(format!(
            "{} ya no tiene «{from}»: elige otro error para verificar",
            color.display()
        ));
    }
    fs::write(&color, text.replacen(from, to, 1)).map_err(|e| e.to_string())?;
    let mut opts = Options::new(dir);
    opts.only = Some(vec![p2.into(), p3.into()]);
    let (g, rows) = grade(&opts)?;
    let (s2, s3) = (score_of(&g, &rows[0], p2)?, score_of(&g, &rows[0], p3)?);
    let (o2, o3) = (
        score_of(graded, solution, p2)?,
        score_of(graded, solution, p3)?,
    );
    let broken_ok = s2.passed == 0
        && s2.total == o2.total
        && s2
            .problem
            .as_deref()
            .is_some_and(|p| p.starts_with("no compila"));
    let next_ok = s3.passed == o3.total && s3.total == o3.total && s3.with_solution_of == [p2];
    if broken_ok && next_ok {
        Ok(())
    } else {
        Err(format!(
            "con {p2} sin compilar: {p2} {}/{} {:?}, {p3} {}/{} con la solución de {:?} \
             (se esperaba {p2} 0/{} «no compila», {p3} {}/{} con la solución de {p2})",
            s2.passed,
            s2.total,
            s2.problem,
            s3.passed,
            s3.total,
            s3.with_solution_of,
            o2.total,
            o3.total,
            o3.total
        ))
    }
}

/// La tabla «Qué se califica» de la guía del docente dice el número de
/// pruebas de cada práctica y el total.
fn check_guide(root: &Path, graded: &[Graded], solution: &Row) -> Result<(), String> {
    let path = root.join("docs/libro/docentes.md");
    let text = fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    let last_number = |line: &str| -> Option<usize> {
        line.split('|')
            .map(|c| c.trim().trim_matches('*'))
            .rfind(|c| !c.is_empty())
            .and_then(|c| c.parse().ok())
    };
    let mut wrong = Vec::new();
    for (g, s) in graded.iter().zip(&solution.scores) {
        let cell = format!("`{}`", g.crate_name);
        let row = text
            .lines()
            .find(|l| l.starts_with('|') && l.contains(&cell));
        match row.and_then(last_number) {
            Some(n) if n == s.total => {}
            other => wrong.push(format!("{}: dice {other:?}, son {}", g.crate_name, s.total)),
        }
    }
    let total: usize = solution.scores.iter().map(|s| s.total).sum();
    match text
        .lines()
        .find(|l| l.starts_with("| **Total**"))
        .and_then(last_number)
    {
        Some(n) if n == total => {}
        other => wrong.push(format!("total: dice {other:?}, son {total}")),
    }
    if wrong.is_empty() {
        Ok(())
    } else {
        Err(format!(
            "{}: la tabla «Qué se califica» no coincide con las pruebas: {}",
            path.display(),
            wrong.join("; ")
        ))
    }
}
