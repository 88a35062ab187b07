//! One infix printer for the emitters of other languages (C, NumPy, SymPy): the structure of an expression
//! (signs, products, parentheses by precedence) is shared; what differs between languages (numbers, names,
//! function calls) is a [`Syntax`], a table of choices each tested in one line.
//!
//! The printer reads a [`Program`](crate::sym::Program)'s expressions: `Expr::Var(i)` is a binding, written as its
//! name, as its folded constant, or inlined (see [`Bindings`]).

use crate::sym::{Angle, Expr, Func, Q};

/// Binding strength of a printed expression: a child binding more loosely than its context needs parentheses.
/// C and Python agree on it: unary minus binds tighter than `*` and `/`, which bind tighter than `+` and `-`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Prec {
    /// `a + b`, `a - b`.
    Sum,
    /// `a * b`, `a / b`.
    Product,
    /// `-a`.
    Unary,
    /// A name, a number, a call, anything in parentheses.
    Atom,
}

/// What one target language writes differently.
pub trait Syntax {
    /// A finite, non-negative constant (the printer adds the sign).
    fn number(&self, v: f64) -> String;
    /// An exact rational constant, non-negative; by default its value as [`Syntax::number`].
    fn rational(&self, q: &Q) -> String {
        self.number(q.to_f64())
    }
    /// A symbol (an input or parameter), such as `q1` or `a2`.
    fn symbol(&self, name: &str) -> String;
    /// A call of `f` on printed arguments, as an atom (`ge` included: `1` when `a >= b`, else `0`).
    fn call(&self, f: Func, args: &[String]) -> String;
    /// `a >= b` (`Func::Ge`) or `a > b` (`Func::Gt`) as the condition of a [`Syntax::select`]; by default its
    /// value as a number, 1 or 0 ([`Syntax::call`]), for a language with no boolean of its own.
    fn comparison(&self, f: Func, args: &[String]) -> String {
        self.call(f, args)
    }
    /// `select(c, a, b)`: `a` where the condition holds, else `b`; by default the call of `select` on the
    /// condition as printed.
    fn select(&self, condition: &Condition, a: &str, b: &str) -> String {
        self.call(Func::Select, &[condition.text().to_string(), a.to_string(), b.to_string()])
    }
    /// `c23` or `s1`: a trig atom of a closed form (programs have none: they bind every sine and cosine).
    ///
    /// # Errors
    /// When the language prints programs only.
    fn trig_atom(&self, f: Func, a: &Angle) -> Result<String, String> {
        let _ = a;
        Err(format!("a `{}` atom outside a program's bindings", f.name()))
    }
    /// Whether constants are folded to numbers ([`Syntax::number`]) or kept exact (SymPy).
    fn folds_constants(&self) -> bool {
        true
    }
    /// The product operator: `*`, or MATLAB's element-wise `.*` (so that functions take batches).
    fn times(&self) -> &'static str {
        "*"
    }
    /// The quotient operator: `/`, or MATLAB's element-wise `./`.
    fn over(&self) -> &'static str {
        "/"
    }
}

/// The condition of a `select` as printed: a comparison written by [`Syntax::comparison`], or a flag's value (1
/// or 0: a bound comparison, or any other expression).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Condition {
    /// `a >= b` or `a > b`, in the language's form for a condition.
    Comparison(String),
    /// A number that is 1 where the condition holds, 0 elsewhere.
    Flag(String),
}

impl Condition {
    /// The printed condition, whichever kind.
    #[must_use]
    pub fn text(&self) -> &str {
        match self {
            Condition::Comparison(s) | Condition::Flag(s) => s,
        }
    }
}

/// How the printer writes `Expr::Var(i)`: the binding's name, its value when constant, or (for a cheap
/// binding such as `-s1`) the expression itself.
#[derive(Clone, Debug, Default)]
pub struct Bindings {
    /// The name of each binding (`None` for constants and inlined ones).
    pub names: Vec<Option<String>>,
    /// The value of each constant binding.
    pub consts: Vec<Option<f64>>,
    /// Bindings written at their uses.
    pub inline: Vec<Option<Expr>>,
}

