//! Reading expressions back from the text notation, so a hand derivation can be checked.
//!
//! Grammar: `sum := product (('+'|'-') product)*`, `product := unary (('*'|'/') unary)*`,
//! `unary := '-' unary | power`, `power := atom ('^' unary)?`, `atom := number | name | name '(' args ')' | '(' sum ')'`.
//! The seed's names `c1`, `s23`, `c123` mean `cos q1`, `sin(q2 + q3)`, `cos(q1 + q2 + q3)`; `cos(..)`, `sin(..)`,
//! `sqrt(..)`, `atan2(y, x)`, `abs(..)` are functions, `pi` is pi, any other identifier is a symbol.

use super::{Angle, Expr, Func, Name, Q};
use std::fmt;

/// A parse error: what was expected, and the byte offset where.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ParseError {
    /// Byte offset in the input.
    pub offset: usize,
    /// What went wrong.
    pub message: String,
}

impl fmt::Display for ParseError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} (at character {})", self.message, self.offset + 1)
    }
}
impl std::error::Error for ParseError {}

/// A token of the text notation.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Tok {
    Num(Q),
    /// A number of degrees, `90deg`.
    Degrees(Q),
    Ident(String),
    Op(char),
}

/// A token and the bytes `start..end` it was read from.
pub(crate) struct Token {
    pub start: usize,
    pub end: usize,
    pub tok: Tok,
}

/// The operators of the scalar notation; the matrix notation adds `[` and `]`.
pub(crate) const SCALAR_OPERATORS: &str = "+-*/^(),";

/// The end of the number literal starting at `i` (digits and dots, then an optional exponent `e[+-]digits`).
fn number_end(b: &[u8], mut i: usize) -> usize {
    while i < b.len() && (b[i].is_ascii_digit() || b[i] == b'.') {
        i += 1;
    }
    if i < b.len() && (b[i] == b'e' || b[i] == b'E') {
        let mut j = i + 1;
        if j < b.len() && (b[j] == b'+' || b[j] == b'-') {
            j += 1;
        }
        if j < b.len() && b[j].is_ascii_digit() {
            i = j;
            while i < b.len() && b[i].is_ascii_digit() {
                i += 1;
            }
        }
    }
    i
}

/// The tokens of `s`, with `operators` the single characters the grammar has: the one lexer of the text
/// notation, so that every parser reads numbers, degrees and names alike.
pub(crate) fn lex(s: &str, operators: &str) -> Result<Vec<Token>, ParseError> {
    let b = s.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    while i < b.len() {
        let c = b[i] as char;
        let start = i;
        let tok = if c.is_whitespace() {
            i += 1;
            continue;
        } else if c.is_ascii_digit() || (c == '.' && b.get(i + 1).is_some_and(u8::is_ascii_digit)) {
            i = number_end(b, i);
            let text = &s[start..i];
            let q = Q::parse_decimal(text)
                .ok_or_else(|| ParseError { offset: start, message: format!("`{text}` is not a number") })?;
            // `90deg`: an angle in degrees, read exactly as 90/180 pi
            let unit_end = i + 3;
            if s[i..].starts_with("deg") && !b.get(unit_end).is_some_and(|c| c.is_ascii_alphanumeric() || *c == b'_') {
                i = unit_end;
                Tok::Degrees(q)
            } else {
                Tok::Num(q)
            }
        } else if c.is_ascii_alphabetic() || c == '_' {
            while i < b.len() && (b[i].is_ascii_alphanumeric() || b[i] == b'_') {
                i += 1;
            }
            Tok::Ident(s[start..i].to_string())
        } else if operators.contains(c) {
            i += 1;
            Tok::Op(c)
        } else {
            let ch = s[i..].chars().next().unwrap_or('?');
            return Err(ParseError { offset: i, message: format!("unexpected character `{ch}`") });
        };
        out.push(Token { start, end: i, tok });
    }
    Ok(out)
}

struct Parser {
    toks: Vec<(usize, Tok)>,
    pos: usize,
    end: usize,
    /// How many factors are open (see [`Parser::unary`]).
    depth: usize,
}

/// The deepest nesting [`parse`] accepts.
pub const MAX_DEPTH: usize = 200;

