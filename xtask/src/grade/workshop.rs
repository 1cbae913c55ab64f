//! El taller de calificación: este repositorio con el `src/` del estudiante.

use std::fs;
use std::io;
use std::path::Path;

use crate::{practicas, rust_files};

/// Si el `src/` oficial de un crate tiene regiones marcadas (`// ANCHOR:`),
/// el código que el estudiante escribe. Los que no tienen (los proyectos) el
/// taller los trae resueltos: se califican con el código de este
/// repositorio, así sus figuras miden las prácticas del estudiante.
pub fn has_anchors(root: &Path, crate_name: &str) -> bool {
    rust_files(&root.join(crate_name).join("src"))
        .unwrap_or_default()
        .iter()
        .any(|f| fs::read_to_string(f).is_ok_and(|t| t.contains("// ANCHOR: ")))
}

/// Arma en `workshop` el taller de calificación: todo de este repositorio
/// salvo el `src/` de cada práctica con código por escribir, que viene del
/// estudiante (o de este repositorio si `given` dice que la práctica se da
/// resuelta, o si no tiene regiones marcadas: [`has_anchors`]). La carpeta se
/// reutiliza entre estudiantes y sólo se reescriben los archivos que cambian,
/// así cargo sólo recompila los crates en los que dos estudiantes difieren; lo
/// que sobra (lo que dejó una prueba del estudiante anterior) se borra.
///
/// Devuelve las prácticas cuyo `src/lib.rs` falta en la entrega (se usan
/// las de este repositorio para compilar las siguientes).
pub fn prepare(
    root: &Path,
    student: &Path,
    workshop: &Path,
    given: &dyn Fn(&str) -> bool,
) -> Result<Vec<&'static str>, String> {
    let err = |e: io::Error| format!("no se pudo preparar la calificación: {e}");
    let official_src = |p: &Path| {
        practicas()
            .iter()
            .any(|(c, _)| p == root.join(c).join("src"))
    };
    // El libro no se califica (y es grande): no se copia.
    sync_tree(root, workshop, &|p| {
        official_src(p) || p == root.join("docs")
    })
    .map_err(err)?;
    let mut missing = Vec::new();
    for (crate_name, _) in practicas() {
        let theirs = student.join(crate_name).join("src");
        let from = if given(crate_name) || !has_anchors(root, crate_name) {
            root.join(crate_name).join("src")
        } else if theirs.join("lib.rs").is_file() {
            theirs
        } else {
            missing.push(*crate_name);
            root.join(crate_name).join("src")
        };
        sync_tree(&from, &workshop.join(crate_name).join("src"), &|_| false).map_err(err)?;
    }
    // Fuera del espacio de trabajo de calificación, el libro.
    let manifest = workshop.join("Cargo.toml");
    let text = fs::read_to_string(&manifest).map_err(err)?;
    write_if_changed(&manifest, text.replace("    \"docs\",\n", "").as_bytes()).map_err(err)?;
    Ok(missing)
}

/// Pone en el taller el `src/` de la solución de `crate_name` (cuando el del
/// estudiante no compila, para calificar las prácticas siguientes).
pub fn use_solution(root: &Path, workshop: &Path, crate_name: &str) -> Result<(), String> {
    sync_tree(
        &root.join(crate_name).join("src"),
        &workshop.join(crate_name).join("src"),
        &|_| false,
    )
    .map_err(|e| format!("no se pudo preparar la calificación: {e}"))
}

/// Copia `from` en `to` escribiendo sólo los archivos distintos (sin tocar la
/// fecha de los iguales) y borra de `to` lo que no está en `from`. Lo que
/// `skip` nombra no se copia (pero tampoco se borra); `target/` y `.git/` ni
/// se copian ni se borran.
fn sync_tree(from: &Path, to: &Path, skip: &dyn Fn(&Path) -> bool) -> io::Result<()> {
    if to.is_file() || to.is_symlink() {
        fs::remove_file(to)?;
    }
    fs::create_dir_all(to)?;
    let mut names = vec!["target".into(), ".git".into()];
    for entry in fs::read_dir(from)? {
        let entry = entry?;
        let name = entry.file_name();
        let path = entry.path();
        if names.contains(&name) {
            continue;
        }
        names.push(name.clone());
        if skip(&path) {
            continue;
        }
        let dest = to.join(&name);
        let kind = entry.file_type()?;
        if kind.is_dir() {
            sync_tree(&path, &dest, skip)?;
        } else if kind.is_file() {
            write_if_changed(&dest, &fs::read(&path)?)?;
        }
    }
    for entry in fs::read_dir(to)? {
        let entry = entry?;
        if !names.contains(&entry.file_name()) {
            if entry.file_type()?.is_dir() {
                fs::remove_dir_all(entry.path())?;
            } else {
                fs::remove_file(entry.path())?;
            }
        }
    }
    Ok(())
}

