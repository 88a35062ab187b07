//! Six joints with a spherical wrist (Pieper): the PUMA 560 (6R) and the Stanford arm (RRP + wrist).
//!
//! The wrist centre `c` is where the axes of joints 4 and 5 meet, computed in the algebra from the forward
//! kinematics' joint axes and checked exactly: it lies on axis 6, its coordinates `u` in the tool frame and `v` in
//! frame 3 are constants. So the pose gives it, `w = p + R u`, and `Base A1 A2 A3 v = w` holds three equations
//! in q1, q2, q3 alone (solved by [`super::solver`] from `(A1..Ak)^-1 w = A_{k+1}..A3 v` and squared lengths).
//! With those known, `M = R_03^T R` is the rotation of the wrist, `A4 A5 A6 Tool = M` in q4, q5, q6.

use super::classify::{axis_relations, position_failure};
use super::derivation::Step;
use super::equation::{apply, matrix_sets, point_sets, Factor};
use super::solver::{solve, Context, Unknown};
use super::{base_factor, pose_transform, tool_factor, IkError};
use crate::emit::{latex, text};
use crate::kinematics::{link_transform, Fk, Transform};
use crate::robot::Robot;
use crate::sym::{present, Name, TrigPoly, Q};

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

pub(super) fn show(v: &V, latex_form: bool) -> String {
    let parts: Vec<String> =
        v.iter().map(|x| if latex_form { latex(&present(x)) } else { text(&present(x)) }).collect();
    format!("({})", parts.join(", "))
}

/// The wrist centre in base coordinates (a function of q1..q3), in the tool frame and in frame 3.
fn wrist_centre(robot: &Robot, fk: &Fk, ctx: &Context) -> Result<(V, V), IkError> {
    let fail = |why: &str| IkError::Derive(format!("{}: the wrist axes 4, 5, 6 {why}", robot.name));
    let (a4, a5, a6) = (&fk.joints[3], &fk.joints[4], &fk.joints[5]);
    let n = cross(&a4.axis, &a5.axis);
    let den =
        dot(&n, &n).as_constant().filter(|d| !d.is_zero()).ok_or_else(|| fail("make a twist that is not a number"))?;
    let t = dot(&cross(&sub(&a5.origin, &a4.origin), &a5.axis), &n).scale(&(Q::one() / den));
    let c: V = std::array::from_fn(|i| &a4.origin[i] + &(&t * &a4.axis[i]));
    if !cross(&sub(&c, &a6.origin), &a6.axis).iter().all(TrigPoly::is_zero) {
        return Err(fail("do not meet in one point (checked in the algebra)"));
    }
    let joint_free = |v: &V| v.iter().all(|x| x.names().iter().all(|n| !ctx.joints.contains(n)));
    let u = apply(&fk.tool.inverse(), &c);
    let v = apply(&fk.frames[2].inverse(), &c);
    if !joint_free(&u) || !joint_free(&v) {
        return Err(fail("meet in a point that moves against the tool or frame 3"));
    }
    Ok((u, v))
}

pub(super) fn unknowns(robot: &Robot, range: std::ops::Range<usize>) -> Vec<Unknown> {
    let kinds = robot.joint_kinds();
    range.map(|i| Unknown { name: Name::joint(i + 1), kind: kinds[i], index: i + 1 }).collect()
}

