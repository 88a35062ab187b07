//! The SymPy emitter: closed forms (the presented expressions `kingen fk`, `kingen jacobian` and `kingen
//! dynamics` print) as a Python script that builds them in SymPy, so that a notebook can go on from them:
//! `q1 = sp.Symbol("q1", real=True)`, `c1 = sp.cos(q1)`, `c23 = sp.cos(q2 + q3)`, then one assignment per entry,
//! numbers exact (`sp.Rational(2159, 5000)`).
//!
//! The script ends with `inputs` (every symbol, joints first) and `closed_forms` (entry name -> expression, in
//! order), and the matrix the entries form when they form one (`T`, `J`, `M`).

use super::infix::{Bindings, Condition, Infix, Prec, Syntax};
use crate::sym::{Angle, Expr, Func, Name, Q};
use std::cell::RefCell;
use std::collections::BTreeMap;
use std::fmt::Write;

const RESERVED: &[&str] = &[
    "False",
    "None",
    "True",
    "and",
    "as",
    "assert",
    "async",
    "await",
    "break",
    "class",
    "continue",
    "def",
    "del",
    "elif",
    "else",
    "except",
    "finally",
    "for",
    "from",
    "global",
    "if",
    "import",
    "in",
    "is",
    "lambda",
    "nonlocal",
    "not",
    "or",
    "pass",
    "raise",
    "return",
    "try",
    "while",
    "with",
    "yield",
    "sp",
    "inputs",
    "closed_forms",
];

/// A kingen name as a Python variable: `J1,10 -> J1_10`, a keyword gets a trailing `_`.
#[must_use]
pub fn py_variable(name: &str) -> String {
    let mut v: String = name.chars().map(|c| if c.is_ascii_alphanumeric() || c == '_' { c } else { '_' }).collect();
    if v.starts_with(|c: char| c.is_ascii_digit()) {
        v.insert(0, '_');
    }
    if RESERVED.contains(&v.as_str()) {
        v.push('_');
    }
    v
}

/// SymPy's spelling, collecting the trig atoms used (`c23` -> `sp.cos(q2 + q3)`).
#[derive(Default)]
struct SymPy {
    atoms: RefCell<BTreeMap<String, String>>,
}

impl SymPy {
    /// An angle exactly: joints and parameters by name, a constant angle by its value
    /// (`sp.Rational(3, 10) + sp.pi/4`, never a symbol named `0.3+pi/4`).
    fn angle(&self, a: &Angle) -> String {
        let mut terms: Vec<String> = Vec::new();
        for (n, k) in a.terms() {
            let k = *k;
            if let Some((radians, pi_multiple)) = n.constant_angle_value() {
                let signed = |q: Q, times: &str| {
                    let sign = if q.is_negative() { "-" } else { "" };
                    format!("{sign}{}{times}", self.rational(&q.abs()))
                };
                let (radians, pi_multiple) = (Q::from(k) * radians, Q::from(k) * pi_multiple);
                if !radians.is_zero() {
                    terms.push(signed(radians, ""));
                }
                if !pi_multiple.is_zero() {
                    terms.push(signed(pi_multiple, "*sp.pi"));
                }
                continue;
            }
            let s = if n.as_str() == "pi" { "sp.pi".to_string() } else { py_variable(n.as_str()) };
            terms.push(match k {
                1 => s,
                -1 => format!("-{s}"),
                k => format!("{k}*{s}"),
            });
        }
        terms.join(" + ").replace("+ -", "- ")
    }
}

impl Syntax for SymPy {
    fn number(&self, v: f64) -> String {
        format!("sp.Float({v:?})")
    }
    fn rational(&self, q: &Q) -> String {
        let text = q.to_string();
        match text.split_once('/') {
            Some((n, d)) => format!("sp.Rational({n}, {d})"),
            None => format!("sp.Integer({text})"),
        }
    }
    fn symbol(&self, name: &str) -> String {
        if name == "pi" {
            "sp.pi".into()
        } else {
            py_variable(name)
        }
    }
    fn call(&self, f: Func, args: &[String]) -> String {
        let a = args.join(", ");
        match f {
            Func::Sin => format!("sp.sin({a})"),
            Func::Cos => format!("sp.cos({a})"),
            Func::Sqrt => format!("sp.sqrt({a})"),
            Func::Atan2 => format!("sp.atan2({a})"),
            Func::Abs => format!("sp.Abs({a})"),
            Func::Max => format!("sp.Max({a})"),
            Func::Min => format!("sp.Min({a})"),
            Func::Ge => format!("sp.Piecewise((1, sp.Ge({a})), (0, True))"),
            Func::Gt => format!("sp.Piecewise((1, sp.Gt({a})), (0, True))"),
            Func::Select => format!("sp.Piecewise(({}, sp.Ne({}, 0)), ({}, True))", args[1], args[0], args[2]),
        }
    }
    fn comparison(&self, f: Func, args: &[String]) -> String {
        let relation = if f == Func::Ge { "sp.Ge" } else { "sp.Gt" };
        format!("{relation}({})", args.join(", "))
    }
    fn select(&self, condition: &Condition, a: &str, b: &str) -> String {
        match condition {
            Condition::Comparison(c) => format!("sp.Piecewise(({a}, {c}), ({b}, True))"),
            Condition::Flag(f) => self.call(Func::Select, &[f.clone(), a.to_string(), b.to_string()]),
        }
    }
    fn trig_atom(&self, f: Func, a: &Angle) -> Result<String, String> {
        let call = format!("sp.{}({})", f.name(), self.angle(a));
        match a.joint_digits() {
            Some(d) => {
                let name = format!("{}{d}", if f == Func::Cos { 'c' } else { 's' });
                self.atoms.borrow_mut().insert(name.clone(), call);
                Ok(name)
            }
            None => Ok(call),
        }
    }
    fn folds_constants(&self) -> bool {
        false
    }
}

