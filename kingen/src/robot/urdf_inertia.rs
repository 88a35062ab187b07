//! The arithmetic of reading a URDF: constant motions kept exact, rigid poses between a body's frame and the
//! links merged into it, and the merge of their inertial blocks (mass sum, centre of mass, parallel-axis theorem).
//!
//! Numbers stay exact rationals as long as they can: lengths read from the file's text are exact, and a rotation
//! by a multiple of pi/2 has entries 0 and ±1, so the UR5's and most arms' merged inertias come out exactly. A
//! rotation by any other angle (the Panda hand's -pi/4) has irrational entries: from there on a value is an
//! `f64`, and it is written back into the model as the shortest decimal that reads back as the same `f64`
//! ([`Num::to_expr`]), so the model stays a table of exact decimals and no digit is invented.

use super::{Axis, Elementary, Inertial, Motion};
use crate::sym::{parse, pi_name, Expr, Name, Q};
use std::ops::{Add, Mul, Neg, Sub};

/// A number that is exact until an irrational entry (a cosine of pi/4, say) forces a float.
#[derive(Clone, Debug, PartialEq)]
pub(super) enum Num {
    /// An exact rational.
    Exact(Q),
    /// A float, once exactness is lost.
    Float(f64),
}

impl Num {
    pub(super) fn zero() -> Num {
        Num::Exact(Q::zero())
    }
    pub(super) fn one() -> Num {
        Num::Exact(Q::one())
    }
    pub(super) fn is_zero(&self) -> bool {
        match self {
            Num::Exact(q) => q.is_zero(),
            Num::Float(x) => *x == 0.0,
        }
    }
    pub(super) fn to_f64(&self) -> f64 {
        match self {
            Num::Exact(q) => q.to_f64(),
            Num::Float(x) => *x,
        }
    }
    /// `self / d`; `None` when `d` is zero.
    pub(super) fn checked_div(&self, d: &Num) -> Option<Num> {
        if d.is_zero() {
            return None;
        }
        Some(match (self, d) {
            (Num::Exact(a), Num::Exact(b)) => Num::Exact(a / b),
            _ => Num::Float(self.to_f64() / d.to_f64()),
        })
    }
    /// The value in the model: the rational itself, or for a float the shortest decimal that reads back as the
    /// same `f64` (Rust's `Display` of `f64` is that decimal), read exactly.
    ///
    /// # Errors
    /// A float that is not finite.
    pub(super) fn to_expr(&self) -> Result<Expr, String> {
        match self {
            Num::Exact(q) => Ok(Expr::Num(q.clone())),
            Num::Float(x) => {
                let text = format!("{x}");
                Q::parse_decimal(&text).map(Expr::Num).ok_or_else(|| format!("the value {text} is not a finite number"))
            }
        }
    }
}

impl Add for &Num {
    type Output = Num;
    fn add(self, b: &Num) -> Num {
        match (self, b) {
            (Num::Exact(x), Num::Exact(y)) => Num::Exact(x + y),
            _ if self.is_zero() => b.clone(),
            _ if b.is_zero() => self.clone(),
            _ => Num::Float(self.to_f64() + b.to_f64()),
        }
    }
}

impl Sub for &Num {
    type Output = Num;
    fn sub(self, b: &Num) -> Num {
        self + &-b
    }
}

impl Neg for &Num {
    type Output = Num;
    fn neg(self) -> Num {
        match self {
            Num::Exact(q) => Num::Exact(-q.clone()),
            Num::Float(x) => Num::Float(-x),
        }
    }
}