fn write_if_changed(path: &Path, bytes: &[u8]) -> io::Result<()> {
    if path.is_symlink() || path.is_dir() {
        if path.is_dir() {
            fs::remove_dir_all(path)?;
        } else {
            fs::remove_file(path)?;
        }
    } else if fs::read(path).is_ok_and(|old| old == bytes) {
        return Ok(());
    }
    fs::write(path, bytes)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::root;

    fn scratch(name: &str) -> std::path::PathBuf {
        let dir = root().join("target/xtask-pruebas").join(name);
        let _ = fs::remove_dir_all(&dir);
        fs::create_dir_all(&dir).unwrap();
        dir
    }

    /// Un `build.rs` o un `Cargo.toml` del estudiante no llegan al taller: no
    /// se ejecuta nada suyo al compilar.
    #[test]
    fn student_build_scripts_and_manifests_are_not_used() {
        let root = root();
        let dir = scratch("build-rs");
        let student = dir.join("alumno");
        let workshop = dir.join("taller");
        let krate = student.join("practica1-vector");
        fs::create_dir_all(krate.join("src")).unwrap();
        fs::copy(
            root.join("practica1-vector/src/lib.rs"),
            krate.join("src/lib.rs"),
        )
        .unwrap();
        fs::write(krate.join("src/extra.rs"), "// del estudiante\n").unwrap();
        let script = "fn main() { std::fs::write(\"/tmp/marca\", \"\").unwrap(); }\n";
        fs::write(krate.join("build.rs"), script).unwrap();
        fs::write(krate.join("src/build.rs"), script).unwrap();
        let manifest = fs::read_to_string(root.join("practica1-vector/Cargo.toml")).unwrap();
        fs::write(
            krate.join("Cargo.toml"),
            manifest.replace("[package]\n", "[package]\nbuild = \"build.rs\"\n"),
        )
        .unwrap();
        fs::create_dir_all(krate.join("tests")).unwrap();
        fs::write(krate.join("tests/tabla_2_1_1.rs"), "#[test] fn x() {}\n").unwrap();

        // Una prueba del estudiante anterior dejó un build.rs en el taller.
        fs::create_dir_all(workshop.join("practica2-color")).unwrap();
        fs::write(workshop.join("practica2-color/build.rs"), script).unwrap();

        let missing = prepare(&root, &student, &workshop, &|_| false).unwrap();
        let ours = workshop.join("practica1-vector");
        assert!(!ours.join("build.rs").exists());
        assert!(!workshop.join("practica2-color/build.rs").exists());
        assert_eq!(
            fs::read_to_string(ours.join("Cargo.toml")).unwrap(),
            manifest
        );
        assert_eq!(
            fs::read(ours.join("tests/tabla_2_1_1.rs")).unwrap(),
            fs::read(root.join("practica1-vector/tests/tabla_2_1_1.rs")).unwrap()
        );
        assert!(ours.join("src/extra.rs").exists());
        // src/build.rs llega, pero sólo como un archivo más: ningún manifiesto
        // oficial declara `build`, y cargo sólo busca build.rs junto al manifiesto.
        for (c, _) in practicas() {
            let m = fs::read_to_string(root.join(c).join("Cargo.toml")).unwrap();
            assert!(
                !m.lines().any(|l| l.trim_start().starts_with("build")),
                "{c}"
            );
            assert!(!root.join(c).join("build.rs").exists(), "{c}");
        }
        // Las demás prácticas con código por escribir faltan en esta entrega
        // (los proyectos siempre salen de este repositorio).
        let written: Vec<&str> = practicas()
            .iter()
            .map(|(c, _)| *c)
            .filter(|c| has_anchors(&root, c))
            .collect();
        assert!(written.contains(&"practica1-vector") && !written.contains(&"proyecto1"));
        assert_eq!(missing.len(), written.len() - 1);
        assert!(!missing.contains(&"practica1-vector"));
    }

    /// Las pruebas y su apoyo (`apoyo/`: los mensajes de las tablas, las
    /// imágenes de referencia, el registro) siempre son los de este
    /// repositorio, aunque la entrega traiga otros.
    #[test]
    fn the_test_support_is_always_the_official_one() {
        let root = root();
        let dir = scratch("apoyo");
        let student = dir.join("alumno");
        crate::copy_tree(&root.join("apoyo"), &student.join("apoyo"), &|_| false).unwrap();
        fs::write(student.join("apoyo/src/check.rs"), "// siempre iguales\n").unwrap();
        prepare(&root, &student, &dir.join("taller"), &|_| false).unwrap();
        assert_eq!(
            fs::read(dir.join("taller/apoyo/src/check.rs")).unwrap(),
            fs::read(root.join("apoyo/src/check.rs")).unwrap()
        );
    }
}
