//! Recognising the kinematic class of an arm from its joint axes.
//!
//! The axes come from the symbolic forward kinematics ([`crate::kinematics::Fk::joints`]), evaluated at two
//! generic configurations with generic values for the parameters. Two consecutive axes are
//! - **parallel** when the sine of the angle between them is below [`PARALLEL_TOLERANCE`];
//! - **intersecting** when not parallel and their common normal is shorter than [`INTERSECT_TOLERANCE`] times
//!   `1 + |origin|` (the size of the arm where they are);
//! - **skew** otherwise (or when the two samples disagree).
//!
//! The classes: every axis parallel (planar 2R and 3R; with one slide along the axes, the lecture's RRP and the
//! SCARA), and six joints whose last three (revolute) axes meet in one point, a spherical wrist (Pieper: the
//! PUMA 560, the Stanford arm). The spherical-wrist solver then verifies the wrist centre exactly in the algebra.

use crate::kinematics::{Fk, JointAxis};
use crate::robot::{JointKind, Robot};
use crate::sym::{Name, TrigPoly};
use std::collections::BTreeMap;
use std::fmt;

/// Below this sine of their angle two axes are parallel.
pub const PARALLEL_TOLERANCE: f64 = 1e-9;
/// Below this length (relative to `1 + |origin|`) the common normal of two axes makes them intersect.
pub const INTERSECT_TOLERANCE: f64 = 1e-9;

/// How two consecutive joint axes lie.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Relation {
    /// Same direction (possibly the same line).
    Parallel,
    /// Meeting in a point.
    Intersecting,
    /// Neither parallel nor intersecting.
    Skew,
}

/// A kinematic class with a closed-form solver.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Class {
    /// Every joint axis parallel: two or three revolute joints in a plane and at most one slide along the axes.
    ParallelAxes {
        /// How many joints turn.
        revolute: usize,
        /// How many slide (0 or 1).
        prismatic: usize,
    },
    /// Six joints whose last three revolute axes meet in one point (the wrist centre).
    SphericalWrist,
}

impl Class {
    /// One line saying what the class is and how it is solved.
    #[must_use]
    pub fn describe(&self) -> String {
        match self {
            Class::ParallelAxes { revolute, prismatic } => format!(
                "every joint axis parallel ({revolute} revolute{}): the position gives the joints in the plane{}{}",
                if *prismatic > 0 { ", 1 prismatic along the axes" } else { "" },
                if *prismatic > 0 { " and the slide" } else { "" },
                if *revolute > 2 { ", the orientation about the axes the last turning joint" } else { "" }
            ),
            Class::SphericalWrist => "six joints with a spherical wrist (axes 4, 5, 6 meet in the wrist centre): \
                the wrist centre's position gives q1, q2, q3, the orientation R_36 = R_03^T R gives q4, q5, q6"
                .to_string(),
        }
    }
}

/// An arm outside every class: why.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct NotSolvable {
    /// The robot's name.
    pub robot: String,
    /// The relation of each pair of consecutive axes (`relations[i]` is axes `i+1`, `i+2`).
    pub relations: Vec<Relation>,
    /// What is missing, in words.
    pub reason: String,
}

impl fmt::Display for NotSolvable {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: no closed-form inverse kinematics: {}", self.robot, self.reason)
    }
}
impl std::error::Error for NotSolvable {}

/// The axes of joints `i+1` and `i+2` for every `i`, described in words for messages: `axes 4 and 5 are skew`.
#[must_use]
pub fn skew_pairs(relations: &[Relation]) -> Vec<(usize, usize)> {
    relations.iter().enumerate().filter(|(_, r)| **r == Relation::Skew).map(|(i, _)| (i + 1, i + 2)).collect()
}

fn skew_text(pairs: &[(usize, usize)]) -> String {
    let list: Vec<String> = pairs.iter().map(|(a, b)| format!("axes {a} and {b}")).collect();
    match list.len() {
        0 => String::new(),
        1 => format!("{} are neither parallel nor intersecting", list[0]),
        _ => format!("{}, are neither parallel nor intersecting", list.join(", and ")),
    }
}

type V3 = [f64; 3];

