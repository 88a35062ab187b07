//! Printing expressions as text (the seed notation, parseable back) and as LaTeX (lecture-note notation).
//!
//! One printer serves both notations: the structure (signs, parentheses, precedence) is shared and only the
//! leaves and operators differ, so the two can never disagree about what an expression is.

use super::name::MAX_NAME_LEN;
use super::precedence::{decimal, parenthesize, ATOM, POWER, PRODUCT, SUM};
use super::{Angle, Expr, Func, Name, DET_M, Q};

/// Which notation to print in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Notation {
    /// `c1*(a2*c2 + a3*c23) - s1*d2`: one line, `*` for products, parseable by [`crate::sym::parse`].
    Text,
    /// `c_{1} (a_{2} c_{2} + a_{3} c_{23}) - s_{1} d_{2}` for amsmath.
    Latex,
}

/// Which fractions print as decimals.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Decimals {
    /// Measured values (a denominator beyond 8: `0.4318`); `1/2`, `2/5` stay fractions.
    #[default]
    Measured,
    /// Every terminating fraction with a short decimal form (`0.5`, `0.4`): documentation beside generated code,
    /// where the code has the decimal too.
    Short,
}

/// A printer: a notation, how numbers print and the names of program variables.
pub struct Printer<'a> {
    /// The notation.
    pub notation: Notation,
    /// Which fractions print as decimals.
    pub decimals: Decimals,
    /// The printed name of program variable `i`.
    pub var_name: &'a dyn Fn(usize) -> String,
}

fn default_var_name(i: usize) -> String {
    format!("t{i}")
}

/// `e` in the text notation.
#[must_use]
pub fn text(e: &Expr) -> String {
    Printer { notation: Notation::Text, decimals: Decimals::Measured, var_name: &default_var_name }.print(e)
}

/// The text notation, the parser's inverse: `format!("{e}")` is [`text`].
impl std::fmt::Display for Expr {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&text(self))
    }
}

/// `e` in LaTeX.
#[must_use]
pub fn latex(e: &Expr) -> String {
    Printer { notation: Notation::Latex, decimals: Decimals::Measured, var_name: &default_var_name }.print(e)
}

/// [`text`] with every short terminating fraction as a decimal ([`Decimals::Short`]): `0.4*c2`, not `(2/5)*c2`.
#[must_use]
pub fn text_in_decimals(e: &Expr) -> String {
    Printer { notation: Notation::Text, decimals: Decimals::Short, var_name: &default_var_name }.print(e)
}

/// [`latex`] with every short terminating fraction as a decimal ([`Decimals::Short`]).
#[must_use]
pub fn latex_in_decimals(e: &Expr) -> String {
    Printer { notation: Notation::Latex, decimals: Decimals::Short, var_name: &default_var_name }.print(e)
}

/// The signed terms of a constant angle `radians + pi_multiple pi`, each as `(negative, magnitude)`:
/// `0.3 - pi/12` is `[(false, "0.3"), (true, "pi/12")]` (LaTeX `\frac{\pi}{12}`).
fn constant_terms(radians: &Q, pi_multiple: &Q, latex: bool) -> Vec<(bool, String)> {
    let fraction = |numerator: String, d: &num_bigint::BigInt| match (*d == 1.into(), latex) {
        (true, _) => numerator,
        (false, true) => format!("\\frac{{{numerator}}}{{{d}}}"),
        (false, false) => format!("{numerator}/{d}"),
    };
    let mut terms = Vec::new();
    if !radians.is_zero() {
        let magnitude = radians.abs();
        let text = magnitude.decimal_text().unwrap_or_else(|| {
            let (n, d) = magnitude.parts();
            fraction(n.to_string(), &d)
        });
        terms.push((radians.is_negative(), text));
    }
    if !pi_multiple.is_zero() {
        let magnitude = pi_multiple.abs();
        let text = if latex {
            let (n, d) = magnitude.parts();
            let pi = if n == 1.into() { "\\pi".to_string() } else { format!("{n}\\pi") };
            fraction(pi, &d)
        } else {
            super::name::pi_text(&magnitude)
        };
        terms.push((pi_multiple.is_negative(), text));
    }
    terms
}

