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

/// A constant's text (`0.3`, `1/3`, `5*pi/12`, `0.3+pi/4`) in LaTeX: `\frac{5\pi}{12}`, `0.3 + \frac{\pi}{4}`.
fn constant_latex(text: &str) -> String {
    let mut out = String::new();
    let mut rest = text;
    while !rest.is_empty() {
        // the next term ends at a sign that is not the first character
        let cut = rest.char_indices().skip(1).find(|(_, c)| *c == '+' || *c == '-').map_or(rest.len(), |(i, _)| i);
        let (term, tail) = rest.split_at(cut);
        let (sign, body) = match term.strip_prefix('-') {
            Some(b) => ("-", b),
            None => ("", term.strip_prefix('+').unwrap_or(term)),
        };
        if !out.is_empty() {
            out.push_str(if sign == "-" { " - " } else { " + " });
        } else {
            out.push_str(sign);
        }
        let body = body.replace("*pi", "pi").replace("pi", "\\pi");
        out.push_str(&match body.split_once('/') {
            Some((n, d)) => format!("\\frac{{{n}}}{{{d}}}"),
            None => body,
        });
        rest = tail;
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
    if let Some(hash) = n.strip_prefix('#') {
        return constant_latex(hash);
    }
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
                        let ctx = if matches!(f, Expr::Num(q) if !q.is_integer()) { ATOM } else { PRODUCT };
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
                }
            }
        }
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
        match self.notation {
            Notation::Text => n.as_str().trim_start_matches('#').to_string(),
            Notation::Latex => latex_name(n.as_str()),
        }
    }

    fn trig(&self, short: &str, long: &str, a: &Angle) -> String {
        let latex = self.notation == Notation::Latex;
        if let Some(d) = a.joint_digits() {
            return if latex { format!("{short}_{{{d}}}") } else { format!("{short}{d}") };
        }
        // one named angle in LaTeX: the textbooks' c_\alpha, s_{\theta_{3}} (a constant angle `#..` keeps \cos)
        if let [(n, 1)] = a.terms() {
            if latex && !n.as_str().starts_with('#') {
                return format!("{short}_{{{}}}", self.name(*n));
            }
        }
        let mut arg = String::new();
        for (i, (n, k)) in a.terms().iter().enumerate() {
            let name = self.name(*n);
            let mag = k.unsigned_abs();
            let coef = if mag == 1 {
                String::new()
            } else if latex {
                format!("{mag} ")
            } else {
                format!("{mag}*")
            };
            match (i, *k < 0) {
                (0, false) => arg.push_str(&format!("{coef}{name}")),
                (0, true) => arg.push_str(&format!("-{coef}{name}")),
                (_, false) => arg.push_str(&format!(" + {coef}{name}")),
                (_, true) => arg.push_str(&format!(" - {coef}{name}")),
            }
        }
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
    fn terminating_fractions_print_as_decimals() {
        assert_eq!(decimal(&Q::new(2159, 5000)).as_deref(), Some("0.4318"));
        assert_eq!(constant_latex("5*pi/12"), "\\frac{5\\pi}{12}");
        assert_eq!(constant_latex("0.3+pi/4"), "0.3 + \\frac{\\pi}{4}");
        assert_eq!(constant_latex("-0.3-pi"), "-0.3 - \\pi");
        assert_eq!(constant_latex("1/3"), "\\frac{1}{3}");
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
