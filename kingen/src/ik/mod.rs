//! Closed-form inverse kinematics with every solution branch, derived from the robot's own forward kinematics.
//!
//! [`derive()`] recognises the arm's kinematic class from its joint axes ([`classify`], tolerances stated there),
//! writes down the matrix equations of its forward kinematics (Paul's inverse-transform method, plus squared
//! lengths), and solves them by the classical algebraic steps (`a c + b s = d`, a 2x2 linear system in `c`, `s`,
//! a factor shared by two equations; see the solver's table), one unknown at a time:
//!
//! - **parallel axes** (planar 2R and 3R, the lecture's RRP, the SCARA): the position gives the joints in the
//!   plane (the distance equation, then a linear system) and the slide; the orientation about the common axis,
//!   when one joint is left, the last turning joint.
//! - **spherical wrist** (PUMA 560, Stanford arm): the wrist centre `w = p + R u` (where `u` is the wrist centre
//!   in the tool frame, derived and checked exactly), whose equations give q1..q3; then `M = R_03^T R = R_36`
//!   gives q4..q6.
//! - **three parallel axes** (six revolute joints, axes 2, 3, 4 parallel, axes 5 and 6 meeting: the Universal
//!   Robots arms): the point `w = p + R u` where axes 5 and 6 meet gives q1 (its offset along the parallel axes is
//!   constant), the rotation's row along those axes q6 (up to the sign of `s5`) and q5, and the planar 3R arm of
//!   joints 2, 3, 4 q3 (elbow), q2, q4. Branches `sigma1` (shoulder), `sigma6` (wrist), `sigma3` (elbow): 8.
//!   Conventions at its singularities are in the notes of the three-parallel-axes solver (`s5 = 0` sets `q6 = 0`).
//!
//! - **wrist at the base** (six joints whose first three axes meet in one point, such as the Panda's shoulder):
//!   read backwards, `inv(T) = inv(Tool) inv(A6) .. inv(A1) inv(Base)` is an arm whose last three axes meet, so
//!   the spherical-wrist steps apply unchanged to the reversed chain: the meeting point `u` (fixed in the base
//!   frame) seen from the tool, `w = inv(T) u = R^T (u - p)`, gives q6, q5, q4, and `M = R_03^T R^T` of the
//!   reversed chain gives q3, q2, q1. Nothing is re-typed: the equations are the entries of the inverted link
//!   transforms.
//! - **seven joints with one held fixed** ([`derive_free`], `kingen ik ROBOT --free q7`, the macro's
//!   `ik(free: q7)`): the free joint's link transform joins its neighbour (`A7*Tool`, `A2*A3`), its variable is a
//!   parameter (the program's last input, copied to its place in every branch's output), and the other six must
//!   fall into one of the classes above ([`free_choices`] lists the joints for which they do: the Panda with q7
//!   given has a wrist at the base, the iiwa with q3 given a spherical wrist).
//!
//! **Tolerances.** The class is read from the joint axes at two generic configurations: two axes are parallel
//! when the sine of their angle is below [`PARALLEL_TOLERANCE`] (`1e-9`), meeting when their common normal is
//! shorter than [`INTERSECT_TOLERANCE`] (`1e-9`) times `1 + |origin|`; the solver then checks what the class
//! needs exactly in the algebra. Axes between `1e-9` and [`NEAR_TOLERANCE`] (`1e-3`) of parallel (a calibrated
//! table) are named in the message, not silently taken as parallel or skew. The class line ([`Ik::class_note`])
//! says which structure was found and why each other class does not apply.
//!
//! The result is a list of [`Step`]s (printed as text or LaTeX by [`crate::emit::ik_derivation`]) and one
//! straight-line [`Program`] over the inputs `r11 .. r33, px, py, pz` (the pose) and the robot's parameters,
//! with outputs `q{b}_{j}` (branch `b` from 0, joint `j` from 1) and `valid{b}` (1 or 0) for every branch.
//!
//! **Branches.** Each step with two roots carries a sign `sigma_j` (for the joint it solves); branch `b` takes the
//! binary digits of `b` as the signs (digit 0 is `+1`, 1 is `-1`), the first branching step the most significant.
//! For the PUMA that is `sigma1` (shoulder), `sigma3` (elbow), `sigma4` (wrist flip): 8 branches.
//!
//! **Validity** is computed without branches: every square root is taken of `max(0, radicand)` and the branch is
//! valid when each radicand is at least `-1e-12` times the size of its terms (roundoff at the workspace boundary
//! is not a miss); an unreachable pose gives `valid = 0` and finite values. An arm with fewer than six joints
//! cannot choose every pose entry: its branch is valid only when it also reproduces the whole pose, each entry
//! within `1e-9 (1 + |entry|)`. Branches with the same joint values (at a singularity) are all reported.
//!
//! **Singularities.** Where two equations share a factor of later unknowns that vanishes (the PUMA's wrist at
//! `s5 = 0`, the Stanford arm's `d3 = 0`) the angle is undetermined: the program sets it to 0 (when `|(y, x)|`
//! of its `atan2` is below `1e-12`) and the later joints take the whole rotation, so the branch is still valid.
//! Where an `atan2(0, 0)` remains (a shoulder singularity) it gives 0 as well.
//!
//! A robot outside the classes gets [`IkError::NotSolvable`], naming the axes that are neither parallel nor
//! intersecting; an arm of six revolute joints then has every solution from [`crate::numeric::General6r`] (the
//! general method, at run time), any other arm [`crate::numeric::dls_ik`] (one solution near a seed).