/// Signed terms joined: `x - y + z`, `-x`, `0` when there are none.
fn join_terms(terms: &[(bool, String)]) -> String {
    let mut out = String::new();
    for (i, (negative, t)) in terms.iter().enumerate() {
        out.push_str(match (i, negative) {
            (0, false) => "",
            (0, true) => "-",
            (_, false) => " + ",
            (_, true) => " - ",
        });
        out.push_str(t);
    }
    if out.is_empty() {
        out.push('0');
    }
    out
}

const GREEK: [&str; 24] = [
    "alpha", "beta", "gamma", "delta", "epsilon", "zeta", "eta", "theta", "iota", "kappa", "lambda", "mu", "nu", "xi",
    "pi", "rho", "sigma", "tau", "upsilon", "phi", "chi", "psi", "omega", "varphi",
];

/// A symbol in LaTeX: `a2 -> a_{2}`, `lc1 -> l_{c1}`, `alpha1 -> \alpha_{1}`, `qd2 -> \dot{q}_{2}`.
#[must_use]
pub fn latex_name(n: &str) -> String {
    if n == DET_M {
        return "\\det M".into();
    }
    for (prefix, accent) in [("qdd", "\\ddot{q}"), ("qd", "\\dot{q}")] {
        if let Some(d) = n.strip_prefix(prefix) {
            if !d.is_empty() && d.bytes().all(|b| b.is_ascii_digit()) {
                return format!("{accent}_{{{d}}}");
            }
        }
    }
    let head_len = n.trim_end_matches(|c: char| c.is_ascii_digit()).len();
    let (head, digits) = n.split_at(head_len);
    let head = head.trim_end_matches('_');
    if let Some(g) = GREEK.iter().find(|g| **g == head) {
        return if digits.is_empty() { format!("\\{g}") } else { format!("\\{g}_{{{digits}}}") };
    }
    if head.len() <= 1 {
        return if digits.is_empty() { head.to_string() } else { format!("{head}_{{{digits}}}") };
    }
    // a word of three letters or more with no index is a name, not a letter with a subscript: yaw, not y_{aw}
    if digits.is_empty() && head.len() >= 3 && head.bytes().all(|b| b.is_ascii_alphabetic()) {
        return format!("\\mathit{{{head}}}");
    }
    let (first, rest) = head.split_at(1);
    format!("{first}_{{{rest}{digits}}}")
}

