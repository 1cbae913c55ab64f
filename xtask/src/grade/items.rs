//! Qué se califica: las tablas de cada práctica y las figuras de los
//! proyectos.

use std::fs;
use std::path::Path;

use crate::{practicas, rust_files};

/// Las pruebas de imagen de los proyectos (que no tienen tabla), del
/// manifiesto (`figuras:`): crate, prueba de integración y las pruebas que
/// renderizan una figura de la tesis con el código del estudiante y la
/// comparan con su imagen de referencia.
fn figures() -> &'static [(&'static str, &'static str, Vec<&'static str>)] {
    &crate::course().figures
}

/// Una prueba de integración que se califica.
#[derive(Debug, Clone)]
pub struct Suite {
    /// El nombre de la prueba de integración: `tests/{target}.rs`.
    pub target: String,
    /// Sólo estas pruebas (las figuras de un proyecto); `None`: todas.
    pub only: Option<Vec<String>>,
}

/// Lo que se califica de una práctica.
#[derive(Debug, Clone)]
pub struct Graded {
    pub crate_name: &'static str,
    pub label: &'static str,
    pub suites: Vec<Suite>,
    /// Las fuentes oficiales de sus pruebas (`tests/**/*.rs`), para reconocer
    /// los nombres de las pruebas oficiales.
    pub sources: String,
}

/// Las prácticas de [`practicas()`] que tienen algo que calificar, en orden.
pub fn graded(root: &Path) -> Result<Vec<Graded>, String> {
    let mut out = Vec::new();
    for (crate_name, label) in practicas() {
        let dir = root.join(crate_name);
        let mut suites: Vec<Suite> = tables(&dir)
            .into_iter()
            .map(|target| Suite { target, only: None })
            .collect();
        for (c, target, names) in figures() {
            if c == crate_name {
                if !dir.join("tests").join(format!("{target}.rs")).exists() {
                    return Err(format!(
                        "{c}/tests/{target}.rs no existe (lo nombra xtask/curso.md)"
                    ));
                }
                suites.push(Suite {
                    target: target.to_string(),
                    only: Some(names.iter().map(|n| n.to_string()).collect()),
                });
            }
        }
        if suites.is_empty() {
            continue;
        }
        let mut sources = String::new();
        for file in rust_files(&dir.join("tests")).map_err(|e| e.to_string())? {
            sources.push_str(&fs::read_to_string(&file).map_err(|e| e.to_string())?);
            sources.push('\n');
        }
        out.push(Graded {
            crate_name,
            label,
            suites,
            sources,
        });
    }
    Ok(out)
}

/// Las tablas oficiales de un crate: `tests/tabla_*.rs`.
fn tables(crate_dir: &Path) -> Vec<String> {
    crate::table_names(crate_dir)
}

/// De la lista de pruebas de un ejecutable, las que se califican: las que
/// declaran las fuentes oficiales (`fn nombre`, dentro de `mod m` si el
/// nombre es `m::nombre`), cada una una vez; y, para las figuras, sólo las
/// elegidas, estén o no en la lista (una que falte cuenta como fallida). El
/// segundo valor: las que se ignoraron por no estar en las fuentes.
pub fn official_names(
    listing: &[String],
    suite: &Suite,
    sources: &str,
) -> (Vec<String>, Vec<String>) {
    if let Some(only) = &suite.only {
        return (only.clone(), Vec::new());
    }
    let mut names: Vec<String> = Vec::new();
    let mut unknown = Vec::new();
    for name in listing {
        if names.contains(name) {
            continue;
        }
        let mut parts: Vec<&str> = name.split("::").collect();
        let last = parts.pop().unwrap_or_default();
        if declares(sources, "fn", last) && parts.iter().all(|m| declares(sources, "mod", m)) {
            names.push(name.clone());
        } else {
            unknown.push(name.clone());
        }
    }
    (names, unknown)
}

/// Si `text` tiene `keyword ident` como palabras (p. ej. `fn dot_v1_v2`).
fn declares(text: &str, keyword: &str, ident: &str) -> bool {
    let is_ident = |c: char| c.is_alphanumeric() || c == '_';
    if ident.is_empty() || !ident.chars().all(is_ident) {
        return false;
    }
    text.match_indices(ident).any(|(i, _)| {
        let after = text[i + ident.len()..].chars().next();
        let before = text[..i].trim_end_matches([' ', '\t']);
        let spaced = before.len() < i;
        after.is_none_or(|c| !is_ident(c))
            && spaced
            && before.ends_with(keyword)
            && before[..before.len() - keyword.len()]
                .chars()
                .next_back()
                .is_none_or(|c| !is_ident(c))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_names_declared_in_the_official_sources_count() {
        let sources = "#[test]\nfn dot_v1_v2() {}\nmod leyes {\n    proptest! {\n        #[test]\n        fn conmuta(a in 0..3) {}\n    }\n}\n";
        let listing: Vec<String> = [
            "dot_v1_v2",
            "leyes::conmuta",
            "falso_1",
            "dot_v1",
            "x::dot_v1_v2",
        ]
        .iter()
        .map(|s| s.to_string())
        .collect();
        let suite = Suite {
            target: "t".into(),
            only: None,
        };
        let (names, unknown) = official_names(&listing, &suite, sources);
        assert_eq!(names, ["dot_v1_v2", "leyes::conmuta"]);
        assert_eq!(unknown, ["falso_1", "dot_v1", "x::dot_v1_v2"]);
        assert!(!declares("fn_x dot()", "fn", "dot"));
        assert!(!declares("nofn dot()", "fn", "dot"));
    }

    #[test]
    fn figure_suites_always_count_every_chosen_test() {
        let suite = Suite {
            target: "golden".into(),
            only: Some(vec!["figura".into()]),
        };
        let (names, _) = official_names(&[], &suite, "");
        assert_eq!(names, ["figura"]);
    }

    #[test]
    fn the_chosen_figures_exist_in_the_official_sources() {
        let root = crate::root();
        let graded = graded(&root).unwrap();
        for (c, target, names) in figures() {
            let text = fs::read_to_string(root.join(c).join("tests").join(format!("{target}.rs")))
                .unwrap();
            for n in names {
                assert!(declares(&text, "fn", n), "{c}/tests/{target}.rs: {n}");
            }
            assert!(graded.iter().any(|g| g.crate_name == *c));
        }
    }
}
