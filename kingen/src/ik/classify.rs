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
//! PUMA 560, the Stanford arm), and six revolute joints whose axes 2, 3, 4 are parallel and axes 5, 6 meet (the
//! Universal Robots arms). The solvers then verify what the class needs exactly in the algebra (the wrist
//! centre; the axes 2, 3, 4 exactly parallel and the point where axes 5 and 6 meet), so a numeric table is
//! classified with the tolerances above and solved only when its algebra agrees: a table whose axes are parallel
//! only to `1e-6` (a calibrated arm) is not parallel here, and the message says how close it came
//! ([`NEAR_TOLERANCE`]).

use super::derivation::Note;
use crate::kinematics::{Fk, JointAxis};
use crate::robot::{JointKind, Robot};
use crate::sym::{Expr, Name, TrigPoly};
use std::collections::BTreeMap;
use std::fmt;

/// Below this sine of their angle two axes are parallel.
pub const PARALLEL_TOLERANCE: f64 = 1e-9;
/// Below this length (relative to `1 + |origin|`) the common normal of two axes makes them intersect.
pub const INTERSECT_TOLERANCE: f64 = 1e-9;

/// Below this sine of their angle (and above [`PARALLEL_TOLERANCE`]) two axes that are not parallel are named in
/// the message as nearly parallel: a calibrated table, for which the closed forms do not apply.
pub const NEAR_TOLERANCE: f64 = 1e-3;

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
    /// Six revolute joints whose axes 2, 3, 4 are parallel and whose axes 5 and 6 meet (Pieper's second class:
    /// the Universal Robots arms).
    ThreeParallel,
    /// Six joints whose first three revolute axes meet in one point (a wrist at the base, such as the Franka
    /// Panda's shoulder with q7 held fixed): solved read backwards, as a spherical wrist.
    BaseWrist,
}

impl Class {
    /// One line saying what the class is and how it is solved.
    #[must_use]
    pub fn describe(&self) -> String {
        self.note().to_string()
    }

    /// [`Class::describe`] as words and formulas.
    #[must_use]
    pub fn note(&self) -> Note {
        let q = |j: usize| Expr::Sym(Name::joint(j));
        // `q1, q2, q3`
        let joints = |js: &[usize]| {
            js.iter().enumerate().fold(Note::default(), |n, (k, j)| if k == 0 { n } else { n.words(", ") }.math(q(*j)))
        };
        match self {
            Class::ParallelAxes { revolute, prismatic } => Note::default().words(&format!(
                "every joint axis parallel ({revolute} revolute{}): the position gives the joints in the plane{}{}",
                if *prismatic > 0 { ", 1 prismatic along the axes" } else { "" },
                if *prismatic > 0 { " and the slide" } else { "" },
                if *revolute > 2 { ", the orientation about the axes the last turning joint" } else { "" }
            )),
            Class::SphericalWrist => {
                let note = Note::default().words(
                    "six joints with a spherical wrist (axes 4, 5, 6 meet in the wrist centre): the wrist centre's \
                     position gives ",
                );
                note.then(joints(&[1, 2, 3]))
                    .words(", the orientation ")
                    .math(Expr::sym("R_36"))
                    .words(" = ")
                    .transposed(Name::new("R_03").expect("valid name"))
                    .words(" R gives ")
                    .then(joints(&[4, 5, 6]))
            }
            Class::ThreeParallel => Note::default()
                .words(
                    "six revolute joints with axes 2, 3, 4 parallel and axes 5 and 6 meeting (three parallel axes): \
                     the point w where axes 5 and 6 meet has a constant offset along the parallel axes, which gives ",
                )
                .math(q(1))
                .words("; the rotation's row along those axes gives ")
                .math(q(6))
                .words(" and ")
                .math(q(5))
                .words("; the planar 3R arm of joints 2, 3, 4 gives ")
                .then(joints(&[3, 2, 4])),
            Class::BaseWrist => Note::default().words(
                "six joints with a wrist at the base (axes 1, 2, 3 meet in one point): read backwards, inv(T) = \
                 inv(Tool)*inv(A6)*..*inv(A1)*inv(Base) is an arm with a spherical wrist; the point where axes 1, \
                 2, 3 meet, seen from the tool, gives the last three joints, the rotation of the first three the \
                 rest",
            ),
        }
    }

