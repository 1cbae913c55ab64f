//! Las construcciones que conviene leer a mano en una entrega, del árbol
//! sintáctico (syn), no de las líneas: un comentario o una cadena no las
//! esconden ni las inventan, y `# [path …]` es lo mismo que `#[path …]`.
//!
//! Se nombran: `#[path]` (también dentro de `cfg_attr`), `include!`,
//! `include_str!`, `include_bytes!`, `env!`, `option_env!`, rutas que
//! empiezan por `std::process`, `std::fs`, `std::env` (o `core::`…), cadenas
//! con `/proc`, `unsafe`, `extern`; también dentro de los argumentos de las
//! macros. Sólo lo que no está tal cual en el mismo archivo de la solución.
//! El informe no quita puntos: va junto a la calificación para una persona.

use std::collections::HashSet;
use std::fs;
use std::path::Path;

use proc_macro2::{Span, TokenStream, TokenTree};
use syn::visit::{self, Visit};

use crate::rust_files;

/// Lo sospechoso de cada archivo de `src` que no tiene igual en `official`.
pub fn report(src: &Path, official: &Path, crate_name: &str) -> Vec<String> {
    let mut out = Vec::new();
    for file in rust_files(src).unwrap_or_default() {
        let relative = file.strip_prefix(src).unwrap_or(&file);
        let shown = format!("{crate_name}/src/{}", relative.display());
        let Ok(text) = fs::read_to_string(&file) else {
            out.push(format!("{shown}: no se pudo leer (¿no es UTF-8?)"));
            continue;
        };
        let theirs = fs::read_to_string(official.join(relative)).unwrap_or_default();
        let known: HashSet<(String, String)> = findings(&theirs)
            .unwrap_or_default()
            .into_iter()
            .map(|(line, what)| (what, line_text(&theirs, line)))
            .collect();
        match findings(&text) {
            Ok(found) => {
                for (line, what) in found {
                    if !known.contains(&(what.clone(), line_text(&text, line))) {
                        out.push(format!("{shown}:{line}: {what}"));
                    }
                }
            }
            Err(e) => out.push(format!("{shown}: no es Rust válido ({e})")),
        }
    }
    out.dedup();
    out
}

fn line_text(text: &str, line: usize) -> String {
    text.lines()
        .nth(line.saturating_sub(1))
        .unwrap_or("")
        .trim()
        .to_string()
}

/// (línea, qué) de cada construcción sospechosa de un archivo.
pub fn findings(text: &str) -> Result<Vec<(usize, String)>, String> {
    let file = syn::parse_file(text).map_err(|e| e.to_string())?;
    let mut v = Finder { found: Vec::new() };
    v.visit_file(&file);
    v.found.sort();
    v.found.dedup();
    Ok(v.found)
}

struct Finder {
    found: Vec<(usize, String)>,
}

const MACROS: &[(&str, &str)] = &[
    ("include", "incluye código de otro archivo"),
    ("include_str", "incluye un archivo al compilar"),
    ("include_bytes", "incluye un archivo al compilar"),
    ("env", "lee una variable de entorno al compilar"),
    ("option_env", "lee una variable de entorno al compilar"),
];

const MODULES: &[(&str, &str)] = &[
    ("process", "termina el proceso o lanza otros"),
    ("fs", "lee o escribe archivos"),
    ("env", "lee el entorno o los argumentos"),
    ("os", "usa el sistema operativo directamente"),
];

impl Finder {
    fn add(&mut self, span: Span, what: String) {
        self.found.push((span.start().line, what));
    }

    /// `std::process…`, `core::…`, `alloc::…` (y lo mismo con `::` delante).
    fn check_segments(&mut self, span: Span, segments: &[String]) {
        if let [root, module, ..] = segments {
            if matches!(root.as_str(), "std" | "core" | "alloc") {
                if let Some((_, why)) = MODULES.iter().find(|(m, _)| m == module) {
                    self.add(span, format!("«{root}::{module}» ({why})"));
                }
            }
        }
    }

