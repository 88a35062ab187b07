//! Derivatives of a straight-line program by forward mode: each binding `t_i` is followed by its partial
//! derivatives `dt_i/dx_k` (those not identically zero), written with the same bindings, so the derivative
//! program costs a small multiple of the program itself (what model-predictive control linearises around:
//! `d tau / d q` and `d tau / d qd` of Newton–Euler, without expanding a closed form).

use super::program::bind;
use super::{Angle, Expr, Func, Name, Output, Program};
use std::collections::HashMap;

/// `d e / d x` where `d(Var(i))` is the derivative of binding `i` (zero when `None`), `d(Sym(x))` is 1, and
/// `existing` finds a binding already equal to an expression (the `sin` beside a `cos`).
fn derivative(e: &Expr, x: Name, d: &dyn Fn(usize) -> Option<Expr>, existing: &dyn Fn(&Expr) -> Expr) -> Expr {
    let zero = || Expr::int(0);
    let angle_rate = |a: &Angle| a.terms().iter().find(|(n, _)| *n == x).map_or(0, |(_, k)| *k);
    match e {
        Expr::Num(_) => zero(),
        Expr::Sym(n) => Expr::int(i64::from(*n == x)),
        Expr::Var(i) => d(*i).unwrap_or_else(zero),
        Expr::Cos(a) => match angle_rate(a) {
            0 => zero(),
            k => Expr::mul(vec![Expr::int(-k), existing(&Expr::Sin(a.clone()))]),
        },
        Expr::Sin(a) => match angle_rate(a) {
            0 => zero(),
            k => Expr::mul(vec![Expr::int(k), existing(&Expr::Cos(a.clone()))]),
        },
        Expr::Add(ts) => Expr::add(ts.iter().map(|t| derivative(t, x, d, existing)).collect()),
        Expr::Neg(inner) => Expr::neg(derivative(inner, x, d, existing)),
        Expr::Mul(fs) => {
            // the product rule, one term per factor that varies
            let mut terms = Vec::new();
            for (i, f) in fs.iter().enumerate() {
                let df = derivative(f, x, d, existing);
                if df.is_zero() {
                    continue;
                }
                let mut factors: Vec<Expr> =
                    fs.iter().enumerate().filter(|(j, _)| *j != i).map(|(_, g)| g.clone()).collect();
                factors.push(df);
                terms.push(Expr::mul(factors));
            }
            Expr::add(terms)
        }
        Expr::Pow(base, k) => {
            let db = derivative(base, x, d, existing);
            if db.is_zero() {
                return zero();
            }
            Expr::mul(vec![Expr::int(i64::from(*k)), Expr::pow((**base).clone(), k - 1), db])
        }
        Expr::Div(a, b) => {
            let (da, db) = (derivative(a, x, d, existing), derivative(b, x, d, existing));
            let first = if da.is_zero() { zero() } else { Expr::div(da, (**b).clone()) };
            if db.is_zero() {
                return first;
            }
            // (a/b)' = a'/b - a b' / b^2
            let second = Expr::div(Expr::mul(vec![(**a).clone(), db]), Expr::pow((**b).clone(), 2));
            Expr::sub(first, second)
        }
        Expr::Call(f, args) => {
            let dargs: Vec<Expr> = args.iter().map(|a| derivative(a, x, d, existing)).collect();
            if dargs.iter().all(Expr::is_zero) {
                return zero();
            }
            let arg = |i: usize| args[i].clone();
            match f {
                Func::Cos => {
                    Expr::mul(vec![Expr::int(-1), existing(&Expr::call(Func::Sin, vec![arg(0)])), dargs[0].clone()])
                }
                Func::Sin => Expr::mul(vec![existing(&Expr::call(Func::Cos, vec![arg(0)])), dargs[0].clone()]),
                Func::Sqrt => Expr::div(dargs[0].clone(), Expr::mul(vec![Expr::int(2), existing(e)])),
                Func::Atan2 => {
                    // d atan2(y, x) = (x dy - y dx) / (x^2 + y^2)
                    let (y, xx) = (arg(0), arg(1));
                    let num = Expr::sub(
                        Expr::mul(vec![xx.clone(), dargs[0].clone()]),
                        Expr::mul(vec![y.clone(), dargs[1].clone()]),
                    );
                    Expr::div(num, Expr::add(vec![Expr::pow(xx, 2), Expr::pow(y, 2)]))
                }
                // piecewise: the derivative of the branch taken, itself branch-free
                Func::Abs => Expr::mul(vec![
                    Expr::sub(
                        Expr::mul(vec![Expr::int(2), Expr::call(Func::Ge, vec![arg(0), Expr::int(0)])]),
                        Expr::int(1),
                    ),
                    dargs[0].clone(),
                ]),
                Func::Max | Func::Min => {
                    let first = Expr::call(Func::Ge, vec![arg(0), arg(1)]);
                    let first = if *f == Func::Max { first } else { Expr::sub(Expr::int(1), first) };
                    Expr::add(vec![
                        Expr::mul(vec![first.clone(), dargs[0].clone()]),
                        Expr::mul(vec![Expr::sub(Expr::int(1), first), dargs[1].clone()]),
                    ])
                }
                Func::Ge | Func::Gt => zero(),
                // the derivative of the arm chosen (the flag is constant where it is differentiable)
                Func::Select => Expr::call(Func::Select, vec![arg(0), dargs[1].clone(), dargs[2].clone()]),
            }
        }
    }
}