impl Printer<'_> {
    /// Prints an expression.
    #[must_use]
    pub fn print(&self, e: &Expr) -> String {
        let latex = self.notation == Notation::Latex;
        match e {
            Expr::Num(q) => self.number(q),
            Expr::Sym(n) => self.name(*n),
            Expr::Cos(a) => self.trig("c", "cos", a),
            Expr::Sin(a) => self.trig("s", "sin", a),
            Expr::Var(i) => (self.var_name)(*i),
            Expr::Add(ts) => {
                let mut out = String::new();
                for (i, t) in ts.iter().enumerate() {
                    let (neg, body) = split_sign(t);
                    let body_text = self.paren(&body, SUM + 1);
                    match (i, neg) {
                        (0, false) => out.push_str(&body_text),
                        (0, true) => {
                            out.push('-');
                            out.push_str(&self.paren(&body, PRODUCT));
                        }
                        (_, false) => {
                            out.push_str(" + ");
                            out.push_str(&body_text);
                        }
                        (_, true) => {
                            out.push_str(" - ");
                            out.push_str(&body_text);
                        }
                    }
                }
                out
            }
            Expr::Mul(fs) => {
                let parts: Vec<String> = fs
                    .iter()
                    .map(|f| {
                        // `(2/5)*c2` in text; LaTeX's `\frac{2}{5}` stands as one factor
                        let ctx = if !latex && matches!(f, Expr::Num(q) if !q.is_integer()) { ATOM } else { PRODUCT };
                        self.paren(f, ctx)
                    })
                    .collect();
                if latex {
                    let mut out = String::new();
                    for (i, p) in parts.iter().enumerate() {
                        if i > 0 {
                            let starts_numeric = p.starts_with(|c: char| c.is_ascii_digit());
                            out.push_str(if starts_numeric { " \\cdot " } else { " " });
                        }
                        out.push_str(p);
                    }
                    out
                } else {
                    parts.join("*")
                }
            }
            Expr::Neg(x) => format!("-{}", self.paren(x, PRODUCT)),
            Expr::Pow(b, k) => {
                let base = self.paren(b, ATOM);
                match (latex, *k < 0) {
                    (true, _) => format!("{base}^{{{k}}}"),
                    (false, false) => format!("{base}^{k}"),
                    (false, true) => format!("{base}^({k})"),
                }
            }
            Expr::Div(a, b) => {
                if latex {
                    format!("\\frac{{{}}}{{{}}}", self.print(a), self.print(b))
                } else {
                    format!("{}/{}", self.paren(a, PRODUCT), self.paren(b, POWER))
                }
            }
            Expr::Call(f, args) => {
                let args_text: Vec<String> = args.iter().map(|a| self.print(a)).collect();
                match (latex, f) {
                    (false, _) => format!("{}({})", f.name(), args_text.join(", ")),
                    (true, Func::Sqrt) => format!("\\sqrt{{{}}}", args_text[0]),
                    (true, Func::Abs) => format!("\\left|{}\\right|", args_text[0]),
                    (true, Func::Atan2) => format!("\\operatorname{{atan2}}\\left({}\\right)", args_text.join(", ")),
                    (true, Func::Cos | Func::Sin) => format!("\\{}\\left({}\\right)", f.name(), args_text[0]),
                    (true, Func::Max | Func::Min) => format!("\\{}\\left({}\\right)", f.name(), args_text.join(", ")),
                    (true, Func::Ge) => format!("\\left[{} \\ge {}\\right]", args_text[0], args_text[1]),
                    // `[x < 0]` reads better than `[0 > x]`
                    (true, Func::Gt) if args[0].is_zero() => format!("\\left[{} < 0\\right]", args_text[1]),
                    (true, Func::Gt) => format!("\\left[{} > {}\\right]", args_text[0], args_text[1]),
                    (true, Func::Select) => self.latex_cases(args),
                }
            }
        }
    }

    /// A choice (`select`) in LaTeX, a chain of them as one `cases`: `a` where `x > 0`, `b` where `x < 0`, ...
    fn latex_cases(&self, args: &[Expr]) -> String {
        let mut rows = Vec::new();
        let mut rest = args;
        loop {
            let condition = match &rest[0] {
                Expr::Call(Func::Gt, c) if c[0].is_zero() => format!("{} < 0", self.print(&c[1])),
                Expr::Call(f @ (Func::Gt | Func::Ge), c) => {
                    let op = if *f == Func::Gt { ">" } else { "\\ge" };
                    format!("{} {op} {}", self.print(&c[0]), self.print(&c[1]))
                }
                flag => format!("{} = 1", self.print(flag)),
            };
            rows.push(format!("{} & {condition}", self.print(&rest[1])));
            match &rest[2] {
                Expr::Call(Func::Select, inner) => rest = inner,
                otherwise => {
                    rows.push(format!("{} & \\text{{otherwise}}", self.print(otherwise)));
                    break;
                }
            }
        }
        format!("\\begin{{cases}} {} \\end{{cases}}", rows.join(" \\\\ "))
    }

    /// `e` printed, in parentheses when it binds more loosely than `context` (a short decimal is an atom).
    fn paren(&self, e: &Expr, context: u8) -> String {
        let text = self.print(e);
        match e {
            Expr::Num(q) if !q.is_negative() && self.short_decimal(q).is_some() => text,
            _ => parenthesize(e, context, text, "(", ")"),
        }
    }

    /// A non-integer's decimal form under [`Decimals::Short`], when it is short.
    fn short_decimal(&self, q: &Q) -> Option<String> {
        if self.decimals != Decimals::Short || q.is_integer() {
            return None;
        }
        q.abs().decimal_text().filter(|t| t.len() < MAX_NAME_LEN)?;
        q.decimal_text()
    }

    fn number(&self, q: &Q) -> String {
        if let Some(d) = self.short_decimal(q).or_else(|| decimal(q)) {
            return d;
        }
        if self.notation == Notation::Latex && !q.is_integer() {
            let (n, d) = q.parts();
            let sign = if q.is_negative() { "-" } else { "" };
            return format!("{sign}\\frac{{{}}}{{{d}}}", n.magnitude());
        }
        q.to_string()
    }

    fn name(&self, n: Name) -> String {
        let latex = self.notation == Notation::Latex;
        match n.constant_angle_value() {
            // a constant of two terms stands as one atom: parenthesised
            Some((radians, pi_multiple)) => {
                let terms = constant_terms(&radians, &pi_multiple, latex);
                if terms.len() > 1 {
                    format!("({})", join_terms(&terms))
                } else {
                    join_terms(&terms)
                }
            }
            None if latex => latex_name(n.as_str()),
            None => n.as_str().to_string(),
        }
    }

    fn trig(&self, short: &str, long: &str, a: &Angle) -> String {
        let latex = self.notation == Notation::Latex;
        if let Some(d) = a.joint_digits() {
            return if latex { format!("{short}_{{{d}}}") } else { format!("{short}{d}") };
        }
        // one named angle in LaTeX: the textbooks' c_\alpha, s_{\theta_{3}} (a constant angle keeps \cos)
        if let [(n, 1)] = a.terms() {
            if latex && !n.is_constant_angle() {
                return format!("{short}_{{{}}}", self.name(*n));
            }
        }
        // the constant angles of the sum are one number, written last as its own terms, the way an offset is
        // written: `q2 - 0.3 - pi/4`, never `q2 - 0.3+pi/4`
        let mut terms = Vec::new();
        let (mut radians, mut pi_multiple) = (Q::zero(), Q::zero());
        for (n, k) in a.terms() {
            if let Some((r, m)) = n.constant_angle_value() {
                radians = radians + Q::from(*k) * r;
                pi_multiple = pi_multiple + Q::from(*k) * m;
                continue;
            }
            let mag = k.unsigned_abs();
            let coef = match (mag, latex) {
                (1, _) => String::new(),
                (_, true) => format!("{mag} "),
                (_, false) => format!("{mag}*"),
            };
            terms.push((*k < 0, format!("{coef}{}", self.name(*n))));
        }
        terms.extend(constant_terms(&radians, &pi_multiple, latex));
        let arg = join_terms(&terms);
        if latex {
            format!("\\{long}\\left({arg}\\right)")
        } else {
            format!("{long}({arg})")
        }
    }
}

