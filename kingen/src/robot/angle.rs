//! Reading the angles of a robot description exactly: decimals that are multiples of pi written out
//! (`1.5707963267948966`, `1.570796325`) become the multiple (`pi/2`), degrees become exact multiples of pi.
//!
//! Exporters write `pi/2` as a float, so a table read literally would carry `cos(1.5707963267948966)` atoms and a
//! forest of `6.1e-17` terms where a textbook has `c23`. Snapping is a decision made for the user, so it is
//! reported ([`Snapped`]) for the command line to say once, and it can be turned off.

use super::{Joint, JointKind};
use crate::sym::{pi_name, Atom, Expr, TrigPoly, Q};

/// How close (in radians) a decimal must be to a multiple of pi/12 to be read as that multiple.
pub const SNAP_TOLERANCE: f64 = 1e-8;

/// How the angles of a description are written.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct AngleReading {
    /// Angles are in degrees (`angles = "degrees"` in a robot file).
    pub degrees: bool,
    /// Decimals within [`SNAP_TOLERANCE`] of `k*pi/12` are read as that multiple (on unless the user keeps
    /// angles as written).
    pub snap: bool,
}

impl Default for AngleReading {
    fn default() -> Self {
        AngleReading { degrees: false, snap: true }
    }
}

/// A decimal read as a multiple of pi: what was written and what it was read as.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Snapped {
    /// The number as written, such as `1.570796325`.
    pub written: String,
    /// The multiple it was read as, such as `pi/2`.
    pub read_as: String,
}

/// `k*pi/12` as an expression, in lowest terms (`pi/2`, `-pi`, `2*pi/3`, `0`).
#[must_use]
pub fn pi_multiple(twelfths: i64) -> Expr {
    let k = Q::new(twelfths, 12);
    if k.is_zero() {
        return Expr::int(0);
    }
    Expr::mul(vec![Expr::Num(k), Expr::Sym(pi_name())])
}

/// The text of `k*pi/12`: `pi/2`, `-pi/4`, `2*pi/3`.
#[must_use]
pub fn pi_multiple_text(twelfths: i64) -> String {
    crate::sym::name::pi_text(&Q::new(twelfths, 12))
}

/// The exact angle of a decimal number of radians: the nearest multiple of pi/12 when it is within
/// [`SNAP_TOLERANCE`] and `snap` is on (then `Some` says what was decided), else the rational itself.
/// An exact zero, or a multiple written exactly (`0`), is not reported.
///
/// # Example
/// ```
/// use kingen::robot::exact_radians;
/// use kingen::sym::{parse, Q};
/// let (e, snapped) = exact_radians(&Q::parse_decimal("1.570796325").unwrap(), "1.570796325", true);
/// assert_eq!(e.to_trig(), parse("pi/2").unwrap().to_trig());
/// assert_eq!(snapped.unwrap().read_as, "pi/2");
/// let (e, snapped) = exact_radians(&Q::parse_decimal("0.3").unwrap(), "0.3", true);
/// assert_eq!((e, snapped), (parse("0.3").unwrap(), None));
/// ```
#[must_use]
pub fn exact_radians(value: &Q, written: &str, snap: bool) -> (Expr, Option<Snapped>) {
    if value.is_zero() {
        return (Expr::int(0), None);
    }
    let x = value.to_f64();
    if snap && x.is_finite() {
        let k = (x * 12.0 / std::f64::consts::PI).round();
        if k.abs() < 1e6 && (x - k * std::f64::consts::PI / 12.0).abs() <= SNAP_TOLERANCE {
            let k = k as i64;
            if k == 0 {
                // a tiny decimal such as 6.1e-17 is an exporter's zero
                return (Expr::int(0), Some(Snapped { written: written.to_string(), read_as: "0".into() }));
            }
            return (pi_multiple(k), Some(Snapped { written: written.to_string(), read_as: pi_multiple_text(k) }));
        }
    }
    (Expr::Num(value.clone()), None)
}

/// An angle of `value` degrees, exactly: `value/180 * pi`.
#[must_use]
pub fn exact_degrees(value: &Q) -> Expr {
    if value.is_zero() {
        return Expr::int(0);
    }
    Expr::mul(vec![Expr::Num(value.clone() * Q::new(1, 180)), Expr::Sym(pi_name())])
}