impl Mul for &Num {
    type Output = Num;
    /// An exact zero absorbs and an exact one is neutral even against a float, so a rotation by pi/2 keeps
    /// exact what it multiplies.
    fn mul(self, b: &Num) -> Num {
        match (self, b) {
            (Num::Exact(x), Num::Exact(y)) => Num::Exact(x * y),
            _ if self.is_zero() || b.is_zero() => Num::zero(),
            (Num::Exact(x), _) if x.is_one() => b.clone(),
            (_, Num::Exact(y)) if y.is_one() => self.clone(),
            (Num::Exact(x), _) if x.is_minus_one() => -b,
            (_, Num::Exact(y)) if y.is_minus_one() => -self,
            _ => Num::Float(self.to_f64() * b.to_f64()),
        }
    }
}

/// A constant angle, exactly: `pi_turns * pi + radians` (a multiple of pi read from a decimal, or a decimal kept
/// as written).
#[derive(Clone, Debug, PartialEq)]
pub(super) struct ConstAngle {
    /// The coefficient of pi.
    pub pi: Q,
    /// Radians as written.
    pub radians: Q,
}

impl ConstAngle {
    fn is_zero(&self) -> bool {
        self.pi.is_zero() && self.radians.is_zero()
    }
    /// A whole number of turns (nothing to rotate).
    fn is_whole_turn(&self) -> bool {
        self.radians.is_zero() && (self.pi.clone() * Q::new(1, 2)).is_integer()
    }
    fn negated(&self) -> ConstAngle {
        ConstAngle { pi: -self.pi.clone(), radians: -self.radians.clone() }
    }
    /// The angle as the user would write it (`pi/2`, `-pi`, `3*pi/4`, `0.3`): read back through the
    /// expression parser, so that it prints as it would from a robot file.
    fn to_expr(&self) -> Expr {
        let pi = if self.pi.is_zero() {
            Expr::int(0)
        } else {
            let (n, d) = self.pi.abs().parts();
            let head = if n == 1.into() { "pi".to_string() } else { format!("{n}*pi") };
            let text = if d == 1.into() { head } else { format!("{head}/{d}") };
            // `-(pi/2)` prints as `-pi/2`, where `-pi/2` parsed would print as `(-pi)/2`
            let magnitude =
                parse(&text).unwrap_or_else(|_| Expr::mul(vec![Expr::Num(self.pi.abs()), Expr::Sym(pi_name())]));
            if self.pi.is_negative() {
                Expr::neg(magnitude)
            } else {
                magnitude
            }
        };
        Expr::add(vec![pi, Expr::Num(self.radians.clone())])
    }
    /// `(cos, sin)`: exact for multiples of pi/2, floats otherwise.
    fn cos_sin(&self) -> (Num, Num) {
        if self.radians.is_zero() {
            if let Some(quarter) = (self.pi.clone() * Q::from(2)).to_i64() {
                let (c, s) = [(1, 0), (0, 1), (-1, 0), (0, -1)][quarter.rem_euclid(4) as usize];
                return (Num::Exact(Q::from(c)), Num::Exact(Q::from(s)));
            }
        }
        let x = self.pi.to_f64() * std::f64::consts::PI + self.radians.to_f64();
        (Num::Float(x.cos()), Num::Float(x.sin()))
    }
}

/// The amount of one step of the chain being built.
#[derive(Clone, Debug, PartialEq)]
pub(super) enum Amount {
    /// Joint `i`'s variable `q_i` (1-based).
    Joint(usize),
    /// A constant length.
    Length(Q),
    /// A constant angle.
    Angle(ConstAngle),
}

/// One elementary motion of the chain being built, its amount still exact data.
#[derive(Clone, Debug, PartialEq)]
pub(super) struct Step {
    pub motion: Motion,
    pub axis: Axis,
    pub amount: Amount,
}