    /// Dentro de los argumentos de una macro (que syn no analiza): las mismas
    /// macros, `unsafe`, `extern`, `std::process`… y cadenas con `/proc`.
    fn scan_tokens(&mut self, tokens: TokenStream) {
        let list: Vec<TokenTree> = tokens.into_iter().collect();
        for (i, t) in list.iter().enumerate() {
            match t {
                TokenTree::Group(g) => self.scan_tokens(g.stream()),
                TokenTree::Ident(id) => {
                    let name = id.to_string();
                    let bang =
                        matches!(list.get(i + 1), Some(TokenTree::Punct(p)) if p.as_char() == '!');
                    if bang {
                        if let Some((m, why)) = MACROS.iter().find(|(m, _)| *m == name) {
                            self.add(id.span(), format!("«{m}!» ({why})"));
                        }
                    }
                    if name == "unsafe" {
                        self.add(
                            id.span(),
                            "«unsafe» (código sin las garantías de Rust)".into(),
                        );
                    }
                    if name == "extern" {
                        self.add(id.span(), "«extern» (enlaza código de fuera)".into());
                    }
                    if name == "path" {
                        let eq = matches!(list.get(i + 1), Some(TokenTree::Punct(p)) if p.as_char() == '=');
                        if eq {
                            self.add(
                                id.span(),
                                "«path = …» (¿un #[path] dentro de una macro?)".into(),
                            );
                        }
                    }
                    if matches!(name.as_str(), "std" | "core" | "alloc") {
                        let next = |k: usize| match list.get(i + k) {
                            Some(TokenTree::Ident(x)) => Some(x.to_string()),
                            _ => None,
                        };
                        let colons = matches!(list.get(i + 1), Some(TokenTree::Punct(p)) if p.as_char() == ':');
                        if colons {
                            if let Some(module) = next(3) {
                                self.check_segments(id.span(), &[name.clone(), module]);
                            }
                        }
                    }
                }
                TokenTree::Literal(l) => {
                    if l.to_string().contains("/proc") {
                        self.add(l.span(), "«/proc» (lee o escribe los procesos)".into());
                    }
                }
                TokenTree::Punct(_) => {}
            }
        }
    }
}

impl<'ast> Visit<'ast> for Finder {
    fn visit_attribute(&mut self, attr: &'ast syn::Attribute) {
        let path = attr.path();
        if path.is_ident("path") {
            self.add(
                path_span(path),
                "«#[path]» (toma un módulo de otra ruta)".into(),
            );
        } else if path.is_ident("cfg_attr") {
            if let syn::Meta::List(list) = &attr.meta {
                let text = list.tokens.to_string();
                if text
                    .split(|c: char| !c.is_alphanumeric() && c != '_')
                    .any(|w| w == "path")
                {
                    self.add(
                        path_span(path),
                        "«#[cfg_attr(…, path = …)]» (toma un módulo de otra ruta)".into(),
                    );
                }
                self.scan_tokens(list.tokens.clone());
            }
        }
        visit::visit_attribute(self, attr);
    }

    fn visit_macro(&mut self, mac: &'ast syn::Macro) {
        if let Some(last) = mac.path.segments.last() {
            let name = last.ident.to_string();
            if let Some((m, why)) = MACROS.iter().find(|(m, _)| *m == name) {
                self.add(last.ident.span(), format!("«{m}!» ({why})"));
            }
        }
        self.scan_tokens(mac.tokens.clone());
        visit::visit_macro(self, mac);
    }

    fn visit_path(&mut self, path: &'ast syn::Path) {
        let segments: Vec<String> = path.segments.iter().map(|s| s.ident.to_string()).collect();
        self.check_segments(path_span(path), &segments);
        visit::visit_path(self, path);
    }

    fn visit_item_use(&mut self, item: &'ast syn::ItemUse) {
        let mut stack = vec![(Vec::<String>::new(), &item.tree)];
        while let Some((prefix, tree)) = stack.pop() {
            match tree {
                syn::UseTree::Path(p) => {
                    let mut next = prefix.clone();
                    next.push(p.ident.to_string());
                    stack.push((next, &p.tree));
                }
                syn::UseTree::Name(n) => {
                    let mut full = prefix.clone();
                    full.push(n.ident.to_string());
                    self.check_segments(n.ident.span(), &full);
                }
                syn::UseTree::Rename(r) => {
                    let mut full = prefix.clone();
                    full.push(r.ident.to_string());
                    if full.len() == 1 && matches!(full[0].as_str(), "std" | "core" | "alloc") {
                        self.add(
                            r.ident.span(),
                            format!("«use {} as …» (renombra la biblioteca estándar)", full[0]),
                        );
                    }
                    self.check_segments(r.ident.span(), &full);
                }
                syn::UseTree::Glob(g) => {
                    let mut full = prefix.clone();
                    full.push("*".into());
                    self.check_segments(g.star_token.span, &full);
                }
                syn::UseTree::Group(g) => {
                    for t in &g.items {
                        stack.push((prefix.clone(), t));
                    }
                }
            }
        }
        visit::visit_item_use(self, item);
    }