/// The script of the closed forms `entries` (name, presented expression); `title` is its docstring; `matrix`
/// names the matrix `(name, rows, columns)` the entries fill row by row, when they do.
///
/// # Errors
/// An expression SymPy cannot be given (none today; the printer's errors are passed on).
pub fn script(title: &str, entries: &[(String, Expr)], matrix: Option<(&str, usize, usize)>) -> Result<String, String> {
    let syntax = SymPy::default();
    let bindings = Bindings::default();
    let printer = Infix { syntax: &syntax, bindings: &bindings };
    let mut symbols: Vec<Name> = Vec::new();
    for (_, e) in entries {
        e.visit(&mut |x| {
            let names: Vec<Name> = match x {
                Expr::Sym(n) => vec![*n],
                Expr::Cos(a) | Expr::Sin(a) => a.terms().iter().map(|(n, _)| *n).collect(),
                _ => Vec::new(),
            };
            for n in names {
                if !n.has_own_value() && !symbols.contains(&n) {
                    symbols.push(n);
                }
            }
        });
    }
    // joints first (q1 .. qn, then rates), then the parameters, each group in index order
    symbols.sort_by_key(|n| (n.joint_index().is_none(), n.joint_index(), n.as_str().to_string()));
    let mut body = String::new();
    for (name, e) in entries {
        let _ = writeln!(body, "{} = {}", py_variable(name), printer.at(e, Prec::Sum)?);
    }
    let mut out =
        format!("# @generated by kingen\n\"\"\"{}\"\"\"\nimport sympy as sp\n\n", title.replace("\"\"\"", "'''"));
    for n in &symbols {
        let _ = writeln!(out, "{} = sp.Symbol({:?}, real=True)", py_variable(n.as_str()), n.as_str());
    }
    out.push('\n');
    for (name, call) in syntax.atoms.borrow().iter() {
        let _ = writeln!(out, "{name} = {call}");
    }
    out.push('\n');
    out.push_str(&body);
    let list: Vec<String> = symbols.iter().map(|n| py_variable(n.as_str())).collect();
    let _ = writeln!(out, "\ninputs = [{}]", list.join(", "));
    let pairs: Vec<String> = entries.iter().map(|(n, _)| format!("    {n:?}: {},\n", py_variable(n))).collect();
    let _ = writeln!(out, "closed_forms = {{\n{}}}", pairs.concat());
    if let Some((name, rows, cols)) = matrix {
        if rows * cols == entries.len() {
            let rows: Vec<String> = entries
                .chunks(cols)
                .map(|r| format!("[{}]", r.iter().map(|(n, _)| py_variable(n)).collect::<Vec<_>>().join(", ")))
                .collect();
            let _ = writeln!(out, "{name} = sp.Matrix([{}])", rows.join(", "));
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sym::parse;

    #[test]
    fn atoms_are_defined_once_and_numbers_stay_exact() {
        let e = Expr::add(vec![
            Expr::mul(vec![Expr::Num(Q::new(2159, 5000)), parse("c1*c2").unwrap()]),
            parse("d4*s23 - 3*s1").unwrap(),
        ]);
        let s = script("x", &[("p_x".into(), e)], None).unwrap();
        assert!(s.contains("s23 = sp.sin(q2 + q3)") && s.matches("s23 = ").count() == 1, "{s}");
        assert!(s.contains("sp.Rational(2159, 5000)") && s.contains("d4 = sp.Symbol(\"d4\", real=True)"), "{s}");
        assert!(s.contains("inputs = [q1, q2, q3, d4]"), "{s}");
        assert_eq!(py_variable("J1,10"), "J1_10");
    }

    #[test]
    fn a_choice_on_a_comparison_is_a_piecewise_on_the_relation_and_on_a_flag_its_value() {
        let e = parse("select(gt(qd1, 0), 2.5, select(x, -1.5, 0))").unwrap();
        let s = script("friction", &[("tau1".into(), e)], None).unwrap();
        assert!(
            s.contains(
                "sp.Piecewise((sp.Rational(5, 2), sp.Gt(qd1, sp.Integer(0))), (sp.Piecewise((-sp.Rational(3, 2), \
                 sp.Ne(x, 0)), (sp.Integer(0), True)), True))"
            ),
            "{s}"
        );
    }
}
