//! The general expression layer: trees with division, roots and `atan2`, for what the canonical algebra cannot
//! hold (inverse kinematics) and for presenting results (factored forms, `c23` atoms).

use super::{Name, TrigPoly, Q};
use std::cmp::Ordering;

/// An integer combination of angle names, such as `q2 + q3` or `q2 - q4`; terms in natural name order, no zero
/// coefficients.
#[derive(Clone, PartialEq, Eq, Hash, Debug)]
pub struct Angle(Vec<(Name, i64)>);

impl Angle {
    /// A single angle.
    #[must_use]
    pub fn single(n: Name) -> Angle {
        Angle(vec![(n, 1)])
    }
    /// Builds an angle from terms in any order, merging repeats and dropping zeros.
    #[must_use]
    pub fn from_terms(mut terms: Vec<(Name, i64)>) -> Angle {
        terms.sort_by(|a, b| a.0.natural_cmp(&b.0));
        let mut out: Vec<(Name, i64)> = Vec::new();
        for (n, k) in terms {
            match out.last_mut() {
                Some((m, j)) if *m == n => *j += k,
                _ => out.push((n, k)),
            }
        }
        out.retain(|(_, k)| *k != 0);
        Angle(out)
    }
    /// The terms.
    #[must_use]
    pub fn terms(&self) -> &[(Name, i64)] {
        &self.0
    }
    /// `self + k * other`.
    #[must_use]
    pub fn plus(&self, other: &Angle, k: i64) -> Angle {
        let mut t = self.0.clone();
        t.extend(other.0.iter().map(|(n, j)| (*n, j * k)));
        Angle::from_terms(t)
    }
    /// True when the first coefficient is negative (so `cos(-x) = cos x`, `sin(-x) = -sin x` can normalise it).
    #[must_use]
    pub fn is_negative(&self) -> bool {
        self.0.first().is_some_and(|(_, k)| *k < 0)
    }
    /// `-self`.
    #[must_use]
    pub fn negated(&self) -> Angle {
        Angle(self.0.iter().map(|(n, k)| (*n, -k)).collect())
    }
    /// True when the two angles share no name.
    #[must_use]
    pub fn disjoint(&self, other: &Angle) -> bool {
        self.0.iter().all(|(n, _)| other.0.iter().all(|(m, _)| m != n))
    }
    /// The joint indices when every term is `+q_i` (so it prints in the seed notation `c23`).
    #[must_use]
    pub fn joint_digits(&self) -> Option<String> {
        let mut s = String::new();
        for (n, k) in &self.0 {
            let i = n.joint_index()?;
            if *k != 1 || i > 9 {
                return None;
            }
            s.push_str(&i.to_string());
        }
        Some(s)
    }
    /// The angle as a canonical polynomial (`sum k_j x_j`).
    #[must_use]
    pub fn to_trig(&self) -> TrigPoly {
        self.0.iter().fold(TrigPoly::zero(), |acc, (n, k)| &acc + &TrigPoly::sym(*n).scale(&Q::from(*k)))
    }
    /// Compares in reading order: by the names' natural order, then the coefficients.
    #[must_use]
    pub fn natural_cmp(&self, other: &Angle) -> Ordering {
        for (a, b) in self.0.iter().zip(&other.0) {
            let c = a.0.natural_cmp(&b.0).then(b.1.cmp(&a.1));
            if c != Ordering::Equal {
                return c;
            }
        }
        self.0.len().cmp(&other.0.len())
    }
}

