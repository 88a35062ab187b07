//! Six revolute joints whose axes 2, 3, 4 are parallel and whose axes 5 and 6 meet (Pieper's second class): every
//! Universal Robots arm, and the cobots built like them.
//!
//! There is no wrist centre, but the point `c` where axes 5 and 6 meet is fixed in the tool frame (at `u`) and in
//! frame 5 (at `v`), computed in the algebra from the forward kinematics' joint axes and checked exactly. The pose
//! gives it, `w = p + R u`, and `Base A1 .. A5 v = w`. Its offset along the parallel axes is a constant (joints 2,
//! 3, 4 move it in planes across them and joint 5 turns it about its own axis), so one entry of
//! `inv(A1)*w = A2*..*A5*v` holds q1 alone, `A c1 + B s1 = D`: two roots, the shoulder left or right.
//!
//! With q1 known, the row of `inv(A1)*T = A2*..*A6` along the parallel axes holds q5 and q6 alone (the turn
//! `q2 + q3 + q4` is about that direction, so it cancels there): two of its entries carry the factor `s5`, which
//! gives q6 up to the sign of `s5` (the wrist flipped or not), and then two entries of `inv(A1)*T*inv(A6)` give q5
//! by a unique `atan2`. (Taking q5 first from `c5 = ..` as `+-acos` would lose half the digits near `s5 = 0`;
//! the `atan2` of two entries does not.) What is left, `inv(A1)*T*inv(A6)*inv(A5) = A2*A3*A4`, is a planar 3R arm:
//! the distance equation gives q3 (elbow up or down), the linear system in `c2`, `s2` gives q2 and the rotation
//! gives q4. Every equation is found by the solver ([`super::solver`]) among the entries of the arm's own
//! forward kinematics; nothing here is specific to one arm's numbers.
//!
//! **Singular and edge cases** (all branch-free, no NaN):
//! - *wrist* (`s5 = 0`, axis 6 parallel to axes 2, 3, 4): q6 is undetermined; where the two entries giving it
//!   are both below `1e-12` the program sets `q6 = 0` and q2, q3, q4 take the whole rotation about the parallel
//!   axes (the two wrist branches then coincide). Unlike a spherical wrist, q6 here also moves the planar arm's
//!   target (the offset `d5` turns with q2 + q3 + q4), so with `q6 = 0` that target can fall out of the planar
//!   arm's reach where another q6 would have reached it: the branch is then flagged invalid, never wrong (in the
//!   tests about 85% of singular poses keep both singular branches valid).
//! - *shoulder* (`w` as close to axis 1 as the constant offset along the parallel axes lets it be, where the root
//!   of the q1 equation vanishes): the two shoulder branches coincide; a radicand slightly below zero from
//!   roundoff still counts as reached.
//! - *elbow stretched or folded* (`s3 = 0`): the two elbow branches coincide.
//! - *unreachable*: a radicand below zero (`w` too close to axis 1, or the planar arm too short) clears the
//!   branch's flag; every root is of `max(0, ..)`, so the values stay finite.

use super::derivation::Step;
use super::equation::{apply, matrix_sets, point_sets, EquationSet, Factor};
use super::notation::{product, ChainEquation, Term};
use super::pieper::{coordinates, cross, dot, explain_branch, factor, point_names, remember, sub, unknowns, V};
use super::solver::{solve, Context};
use super::source::Source;
use super::{base_factor, pose_transform, tool_factor, IkError};
use crate::kinematics::{Fk, Transform};
use crate::robot::Robot;
use crate::sym::{present, Name, TrigPoly, Q};
use std::collections::BTreeSet;

