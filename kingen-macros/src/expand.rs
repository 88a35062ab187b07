//! The expansion: derive the kernels with `kingen`, emit the module; on any error, a stub of the expected items
//! beside the errors, so that one typo does not cascade into "cannot find `fk`" everywhere it is used.

use crate::ast::RobotInput;
use crate::row_spans::tokens_of;
use crate::stub::stub_module;
use crate::validate::{validate, Spec, Stub};
use kingen::emit::module::{kernels_with, KernelError};
use kingen::emit::rust::{module_body, module_doc};
use kingen::kinematics::RowField;
use proc_macro2::TokenStream;
use quote::quote;

/// The tokens `robot!` expands to.
pub fn robot(input: &RobotInput) -> TokenStream {
    let spec = match validate(input) {
        Ok(spec) => spec,
        Err((err, stub)) => return failed(input, err, &stub),
    };
    match derive(&spec, &spec.functions) {
        Ok((doc, body)) => module(input, &doc, body),
        Err(msg) => failed(input, blame(input, &spec, msg), &spec.stub()),
    }
}

/// The errors and the stub that stands in for the module.
fn failed(input: &RobotInput, err: syn::Error, stub: &Stub) -> TokenStream {
    let err = err.into_compile_error();
    let stub = stub_module(input, stub);
    quote!(#err #stub)
}

/// A failed derivation: the message, and the row's field it is about where the library names one.
struct Failure {
    message: String,
    at: Option<RowField>,
}

impl From<String> for Failure {
    fn from(message: String) -> Failure {
        Failure { message, at: None }
    }
}

impl From<KernelError> for Failure {
    fn from(e: KernelError) -> Failure {
        Failure { at: e.at().cloned(), message: e.to_string() }
    }
}

/// The module's documentation and items with `functions`, derived under the budget (the library's default unless
/// `budget:` says): an arm whose closed forms explode is a compile error, not a compiler that eats the machine.
fn derive(spec: &Spec, functions: &[&str]) -> Result<(String, TokenStream), Failure> {
    kingen::sym::budget::within(spec.budget, || generate(spec, functions)).unwrap_or_else(|e| {
        Err(format!("{e}; fewer symbolic parameters (`params`), fewer `functions` or a larger `budget: 4` may help")
            .into())
    })
}

fn generate(spec: &Spec, functions: &[&str]) -> Result<(String, TokenStream), Failure> {
    let ks = kernels_with(&spec.robot, functions, spec.ik_free)?;
    let doc = module_doc(&spec.robot, &ks, &spec.options);
    let mut body = module_body(&spec.robot, &ks, &spec.options)?;
    if let Some(path) = &spec.file {
        // Rebuild when the robot file changes.
        let path = path.to_string_lossy().into_owned();
        body.extend(quote!(
            const _: &[u8] = ::core::include_bytes!(#path);
        ));
    }
    Ok((doc, body))
}

/// The derivation error `failure` at the tokens to blame. The first function whose derivation fails alone is
/// named, at the row's field the error is about (or the row) when it is about one, else at its name in
/// `functions: [..]` (at the module's name without that option); when none fails alone, the message at the
/// module's name.
fn blame(input: &RobotInput, spec: &Spec, failure: Failure) -> syn::Error {
    // derived again one function at a time: only on this error path, so that success costs nothing more
    let failing = spec.functions.iter().find_map(|&f| derive(spec, &[f]).err().map(|why| (f, why)));
    let Some((name, why)) = failing else {
        return syn::Error::new(input.ident.span(), failure.message);
    };
    let msg = format!("`{name}`: {}", why.message);
    if let Some(tokens) = why.at.as_ref().and_then(|at| tokens_of(&spec.rows, at)) {
        return syn::Error::new_spanned(tokens, msg);
    }
    let span = spec.function_spans.iter().find(|(f, _)| *f == name).map_or_else(|| input.ident.span(), |(_, s)| *s);
    syn::Error::new(span, msg)
}

fn module(input: &RobotInput, doc: &str, body: TokenStream) -> TokenStream {
    let RobotInput { attrs, vis, ident, .. } = input;
    let separator = (!attrs.is_empty()).then(|| quote!(#[doc = ""]));
    let docs: Vec<String> = doc.lines().map(|l| if l.is_empty() { String::new() } else { format!(" {l}") }).collect();
    quote! {
        #(#attrs)*
        #separator
        #(#[doc = #docs])*
        #vis mod #ident {
            #body
        }
    }
}