    /// A few words naming the class.
    #[must_use]
    pub fn short(&self) -> &'static str {
        match self {
            Class::ParallelAxes { .. } => "every axis parallel",
            Class::SphericalWrist => "a spherical wrist",
            Class::ThreeParallel => "three parallel axes",
            Class::BaseWrist => "a wrist at the base",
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
    relations_of(&samples)
}

/// True when the three axes `l[k..k+3]` meet in one point.
fn meet(l: &[Line], k: usize) -> bool {
    let (a, b, c) = (&l[k], &l[k + 1], &l[k + 2]);
    if relation(a, b) != Relation::Intersecting || relation(b, c) != Relation::Intersecting {
        return false;
    }
    // the point of the first axis nearest the second, then its distance from the third
    let n = cross(a.axis, b.axis);
    let t = dot(cross(sub(b.origin, a.origin), b.axis), n) / dot(n, n);
    let p: V3 = std::array::from_fn(|i| a.origin[i] + t * a.axis[i]);
    let off = cross(sub(p, c.origin), c.axis);
    norm(off) / norm(c.axis) < INTERSECT_TOLERANCE * (1.0 + norm(p))
}

/// The axes of the joints left to solve when joint `free` (0-based) is held fixed, with their joint numbers.
fn remaining(fk: &Fk, free: Option<usize>) -> (Vec<JointAxis>, Vec<usize>) {
    fk.joints.iter().enumerate().filter(|(i, _)| Some(*i) != free).map(|(i, a)| (a.clone(), i + 1)).unzip()
}

/// The class of an arm.
///
/// # Errors
/// [`NotSolvable`] naming the axes that are neither parallel nor intersecting, or what else keeps the arm out of
/// the classes; for a seven-joint arm, which joints can be held fixed (`--free`) to leave a solvable six.
pub fn classify(robot: &Robot, fk: &Fk) -> Result<Class, NotSolvable> {
    classify_free(robot, fk, None)
}

/// The class of the six joints left when joint `free` (0-based) of a seven-joint arm is held fixed (`None`: the
/// arm as it is).
///
/// # Errors
/// As [`classify`]; a free joint on an arm that is not of seven joints.
pub fn classify_free(robot: &Robot, fk: &Fk, free: Option<usize>) -> Result<Class, NotSolvable> {
    let all = axis_relations(robot, fk);
    let fail_all = |reason: String| NotSolvable { robot: robot.name.clone(), relations: all.clone(), reason };
    match free {
        Some(f) if robot.dof() != 7 || f >= 7 => {
            return Err(fail_all(format!(
                "a free joint (--free, `ik(free: ..)`) is for arms of seven joints, and {} has {}",
                robot.name,
                robot.dof()
            )))
        }
        None if robot.dof() == 7 => {
            let works = structural_choices(robot, fk);
            return Err(fail_all(seven_joints(robot, &works, &[])));
        }
        _ => {}
    }
    let (axes, numbers) = remaining(fk, free);
    let mut kinds: Vec<JointKind> = robot.joint_kinds();
    if let Some(f) = free {
        kinds.remove(f);
    }
    let samples: Vec<Vec<Line>> = (0..2).map(|s| lines(robot, &axes, s)).collect();
    let relations = relations_of(&samples);
    let held = free.map(|f| format!("with q{} held fixed, ", f + 1)).unwrap_or_default();
    let near = near_parallel(&samples[0], &numbers);
    let fail = |reason: String| {
        let reason = match &near {
            Some(n) => format!("{held}{reason}; {n}"),
            None => format!("{held}{reason}"),
        };
        NotSolvable { robot: robot.name.clone(), relations: all.clone(), reason }
    };
    let found = class_of(&samples, &relations, &kinds);
    found.ok_or_else(|| fail(why_not(&relations, &kinds, &numbers, None)))
}

/// The classes whose structure `samples` have, in the order tried.
fn class_of(samples: &[Vec<Line>], relations: &[Relation], kinds: &[JointKind]) -> Option<Class> {
    let n = kinds.len();
    let revolute = kinds.iter().filter(|k| **k == JointKind::Revolute).count();
    let prismatic = n - revolute;
    if n >= 2 && relations.iter().all(|r| *r == Relation::Parallel) {
        return ((2..=3).contains(&revolute) && prismatic <= 1).then_some(Class::ParallelAxes { revolute, prismatic });
    }
    if n != 6 {
        return None;
    }
    if kinds[3..].iter().all(|k| *k == JointKind::Revolute) && samples.iter().all(|l| meet(l, 3)) {
        return Some(Class::SphericalWrist);
    }
    if revolute == 6
        && relations[1] == Relation::Parallel
        && relations[2] == Relation::Parallel
        && relations[0] != Relation::Parallel
        && relations[3] != Relation::Parallel
        && relations[4] == Relation::Intersecting
    {
        return Some(Class::ThreeParallel);
    }
    if kinds[..3].iter().all(|k| *k == JointKind::Revolute) && samples.iter().all(|l| meet(l, 0)) {
        return Some(Class::BaseWrist);
    }
    None
}

/// Why the classes other than `found` do not apply, in words (joint numbers from `numbers`).
fn why_not(relations: &[Relation], kinds: &[JointKind], numbers: &[usize], found: Option<Class>) -> String {
    let n = kinds.len();
    let ax = |k: usize| numbers[k];
    let revolute = kinds.iter().filter(|k| **k == JointKind::Revolute).count();
    let prismatic = n - revolute;
    let mut out: Vec<String> = Vec::new();
    if !matches!(found, Some(Class::ParallelAxes { .. })) {
        match relations.iter().position(|r| *r != Relation::Parallel) {
            Some(i) => out.push(format!("not every axis parallel (axes {} and {} are not)", ax(i), ax(i + 1))),
            None if n >= 2 => out.push(format!(
                "every axis is parallel, but {revolute} revolute and {prismatic} prismatic joints are not 2 or 3 \
                 turning joints with at most one slide (a redundant or degenerate planar arm)"
            )),
            None => out.push("a single joint".to_string()),
        }
    }
    if n == 6 {
        let triple = |k: usize| format!("axes {}, {}, {}", ax(k), ax(k + 1), ax(k + 2));
        let meets = |k: usize| {
            if (k..k + 3).any(|i| kinds[i] != JointKind::Revolute) {
                format!("joints {} are not all revolute", triple(k).trim_start_matches("axes "))
            } else {
                let skew: Vec<(usize, usize)> = relations[k..k + 2]
                    .iter()
                    .enumerate()
                    .filter(|(_, r)| **r == Relation::Skew)
                    .map(|(i, _)| (ax(k + i), ax(k + i + 1)))
                    .collect();
                if skew.is_empty() {
                    format!("{} meet pairwise (or are parallel) but not in one point", triple(k))
                } else {
                    format!("{} do not meet in one point: {}", triple(k), skew_text(&skew))
                }
            }
        };
        if found != Some(Class::SphericalWrist) {
            out.push(format!("not a spherical wrist ({})", meets(3)));
        }
        if found != Some(Class::ThreeParallel) {
            let p = |i: usize| if relations[i] == Relation::Parallel { "parallel" } else { "not parallel" };
            let why = if revolute < 6 {
                "not six revolute joints".to_string()
            } else if relations[0] == Relation::Parallel || relations[3] == Relation::Parallel {
                "more than three consecutive axes parallel".to_string()
            } else {
                format!(
                    "axes {} and {} {}, axes {} and {} {}, axes {} and {} {}",
                    ax(1),
                    ax(2),
                    p(1),
                    ax(2),
                    ax(3),
                    p(2),
                    ax(4),
                    ax(5),
                    if relations[4] == Relation::Intersecting { "meeting" } else { "not meeting" }
                )
            };
            out.push(format!("not three parallel axes ({why})"));
        }
        if found != Some(Class::BaseWrist) {
            out.push(format!("not a wrist at the base ({})", meets(0)));
        }
    } else if n > 3 {
        out.push(format!(
            "{n} joints: the six-joint classes (a spherical wrist at either end, three parallel axes) need six"
        ));
    }
    let classes = "the closed forms cover arms whose axes are all parallel (planar 2R and 3R, RRP, SCARA), \
                   six-joint arms whose last three or first three axes meet in one point (a spherical wrist, or one \
                   at the base), six revolute joints with axes 2, 3, 4 parallel and axes 5, 6 meeting (the \
                   Universal Robots arms), and seven-joint arms with one joint held fixed (`--free`) that leave one \
                   of these";
    if found.is_some() {
        out.join("; ")
    } else {
        format!("{}; {classes}", out.join("; "))
    }
}

/// The relations of consecutive axes at two samples (skew where they disagree).
fn relations_of(samples: &[Vec<Line>]) -> Vec<Relation> {
    (0..samples[0].len().saturating_sub(1))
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

/// Why the other classes did not apply to an arm of class `found` (joint `free` held fixed), for the class
/// line.
#[must_use]
pub fn others(robot: &Robot, fk: &Fk, free: Option<usize>, found: Class) -> String {
    let (axes, numbers) = remaining(fk, free);
    let mut kinds: Vec<JointKind> = robot.joint_kinds();
    if let Some(f) = free {
        kinds.remove(f);
    }
    let samples: Vec<Vec<Line>> = (0..2).map(|s| lines(robot, &axes, s)).collect();
    why_not(&relations_of(&samples), &kinds, &numbers, Some(found))
}

/// The relations of consecutive axes of the joints left when joint `free` is held fixed.
pub(crate) fn remaining_relations(robot: &Robot, fk: &Fk, free: Option<usize>) -> Vec<Relation> {
    let (axes, _) = remaining(fk, free);
    let samples: Vec<Vec<Line>> = (0..2).map(|s| lines(robot, &axes, s)).collect();
    relations_of(&samples)
}

/// The joints of a seven-joint arm that can be held fixed, each with the class the other six then fall into by
/// their axes (whether the algebraic steps then reach every joint is [`super::free_choices`]).
pub(crate) fn structural_choices(robot: &Robot, fk: &Fk) -> Vec<(usize, Class)> {
    if robot.dof() != 7 {
        return Vec::new();
    }
    (0..7)
        .filter_map(|f| {
            let (axes, _) = remaining(fk, Some(f));
            let mut kinds: Vec<JointKind> = robot.joint_kinds();
            kinds.remove(f);
            let samples: Vec<Vec<Line>> = (0..2).map(|s| lines(robot, &axes, s)).collect();
            // three parallel axes are derived for a plain six-joint table only
            class_of(&samples, &relations_of(&samples), &kinds).filter(|c| *c != Class::ThreeParallel).map(|c| (f, c))
        })
        .collect()
}

/// Why a seven-joint arm needs a free joint, and which ones do (`works`), or fit a class by their axes but are
/// not reached by the algebraic steps (`rejected`, with the reason).
pub(crate) fn seven_joints(robot: &Robot, works: &[(usize, Class)], rejected: &[(usize, String)]) -> String {
    let list: Vec<String> = works.iter().map(|(f, c)| format!("q{} ({})", f + 1, c.short())).collect();
    let how = if list.is_empty() {
        "with no single joint held fixed are the other six solved by the closed forms, so there is none".to_string()
    } else {
        let q = works[0].0 + 1;
        format!(
            "hold one joint fixed and solve the other six: with {} given, they are solved; e.g. `kingen ik {} --free \
             q{q}` (the derivation with it as a parameter), `--free q{q}=0.3 --pose ..`, or `ik(free: q{q})` in the \
             macro",
            list.join(", or "),
            robot.name,
        )
    };
    let rejected: Vec<String> = rejected.iter().map(|(f, why)| format!("with q{} held fixed, {why}", f + 1)).collect();
    let rejected = if rejected.is_empty() { String::new() } else { format!(" (the others: {})", rejected.join("; ")) };
    format!("seven joints are redundant for a six-entry pose (one joint too many): {how}{rejected}")
}

/// Consecutive axes that are within [`NEAR_TOLERANCE`] of parallel without being parallel, in words.
fn near_parallel(l: &[Line], numbers: &[usize]) -> Option<String> {
    let near: Vec<String> = l
        .windows(2)
        .enumerate()
        .filter_map(|(i, p)| {
            let sine = norm(cross(p[0].axis, p[1].axis)) / (norm(p[0].axis) * norm(p[1].axis));
            (PARALLEL_TOLERANCE..NEAR_TOLERANCE)
                .contains(&sine)
                .then(|| format!("axes {} and {} are {sine:.1e} rad from parallel", numbers[i], numbers[i + 1]))
        })
        .collect();
    (!near.is_empty()).then(|| {
        format!(
            "{} (a calibrated table?): the closed forms need them exactly parallel (sine of the angle below {:.0e}); \
             solve the nominal table and refine numerically",
            near.join(", "),
            PARALLEL_TOLERANCE
        )
    })
}

/// The reason a spherical-wrist arm's first three joints have no closed form here (`relations[i]` relates the
/// axes of joints `numbers[i]` and `numbers[i + 1]`).
pub(crate) fn position_failure(robot: &str, relations: &[Relation], numbers: &[usize], unsolved: &[Name]) -> String {
    let skew: Vec<(usize, usize)> = skew_pairs(&relations[..2.min(relations.len())])
        .into_iter()
        .map(|(a, b)| (numbers[a - 1], numbers[b - 1]))
        .collect();
    let names: Vec<String> = unsolved.iter().map(ToString::to_string).collect();
    let what = format!("the wrist centre's position does not give {} by the algebraic steps", names.join(", "));
    if skew.is_empty() {
        format!("{what} (robot {robot})")
    } else {
        format!("{what}: {}", skew_text(&skew))
    }
}
