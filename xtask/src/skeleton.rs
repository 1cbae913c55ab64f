//! `esqueleto`: el taller del estudiante, con cada región marcada en `src/`
//! reemplazada por `todo!()`.

/// Reemplaza el cuerpo de cada función dentro de las regiones
/// `// ANCHOR: nombre` … `// ANCHOR_END: nombre` por un `todo!` que nombra la
/// práctica, la función y la región. Devuelve el texto nuevo y cuántas
/// funciones vació.
pub fn blank_regions(source: &str, practica: &str) -> (String, usize) {
    let mut out = String::with_capacity(source.len());
    let mut count = 0;
    let mut at = 0;
    while let Some(found) = source[at..].find("// ANCHOR: ") {
        let start = at + found;
        let name_end = source[start..]
            .find('\n')
            .map_or(source.len(), |i| start + i);
        let name = source[start + "// ANCHOR: ".len()..name_end]
            .trim()
            .to_string();
        let end_marker = format!("// ANCHOR_END: {name}");
        let Some(end) = source[name_end..].find(&end_marker).map(|i| name_end + i) else {
            break;
        };
        out.push_str(&source[at..name_end]);
        let (region, n) = blank_functions(source, name_end..end, practica, &name);
        out.push_str(&region);
        count += n;
        at = end;
    }
    out.push_str(&source[at..]);
    (out, count)
}

/// Vacía el cuerpo de cada `fn` de `source[range]` (la región `step`).
fn blank_functions(
    source: &str,
    range: std::ops::Range<usize>,
    practica: &str,
    step: &str,
) -> (String, usize) {
    let code = &source[range.clone()];
    let bytes = code.as_bytes();
    let mut out = String::new();
    let mut copied = 0;
    let mut count = 0;
    let mut i = 0;
    while i < bytes.len() {
        if let Some(next) = skip_non_code(code, i) {
            i = next;
            continue;
        }
        if starts_keyword(code, i, "fn") {
            let Some(open) = body_start(code, i + 2) else {
                break;
            };
            let Some(close) = matching_brace(code, open) else {
                break;
            };
            let signature = &code[i..open];
            let indent = line_indent(code, i);
            let function = function_name(source, range.start + i);
            let message = format!(
                "{practica}: escribe {function} (región «{step}»; sigue el pseudocódigo de la página de la práctica)"
            )
            .replace('\\', "\\\\")
            .replace('"', "\\\"");
            let filler = if signature.contains("-> impl Iterator") {
                format!(
                    "\n{indent}    #[allow(unreachable_code)]\n{indent}    {{\n{indent}        todo!(\"{message}\");\n{indent}        std::iter::empty()\n{indent}    }}\n{indent}"
                )
            } else {
                format!("\n{indent}    todo!(\"{message}\")\n{indent}")
            };
            out.push_str(&code[copied..=open]);
            out.push_str(&filler);
            copied = close;
            i = close + 1;
            count += 1;
            continue;
        }
        i += code[i..].chars().next().map_or(1, char::len_utf8);
    }
    out.push_str(&code[copied..]);
    (out, count)
}

/// El nombre de la función cuya firma empieza en `source[at..]` (en `fn`),
/// como lo lee quien la busca: `` `Vector3::dot` `` para un método,
/// `` `add` de `impl Add for Vector3` `` para el de un rasgo y
/// `` `calculate_shadow` `` para una función libre.
fn function_name(source: &str, at: usize) -> String {
    let rest = source[at + 2..].trim_start();
    let name: String = rest
        .chars()
        .take_while(|c| c.is_alphanumeric() || *c == '_')
        .collect();
    match enclosing_impl(source, at) {
        None => format!("`{name}`"),
        Some(header) => match header.split_once(" for ") {
            Some((tr, ty)) => format!("`{name}` de `impl {} for {}`", tr.trim(), ty.trim()),
            None => format!("`{}::{name}`", header.trim()),
        },
    }
}