/// The point where the axes of joints 5 and 6 meet, in the tool frame (`u`) and in frame 5 (`v`), after checking
/// in the algebra that axes 2, 3, 4 are exactly parallel.
fn wrist_point(robot: &Robot, fk: &Fk, ctx: &Context) -> Result<(V, V), IkError> {
    let fail = |why: &str| IkError::Derive(format!("{}: {why}", robot.name));
    let zero = |v: &V| v.iter().all(TrigPoly::is_zero);
    let j = &fk.joints;
    if !zero(&cross(&j[1].axis, &j[2].axis)) || !zero(&cross(&j[2].axis, &j[3].axis)) {
        return Err(fail(
            "axes 2, 3, 4 are parallel to within the numeric tolerance but not exactly (checked in the algebra); \
             the closed form needs them exactly parallel: give the nominal table (angles such as 0 or pi)",
        ));
    }
    let (a5, a6) = (&j[4], &j[5]);
    let n = cross(&a5.axis, &a6.axis);
    let den = dot(&n, &n)
        .as_constant()
        .filter(|d| !d.is_zero())
        .ok_or_else(|| fail("axes 5 and 6 make a twist that is not a number"))?;
    let t = dot(&cross(&sub(&a6.origin, &a5.origin), &a6.axis), &n).scale(&(Q::one() / den));
    let c: V = std::array::from_fn(|i| &a5.origin[i] + &(&t * &a5.axis[i]));
    if !zero(&cross(&sub(&c, &a6.origin), &a6.axis)) {
        return Err(fail("axes 5 and 6 do not meet (checked in the algebra)"));
    }
    let joint_free = |v: &V| v.iter().all(|x| x.names().iter().all(|n| !ctx.joints.contains(n)));
    let u = apply(&fk.tool.inverse(), &c);
    let v = apply(&fk.frames[4].inverse(), &c);
    if !joint_free(&u) || !joint_free(&v) {
        return Err(fail("axes 5 and 6 meet in a point that moves against the tool or frame 5"));
    }
    Ok((u, v))
}

/// The equation sets with only the equations free of `names`.
fn free_of(mut sets: Vec<EquationSet>, names: &BTreeSet<Name>) -> Vec<EquationSet> {
    for s in &mut sets {
        s.equations.retain(|e| e.zero.names().iter().all(|n| !names.contains(n)));
    }
    sets.retain(|s| !s.equations.is_empty());
    sets
}

/// The steps of an arm with axes 2, 3, 4 parallel and axes 5, 6 meeting.
pub(crate) fn derive(robot: &Robot, fk: &Fk, ctx: &mut Context) -> Result<Vec<Step>, IkError> {
    let (u, v) = wrist_point(robot, fk, ctx)?;
    let pose = pose_transform();
    let w_names = point_names();
    let w_value = apply(&pose, &u);
    remember(ctx, &w_names, &w_value);
    let mut steps = vec![Step::define(
        "the point where axes 5 and 6 meet",
        Source::MeetingPoint { u: coordinates(&u), v: coordinates(&v) },
        w_names.iter().zip(&w_value).map(|(n, e)| (*n, present(e))).collect(),
    )];
    steps.extend(shoulder(robot, &v, ctx)?);
    let mut chain: Vec<Factor> = Vec::new();
    chain.extend(base_factor(robot)?);
    let first = chain.len();
    for i in 0..6 {
        chain.push(factor(robot, i)?);
    }
    chain.extend(tool_factor(robot)?);
    steps.extend(wrist(robot, &chain, &pose, ctx)?);
    steps.extend(planar_arm(robot, &chain, first, &pose, ctx)?);
    Ok(steps)
}

/// q1: the offset of `w` along the parallel axes, in the entries of `inv(A1)*w = A2*..*A5*v` free of q2..q5.
fn shoulder(robot: &Robot, v: &V, ctx: &Context) -> Result<Vec<Step>, IkError> {
    let mut chain = Vec::new();
    chain.extend(base_factor(robot)?);
    for i in 0..5 {
        chain.push(factor(robot, i)?);
    }
    let w: V = point_names().map(TrigPoly::sym);
    let later: BTreeSet<Name> = (2..=6).map(Name::joint).collect();
    let sets = free_of(point_sets(&chain, v, &w), &later);
    let mut shoulder = solve(&sets, &unknowns(robot, 0..1), ctx).map_err(|_| {
        IkError::Derive(format!(
            "{}: no entry of the point where axes 5 and 6 meet gives q1 alone (its offset along the parallel axes \
             is not a constant)",
            robot.name
        ))
    })?;
    for step in &mut shoulder {
        explain_branch(
            step,
            "; for this arm: the shoulder left or right (where the root is 0, w is as close to axis 1 as the \
             offset along the parallel axes lets it be, and the two coincide)",
        );
    }
    Ok(shoulder)
}

