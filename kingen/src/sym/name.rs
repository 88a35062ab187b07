//! Symbol names: short, copyable, ordered by their bytes; and constant angles, typed atoms holding their value.
//!
//! A symbol's name is stored inline (no allocation, no global interner), so atoms and monomials are plain values
//! whose order does not depend on which thread saw a name first; that keeps every printed form byte-stable.
//!
//! A constant angle (`0.3`, `pi/12`, `1.2345678901234567`: a twist or an offset that is not a multiple of pi/2)
//! is an angle of the canonical algebra too, but it is a number, not a symbol: [`Name::constant_angle`] keeps its
//! exact value (rational radians plus a rational multiple of pi) in a process-wide table, of any length, and the
//! name holds only the index. Equal values share one entry, so `==` is equality of the values; the order compares
//! the printed value, never the index, so it too is the same in every run.

use super::Q;
use std::cmp::Ordering;
use std::collections::HashMap;
use std::fmt;
use std::hash::{Hash, Hasher};
use std::sync::{OnceLock, RwLock};

/// The name of `det M` in the closed-form forward dynamics (printed `\det M` in LaTeX).
pub const DET_M: &str = "det_M";

/// The longest name in bytes.
pub const MAX_NAME_LEN: usize = 23;

/// A symbol's name, such as `q1`, `a2`, `L1` or `alpha`, or a constant angle ([`Name::constant_angle`]).
#[derive(Clone, Copy)]
pub struct Name {
    /// The text's length, or [`CONSTANT`] for a constant angle (whose index is in the first four bytes).
    len: u8,
    bytes: [u8; MAX_NAME_LEN],
}

/// How many bytes of a constant angle's text its name holds, after its index and length.
const CONSTANT_PREFIX: usize = MAX_NAME_LEN - 5;
/// The `len` marking a constant angle.
const CONSTANT: u8 = u8::MAX;
/// The `len` marking a cumulative angle (whose first and last joint are in the first four bytes, its text after).
const RUN: u8 = u8::MAX - 1;
/// The `len` marking a derivation's temporary (its index in the first four bytes, its text `$k` after).
const TEMPORARY: u8 = u8::MAX - 2;

/// The exact value of a constant angle: `radians + pi_multiple * pi`.
#[derive(Debug)]
struct ConstantAngle {
    radians: Q,
    pi_multiple: Q,
    /// The value as printed (`0.3`, `pi/12`, `0.3+pi/4`).
    text: String,
}

type AngleTable = (Vec<&'static ConstantAngle>, HashMap<(Q, Q), u32>);

fn angle_table() -> &'static RwLock<AngleTable> {
    static TABLE: OnceLock<RwLock<AngleTable>> = OnceLock::new();
    TABLE.get_or_init(|| RwLock::new((Vec::new(), HashMap::new())))
}

/// `k pi` as text: `pi`, `pi/12`, `5*pi/12`, `-pi/4`.
pub(crate) fn pi_text(k: &Q) -> String {
    let (n, d) = k.parts();
    let sign = if k.is_negative() { "-" } else { "" };
    let n = n.magnitude().to_string();
    let head = if n == "1" { format!("{sign}pi") } else { format!("{sign}{n}*pi") };
    if d == 1.into() {
        head
    } else {
        format!("{head}/{d}")
    }
}

