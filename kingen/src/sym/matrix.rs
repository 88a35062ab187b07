//! Matrices of exact entries, and the expression language of `kingen check`: scalars and matrices
//! (`[[a, b], [c, d]]`, column vectors `[x, y, z]`) combined with `+ - * /`, `^k`, `^T`, written side by side for a
//! product (`Rz(a) Ry(b)`), and named matrix functions supplied by the caller (the rotations of
//! [`crate::kinematics`]), so that this module knows nothing of robots.
//!
//! Every value lives in the canonical algebra, so equality is exact. One rule of homogeneous coordinates: a 3x3
//! matrix meeting a 4x4 one in a product, sum or comparison is read as the transform `[R 0; 0 1]`.

use super::{parse, ParseError, TrigPoly, Q};

/// A dense matrix of canonical trig polynomials, row-major.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Matrix {
    rows: usize,
    cols: usize,
    data: Vec<TrigPoly>,
}

impl Matrix {
    /// From row-major entries.
    ///
    /// # Panics
    /// When `data` does not hold `rows * cols` entries.
    #[must_use]
    pub fn new(rows: usize, cols: usize, data: Vec<TrigPoly>) -> Matrix {
        assert_eq!(data.len(), rows * cols, "a {rows}x{cols} matrix has {} entries", rows * cols);
        Matrix { rows, cols, data }
    }
    /// From a fixed-size array of rows.
    #[must_use]
    pub fn from_rows<const R: usize, const C: usize>(m: &[[TrigPoly; C]; R]) -> Matrix {
        Matrix::new(R, C, m.iter().flatten().cloned().collect())
    }
    /// The `n x n` identity.
    #[must_use]
    pub fn identity(n: usize) -> Matrix {
        Matrix::new(n, n, (0..n * n).map(|k| if k / n == k % n { TrigPoly::one() } else { TrigPoly::zero() }).collect())
    }
    /// Number of rows.
    #[must_use]
    pub fn rows(&self) -> usize {
        self.rows
    }
    /// Number of columns.
    #[must_use]
    pub fn cols(&self) -> usize {
        self.cols
    }
    /// Entry `(i, j)`, 0-based.
    #[must_use]
    pub fn get(&self, i: usize, j: usize) -> &TrigPoly {
        &self.data[i * self.cols + j]
    }
    /// True when every entry is zero.
    #[must_use]
    pub fn is_zero(&self) -> bool {
        self.data.iter().all(TrigPoly::is_zero)
    }
    /// The transpose.
    #[must_use]
    pub fn transpose(&self) -> Matrix {
        let data =
            (0..self.cols).flat_map(|j| (0..self.rows).map(move |i| (i, j))).map(|(i, j)| self.get(i, j).clone());
        Matrix::new(self.cols, self.rows, data.collect())
    }
    /// Every entry times `s`.
    #[must_use]
    pub fn scale(&self, s: &TrigPoly) -> Matrix {
        Matrix::new(self.rows, self.cols, self.data.iter().map(|e| e * s).collect())
    }
    /// A 3x3 matrix as the homogeneous transform `[R 0; 0 1]`; any other matrix unchanged.
    #[must_use]
    pub fn homogeneous(&self) -> Matrix {
        if (self.rows, self.cols) != (3, 3) {
            return self.clone();
        }
        let e = |i: usize, j: usize| match (i, j) {
            (3, 3) => TrigPoly::one(),
            (3, _) | (_, 3) => TrigPoly::zero(),
            _ => self.get(i, j).clone(),
        };
        Matrix::new(4, 4, (0..16).map(|k| e(k / 4, k % 4)).collect())
    }
    /// `self * other`.
    ///
    /// # Errors
    /// When the shapes do not fit.
    pub fn mul(&self, other: &Matrix) -> Result<Matrix, String> {
        let (a, b) = promote_for_product(self, other);
        if a.cols != b.rows {
            return Err(format!("cannot multiply a {} by a {}", a.shape(), b.shape()));
        }
        let entry =
            |i: usize, j: usize| (0..a.cols).fold(TrigPoly::zero(), |acc, k| &acc + &(a.get(i, k) * b.get(k, j)));
        Ok(Matrix::new(a.rows, b.cols, (0..a.rows * b.cols).map(|k| entry(k / b.cols, k % b.cols)).collect()))
    }
    /// `self + sign * other`.
    fn combine(&self, other: &Matrix, negate: bool, what: &str) -> Result<Matrix, String> {
        let (a, b) = promote_pair(self, other);
        if (a.rows, a.cols) != (b.rows, b.cols) {
            return Err(format!("cannot {what} a {} and a {}", a.shape(), b.shape()));
        }
        let data = a.data.iter().zip(&b.data).map(|(x, y)| if negate { x - y } else { x + y }).collect();
        Ok(Matrix::new(a.rows, a.cols, data))
    }
    /// `self + other`.
    ///
    /// # Errors
    /// When the shapes differ.
    pub fn add(&self, other: &Matrix) -> Result<Matrix, String> {
        self.combine(other, false, "add")
    }
    /// `self - other`.
    ///
    /// # Errors
    /// When the shapes differ.
    pub fn sub(&self, other: &Matrix) -> Result<Matrix, String> {
        self.combine(other, true, "subtract")
    }
    /// The inverse of a rotation (`R^T`) or of a rigid transform (`[R^T, -R^T p; 0 1]`), the only matrices whose
    /// inverse stays in the algebra without division.
    ///
    /// # Errors
    /// When the matrix is not exactly a rotation (`R R^T = I`) or a rigid transform.
    pub fn rigid_inverse(&self) -> Result<Matrix, String> {
        let not = || {
            format!(
                "only a rotation or a rigid transform (R R^T = I exactly) can be inverted; this {} is not one",
                self.shape()
            )
        };
        let n = self.rows;
        if self.cols != n || !(n == 3 || n == 4) {
            return Err(not());
        }
        if n == 4 && !(0..4).all(|j| *self.get(3, j) == if j == 3 { TrigPoly::one() } else { TrigPoly::zero() }) {
            return Err(not());
        }
        let r = Matrix::new(3, 3, (0..9).map(|k| self.get(k / 3, k % 3).clone()).collect());
        let rt = r.transpose();
        if r.mul(&rt)? != Matrix::identity(3) {
            return Err(not());
        }
        if n == 3 {
            return Ok(rt);
        }
        let p = Matrix::new(3, 1, (0..3).map(|i| self.get(i, 3).clone()).collect());
        let back = rt.mul(&p)?;
        let e = |i: usize, j: usize| match (i, j) {
            (3, 3) => TrigPoly::one(),
            (3, _) => TrigPoly::zero(),
            (_, 3) => -back.get(i, 0).clone(),
            _ => rt.get(i, j).clone(),
        };
        Ok(Matrix::new(4, 4, (0..16).map(|k| e(k / 4, k % 4)).collect()))
    }
    /// `3x3 matrix`.
    #[must_use]
    pub fn shape(&self) -> String {
        format!("{}x{} matrix", self.rows, self.cols)
    }
}

