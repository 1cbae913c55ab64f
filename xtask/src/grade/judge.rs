//! El juicio, en el proceso del calificador: lo que registró el proceso del
//! estudiante contra lo que registró la solución para la misma prueba.
//!
//! De la solución se toman lo esperado y la tolerancia de cada comparación;
//! del estudiante, sólo lo obtenido. Una prueba aprueba si terminó (su línea
//! `F` llegó por el canal), hizo las mismas comparaciones que la solución y
//! cada valor obtenido está, con la tolerancia oficial, donde la solución
//! dice que debe estar.

use super::run::{TestRun, Value};

/// El veredicto de una prueba.
#[derive(Debug, Clone, PartialEq)]
pub enum Verdict {
    Pass,
    /// Falló, con por qué (en una línea).
    Fail(String),
}

/// Juzga la ejecución `student` de una prueba con la de la solución.
pub fn judge(solution: &TestRun, student: &TestRun) -> Verdict {
    // Primero, cada comparación que alcanzó a hacer: su mensaje es el mejor.
    for (s, t) in solution.values.iter().zip(&student.values) {
        if let Err(why) = compare(s, t) {
            return Verdict::Fail(why);
        }
    }
    let Some((passed, message)) = &student.end else {
        let why = student
            .why
            .clone()
            .unwrap_or_else(|| "el proceso terminó sin terminar la prueba".into());
        return Verdict::Fail(why);
    };
    if !passed {
        return Verdict::Fail(one_line(message, "falló"));
    }
    if student.values.len() != solution.values.len() {
        return Verdict::Fail(format!(
            "hizo {} comparaciones y la solución {} (¿otro camino, o un pánico atrapado?)",
            student.values.len(),
            solution.values.len()
        ));
    }
    Verdict::Pass
}

fn one_line(text: &str, empty: &str) -> String {
    let text: String = text.split_whitespace().collect::<Vec<_>>().join(" ");
    let text = if text.is_empty() {
        empty.to_string()
    } else {
        text
    };
    if text.chars().count() > 400 {
        let cut: String = text.chars().take(400).collect();
        format!("{cut}…")
    } else {
        text
    }
}

/// Una comparación: `s`, la de la solución; `t`, la del estudiante.
fn compare(s: &Value, t: &Value) -> Result<(), String> {
    let fail = |expected: &str| {
        Err(format!(
            "{}: se esperaba {expected}, se obtuvo {}",
            s.label,
            one_line(&t.obtained, "(nada)")
        ))
    };
    if s.kind != t.kind {
        return Err(format!(
            "{}: la prueba siguió otro camino que con la solución",
            s.label
        ));
    }
    let tol = |i: usize| s.tolerance.get(i).copied().unwrap_or(0.0);
    match s.kind.as_str() {
        "eq" => {
            if !numbers_match(&t.obtained, &s.expected, &|a, b| a == b) {
                return fail(&s.expected);
            }
        }
        "ne" => {
            if numbers_match(&t.obtained, &s.expected, &|a, b| a == b) {
                return fail(&format!("algo distinto de {}", s.expected));
            }
        }
        "near" => {
            let eps = tol(0);
            if !numbers_match(&t.obtained, &s.expected, &|a, b| {
                a == b || (a - b).abs() <= eps
            }) {
                return fail(&format!("{} (± {eps:e})", s.expected));
            }
        }
        "close" => {
            let (eps, rel) = (tol(0), tol(1));
            if !numbers_match(&t.obtained, &s.expected, &|a, b| {
                let d = (a - b).abs();
                a == b || d <= eps || d <= a.abs().max(b.abs()) * rel
            }) {
                return fail(&format!("{} (error relativo ≤ {rel:e})", s.expected));
            }
        }
        // Condiciones que la prueba oficial evalúa: cuenta su veredicto.
        _ => {
            if !t.ok {
                return Err(format!(
                    "{}: se esperaba {}, se obtuvo {}",
                    s.label,
                    one_line(&t.expected, "que se cumpliera"),
                    one_line(&t.obtained, "otra cosa")
                ));
            }
        }
    }
    Ok(())
}