impl PartialEq for Name {
    fn eq(&self, other: &Name) -> bool {
        self.len == other.len && self.bytes == other.bytes
    }
}
impl Eq for Name {}
impl Hash for Name {
    fn hash<H: Hasher>(&self, h: &mut H) {
        self.len.hash(h);
        self.bytes.hash(h);
    }
}
impl Ord for Name {
    /// By the text's length, then its bytes (a constant angle by its printed value), then symbols before
    /// constants: the same order in every run, whatever order the constants were made in. Cumulative angles
    /// come after every other name, by their first joint, then their last.
    fn cmp(&self, other: &Name) -> Ordering {
        match (self.angle_run(), other.angle_run()) {
            (Some(a), Some(b)) => return a.cmp(&b),
            (Some(_), None) => return Ordering::Greater,
            (None, Some(_)) => return Ordering::Less,
            (None, None) => {}
        }
        let plain = |n: &Name| n.len != CONSTANT && n.len != TEMPORARY;
        if plain(self) && plain(other) {
            return self.len.cmp(&other.len).then_with(|| self.bytes.cmp(&other.bytes));
        }
        // the order of `order_key`, from what the names hold: a constant's text is looked up (under a lock) only
        // when two constants of one length share their first `CONSTANT_PREFIX` bytes
        if let (Some(a), Some(b)) = (self.held_key(), other.held_key()) {
            let ord = a.0.cmp(&b.0).then(a.1.cmp(&b.1)).then_with(|| a.2.cmp(b.2));
            if ord != Ordering::Equal || (a.3 && b.3) {
                return ord;
            }
        }
        self.order_key().cmp(&other.order_key())
    }
}
impl PartialOrd for Name {
    fn partial_cmp(&self, other: &Name) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

impl Name {
    /// Makes a name; `None` when it is empty, too long, or not an identifier (letters, digits, `_`, not starting
    /// with a digit).
    #[must_use]
    pub fn new(s: &str) -> Option<Name> {
        if s.is_empty() || s.len() > MAX_NAME_LEN {
            return None;
        }
        let mut chars = s.chars();
        let first = chars.next()?;
        if !(first.is_ascii_alphabetic() || first == '_') || !chars.all(|c| c.is_ascii_alphanumeric() || c == '_') {
            return None;
        }
        Some(Name::raw(s))
    }

    /// Makes a name of any text up to `MAX_NAME_LEN` (23) bytes (display-only names such as `q1+q2`).
    ///
    /// # Panics
    /// When the text is longer than `MAX_NAME_LEN` (23 bytes).
    #[must_use]
    pub fn raw(s: &str) -> Name {
        assert!(s.len() <= MAX_NAME_LEN, "name too long: {s}");
        let mut bytes = [0u8; MAX_NAME_LEN];
        bytes[..s.len()].copy_from_slice(s.as_bytes());
        Name { len: s.len() as u8, bytes }
    }

