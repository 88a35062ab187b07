//! Six joints with a spherical wrist (Pieper): the PUMA 560 (6R) and the Stanford arm (RRP + wrist).
//!
//! The wrist centre `c` is where the axes of joints 4 and 5 meet, computed in the algebra from the forward
//! kinematics' joint axes and checked exactly: it lies on axis 6, its coordinates `u` in the tool frame and `v` in
//! frame 3 are constants. So the pose gives it, `w = p + R u`, and `Base A1 A2 A3 v = w` holds three equations
//! in q1, q2, q3 alone (solved by [`super::solver`] from `(A1..Ak)^-1 w = A_{k+1}..A3 v` and squared lengths).
//! With those known, `M = R_03^T R` is the rotation of the wrist, `A4 A5 A6 Tool = M` in q4, q5, q6.

use super::arm::Arm;
use super::classify::{position_failure, Relation};
use super::derivation::Step;
use super::equation::{apply, matrix_sets, point_sets, Factor};
use super::notation::{FactorName, Link};
use super::solver::{solve, Context, Unknown};
use super::source::Source;
use super::IkError;
use crate::kinematics::{link_transform, JointAxis, Transform};
use crate::robot::Robot;
use crate::sym::{present, Expr, Name, TrigPoly, Q};

pub(super) type V = [TrigPoly; 3];

pub(super) fn sub(a: &V, b: &V) -> V {
    std::array::from_fn(|i| &a[i] - &b[i])
}
pub(super) fn dot(a: &V, b: &V) -> TrigPoly {
    (0..3).fold(TrigPoly::zero(), |acc, i| &acc + &(&a[i] * &b[i]))
}
pub(super) fn cross(a: &V, b: &V) -> V {
    [&(&a[1] * &b[2]) - &(&a[2] * &b[1]), &(&a[2] * &b[0]) - &(&a[0] * &b[2]), &(&a[0] * &b[1]) - &(&a[1] * &b[0])]
}

/// The coordinates of a point, presented.
pub(super) fn coordinates(v: &V) -> [Expr; 3] {
    std::array::from_fn(|i| present(&v[i]))
}

/// The names `wx`, `wy`, `wz` of a point's coordinates, with their closed forms defined in the step.
pub(super) fn point_names() -> [Name; 3] {
    ["wx", "wy", "wz"].map(|s| Name::new(s).expect("valid name"))
}

/// The wrist centre of `arm` (where the axes of its joints 4, 5, 6 meet, axes in base coordinates) in the tool
/// frame and in frame 3: `tip_inverse` is the inverse of the arm's whole forward kinematics, `frame3` its
/// frame 3.
pub(super) fn wrist_centre(
    name: &str,
    axes: &[JointAxis],
    tip_inverse: &Transform,
    frame3: &Transform,
    ctx: &Context,
) -> Result<(V, V), IkError> {
    let fail = |why: &str| IkError::Derive(format!("{name}: the wrist axes 4, 5, 6 {why}"));
    let c = meeting_point(&axes[3..6]).map_err(&fail)?;
    let joint_free = |v: &V| v.iter().all(|x| x.names().iter().all(|n| !ctx.joints.contains(n)));
    let u = apply(tip_inverse, &c);
    let v = apply(&frame3.inverse(), &c);
    if !joint_free(&u) || !joint_free(&v) {
        return Err(fail("meet in a point that moves against the tool or frame 3"));
    }
    Ok((u, v))
}

/// The point where three axes meet, checked exactly in the algebra.
pub(super) fn meeting_point(axes: &[JointAxis]) -> Result<V, &'static str> {
    let (a, b, c) = (&axes[0], &axes[1], &axes[2]);
    let n = cross(&a.axis, &b.axis);
    let den = dot(&n, &n).as_constant().filter(|d| !d.is_zero()).ok_or("make a twist that is not a number")?;
    let t = dot(&cross(&sub(&b.origin, &a.origin), &b.axis), &n).scale(&(Q::one() / den));
    let p: V = std::array::from_fn(|i| &a.origin[i] + &(&t * &a.axis[i]));
    if !cross(&sub(&p, &c.origin), &c.axis).iter().all(TrigPoly::is_zero) {
        return Err("do not meet in one point (checked in the algebra)");
    }
    Ok(p)
}

