//! Forward kinematics: the link transforms of a DH table and their products `0T1 .. 0Tn`.

use super::Transform;
use crate::robot::{Convention, JointKind, Robot};
use crate::sym::{Expr, TrigPoly};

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
pub struct DeriveError(pub String);

impl std::fmt::Display for DeriveError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}
impl std::error::Error for DeriveError {}

fn poly(e: &Expr, what: &str, joint: usize) -> Result<TrigPoly, DeriveError> {
    e.to_trig().map_err(|m| DeriveError(format!("joint {joint}, {what}: {m}")))
}

fn cos_sin(e: &TrigPoly, what: &str, joint: usize) -> Result<(TrigPoly, TrigPoly), DeriveError> {
    TrigPoly::cos_sin_of(e).map_err(|m| DeriveError(format!("joint {joint}, {what}: {m}")))
}

/// `^{i-1}A_i` of joint `i` (0-based index), in the robot's convention.
///
/// # Errors
/// When a parameter is not a polynomial, or an angle not an integer combination of variables.
pub fn link_transform(robot: &Robot, index: usize) -> Result<Transform, DeriveError> {
    let Some(j) = robot.joints.get(index) else {
        return Err(DeriveError(format!("{} has no DH row {}", robot.name, index + 1)));
    };
    let n = index + 1;
    let q = TrigPoly::sym(crate::sym::Name::joint(n));
    let offset = poly(&j.offset, "offset", n)?;
    let (theta, d) = match j.kind {
        JointKind::Revolute => (&q + &offset, poly(&j.d, "d", n)?),
        JointKind::Prismatic => (poly(&j.theta, "theta", n)?, &q + &offset),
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
            *cell = m[i][j].to_trig().map_err(|e| DeriveError(format!("{what} [{}][{}]: {e}", i + 1, j + 1)))?;
        }
    }
    Ok(Transform::from_rows(&rows))
}

/// Derives every frame of the arm (of its DH table, or of its general chain when it has one).
///
/// # Errors
/// When a parameter cannot be handled (see [`link_transform`]).
pub fn forward_kinematics(robot: &Robot) -> Result<Fk, DeriveError> {
    if let Some(chain) = &robot.chain {
        return super::chain_fk(robot, chain);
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
        t = t.then(&link_transform(robot, i)?);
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