mod arm;
mod classify;
mod derivation;
mod equation;
mod notation;
mod parallel;
mod pattern;
mod pieper;
mod planar;
mod program;
mod solution;
mod solver;
mod source;

pub use classify::{
    axis_relations, classify, classify_free, others, skew_pairs, Class, NotSolvable, Relation, INTERSECT_TOLERANCE,
    NEAR_TOLERANCE, PARALLEL_TOLERANCE,
};
pub use derivation::{Note, Piece, Step};
pub use notation::{ChainEquation, Entry, FactorName, Link, Term};
pub use source::Source;

use crate::kinematics::{forward_kinematics, Transform};
use crate::robot::Robot;
use crate::sym::{Expr, Name, Program, TrigPoly};
use std::collections::{BTreeMap, BTreeSet};
use std::fmt;

/// The closed-form inverse kinematics of one robot.
#[derive(Clone, Debug)]
pub struct Ik {
    /// The robot's name.
    pub robot: String,
    /// Its kinematic class.
    pub class: Class,
    /// The class in words, with how it is solved.
    pub class_note: Note,
    /// The robot's parameter symbols (inputs of the program after the pose).
    pub parameters: Vec<Name>,
    /// The derivation.
    pub steps: Vec<Step>,
    /// The sign symbols of the branching steps, most significant first.
    pub signs: Vec<Name>,
    /// The number of branches, `2^signs.len()`.
    pub branches: usize,
    /// The number of joints.
    pub dof: usize,
    /// The joint held fixed (a seven-joint arm's free joint): an input of the program after the parameters,
    /// copied to its place in every branch's output.
    pub free: Option<Name>,
    /// The straight-line program: inputs [`pose_names`] then [`Ik::parameters`]; outputs `q{b}_{j}` and
    /// `valid{b}` for each branch `b`, joints `j` in order.
    pub program: Program,
}

/// One branch of a solution.
#[derive(Clone, Debug, PartialEq)]
pub struct Solution {
    /// The joint values (radians for revolute joints, wrapped to `(-pi, pi]` where an `atan2` gives them).
    pub q: Vec<f64>,
    /// Whether this branch reaches the pose.
    pub valid: bool,
}

/// Why there is no closed form.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum IkError {
    /// The arm is outside every class (the numeric fallback applies).
    NotSolvable(NotSolvable),
    /// A class's assumption failed in the algebra (the message names the robot).
    Derive(String),
    /// The forward kinematics could not be derived: a row's field is outside the algebra.
    Kinematics {
        /// The robot's name.
        robot: String,
        /// What failed, and in which row.
        error: crate::kinematics::DeriveError,
    },
}

impl fmt::Display for IkError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            IkError::NotSolvable(n) => n.fmt(f),
            IkError::Derive(m) => f.write_str(m),
            IkError::Kinematics { robot, error } => write!(f, "{robot}: {error}"),
        }
    }
}
impl std::error::Error for IkError {}