/// The printer: a syntax and the bindings of the program being printed.
pub struct Infix<'a, S: Syntax + ?Sized> {
    /// The target language.
    pub syntax: &'a S,
    /// The program's bindings.
    pub bindings: &'a Bindings,
}

/// The value of an expression that uses no input: numbers, `pi`, angle constants, folded bindings.
#[must_use]
pub fn constant_value(e: &Expr, consts: &[Option<f64>]) -> Option<f64> {
    let mut constant = true;
    e.visit(&mut |x| match x {
        Expr::Sym(n) => constant &= n.as_str() == "pi",
        Expr::Var(i) => constant &= consts.get(*i).copied().flatten().is_some(),
        Expr::Cos(a) | Expr::Sin(a) => constant &= a.terms().iter().all(|(n, _)| n.as_str() == "pi"),
        _ => {}
    });
    if !constant {
        return None;
    }
    let vars: Vec<f64> = consts.iter().map(|c| c.unwrap_or(f64::NAN)).collect();
    e.eval(&|_| None, &vars).ok()
}

impl<S: Syntax + ?Sized> Infix<'_, S> {
    fn value(&self, e: &Expr) -> Option<f64> {
        if self.syntax.folds_constants() {
            constant_value(e, &self.bindings.consts)
        } else {
            None
        }
    }

    fn number(&self, v: f64) -> Result<(String, Prec), String> {
        if !v.is_finite() {
            return Err(format!("a constant of the generated code is not finite ({v})"));
        }
        let text = self.syntax.number(v.abs());
        Ok(if v < 0.0 { (format!("-{text}"), Prec::Unary) } else { (text, Prec::Atom) })
    }

    /// `e`, in parentheses when it binds more loosely than `min`.
    ///
    /// # Errors
    /// A binding without a name, a constant that is not finite, a trig atom the language cannot write.
    pub fn at(&self, e: &Expr, min: Prec) -> Result<String, String> {
        let (t, p) = self.emit(e)?;
        Ok(if p < min { format!("({t})") } else { t })
    }

    /// `(negated, body)` of a term of a sum.
    fn split_sign(&self, e: &Expr) -> (bool, Expr) {
        match e {
            Expr::Neg(x) => (true, (**x).clone()),
            Expr::Num(q) if q.is_negative() => (true, Expr::Num(-q.clone())),
            Expr::Mul(fs) if matches!(fs.first(), Some(Expr::Num(q)) if q.is_negative()) => {
                let Some(Expr::Num(q)) = fs.first() else { unreachable!() };
                let mut fs = fs.clone();
                fs[0] = Expr::Num(-q.clone());
                let fs = if matches!(&fs[0], Expr::Num(q) if q.is_one()) { fs[1..].to_vec() } else { fs };
                (true, if fs.len() == 1 { fs[0].clone() } else { Expr::Mul(fs) })
            }
            Expr::Var(i) => match self.bindings.inline.get(*i).cloned().flatten() {
                Some(Expr::Neg(x)) => (true, *x),
                _ => match self.value(e) {
                    Some(v) if v < 0.0 => (true, Expr::Num(Q::from_f64(-v).unwrap_or_else(Q::zero))),
                    _ => (false, e.clone()),
                },
            },
            _ => (false, e.clone()),
        }
    }

    fn emit(&self, e: &Expr) -> Result<(String, Prec), String> {
        if let Some(v) = self.value(e) {
            return self.number(v);
        }
        Ok(match e {
            Expr::Num(q) if self.syntax.folds_constants() => return self.number(q.to_f64()),
            Expr::Num(q) => {
                let text = self.syntax.rational(&q.abs());
                // the syntax writes a rational as a call or a literal: an atom
                if q.is_negative() {
                    (format!("-{text}"), Prec::Unary)
                } else {
                    (text, Prec::Atom)
                }
            }
            Expr::Sym(n) => (self.syntax.symbol(n.as_str()), Prec::Atom),
            Expr::Var(i) => {
                let b = self.bindings;
                match (b.inline.get(*i).cloned().flatten(), b.names.get(*i).cloned().flatten()) {
                    (Some(e), _) => return self.emit(&e),
                    (None, Some(name)) => (name, Prec::Atom),
                    (None, None) => return Err(format!("program variable t{i} has no binding")),
                }
            }
            Expr::Add(ts) => {
                let acc = super::sum::write_sum(
                    ts,
                    |t| self.split_sign(t),
                    |neg, body| if neg { Ok(self.negated(body)?.0) } else { self.at(body, Prec::Sum) },
                    |a, neg, body| Ok(format!("{a} {} {}", if neg { '-' } else { '+' }, self.at(body, Prec::Product)?)),
                )?;
                match acc {
                    Some(a) => (a, Prec::Sum),
                    None => return self.number(0.0),
                }
            }
            Expr::Mul(fs) => (self.product(fs)?, Prec::Product),
            Expr::Neg(x) => self.negated(x)?,
            Expr::Pow(b, k) => {
                let base = self.at(b, Prec::Atom)?;
                let n = k.unsigned_abs() as usize;
                let (times, over) = (self.syntax.times(), self.syntax.over());
                let repeated = vec![base.clone(); n.max(1)].join(&format!(" {times} "));
                match (*k, n) {
                    (0, _) => return self.number(1.0),
                    (k, 1) if k > 0 => return self.emit(b),
                    (k, _) if k > 0 => (repeated, Prec::Product),
                    (_, 1) => (format!("{} {over} {base}", self.syntax.number(1.0)), Prec::Product),
                    _ => (format!("{} {over} ({repeated})", self.syntax.number(1.0)), Prec::Product),
                }
            }
            Expr::Div(a, b) => {
                let (a, b) = (self.at(a, Prec::Product)?, self.at(b, Prec::Unary)?);
                (format!("{a} {} {b}", self.syntax.over()), Prec::Product)
            }
            Expr::Call(Func::Select, args) if args.len() == 3 => {
                let condition = match &args[0] {
                    Expr::Call(g @ (Func::Ge | Func::Gt), xs) => {
                        Condition::Comparison(self.syntax.comparison(*g, &self.each(xs)?))
                    }
                    c => Condition::Flag(self.at(c, Prec::Sum)?),
                };
                let (a, b) = (self.at(&args[1], Prec::Sum)?, self.at(&args[2], Prec::Sum)?);
                (self.syntax.select(&condition, &a, &b), Prec::Atom)
            }
            Expr::Call(f, args) => (self.syntax.call(*f, &self.each(args)?), Prec::Atom),
            Expr::Cos(a) => (self.syntax.trig_atom(Func::Cos, a)?, Prec::Atom),
            Expr::Sin(a) => (self.syntax.trig_atom(Func::Sin, a)?, Prec::Atom),
        })
    }

    /// The arguments of a call, each printed whole.
    fn each(&self, args: &[Expr]) -> Result<Vec<String>, String> {
        args.iter().map(|a| self.at(a, Prec::Sum)).collect()
    }

    fn product(&self, fs: &[Expr]) -> Result<String, String> {
        let mut acc = self.at(&fs[0], Prec::Product)?;
        for f in &fs[1..] {
            // `a * -b` is valid C and Python; a fraction in the middle of a product needs its parentheses
            let f = self.at(f, Prec::Unary)?;
            acc = format!("{acc} {} {f}", self.syntax.times());
        }
        Ok(acc)
    }

    fn negated(&self, e: &Expr) -> Result<(String, Prec), String> {
        if let Some(v) = self.value(e) {
            return self.number(-v);
        }
        if let Expr::Mul(fs) = e {
            // -(a*b) is written -a * b: negation is exact, so the value is the same
            let (first, p) = self.negated(&fs[0])?;
            let first = if p < Prec::Unary { format!("({first})") } else { first };
            let rest = if fs.len() > 1 {
                format!(" {} {}", self.syntax.times(), self.product_tail(&fs[1..])?)
            } else {
                String::new()
            };
            return Ok((format!("{first}{rest}"), Prec::Product));
        }
        Ok((format!("-{}", self.at(e, Prec::Atom)?), Prec::Unary))
    }

    fn product_tail(&self, fs: &[Expr]) -> Result<String, String> {
        let parts: Vec<String> = fs.iter().map(|f| self.at(f, Prec::Unary)).collect::<Result<_, _>>()?;
        Ok(parts.join(&format!(" {} ", self.syntax.times())))
    }
}

