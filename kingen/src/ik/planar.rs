//! Arms whose joint axes are all parallel: planar 2R and 3R, and with one slide along the axes the lecture's RRP
//! and the SCARA (RRPR).
//!
//! The equations are every entry of `(F_1..F_k)^-1 T (F_{L-j+1}..F_L)^-1 = F_{k+1}..F_{L-j}` for the chain
//! `F = Base A_1 .. A_n Tool`, and the squared lengths of their positions. For two turning joints the equations
//! that use the pose's orientation are left out: the position is what such an arm is asked for (its orientation
//! follows, and is checked). The
//! solver then finds what the textbook does: the slide from the coordinate along the axes, the elbow from the
//! distance equation `x^2 + y^2 = L1^2 + L2^2 + 2 L1 L2 c2` (two branches), the shoulder from the linear
//! system in `c1`, `s1`, and a last turning joint from the orientation.

use super::derivation::Step;
use super::equation::{matrix_sets, Factor};
use super::pieper::{factor, unknowns};
use super::solver::{solve, Context};
use super::{base_factor, pose_names, pose_transform, tool_factor, IkError};
use crate::kinematics::{Fk, Transform};
use crate::robot::Robot;
use crate::sym::{present, Expr, Name};

/// The steps, and the pose entries a branch must reproduce (`(closed form, input)`), for an arm of the
/// parallel-axes class with `revolute` turning joints.
pub(crate) fn derive(
    robot: &Robot,
    fk: &Fk,
    revolute: usize,
    ctx: &Context,
) -> Result<(Vec<Step>, PoseCheck), IkError> {
    let mut chain: Vec<Factor> = Vec::new();
    chain.extend(base_factor(robot)?);
    for i in 0..robot.dof() {
        chain.push(factor(robot, i)?);
    }
    chain.extend(tool_factor(robot)?);
    let target = pose_transform();
    let mut sets = matrix_sets(&chain, &target, Name::new("T").expect("valid name"), false);
    if revolute < 3 {
        for s in &mut sets {
            s.equations.retain(|e| !e.rotation);
        }
    }
    let steps = solve(&sets, &unknowns(robot, 0..robot.dof()), ctx).map_err(|left| {
        let names: Vec<String> = left.iter().map(|u| u.name.to_string()).collect();
        IkError::Derive(format!("{}: the algebraic steps do not reach {}", robot.name, names.join(", ")))
    })?;
    Ok((steps, pose_check(&fk.tool)))
}

/// `(closed form, pose input)` of pose entries a branch must reproduce.
pub(crate) type PoseCheck = Vec<(Expr, Expr)>;

/// Every entry of the pose against its closed form.
pub(crate) fn pose_check(tool: &Transform) -> Vec<(Expr, Expr)> {
    let names = pose_names();
    let mut out = Vec::with_capacity(12);
    for i in 0..3 {
        for j in 0..3 {
            out.push((present(&tool.r[i][j]), Expr::Sym(names[3 * i + j])));
        }
        out.push((present(&tool.p[i]), Expr::Sym(names[9 + i])));
    }
    out
}
