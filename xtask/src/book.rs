//! Los capítulos de las prácticas del libro, escritos a partir del
//! `README.md` de cada *crate*.
//!
//! Un README es la página de `cargo doc` de su *crate*, y sus enlaces son de
//! rustdoc: `` [`Vector3::dot`] `` o `` [`Add`](std::ops::Add) `` apuntan a
//! la documentación de un tipo o una función. mdBook no los entiende y los
//! mostraría tal cual, con los corchetes. `cargo xtask libro` escribe en
//! `docs/libro/generado/` una copia de cada README con esos enlaces
//! convertidos en código (`` `Vector3::dot` ``); los enlaces de verdad (a una
//! página web o a otro capítulo) y los bloques de código quedan igual.

use std::fs;
use std::path::Path;

/// Los *crates* cuyo README es un capítulo del libro: (crate, página en
/// `docs/libro/practicas/`).
pub const CHAPTERS: &[&str] = &[
    "practica1-vector",
    "practica2-color",
    "practica3-primitivas",
    "practica4-escena",
    "practica5-trazado",
    "proyecto1",
    "practica6-luces",
    "practica7-phong",
    "practica8-reflexion",
    "practica9-oversampling",
    "proyecto2",
    "tema1-mallas",
    "tema2-texturas",
    "tema3-paralelo",
    "tema4-estructuras",
    "raytracer",
    "fiabilidad",
];

/// La carpeta de los capítulos generados, dentro de `docs/libro/`.
pub const GENERATED: &str = "generado";

/// El README `text` como capítulo de mdBook: los enlaces de rustdoc, en
/// código.
pub fn chapter(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut fence: Option<String> = None;
    for line in text.split_inclusive('\n') {
        let trimmed = line.trim_start();
        if let Some(open) = &fence {
            if trimmed.starts_with(open.as_str()) {
                fence = None;
            }
            out.push_str(line);
            continue;
        }
        if trimmed.starts_with("```") || trimmed.starts_with("~~~") {
            let marker: String = trimmed
                .chars()
                .take_while(|c| *c == '`' || *c == '~')
                .collect();
            fence = Some(marker);
            out.push_str(line);
            continue;
        }
        out.push_str(&merge_code_spans(&convert_line(line)));
    }
    out
}

/// `true` si `target` es un enlace de rustdoc (una ruta de Rust) y no una
/// dirección, un archivo o un ancla.
fn is_rust_path(target: &str) -> bool {
    !target.is_empty()
        && !target.contains("://")
        && !target.contains('/')
        && !target.contains(".md")
        && !target.starts_with('#')
        && !target.contains(' ')
}

/// Una línea de texto (fuera de los bloques de código) con sus enlaces de
/// rustdoc convertidos.
fn convert_line(line: &str) -> String {
    let chars: Vec<char> = line.chars().collect();
    let mut out = String::new();
    let mut i = 0;
    while i < chars.len() {
        match chars[i] {
            // Un código en línea se copia entero: dentro no hay enlaces.
            '`' => {
                let run = chars[i..].iter().take_while(|c| **c == '`').count();
                let mut j = i + run;
                let mut end = None;
                while j < chars.len() {
                    if chars[j] == '`' {
                        let other = chars[j..].iter().take_while(|c| **c == '`').count();
                        if other == run {
                            end = Some(j + other);
                            break;
                        }
                        j += other;
                    } else {
                        j += 1;
                    }
                }
                let end = end.unwrap_or(i + run);
                out.extend(&chars[i..end]);
                i = end;
            }
            '[' => {
                let Some(close) = matching(&chars, i, '[', ']') else {
                    out.push('[');
                    i += 1;
                    continue;
                };
                let label: String = chars[i + 1..close].iter().collect();
                let is_code = label.len() >= 2 && label.starts_with('`') && label.ends_with('`');
                if chars.get(close + 1) == Some(&'(') {
                    if let Some(end) = matching(&chars, close + 1, '(', ')') {
                        let target: String = chars[close + 2..end].iter().collect();
                        if is_rust_path(&target) {
                            out.push_str(&label);
                        } else {
                            out.extend(&chars[i..=end]);
                        }
                        i = end + 1;
                        continue;
                    }
                }
                // Un enlace corto de rustdoc, [`Tipo`]; no una definición de
                // referencia ([x]: …) ni un texto entre corchetes ([0, 1]).
                // Una definición es `[x]: destino` sola en su línea (un
                // `[x]: texto…` a media frase es un enlace y texto).
                let rest: String = chars[close + 1..].iter().collect();
                let definition = chars[..i].iter().all(|c| *c == ' ')
                    && rest
                        .strip_prefix(':')
                        .is_some_and(|r| r.split_whitespace().count() == 1);
                if is_code && !definition {
                    out.push_str(&label);
                } else {
                    out.extend(&chars[i..=close]);
                }
                i = close + 1;
            }
            c => {
                out.push(c);
                i += 1;
            }
        }
    }
    out
}

