//! Los mensajes de una ley de `proptest` que falla, en español.
//!
//! `proptest` termina una ley que no se cumple con un pánico en inglés
//! («Test failed: …; minimal failing input: …»); [`crate::registro::prueba`]
//! lo cambia por:
//!
//! ```text
//! La ley «leyes::suma_conmutativa» no se cumple: no son iguales: izquierda (1, 2, 3), derecha (3, 2, 1).
//! La entrada más pequeña con la que falla: a = (0, 0, 1), b = …
//! (se probaron 12 casos antes de encontrarla)
//! ```

/// El mensaje en español de un pánico de `proptest`, o `None` si no lo es.
pub fn en_espanol(law: &str, text: &str) -> Option<String> {
    let rest = text.strip_prefix("Test failed: ")?;
    let (why, input) = rest
        .split_once("\nminimal failing input: ")
        .unwrap_or((rest, ""));
    let why = why.strip_suffix('.').unwrap_or(why);
    let (input, stats) = input.split_once("\n\tsuccesses: ").unwrap_or((input, ""));
    let successes = stats.split('\n').next().unwrap_or("").trim();
    let mut out = format!("La ley «{law}» no se cumple: {}.", reason(why));
    if !input.is_empty() {
        out.push_str(&format!(
            "\nLa entrada más pequeña con la que falla: {}",
            input.trim()
        ));
    }
    if !successes.is_empty() {
        out.push_str(&format!(
            "\n(se cumplió en {successes} casos antes de encontrarla)"
        ));
    }
    Some(out)
}

/// La razón de `proptest` (la de `prop_assert_eq!`, `prop_assert!` o el
/// mensaje de un pánico) en español.
fn reason(why: &str) -> String {
    if let Some(rest) = why.strip_prefix("assertion failed: `(left == right)`") {
        let rest = rest.trim_start();
        let (left, right) = rest
            .strip_prefix("left: `")
            .and_then(|r| r.split_once("`,"))
            .map(|(l, r)| {
                let r = r.trim_start().strip_prefix("right: `").unwrap_or(r);
                let (r, tail) = r.split_once('`').unwrap_or((r, ""));
                (l.to_string(), format!("{r}{}", tail.trim_end()))
            })
            .unwrap_or((rest.to_string(), String::new()));
        return format!("se esperaba que fueran iguales: izquierda {left}, derecha {right}");
    }
    if let Some(rest) = why.strip_prefix("assertion failed: `(left != right)`") {
        return format!("se esperaba que fueran distintos:{rest}");
    }
    if let Some(rest) = why.strip_prefix("assertion failed: ") {
        return format!("no se cumple la condición {rest}");
    }
    if let Some(rest) = why.strip_prefix("Test aborted: ") {
        return format!("se abortó: {rest}");
    }
    why.to_string()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_failing_law_is_told_in_spanish() {
        let text = "Test failed: assertion failed: `(left == right)` \n  left: `1.0`,\n right: `2.0` at tests/t.rs:3.\nminimal failing input: a = 1.0\n\tsuccesses: 4\n\tlocal rejects: 0\n\tglobal rejects: 0\n";
        let out = en_espanol("leyes::conmuta", text).unwrap();
        assert!(
            out.starts_with("La ley «leyes::conmuta» no se cumple: se esperaba que fueran iguales: izquierda 1.0, derecha 2.0 at tests/t.rs:3."),
            "{out}"
        );
        assert!(
            out.contains("La entrada más pequeña con la que falla: a = 1.0"),
            "{out}"
        );
        assert!(out.contains("se cumplió en 4 casos"), "{out}");
        assert!(
            !out.contains("minimal") && !out.contains("successes"),
            "{out}"
        );
        assert_eq!(en_espanol("x", "otra cosa"), None);
    }
}