/// The point where axes 1, 2, 3 meet (a wrist at the base), in base coordinates and in frame 3; read
/// backwards, these are the wrist centre in the tool frame and in frame 3 of [`Arm::reversed`].
pub(super) fn base_centre(
    name: &str,
    axes: &[JointAxis],
    frame3: &Transform,
    ctx: &Context,
) -> Result<(V, V), IkError> {
    let fail = |why: &str| IkError::Derive(format!("{name}: the axes 1, 2, 3 {why}"));
    let c = meeting_point(&axes[0..3]).map_err(&fail)?;
    let joint_free = |v: &V| v.iter().all(|x| x.names().iter().all(|n| !ctx.joints.contains(n)));
    let v = apply(&frame3.inverse(), &c);
    if !joint_free(&c) || !joint_free(&v) {
        return Err(fail("meet in a point that moves against the base or frame 3"));
    }
    Ok((c, v))
}

pub(super) fn unknowns(robot: &Robot, range: std::ops::Range<usize>) -> Vec<Unknown> {
    let kinds = robot.joint_kinds();
    range.map(|i| Unknown { name: Name::joint(i + 1), kind: kinds[i], index: i + 1 }).collect()
}

pub(super) fn factor(robot: &Robot, i: usize) -> Result<Factor, IkError> {
    Ok(Factor {
        name: FactorName::link(Link::Joint(i + 1)),
        t: link_transform(robot, i).map_err(|error| IkError::Kinematics { robot: robot.name.clone(), error })?,
    })
}

/// Adds the values of intermediates at the generic point.
pub(super) fn remember(ctx: &mut Context, names: &[Name], values: &[TrigPoly]) {
    for (n, v) in names.iter().zip(values) {
        if let Ok(x) = v.eval(&|m| ctx.sample.get(&m).copied()) {
            ctx.sample.insert(*n, x);
        }
    }
}

/// The steps of a spherical-wrist arm: `arm`'s axes 4, 5, 6 meet at `u` in its tool frame, `v` in its frame 3
/// (for an arm read backwards, the point where the original axes 1, 2, 3 meet).
pub(crate) fn derive(
    name: &str,
    arm: &Arm,
    (u, v): (V, V),
    relations: &[Relation],
    ctx: &mut Context,
) -> Result<Vec<Step>, IkError> {
    let mut steps = vec![centre(arm, &u, &v, ctx)];
    let mut chain = Vec::new();
    chain.extend(arm.base.clone());
    chain.extend(arm.factors[..3].iter().cloned());
    steps.extend(position(name, arm, &chain, &v, relations, ctx)?);
    let (rotation, m) = wrist_rotation(arm, &chain, ctx);
    steps.push(rotation);
    steps.extend(orientation(name, arm, &m, ctx)?);
    Ok(steps)
}

/// The step defining the wrist centre `w` from the pose (the point the position equations are of).
fn centre(arm: &Arm, u: &V, v: &V, ctx: &mut Context) -> Step {
    let w_names = point_names();
    let w_value = apply(&arm.target, u);
    remember(ctx, &w_names, &w_value);
    let (title, source) = if arm.reversed {
        let source = Source::BaseCentre {
            axes: arm.numbers(3..6),
            u: coordinates(u),
            v: coordinates(v),
            chain: arm.base.iter().chain(&arm.factors).chain(&arm.tool).map(|f| f.name.clone()).collect(),
            first: arm.unknowns[0..3].iter().map(|u| u.index).collect(),
        };
        ("the point where the first three axes meet, seen from the tool", source)
    } else {
        ("the wrist centre", Source::WristCentre { u: coordinates(u), v: coordinates(v) })
    };
    Step::define(title, source, w_names.iter().zip(&w_value).map(|(n, e)| (*n, present(e))).collect())
}