/// The angle `e` with its rational constant part read in degrees (`reading.degrees`) or, in radians, as the
/// multiple of pi it is within [`SNAP_TOLERANCE`] of (`reading.snap`; then `Some` says so); `e` itself when it has
/// no rational constant part, nothing changes, or it is not a linear combination of symbols. `written` is how
/// the user wrote the number, for the note.
///
/// # Example
/// ```
/// use kingen::robot::{read_angle, AngleReading};
/// use kingen::sym::parse;
/// let (e, note) = read_angle(&parse("q1 + 1.5707963267948966").unwrap(), "1.5707963267948966", AngleReading::default());
/// assert_eq!(e.to_trig(), parse("q1 + pi/2").unwrap().to_trig());
/// assert!(note.is_some());
/// let degrees = AngleReading { degrees: true, snap: false };
/// assert_eq!(read_angle(&parse("-90").unwrap(), "-90", degrees).0.to_trig(), parse("-pi/2").unwrap().to_trig());
/// ```
#[must_use]
pub fn read_angle(e: &Expr, written: &str, reading: AngleReading) -> (Expr, Option<Snapped>) {
    let unchanged = (e.clone(), None);
    let Ok(p) = e.to_trig() else { return unchanged };
    let Some((symbols, constant)) = split_linear(&p) else { return unchanged };
    if constant.is_zero() {
        return unchanged;
    }
    let (new_constant, snapped) = if reading.degrees {
        (exact_degrees(&constant), None)
    } else {
        match exact_radians(&constant, written, reading.snap) {
            (c, Some(snap)) => (c, Some(snap)),
            (_, None) => return unchanged,
        }
    };
    (Expr::add([symbols, vec![new_constant]].concat()), snapped)
}

/// Reads the angle columns (`alpha`, `theta`, a revolute joint's `offset`) of a DH table given as values rather
/// than as file text (the macro's inline table) by [`read_angle`]; one note per decimal read as a multiple of pi.
#[must_use]
pub fn read_table_angles(joints: &mut [Joint], reading: AngleReading) -> Vec<String> {
    let mut notes = Vec::new();
    for (i, j) in joints.iter_mut().enumerate() {
        let revolute = j.kind == JointKind::Revolute;
        let fields: [(&str, &mut Expr, bool); 3] =
            [("alpha", &mut j.alpha, true), ("theta", &mut j.theta, true), ("offset", &mut j.offset, revolute)];
        for (name, e, is_angle) in fields {
            if !is_angle {
                continue;
            }
            let written = crate::sym::text(e);
            let (read, snapped) = read_angle(e, &written, reading);
            if let Some(s) = snapped {
                notes.push(format!("joint {}, {name}: {} read as {}", i + 1, s.written, s.read_as));
            }
            *e = read;
        }
    }
    notes
}

/// A linear angle `sum k_j x_j + c` as its symbol terms (as expressions) and its rational constant `c`; `None`
/// when `p` has a `cos`/`sin` atom or a product.
fn split_linear(p: &TrigPoly) -> Option<(Vec<Expr>, Q)> {
    let mut symbols = Vec::new();
    let mut constant = Q::zero();
    for (m, c) in p.poly().terms() {
        match m.pairs() {
            [] => constant = c.clone(),
            [(Atom::Sym(n), 1)] => symbols.push(Expr::mul(vec![Expr::Num(c.clone()), Expr::Sym(*n)])),
            _ => return None,
        }
    }
    Some((symbols, constant))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sym::parse;

    fn snap(s: &str) -> Option<String> {
        exact_radians(&Q::parse_decimal(s).unwrap(), s, true).1.map(|s| s.read_as)
    }

    #[test]
    fn multiples_of_pi_written_as_decimals() {
        assert_eq!(snap("1.5707963267948966").as_deref(), Some("pi/2"));
        assert_eq!(snap("1.57079632679").as_deref(), Some("pi/2"));
        assert_eq!(snap("-3.14159265").as_deref(), Some("-pi"));
        assert_eq!(snap("0.7853981633974483").as_deref(), Some("pi/4"));
        assert_eq!(snap("2.0943951023931953").as_deref(), Some("2*pi/3"));
        assert_eq!(snap("6.123e-17").as_deref(), Some("0"));
        assert_eq!(snap("1.5707"), None, "1e-4 away is a real angle");
        assert_eq!(snap("0.3"), None);
        let (e, s) = exact_radians(&Q::parse_decimal("1.5707963267948966").unwrap(), "x", false);
        assert_eq!((e, s), (Expr::Num(Q::parse_decimal("1.5707963267948966").unwrap()), None));
    }

    #[test]
    fn degrees_are_exact_multiples_of_pi() {
        assert_eq!(exact_degrees(&Q::from(-90)).to_trig(), parse("-pi/2").unwrap().to_trig());
        assert_eq!(exact_degrees(&Q::parse_decimal("22.5").unwrap()).to_trig(), parse("pi/8").unwrap().to_trig());
    }
}