fn sub(a: V3, b: V3) -> V3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn dot(a: V3, b: V3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
fn cross(a: V3, b: V3) -> V3 {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}
fn norm(a: V3) -> f64 {
    dot(a, a).sqrt()
}

struct Line {
    origin: V3,
    axis: V3,
}

fn eval3(v: &[TrigPoly; 3], values: &dyn Fn(Name) -> Option<f64>) -> V3 {
    std::array::from_fn(|i| v[i].eval(values).unwrap_or(f64::NAN))
}

/// The joint axes at a generic sample (`sample` 0 or 1).
fn lines(robot: &Robot, axes: &[JointAxis], sample: usize) -> Vec<Line> {
    let mut values: BTreeMap<Name, f64> = BTreeMap::new();
    for (k, p) in robot.parameters().into_iter().enumerate() {
        values.insert(p, 0.31 + 0.173 * k as f64 + 0.057 * sample as f64);
    }
    for i in 0..robot.dof() {
        values.insert(Name::joint(i + 1), 0.41 + 0.737 * i as f64 - 0.29 * sample as f64);
    }
    let get = |n: Name| values.get(&n).copied();
    axes.iter().map(|a| Line { origin: eval3(&a.origin, &get), axis: eval3(&a.axis, &get) }).collect()
}

fn relation(a: &Line, b: &Line) -> Relation {
    let c = cross(a.axis, b.axis);
    let sine = norm(c) / (norm(a.axis) * norm(b.axis));
    if !sine.is_finite() {
        return Relation::Skew;
    }
    if sine < PARALLEL_TOLERANCE {
        return Relation::Parallel;
    }
    let distance = dot(sub(b.origin, a.origin), c).abs() / norm(c);
    let scale = 1.0 + norm(a.origin).max(norm(b.origin));
    if distance < INTERSECT_TOLERANCE * scale {
        Relation::Intersecting
    } else {
        Relation::Skew
    }
}

/// The relations of consecutive joint axes, `[axes 1-2, axes 2-3, ..]`.
#[must_use]
pub fn axis_relations(robot: &Robot, fk: &Fk) -> Vec<Relation> {
    let samples: Vec<Vec<Line>> = (0..2).map(|s| lines(robot, &fk.joints, s)).collect();
    (0..robot.dof().saturating_sub(1))
        .map(|i| {
            let r0 = relation(&samples[0][i], &samples[0][i + 1]);
            let r1 = relation(&samples[1][i], &samples[1][i + 1]);
            if r0 == r1 {
                r0
            } else {
                Relation::Skew
            }
        })
        .collect()
}

/// True when the axes of joints 4, 5, 6 meet in one point at both samples.
fn wrist_meets(robot: &Robot, fk: &Fk) -> bool {
    (0..2).all(|s| {
        let l = lines(robot, &fk.joints, s);
        let (a, b, c) = (&l[3], &l[4], &l[5]);
        if relation(a, b) != Relation::Intersecting || relation(b, c) != Relation::Intersecting {
            return false;
        }
        // the point of axis 4 nearest axis 5, then its distance from axis 6
        let n = cross(a.axis, b.axis);
        let t = dot(cross(sub(b.origin, a.origin), b.axis), n) / dot(n, n);
        let p: V3 = std::array::from_fn(|i| a.origin[i] + t * a.axis[i]);
        let off = cross(sub(p, c.origin), c.axis);
        norm(off) / norm(c.axis) < INTERSECT_TOLERANCE * (1.0 + norm(p))
    })
}

/// The class of an arm.
///
/// # Errors
/// [`NotSolvable`] naming the axes that are neither parallel nor intersecting, or what else keeps the arm out of
/// the classes.
pub fn classify(robot: &Robot, fk: &Fk) -> Result<Class, NotSolvable> {
    let relations = axis_relations(robot, fk);
    let kinds: Vec<JointKind> = robot.joint_kinds();
    let revolute = kinds.iter().filter(|k| **k == JointKind::Revolute).count();
    let prismatic = kinds.len() - revolute;
    let fail = |reason: String| NotSolvable { robot: robot.name.clone(), relations: relations.clone(), reason };
    let classes = "the closed forms cover arms whose axes are all parallel (planar 2R and 3R, RRP, SCARA) and \
                   six-joint arms whose last three axes meet in one point (a spherical wrist)";
    if robot.dof() >= 2 && relations.iter().all(|r| *r == Relation::Parallel) {
        if (2..=3).contains(&revolute) && prismatic <= 1 {
            return Ok(Class::ParallelAxes { revolute, prismatic });
        }
        return Err(fail(format!(
            "every axis is parallel, but {revolute} revolute and {prismatic} prismatic joints are not 2 or 3 turning \
             joints with at most one slide (a redundant or degenerate planar arm)"
        )));
    }
    if robot.dof() == 6 && kinds[3..].iter().all(|k| *k == JointKind::Revolute) && wrist_meets(robot, fk) {
        return Ok(Class::SphericalWrist);
    }
    let skew = skew_pairs(&relations);
    if robot.dof() == 6 {
        // a six-joint arm needs a spherical wrist: say what is wrong with axes 4, 5, 6
        let wrist: Vec<(usize, usize)> = skew.iter().copied().filter(|(a, _)| *a >= 4).collect();
        let why = if !kinds[3..].iter().all(|k| *k == JointKind::Revolute) {
            "joints 4, 5, 6 are not all revolute, so there is no spherical wrist".to_string()
        } else if wrist.is_empty() {
            "axes 4, 5, 6 meet pairwise (or are parallel) but not in one point, so there is no spherical wrist"
                .to_string()
        } else {
            format!("the last three axes do not meet in one point: {}", skew_text(&wrist))
        };
        return Err(fail(format!("{why}; {classes}")));
    }
    let why = if skew.is_empty() {
        format!("{} joints whose axes fit no class; {classes}", robot.dof())
    } else {
        format!("{}; {classes}", skew_text(&skew))
    };
    Err(fail(why))
}

/// The reason a spherical-wrist arm's first three joints have no closed form here.
pub(crate) fn position_failure(robot: &Robot, relations: &[Relation], unsolved: &[Name]) -> String {
    let skew: Vec<(usize, usize)> = skew_pairs(&relations[..2.min(relations.len())]);
    let names: Vec<String> = unsolved.iter().map(ToString::to_string).collect();
    let what = format!("the wrist centre's position does not give {} by the algebraic steps", names.join(", "));
    if skew.is_empty() {
        format!("{what} (robot {})", robot.name)
    } else {
        format!("{what}: {}", skew_text(&skew))
    }
}