fn is_3x3(m: &Matrix) -> bool {
    (m.rows, m.cols) == (3, 3)
}

fn promote_for_product(a: &Matrix, b: &Matrix) -> (Matrix, Matrix) {
    if is_3x3(a) && b.rows == 4 {
        (a.homogeneous(), b.clone())
    } else if is_3x3(b) && a.cols == 4 {
        (a.clone(), b.homogeneous())
    } else {
        (a.clone(), b.clone())
    }
}

fn promote_pair(a: &Matrix, b: &Matrix) -> (Matrix, Matrix) {
    match ((a.rows, a.cols), (b.rows, b.cols)) {
        ((3, 3), (4, 4)) => (a.homogeneous(), b.clone()),
        ((4, 4), (3, 3)) => (a.clone(), b.homogeneous()),
        _ => (a.clone(), b.clone()),
    }
}

/// A value of the `check` language.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Value {
    /// A scalar.
    Scalar(TrigPoly),
    /// A matrix (a column vector is an `n x 1` matrix).
    Matrix(Matrix),
}

impl Value {
    /// `a scalar`, `a 3x3 matrix`.
    #[must_use]
    pub fn describe(&self) -> String {
        match self {
            Value::Scalar(_) => "a scalar".into(),
            Value::Matrix(m) => format!("a {}", m.shape()),
        }
    }
    /// The scalar, when it is one.
    #[must_use]
    pub fn as_scalar(&self) -> Option<&TrigPoly> {
        match self {
            Value::Scalar(s) => Some(s),
            Value::Matrix(_) => None,
        }
    }
    /// `self - other`, exact; compare with [`Value::is_zero`].
    ///
    /// # Errors
    /// When a scalar meets a matrix, or the shapes differ.
    pub fn difference(&self, other: &Value) -> Result<Value, String> {
        sub(self, other)
    }
    /// True for the scalar zero or a zero matrix.
    #[must_use]
    pub fn is_zero(&self) -> bool {
        match self {
            Value::Scalar(s) => s.is_zero(),
            Value::Matrix(m) => m.is_zero(),
        }
    }
}

