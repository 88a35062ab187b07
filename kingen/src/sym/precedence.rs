//! The one precedence table every printer shares, and the one rule for parentheses.

use super::{Expr, Q};

/// Binding strength: a child binding more loosely than its context needs parentheses.
pub const SUM: u8 = 1;
/// A unary minus binds like a product.
pub const NEG: u8 = 2;
/// Products and quotients.
pub const PRODUCT: u8 = 3;
/// Powers.
pub const POWER: u8 = 4;
/// Atoms and calls.
pub const ATOM: u8 = 5;

/// The precedence of an expression's top node.
#[must_use]
pub fn of(e: &Expr) -> u8 {
    match e {
        Expr::Add(_) => SUM,
        Expr::Neg(_) => NEG,
        Expr::Num(q) if q.is_negative() => NEG,
        Expr::Num(q) if !q.is_integer() && decimal(q).is_none() => PRODUCT,
        Expr::Mul(_) | Expr::Div(..) => PRODUCT,
        Expr::Pow(..) => POWER,
        _ => ATOM,
    }
}

/// `text` in parentheses when `e` binds more loosely than `context`.
#[must_use]
pub fn parenthesize(e: &Expr, context: u8, text: String, open: &str, close: &str) -> String {
    if of(e) < context {
        format!("{open}{text}{close}")
    } else {
        text
    }
}

/// A terminating fraction with a denominator beyond 8 as the decimal it is (`2159/5000 -> 0.4318`), exactly:
/// measured lengths read as written, while `1/2` or `3/4` stay fractions.
pub(crate) fn decimal(q: &Q) -> Option<String> {
    let (_, d) = q.parts();
    if d <= num_bigint::BigInt::from(8) {
        return None;
    }
    q.decimal_text()
}