/// q6, q5: the rotation's row along the parallel axes, in the entries of `chain = pose` free of q2, q3, q4.
fn wrist(robot: &Robot, chain: &[Factor], pose: &Transform, ctx: &Context) -> Result<Vec<Step>, IkError> {
    let planar: BTreeSet<Name> = (2..=4).map(Name::joint).collect();
    let sets = free_of(matrix_sets(chain, pose, Name::new("T").expect("valid name"), false), &planar);
    let mut wrist = solve(&sets, &unknowns(robot, 4..6), ctx).map_err(|left| {
        let names: Vec<String> = left.iter().map(|u| u.name.to_string()).collect();
        IkError::Derive(format!(
            "{}: with q1 known, the entries free of q2, q3, q4 do not give {}",
            robot.name,
            names.join(", ")
        ))
    })?;
    for step in &mut wrist {
        explain_branch(step, "; for this arm: the wrist flipped or not (q5 and -q5)");
    }
    Ok(wrist)
}

/// The planar 3R arm: `M = inv(Base*A1)*T*inv(A5*A6*Tool) = A2*A3*A4` (`chain[first]` is `A1`), its moving
/// entries defined in one step, then solved for q2, q3, q4.
fn planar_arm(
    robot: &Robot,
    chain: &[Factor],
    first: usize,
    pose: &Transform,
    ctx: &mut Context,
) -> Result<Vec<Step>, IkError> {
    let planar: BTreeSet<Name> = (2..=4).map(Name::joint).collect();
    let mut m = chain[..first + 1].iter().fold(pose.clone(), |acc, f| f.t.inverse().then(&acc));
    for f in chain[first + 4..].iter().rev() {
        m = m.then(&f.t.inverse());
    }
    let arm = &chain[first + 1..first + 4];
    let planar_arm = arm.iter().fold(Transform::identity(), |acc, f| acc.then(&f.t));
    let moves = |p: &TrigPoly| p.names().iter().any(|n| planar.contains(n));
    let mut target = planar_arm.clone();
    let mut entries = Vec::new();
    for i in 0..3 {
        for j in 0..4 {
            let arm = if j < 3 { &planar_arm.r[i][j] } else { &planar_arm.p[i] };
            if !moves(arm) {
                continue;
            }
            let name = Name::new(&format!("m{}{}", i + 1, j + 1)).expect("valid name");
            let value = if j < 3 { &m.r[i][j] } else { &m.p[i] };
            remember(ctx, &[name], std::slice::from_ref(value));
            entries.push((name, present(value)));
            if j < 3 {
                target.r[i][j] = TrigPoly::sym(name);
            } else {
                target.p[i] = TrigPoly::sym(name);
            }
        }
    }
    let names = |fs: &[Factor]| fs.iter().map(|f| f.name.clone()).collect::<Vec<_>>();
    // the known factors inverted as products, even a single `A1`: `(A_1)^{-1}`
    let lhs = vec![
        Term::InverseOf(names(&chain[..first + 1])),
        Term::Symbol(Name::new("T").expect("valid name")),
        Term::InverseOf(names(&chain[first + 4..])),
    ];
    let motion = ChainEquation { lhs, rhs: product(&names(arm)) };
    let mut steps = vec![Step::define("the planar arm of joints 2, 3, 4", Source::PlanarArm { motion }, entries)];
    let sets = matrix_sets(arm, &target, Name::new("M").expect("valid name"), false);
    let mut solved = solve(&sets, &unknowns(robot, 1..4), ctx).map_err(|left| {
        let names: Vec<String> = left.iter().map(|u| u.name.to_string()).collect();
        IkError::Derive(format!(
            "{}: the planar arm of joints 2, 3, 4 does not give {} by the algebraic steps",
            robot.name,
            names.join(", ")
        ))
    })?;
    for step in &mut solved {
        explain_branch(step, "; for this arm: the elbow up or down");
    }
    steps.extend(solved);
    Ok(steps)
}
