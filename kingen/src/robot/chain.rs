//! General chains: a robot given as a product of elementary motions, `Rz(q1) Tz(0.3) Tx(a2) Rx(pi/2) Rz(q2)`,
//! instead of DH rows (a sensor head on a mobile base: `Tx(x) Ty(y) Rz(yaw) Tz(h) Rz(q1) Ry(q2)`).
//!
//! The joint variables are `q1 .. qn`, numbered base to tip; each occurs once, in a single motion, as
//! `q_i + constant` (a rotation makes joint `i` revolute, a translation prismatic). Every other symbol is a
//! parameter. [`parse_chain`] checks all of this and says where the text breaks a rule.

use super::JointKind;
use crate::sym::{parse, Expr, Name, TrigPoly};
use std::fmt;

/// A coordinate axis.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Axis {
    /// The x axis.
    X,
    /// The y axis.
    Y,
    /// The z axis.
    Z,
}

impl Axis {
    /// `[X, Y, Z]`.
    pub const ALL: [Axis; 3] = [Axis::X, Axis::Y, Axis::Z];
    /// 0, 1, 2.
    #[must_use]
    pub fn index(self) -> usize {
        self as usize
    }
    /// `x`, `y`, `z`.
    #[must_use]
    pub fn letter(self) -> char {
        ['x', 'y', 'z'][self.index()]
    }
    /// The axis named by `x`, `y` or `z` (either case).
    #[must_use]
    pub fn from_letter(c: char) -> Option<Axis> {
        match c.to_ascii_lowercase() {
            'x' => Some(Axis::X),
            'y' => Some(Axis::Y),
            'z' => Some(Axis::Z),
            _ => None,
        }
    }
}

/// Turning about an axis or sliding along it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Motion {
    /// `Rx Ry Rz`: the amount is an angle.
    Rotation,
    /// `Tx Ty Tz`: the amount is a length.
    Translation,
}

/// One elementary motion of a chain, in the frame reached so far.
#[derive(Clone, Debug, PartialEq)]
pub struct Elementary {
    /// Rotation or translation.
    pub motion: Motion,
    /// About or along which axis of the current frame.
    pub axis: Axis,
    /// The angle or the length: `q_i + constant` for a joint, any parameter expression otherwise.
    pub amount: Expr,
}

impl Elementary {
    /// The joint `i` (1-based) whose variable `q_i` this motion carries, if any.
    #[must_use]
    pub fn joint(&self) -> Option<usize> {
        joint_variables(&self.amount).first().copied()
    }
    /// Revolute for a rotation, prismatic for a translation.
    #[must_use]
    pub fn kind(&self) -> JointKind {
        match self.motion {
            Motion::Rotation => JointKind::Revolute,
            Motion::Translation => JointKind::Prismatic,
        }
    }
}

impl fmt::Display for Elementary {
    /// `Rz(q1)`, `Tx(a2)`: the notation it is read from.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let m = if self.motion == Motion::Rotation { 'R' } else { 'T' };
        write!(f, "{m}{}({})", self.axis.letter(), crate::sym::text(&self.amount))
    }
}

/// The joint indices `i` of the variables `q_i` occurring in `e`, sorted, without repeats.
fn joint_variables(e: &Expr) -> Vec<usize> {
    let mut out = Vec::new();
    e.visit(&mut |x| {
        let names: Vec<Name> = match x {
            Expr::Sym(n) => vec![*n],
            Expr::Cos(a) | Expr::Sin(a) => a.terms().iter().map(|(n, _)| *n).collect(),
            _ => Vec::new(),
        };
        out.extend(names.iter().filter_map(Name::joint_index));
    });
    out.sort_unstable();
    out.dedup();
    out
}

/// A chain text that breaks a rule: where (byte offset into the text) and why.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ChainError {
    /// Byte offset into the chain text.
    pub offset: usize,
    /// What is wrong and what was expected.
    pub message: String,
}

impl fmt::Display for ChainError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} (at character {})", self.message, self.offset + 1)
    }
}
impl std::error::Error for ChainError {}

/// The elementary motion a name stands for: `Rx`/`Rotx` .. `Rz`/`Rotz`, `Tx`/`Transx` .. `Tz`/`Transz`.
#[must_use]
pub fn elementary_motion(name: &str) -> Option<(Motion, Axis)> {
    let (motion, rest) = if let Some(r) = name.strip_prefix("Rot") {
        (Motion::Rotation, r)
    } else if let Some(r) = name.strip_prefix("Trans") {
        (Motion::Translation, r)
    } else if let Some(r) = name.strip_prefix('R') {
        (Motion::Rotation, r)
    } else if let Some(r) = name.strip_prefix('T') {
        (Motion::Translation, r)
    } else {
        return None;
    };
    let mut chars = rest.chars();
    match (chars.next(), chars.next()) {
        (Some(c), None) => Axis::from_letter(c).map(|a| (motion, a)),
        _ => None,
    }
}