fn mul(a: &Value, b: &Value) -> Result<Value, String> {
    Ok(match (a, b) {
        (Value::Scalar(x), Value::Scalar(y)) => Value::Scalar(x * y),
        (Value::Scalar(s), Value::Matrix(m)) | (Value::Matrix(m), Value::Scalar(s)) => Value::Matrix(m.scale(s)),
        (Value::Matrix(x), Value::Matrix(y)) => Value::Matrix(x.mul(y)?),
    })
}

fn add(a: &Value, b: &Value) -> Result<Value, String> {
    match (a, b) {
        (Value::Scalar(x), Value::Scalar(y)) => Ok(Value::Scalar(x + y)),
        (Value::Matrix(x), Value::Matrix(y)) => Ok(Value::Matrix(x.add(y)?)),
        _ => Err(format!("cannot add {} and {}", a.describe(), b.describe())),
    }
}

fn sub(a: &Value, b: &Value) -> Result<Value, String> {
    match (a, b) {
        (Value::Scalar(x), Value::Scalar(y)) => Ok(Value::Scalar(x - y)),
        (Value::Matrix(x), Value::Matrix(y)) => Ok(Value::Matrix(x.sub(y)?)),
        _ => Err(format!("cannot compare or subtract {} and {}", a.describe(), b.describe())),
    }
}

fn neg(a: &Value) -> Value {
    match a {
        Value::Scalar(x) => Value::Scalar(-x),
        Value::Matrix(m) => Value::Matrix(m.scale(&TrigPoly::int(-1))),
    }
}

fn constant(v: &Value) -> Option<Q> {
    v.as_scalar().and_then(TrigPoly::as_constant)
}

fn power(base: &Value, k: i64) -> Result<Value, String> {
    match base {
        Value::Scalar(s) if k >= 0 => {
            Ok(Value::Scalar(s.pow(u32::try_from(k).map_err(|_| "the exponent is too large")?)))
        }
        Value::Scalar(s) => match s.as_constant() {
            Some(c) if !c.is_zero() => {
                Ok(Value::Scalar(TrigPoly::constant(c.pow(i32::try_from(k).map_err(|_| "the exponent is too large")?))))
            }
            _ => Err("a negative power of a non-constant is outside the exact algebra".into()),
        },
        Value::Matrix(m) if k == -1 => Ok(Value::Matrix(m.rigid_inverse()?)),
        Value::Matrix(m) if k >= 0 && m.rows == m.cols => {
            let mut out = Matrix::identity(m.rows);
            for _ in 0..k {
                out = out.mul(m)?;
            }
            Ok(Value::Matrix(out))
        }
        Value::Matrix(m) => Err(format!("cannot raise a {} to the power {k}", m.shape())),
    }
}

/// The functions of the scalar notation, handed whole to [`parse`].
const SCALAR_FUNCTIONS: [&str; 5] = ["cos", "sin", "sqrt", "atan2", "abs"];

/// What the matrix parser needs of a token: its kind (a scalar's text is handed whole to [`parse`]).
#[derive(Clone, Copy, Debug, PartialEq)]
enum Tok {
    Num,
    Ident,
    Op(char),
}

/// The tokens of `s` by [`super::parse::lex`], with `[` and `]`, as `(start, end, kind)`.
fn lex(s: &str) -> Result<Vec<(usize, usize, Tok)>, ParseError> {
    use super::parse::{lex, Tok as Scalar, SCALAR_OPERATORS};
    let operators = format!("{SCALAR_OPERATORS}[]");
    let kind = |t: Scalar| match t {
        Scalar::Num(_) | Scalar::Degrees(_) => Tok::Num,
        Scalar::Ident(_) => Tok::Ident,
        Scalar::Op(c) => Tok::Op(c),
    };
    Ok(lex(s, &operators)?.into_iter().map(|t| (t.start, t.end, kind(t.tok))).collect())
}

/// The named matrix functions a caller gives [`parse_value`]: `Some(result)` for a name it knows, `None` otherwise.
pub type MatrixFunctions<'f> = &'f dyn Fn(&str, &[Value]) -> Option<Result<Value, String>>;