/// El cierre del `open` que empieza en `at`.
fn matching(chars: &[char], at: usize, open: char, close: char) -> Option<usize> {
    let mut depth = 0;
    for (k, c) in chars.iter().enumerate().skip(at) {
        if *c == open {
            depth += 1;
        } else if *c == close {
            depth -= 1;
            if depth == 0 {
                return Some(k);
            }
        }
    }
    None
}

/// Junta dos códigos en línea seguidos (`` `Vec<``Object``>` `` →
/// `` `Vec<Object>` ``): lo que dejan los enlaces dentro de un tipo, como
/// ``Vec<`[`Object`]`>``.
fn merge_code_spans(line: &str) -> String {
    // Sólo «``» entre dos caracteres que no son acentos graves: el final de
    // un código seguido del principio de otro.
    let chars: Vec<char> = line.chars().collect();
    let mut out = String::with_capacity(line.len());
    let mut i = 0;
    while i < chars.len() {
        if chars[i] == '`'
            && chars.get(i + 1) == Some(&'`')
            && i > 0
            && chars[i - 1] != '`'
            && chars
                .get(i + 2)
                .is_some_and(|c| *c != '`' && !c.is_whitespace())
            && !chars[i - 1].is_whitespace()
        {
            i += 2;
            continue;
        }
        out.push(chars[i]);
        i += 1;
    }
    out
}

/// Escribe los capítulos de `CHAPTERS` en `docs/libro/generado/`; devuelve
/// cuántos escribió.
pub fn write_chapters(root: &Path) -> Result<usize, String> {
    let dir = root.join("docs/libro").join(GENERATED);
    fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    for crate_name in CHAPTERS {
        let readme = root.join(crate_name).join("README.md");
        let text = fs::read_to_string(&readme).map_err(|e| format!("{}: {e}", readme.display()))?;
        let dest = dir.join(format!("{crate_name}.md"));
        let page = format!(
            "<!-- Generado por `cargo xtask libro` a partir de {crate_name}/README.md: edita el README, no este archivo. -->\n\n{}",
            chapter(&text)
        );
        if fs::read_to_string(&dest).ok().as_deref() != Some(page.as_str()) {
            fs::write(&dest, page).map_err(|e| format!("{}: {e}", dest.display()))?;
        }
    }
    Ok(CHAPTERS.len())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rustdoc_links_become_code_and_real_links_stay() {
        let text = "Programar [`Vector3`] y [`Vector3::dot`]; `a + b` ([`Add`](std::ops::Add)).\n\
                    Un `Vec<`[`Object`]`>` y [la tesis](https://example.org) y [otro](erratas.md#i-1).\n\
                    En [0, 1] y `[`Tipo`]` en código; [`Image::new`]: nueva.\n\
                    ```rust\n/// [`Dentro`]\nlet v = [1, 2];\n```\n";
        assert_eq!(
            chapter(text),
            "Programar `Vector3` y `Vector3::dot`; `a + b` (`Add`).\n\
             Un `Vec<Object>` y [la tesis](https://example.org) y [otro](erratas.md#i-1).\n\
             En [0, 1] y `[`Tipo`]` en código; `Image::new`: nueva.\n\
             ```rust\n/// [`Dentro`]\nlet v = [1, 2];\n```\n"
        );
    }

    #[test]
    fn no_chapter_keeps_a_rustdoc_link() {
        let root = crate::root();
        for crate_name in CHAPTERS {
            let text = fs::read_to_string(root.join(crate_name).join("README.md")).unwrap();
            let page = chapter(&text);
            let mut fence = false;
            for line in page.lines() {
                if line.trim_start().starts_with("```") {
                    fence = !fence;
                    continue;
                }
                assert!(
                    fence || !line.contains("[`") || line.contains("`[`"),
                    "{crate_name}: queda un enlace de rustdoc: {line}"
                );
            }
        }
    }
}