/// El encabezado del bloque `impl` que contiene `at`, sin `impl`, sin sus
/// parámetros genéricos ni su `where` (`Add for Vector3`,
/// `Mul<f64> for Vector3`, `Raytracer for Whitted<'a, W>`), o `None` si `at`
/// no está dentro de uno.
fn enclosing_impl(source: &str, at: usize) -> Option<String> {
    // Una pila con el texto que precede a cada llave abierta.
    let b = source.as_bytes();
    let mut stack: Vec<String> = Vec::new();
    let mut header = String::new();
    let mut i = 0;
    while i < at {
        if let Some(next) = skip_non_code(source, i) {
            // Los comentarios no forman parte del encabezado; las cadenas sí
            // (no cambian la cuenta de llaves).
            if !source[i..].starts_with("//") && !source[i..].starts_with("/*") {
                header.push_str(&source[i..next]);
            }
            i = next;
            continue;
        }
        match b[i] {
            b'{' => stack.push(std::mem::take(&mut header)),
            b'}' => {
                stack.pop();
                header.clear();
            }
            b';' => header.clear(),
            _ => {
                let len = source[i..].chars().next().map_or(1, char::len_utf8);
                header.push_str(&source[i..i + len]);
                i += len;
                continue;
            }
        }
        i += 1;
    }
    let header = stack.iter().rev().find_map(|h| {
        let h = h.split_whitespace().collect::<Vec<_>>().join(" ");
        let h = h.trim_start_matches("pub ").trim_start_matches("unsafe ");
        // El método por omisión de un rasgo se nombra como uno propio:
        // `Raytracer::render_pixel`.
        if let Some(name) = h.strip_prefix("trait ") {
            let name: String = name
                .chars()
                .take_while(|c| c.is_alphanumeric() || *c == '_')
                .collect();
            return Some(name);
        }
        h.strip_prefix("impl")
            .filter(|r| r.starts_with([' ', '<']))
            .map(str::to_string)
    })?;
    let header = skip_generics(&header);
    let header = header.split(" where ").next().unwrap_or_default();
    Some(header.trim().to_string())
}

/// El texto sin los parámetros genéricos con que empieza (`<'a, W: World>`).
fn skip_generics(text: &str) -> &str {
    let text = text.trim_start();
    if !text.starts_with('<') {
        return text;
    }
    let mut depth = 0;
    for (i, c) in text.char_indices() {
        match c {
            '<' => depth += 1,
            '>' => {
                depth -= 1;
                if depth == 0 {
                    return &text[i + 1..];
                }
            }
            _ => {}
        }
    }
    text
}

/// La sangría de la línea que contiene `at`.
fn line_indent(code: &str, at: usize) -> String {
    let line_start = code[..at].rfind('\n').map_or(0, |i| i + 1);
    code[line_start..]
        .chars()
        .take_while(|c| *c == ' ')
        .collect()
}

fn is_ident(b: u8) -> bool {
    b.is_ascii_alphanumeric() || b == b'_'
}

fn starts_keyword(code: &str, i: usize, word: &str) -> bool {
    let b = code.as_bytes();
    code[i..].starts_with(word)
        && (i == 0 || !is_ident(b[i - 1]))
        && b.get(i + word.len()).is_none_or(|c| !is_ident(*c))
}

/// Si en `i` empieza un comentario, una cadena o un carácter, la posición
/// donde termina.
fn skip_non_code(code: &str, i: usize) -> Option<usize> {
    let b = code.as_bytes();
    let rest = &code[i..];
    if rest.starts_with("//") {
        return Some(rest.find('\n').map_or(code.len(), |n| i + n));
    }
    if rest.starts_with("/*") {
        return Some(rest.find("*/").map_or(code.len(), |n| i + n + 2));
    }
    if rest.starts_with("r#\"") || rest.starts_with("r\"") {
        let hashes = rest[1..].chars().take_while(|c| *c == '#').count();
        let close = format!("\"{}", "#".repeat(hashes));
        let from = i + 2 + hashes;
        return Some(
            code[from..]
                .find(&close)
                .map_or(code.len(), |n| from + n + close.len()),
        );
    }
    if b[i] == b'"' && (i == 0 || !is_ident(b[i - 1])) {
        let mut j = i + 1;
        while j < b.len() {
            match b[j] {
                b'\\' => j += 2,
                b'"' => return Some(j + 1),
                _ => j += 1,
            }
        }
        return Some(b.len());
    }
    if b[i] == b'\'' {
        // Un carácter ('x', '\n', '\'') o una vida ('a): sólo el primero se salta.
        if b.get(i + 1) == Some(&b'\\') {
            return Some(rest[2..].find('\'').map_or(code.len(), |n| i + 2 + n + 1));
        }
        let ch_len = rest[1..].chars().next().map_or(1, char::len_utf8);
        if b.get(i + 1 + ch_len) == Some(&b'\'') {
            return Some(i + 2 + ch_len);
        }
    }
    None
}