/// A function of the general layer.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug, PartialOrd, Ord)]
pub enum Func {
    /// Cosine of any expression.
    Cos,
    /// Sine of any expression.
    Sin,
    /// Square root.
    Sqrt,
    /// Two-argument arctangent `atan2(y, x)`.
    Atan2,
    /// Absolute value.
    Abs,
    /// The larger of two values, `max(a, b)` (clamps a radicand: `sqrt(max(0, x))`).
    Max,
    /// The smaller of two values, `min(a, b)`.
    Min,
    /// The step `ge(a, b)`: 1 when `a >= b`, else 0 (a branch-free flag; products of flags are their `and`).
    Ge,
    /// The strict step `gt(a, b)`: 1 when `a > b`, else 0 (Coulomb friction's `[qd > 0]`).
    Gt,
    /// The choice `select(c, a, b)`: `a` where the flag `c` (a step or a product of steps) is 1, else `b`; a
    /// program's Coulomb friction picks its torque so instead of weighting the steps (no multiplication).
    Select,
}

impl Func {
    /// The name in the text notation.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Func::Cos => "cos",
            Func::Sin => "sin",
            Func::Sqrt => "sqrt",
            Func::Atan2 => "atan2",
            Func::Abs => "abs",
            Func::Max => "max",
            Func::Min => "min",
            Func::Ge => "ge",
            Func::Gt => "gt",
            Func::Select => "select",
        }
    }
    /// How many arguments it takes.
    #[must_use]
    pub fn arity(self) -> usize {
        match self {
            Func::Atan2 | Func::Max | Func::Min | Func::Ge | Func::Gt => 2,
            Func::Cos | Func::Sin | Func::Sqrt | Func::Abs => 1,
            Func::Select => 3,
        }
    }
}

/// An expression tree.
#[derive(Clone, PartialEq, Eq, Hash, Debug)]
pub enum Expr {
    /// An exact number.
    Num(Q),
    /// A symbol.
    Sym(Name),
    /// `cos` of an angle combination (printed `c23`).
    Cos(Angle),
    /// `sin` of an angle combination (printed `s23`).
    Sin(Angle),
    /// A sum of two or more terms.
    Add(Vec<Expr>),
    /// A product of two or more factors.
    Mul(Vec<Expr>),
    /// Negation.
    Neg(Box<Expr>),
    /// An integer power.
    Pow(Box<Expr>, i32),
    /// A quotient.
    Div(Box<Expr>, Box<Expr>),
    /// A function call.
    Call(Func, Vec<Expr>),
    /// The value of the `i`-th binding of a straight-line program.
    Var(usize),
}