/// Reads a chain such as `"Rz(q1) Tz(0.3) Tx(a2) Rx(pi/2) Rz(q2)"`: motions separated by spaces or `*`.
///
/// # Errors
/// A [`ChainError`] at the motion that is malformed, whose amount is outside the algebra (a rotation angle must
/// be a whole combination of symbols, such as `q1 + pi/2`), that carries more than one joint variable or a joint
/// variable other than as `q_i + constant`, or whose joint comes out of order (`q1, q2, ..` from base to tip);
/// also when the chain has no joint variable at all.
///
/// # Example
/// ```
/// use kingen::robot::{parse_chain, Axis, Motion};
/// let chain = parse_chain("Tx(x) Ty(y) Rz(yaw) Tz(h) Rz(q1) Ry(q2)").unwrap();
/// assert_eq!(chain.len(), 6);
/// assert_eq!((chain[5].motion, chain[5].axis, chain[5].joint()), (Motion::Rotation, Axis::Y, Some(2)));
/// assert!(parse_chain("Rz(q1) Rx(q1)").is_err());
/// ```
pub fn parse_chain(text: &str) -> Result<Vec<Elementary>, ChainError> {
    let err = |offset: usize, message: String| ChainError { offset, message };
    let b = text.as_bytes();
    let mut i = 0;
    let mut out = Vec::new();
    let mut next_joint = 1;
    loop {
        while i < b.len() && (b[i].is_ascii_whitespace() || b[i] == b'*') {
            i += 1;
        }
        if i == b.len() {
            break;
        }
        let start = i;
        while i < b.len() && b[i].is_ascii_alphabetic() {
            i += 1;
        }
        let name = &text[start..i];
        let Some((motion, axis)) = elementary_motion(name) else {
            let found = if name.is_empty() {
                text[start..].chars().next().map_or(String::new(), String::from)
            } else {
                name.to_string()
            };
            return Err(err(
                start,
                format!("expected an elementary motion Rx Ry Rz Tx Ty Tz (or Rotx .. Transz), found `{found}`"),
            ));
        };
        if b.get(i) != Some(&b'(') {
            return Err(err(i, format!("expected `(` after {name}")));
        }
        let open = i;
        let mut depth = 0usize;
        let close = loop {
            match b.get(i) {
                None => return Err(err(open, format!("{name}: this `(` is never closed"))),
                Some(b'(') => depth += 1,
                Some(b')') => {
                    depth -= 1;
                    if depth == 0 {
                        break i;
                    }
                }
                _ => {}
            }
            i += 1;
        };
        i = close + 1;
        let inner = &text[open + 1..close];
        let amount = parse(inner).map_err(|e| err(open + 1 + e.offset, format!("{name}: {}", e.message)))?;
        let motion_text = &text[start..=close];
        let poly = amount.to_trig().map_err(|m| {
            err(start, format!("{motion_text}: {m}; an amount must be a polynomial in symbols, cos and sin"))
        })?;
        if motion == Motion::Rotation {
            TrigPoly::cos_sin_of(&poly).map_err(|m| err(start, format!("{motion_text}: {m}")))?;
        }
        match joint_variables(&amount).as_slice() {
            [] => {}
            [j] => {
                let q = Name::joint(*j);
                let rest = &poly - &TrigPoly::sym(q);
                if rest.names().contains(&q) {
                    return Err(err(
                        start,
                        format!("{motion_text}: the joint variable must enter as `{q} + constant`"),
                    ));
                }
                if *j != next_joint {
                    return Err(err(
                        start,
                        format!("{motion_text}: expected q{next_joint} next (joints are q1, q2, .. from base to tip, each in one motion)"),
                    ));
                }
                next_joint += 1;
            }
            many => {
                let names: Vec<String> = many.iter().map(|j| format!("q{j}")).collect();
                return Err(err(
                    start,
                    format!("{motion_text}: one motion may carry one joint variable, found {}", names.join(" and ")),
                ));
            }
        }
        out.push(Elementary { motion, axis, amount });
    }
    if out.is_empty() {
        return Err(err(0, "the chain is empty; expected motions such as `Rz(q1) Tz(0.3) Rx(q2)`".into()));
    }
    if next_joint == 1 {
        return Err(err(0, "the chain has no joint variable; name the joints q1, q2, .. (as in `Rz(q1)`)".into()));
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_motions_and_joints() {
        let c = parse_chain("Rz(q1) * Tz(0.3) Transx(a2) Rotx(pi/2) Rz(q2 - pi/2) Tz(q3)").unwrap();
        assert_eq!(c.len(), 6);
        let joints: Vec<_> = c.iter().map(Elementary::joint).collect();
        assert_eq!(joints, [Some(1), None, None, None, Some(2), Some(3)]);
        assert_eq!(c[5].kind(), JointKind::Prismatic);
        assert_eq!(c[2].to_string(), "Tx(a2)");
    }

    #[test]
    fn rejects_with_a_location() {
        let cases = [
            ("Rz(q1) Rx(q1)", 7, "expected q2"),
            ("Rz(q2)", 0, "expected q1"),
            ("Rz(q1 + q2)", 0, "one joint variable"),
            ("Rz(2*q1)", 0, "q1 + constant"),
            ("Tx(cos(q1))", 0, "q1 + constant"),
            ("Rz(q1) Qx(3)", 7, "elementary motion"),
            ("Rz(q1) Rx", 9, "expected `(`"),
            ("Rz(q1) Rx(a", 9, "never closed"),
            ("Rz(q1) Rx(a +)", 13, "Rx:"),
            ("Rz(x^2) Rz(q1)", 0, "not a linear combination"),
            ("Tx(a/b) Rz(q1)", 0, "division"),
            ("Tx(a)", 0, "no joint variable"),
            ("  ", 0, "empty"),
        ];
        for (text, offset, what) in cases {
            let e = parse_chain(text).unwrap_err();
            assert_eq!(e.offset, offset, "{text}: {e}");
            assert!(e.message.contains(what), "{text}: {e}");
        }
    }
}