/// La llave que abre el cuerpo de la función cuya firma empieza en `from`
/// (`None` si es una declaración sin cuerpo, terminada en `;`).
fn body_start(code: &str, from: usize) -> Option<usize> {
    let b = code.as_bytes();
    let mut depth = 0i32;
    let mut i = from;
    while i < b.len() {
        if let Some(next) = skip_non_code(code, i) {
            i = next;
            continue;
        }
        match b[i] {
            b'(' | b'[' => depth += 1,
            b')' | b']' => depth -= 1,
            b'{' if depth == 0 => return Some(i),
            b';' if depth == 0 => return None,
            _ => {}
        }
        i += 1;
    }
    None
}

/// La llave que cierra la que abre en `open`.
fn matching_brace(code: &str, open: usize) -> Option<usize> {
    let b = code.as_bytes();
    let mut depth = 0i32;
    let mut i = open;
    while i < b.len() {
        if let Some(next) = skip_non_code(code, i) {
            i = next;
            continue;
        }
        match b[i] {
            b'{' => depth += 1,
            b'}' => {
                depth -= 1;
                if depth == 0 {
                    return Some(i);
                }
            }
            _ => {}
        }
        i += 1;
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn blanks_only_marked_functions() {
        let src = "fn keep() -> u8 { 1 }\n// ANCHOR: paso\n/// doc { }\npub fn f<'a>(x: &'a str) -> char {\n    let s = \"}\"; let c = '}';\n    if x.is_empty() { c } else { s.chars().next().unwrap() }\n}\n// ANCHOR_END: paso\nfn also_keep() {}\n";
        let (out, n) = blank_regions(src, "Práctica I");
        assert_eq!(n, 1);
        assert!(out.contains("fn keep() -> u8 { 1 }"));
        assert!(out.contains("fn also_keep() {}"));
        assert!(out.contains("todo!(\"Práctica I: escribe `f` (región «paso»;"));
        assert!(!out.contains("is_empty"));
        assert!(out.contains("/// doc { }"));
    }

    #[test]
    fn blanks_every_method_of_a_marked_impl() {
        let src = "// ANCHOR: ops\nimpl Add<V> for V {\n    type Output = V;\n    fn add(self, v: V) -> V {\n        V(self.0 + v.0)\n    }\n}\nimpl Neg for V {\n    type Output = V;\n    fn neg(self) -> V { V(-self.0) }\n}\n// ANCHOR_END: ops\n";
        let (out, n) = blank_regions(src, "P");
        assert_eq!(n, 2);
        assert!(out.contains("type Output = V;"));
        assert!(!out.contains("self.0 + v.0"));
        // Cada `todo!` nombra su función, no sólo la región.
        assert!(
            out.contains("escribe `add` de `impl Add<V> for V` (región «ops»;"),
            "{out}"
        );
        assert!(
            out.contains("escribe `neg` de `impl Neg for V` (región «ops»;"),
            "{out}"
        );
    }

    #[test]
    fn methods_are_named_with_their_type_even_if_the_impl_starts_before_the_region() {
        let src = "pub trait Raytracer {\n    // ANCHOR: px\n    fn render_pixel(&self) -> u8 { 0 }\n    // ANCHOR_END: px\n}\n/// { doc }\nimpl<'a, W: World> Tracer<'a, W> where W: Sync {\n    fn keep(&self) {}\n    // ANCHOR: dot\n    pub fn dot(self) -> f64 {\n        { 1.0 }\n    }\n    // ANCHOR_END: dot\n}\n// ANCHOR: free\nfn shadow() -> f64 { 0.0 }\n// ANCHOR_END: free\n";
        let (out, n) = blank_regions(src, "P");
        assert_eq!(n, 3);
        assert!(
            out.contains("escribe `Raytracer::render_pixel` (región «px»;"),
            "{out}"
        );
        assert!(
            out.contains("escribe `Tracer<'a, W>::dot` (región «dot»;"),
            "{out}"
        );
        assert!(out.contains("escribe `shadow` (región «free»;"), "{out}");
    }

    #[test]
    fn iterator_functions_still_type_check_in_the_skeleton() {
        let src = "// ANCHOR: it\nfn f(&self) -> impl Iterator<Item = u8> + use<> {\n    (0..3).map(|x| x)\n}\n// ANCHOR_END: it\n";
        let (out, _) = blank_regions(src, "P");
        assert!(out.contains("std::iter::empty()"));
    }
}