struct Parser<'a> {
    src: &'a str,
    toks: Vec<(usize, usize, Tok)>,
    pos: usize,
    functions: MatrixFunctions<'a>,
    /// How many factors are open (bounded as in [`super::parse`]).
    depth: usize,
}

impl Parser<'_> {
    fn peek(&self) -> Option<Tok> {
        self.toks.get(self.pos).map(|t| t.2)
    }
    fn offset(&self) -> usize {
        self.toks.get(self.pos).map_or(self.src.len(), |t| t.0)
    }
    fn fail<T>(&self, offset: usize, message: impl Into<String>) -> Result<T, ParseError> {
        Err(ParseError { offset, message: message.into() })
    }
    fn eat(&mut self, op: char) -> bool {
        if self.peek() == Some(Tok::Op(op)) {
            self.pos += 1;
            true
        } else {
            false
        }
    }
    fn expect(&mut self, op: char) -> Result<(), ParseError> {
        if self.eat(op) {
            Ok(())
        } else {
            self.fail(self.offset(), format!("expected `{op}`"))
        }
    }
    /// Applies a value operation, locating its error at `at`.
    fn op(&self, at: usize, r: Result<Value, String>) -> Result<Value, ParseError> {
        r.or_else(|m| self.fail(at, m))
    }

    fn sum(&mut self) -> Result<Value, ParseError> {
        let mut acc = self.product()?;
        loop {
            let at = self.offset();
            if self.eat('+') {
                let rhs = self.product()?;
                acc = self.op(at, add(&acc, &rhs))?;
            } else if self.eat('-') {
                let rhs = self.product()?;
                acc = self.op(at, sub(&acc, &rhs))?;
            } else {
                return Ok(acc);
            }
        }
    }
    fn product(&mut self) -> Result<Value, ParseError> {
        let mut acc = self.unary()?;
        loop {
            let at = self.offset();
            if self.eat('*') {
                let rhs = self.unary()?;
                acc = self.op(at, mul(&acc, &rhs))?;
            } else if self.eat('/') {
                let den_at = self.offset();
                let rhs = self.unary()?;
                let c = match constant(&rhs) {
                    Some(c) if !c.is_zero() => c,
                    Some(_) => return self.fail(den_at, "division by zero"),
                    None => {
                        return self.fail(
                            den_at,
                            format!(
                                "division by {}: only constants divide in the exact algebra",
                                rhs.describe().replace("a scalar", "a non-constant")
                            ),
                        )
                    }
                };
                acc = mul(&acc, &Value::Scalar(TrigPoly::constant(Q::one() / c))).expect("scaling always fits");
            } else if matches!(self.peek(), Some(Tok::Ident | Tok::Num | Tok::Op('(' | '['))) {
                // side by side: `Rz(a) Ry(b)`
                let rhs = self.unary()?;
                acc = self.op(at, mul(&acc, &rhs))?;
            } else {
                return Ok(acc);
            }
        }
    }
    fn unary(&mut self) -> Result<Value, ParseError> {
        self.depth += 1;
        let out = if self.depth > super::parse::MAX_DEPTH {
            let at = self.offset();
            self.fail(at, format!("the expression nests deeper than {} levels", super::parse::MAX_DEPTH))
        } else {
            self.unary_inner()
        };
        self.depth -= 1;
        out
    }
    fn unary_inner(&mut self) -> Result<Value, ParseError> {
        if self.eat('-') {
            return Ok(neg(&self.unary()?));
        }
        if self.eat('+') {
            return self.unary();
        }
        self.power()
    }
    fn power(&mut self) -> Result<Value, ParseError> {
        let mut base = self.atom()?;
        while self.eat('^') {
            let at = self.offset();
            if let Some(&(s, e, Tok::Ident)) = self.toks.get(self.pos) {
                if &self.src[s..e] == "T" {
                    self.pos += 1;
                    base = match base {
                        Value::Matrix(m) => Value::Matrix(m.transpose()),
                        scalar => scalar,
                    };
                    continue;
                }
            }
            let exponent = self.unary()?;
            let k = constant(&exponent).and_then(|q| q.to_i64());
            let Some(k) = k else { return self.fail(at, "an exponent must be a whole number or T (transpose)") };
            base = self.op(at, power(&base, k))?;
        }
        Ok(base)
    }
    /// A piece of the scalar notation, from byte `start` to `end`, read by [`parse`].
    fn scalar(&self, start: usize, end: usize) -> Result<Value, ParseError> {
        let text = &self.src[start..end];
        let e = parse(text).map_err(|e| ParseError { offset: start + e.offset, message: e.message })?;
        let p = e.to_trig().map_err(|m| ParseError {
            offset: start,
            message: format!("`{text}` is outside the exact algebra ({m}); check decides identities of polynomials in symbols, cos and sin"),
        })?;
        Ok(Value::Scalar(p))
    }
    fn atom(&mut self) -> Result<Value, ParseError> {
        let at = self.offset();
        match self.toks.get(self.pos).copied() {
            None => self.fail(at, "unexpected end of expression"),
            Some((s, e, Tok::Num)) => {
                self.pos += 1;
                self.scalar(s, e)
            }
            Some((_, _, Tok::Op('('))) => {
                self.pos += 1;
                let v = self.sum()?;
                self.expect(')')?;
                Ok(v)
            }
            Some((_, _, Tok::Op('['))) => self.literal(),
            Some((s, e, Tok::Ident)) => {
                self.pos += 1;
                let name = &self.src[s..e];
                if self.peek() != Some(Tok::Op('(')) {
                    return self.scalar(s, e);
                }
                if SCALAR_FUNCTIONS.contains(&name) {
                    let close = self.matching_paren()?;
                    return self.scalar(s, close);
                }
                self.pos += 1;
                let mut args = vec![self.sum()?];
                while self.eat(',') {
                    args.push(self.sum()?);
                }
                self.expect(')')?;
                self.call(s, name, &args)
            }
            Some((_, _, Tok::Op(c))) => self.fail(at, format!("expected a number, a name, `(` or `[`, found `{c}`")),
        }
    }
    /// Skips from the `(` at the cursor to just past its `)`, returning the byte offset past it.
    fn matching_paren(&mut self) -> Result<usize, ParseError> {
        let open = self.offset();
        let mut depth = 0usize;
        while let Some(&(_, e, t)) = self.toks.get(self.pos) {
            self.pos += 1;
            match t {
                Tok::Op('(') => depth += 1,
                Tok::Op(')') => {
                    depth -= 1;
                    if depth == 0 {
                        return Ok(e);
                    }
                }
                _ => {}
            }
        }
        self.fail(open, "this `(` is never closed")
    }
    fn call(&self, at: usize, name: &str, args: &[Value]) -> Result<Value, ParseError> {
        let one_matrix = |f: &dyn Fn(&Matrix) -> Result<Matrix, String>| -> Result<Value, String> {
            match args {
                [Value::Matrix(m)] => Ok(Value::Matrix(f(m)?)),
                _ => Err(format!("{name} takes one matrix")),
            }
        };
        let r = match name {
            "transpose" => one_matrix(&|m| Ok(m.transpose())),
            "inv" => one_matrix(&Matrix::rigid_inverse),
            _ => match (self.functions)(name, args) {
                Some(r) => r,
                None => return self.fail(at, format!("unknown function `{name}`")),
            },
        };
        r.map_err(|m| ParseError { offset: at, message: format!("{name}: {m}") })
    }
    /// `[[a, b], [c, d]]` or the column `[x, y, z]`.
    fn literal(&mut self) -> Result<Value, ParseError> {
        let at = self.offset();
        self.expect('[')?;
        let mut rows: Vec<(usize, Vec<TrigPoly>)> = Vec::new();
        if self.peek() == Some(Tok::Op('[')) {
            loop {
                let row_at = self.offset();
                self.expect('[')?;
                rows.push((row_at, self.entries()?));
                self.expect(']')?;
                if !self.eat(',') {
                    break;
                }
            }
        } else {
            rows = self.entries()?.into_iter().map(|e| (at, vec![e])).collect();
        }
        self.expect(']')?;
        let cols = rows[0].1.len();
        if let Some((row_at, r)) = rows.iter().find(|(_, r)| r.len() != cols) {
            return self.fail(*row_at, format!("this row has {} entries, the first has {cols}", r.len()));
        }
        let n = rows.len();
        Ok(Value::Matrix(Matrix::new(n, cols, rows.into_iter().flat_map(|(_, r)| r).collect())))
    }
    fn entries(&mut self) -> Result<Vec<TrigPoly>, ParseError> {
        let mut out = Vec::new();
        loop {
            let at = self.offset();
            match self.sum()? {
                Value::Scalar(s) => out.push(s),
                Value::Matrix(m) => {
                    return self.fail(at, format!("a matrix entry must be a scalar, found a {}", m.shape()))
                }
            }
            if !self.eat(',') {
                return Ok(out);
            }
        }
    }
}

