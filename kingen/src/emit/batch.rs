//! The batch half of a generated module (`RustOptions::batch`): the lane type `Lanes<L>` that the `*_batch::<L>`
//! functions compute in, and the slice API `*_many`.
//!
//! A batch function is its scalar kernel's program written over `Lanes<L>` (see `kernel_fn` in
//! [`super::rust`]): each `let` one elementwise operation on `[T; L]`, which the compiler's vectoriser turns into
//! SIMD instructions on stable Rust. Every operation of `Lanes` does, lane by lane, exactly what the scalar kernel
//! does (the same IEEE operation, the same helper for `sincos`, `atan2`, `sqrt`, `max`, comparisons), in the same
//! order, so each lane of a batch function equals the scalar function to the bit.

use super::module::{Kernel, RustOptions};
use super::rust::{array_type, bits_type, doc_lines, ident, scalar, scalar_call};
use crate::sym::{Func, Name};
use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};

/// How many configurations a `*_many` function gives its batch function at a time.
pub const MANY_LANES: usize = 8;

/// `Lanes<L>`: its arithmetic (with itself and with scalars on either side) and its functions, each lane by lane.
/// `sincos` and `atan2` call the module's scalar helpers, so they are emitted only when those are (`sincos`,
/// `atan2`).
///
/// # Errors
/// As the scalar emitter's.
pub fn lanes_items(opts: &RustOptions, sincos: bool, atan2: bool) -> Result<TokenStream, String> {
    let t = scalar(opts.scalar);
    let ops = operators(&t);
    let fns = lane_functions(opts, sincos, atan2)?;
    let many = Literal::usize_unsuffixed(MANY_LANES);
    Ok(quote! {
        /// `L` values of one quantity, one per configuration: what the `*_batch` functions compute in. Each
        /// operation is elementwise over a plain array, which the compiler vectorises.
        #[derive(Clone, Copy, Debug, PartialEq)]
        #[repr(transparent)]
        pub struct Lanes<const L: usize>(pub [#t; L]);

        /// How many configurations the `*_many` functions give their batch function at a time.
        pub const MANY_LANES: usize = #many;

        #[allow(dead_code)]
        impl<const L: usize> Lanes<L> {
            /// `x` in every lane.
            #[inline(always)]
            #[must_use]
            pub fn splat(x: #t) -> Self {
                Lanes([x; L])
            }
            #[inline(always)]
            fn map(self, f: impl Fn(#t) -> #t) -> Self {
                let mut out = self.0;
                out.iter_mut().for_each(|a| *a = f(*a));
                Lanes(out)
            }
            #[inline(always)]
            fn zip(self, other: Self, f: impl Fn(#t, #t) -> #t) -> Self {
                let mut out = self.0;
                out.iter_mut().zip(other.0).for_each(|(a, b)| *a = f(*a, b));
                Lanes(out)
            }
            #fns
        }
        impl<const L: usize> ::core::ops::Neg for Lanes<L> {
            type Output = Self;
            #[inline(always)]
            fn neg(self) -> Self {
                self.map(|a| -a)
            }
        }
        #ops
    })
}

/// `+ - * /` between lanes, and between lanes and a scalar on either side.
fn operators(t: &TokenStream) -> TokenStream {
    let mut ops = TokenStream::new();
    for (tr, m, op) in
        [("Add", "add", quote!(+)), ("Sub", "sub", quote!(-)), ("Mul", "mul", quote!(*)), ("Div", "div", quote!(/))]
    {
        let (tr, m) = (format_ident!("{tr}"), format_ident!("{m}"));
        ops.extend(quote! {
            impl<const L: usize> ::core::ops::#tr for Lanes<L> {
                type Output = Self;
                #[inline(always)]
                fn #m(self, other: Self) -> Self {
                    self.zip(other, |a, b| a #op b)
                }
            }
            impl<const L: usize> ::core::ops::#tr<#t> for Lanes<L> {
                type Output = Self;
                #[inline(always)]
                fn #m(self, other: #t) -> Self {
                    self.zip(Lanes::splat(other), |a, b| a #op b)
                }
            }
            impl<const L: usize> ::core::ops::#tr<Lanes<L>> for #t {
                type Output = Lanes<L>;
                #[inline(always)]
                fn #m(self, other: Lanes<L>) -> Lanes<L> {
                    Lanes::splat(self).zip(other, |a, b| a #op b)
                }
            }
        });
    }
    ops
}

/// `Lanes`' functions, lane by lane the scalar ones: `sqrt`, `abs`, `max`, `min`, the comparisons, and where the
/// module has them `atan2`, `mul_add`, `sincos`.
fn lane_functions(opts: &RustOptions, sincos: bool, atan2: bool) -> Result<TokenStream, String> {
    let mut fns = TokenStream::new();
    for f in [Func::Sqrt, Func::Abs] {
        let m = format_ident!("{}", f.name());
        let body = scalar_call(opts, f, &["a"])?;
        let doc = format!("`{}` of each lane, as the scalar functions take it.", f.name());
        fns.extend(quote! {
            #[doc = #doc]
            #[inline(always)]
            pub fn #m(self) -> Self {
                self.map(|a| #body)
            }
        });
    }
    let mut binary = vec![Func::Max, Func::Min, Func::Ge, Func::Gt];
    if atan2 {
        binary.push(Func::Atan2);
    }
    for f in binary {
        let m = format_ident!("{}", f.name());
        let body = scalar_call(opts, f, &["a", "b"])?;
        let doc = match f {
            Func::Ge | Func::Gt => format!("`{}` of each pair of lanes as a number, 1 or 0.", f.name()),
            _ => format!("`{}` of each pair of lanes, as the scalar functions take it.", f.name()),
        };
        fns.extend(quote! {
            #[doc = #doc]
            #[inline(always)]
            pub fn #m(self, other: Self) -> Self {
                self.zip(other, |a, b| #body)
            }
        });
    }
    let (t, bits) = (scalar(opts.scalar), bits_type(opts.scalar));
    fns.extend(quote! {
        /// `a` in the lanes where the flag `self` is 1, `b` where it is 0, through a mask of the bits (no branch).
        #[inline(always)]
        pub fn select(self, a: Self, b: Self) -> Self {
            let mut out = b.0;
            out.iter_mut().zip(self.0.iter().zip(a.0)).for_each(|(o, (c, a))| {
                let keep = #bits::from(*c != 0.0).wrapping_neg();
                *o = #t::from_bits((a.to_bits() & keep) | (o.to_bits() & !keep));
            });
            Lanes(out)
        }
    });
    if opts.fma {
        fns.extend(quote! {
            /// `a * b + c` of each lane through the module's `mul_add`.
            #[inline(always)]
            pub fn mul_add(self, b: Self, c: Self) -> Self {
                let mut out = self.0;
                out.iter_mut().zip(b.0.iter().zip(c.0)).for_each(|(a, (b, c))| *a = mul_add(*a, *b, c));
                Lanes(out)
            }
        });
    }
    if sincos {
        fns.extend(quote! {
            /// `(sin, cos)` of each lane through the module's `sincos`.
            #[inline(always)]
            pub fn sincos(self) -> (Self, Self) {
                let (mut s, mut c) = ([0.0; L], [0.0; L]);
                self.0.iter().zip(s.iter_mut().zip(c.iter_mut())).for_each(|(x, (s, c))| (*s, *c) = sincos(*x));
                (Lanes(s), Lanes(c))
            }
        });
    }
    Ok(fns)
}

/// `f_many`: the batch function over slices of configurations (arrays of structs), [`MANY_LANES`] at a time,
/// the last block filled up with its last configuration; nothing for a function with a scalar argument (the
/// free joint of `ik(free: q7)`).
///
/// # Errors
/// As the scalar emitter's.
pub fn many_fn(k: &Kernel, opts: &RustOptions, params: &[Name]) -> Result<TokenStream, String> {
    if k.args.iter().any(|a| a.shape.is_empty()) {
        return Ok(TokenStream::new());
    }
    let t = scalar(opts.scalar);
    let many = quote!(MANY_LANES);
    let mut signature = Vec::new();
    let mut gathers = Vec::new();
    let mut call_args = Vec::new();
    let first = ident(&k.args[0].name)?;
    for arg in &k.args {
        let name = ident(&arg.name)?;
        let ty = array_type(&arg.shape, &t);
        signature.push(quote!(#name: &[#ty]));
        // [i0][i1].. [l] from the l-th configuration's [i0][i1]..
        let idx: Vec<_> = (0..arg.shape.len()).map(|d| format_ident!("i{d}")).collect();
        let mut value = quote!(::core::array::from_fn(|l| #name[at(l)] #([#idx])*));
        for i in idx.iter().rev() {
            value = quote!(::core::array::from_fn(|#i| #value));
        }
        gathers.push(quote!(let #name = #value;));
        call_args.push(quote!(&#name));
    }
    if !params.is_empty() {
        signature.push(quote!(p: &Params));
        call_args.push(quote!(p));
    }
    let scatter = |shape: &[usize], r: TokenStream| {
        let idx: Vec<_> = (0..shape.len()).map(|d| format_ident!("i{d}")).collect();
        let mut value = quote!(#r #([#idx])* [l]);
        for i in idx.iter().rev() {
            value = quote!(::core::array::from_fn(|#i| #value));
        }
        value
    };
    let (out_t, store) = if k.flags == 0 {
        (array_type(&k.shape, &t), scatter(&k.shape, quote!(r)))
    } else {
        let (a, b) = (scatter(&k.shape, quote!(r.0)), scatter(&[k.flags], quote!(r.1)));
        let (values, bools) = (array_type(&k.shape, &t), array_type(&[k.flags], &quote!(bool)));
        (quote!((#values, #bools)), quote!((#a, #b)))
    };
    signature.push(quote!(out: &mut [#out_t]));
    let (scalar_name, batch, name) =
        (&k.name, ident(&format!("{}_batch", k.name))?, ident(&format!("{}_many", k.name))?);
    let doc = format!(
        "[`{scalar_name}`] of every configuration, `out[i]` from the `i`-th input(s): [`{}`] on blocks of \
         [`MANY_LANES`], the inputs transposed into its lanes and the results back (the last block filled up \
         with its last configuration). Each result equals [`{scalar_name}`]'s to the bit.\n\n# Panics\nWhen the \
         slices' lengths differ.",
        batch
    );
    let docs = doc_lines(&doc);
    let msg = format!("{name}: every argument and `out` must have the same length");
    let lens: Vec<TokenStream> =
        k.args.iter().map(|a| ident(&a.name).map(|n| quote!(#n.len()))).collect::<Result<_, _>>()?;
    Ok(quote! {
        #(#[doc = #docs])*
        // `inline`: compiled where it is used, as the generic batch functions are
        #[inline]
        pub fn #name(#(#signature),*) {
            let n = #first.len();
            assert!(#(#lens == n &&)* out.len() == n, #msg);
            (0..n).step_by(#many).for_each(|start| {
                let count = (n - start).min(#many);
                let at = |l: usize| start + l.min(count - 1);
                #(#gathers)*
                let r = #batch::<#many>(#(#call_args),*);
                (0..count).for_each(|l| out[start + l] = #store);
            });
        }
    })
}