/// The pose inputs `r11 r12 r13 r21 .. r33 px py pz`.
#[must_use]
pub fn pose_names() -> Vec<Name> {
    let mut out: Vec<Name> = Vec::with_capacity(12);
    for i in 1..=3 {
        for j in 1..=3 {
            out.push(Name::new(&format!("r{i}{j}")).expect("valid name"));
        }
    }
    out.extend(["px", "py", "pz"].iter().map(|s| Name::new(s).expect("valid name")));
    out
}

/// The pose as a symbolic transform of the inputs.
pub(crate) fn pose_transform() -> Transform {
    let n = pose_names();
    Transform {
        r: std::array::from_fn(|i| std::array::from_fn(|j| TrigPoly::sym(n[3 * i + j]))),
        p: std::array::from_fn(|i| TrigPoly::sym(n[9 + i])),
    }
}

/// A fixed base or tool transform of a robot file.
pub(crate) fn fixed(m: &Option<[[Expr; 4]; 4]>, what: &str) -> Result<Option<Transform>, IkError> {
    let Some(m) = m else { return Ok(None) };
    let mut rows: [[TrigPoly; 4]; 3] = Default::default();
    for (i, row) in rows.iter_mut().enumerate() {
        for (j, cell) in row.iter_mut().enumerate() {
            *cell = m[i][j].to_trig().map_err(|e| IkError::Derive(format!("{what} [{}][{}]: {e}", i + 1, j + 1)))?;
        }
    }
    Ok(Some(Transform::from_rows(&rows)))
}

/// The robot's fixed base as the first factor of a chain (`Base`), when it has one.
pub(crate) fn base_factor(robot: &Robot) -> Result<Option<equation::Factor>, IkError> {
    let base = fixed(&robot.base, "base")?;
    Ok(base.map(|t| equation::Factor { name: FactorName::link(Link::Base), t }))
}

/// The robot's fixed tool as the last factor of a chain (`Tool`), when it has one.
pub(crate) fn tool_factor(robot: &Robot) -> Result<Option<equation::Factor>, IkError> {
    let tool = fixed(&robot.tool, "tool")?;
    Ok(tool.map(|t| equation::Factor { name: FactorName::link(Link::Tool), t }))
}

/// Derives the inverse kinematics of `robot`.
///
/// # Errors
/// [`IkError::NotSolvable`] for an arm outside the classes; [`IkError::Derive`] when its forward kinematics
/// cannot be derived.
///
/// # Example
/// ```
/// let robot = kingen::robot::builtin("planar2r").unwrap();
/// let ik = kingen::ik::derive(&robot).unwrap();
/// assert_eq!(ik.branches, 2); // elbow up and down
/// ```
pub fn derive(robot: &Robot) -> Result<Ik, IkError> {
    derive_free(robot, None)
}