/// A C or Python name for a binding (`c1`, `s23`, `t17`) that clashes with none in `taken`.
#[must_use]
pub fn fresh_name(guess: String, taken: &mut std::collections::BTreeSet<String>) -> String {
    let mut g = guess;
    while taken.contains(&g) {
        g.push('_');
    }
    taken.insert(g.clone());
    g
}

/// The names of a program's bindings for an emitter: `c1`/`s1` for `cos q1`/`sin q1`, `t{i}` otherwise
/// (avoiding `taken`); `None` for constants.
#[must_use]
pub fn binding_names(
    lets: &[Expr],
    consts: &[Option<f64>],
    taken: &mut std::collections::BTreeSet<String>,
) -> Vec<Option<String>> {
    lets.iter()
        .enumerate()
        .map(|(i, l)| {
            if consts[i].is_some() {
                return None;
            }
            let guess = match l {
                Expr::Call(f @ (Func::Cos | Func::Sin), args) => match &args[0] {
                    Expr::Sym(n) => n.joint_index().map(|k| format!("{}{k}", if *f == Func::Cos { 'c' } else { 's' })),
                    _ => None,
                },
                _ => None,
            };
            Some(fresh_name(guess.unwrap_or_else(|| format!("t{i}")), taken))
        })
        .collect()
}

