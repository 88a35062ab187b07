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
use super::solver::{solve, Context, Unknown};
use super::IkError;
use crate::emit::{latex, text};
use crate::kinematics::{link_transform, JointAxis, Transform};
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

/// The steps of a spherical-wrist arm: `arm`'s axes 4, 5, 6 meet at `u` in its tool frame, `v` in its frame 3
/// (for an arm read backwards, the point where the original axes 1, 2, 3 meet).
pub(crate) fn derive(
    name: &str,
    arm: &Arm,
    (u, v): (V, V),
    relations: &[Relation],
    ctx: &mut Context,
) -> Result<Vec<Step>, IkError> {
    let pose = &arm.target;
    let w_names: Vec<Name> = ["wx", "wy", "wz"].iter().map(|s| Name::new(s).expect("valid")).collect();
    let w_value = apply(pose, &u);
    remember(ctx, &w_names, &w_value);
    let (first, axes) = (arm.names(0..3), arm.numbers(3..6));
    let first_latex: Vec<String> = arm.unknowns[0..3].iter().map(|u| format!("q_{}", u.index)).collect();
    let chain_text: Vec<&str> = arm.base.iter().chain(&arm.factors).chain(&arm.tool).map(|f| f.text.as_str()).collect();
    let chain_latex: Vec<&str> =
        arm.base.iter().chain(&arm.factors).chain(&arm.tool).map(|f| f.latex.as_str()).collect();
    let source = if arm.reversed {
        (
            format!(
                "Axes {axes} meet in one point, at u = {} in the base frame (and at v = {} in frame 3). Read \
                 backwards, inv(T) = {} is an arm whose last three axes meet there: its wrist centre, at w = \
                 inv(T)*u = R^T*(u - p) in the tool frame, depends on {first} only",
                show(&u, false),
                show(&v, false),
                chain_text.join("*")
            ),
            format!(
                "Axes {axes} meet in one point, at $u = {}$ in the base frame (and at $v = {}$ in frame 3). Read \
                 backwards, $T^{{-1}} = {}$ is an arm whose last three axes meet there: its wrist centre, at $w = \
                 T^{{-1}} u = R^T (u - p)$ in the tool frame, depends on ${}$ only",
                show(&u, true),
                show(&v, true),
                chain_latex.join(" "),
                first_latex.join(", ")
            ),
        )
    } else {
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
        )
    };
    let title =
        if arm.reversed { "the point where the first three axes meet, seen from the tool" } else { "the wrist centre" };
    let mut steps =
        vec![Step::define(title, source, w_names.iter().zip(&w_value).map(|(n, e)| (*n, present(e))).collect())];

    // the position of the wrist centre: the first three unknowns
    let mut chain = Vec::new();
    chain.extend(arm.base.clone());
    chain.extend(arm.factors[..3].iter().cloned());
    let w: V = std::array::from_fn(|i| TrigPoly::sym(w_names[i]));
    let sets = point_sets(&chain, &v, &w);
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
        if let Some(note) = step.branch_note.take() {
            step.branch_note = Some(note.words(&format!("; for this arm: {meaning}")));
        }
    }
    steps.extend(position);

    // the orientation of the wrist: the last three unknowns
    let r03 = arm.frame(3).r;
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
    let what = if arm.reversed { format!("axes {axes} make") } else { "the wrist makes".to_string() };
    let (rot, rot_latex) = if arm.reversed { ("R^T", "R^T") } else { ("R", "R") };
    // which product R_03 is, when it is not plainly A1*A2*A3 (read backwards, or a free joint merged in)
    let plain = !arm.reversed && chain.iter().all(|f| !f.text.contains(['*', '(']));
    let of = |latex: bool| -> String {
        if plain {
            return String::new();
        }
        let c: Vec<&str> = chain.iter().map(|f| if latex { f.latex.as_str() } else { f.text.as_str() }).collect();
        if latex {
            format!(" ($R_{{03}}$ the rotation of ${}$)", c.join(" "))
        } else {
            format!(" (R_03 the rotation of {})", c.join("*"))
        }
    };
    steps.push(Step::define(
        if arm.reversed { "the rotation of the first three joints" } else { "the wrist's rotation" },
        (
            format!("With {first} known, M = R_03^T {rot} is the rotation {what}{}", of(false)),
            format!(
                "With ${}$ known, $M = R_{{03}}^T {rot_latex}$ is the rotation {what}{}",
                first_latex.join(", "),
                of(true)
            ),
        ),
        entries,
    ));
    let mut chain: Vec<Factor> = arm.factors[3..6].to_vec();
    chain.extend(arm.tool.clone());
    let target = Transform {
        r: std::array::from_fn(|i| std::array::from_fn(|j| TrigPoly::sym(m_names[3 * i + j]))),
        p: std::array::from_fn(|_| TrigPoly::zero()),
    };
    let sets = matrix_sets(&chain, &target, ("M", "M"), true);
    let mut wrist = solve(&sets, &arm.unknowns[3..6], ctx).map_err(|left| {
        let names: Vec<String> = left.iter().map(|u| u.name.to_string()).collect();
        IkError::Derive(format!(
            "{name}: the rotation of joints {axes} does not give {} by the algebraic steps",
            names.join(", ")
        ))
    })?;
    for step in wrist.iter_mut().filter(|s| s.sign.is_some()) {
        if let Some(note) = step.branch_note.take() {
            let words = if arm.reversed {
                "; the two are the shoulder's axes flipped or not"
            } else {
                "; the two are the wrist flipped or not"
            };
            step.branch_note = Some(note.words(words));
        }
    }
    steps.extend(wrist);
    Ok(steps)
}