/// The first three unknowns, from the position of the wrist centre: `chain v = w`.
fn position(
    name: &str,
    arm: &Arm,
    chain: &[Factor],
    v: &V,
    relations: &[Relation],
    ctx: &Context,
) -> Result<Vec<Step>, IkError> {
    let w: V = point_names().map(TrigPoly::sym);
    let sets = point_sets(chain, v, &w);
    let mut position = solve(&sets, &arm.unknowns[0..3], ctx).map_err(|left| {
        let names: Vec<Name> = left.iter().map(|u| u.name).collect();
        let numbers: Vec<usize> = arm.unknowns.iter().map(|u| u.index).collect();
        IkError::Derive(format!("{name}: {}", position_failure(name, relations, &numbers, &names)))
    })?;
    for (k, step) in position.iter_mut().filter(|s| s.sign.is_some()).enumerate() {
        // a root of `a c + b s = d` (pattern shown) or the sign of a shared factor (the slide's sign)
        let meaning = match (arm.reversed, k, step.pattern.is_some()) {
            (true, _, _) => "the two ways the forearm and wrist reach the shoulder point from the tool",
            (false, 0, _) => "the shoulder left or right",
            (false, _, true) => "the elbow up or down",
            (false, _, false) => "the arm reaching forward or back over the shoulder",
        };
        explain_branch(step, &format!("; for this arm: {meaning}"));
    }
    Ok(position)
}

/// The step defining `M = R_03^T R`, the rotation the wrist makes once the first three joints are known (`chain`
/// the factors up to frame 3), and `M` as a transform of its entries' names.
fn wrist_rotation(arm: &Arm, chain: &[Factor], ctx: &mut Context) -> (Step, Transform) {
    let r03 = arm.frame(3).r;
    let m_names: Vec<Name> =
        (1..=3).flat_map(|i| (1..=3).map(move |j| Name::new(&format!("m{i}{j}")).expect("valid"))).collect();
    let mut entries = Vec::with_capacity(9);
    for i in 0..3 {
        for j in 0..3 {
            let e = (0..3).fold(TrigPoly::zero(), |acc, k| &acc + &(&r03[k][i] * &arm.target.r[k][j]));
            remember(ctx, &m_names[3 * i + j..=3 * i + j], std::slice::from_ref(&e));
            entries.push((m_names[3 * i + j], present(&e)));
        }
    }
    // which product R_03 is, when it is not plainly A1*A2*A3 (read backwards, or a free joint merged in)
    let plain = !arm.reversed && chain.iter().all(|f| f.name.is_plain());
    let source = Source::WristRotation {
        known: arm.unknowns[0..3].iter().map(|u| u.index).collect(),
        axes: arm.numbers(3..6),
        reversed: arm.reversed,
        r03_chain: (!plain).then(|| chain.iter().map(|f| f.name.clone()).collect()),
    };
    let title = if arm.reversed { "the rotation of the first three joints" } else { "the wrist's rotation" };
    let target = Transform {
        r: std::array::from_fn(|i| std::array::from_fn(|j| TrigPoly::sym(m_names[3 * i + j]))),
        p: std::array::from_fn(|_| TrigPoly::zero()),
    };
    (Step::define(title, source, entries), target)
}

/// The last three unknowns, from the wrist's rotation: `F4 F5 F6 Tool = M`.
fn orientation(name: &str, arm: &Arm, m: &Transform, ctx: &Context) -> Result<Vec<Step>, IkError> {
    let mut chain: Vec<Factor> = arm.factors[3..6].to_vec();
    chain.extend(arm.tool.clone());
    let sets = matrix_sets(&chain, m, Name::new("M").expect("valid name"), true);
    let mut wrist = solve(&sets, &arm.unknowns[3..6], ctx).map_err(|left| {
        let names: Vec<String> = left.iter().map(|u| u.name.to_string()).collect();
        let axes: Vec<String> = arm.numbers(3..6).iter().map(ToString::to_string).collect();
        IkError::Derive(format!(
            "{name}: the rotation of joints {} does not give {} by the algebraic steps",
            axes.join(", "),
            names.join(", ")
        ))
    })?;
    let words = if arm.reversed {
        "; the two are the shoulder's axes flipped or not"
    } else {
        "; the two are the wrist flipped or not"
    };
    for step in &mut wrist {
        explain_branch(step, words);
    }
    Ok(wrist)
}

/// Adds what the two branches of a branching step mean for the arm to its note.
pub(super) fn explain_branch(step: &mut Step, words: &str) {
    if step.sign.is_some() {
        if let Some(note) = step.branch_note.take() {
            step.branch_note = Some(note.words(words));
        }
    }
}