/// [`derive()`] with joint `free` (0-based) of a seven-joint arm held fixed: its variable is a parameter of the
/// derivation (the last input of the program), and the other six are solved.
///
/// # Errors
/// As [`derive()`]; a free joint on an arm that is not of seven joints, or one whose other six fall into no
/// class ([`free_choices`] lists those that do).
///
/// # Example
/// ```
/// let robot = kingen::robot::builtin("iiwa14").unwrap();
/// let ik = kingen::ik::derive_free(&robot, Some(2)).unwrap(); // q3 held fixed
/// assert_eq!(ik.class, kingen::ik::Class::SphericalWrist);
/// assert_eq!(ik.branches, 8);
/// ```
pub fn derive_free(robot: &Robot, free: Option<usize>) -> Result<Ik, IkError> {
    if robot.chain.is_some() {
        return derive_chain(robot, free);
    }
    let fk = forward_kinematics(robot).map_err(|error| IkError::Kinematics { robot: robot.name.clone(), error })?;
    if free.is_none() && robot.dof() == 7 {
        let (works, rejected) = tried_choices(robot, &fk);
        return Err(IkError::NotSolvable(NotSolvable {
            robot: robot.name.clone(),
            relations: axis_relations(robot, &fk),
            reason: classify::seven_joints(robot, &works, &rejected),
        }));
    }
    let class = classify_free(robot, &fk, free).map_err(IkError::NotSolvable)?;
    let parameters = robot.parameters();
    let joints: Vec<Name> = robot.joint_names();
    let free_name = free.map(|f| joints[f]);
    let mut taken: BTreeSet<Name> = parameters.iter().copied().collect();
    taken.extend(pose_names());
    taken.extend(joints.iter().copied());
    let mut ctx = solver::Context {
        params: parameters.iter().copied().chain(free_name).collect(),
        joints: joints.iter().copied().filter(|j| Some(*j) != free_name).collect(),
        taken,
        sample: generic_point(&parameters, &joints, &fk)?,
    };
    let name = robot.name.as_str();
    let (steps, check) = match (class, free) {
        (Class::ParallelAxes { revolute, .. }, None) => planar::derive(robot, &fk, revolute, &ctx)?,
        (Class::ThreeParallel, None) => (parallel::derive(robot, &fk, &mut ctx)?, Vec::new()),
        (Class::SphericalWrist, _) => {
            let arm = arm::Arm::of_robot(robot, free)?;
            let axes: Vec<_> =
                fk.joints.iter().enumerate().filter(|(i, _)| Some(*i) != free).map(|(_, a)| a.clone()).collect();
            let uv = pieper::wrist_centre(name, &axes, &fk.tool.inverse(), &arm.frame(3), &ctx)?;
            let relations = classify::remaining_relations(robot, &fk, free);
            (pieper::derive(name, &arm, uv, &relations, &mut ctx)?, Vec::new())
        }
        (Class::BaseWrist, _) => {
            let arm = arm::Arm::of_robot(robot, free)?;
            let axes: Vec<_> =
                fk.joints.iter().enumerate().filter(|(i, _)| Some(*i) != free).map(|(_, a)| a.clone()).collect();
            let uv = pieper::base_centre(name, &axes, &arm.frame(3), &ctx)?;
            let mut relations = classify::remaining_relations(robot, &fk, free);
            relations.reverse();
            (pieper::derive(name, &arm.reversed(), uv, &relations, &mut ctx)?, Vec::new())
        }
        (class, Some(f)) => {
            return Err(IkError::Derive(format!(
                "{name}: with q{} held fixed the other six joints have {}, which is derived for a six-joint table \
                 only; hold another joint fixed",
                f + 1,
                class.short()
            )))
        }
    };
    let mut inputs = pose_names();
    inputs.extend(parameters.iter().copied());
    inputs.extend(free_name);
    let (program, branches) = program::build(&steps, &joints, inputs, &check);
    let mut class_note = class.note();
    if let Some(q) = free_name {
        class_note =
            class_note.words(" (with ").math(Expr::Sym(q)).words(" held fixed, a parameter of the derivation)");
    }
    let others = others(robot, &fk, free, class);
    if !others.is_empty() {
        class_note = class_note.words(&format!(". Not the other classes: {others}"));
    }
    Ok(Ik {
        robot: robot.name.clone(),
        class,
        class_note,
        parameters,
        signs: steps.iter().filter_map(|s| s.sign).collect(),
        steps,
        branches,
        dof: robot.dof(),
        free: free_name,
        program,
    })
}

/// The joints of a seven-joint arm that can be held fixed so that the closed forms solve the other six, each
/// with the class those fall into (derived to be sure: a class read from the axes whose position problem the
/// algebraic steps do not reach is left out).
///
/// # Example
/// ```
/// let robot = kingen::robot::builtin("panda").unwrap();
/// let fk = kingen::kinematics::forward_kinematics(&robot).unwrap();
/// let free: Vec<usize> = kingen::ik::free_choices(&robot, &fk).iter().map(|(f, _)| f + 1).collect();
/// assert!(free.contains(&7));
/// ```
#[must_use]
pub fn free_choices(robot: &Robot, fk: &crate::kinematics::Fk) -> Vec<(usize, Class)> {
    tried_choices(robot, fk).0
}

/// Free joints (0-based) that work, with their class; and those that do not, with why.
type Choices = (Vec<(usize, Class)>, Vec<(usize, String)>);