    /// The constant angle `radians + pi_multiple * pi`, a typed atom holding its exact value (any length).
    /// The caller keeps it in a normal form (the canonical algebra uses values in `(0, pi/4]` plus radians, see
    /// [`super::TrigPoly::cos_sin_of`]), so that equal angles are one atom.
    #[must_use]
    pub fn constant_angle(radians: Q, pi_multiple: Q) -> Name {
        let key = (radians, pi_multiple);
        let found = angle_table().read().ok().and_then(|t| t.1.get(&key).map(|i| (*i, t.0[*i as usize])));
        let (index, entry) = match found {
            Some(found) => found,
            None => {
                let mut t = angle_table().write().unwrap_or_else(std::sync::PoisonError::into_inner);
                match t.1.get(&key) {
                    Some(i) => (*i, t.0[*i as usize]),
                    None => {
                        let (r, k) = &key;
                        let r_text = r.decimal_text().unwrap_or_else(|| r.to_string());
                        let text = match (r.is_zero(), k.is_zero()) {
                            (_, true) => r_text,
                            (true, false) => pi_text(k),
                            (false, false) => {
                                let sign = if k.is_negative() { "" } else { "+" };
                                format!("{r_text}{sign}{}", pi_text(k))
                            }
                        };
                        let entry: &'static ConstantAngle = Box::leak(Box::new(ConstantAngle {
                            radians: key.0.clone(),
                            pi_multiple: key.1.clone(),
                            text,
                        }));
                        let i = u32::try_from(t.0.len()).expect("fewer than 2^32 distinct constant angles");
                        t.0.push(entry);
                        t.1.insert(key, i);
                        (i, entry)
                    }
                }
            }
        };
        let text = &entry.text;
        // the index, then what ordering needs without the table: the text's length (255: that or more) and its
        // first bytes, both fixed by the index, so equal names still have equal bytes
        let mut bytes = [0u8; MAX_NAME_LEN];
        bytes[..4].copy_from_slice(&index.to_le_bytes());
        bytes[4] = u8::try_from(text.len()).unwrap_or(u8::MAX);
        let prefix = text.len().min(CONSTANT_PREFIX);
        bytes[5..5 + prefix].copy_from_slice(&text.as_bytes()[..prefix]);
        Name { len: CONSTANT, bytes }
    }

    /// The cumulative angle `q{first} + q{first+1} + ... + q{last}` (`first < last`, 1-based) of a run of joints
    /// turning about one axis: an angle of the canonical algebra in its own right (see
    /// [`super::TrigPoly::expand_runs`] for the algebra's rules), printed as `c123` by the presentation layer.
    ///
    /// # Panics
    /// When `first >= last` or `last` is above 65,535.
    #[must_use]
    pub fn cumulative_angle(first: usize, last: usize) -> Name {
        assert!(first < last && last <= usize::from(u16::MAX), "a run of joints q{first}..q{last}");
        let text = if last == first + 1 { format!("q{first}+q{last}") } else { format!("q{first}+..+q{last}") };
        let mut bytes = [0u8; MAX_NAME_LEN];
        bytes[..2].copy_from_slice(&(first as u16).to_le_bytes());
        bytes[2..4].copy_from_slice(&(last as u16).to_le_bytes());
        bytes[4..4 + text.len()].copy_from_slice(text.as_bytes());
        Name { len: RUN, bytes }
    }

    /// The derivation's temporary number `k` (printed `$k`; no symbol a robot file can hold is one), ordered
    /// as its text.
    ///
    /// # Panics
    /// When `k` is 2^32 or more.
    #[must_use]
    pub fn temporary(k: usize) -> Name {
        let text = format!("${k}");
        let mut bytes = [0u8; MAX_NAME_LEN];
        bytes[..4].copy_from_slice(&u32::try_from(k).expect("fewer than 2^32 temporaries").to_le_bytes());
        bytes[4..4 + text.len()].copy_from_slice(text.as_bytes());
        Name { len: TEMPORARY, bytes }
    }

    /// `Some(k)` for the temporary [`Name::temporary`]`(k)`.
    #[must_use]
    pub fn temporary_index(&self) -> Option<usize> {
        (self.len == TEMPORARY)
            .then(|| u32::from_le_bytes([self.bytes[0], self.bytes[1], self.bytes[2], self.bytes[3]]) as usize)
    }

    /// `Some((first, last))` for the cumulative angle `q{first} + ... + q{last}`.
    #[must_use]
    pub fn angle_run(&self) -> Option<(usize, usize)> {
        (self.len == RUN).then(|| {
            let w = |i: usize| usize::from(u16::from_le_bytes([self.bytes[i], self.bytes[i + 1]]));
            (w(0), w(2))
        })
    }

    /// The order of a name among names that include constant angles: by the length of the text, a constant's
    /// counted one longer (the order it had when constants were written with a leading `#`, which keeps every
    /// canonical form and so every printed output as it was), then constants before symbols, then the text.
    fn order_key(&self) -> (usize, bool, &str) {
        // (a temporary orders as its text, as any symbol)
        let text = self.as_str();
        if self.is_constant_angle() {
            (text.len() + 1, false, text)
        } else {
            (text.len(), true, text)
        }
    }

    /// `order_key` as far as the name's own bytes tell it, and whether that is all of it: a constant's
    /// length and first bytes (all of it when its text is that short), a temporary's or symbol's whole text;
    /// `None` for a constant of 255 bytes or more, whose length it does not hold.
    fn held_key(&self) -> Option<(usize, bool, &[u8], bool)> {
        if self.len != CONSTANT {
            let text = self.as_str();
            return Some((text.len(), true, text.as_bytes(), true));
        }
        let len = usize::from(self.bytes[4]);
        let prefix = len.min(CONSTANT_PREFIX);
        (len < usize::from(u8::MAX)).then(|| (len + 1, false, &self.bytes[5..5 + prefix], len <= CONSTANT_PREFIX))
    }

    fn constant_entry(&self) -> Option<&'static ConstantAngle> {
        if self.len != CONSTANT {
            return None;
        }
        let index = u32::from_le_bytes([self.bytes[0], self.bytes[1], self.bytes[2], self.bytes[3]]) as usize;
        let t = angle_table().read().unwrap_or_else(std::sync::PoisonError::into_inner);
        t.0.get(index).copied()
    }

    /// `cos^2` of the constant angle `pi/4` (1/2) or `pi/6` (3/4): the angles whose cosine the canonical
    /// algebra keeps as an atom with a rational square (their sines are `cos(pi/4)` and `1/2`). Read from the
    /// name's own bytes, as it is asked in every reduction.
    #[must_use]
    pub fn constant_cos_square(&self) -> Option<Q> {
        if self.len != CONSTANT {
            return None;
        }
        match &self.bytes[4..9] {
            [4, b'p', b'i', b'/', b'4'] => Some(Q::new(1, 2)),
            [4, b'p', b'i', b'/', b'6'] => Some(Q::new(3, 4)),
            _ => None,
        }
    }

    /// True for a constant angle.
    #[must_use]
    pub fn is_constant_angle(&self) -> bool {
        self.len == CONSTANT
    }

    /// True for a name with a value of its own, `pi` or a constant angle: no variable or parameter.
    #[must_use]
    pub fn has_own_value(&self) -> bool {
        self.is_constant_angle() || self.as_str() == "pi"
    }

    /// A constant angle's exact value `(radians, pi_multiple)`.
    #[must_use]
    pub fn constant_angle_value(&self) -> Option<(Q, Q)> {
        self.constant_entry().map(|c| (c.radians.clone(), c.pi_multiple.clone()))
    }

    /// A constant angle's value in radians.
    #[must_use]
    pub fn constant_angle_f64(&self) -> Option<f64> {
        self.constant_entry().map(|c| c.radians.to_f64() + c.pi_multiple.to_f64() * std::f64::consts::PI)
    }

    /// The joint variable `q{i}` (1-based).
    #[must_use]
    pub fn joint(i: usize) -> Name {
        Name::raw(&format!("q{i}"))
    }

    /// The text of the name; a constant angle's is its value (`0.3`, `pi/12`, `0.3+pi/4`), which is not an
    /// identifier: ask [`Name::is_constant_angle`] before reading it as one.
    #[must_use]
    pub fn as_str(&self) -> &str {
        if let Some(c) = self.constant_entry() {
            return &c.text;
        }
        // Built only from `&str` prefixes, so always valid UTF-8.
        if self.len == RUN || self.len == TEMPORARY {
            let text = &self.bytes[4..];
            let end = text.iter().position(|b| *b == 0).unwrap_or(text.len());
            return std::str::from_utf8(&text[..end]).unwrap_or("?");
        }
        std::str::from_utf8(&self.bytes[..self.len as usize]).unwrap_or("?")
    }

    /// `Some(i)` when this is the joint variable `q{i}`.
    #[must_use]
    pub fn joint_index(&self) -> Option<usize> {
        let s = self.as_str();
        let digits = s.strip_prefix('q')?;
        if digits.is_empty() || digits.starts_with('0') || !digits.bytes().all(|b| b.is_ascii_digit()) {
            return None;
        }
        digits.parse().ok()
    }

    /// Orders names the way a reader expects: letters first, then the trailing number by value (`q2 < q10`).
    #[must_use]
    pub fn natural_cmp(&self, other: &Name) -> Ordering {
        if self == other {
            return Ordering::Equal;
        }
        // borrowed, not allocated, not parsed: this runs inside every comparison of presentation atoms. The
        // number compares by value: without its leading zeros, a longer digit string is a larger number.
        fn split(s: &[u8]) -> (&[u8], Option<&[u8]>) {
            let cut = s.iter().rposition(|c| !c.is_ascii_digit()).map_or(0, |i| i + 1);
            let (head, tail) = s.split_at(cut);
            let digits =
                tail.iter().position(|c| *c != b'0').map_or(&tail[tail.len().saturating_sub(1)..], |i| &tail[i..]);
            (head, (!tail.is_empty()).then_some(digits))
        }
        let (a, b) = (self.as_str(), other.as_str());
        let ((ha, na), (hb, nb)) = (split(a.as_bytes()), split(b.as_bytes()));
        let by_number = |x: Option<&[u8]>, y: Option<&[u8]>| match (x, y) {
            (Some(x), Some(y)) => x.len().cmp(&y.len()).then_with(|| x.cmp(y)),
            (x, y) => x.is_some().cmp(&y.is_some()),
        };
        ha.cmp(hb).then_with(|| by_number(na, nb)).then_with(|| a.cmp(b))
    }
}

