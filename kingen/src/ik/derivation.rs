//! A derivation as a list of steps, the way a model answer to a homework problem reads: which equation is used,
//! which unknown it gives, the formula, which sign choice makes which branch. Data only: the emitters print it
//! (`crate::emit::ik_derivation`).

use super::source::Source;
use crate::sym::{Angle, Expr, Name};
pub use crate::sym::{Note, Piece};

/// One step of a derivation.
#[derive(Clone, Debug)]
pub struct Step {
    /// A short heading: `q1`, `the wrist centre`.
    pub title: Note,
    /// What the step determines: one joint variable, or named intermediate quantities (`wx`, `wy`, `wz`).
    pub unknown: Vec<Name>,
    /// Where its equations come from, e.g. `entry z of inv(A1)*w = A2*A3*v`.
    pub source: Source,
    /// The equations used, `lhs = rhs`, as the forward kinematics gives them.
    pub equations: Vec<(Expr, Expr)>,
    /// The pattern recognised in them, written with the abbreviations of `given`: `A_1*c1 + B_1*s1 = D_1`.
    pub pattern: Option<(Expr, Expr)>,
    /// The abbreviations the formula uses, in order.
    pub given: Vec<(Name, Expr)>,
    /// The result: each unknown's closed form, in terms of `given`, the inputs and earlier unknowns.
    pub formula: Vec<(Name, Expr)>,
    /// Which sign choice makes which branch, what a solution needs, the convention where it is undetermined.
    pub branch_note: Option<Note>,
    /// The sign symbol of a branching step (`sigma1`), `None` for a step with one solution.
    pub sign: Option<Name>,
    /// How the program computes the step.
    pub(crate) eval: Eval,
}

/// What the program computes for a step: bindings in order (the formula with every root clamped, `sqrt(max(0,
/// x))`, and singular guards) and the conditions (each 1 or 0) a branch needs to be valid.
#[derive(Clone, Debug, Default)]
pub(crate) struct Eval {
    pub lets: Vec<(Name, Expr)>,
    pub conditions: Vec<Expr>,
    /// `Some((K, u))` when the step reads off an angle sum: its unknown's binding is `atan2(..)` of `u q + K`
    /// (`u` = 1 or -1), and the program subtracts `K` (a sum of solved joints), multiplies by `u` and brings `q`
    /// back into `(-pi, pi]`.
    pub sum: Option<(Angle, i64)>,
    /// `Some(h)` when the step's angle `atan2(y, x)` has `|(x, y)| = h` by construction (`a c + b s = d` solved
    /// with its root: `h = a^2 + b^2` wherever the root is real), so the program takes its cosine and sine as
    /// `x/h`, `y/h` without a square root (where the root is not real the branch is invalid anyway).
    pub norm: Option<Expr>,
}

impl Step {
    /// A step defining named quantities (no branch, no condition).
    pub(crate) fn define(title: &str, source: Source, entries: Vec<(Name, Expr)>) -> Step {
        Step {
            title: Note::default().words(title),
            unknown: entries.iter().map(|(n, _)| *n).collect(),
            source,
            equations: Vec::new(),
            pattern: None,
            given: Vec::new(),
            formula: entries.clone(),
            branch_note: None,
            sign: None,
            eval: Eval { lets: entries, conditions: Vec::new(), sum: None, norm: None },
        }
    }
}