impl Program {
    /// The program with, after its outputs, the partial derivative of each output by each of `wrt` (named by
    /// `name(output, variable)`), in the order output by output, variable by variable. Exact (the derivative of
    /// the very program, not of a fit), and without expanding anything: each binding gains at most one binding
    /// per variable it depends on.
    ///
    /// # Example
    /// ```
    /// use kingen::sym::{parse, Name, Program};
    /// let x = Name::new("x").unwrap();
    /// let p = Program::build(vec![x], vec![("f".into(), parse("x^3 + cos(x)").unwrap())]);
    /// let d = p.with_derivatives(&[x], &|o, v| format!("d{o}_d{v}"));
    /// let v = d.eval(&|_| Some(0.5)).unwrap();
    /// assert!((v[1] - (3.0 * 0.25 - 0.5f64.sin())).abs() < 1e-15);
    /// assert_eq!(d.outputs[1].name, "df_dx");
    /// ```
    #[must_use]
    pub fn with_derivatives(&self, wrt: &[Name], name: &dyn Fn(&str, Name) -> String) -> Program {
        // the bindings stay where they are; their derivatives follow them all, in the same order, so that each
        // refers only to bindings and to derivatives before it (and the `sin` beside every `cos` is found)
        let mut lets: Vec<Expr> = self.lets.clone();
        let found: HashMap<&Expr, usize> = self.lets.iter().enumerate().map(|(i, l)| (l, i)).collect();
        let existing = |e: &Expr| found.get(e).map_or_else(|| e.clone(), |i| Expr::Var(*i));
        // derivs[i][k]: d(binding i)/d(wrt[k]), None when identically zero
        let mut derivs: Vec<Vec<Option<Expr>>> = Vec::with_capacity(self.lets.len());
        for l in &self.lets {
            let mut mine = Vec::with_capacity(wrt.len());
            for (k, x) in wrt.iter().enumerate() {
                let d = derivative(l, *x, &|j| derivs[j][k].clone(), &existing);
                mine.push((!d.is_zero()).then(|| bind(&mut lets, d)));
            }
            derivs.push(mine);
        }
        let mut outputs = self.outputs.clone();
        for o in &self.outputs {
            for (k, x) in wrt.iter().enumerate() {
                let d = derivative(&o.expr, *x, &|j| derivs[j][k].clone(), &existing);
                outputs.push(Output { name: name(&o.name, *x), expr: d });
            }
        }
        let mut p = Program { inputs: self.inputs.clone(), lets, outputs };
        p.drop_unused();
        p
    }
}