impl Step {
    pub(super) fn translation(axis: Axis, length: Q) -> Step {
        Step { motion: Motion::Translation, axis, amount: Amount::Length(length) }
    }
    pub(super) fn rotation(axis: Axis, angle: ConstAngle) -> Step {
        Step { motion: Motion::Rotation, axis, amount: Amount::Angle(angle) }
    }
    /// The same motion undone (for a constant step).
    pub(super) fn inverse(&self) -> Step {
        let amount = match &self.amount {
            Amount::Length(l) => Amount::Length(-l.clone()),
            Amount::Angle(a) => Amount::Angle(a.negated()),
            Amount::Joint(i) => Amount::Joint(*i),
        };
        Step { amount, ..self.clone() }
    }
    fn is_identity(&self) -> bool {
        match &self.amount {
            Amount::Joint(_) => false,
            Amount::Length(l) => l.is_zero(),
            Amount::Angle(a) => a.is_zero() || a.is_whole_turn(),
        }
    }
    /// This constant step followed by `next` as one step, when they move about the same axis the same way and
    /// their amounts add without mixing a multiple of pi with a decimal angle.
    fn merged(&self, next: &Step) -> Option<Step> {
        if self.motion != next.motion || self.axis != next.axis {
            return None;
        }
        let amount = match (&self.amount, &next.amount) {
            (Amount::Length(a), Amount::Length(b)) => Amount::Length(a + b),
            (Amount::Angle(a), Amount::Angle(b))
                if (a.radians.is_zero() && b.radians.is_zero()) || (a.pi.is_zero() && b.pi.is_zero()) =>
            {
                Amount::Angle(ConstAngle { pi: &a.pi + &b.pi, radians: &a.radians + &b.radians })
            }
            _ => return None,
        };
        Some(Step { amount, ..self.clone() })
    }
    fn to_elementary(&self) -> Elementary {
        let amount = match &self.amount {
            Amount::Joint(i) => Expr::Sym(Name::joint(*i)),
            Amount::Length(l) => Expr::Num(l.clone()),
            Amount::Angle(a) => a.to_expr(),
        };
        Elementary { motion: self.motion, axis: self.axis, amount }
    }
}

/// The chain's elementary motions from the steps: neighbouring constant steps about one axis merged into one,
/// steps that do nothing (zero, whole turns) left out. Joint steps are kept as they are, so frame `i` (right
/// after joint `i`'s motion) is unchanged.
pub(super) fn elementaries(steps: &[Step]) -> Vec<Elementary> {
    let mut out: Vec<Step> = Vec::new();
    for s in steps {
        if let Some(last) = out.last() {
            if !matches!(last.amount, Amount::Joint(_)) && !matches!(s.amount, Amount::Joint(_)) {
                if let Some(m) = last.merged(s) {
                    out.pop();
                    if !m.is_identity() {
                        out.push(m);
                    }
                    continue;
                }
            }
        }
        if !s.is_identity() {
            out.push(s.clone());
        }
    }
    out.iter().map(Step::to_elementary).collect()
}

type Mat3 = [[Num; 3]; 3];

fn identity3() -> Mat3 {
    std::array::from_fn(|i| std::array::from_fn(|k| if i == k { Num::one() } else { Num::zero() }))
}

fn mat_mul(a: &Mat3, b: &Mat3) -> Mat3 {
    std::array::from_fn(|i| std::array::from_fn(|k| (0..3).fold(Num::zero(), |acc, j| &acc + &(&a[i][j] * &b[j][k]))))
}

fn mat_vec(a: &Mat3, v: &[Num; 3]) -> [Num; 3] {
    std::array::from_fn(|i| (0..3).fold(Num::zero(), |acc, j| &acc + &(&a[i][j] * &v[j])))
}

fn transpose(a: &Mat3) -> Mat3 {
    std::array::from_fn(|i| std::array::from_fn(|k| a[k][i].clone()))
}

/// A rigid transform with [`Num`] entries: `x -> r x + p`.
#[derive(Clone, Debug, PartialEq)]
pub(super) struct Pose {
    pub r: Mat3,
    pub p: [Num; 3],
}

