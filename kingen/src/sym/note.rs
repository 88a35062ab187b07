//! A remark mixing words and formulas (a derivation step's title, a rotation case's condition), so that each
//! notation prints the formulas its own way: the text notation as written, LaTeX in `$..$`.

use super::{latex, latex_name, text, Expr, Name};
use std::fmt;

/// A remark mixing words and formulas, printable in both notations.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Note(pub Vec<Piece>);

/// How the two sides of a [`Piece::Relation`] compare.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Rel {
    /// `=`.
    Eq,
    /// `!=`.
    Ne,
    /// `<`.
    Lt,
    /// `>`.
    Gt,
    /// `>=`.
    Ge,
}

impl Rel {
    fn text(self) -> &'static str {
        match self {
            Rel::Eq => "=",
            Rel::Ne => "!=",
            Rel::Lt => "<",
            Rel::Gt => ">",
            Rel::Ge => ">=",
        }
    }
    fn latex(self) -> &'static str {
        match self {
            Rel::Eq => "=",
            Rel::Ne => "\\ne",
            Rel::Lt => "<",
            Rel::Gt => ">",
            Rel::Ge => "\\ge",
        }
    }
}

/// A part of a [`Note`].
#[derive(Clone, Debug, PartialEq)]
pub enum Piece {
    /// Plain words.
    Words(String),
    /// A formula.
    Math(Expr),
    /// `lhs = rhs`, `lhs >= rhs`, ...
    Relation(Expr, Rel, Expr),
    /// A matrix transposed: `R_03^T`.
    Transposed(Name),
    /// `x in [lo, hi]`.
    Interval(Expr, Expr, Expr),
}

impl Note {
    /// Appends words.
    #[must_use]
    pub fn words(mut self, w: &str) -> Note {
        self.0.push(Piece::Words(w.to_string()));
        self
    }
    /// Appends a formula.
    #[must_use]
    pub fn math(mut self, e: Expr) -> Note {
        self.0.push(Piece::Math(e));
        self
    }
    /// Appends `lhs rel rhs`.
    #[must_use]
    pub fn relation(mut self, lhs: Expr, rel: Rel, rhs: Expr) -> Note {
        self.0.push(Piece::Relation(lhs, rel, rhs));
        self
    }
    /// Appends `lhs = rhs`.
    #[must_use]
    pub fn equals(self, lhs: Expr, rhs: Expr) -> Note {
        self.relation(lhs, Rel::Eq, rhs)
    }
    /// Appends `lhs >= rhs`.
    #[must_use]
    pub fn at_least(self, lhs: Expr, rhs: Expr) -> Note {
        self.relation(lhs, Rel::Ge, rhs)
    }
    /// Appends `x in [lo, hi]`.
    #[must_use]
    pub fn within(mut self, x: Expr, lo: Expr, hi: Expr) -> Note {
        self.0.push(Piece::Interval(x, lo, hi));
        self
    }
    /// Appends a matrix transposed.
    #[must_use]
    pub fn transposed(mut self, m: Name) -> Note {
        self.0.push(Piece::Transposed(m));
        self
    }
    /// Appends the words and formulas of `other`.
    #[must_use]
    pub fn then(mut self, other: Note) -> Note {
        self.0.extend(other.0);
        self
    }

    /// The note in LaTeX: words escaped, formulas in `$..$`.
    #[must_use]
    pub fn latex(&self) -> String {
        self.0
            .iter()
            .map(|p| match p {
                Piece::Words(w) => escape(w),
                Piece::Math(e) => format!("${}$", latex(e)),
                Piece::Relation(l, rel, r) => format!("${} {} {}$", latex(l), rel.latex(), latex(r)),
                Piece::Transposed(m) => format!("${}^{{T}}$", latex_name(m.as_str())),
                Piece::Interval(x, lo, hi) => format!("${} \\in [{}, {}]$", latex(x), latex(lo), latex(hi)),
            })
            .collect()
    }
}

/// A note in the text notation.
impl fmt::Display for Note {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for p in &self.0 {
            match p {
                Piece::Words(w) => f.write_str(w)?,
                Piece::Math(e) => f.write_str(&text(e))?,
                Piece::Relation(l, rel, r) => write!(f, "{} {} {}", text(l), rel.text(), text(r))?,
                Piece::Transposed(m) => write!(f, "{m}^T")?,
                Piece::Interval(x, lo, hi) => write!(f, "{} in [{}, {}]", text(x), text(lo), text(hi))?,
            }
        }
        Ok(())
    }
}

/// Words for LaTeX's text mode: its special characters escaped (`R^T` would start a superscript).
fn escape(words: &str) -> String {
    let mut out = String::with_capacity(words.len());
    for c in words.chars() {
        match c {
            '_' | '#' | '%' | '&' | '$' | '{' | '}' => {
                out.push('\\');
                out.push(c);
            }
            '^' => out.push_str("\\^{}"),
            '~' => out.push_str("\\~{}"),
            '\\' => out.push_str("\\textbackslash{}"),
            c => out.push(c),
        }
    }
    out
}
