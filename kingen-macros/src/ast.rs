//! The macro's input as written, every piece keeping its span. Parsing is lenient where it can be: each option's
//! value and each joint row is parsed on its own, so that one bad row or option does not hide the others
//! (their errors are collected in [`crate::validate`]).

use proc_macro2::{Delimiter, Span, TokenStream, TokenTree};
use syn::parse::{Parse, ParseStream};
use syn::punctuated::Punctuated;
use syn::spanned::Spanned;
use syn::{braced, Attribute, Ident, Token, Visibility};

/// `#[attrs] pub mod name { key: value, ... }`.
pub struct RobotInput {
    /// Attributes (doc comments) of the module.
    pub attrs: Vec<Attribute>,
    /// Its visibility.
    pub vis: Visibility,
    /// Its name.
    pub ident: Ident,
    /// The options, unparsed values.
    pub options: Vec<RawOption>,
}

/// `key: value` with the value's tokens kept for a typed parse.
pub struct RawOption {
    /// The option's name.
    pub key: Ident,
    /// The value's tokens, up to the next top-level comma.
    pub value: TokenStream,
}

impl RawOption {
    /// The span of the value (the key's when the value is empty).
    pub fn value_span(&self) -> Span {
        if self.value.is_empty() {
            self.key.span()
        } else {
            self.value.span()
        }
    }
}

impl Parse for RobotInput {
    fn parse(input: ParseStream<'_>) -> syn::Result<Self> {
        let attrs = input.call(Attribute::parse_outer)?;
        let vis: Visibility = input.parse()?;
        input.parse::<Token![mod]>()?;
        let ident: Ident = input.parse()?;
        let content;
        braced!(content in input);
        let mut options = Vec::new();
        while !content.is_empty() {
            let key: Ident = content.parse()?;
            content.parse::<Token![:]>()?;
            let mut value = TokenStream::new();
            while !content.is_empty() && !content.peek(Token![,]) {
                value.extend([content.parse::<TokenTree>()?]);
            }
            if !content.is_empty() {
                content.parse::<Token![,]>()?;
            }
            options.push(RawOption { key, value });
        }
        Ok(RobotInput { attrs, vis, ident, options })
    }
}

/// The items of a `[a, b, c]` list, each as its own tokens (commas inside groups do not split).
///
/// # Errors
/// When `tokens` is not one bracketed group.
pub fn list(tokens: &TokenStream, what: &str) -> syn::Result<Vec<TokenStream>> {
    let mut iter = tokens.clone().into_iter();
    let group = match (iter.next(), iter.next()) {
        (Some(TokenTree::Group(g)), None) if g.delimiter() == Delimiter::Bracket => g,
        _ => return Err(syn::Error::new(tokens.span(), format!("{what}: expected a list in brackets, `[..., ...]`"))),
    };
    Ok(split_commas(group.stream()))
}

/// Splits tokens at top-level commas; empty pieces (a trailing comma) are dropped.
pub fn split_commas(tokens: TokenStream) -> Vec<TokenStream> {
    let mut out = Vec::new();
    let mut cur = TokenStream::new();
    for tt in tokens {
        match &tt {
            TokenTree::Punct(p) if p.as_char() == ',' => out.push(std::mem::take(&mut cur)),
            _ => cur.extend([tt]),
        }
    }
    out.push(cur);
    out.retain(|t| !t.is_empty());
    out
}

/// One row of an inline DH table.
pub struct JointRow {
    /// `revolute` or `prismatic` (checked later, so that a wrong type is reported with the rest).
    pub kind: Ident,
    /// The row's cells.
    pub body: RowBody,
}

/// The two ways to write a row.
pub enum RowBody {
    /// `revolute { a: 0.4318, d: 0.15005, mass: 17.4, com: [..], inertia: [..] }`.
    Fields {
        /// The braces' span.
        span: Span,
        /// `name: value` pairs.
        fields: Vec<Field>,
    },
    /// `revolute(a, alpha, d, theta)`: the four DH columns; the joint's own column holds its offset.
    Columns {
        /// The parentheses' span.
        span: Span,
        /// The cells.
        cells: Vec<syn::Expr>,
    },
}

/// `name: value` inside a row or the `params` block.
pub struct Field {
    /// The field's name.
    pub name: Ident,
    /// Its value.
    pub value: syn::Expr,
}

impl Parse for Field {
    fn parse(input: ParseStream<'_>) -> syn::Result<Self> {
        let name: Ident = input.parse()?;
        input.parse::<Token![:]>()?;
        let value: syn::Expr = input.parse()?;
        Ok(Field { name, value })
    }
}

impl Parse for JointRow {
    fn parse(input: ParseStream<'_>) -> syn::Result<Self> {
        let kind: Ident = input.parse()?;
        let body = if input.peek(syn::token::Brace) {
            let content;
            let brace = braced!(content in input);
            let fields = Punctuated::<Field, Token![,]>::parse_terminated(&content)?;
            RowBody::Fields { span: brace.span.join(), fields: fields.into_iter().collect() }
        } else if input.peek(syn::token::Paren) {
            let content;
            let paren = syn::parenthesized!(content in input);
            let cells = Punctuated::<syn::Expr, Token![,]>::parse_terminated(&content)?;
            RowBody::Columns { span: paren.span.join(), cells: cells.into_iter().collect() }
        } else {
            return Err(input.error(
                "expected the row's cells after the joint type: `revolute { a: .., alpha: .., d: .. }` or `revolute(a, alpha, d, theta)`",
            ));
        };
        if !input.is_empty() {
            return Err(input.error("expected `,` between joint rows"));
        }
        Ok(JointRow { kind, body })
    }
}

/// The `params: { a2: 0.4318, d4: 0.4318 }` block.
pub struct ParamsBlock {
    /// The values.
    pub fields: Vec<Field>,
}

impl Parse for ParamsBlock {
    fn parse(input: ParseStream<'_>) -> syn::Result<Self> {
        let content;
        braced!(content in input);
        let fields = Punctuated::<Field, Token![,]>::parse_terminated(&content)?;
        Ok(ParamsBlock { fields: fields.into_iter().collect() })
    }
}
