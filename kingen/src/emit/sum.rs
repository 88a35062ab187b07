//! How every code emitter writes a sum: left to right, each term's sign as the operator before it, and a
//! positive term first (`b - a`, not `-a + b`: the same number to the bit, since floating-point addition
//! commutes exactly, with one sign fewer to read).

use crate::sym::Expr;

/// Writes the sum `ts` in an emitter's syntax: `split_sign` gives a term's `(negated, body)`, `first` writes the
/// first term with its sign, `then` appends a term to what is written. `None` for an empty sum.
///
/// # Errors
/// What `first` and `then` report.
pub(super) fn write_sum<T>(
    ts: &[Expr],
    split_sign: impl Fn(&Expr) -> (bool, Expr),
    first: impl Fn(bool, &Expr) -> Result<T, String>,
    then: impl Fn(T, bool, &Expr) -> Result<T, String>,
) -> Result<Option<T>, String> {
    let mut terms: Vec<(bool, Expr)> = ts.iter().map(split_sign).collect();
    if let [(true, _), (false, _), ..] = terms.as_slice() {
        terms.swap(0, 1);
    }
    let mut acc: Option<T> = None;
    for (negated, body) in &terms {
        acc = Some(match acc {
            None => first(*negated, body)?,
            Some(a) => then(a, *negated, body)?,
        });
    }
    Ok(acc)
}