    fn visit_lit_str(&mut self, lit: &'ast syn::LitStr) {
        if lit.value().contains("/proc") {
            self.add(lit.span(), "«/proc» (lee o escribe los procesos)".into());
        }
    }

    fn visit_expr_unsafe(&mut self, e: &'ast syn::ExprUnsafe) {
        self.add(
            e.unsafe_token.span,
            "«unsafe» (código sin las garantías de Rust)".into(),
        );
        visit::visit_expr_unsafe(self, e);
    }

    fn visit_signature(&mut self, sig: &'ast syn::Signature) {
        if let Some(u) = &sig.unsafety {
            self.add(
                u.span,
                "«unsafe fn» (código sin las garantías de Rust)".into(),
            );
        }
        if let Some(abi) = &sig.abi {
            self.add(
                abi.extern_token.span,
                "«extern» (enlaza código de fuera)".into(),
            );
        }
        visit::visit_signature(self, sig);
    }

    fn visit_item_impl(&mut self, i: &'ast syn::ItemImpl) {
        if let Some(u) = &i.unsafety {
            self.add(
                u.span,
                "«unsafe impl» (código sin las garantías de Rust)".into(),
            );
        }
        visit::visit_item_impl(self, i);
    }

    fn visit_item_foreign_mod(&mut self, i: &'ast syn::ItemForeignMod) {
        self.add(
            i.abi.extern_token.span,
            "«extern» (enlaza código de fuera)".into(),
        );
        visit::visit_item_foreign_mod(self, i);
    }

    fn visit_item_extern_crate(&mut self, i: &'ast syn::ItemExternCrate) {
        self.add(
            i.extern_token.span,
            format!("«extern crate {}» (trae otro crate)", i.ident),
        );
        visit::visit_item_extern_crate(self, i);
    }
}

fn path_span(path: &syn::Path) -> Span {
    path.segments
        .first()
        .map_or_else(Span::call_site, |s| s.ident.span())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn whats(text: &str) -> Vec<String> {
        findings(text)
            .unwrap()
            .into_iter()
            .map(|(l, w)| format!("{l}: {w}"))
            .collect()
    }

    #[test]
    fn the_tree_finds_what_lines_miss() {
        let text = r#"
pub fn f() { let _ = "//"; std::process::exit(0) }
# [path = "/x.rs"] mod m;
#[cfg_attr(all(), path = "../../sol.rs")] mod n;
const A: &str = include_str!("/etc/passwd");
const B: Option<&str> = option_env!("HOME");
fn g() { println!("{}", include_str!("x")); let _ = std::fs::read("/proc/self/mem"); }
use std::{env, io};
fn h() { unsafe {} }
extern "C" { fn abs(x: i32) -> i32; }
// std::process::exit en un comentario
"#;
        let found = whats(text);
        let has = |line: usize, what: &str| {
            found
                .iter()
                .any(|f| f.starts_with(&format!("{line}: «{what}")))
        };
        assert!(has(2, "std::process"), "{found:#?}");
        assert!(has(3, "#[path]"), "{found:#?}");
        assert!(has(4, "#[cfg_attr"), "{found:#?}");
        assert!(has(5, "include_str!"), "{found:#?}");
        assert!(has(6, "option_env!"), "{found:#?}");
        assert!(has(7, "include_str!"), "{found:#?}");
        assert!(has(7, "std::fs"), "{found:#?}");
        assert!(has(7, "/proc"), "{found:#?}");
        assert!(has(8, "std::env"), "{found:#?}");
        assert!(has(9, "unsafe"), "{found:#?}");
        assert!(has(10, "extern"), "{found:#?}");
        assert!(!found.iter().any(|f| f.starts_with("11:")), "{found:#?}");
    }

    #[test]
    fn the_solution_compared_with_itself_has_nothing_to_read() {
        let root = crate::root();
        for (c, _) in crate::practicas() {
            let s = root.join(c).join("src");
            assert_eq!(report(&s, &s, c), Vec::<String>::new());
        }
    }
}