impl Parser {
    fn peek(&self) -> Option<&Tok> {
        self.toks.get(self.pos).map(|(_, t)| t)
    }
    fn offset(&self) -> usize {
        self.toks.get(self.pos).map_or(self.end, |(o, _)| *o)
    }
    fn err<T>(&self, message: impl Into<String>) -> Result<T, ParseError> {
        Err(ParseError { offset: self.offset(), message: message.into() })
    }
    fn eat(&mut self, op: char) -> bool {
        if self.peek() == Some(&Tok::Op(op)) {
            self.pos += 1;
            true
        } else {
            false
        }
    }
    fn sum(&mut self) -> Result<Expr, ParseError> {
        let mut terms = vec![self.product()?];
        loop {
            if self.eat('+') {
                terms.push(self.product()?);
            } else if self.eat('-') {
                terms.push(Expr::neg(self.product()?));
            } else {
                break;
            }
        }
        Ok(if terms.len() == 1 { terms.pop().expect("one term") } else { Expr::Add(terms) })
    }
    fn product(&mut self) -> Result<Expr, ParseError> {
        let mut acc = self.unary()?;
        let mut factors = Vec::new();
        loop {
            if self.eat('*') {
                factors.push(acc);
                acc = self.unary()?;
            } else if self.eat('/') {
                let den = self.unary()?;
                factors.push(acc);
                let num = if factors.len() == 1 {
                    factors.pop().expect("one")
                } else {
                    Expr::Mul(std::mem::take(&mut factors))
                };
                acc = Expr::div(num, den);
            } else {
                break;
            }
        }
        factors.push(acc);
        Ok(if factors.len() == 1 { factors.pop().expect("one factor") } else { Expr::Mul(factors) })
    }
    /// A factor, at most [`MAX_DEPTH`] levels of parentheses, calls and signs deep: every later pass recurses
    /// over the tree, so a deeper one would overflow the stack (and take down a compiler running the macro).
    fn unary(&mut self) -> Result<Expr, ParseError> {
        self.depth += 1;
        let out = if self.depth > MAX_DEPTH {
            self.err(format!("the expression nests deeper than {MAX_DEPTH} levels (parentheses, calls, signs)"))
        } else {
            self.unary_inner()
        };
        self.depth -= 1;
        out
    }
    fn unary_inner(&mut self) -> Result<Expr, ParseError> {
        if self.eat('-') {
            return Ok(Expr::neg(self.unary()?));
        }
        if self.eat('+') {
            return self.unary();
        }
        self.power()
    }
    fn power(&mut self) -> Result<Expr, ParseError> {
        let base = self.atom()?;
        if self.eat('^') {
            let at = self.offset();
            let exp = self.unary()?;
            let k = exp.to_trig().ok().and_then(|p| p.as_constant()).and_then(|q| q.to_i64());
            return match k.and_then(|k| i32::try_from(k).ok()) {
                Some(k) => Ok(Expr::Pow(Box::new(base), k)),
                None => Err(ParseError { offset: at, message: "an exponent must be a whole number".into() }),
            };
        }
        Ok(base)
    }
    fn atom(&mut self) -> Result<Expr, ParseError> {
        let at = self.offset();
        match self.peek().cloned() {
            Some(Tok::Num(q)) => {
                self.pos += 1;
                Ok(Expr::Num(q))
            }
            Some(Tok::Degrees(q)) => {
                self.pos += 1;
                Ok(Expr::mul(vec![Expr::Num(q * Q::new(1, 180)), Expr::Sym(super::pi_name())]))
            }
            Some(Tok::Op('(')) => {
                self.pos += 1;
                let e = self.sum()?;
                if !self.eat(')') {
                    return self.err("expected `)`");
                }
                Ok(e)
            }
            Some(Tok::Ident(id)) => {
                self.pos += 1;
                if self.peek() == Some(&Tok::Op('(')) {
                    let f = match id.as_str() {
                        "cos" => Func::Cos,
                        "sin" => Func::Sin,
                        "sqrt" => Func::Sqrt,
                        "atan2" => Func::Atan2,
                        "abs" => Func::Abs,
                        "max" => Func::Max,
                        "min" => Func::Min,
                        "ge" => Func::Ge,
                        "gt" => Func::Gt,
                        "select" => Func::Select,
                        _ => {
                            return Err(ParseError {
                                offset: at,
                                message: format!(
                                "unknown function `{id}` (known: cos, sin, sqrt, atan2, abs, max, min, ge, gt, select)"
                            ),
                            })
                        }
                    };
                    self.pos += 1;
                    let mut args = vec![self.sum()?];
                    while self.eat(',') {
                        args.push(self.sum()?);
                    }
                    if !self.eat(')') {
                        return self.err("expected `)` or `,`");
                    }
                    if args.len() != f.arity() {
                        return Err(ParseError {
                            offset: at,
                            message: format!("{} takes {} argument(s), got {}", f.name(), f.arity(), args.len()),
                        });
                    }
                    return Ok(trig_of_angle(f, args));
                }
                seed_trig(&id).map_or_else(
                    || {
                        Name::new(&id).map(Expr::Sym).ok_or(ParseError {
                            offset: at,
                            message: format!(
                                "`{id}` is too long for a name (at most {} characters)",
                                super::name::MAX_NAME_LEN
                            ),
                        })
                    },
                    Ok,
                )
            }
            Some(Tok::Op(c)) => self.err(format!("expected a number, a name or `(`, found `{c}`")),
            None => self.err("unexpected end of expression"),
        }
    }
}