pub(super) fn factor(robot: &Robot, i: usize) -> Result<Factor, IkError> {
    Ok(Factor {
        text: format!("A{}", i + 1),
        latex: format!("A_{{{}}}", i + 1),
        t: link_transform(robot, i).map_err(|e| IkError::Derive(format!("{}: {e}", robot.name)))?,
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

/// The steps of a spherical-wrist arm.
pub(crate) fn derive(robot: &Robot, fk: &Fk, ctx: &mut Context) -> Result<Vec<Step>, IkError> {
    let (u, v) = wrist_centre(robot, fk, ctx)?;
    let pose = pose_transform();
    let w_names: Vec<Name> = ["wx", "wy", "wz"].iter().map(|s| Name::new(s).expect("valid")).collect();
    let w_value = apply(&pose, &u);
    remember(ctx, &w_names, &w_value);
    let mut steps = vec![Step::define(
        "the wrist centre",
        (
            format!(
                "It lies at u = {} in the tool frame (and at v = {} in frame 3), so w = p + R*u",
                show(&u, false),
                show(&v, false)
            ),
            format!(
                "It lies at $u = {}$ in the tool frame (and at $v = {}$ in frame 3), so $w = p + R u$",
                show(&u, true),
                show(&v, true)
            ),
        ),
        w_names.iter().zip(&w_value).map(|(n, e)| (*n, present(e))).collect(),
    )];

    // the position of the wrist centre: q1, q2, q3
    let mut chain = Vec::new();
    chain.extend(base_factor(robot)?);
    for i in 0..3 {
        chain.push(factor(robot, i)?);
    }
    let w: V = std::array::from_fn(|i| TrigPoly::sym(w_names[i]));
    let sets = point_sets(&chain, &v, &w);
    let mut position = solve(&sets, &unknowns(robot, 0..3), ctx).map_err(|left| {
        let names: Vec<Name> = left.iter().map(|u| u.name).collect();
        IkError::Derive(format!("{}: {}", robot.name, position_failure(robot, &axis_relations(robot, fk), &names)))
    })?;
    for (k, step) in position.iter_mut().filter(|s| s.sign.is_some()).enumerate() {
        // a root of `a c + b s = d` (pattern shown) or the sign of a shared factor (the slide's sign)
        let meaning = match (k, step.pattern.is_some()) {
            (0, _) => "the shoulder left or right",
            (_, true) => "the elbow up or down",
            (_, false) => "the arm reaching forward or back over the shoulder",
        };
        if let Some(note) = step.branch_note.take() {
            step.branch_note = Some(note.words(&format!("; for this arm: {meaning}")));
        }
    }
    steps.extend(position);

    // the orientation of the wrist: q4, q5, q6
    let r03 = &fk.frames[2].r;
    let m_names: Vec<Name> =
        (1..=3).flat_map(|i| (1..=3).map(move |j| Name::new(&format!("m{i}{j}")).expect("valid"))).collect();
    let mut entries = Vec::with_capacity(9);
    for i in 0..3 {
        for j in 0..3 {
            let e = (0..3).fold(TrigPoly::zero(), |acc, k| &acc + &(&r03[k][i] * &pose.r[k][j]));
            remember(ctx, &m_names[3 * i + j..=3 * i + j], std::slice::from_ref(&e));
            entries.push((m_names[3 * i + j], present(&e)));
        }
    }
    steps.push(Step::define(
        "the wrist's rotation",
        (
            "With q1, q2, q3 known, M = R_03^T R is the rotation the wrist makes".into(),
            "With $q_1, q_2, q_3$ known, $M = R_{03}^T R$ is the rotation the wrist makes".into(),
        ),
        entries,
    ));
    let mut chain: Vec<Factor> = (3..6).map(|i| factor(robot, i)).collect::<Result<_, _>>()?;
    chain.extend(tool_factor(robot)?);
    let target = Transform {
        r: std::array::from_fn(|i| std::array::from_fn(|j| TrigPoly::sym(m_names[3 * i + j]))),
        p: std::array::from_fn(|_| TrigPoly::zero()),
    };
    let sets = matrix_sets(&chain, &target, ("M", "M"), true);
    let mut wrist = solve(&sets, &unknowns(robot, 3..6), ctx).map_err(|left| {
        let names: Vec<String> = left.iter().map(|u| u.name.to_string()).collect();
        IkError::Derive(format!(
            "{}: the wrist's rotation does not give {} by the algebraic steps",
            robot.name,
            names.join(", ")
        ))
    })?;
    for step in wrist.iter_mut().filter(|s| s.sign.is_some()) {
        if let Some(note) = step.branch_note.take() {
            step.branch_note = Some(note.words("; the two are the wrist flipped or not"));
        }
    }
    steps.extend(wrist);
    Ok(steps)
}