/// Splits a leading minus off a term: `-x -> (true, x)`, `-3 -> (true, 3)`.
fn split_sign(e: &Expr) -> (bool, Expr) {
    match e {
        Expr::Neg(x) => (true, (**x).clone()),
        Expr::Num(q) if q.is_negative() => (true, Expr::Num(-q.clone())),
        _ => (false, e.clone()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn constant_angles_print_by_value_and_read_back() {
        let c = Name::constant_angle(Q::new(3, 10), Q::new(1, 4));
        let d = Name::constant_angle(Q::zero(), Q::new(1, 12));
        let q2 = Name::joint(2);
        for (terms, text_form, latex_form) in [
            (vec![(c, 1), (q2, 1)], "cos(q2 + 0.3 + pi/4)", "\\cos\\left(q_{2} + 0.3 + \\frac{\\pi}{4}\\right)"),
            // a negated constant of two terms distributes its sign: never `q2 - 0.3+pi/4`
            (vec![(q2, 1), (c, -1)], "cos(q2 - 0.3 - pi/4)", "\\cos\\left(q_{2} - 0.3 - \\frac{\\pi}{4}\\right)"),
            (
                vec![(c, 2), (d, -1), (q2, -1)],
                "cos(-q2 + 0.6 + 5*pi/12)",
                "\\cos\\left(-q_{2} + 0.6 + \\frac{5\\pi}{12}\\right)",
            ),
            (vec![(d, 1)], "cos(pi/12)", "\\cos\\left(\\frac{\\pi}{12}\\right)"),
        ] {
            let e = Expr::Cos(Angle::from_terms(terms));
            assert_eq!(text(&e), text_form);
            assert_eq!(latex(&e), latex_form);
            let (back, e) = (super::super::parse(&text(&e)).unwrap().to_trig().unwrap(), e.to_trig().unwrap());
            let at = |p: &crate::sym::TrigPoly| p.eval(&|n| (n == q2).then_some(0.7)).unwrap();
            assert!((at(&back) - at(&e)).abs() < 1e-15, "{text_form} reads back as its value");
            // one constant reads back as the same atom; a sum of two is a third constant of the same value
            if terms_of_constants(&e) < 2 {
                assert_eq!(back, e, "{text_form} reads back as itself");
            }
        }
        fn terms_of_constants(p: &crate::sym::TrigPoly) -> usize {
            p.names().iter().filter(|n| n.is_constant_angle()).count()
        }
        let product = Expr::mul(vec![Expr::int(2), Expr::Sym(c)]);
        assert_eq!(text(&product), "2*(0.3 + pi/4)");
    }

    #[test]
    fn terminating_fractions_print_as_decimals() {
        assert_eq!(decimal(&Q::new(2159, 5000)).as_deref(), Some("0.4318"));
        let latex = |r: Q, k: Q| join_terms(&constant_terms(&r, &k, true));
        let text = |r: Q, k: Q| join_terms(&constant_terms(&r, &k, false));
        assert_eq!(latex(Q::zero(), Q::new(5, 12)), "\\frac{5\\pi}{12}");
        assert_eq!(text(Q::zero(), Q::new(5, 12)), "5*pi/12");
        assert_eq!(latex(Q::zero(), Q::new(-1, 12)), "-\\frac{\\pi}{12}");
        assert_eq!(latex(Q::new(3, 10), Q::new(1, 4)), "0.3 + \\frac{\\pi}{4}");
        assert_eq!(text(Q::new(3, 10), Q::new(1, 4)), "0.3 + pi/4");
        assert_eq!(latex(Q::new(-3, 10), -Q::one()), "-0.3 - \\pi");
        assert_eq!(latex(Q::new(1, 3), Q::zero()), "\\frac{1}{3}");
        assert_eq!(text(Q::new(-1, 3), Q::new(2, 1)), "-1/3 + 2*pi");
        assert_eq!(decimal(&Q::new(-1, 31_250_000)).as_deref(), Some("-0.000000032"));
        assert_eq!(decimal(&Q::new(1, 2)), None);
        assert_eq!(decimal(&Q::new(1, 3)), None);
        assert_eq!(decimal(&Q::new(123, 10)).as_deref(), Some("12.3"));
    }

    #[test]
    fn short_decimals_are_exact_and_atoms() {
        let n = |a, b| Expr::Num(Q::new(a, b));
        for (q, shown) in [(n(2159, 5000), "0.4318"), (n(3, 2), "1.5"), (n(1, 3), "1/3"), (n(1, 400), "0.0025")] {
            assert_eq!(text_in_decimals(&q), shown);
        }
        let (x, y) = (Expr::sym("x"), Expr::sym("y"));
        let e =
            Expr::Add(vec![Expr::Mul(vec![n(2, 5), x]), Expr::neg(Expr::Mul(vec![n(3, 4), Expr::pow(y, 2)])), n(1, 4)]);
        assert_eq!(text(&e), "(2/5)*x - (3/4)*y^2 + 1/4");
        assert_eq!(text_in_decimals(&e), "0.4*x - 0.75*y^2 + 0.25");
        assert_eq!(latex_in_decimals(&e), "0.4 x - 0.75 y^{2} + 0.25");
        let negative = Expr::mul(vec![n(-2, 5), Expr::sym("x")]);
        assert_eq!((text(&negative).as_str(), text_in_decimals(&negative).as_str()), ("-(2/5)*x", "-0.4*x"));
    }

    #[test]
    fn latex_names() {
        assert_eq!(latex_name("a2"), "a_{2}");
        assert_eq!(latex_name("lc1"), "l_{c1}");
        assert_eq!(latex_name("alpha"), "\\alpha");
        assert_eq!(latex_name("theta3"), "\\theta_{3}");
        assert_eq!(latex_name("qd2"), "\\dot{q}_{2}");
        assert_eq!(latex_name("g"), "g");
        assert_eq!(latex_name("yaw"), "\\mathit{yaw}");
        assert_eq!(latex_name("lc"), "l_{c}");
    }
}