/// `c23 -> cos(q2 + q3)`, `s1 -> sin(q1)`.
fn seed_trig(id: &str) -> Option<Expr> {
    let (kind, digits) = id.split_at(1);
    if digits.is_empty() || !digits.bytes().all(|b| (b'1'..=b'9').contains(&b)) {
        return None;
    }
    let angle = Angle::from_terms(digits.bytes().map(|d| (Name::joint(usize::from(d - b'0')), 1)).collect());
    match kind {
        "c" => Some(Expr::Cos(angle)),
        "s" => Some(Expr::Sin(angle)),
        _ => None,
    }
}

/// `cos(q2 + q3)` written out becomes the same atom as `c23`, so both spellings print alike.
fn trig_of_angle(f: Func, args: Vec<Expr>) -> Expr {
    if matches!(f, Func::Cos | Func::Sin) {
        if let Some(angle) = as_angle(&args[0]) {
            return if f == Func::Cos { Expr::Cos(angle) } else { Expr::Sin(angle) };
        }
    }
    Expr::Call(f, args)
}

fn as_angle(e: &Expr) -> Option<Angle> {
    let p = e.to_trig().ok()?;
    let mut terms = Vec::new();
    for (m, c) in p.poly().terms() {
        match m.pairs() {
            [(super::Atom::Sym(n), 1)] if n.as_str() != "pi" => terms.push((*n, c.to_i64()?)),
            _ => return None,
        }
    }
    let a = Angle::from_terms(terms);
    (!a.terms().is_empty()).then_some(a)
}

/// Parses an expression in the text notation.
///
/// # Errors
/// A [`ParseError`] saying what was expected where.
///
/// # Example
/// ```
/// use kingen::sym::parse;
/// let lecture = parse("c1*c2 - s1*s2").unwrap().to_trig().unwrap();
/// let compact = parse("c12").unwrap().to_trig().unwrap();
/// assert_eq!(lecture, compact);
/// ```
pub fn parse(s: &str) -> Result<Expr, ParseError> {
    let toks = lex(s, SCALAR_OPERATORS)?.into_iter().map(|t| (t.start, t.tok)).collect();
    let mut p = Parser { toks, pos: 0, end: s.len(), depth: 0 };
    if p.toks.is_empty() {
        return p.err("empty expression");
    }
    let e = p.sum()?;
    if p.pos < p.toks.len() {
        return p.err("expected an operator or the end of the expression");
    }
    Ok(e)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_and_compares_exactly() {
        let a = parse("L1*c1 + L2*c12").unwrap().to_trig().unwrap();
        let b = parse("L2*(c1*c2 - s1*s2) + L1*cos(q1)").unwrap().to_trig().unwrap();
        assert_eq!(a, b);
        assert_eq!(parse("2^3 - 8").unwrap().to_trig().unwrap(), crate::sym::TrigPoly::zero());
        assert_eq!(parse("a/2 + a/2").unwrap().to_trig().unwrap(), parse("a").unwrap().to_trig().unwrap());
    }

    #[test]
    fn reports_where() {
        assert_eq!(parse("a + * b").unwrap_err().offset, 4);
        let deep = format!("{}a{}", "(".repeat(20_000), ")".repeat(20_000));
        assert!(parse(&deep).unwrap_err().message.contains("deeper than"));
        assert!(parse(&"-".repeat(20_000)).unwrap_err().message.contains("deeper than"));
        let fine = format!("{}a{}", "(".repeat(150), ")".repeat(150));
        assert!(parse(&fine).is_ok());
        assert!(parse("foo(1)").unwrap_err().message.contains("unknown function"));
        assert!(parse("(a + b").unwrap_err().message.contains("`)`"));
        assert!(parse("").is_err());
        assert!(parse("a $ b").is_err());
    }
}