/// The names a kernel's bindings must not take: its inputs, the parameters, its arguments (each as `spell`
/// writes it) and the language's `reserved` words.
#[must_use]
pub fn taken_names(
    kernel: &crate::emit::module::Kernel,
    params: &[crate::sym::Name],
    spell: &dyn Fn(&str) -> String,
    reserved: &[&str],
) -> std::collections::BTreeSet<String> {
    let program = &kernel.program;
    let mut taken: std::collections::BTreeSet<String> =
        program.inputs.iter().chain(params).map(|n| spell(n.as_str())).collect();
    taken.extend(kernel.args.iter().map(|a| spell(&a.name)));
    taken.extend(reserved.iter().map(|s| (*s).to_string()));
    taken
}

/// The bindings of a program for printing: constants folded (when the syntax folds), names given, negated
/// names (`-s1`) inlined.
#[must_use]
pub fn bindings(lets: &[Expr], taken: &mut std::collections::BTreeSet<String>) -> Bindings {
    let mut consts: Vec<Option<f64>> = Vec::with_capacity(lets.len());
    for l in lets {
        let c = constant_value(l, &consts);
        consts.push(c);
    }
    let names = binding_names(lets, &consts, taken);
    let inline = lets
        .iter()
        .map(|l| match l {
            Expr::Neg(x) if matches!(**x, Expr::Var(_) | Expr::Sym(_)) => Some(l.clone()),
            _ => None,
        })
        .collect();
    Bindings { names, consts, inline }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sym::parse;

    struct Plain;
    impl Syntax for Plain {
        fn number(&self, v: f64) -> String {
            format!("{v:?}")
        }
        fn symbol(&self, name: &str) -> String {
            name.to_string()
        }
        fn call(&self, f: Func, args: &[String]) -> String {
            format!("{}({})", f.name(), args.join(", "))
        }
    }

    fn show(e: &str) -> String {
        let b = Bindings::default();
        Infix { syntax: &Plain, bindings: &b }.at(&parse(e).unwrap(), Prec::Sum).unwrap()
    }

    #[test]
    fn parentheses_only_where_needed() {
        assert_eq!(show("a*(b + c)"), "a * (b + c)");
        assert_eq!(show("a - (b - c)"), "a - (b - c)");
        assert_eq!(show("-a*b + c"), "-a * b + c");
        assert_eq!(show("a/(b*c)"), "a / (b * c)");
        assert_eq!(show("x^3"), "x * x * x");
        assert_eq!(show("x^-2"), "1.0 / (x * x)");
        assert_eq!(show("-(a + b)"), "-(a + b)");
        assert_eq!(show("2*pi"), "6.283185307179586");
        assert_eq!(show("sqrt(a + b) - 3*c"), "sqrt(a + b) - 3.0 * c");
    }
}
