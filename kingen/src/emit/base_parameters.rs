//! The base inertial parameters, printed: each as the standard parameter that leads it plus those folded into
//! it (`ZZ2R = ZZ2 + L2^2 M3 + ...`), in text or LaTeX, for `kingen identify` and the notes.

use super::{latex, text};
use crate::identify::BaseParameters;
use crate::sym::{Expr, Name};

/// Base parameter `index`'s combination `pi_j + sum c_k pi_k`, each standard parameter printed by `symbol`.
fn combination(base: &BaseParameters, index: usize, symbol: &dyn Fn(usize) -> Expr) -> Expr {
    let b = &base.base[index];
    let mut terms = vec![symbol(b.leader)];
    terms.extend(b.folded.iter().map(|(k, c)| Expr::mul(vec![c.to_expr(), symbol(*k)])));
    Expr::add(terms)
}

/// Base parameter `index`'s combination in text: `ZZ2 + 0.18645124*M3`.
pub fn text_combination(base: &BaseParameters, index: usize) -> String {
    text(&combination(base, index, &|k| Expr::Sym(base.parameters[k])))
}

/// A parameter's name in LaTeX: `ZZ2R -> \mathrm{ZZ}_{2R}`.
pub fn latex_parameter(name: &str) -> String {
    let split = name.find(|c: char| c.is_ascii_digit()).unwrap_or(name.len());
    let (head, tail) = name.split_at(split);
    if tail.is_empty() {
        format!("\\mathrm{{{head}}}")
    } else {
        format!("\\mathrm{{{head}}}_{{{tail}}}")
    }
}

/// A stand-in symbol for parameter `k` in LaTeX, replaced by its name after printing (the printer would read
/// `ZZ2` as `Z` with index `Z2`); no robot constant is spelled like it.
fn placeholder(k: usize) -> Name {
    Name::raw(&format!("Wkgparam{k}"))
}

/// Base parameter `index`'s combination in LaTeX: `\mathrm{ZZ}_{2} + L_{2}^{2} \mathrm{M}_{3}`.
pub fn latex_combination(base: &BaseParameters, index: usize) -> String {
    let mut s = latex(&combination(base, index, &|k| Expr::Sym(placeholder(k))));
    // from the highest index down, so that `kgparam1` does not match the start of `kgparam12`
    for k in (0..base.parameters.len()).rev() {
        s = s.replace(&format!("W_{{kgparam{k}}}"), &latex_parameter(base.parameters[k].as_str()));
    }
    s
}