impl Pose {
    pub(super) fn identity() -> Pose {
        Pose { r: identity3(), p: std::array::from_fn(|_| Num::zero()) }
    }
    /// `self * other`.
    pub(super) fn then(&self, other: &Pose) -> Pose {
        let moved = mat_vec(&self.r, &other.p);
        Pose { r: mat_mul(&self.r, &other.r), p: std::array::from_fn(|i| &self.p[i] + &moved[i]) }
    }
    /// The pose of one constant step (a joint step counts as its value at zero: no motion).
    fn of_step(step: &Step) -> Pose {
        let mut out = Pose::identity();
        let a = step.axis.index();
        match &step.amount {
            Amount::Joint(_) => {}
            Amount::Length(l) => out.p[a] = Num::Exact(l.clone()),
            Amount::Angle(angle) => {
                let (c, s) = angle.cos_sin();
                let (j, k) = ((a + 1) % 3, (a + 2) % 3);
                out.r[j][j] = c.clone();
                out.r[k][k] = c;
                out.r[j][k] = -&s;
                out.r[k][j] = s;
            }
        }
        out
    }
    /// `self` followed by the steps.
    pub(super) fn then_steps(&self, steps: &[Step]) -> Pose {
        steps.iter().fold(self.clone(), |pose, s| pose.then(&Pose::of_step(s)))
    }
}

/// Mass, centre of mass and inertia about the centre of mass (full symmetric matrix), in one frame.
#[derive(Clone, Debug, PartialEq)]
pub(super) struct MassBlock {
    pub mass: Num,
    pub com: [Num; 3],
    pub inertia: Mat3,
}

impl MassBlock {
    /// A block given in the frame `pose` maps from (a link's inertial frame), expressed in the frame it maps
    /// into: the centre moves with the pose, the tensor turns as `R I R^T`.
    pub(super) fn moved(&self, pose: &Pose) -> MassBlock {
        let c = mat_vec(&pose.r, &self.com);
        MassBlock {
            mass: self.mass.clone(),
            com: std::array::from_fn(|i| &pose.p[i] + &c[i]),
            inertia: mat_mul(&mat_mul(&pose.r, &self.inertia), &transpose(&pose.r)),
        }
    }

    /// The rigid union of blocks given in one frame: the mass sum, the mass-weighted centre, and each tensor
    /// carried to that centre by the parallel-axis theorem, `I + m (|d|^2 E - d d^T)`. A union without mass has
    /// its centre at the origin. `None` for no block at all.
    pub(super) fn merge(blocks: &[MassBlock]) -> Option<MassBlock> {
        let first = blocks.first()?;
        if blocks.len() == 1 {
            return Some(first.clone());
        }
        let mass = blocks.iter().fold(Num::zero(), |acc, b| &acc + &b.mass);
        let moment: [Num; 3] =
            std::array::from_fn(|i| blocks.iter().fold(Num::zero(), |acc, b| &acc + &(&b.mass * &b.com[i])));
        let com: [Num; 3] = std::array::from_fn(|i| moment[i].checked_div(&mass).unwrap_or_else(Num::zero));
        let mut inertia: Mat3 = std::array::from_fn(|_| std::array::from_fn(|_| Num::zero()));
        for b in blocks {
            let d: [Num; 3] = std::array::from_fn(|i| &b.com[i] - &com[i]);
            let dd = (0..3).fold(Num::zero(), |acc, i| &acc + &(&d[i] * &d[i]));
            for i in 0..3 {
                for k in 0..3 {
                    let diagonal = if i == k { dd.clone() } else { Num::zero() };
                    let shift = &b.mass * &(&diagonal - &(&d[i] * &d[k]));
                    inertia[i][k] = &inertia[i][k] + &(&b.inertia[i][k] + &shift);
                }
            }
        }
        Some(MassBlock { mass, com, inertia })
    }

