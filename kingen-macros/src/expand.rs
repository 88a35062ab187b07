//! The expansion: derive the kernels with `kingen`, emit the module; on any error, a stub of the expected items
//! beside the errors, so that one typo does not cascade into "cannot find `fk`" everywhere it is used.

use crate::ast::RobotInput;
use crate::validate::{validate, Spec, Stub};
use kingen::emit::module::{function, kernels_with, Scalar};
use kingen::emit::rust::{module_body, module_doc};
use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};

/// The tokens `robot!` expands to.
pub fn robot(input: &RobotInput) -> TokenStream {
    match validate(input) {
        // under a budget (the library's default unless `budget:` says): an arm whose closed forms explode is a
        // compile error, not a compiler that eats the machine
        Ok(spec) => match kingen::sym::budget::within(spec.budget, || generate(&spec)).unwrap_or_else(|e| {
            Err(format!(
                "{e}; fewer symbolic parameters (`params`), fewer `functions` or a larger `budget: 4` may help"
            ))
        }) {
            Ok((doc, body)) => module(input, &doc, body),
            Err(msg) => {
                let stub =
                    Stub { dof: spec.robot.dof(), functions: spec.functions.clone(), scalar: spec.options.scalar };
                let err = syn::Error::new(input.ident.span(), msg).into_compile_error();
                let stub = stub_module(input, &stub);
                quote!(#err #stub)
            }
        },
        Err((err, stub)) => {
            let err = err.into_compile_error();
            let stub = stub_module(input, &stub);
            quote!(#err #stub)
        }
    }
}

fn generate(spec: &Spec) -> Result<(String, TokenStream), String> {
    let ks = kernels_with(&spec.robot, &spec.functions, spec.ik_free)?;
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

/// The expected items with bodies that never run (the build fails anyway).
fn stub_module(input: &RobotInput, stub: &Stub) -> TokenStream {
    let RobotInput { attrs, vis, ident, .. } = input;
    let t = match stub.scalar {
        Scalar::F64 => quote!(f64),
        Scalar::F32 => quote!(f32),
    };
    let n = Literal::usize_unsuffixed(stub.dof);
    let fns = stub.functions.iter().filter_map(|name| {
        let f = function(name)?;
        let id = format_ident!("{}", f.name);
        let ret = match f.name {
            "fk" => quote!([[#t; 4]; 4]),
            "fk_all" => quote!([[[#t; 4]; 4]; #n]),
            "jacobian" => quote!([[#t; #n]; 6]),
            _ => return None,
        };
        // never runs: the stub exists only so that the errors reported above do not cascade into others
        Some(quote!(pub fn #id(_q: &[#t; #n]) -> #ret { ::core::panic!("the robot! invocation has errors") }))
    });
    quote! {
        #(#attrs)*
        #[allow(dead_code, missing_docs)]
        #vis mod #ident {
            pub const DOF: usize = #n;
            #(#fns)*
        }
    }
}