impl Expr {
    /// An integer.
    #[must_use]
    pub fn int(n: i64) -> Expr {
        Expr::Num(Q::from(n))
    }
    /// A symbol by name.
    ///
    /// # Panics
    /// When `s` is not a valid name (a programming error: user text goes through the parser).
    #[must_use]
    pub fn sym(s: &str) -> Expr {
        Expr::Sym(Name::new(s).expect("valid symbol name"))
    }
    /// True for the number zero.
    #[must_use]
    pub fn is_zero(&self) -> bool {
        matches!(self, Expr::Num(q) if q.is_zero())
    }
    /// A flattened sum without zero terms.
    #[must_use]
    pub fn add(terms: Vec<Expr>) -> Expr {
        let mut out = Vec::new();
        let mut constant = Q::zero();
        // a sum's own constant joins the others (`(x + 1.5) + 2` is `x + 3.5`)
        for t in terms.into_iter().flat_map(|t| match t {
            Expr::Add(inner) => inner,
            t => vec![t],
        }) {
            match t {
                Expr::Num(q) => constant = constant + q,
                t => out.push(t),
            }
        }
        if !constant.is_zero() {
            out.push(Expr::Num(constant));
        }
        match out.len() {
            0 => Expr::int(0),
            1 => out.pop().expect("one term"),
            _ => Expr::Add(out),
        }
    }
    /// A flattened product: numbers multiplied together in front, ones dropped, zero absorbing, sign pulled out.
    #[must_use]
    pub fn mul(factors: Vec<Expr>) -> Expr {
        let mut out = Vec::new();
        let mut constant = Q::one();
        let mut stack = factors;
        stack.reverse();
        while let Some(f) = stack.pop() {
            match f {
                Expr::Mul(inner) => stack.extend(inner.into_iter().rev()),
                Expr::Num(q) => constant = constant * q,
                Expr::Neg(inner) => {
                    constant = -constant;
                    stack.push(*inner);
                }
                // a factor (-a - b) is written -(a + b)
                Expr::Add(ts) if ts.iter().all(|t| matches!(t, Expr::Neg(_))) => {
                    constant = -constant;
                    out.push(Expr::Add(ts.into_iter().map(Expr::neg).collect()));
                }
                f => out.push(f),
            }
        }
        if constant.is_zero() {
            return Expr::int(0);
        }
        // x * x -> x^2 (factoring one atom at a time yields repeats)
        let mut merged: Vec<Expr> = Vec::with_capacity(out.len());
        for f in out {
            let (base, k) = match f {
                Expr::Pow(b, k) if k > 0 => (*b, k),
                f => (f, 1),
            };
            match merged.iter_mut().find(|m| matches!(m, Expr::Pow(b, _) if **b == base) || **m == base) {
                Some(Expr::Pow(_, j)) => *j += k,
                Some(m) => *m = Expr::Pow(Box::new(base), 1 + k),
                None => merged.push(if k == 1 { base } else { Expr::Pow(Box::new(base), k) }),
            }
        }
        let mut out = merged;
        let neg = constant.is_negative();
        let c = constant.abs();
        if !c.is_one() || out.is_empty() {
            out.insert(0, Expr::Num(c));
        }
        let body = if out.len() == 1 { out.pop().expect("one factor") } else { Expr::Mul(out) };
        if neg {
            Expr::neg(body)
        } else {
            body
        }
    }
    /// Negation, folding double negations and numbers.
    #[must_use]
    #[allow(clippy::should_implement_trait)]
    pub fn neg(e: Expr) -> Expr {
        match e {
            Expr::Neg(inner) => *inner,
            Expr::Num(q) => Expr::Num(-q),
            e => Expr::Neg(Box::new(e)),
        }
    }
    /// `a - b`.
    #[must_use]
    #[allow(clippy::should_implement_trait)]
    pub fn sub(a: Expr, b: Expr) -> Expr {
        Expr::add(vec![a, Expr::neg(b)])
    }
    /// `a / b`.
    #[must_use]
    #[allow(clippy::should_implement_trait)]
    pub fn div(a: Expr, b: Expr) -> Expr {
        Expr::Div(Box::new(a), Box::new(b))
    }
    /// `base ^ e`.
    #[must_use]
    pub fn pow(base: Expr, e: i32) -> Expr {
        match (e, base) {
            (0, _) => Expr::int(1),
            (1, base) => base,
            // (-x)^k: the sign comes out (and goes for even k), so that no negation is evaluated twice
            (_, Expr::Neg(x)) if e % 2 == 0 => Expr::Pow(x, e),
            (_, Expr::Neg(x)) => Expr::neg(Expr::Pow(x, e)),
            (_, base) => Expr::Pow(Box::new(base), e),
        }
    }
    /// A function call.
    #[must_use]
    pub fn call(f: Func, args: Vec<Expr>) -> Expr {
        Expr::Call(f, args)
    }

