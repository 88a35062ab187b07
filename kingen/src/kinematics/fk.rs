//! Forward kinematics: the link transforms of a DH table and their products `0T1 .. 0Tn`.

use super::Transform;
use crate::robot::{Convention, JointKind, Robot};
use crate::sym::{Expr, Name, TrigPoly};

/// Every frame of an arm.
#[derive(Clone, Debug)]
pub struct Fk {
    /// `0T1 .. 0Tn` (the base transform included, the tool not).
    pub frames: Vec<Transform>,
    /// `0T_tool = base * A_1 ... A_n * tool` (equal to the last frame when there is no tool).
    pub tool: Transform,
    /// Each joint's axis in the base frame: what the Jacobian, statics and dynamics need, whatever the
    /// convention (or, for a general chain, whichever elementary motion the joint is).
    pub joints: Vec<JointAxis>,
}

/// Where a joint acts, in base coordinates: the line it turns about or slides along.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct JointAxis {
    /// Revolute or prismatic.
    pub kind: JointKind,
    /// A point on the axis (the origin of the frame the joint moves).
    pub origin: [TrigPoly; 3],
    /// The unit direction of the axis.
    pub axis: [TrigPoly; 3],
}

/// A derivation failed because a parameter is outside what it can handle.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct DeriveError {
    /// The joint's row and the field in it the failure is about, where it is about one (the macro points there).
    pub at: Option<RowField>,
    /// What went wrong.
    pub message: String,
}

/// A field of a joint's row: `joint 3, mass`, `joint 2, com[1]`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RowField {
    /// The joint, 1-based.
    pub joint: usize,
    /// The field as the robot file names it, with a 1-based index into a list field: `alpha`, `inertia[4]`.
    pub field: String,
}

impl DeriveError {
    /// A failure not tied to one row.
    pub fn new(message: impl Into<String>) -> DeriveError {
        DeriveError { at: None, message: message.into() }
    }

    /// A failure in `field` of joint `joint`'s row (1-based).
    pub fn at(joint: usize, field: impl Into<String>, message: impl Into<String>) -> DeriveError {
        DeriveError { at: Some(RowField { joint, field: field.into() }), message: message.into() }
    }
}

impl std::fmt::Display for DeriveError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match &self.at {
            Some(RowField { joint, field }) => write!(f, "joint {joint}, {field}: {}", self.message),
            None => f.write_str(&self.message),
        }
    }
}
impl std::error::Error for DeriveError {}

fn poly(e: &Expr, what: &str, joint: usize) -> Result<TrigPoly, DeriveError> {
    e.to_trig().map_err(|m| DeriveError::at(joint, what, m))
}

fn cos_sin(e: &TrigPoly, what: &str, joint: usize) -> Result<(TrigPoly, TrigPoly), DeriveError> {
    TrigPoly::cos_sin_of(e).map_err(|m| DeriveError::at(joint, what, m))
}

/// `^{i-1}A_i` of joint `i` (0-based index), in the robot's convention.
///
/// # Errors
/// When a parameter is not a polynomial, or an angle not an integer combination of variables.
pub fn link_transform(robot: &Robot, index: usize) -> Result<Transform, DeriveError> {
    link_transform_of(robot, index, &TrigPoly::sym(Name::joint(index + 1)))
}

/// [`link_transform`] with the joint variable written as `q` (a cumulative angle's difference, see
/// [`Angles::Cumulative`]).
fn link_transform_of(robot: &Robot, index: usize, q: &TrigPoly) -> Result<Transform, DeriveError> {
    let Some(j) = robot.joints.get(index) else {
        return Err(DeriveError::new(format!("{} has no DH row {}", robot.name, index + 1)));
    };
    let n = index + 1;
    let offset = poly(&j.offset, "offset", n)?;
    let (theta, d) = match j.kind {
        JointKind::Revolute => (q + &offset, poly(&j.d, "d", n)?),
        JointKind::Prismatic => (poly(&j.theta, "theta", n)?, q + &offset),
    };
    let a = poly(&j.a, "a", n)?;
    let (ct, st) = cos_sin(&theta, "theta", n)?;
    let (ca, sa) = cos_sin(&poly(&j.alpha, "alpha", n)?, "alpha", n)?;
    let z = TrigPoly::zero;
    let rows = match robot.convention {
        Convention::Standard => [
            [ct.clone(), -(&st * &ca), &st * &sa, &a * &ct],
            [st.clone(), &ct * &ca, -(&ct * &sa), &a * &st],
            [z(), sa.clone(), ca.clone(), d],
        ],
        Convention::Modified => [
            [ct.clone(), -st.clone(), z(), a],
            [&st * &ca, &ct * &ca, -sa.clone(), -(&sa * &d)],
            [&st * &sa, &ct * &sa, ca.clone(), &ca * &d],
        ],
    };
    Ok(Transform::from_rows(&rows))
}

pub(super) fn fixed(m: &Option<[[Expr; 4]; 4]>, what: &str) -> Result<Transform, DeriveError> {
    let Some(m) = m else { return Ok(Transform::identity()) };
    let mut rows: [[TrigPoly; 4]; 3] = Default::default();
    for (i, row) in rows.iter_mut().enumerate() {
        for (j, cell) in row.iter_mut().enumerate() {
            *cell = m[i][j].to_trig().map_err(|e| DeriveError::new(format!("{what} [{}][{}]: {e}", i + 1, j + 1)))?;
        }
    }
    Ok(Transform::from_rows(&rows))
}

