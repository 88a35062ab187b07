//! Counting the arithmetic an expression or a straight-line program costs.

use super::{Expr, Func};
use std::fmt;
use std::ops::{Add, AddAssign};

/// Operation counts. A negated term of a sum is a subtraction (counted under `adds`); a lone negation under
/// `negs`, unless it is the sign of a literal (`-0.5 * x`). `cos`/`sin` atoms such as `c23` are leaves (their cost
/// is the program's, see `sincos` in a program).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct OpCount {
    /// Additions and subtractions.
    pub adds: usize,
    /// Multiplications.
    pub muls: usize,
    /// Divisions.
    pub divs: usize,
    /// Negations that are not part of a subtraction.
    pub negs: usize,
    /// Calls of `sin`, `cos` or a combined `sin_cos`.
    pub trig: usize,
    /// Square roots.
    pub sqrts: usize,
    /// Calls of `atan2`.
    pub atan2s: usize,
    /// `abs`, `max`, `min`, the comparisons `ge`, `gt` and `select`: selections, no rounding.
    pub other: usize,
}

impl OpCount {
    /// All arithmetic operations (adds, muls, divs), the figure compared against a hand derivation.
    #[must_use]
    pub fn arithmetic(&self) -> usize {
        self.adds + self.muls + self.divs
    }
    /// Arithmetic operations and lone negations: what the program passes minimise (`mul + add + neg`, trig and
    /// selections apart).
    #[must_use]
    pub fn operations(&self) -> usize {
        self.arithmetic() + self.negs
    }
    /// The count for one expression.
    #[must_use]
    pub fn of(e: &Expr) -> OpCount {
        let mut c = OpCount::default();
        count(e, &mut c, false);
        c
    }
}

fn count(e: &Expr, c: &mut OpCount, in_sum: bool) {
    match e {
        Expr::Num(_) | Expr::Sym(_) | Expr::Cos(_) | Expr::Sin(_) | Expr::Var(_) => {}
        Expr::Add(ts) => {
            c.adds += ts.len() - 1;
            for (i, t) in ts.iter().enumerate() {
                // a negated term after the first is a subtraction; the first one a negation
                count(t, c, i > 0);
            }
        }
        Expr::Mul(fs) => {
            c.muls += fs.len() - 1;
            fs.iter().for_each(|f| count(f, c, false));
        }
        Expr::Neg(x) => {
            // `-0.5 * x` and `-2` are negative literals, not negations
            let literal = match &**x {
                Expr::Num(_) => true,
                Expr::Mul(fs) => matches!(fs.first(), Some(Expr::Num(_))),
                _ => false,
            };
            if !in_sum && !literal {
                c.negs += 1;
            }
            count(x, c, false);
        }
        Expr::Pow(b, e) => {
            c.muls += e.unsigned_abs().saturating_sub(1) as usize;
            if *e < 0 {
                c.divs += 1;
            }
            count(b, c, false);
        }
        Expr::Div(a, b) => {
            c.divs += 1;
            count(a, c, false);
            count(b, c, false);
        }
        Expr::Call(f, args) => {
            match f {
                Func::Cos | Func::Sin => c.trig += 1,
                Func::Sqrt => c.sqrts += 1,
                Func::Atan2 => c.atan2s += 1,
                Func::Abs | Func::Max | Func::Min | Func::Ge | Func::Gt | Func::Select => c.other += 1,
            }
            args.iter().for_each(|a| count(a, c, false));
        }
    }
}

impl Add for OpCount {
    type Output = OpCount;
    fn add(self, o: OpCount) -> OpCount {
        OpCount {
            adds: self.adds + o.adds,
            muls: self.muls + o.muls,
            divs: self.divs + o.divs,
            negs: self.negs + o.negs,
            trig: self.trig + o.trig,
            sqrts: self.sqrts + o.sqrts,
            atan2s: self.atan2s + o.atan2s,
            other: self.other + o.other,
        }
    }
}
impl AddAssign for OpCount {
    fn add_assign(&mut self, o: OpCount) {
        *self = *self + o;
    }
}

/// `47 mul, 24 add, 12 neg`: multiplications and additions always, the other kinds where there are any, in the
/// one form every printed cost uses.
impl fmt::Display for OpCount {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} mul, {} add", self.muls, self.adds)?;
        let others = [
            (self.divs, "div"),
            (self.negs, "neg"),
            (self.trig, "trig"),
            (self.sqrts, "sqrt"),
            (self.atan2s, "atan2"),
            (self.other, "abs/min/max/compare"),
        ];
        for (n, what) in others {
            if n > 0 {
                write!(f, ", {n} {what}")?;
            }
        }
        Ok(())
    }
}
