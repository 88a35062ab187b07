//! What a failed expansion defines beside its errors: every item the module would have, typed as far as it is
//! known without the derivation, with bodies that never run (the build fails anyway). One error then does not
//! cascade into "cannot find `fk`" or "this function takes 1 argument" wherever the module is used.

use crate::ast::RobotInput;
use crate::validate::Stub;
use kingen::emit::module::Scalar;
use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote, ToTokens};

/// One dimension of an array taken or returned.
#[derive(Clone, Copy)]
enum Dim {
    Fixed(usize),
    /// The number of joints.
    Dof,
    /// A size only the derivation knows (the branches of `ik`, the columns of a regressor): a const generic of the
    /// stub, so that a call type-checks whatever the size would have been. Code that leaves it to inference
    /// (`let (q, ok) = m::ik(&pose)`) is then asked for a type; a guessed size would instead break code that names
    /// the right one.
    Derived(&'static str),
}

use Dim::{Derived, Dof, Fixed};

/// A generated function's arguments (each an array, or a scalar for an empty shape) and returned array, as
/// `kingen::emit::module`'s kernels have them.
struct Signature {
    name: &'static str,
    args: &'static [&'static [Dim]],
    shape: &'static [Dim],
    /// Validity flags returned beside the array (`ik`'s, one per branch).
    flags: Option<Dim>,
}

/// `q`, `qd`, `qdd`, `tau`: one value per joint.
const JOINTS: &[Dim] = &[Dof];
const POSE: &[Dim] = &[Fixed(4), Fixed(4)];