    /// The model's form: `[Ixx, Iyy, Izz, Ixy, Iyz, Ixz]`.
    ///
    /// # Errors
    /// A value that is not finite.
    pub(super) fn to_inertial(&self) -> Result<Inertial, String> {
        let i = &self.inertia;
        let six = [&i[0][0], &i[1][1], &i[2][2], &i[0][1], &i[1][2], &i[0][2]];
        let com = [self.com[0].to_expr()?, self.com[1].to_expr()?, self.com[2].to_expr()?];
        let mut inertia: [Expr; 6] = Default::default();
        for (slot, v) in inertia.iter_mut().zip(six) {
            *slot = v.to_expr()?;
        }
        Ok(Inertial { mass: self.mass.to_expr()?, com, inertia })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(s: &str) -> Num {
        Num::Exact(Q::parse_decimal(s).unwrap())
    }

    fn point(mass: &str, at: [&str; 3]) -> MassBlock {
        MassBlock {
            mass: q(mass),
            com: at.map(q),
            inertia: std::array::from_fn(|_| std::array::from_fn(|_| Num::zero())),
        }
    }

    #[test]
    fn two_point_masses_merge_exactly_by_the_parallel_axis_theorem() {
        let m = MassBlock::merge(&[point("1", ["0", "0", "0"]), point("3", ["0", "0", "0.4"])]).unwrap();
        assert_eq!(m.mass, q("4"));
        assert_eq!(m.com, [q("0"), q("0"), q("0.3")]);
        // about the centre: 1*0.3^2 + 3*0.1^2 = 0.12 about x and y, nothing about z
        assert_eq!(
            (m.inertia[0][0].clone(), m.inertia[1][1].clone(), m.inertia[2][2].clone()),
            (q("0.12"), q("0.12"), q("0"))
        );
        assert_eq!(m.inertia[0][2], q("0"));
    }

    #[test]
    fn quarter_turns_stay_exact_and_other_angles_become_shortest_decimals() {
        let quarter = ConstAngle { pi: Q::new(1, 2), radians: Q::zero() };
        let pose =
            Pose::identity().then_steps(&[Step::translation(Axis::X, Q::new(1, 10)), Step::rotation(Axis::Z, quarter)]);
        let block = MassBlock {
            mass: q("2"),
            com: [q("0.5"), q("0"), q("0")],
            inertia: [[q("1"), q("0"), q("0")], [q("0"), q("2"), q("0")], [q("0"), q("0"), q("3")]],
        };
        let moved = block.moved(&pose);
        assert_eq!(moved.com, [q("0.1"), q("0.5"), q("0")], "x turned onto y, then shifted");
        assert_eq!((moved.inertia[0][0].clone(), moved.inertia[1][1].clone()), (q("2"), q("1")));
        let eighth = ConstAngle { pi: Q::new(1, 4), radians: Q::zero() };
        let turned = block.moved(&Pose::identity().then_steps(&[Step::rotation(Axis::Z, eighth)]));
        assert!(matches!(turned.com[0], Num::Float(_)));
        let e = turned.com[0].to_expr().unwrap();
        assert_eq!(e, Expr::Num(Q::parse_decimal(&format!("{}", 0.5 * std::f64::consts::FRAC_1_SQRT_2)).unwrap()));
    }

    #[test]
    fn neighbouring_constants_merge_and_cancel() {
        let pi = |k: i64, d: i64| ConstAngle { pi: Q::new(k, d), radians: Q::zero() };
        let steps = [
            Step::rotation(Axis::Z, pi(1, 1)),
            Step { motion: Motion::Rotation, axis: Axis::Y, amount: Amount::Joint(1) },
            Step::rotation(Axis::Z, pi(-1, 1)),
            Step::rotation(Axis::Z, pi(1, 1)),
            Step::translation(Axis::X, Q::new(1, 10)),
            Step::translation(Axis::X, Q::new(2, 10)),
        ];
        let e = elementaries(&steps);
        let text: Vec<String> = e.iter().map(ToString::to_string).collect();
        assert_eq!(text, ["Rz(pi)", "Ry(q1)", "Tx(0.3)"]);
    }
}