    /// The expression in the canonical algebra, when it is a polynomial in symbols and trig functions of linear
    /// angles (division only by non-zero constants).
    ///
    /// # Errors
    /// A message saying which part is outside the canonical algebra.
    pub fn to_trig(&self) -> Result<TrigPoly, String> {
        Ok(match self {
            Expr::Num(q) => TrigPoly::constant(q.clone()),
            Expr::Sym(n) => TrigPoly::sym(*n),
            Expr::Cos(a) => TrigPoly::cos_sin_of(&a.to_trig())?.0,
            Expr::Sin(a) => TrigPoly::cos_sin_of(&a.to_trig())?.1,
            Expr::Add(ts) => ts.iter().try_fold(TrigPoly::zero(), |acc, t| Ok::<_, String>(&acc + &t.to_trig()?))?,
            Expr::Mul(fs) => fs.iter().try_fold(TrigPoly::one(), |acc, f| Ok::<_, String>(&acc * &f.to_trig()?))?,
            Expr::Neg(e) => -e.to_trig()?,
            Expr::Pow(b, e) if *e >= 0 => b.to_trig()?.pow(e.unsigned_abs()),
            Expr::Pow(b, e) => match b.to_trig()?.as_constant() {
                Some(c) if !c.is_zero() => TrigPoly::constant(c.pow(*e)),
                _ => return Err(format!("a negative power of a non-constant ({})", super::text(b))),
            },
            Expr::Div(a, b) => match b.to_trig()?.as_constant() {
                Some(c) if !c.is_zero() => a.to_trig()?.scale(&(Q::one() / c)),
                Some(_) => return Err("division by zero".into()),
                None => return Err(format!("division by a non-constant ({})", super::text(b))),
            },
            Expr::Call(Func::Cos, args) => TrigPoly::cos_sin_of(&args[0].to_trig()?)?.0,
            Expr::Call(Func::Sin, args) => TrigPoly::cos_sin_of(&args[0].to_trig()?)?.1,
            Expr::Call(f, _) => return Err(format!("{} is not a polynomial function", f.name())),
            Expr::Var(i) => return Err(format!("a program variable (t{i})")),
        })
    }

    /// Numeric value; `vars` gives the values of program variables.
    ///
    /// # Errors
    /// The first symbol without a value.
    pub fn eval(&self, values: &dyn Fn(Name) -> Option<f64>, vars: &[f64]) -> Result<f64, Name> {
        let ev = |e: &Expr| e.eval(values, vars);
        let angle = |a: &Angle| -> Result<f64, Name> {
            a.0.iter().try_fold(0.0, |acc, (n, k)| Ok(acc + *k as f64 * super::trig::value_of(*n, values)?))
        };
        Ok(match self {
            Expr::Num(q) => q.to_f64(),
            Expr::Sym(n) => super::trig::value_of(*n, values)?,
            Expr::Cos(a) => angle(a)?.cos(),
            Expr::Sin(a) => angle(a)?.sin(),
            Expr::Add(ts) => ts.iter().try_fold(0.0, |acc, t| Ok(acc + ev(t)?))?,
            Expr::Mul(fs) => fs.iter().try_fold(1.0, |acc, f| Ok(acc * ev(f)?))?,
            Expr::Neg(e) => -ev(e)?,
            Expr::Pow(b, e) => ev(b)?.powi(*e),
            Expr::Div(a, b) => ev(a)? / ev(b)?,
            Expr::Call(f, args) => {
                let x = ev(&args[0])?;
                match f {
                    Func::Cos => x.cos(),
                    Func::Sin => x.sin(),
                    Func::Sqrt => x.sqrt(),
                    Func::Abs => x.abs(),
                    Func::Atan2 => x.atan2(ev(&args[1])?),
                    Func::Max => x.max(ev(&args[1])?),
                    Func::Min => x.min(ev(&args[1])?),
                    Func::Ge => f64::from(u8::from(x >= ev(&args[1])?)),
                    Func::Gt => f64::from(u8::from(x > ev(&args[1])?)),
                    Func::Select => ev(&args[if x == 0.0 { 2 } else { 1 }])?,
                }
            }
            Expr::Var(i) => vars[*i],
        })
    }

    /// Visits every sub-expression, children first.
    pub fn visit(&self, f: &mut dyn FnMut(&Expr)) {
        for c in self.children() {
            c.visit(f);
        }
        f(self);
    }

