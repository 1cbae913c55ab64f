//! `#[test]` para las pruebas que se califican: la misma prueba de libtest,
//! con su cuerpo dentro de `apoyo::registro::prueba`, que avisa al
//! calificador cuándo empieza y cómo termina (ver el crate `apoyo`).
//!
//! Una tabla lo usa con una sola línea, `use apoyo::test;`: el `#[test]` de
//! cada prueba (también los que escribe `proptest!`) es entonces éste.

use proc_macro::{Delimiter, Group, TokenStream, TokenTree};

/// El `#[test]` de libtest con el cuerpo registrado.
#[proc_macro_attribute]
pub fn test(_attr: TokenStream, item: TokenStream) -> TokenStream {
    let mut tokens: Vec<TokenTree> = item.into_iter().collect();
    let name = tokens
        .windows(2)
        .find_map(|w| match (&w[0], &w[1]) {
            (TokenTree::Ident(f), TokenTree::Ident(n)) if f.to_string() == "fn" => {
                Some(n.to_string())
            }
            _ => None,
        })
        .unwrap_or_default();
    let Some(at) = tokens
        .iter()
        .rposition(|t| matches!(t, TokenTree::Group(g) if g.delimiter() == Delimiter::Brace))
    else {
        return "compile_error!(\"#[test] va sobre una función\");"
            .parse()
            .unwrap_or_default();
    };
    let TokenTree::Group(body) = tokens[at].clone() else {
        unreachable!()
    };
    let wrapped: TokenStream = format!(
        "::apoyo::registro::prueba(::core::concat!(::core::module_path!(), \"::\", \"{name}\"), || {{}})"
    )
    .parse()
    .unwrap_or_default();
    // Pone el cuerpo original dentro del cierre `|| { … }`.
    let wrapped: TokenStream = wrapped
        .into_iter()
        .map(|t| match t {
            TokenTree::Group(g) if g.delimiter() == Delimiter::Parenthesis => {
                let inner: TokenStream = g
                    .stream()
                    .into_iter()
                    .map(|t| match t {
                        TokenTree::Group(b)
                            if b.delimiter() == Delimiter::Brace && b.stream().is_empty() =>
                        {
                            TokenTree::Group(body.clone())
                        }
                        other => other,
                    })
                    .collect();
                let mut g2 = Group::new(Delimiter::Parenthesis, inner);
                g2.set_span(g.span());
                TokenTree::Group(g2)
            }
            other => other,
        })
        .collect();
    let mut new_body = Group::new(Delimiter::Brace, wrapped);
    new_body.set_span(body.span());
    tokens[at] = TokenTree::Group(new_body);
    let mut out: TokenStream = "#[::core::prelude::v1::test]".parse().unwrap_or_default();
    out.extend(tokens);
    out
}