/// Reads a scalar or matrix expression. `functions(name, args)` evaluates the named matrix functions it knows
/// (`None` for a name it does not know); `transpose` and `inv` are built in, and `cos sin sqrt atan2 abs` with
/// everything else scalar go to [`parse`].
///
/// # Errors
/// A [`ParseError`] saying what was expected where, including shape mismatches and anything outside the exact
/// algebra (`sqrt`, division by a non-constant).
///
/// # Example
/// ```
/// use kingen::sym::{parse_value, Value};
/// let none = |_: &str, _: &[Value]| None;
/// let a = parse_value("[[c1, -s1], [s1, c1]] * [[c2, -s2], [s2, c2]]", &none).unwrap();
/// let b = parse_value("[[c12, -s12], [s12, c12]]", &none).unwrap();
/// assert!(a.difference(&b).unwrap().is_zero());
/// ```
pub fn parse_value(s: &str, functions: MatrixFunctions<'_>) -> Result<Value, ParseError> {
    let toks = lex(s)?;
    let mut p = Parser { src: s, toks, pos: 0, functions, depth: 0 };
    if p.toks.is_empty() {
        return p.fail(0, "empty expression");
    }
    let v = p.sum()?;
    if p.pos < p.toks.len() {
        return p.fail(p.offset(), "expected an operator or the end of the expression");
    }
    Ok(v)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn none(_: &str, _: &[Value]) -> Option<Result<Value, String>> {
        None
    }
    fn v(s: &str) -> Value {
        parse_value(s, &none).unwrap_or_else(|e| panic!("{s}: {e}"))
    }
    fn equal(a: &str, b: &str) -> bool {
        v(a).difference(&v(b)).unwrap().is_zero()
    }

    #[test]
    fn scalars_and_matrices() {
        assert!(equal("c1*c2 - s1*s2", "c12"));
        assert!(equal("2 a b / 4", "a*b/2"));
        assert!(equal("-x^2", "-(x*x)"));
        assert!(equal("[[1, 2], [3, 4]]^T", "transpose([[1, 2], [3, 4]])"));
        assert!(equal("[[0, -1], [1, 0]]^2", "-[[1, 0], [0, 1]]"));
        assert!(equal("[a, b] + [[b], [a]]", "(a + b) [1, 1]"));
        assert!(equal("inv([[c1, -s1, 0], [s1, c1, 0], [0, 0, 1]])", "[[c1, s1, 0], [-s1, c1, 0], [0, 0, 1]]"));
        assert!(equal("[[c1, -s1, 0], [s1, c1, 0], [0, 0, 1]]^-1", "[[c1, s1, 0], [-s1, c1, 0], [0, 0, 1]]"));
        let t = "[[c1, -s1, 0, a], [s1, c1, 0, b], [0, 0, 1, d], [0, 0, 0, 1]]";
        assert!(equal(&format!("{t} inv({t})"), "[[1,0,0],[0,1,0],[0,0,1]]"), "3x3 meets 4x4 as [R 0; 0 1]");
        assert!(!equal("[[1, 2], [3, 4]]", "[[1, 2], [3, 5]]"));
        // one lexer with the scalar notation: `90deg` is a number of degrees here too, not 90 times `deg`
        assert!(equal("[[90deg, 2 * 45deg]]", "[[pi/2, pi/2]]"));
    }

    #[test]
    fn errors_say_where() {
        let at = |s: &str| parse_value(s, &none).unwrap_err();
        assert_eq!(at("[[1, 2], [3]]").offset, 9);
        assert!(at("[[1, 2], [3]]").message.contains("entries"));
        assert!(at("a / b").message.contains("only constants"));
        assert_eq!(at("1 + sqrt(x)").offset, 4);
        assert!(at("1 + sqrt(x)").message.contains("outside the exact algebra"));
        assert!(at("foo(1)").message.contains("unknown function `foo`"));
        assert!(at("[[1, 2]] * [[1, 2]]").message.contains("cannot multiply"));
        assert!(at("[[1, 2], [3, 4]] + 1").message.contains("cannot add"));
        assert!(at("inv([[1, 2], [3, 4]])").message.contains("rigid"));
        assert!(at("cos(q1").message.contains("never closed"));
        assert!(at("(a").message.contains("`)`"));
        assert!(at("a $").message.contains("unexpected character"));
        assert!(at("").message.contains("empty"));
        assert!(v("[1, 2]").difference(&v("3")).is_err());
    }
}