/// Which angles the closed forms are written in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Angles {
    /// Single joint angles: `c12` expanded to `c1 c2 - s1 s2`, the canonical form every consumer can compare.
    Joint,
    /// A run of revolute joints turning about one axis (the same direction, exactly) in its cumulative angles
    /// `q_i + .. + q_k` ([`Name::cumulative_angle`]): the size grows with the answer instead of 2^n. Exact, and
    /// [`TrigPoly::expand_runs`] gives the [`Angles::Joint`] form back.
    Cumulative,
}

/// Follows the runs of parallel revolute joints: the variable each joint's transform is written in.
struct Runs {
    angles: Angles,
    /// The run's first joint and the last one's axis (the previous revolute joint's), when it may go on.
    open: Option<(usize, [TrigPoly; 3])>,
}

impl Runs {
    fn new(angles: Angles) -> Runs {
        Runs { angles, open: None }
    }
    /// Whether a joint of this kind may join a run (only then is its axis needed).
    fn follows(&self, kind: JointKind) -> bool {
        self.angles == Angles::Cumulative && kind == JointKind::Revolute
    }
    /// The variable of joint `n` (1-based), whose axis is `axis` (given when [`Runs::follows`]): `q_n`, or
    /// `t_n - t_(n-1)` inside a run.
    fn variable(&mut self, n: usize, kind: JointKind, axis: Option<&[TrigPoly; 3]>) -> TrigPoly {
        let q = TrigPoly::sym(Name::joint(n));
        let Some(axis) = axis.filter(|_| self.follows(kind)) else {
            self.open = None;
            return q;
        };
        let run = |first: usize, last: usize| {
            TrigPoly::sym(if first == last { Name::joint(first) } else { Name::cumulative_angle(first, last) })
        };
        match self.open.take() {
            Some((first, previous)) if previous == *axis => {
                self.open = Some((first, previous));
                &run(first, n) - &run(first, n - 1)
            }
            _ => {
                self.open = Some((n, axis.clone()));
                q
            }
        }
    }
}

/// Derives every frame of the arm (of its DH table, or of its general chain when it has one), over single joint
/// angles ([`Angles::Joint`]).
///
/// # Errors
/// When a parameter cannot be handled (see [`link_transform`]).
pub fn forward_kinematics(robot: &Robot) -> Result<Fk, DeriveError> {
    forward_kinematics_in(robot, Angles::Joint)
}

/// [`forward_kinematics`] over the angles `angles`.
///
/// # Errors
/// As [`forward_kinematics`].
///
/// # Example
/// ```
/// use kingen::kinematics::{forward_kinematics, forward_kinematics_in, Angles};
/// let r = kingen::robot::builtin("planar3r").unwrap();
/// let (short, long) = (forward_kinematics_in(&r, Angles::Cumulative).unwrap(), forward_kinematics(&r).unwrap());
/// assert_eq!(short.tool.p[0].poly().len(), 3, "L1*c1 + L2*c12 + L3*c123");
/// assert_eq!(short.tool.p[0].expand_runs(), long.tool.p[0]);
/// ```
pub fn forward_kinematics_in(robot: &Robot, angles: Angles) -> Result<Fk, DeriveError> {
    fk_with(robot, angles, &mut |t| t)
}

/// [`forward_kinematics`] with every frame passed through `bind` as soon as it is composed, before the next
/// joint's motion is multiplied onto it: a binder that names each entry (a temporary of a straight-line program)
/// keeps every product small, so a long chain costs linear time whatever the size of its expanded closed forms.
///
/// # Errors
/// As [`forward_kinematics`].
pub fn forward_kinematics_bound(
    robot: &Robot,
    bind: &mut dyn FnMut(Transform) -> Transform,
) -> Result<Fk, DeriveError> {
    fk_with(robot, Angles::Joint, bind)
}

fn fk_with(robot: &Robot, angles: Angles, bind: &mut dyn FnMut(Transform) -> Transform) -> Result<Fk, DeriveError> {
    let mut runs = Runs::new(angles);
    if let Some(chain) = &robot.chain {
        return super::chain_fk(robot, chain, &mut |n, kind, axis| runs.variable(n, kind, Some(axis)), bind);
    }
    let mut frames = Vec::with_capacity(robot.dof());
    let mut joints = Vec::with_capacity(robot.dof());
    let mut t = fixed(&robot.base, "base")?;
    let z_axis = |t: &Transform| JointAxis {
        kind: JointKind::Revolute,
        origin: t.p.clone(),
        axis: std::array::from_fn(|i| t.r[i][2].clone()),
    };
    for (i, j) in robot.joints.iter().enumerate() {
        // standard DH: joint i moves about z_{i-1}; modified: about z_i (Rotz/Transz come last in A_i)
        let before = z_axis(&t);
        // the joint's axis does not depend on its own variable: the plain transform gives it (needed only to
        // follow a run)
        let axis = match robot.convention {
            _ if !runs.follows(j.kind) => None,
            Convention::Standard => Some(before.axis.clone()),
            Convention::Modified => Some(z_axis(&t.then(&link_transform(robot, i)?)).axis),
        };
        let q = runs.variable(i + 1, j.kind, axis.as_ref());
        t = bind(t.then(&link_transform_of(robot, i, &q)?));
        let at = match robot.convention {
            Convention::Standard => before,
            Convention::Modified => z_axis(&t),
        };
        joints.push(JointAxis { kind: j.kind, ..at });
        frames.push(t.clone());
    }
    let tool = t.then(&fixed(&robot.tool, "tool")?);
    Ok(Fk { frames, tool, joints })
}