const fn plain(name: &'static str, args: &'static [&'static [Dim]], shape: &'static [Dim]) -> Signature {
    Signature { name, args, shape, flags: None }
}

/// Every function a module can hold (`kingen::emit::module::FUNCTIONS`).
const SIGNATURES: &[Signature] = &[
    plain("fk", &[JOINTS], &[Fixed(4), Fixed(4)]),
    plain("fk_all", &[JOINTS], &[Dof, Fixed(4), Fixed(4)]),
    plain("jacobian", &[JOINTS], &[Fixed(6), Dof]),
    plain("jacobian_dot_qd", &[JOINTS; 2], &[Fixed(6)]),
    plain("mass_matrix", &[JOINTS], &[Dof, Dof]),
    plain("gravity", &[JOINTS], &[Dof]),
    plain("coriolis", &[JOINTS; 2], &[Dof]),
    plain("friction", &[JOINTS], &[Dof]),
    plain("inverse_dynamics", &[JOINTS; 3], &[Dof]),
    plain("forward_dynamics", &[JOINTS; 3], &[Dof]),
    plain("mass_matrix_inverse", &[JOINTS], &[Dof, Dof]),
    plain("forward_dynamics_derivatives", &[JOINTS; 3], &[Fixed(3), Dof, Dof]),
    plain("inverse_dynamics_derivatives", &[JOINTS; 3], &[Fixed(2), Dof, Dof]),
    plain("regressor", &[JOINTS; 3], &[Dof, Derived("C")]),
    plain("base_regressor", &[JOINTS; 3], &[Dof, Derived("C")]),
    Signature { name: "ik", args: &[POSE], shape: &[Derived("B"), Dof], flags: Some(Derived("B")) },
];

/// A function's forms: on one configuration, `_batch::<L>` on `L` at once (`batch: true`), `_many` over slices.
#[derive(Clone, Copy, PartialEq)]
enum Form {
    One,
    Batch,
    Many,
}

/// The stub of the module `input` declares.
pub fn stub_module(input: &RobotInput, stub: &Stub) -> TokenStream {
    let RobotInput { attrs, vis, ident, .. } = input;
    let n = Literal::usize_unsuffixed(stub.dof);
    let t = scalar(stub);
    let params = (!stub.params.is_empty()).then(|| {
        let fields = stub.params.iter().map(|p| format_ident!("{}", p.as_str()));
        quote!(#[derive(Clone, Copy, Debug, Default, PartialEq)] pub struct Params { #(pub #fields: #t,)* })
    });
    let fns = SIGNATURES.iter().filter(|s| stub.functions.contains(&s.name)).map(|s| forms(s, stub));
    quote! {
        #(#attrs)*
        #[allow(dead_code, missing_docs)]
        #vis mod #ident {
            pub const DOF: usize = #n;
            #params
            #(#fns)*
        }
    }
}

/// Every form of one function the module would define.
fn forms(sig: &Signature, stub: &Stub) -> TokenStream {
    // `ik(free: q7)`: the free joint's value, a scalar after the pose
    let free: Option<&[Dim]> = (sig.name == "ik" && stub.ik_free).then_some(&[]);
    let args: Vec<&[Dim]> = sig.args.iter().copied().chain(free).collect();
    let mut out = form(sig, &args, stub, Form::One);
    if stub.options.batch {
        out.extend(form(sig, &args, stub, Form::Batch));
        // as the emitter: a function with a scalar argument has no `_many`
        if args.iter().all(|a| !a.is_empty()) {
            out.extend(form(sig, &args, stub, Form::Many));
        }
    }
    out
}

/// One form of a function, its body a panic that never runs.
fn form(sig: &Signature, args: &[&[Dim]], stub: &Stub, form: Form) -> TokenStream {
    let scalar = scalar(stub);
    let (t, flag) = match form {
        Form::Batch => (quote!([#scalar; L]), quote!([bool; L])),
        Form::One | Form::Many => (scalar, quote!(bool)),
    };
    let mut inputs: Vec<TokenStream> = args
        .iter()
        .map(|shape| {
            let a = array(shape, &t, stub);
            match (shape.is_empty(), form) {
                (true, _) => quote!(_: #a),
                (false, Form::Many) => quote!(_: &[#a]),
                (false, _) => quote!(_: &#a),
            }
        })
        .collect();
    if !stub.params.is_empty() {
        inputs.push(quote!(_: &Params));
    }
    let ret = returned(sig, &t, &flag, stub);
    let (name, output) = match form {
        Form::One => (format_ident!("{}", sig.name), quote!(-> #ret)),
        Form::Batch => (format_ident!("{}_batch", sig.name), quote!(-> #ret)),
        Form::Many => {
            inputs.push(quote!(_: &mut [#ret]));
            (format_ident!("{}_many", sig.name), TokenStream::new())
        }
    };
    let generics = generics(sig, form);
    quote! {
        pub fn #name #generics (#(#inputs),*) #output {
            ::core::panic!("the robot! invocation has errors")
        }
    }
}

/// What `sig` returns: the array of `t`, and beside it the flags of type `flag` if it has them.
fn returned(sig: &Signature, t: &TokenStream, flag: &TokenStream, stub: &Stub) -> TokenStream {
    let values = array(sig.shape, t, stub);
    match sig.flags {
        None => values,
        Some(f) => {
            let flags = array(&[f], flag, stub);
            quote!((#values, #flags))
        }
    }
}

/// `<const L: usize, const B: usize>`: the lanes of a batch form, then the sizes only the derivation knows, each
/// once.
fn generics(sig: &Signature, form: Form) -> Option<TokenStream> {
    let mut names: Vec<&str> = Vec::new();
    if form == Form::Batch {
        names.push("L");
    }
    for d in sig.shape.iter().chain(&sig.flags) {
        if let Derived(name) = *d {
            if !names.contains(&name) {
                names.push(name);
            }
        }
    }
    let names: Vec<_> = names.iter().map(|n| format_ident!("{n}")).collect();
    (!names.is_empty()).then(|| quote!(<#(const #names: usize),*>))
}

/// `[[t; b]; a]` of shape `[a, b]`; `t` itself for a scalar.
fn array(shape: &[Dim], t: &TokenStream, stub: &Stub) -> TokenStream {
    shape.iter().rev().fold(t.clone(), |inner, d| {
        let d = match *d {
            Fixed(k) => Literal::usize_unsuffixed(k).into_token_stream(),
            Dof => Literal::usize_unsuffixed(stub.dof).into_token_stream(),
            Derived(name) => format_ident!("{name}").into_token_stream(),
        };
        quote!([#inner; #d])
    })
}

fn scalar(stub: &Stub) -> TokenStream {
    match stub.options.scalar {
        Scalar::F64 => quote!(f64),
        Scalar::F32 => quote!(f32),
    }
}

#[cfg(test)]
mod tests {
    use super::SIGNATURES;
    use kingen::emit::module::FUNCTIONS;

    #[test]
    fn every_function_has_a_signature() {
        let names: Vec<&str> = SIGNATURES.iter().map(|s| s.name).collect();
        let functions: Vec<&str> = FUNCTIONS.iter().map(|f| f.name).collect();
        assert_eq!(names, functions);
    }
}