/// Un texto en partes: lo que no es número, y los números.
fn tokens(text: &str) -> (String, Vec<f64>) {
    let text = text.replace('−', "-").replace('∞', "inf");
    let chars: Vec<char> = text.chars().collect();
    let mut shape = String::new();
    let mut numbers = Vec::new();
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        let prev_word = i > 0 && (chars[i - 1].is_alphanumeric() || chars[i - 1] == '_');
        let starts = !prev_word
            && (c.is_ascii_digit()
                || (c == '-'
                    && chars
                        .get(i + 1)
                        .is_some_and(|d| d.is_ascii_digit() || *d == 'i')));
        if !starts {
            shape.push(c);
            i += 1;
            continue;
        }
        let mut j = i + 1;
        if text[char_offset(&chars, i)..].starts_with("-inf") {
            j = i + 4;
        } else {
            while j < chars.len() {
                let d = chars[j];
                let exp_sign = (d == '-' || d == '+') && matches!(chars[j - 1], 'e' | 'E');
                if d.is_ascii_digit() || d == '.' || d == 'e' || d == 'E' || exp_sign {
                    j += 1;
                } else {
                    break;
                }
            }
        }
        let word: String = chars[i..j].iter().collect();
        match word.parse::<f64>() {
            Ok(v) => {
                numbers.push(v);
                shape.push('#');
            }
            Err(_) => shape.push_str(&word),
        }
        i = j;
    }
    (shape, numbers)
}

fn char_offset(chars: &[char], i: usize) -> usize {
    chars[..i].iter().map(|c| c.len_utf8()).sum()
}

/// Si `obtained` y `expected` tienen la misma forma y cada par de números
/// cumple `ok`.
fn numbers_match(obtained: &str, expected: &str, ok: &dyn Fn(f64, f64) -> bool) -> bool {
    let (so, no) = tokens(obtained);
    let (se, ne) = tokens(expected);
    so == se && no.len() == ne.len() && no.iter().zip(&ne).all(|(a, b)| ok(*a, *b))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn value(kind: &str, tolerance: &[f64], expected: &str, obtained: &str) -> Value {
        Value {
            label: "Tabla 2.1.1, fila 3 (v1 × v2)".into(),
            kind: kind.into(),
            tolerance: tolerance.to_vec(),
            ok: true,
            expected: expected.into(),
            obtained: obtained.into(),
        }
    }

    fn run(values: Vec<Value>, end: bool) -> TestRun {
        TestRun {
            values,
            end: end.then(|| (true, String::new())),
            ..TestRun::default()
        }
    }

    #[test]
    fn values_are_judged_with_the_solutions_expectation_and_tolerance() {
        let sol = run(vec![value("eq", &[], "(−1, 2, −1)", "(−1, 2, −1)")], true);
        // El estudiante dice que esperaba lo que obtuvo: no importa.
        let bad = run(vec![value("eq", &[], "(1, −2, −1)", "(1, −2, −1)")], true);
        assert_eq!(
            judge(&sol, &bad),
            Verdict::Fail(
                "Tabla 2.1.1, fila 3 (v1 × v2): se esperaba (−1, 2, −1), se obtuvo (1, −2, −1)"
                    .into()
            )
        );
        let good = run(vec![value("eq", &[], "x", "(−1, 2, −1)")], true);
        assert_eq!(judge(&sol, &good), Verdict::Pass);
        let sol = run(
            vec![value("close", &[1e-15, 1e-12], "3.7416573867739413", "")],
            true,
        );
        let near = run(vec![value("close", &[], "", "3.741657386773942")], true);
        assert_eq!(judge(&sol, &near), Verdict::Pass);
        let far = run(vec![value("close", &[], "", "3.7416")], true);
        assert!(matches!(judge(&sol, &far), Verdict::Fail(_)));
        let sol = run(vec![value("near", &[1e-9], "1e−20", "")], true);
        assert_eq!(
            judge(&sol, &run(vec![value("near", &[], "", "0")], true)),
            Verdict::Pass
        );
    }

    #[test]
    fn a_test_that_did_not_finish_or_compared_less_fails() {
        let sol = run(vec![value("eq", &[], "6", "6")], true);
        let unfinished = run(vec![value("eq", &[], "6", "6")], false);
        assert!(matches!(judge(&sol, &unfinished), Verdict::Fail(_)));
        let fewer = run(vec![], true);
        assert!(matches!(judge(&sol, &fewer), Verdict::Fail(_)));
    }

    #[test]
    fn shapes_must_match() {
        assert!(numbers_match("Some(1)", "Some(1.0)", &|a, b| a == b));
        assert!(!numbers_match("None", "Some(1)", &|a, b| a == b));
        assert!(numbers_match("(−∞, 2e−3)", "(-inf, 0.002)", &|a, b| a == b));
        assert!(numbers_match(
            "Vector3 { x: -1.0 }",
            "Vector3 { x: -1 }",
            &|a, b| a == b
        ));
    }
}