impl fmt::Display for Name {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}
impl fmt::Debug for Name {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names() {
        assert_eq!(Name::new("a2").unwrap().as_str(), "a2");
        assert!(Name::new("2a").is_none());
        assert!(Name::new("a-b").is_none());
        assert_eq!(Name::joint(3).joint_index(), Some(3));
        assert_eq!(Name::new("qd1").unwrap().joint_index(), None);
        assert_eq!(Name::joint(2).natural_cmp(&Name::joint(10)), Ordering::Less);
        let n = |s: &str| Name::new(s).unwrap();
        for (a, b, o) in [
            ("q9", "q10", Ordering::Less),
            ("a", "a0", Ordering::Less),
            ("a01", "a1", Ordering::Less),
            ("a2", "a02", Ordering::Greater),
            ("b1", "a9", Ordering::Greater),
            ("x100", "x99", Ordering::Greater),
            ("q1", "q1", Ordering::Equal),
        ] {
            assert_eq!(n(a).natural_cmp(&n(b)), o, "{a} vs {b}");
        }
    }

    #[test]
    fn constant_angles_hold_their_value() {
        let long = Q::parse_decimal("1.2345678901234567").unwrap();
        let a = Name::constant_angle(long.clone(), Q::zero());
        assert_eq!(a, Name::constant_angle(long.clone(), Q::zero()), "equal values are one atom");
        assert_eq!(a.as_str(), "1.2345678901234567");
        assert_eq!(a.constant_angle_value(), Some((long, Q::zero())));
        let b = Name::constant_angle(Q::new(3, 10), Q::new(1, 4));
        assert_eq!(b.as_str(), "0.3+pi/4");
        assert!((b.constant_angle_f64().unwrap() - (0.3 + std::f64::consts::FRAC_PI_4)).abs() < 1e-15);
        assert_ne!(a, b);
        // ordered by the printed value, shorter texts before longer, a constant before a symbol of its length
        assert_eq!(Name::raw("0.3+pi/4").cmp(&b), Ordering::Less);
        assert_eq!(Name::raw("abcdefgh").cmp(&b), Ordering::Less);
        assert_eq!(Name::raw("abcdefghi").cmp(&b), Ordering::Greater);
        assert_eq!(b.cmp(&a), Ordering::Less);
        assert!(!Name::joint(1).is_constant_angle() && a.is_constant_angle());
        // temporaries: typed, and ordered as their text `$k` among the other names
        let (t9, t10) = (Name::temporary(9), Name::temporary(10));
        assert_eq!(
            (t9.temporary_index(), t10.temporary_index(), Name::joint(9).temporary_index()),
            (Some(9), Some(10), None)
        );
        assert_eq!((t9.as_str(), t10.as_str()), ("$9", "$10"));
        for (x, y) in [(t9, t10), (t9, Name::joint(1)), (t10, Name::raw("a12")), (Name::raw("q"), t9), (b, t10)] {
            let (tx, ty) = (x.as_str().to_string(), y.as_str().to_string());
            let text_order = if x.is_constant_angle() || y.is_constant_angle() {
                x.cmp(&y)
            } else {
                tx.len().cmp(&ty.len()).then(tx.cmp(&ty))
            };
            assert_eq!(x.cmp(&y), text_order, "{tx} vs {ty}");
        }
    }

    #[test]
    fn constants_order_from_their_bytes_as_from_their_text() {
        // short and long texts, two that share their first 18 bytes, one of 255 bytes or more
        let value = |text: &str| Q::parse_decimal(text).unwrap();
        let long = format!("0.{}", "1".repeat(300));
        let names: Vec<Name> =
            ["0.3", "0.25", "1.2345678901234567", "1.23456789012345678901", "1.23456789012345678902"]
                .iter()
                .map(|t| Name::constant_angle(value(t), Q::zero()))
                .chain([
                    Name::constant_angle(Q::new(3, 10), Q::new(1, 4)),
                    Name::constant_angle(value(&long), Q::zero()),
                ])
                .chain([Name::joint(1), Name::raw("abcdefghijklmnopqrstuvw"), Name::temporary(12)])
                .collect();
        for x in &names {
            for y in &names {
                assert_eq!(x.cmp(y), x.order_key().cmp(&y.order_key()), "{} vs {}", x.as_str(), y.as_str());
            }
        }
    }
}
