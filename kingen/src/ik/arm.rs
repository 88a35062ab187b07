//! A six-joint sub-problem as the solvers read it: `Base F1 .. F6 Tool = T`, each factor `F_k` moving one
//! unknown joint.
//!
//! For a six-joint table the factors are the link transforms `A_i`. With a seventh joint fixed at a given value
//! (the free joint, a parameter of the derivation) its link transform joins a neighbour: the tool after the last
//! joint (`A7*Tool`), the base before the first, or the factor before it (`A2*A3`). Read backwards, the same
//! equation is `inv(Tool) inv(F6) .. inv(F1) inv(Base) = inv(T)`: a chain whose first three factors move the
//! original last three joints, which is how an arm whose axes 1, 2, 3 meet (a wrist at the base) becomes an
//! arm with a spherical wrist ([`Arm::reversed`]).

use super::equation::Factor;
use super::pieper::factor;
use super::solver::Unknown;
use super::{base_factor, pose_transform, tool_factor, IkError};
use crate::kinematics::Transform;
use crate::robot::Robot;
use crate::sym::Name;

/// `Base F1 .. Fn Tool = target`.
#[derive(Clone, Debug)]
pub(crate) struct Arm {
    /// One factor per unknown, base to tip.
    pub factors: Vec<Factor>,
    /// The joint each factor moves.
    pub unknowns: Vec<Unknown>,
    /// A fixed factor before the first.
    pub base: Option<Factor>,
    /// A fixed factor after the last.
    pub tool: Option<Factor>,
    /// What the chain equals: the pose `T`, or `inv(T)` read backwards.
    pub target: Transform,
    /// True when read backwards (the factors are inverses, last joint first).
    pub reversed: bool,
}

/// `a*b` as one factor.
fn join(a: Factor, b: Factor) -> Factor {
    Factor { name: a.name.then(b.name), t: a.t.then(&b.t) }
}

fn inverse(f: &Factor) -> Factor {
    Factor { name: f.name.inverse(), t: f.t.inverse() }
}

impl Arm {
    /// The arm of `robot`'s joints, with joint `free` (0-based), if any, held at its variable's value as a
    /// parameter.
    pub(crate) fn of_robot(robot: &Robot, free: Option<usize>) -> Result<Arm, IkError> {
        let kinds = robot.joint_kinds();
        let n = robot.dof();
        let mut base = base_factor(robot)?;
        let mut tool = tool_factor(robot)?;
        let mut factors: Vec<Factor> = Vec::new();
        let mut unknowns = Vec::new();
        for (i, kind) in kinds.iter().enumerate() {
            let f = factor(robot, i)?;
            if Some(i) == free {
                if i + 1 == n {
                    tool = Some(match tool {
                        Some(t) => join(f, t),
                        None => f,
                    });
                } else if i == 0 {
                    base = Some(match base {
                        Some(b) => join(b, f),
                        None => f,
                    });
                } else {
                    let prev = factors.pop().expect("a factor before the free joint");
                    factors.push(join(prev, f));
                }
                continue;
            }
            factors.push(f);
            unknowns.push(Unknown { name: Name::joint(i + 1), kind: *kind, index: i + 1 });
        }
        Ok(Arm { factors, unknowns, base, tool, target: pose_transform(), reversed: false })
    }

    /// The same equation read backwards: `inv(Tool) inv(Fn) .. inv(F1) inv(Base) = inv(T)`.
    pub(crate) fn reversed(&self) -> Arm {
        Arm {
            factors: self.factors.iter().rev().map(inverse).collect(),
            unknowns: self.unknowns.iter().rev().copied().collect(),
            base: self.tool.as_ref().map(inverse),
            tool: self.base.as_ref().map(inverse),
            target: self.target.inverse(),
            reversed: !self.reversed,
        }
    }

    /// `Base F1 .. Fk` (the frame reached after `k` factors).
    pub(crate) fn frame(&self, k: usize) -> Transform {
        let start = self.base.as_ref().map_or_else(Transform::identity, |b| b.t.clone());
        self.factors[..k].iter().fold(start, |acc, f| acc.then(&f.t))
    }

    /// The joint numbers of the unknowns `from..to`, in increasing order: `1, 2, 3`.
    pub(crate) fn numbers(&self, range: std::ops::Range<usize>) -> Vec<usize> {
        let mut k: Vec<usize> = self.unknowns[range].iter().map(|u| u.index).collect();
        k.sort_unstable();
        k
    }
}