/// The free joints that work, and those whose axes fit a class but whose derivation fails (with why).
fn tried_choices(robot: &Robot, fk: &crate::kinematics::Fk) -> Choices {
    let mut works = Vec::new();
    let mut rejected = Vec::new();
    for (f, class) in classify::structural_choices(robot, fk) {
        match derive_free(robot, Some(f)) {
            Ok(_) => works.push((f, class)),
            Err(e) => {
                let why = e.to_string();
                let why = why.strip_prefix(&format!("{}: ", robot.name)).unwrap_or(&why).to_string();
                rejected.push((f, format!("the axes fit {} but {why}", class.short())));
            }
        }
    }
    (works, rejected)
}

/// A chain's inverse kinematics: classified and solved as its DH table ([`crate::kinematics::dh_fit`], with the
/// base and tool that complete it) is; the joint variables are the chain's own, so the solutions are too.
fn derive_chain(robot: &Robot, free: Option<usize>) -> Result<Ik, IkError> {
    let fit = match crate::kinematics::dh_fit(robot, crate::robot::Convention::Standard) {
        Ok(fit) => fit,
        Err(e) => {
            // no table: the class still says whether a closed form exists, and the numeric path applies
            let fk =
                forward_kinematics(robot).map_err(|error| IkError::Kinematics { robot: robot.name.clone(), error })?;
            let class = classify_free(robot, &fk, free).map_err(IkError::NotSolvable)?;
            return Err(IkError::NotSolvable(NotSolvable {
                robot: robot.name.clone(),
                relations: axis_relations(robot, &fk),
                reason: format!(
                    "its axes are of the class \"{}\", but the closed forms are derived on a DH table and none was \
                     found for this chain ({e})",
                    class.describe()
                ),
            }));
        }
    };
    let mut ik = derive_free(&fit.robot, free)?;
    ik.class_note = ik.class_note.words(" (derived on the chain's DH table, as `kingen dh` prints it)");
    Ok(ik)
}

/// Generic values for the parameters and joints, and the pose they give.
fn generic_point(
    parameters: &[Name],
    joints: &[Name],
    fk: &crate::kinematics::Fk,
) -> Result<BTreeMap<Name, f64>, IkError> {
    const JOINTS: [f64; 8] = [0.61, -0.93, 1.27, -0.42, 0.88, -1.31, 0.53, -0.71];
    let mut sample = BTreeMap::new();
    for (k, p) in parameters.iter().enumerate() {
        sample.insert(*p, 0.37 + 0.61 * ((7 * k + 3) % 11) as f64 / 11.0);
    }
    for (i, q) in joints.iter().enumerate() {
        sample.insert(*q, JOINTS[i % JOINTS.len()] * (1.0 + 0.1 * (i / JOINTS.len()) as f64));
    }
    let names = pose_names();
    for i in 0..3 {
        for j in 0..3 {
            let v = fk.tool.r[i][j].eval(&|n| sample.get(&n).copied());
            sample.insert(
                names[3 * i + j],
                v.map_err(|n| IkError::Derive(format!("the pose uses `{n}`, which is not a parameter")))?,
            );
        }
        let v = fk.tool.p[i].eval(&|n| sample.get(&n).copied());
        sample.insert(
            names[9 + i],
            v.map_err(|n| IkError::Derive(format!("the pose uses `{n}`, which is not a parameter")))?,
        );
    }
    Ok(sample)
}

impl Ik {
    /// Every branch at a pose given as the top three rows of the 4x4 matrix, row-major (`r11 r12 r13 px r21 ..
    /// pz`), with the robot's parameters from `params`.
    ///
    /// # Errors
    /// The first parameter without a value.
    pub fn solve(&self, pose: &[f64; 12], params: &dyn Fn(Name) -> Option<f64>) -> Result<Vec<Solution>, Name> {
        let names = pose_names();
        let value = |n: Name| -> Option<f64> {
            // pose_names is r11..r33 then px py pz; the pose is row-major with p in column 4
            if let Some(k) = names.iter().position(|m| *m == n) {
                let (row, col) = if k < 9 { (k / 3, k % 3) } else { (k - 9, 3) };
                return Some(pose[4 * row + col]);
            }
            params(n)
        };
        let out = self.program.eval(&value)?;
        let per = self.dof + 1;
        Ok((0..self.branches)
            .map(|b| Solution { q: out[b * per..b * per + self.dof].to_vec(), valid: out[b * per + self.dof] > 0.5 })
            .collect())
    }
}
