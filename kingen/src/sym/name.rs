//! Symbol names: short, copyable, ordered by their bytes.
//!
//! A name is stored inline (no allocation, no global interner), so atoms and monomials are plain values whose order
//! does not depend on which thread saw a name first; that keeps every printed form byte-stable.

use std::cmp::Ordering;
use std::fmt;

/// The longest name in bytes.
pub const MAX_NAME_LEN: usize = 23;

/// A symbol's name, such as `q1`, `a2`, `L1` or `alpha`.
#[derive(Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Name {
    len: u8,
    bytes: [u8; MAX_NAME_LEN],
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

    /// Makes a name of any text up to `MAX_NAME_LEN` (23) bytes (used for numeric angle constants such as `0.3`).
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

    /// The joint variable `q{i}` (1-based).
    #[must_use]
    pub fn joint(i: usize) -> Name {
        Name::raw(&format!("q{i}"))
    }

    /// The text of the name.
    #[must_use]
    pub fn as_str(&self) -> &str {
        // Built only from `&str` prefixes, so always valid UTF-8.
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
        let split = |s: &str| {
            let cut = s.trim_end_matches(|c: char| c.is_ascii_digit()).len();
            let (head, tail) = s.split_at(cut);
            (head.to_string(), tail.parse::<u64>().ok())
        };
        let (a, b) = (self.as_str(), other.as_str());
        split(a).cmp(&split(b)).then_with(|| a.cmp(b))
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
    }
}