    /// The expression with the symbols `f` gives a value for replaced (through the smart constructors); an angle
    /// atom that mentions a replaced symbol becomes a `cos`/`sin` call of the sum.
    #[must_use]
    pub fn substitute(&self, f: &dyn Fn(Name) -> Option<Expr>) -> Expr {
        let map = |x: &Expr| x.substitute(f);
        let angle = |func: Func, a: &Angle| {
            if a.terms().iter().all(|(n, _)| f(*n).is_none()) {
                return self.clone();
            }
            let sum = Expr::add(
                a.terms().iter().map(|(n, k)| Expr::mul(vec![Expr::int(*k), f(*n).unwrap_or(Expr::Sym(*n))])).collect(),
            );
            Expr::call(func, vec![sum])
        };
        match self {
            Expr::Sym(n) => f(*n).unwrap_or_else(|| self.clone()),
            Expr::Cos(a) => angle(Func::Cos, a),
            Expr::Sin(a) => angle(Func::Sin, a),
            Expr::Add(xs) => Expr::add(xs.iter().map(map).collect()),
            Expr::Mul(xs) => Expr::mul(xs.iter().map(map).collect()),
            Expr::Call(g, xs) => Expr::call(*g, xs.iter().map(map).collect()),
            Expr::Neg(x) => Expr::neg(map(x)),
            Expr::Pow(x, k) => Expr::pow(map(x), *k),
            Expr::Div(a, b) => Expr::div(map(a), map(b)),
            leaf => leaf.clone(),
        }
    }

    /// The direct children, in order (none for a leaf).
    #[must_use]
    pub fn children(&self) -> Vec<&Expr> {
        match self {
            Expr::Add(xs) | Expr::Mul(xs) | Expr::Call(_, xs) => xs.iter().collect(),
            Expr::Neg(x) | Expr::Pow(x, _) => vec![&**x],
            Expr::Div(a, b) => vec![&**a, &**b],
            Expr::Num(_) | Expr::Sym(_) | Expr::Var(_) | Expr::Cos(_) | Expr::Sin(_) => Vec::new(),
        }
    }

    /// The same node with `f` applied to each direct child, rebuilt as it is (no simplification): the one
    /// structural traversal that rewrites build on.
    #[must_use]
    pub fn map_children(&self, f: &dyn Fn(&Expr) -> Expr) -> Expr {
        let map = |xs: &[Expr]| xs.iter().map(f).collect::<Vec<_>>();
        match self {
            Expr::Add(xs) => Expr::Add(map(xs)),
            Expr::Mul(xs) => Expr::Mul(map(xs)),
            Expr::Call(g, xs) => Expr::Call(*g, map(xs)),
            Expr::Neg(x) => Expr::Neg(Box::new(f(x))),
            Expr::Pow(x, k) => Expr::Pow(Box::new(f(x)), *k),
            Expr::Div(a, b) => Expr::Div(Box::new(f(a)), Box::new(f(b))),
            leaf => leaf.clone(),
        }
    }

    /// The expression with every program variable `Var(i)` replaced by `f(i)` (through the smart constructors,
    /// so the result is simplified as if built directly).
    #[must_use]
    pub fn map_vars(&self, f: &dyn Fn(usize) -> Expr) -> Expr {
        let map = |xs: &[Expr]| xs.iter().map(|x| x.map_vars(f)).collect::<Vec<_>>();
        match self {
            Expr::Var(i) => f(*i),
            Expr::Add(xs) => Expr::add(map(xs)),
            Expr::Mul(xs) => Expr::mul(map(xs)),
            Expr::Call(g, xs) => Expr::Call(*g, map(xs)),
            Expr::Neg(x) => Expr::neg(x.map_vars(f)),
            Expr::Pow(x, k) => Expr::pow(x.map_vars(f), *k),
            Expr::Div(a, b) => Expr::Div(Box::new(a.map_vars(f)), Box::new(b.map_vars(f))),
            leaf => leaf.clone(),
        }
    }
}
