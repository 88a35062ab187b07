//! The DH table found from the joint axes: any serial robot (a chain of elementary motions, a DH table in the
//! other convention) rewritten as a DH table plus fixed base and tool transforms with the same forward
//! kinematics, as a function of `q`.
//!
//! **The construction** is the textbook common-normal one, done on the joint axes at `q = 0`
//! ([`Fk::joints`](super::Fk)): `z` runs along each joint axis in the axis' own direction, so that a revolute
//! joint is `theta_i = q_i + offset_i` and a prismatic one `d_i = q_i + offset_i` (a joint's sign is never
//! flipped); `x` runs along the common normal of consecutive axes, from one to the next, so `a >= 0`;
//! - **parallel axes**: the normal through the previous origin (`d = 0` where it is free); on the same line,
//!   `x` is kept (`a = 0`, no offset);
//! - **intersecting axes**: `a = 0` and `x` along the cross product of the two axes, the sign that turns `x` least
//!   (no offset where the choice allows it);
//! - the **first and last frames** are chosen nearest the robot's own base and tool frames: identity base and tool
//!   when the robot's frames are valid DH frames (the UR5 chain gets neither), else the remaining freedom (the
//!   origin along the axis, the turn about it) is spent to keep them close.
//!
//! **Exactness.** When the axes at `q = 0` are rational constants of the algebra (rotations by multiples of
//! `pi/2`, lengths written as decimals) the construction runs in exact rationals and the angles come out as
//! multiples of `pi/2`; otherwise it runs in `f64`, lengths are written as the shortest decimal within `1e-14`
//! (relative) of the value and angles snapped to `k*pi/12` ([`crate::robot::exact_radians`]) when that is
//! within `1e-12`. Every table is **verified** before it is returned: by the algebra's equality of the tool
//! pose when exact, else numerically to `1e-12` (relative to the size of the arm) at eight configurations;
//! a table that fails is an error, never a wrong answer.
//!
//! **Symbolic parameters** (`Tx(a2)`) cannot be placed by geometry; a chain that already has the shape of DH
//! rows (`Rz Tz` runs with one joint each, alternating with `Tx Rx` runs) is read row by row instead, exactly;
//! any other symbolic chain is an error saying that the construction needs numbers.

use super::{elementary_transform, forward_kinematics, Fk, Transform};
use crate::robot::{exact_radians, Axis, Convention, Elementary, Joint, JointKind, Motion, Robot};
use crate::sym::{present, Expr, Name, TrigPoly, Q};
use std::fmt;

/// A DH table found for a robot, with how it was found and checked.
#[derive(Clone, Debug)]
pub struct DhFit {
    /// The robot as a DH table (`joints`, `convention`), with the fixed `base` and `tool` transforms that
    /// complete it (`None` where the identity). Name, description, gravity and joint labels are the input's.
    pub robot: Robot,
    /// How the table was found.
    pub method: FitMethod,
    /// True when the forward kinematics was checked equal by the algebra; false when numerically (decimal
    /// geometry).
    pub exact: bool,
    /// The largest difference of a pose entry found by the numeric check (0 when exact).
    pub max_error: f64,
}

/// How a [`DhFit`] was found.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FitMethod {
    /// The common-normal construction on the axes, in exact rationals.
    ExactGeometry,
    /// The common-normal construction on the axes, in floating point (decimal geometry).
    FloatGeometry,
    /// The robot's motions read as DH rows as they stand (symbolic parameters).
    Rows,
}

impl FitMethod {
    /// In words, for the command line.
    #[must_use]
    pub fn describe(self) -> &'static str {
        match self {
            FitMethod::ExactGeometry => "common normals of the joint axes, in exact arithmetic",
            FitMethod::FloatGeometry => "common normals of the joint axes, in floating point",
            FitMethod::Rows => "the robot's motions read as DH rows (it has symbolic parameters)",
        }
    }
}

/// Why no DH table was found.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct DhFitError(pub String);

impl fmt::Display for DhFitError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}
impl std::error::Error for DhFitError {}

/// Finds a DH table in `convention` (plus base and tool transforms) with the forward kinematics of `robot`.
///
/// # Errors
/// When the forward kinematics cannot be derived, when a symbolic robot is not already DH-shaped (the
/// construction needs numbers), or when the verification fails (near-degenerate decimal geometry).
///
/// # Example
/// ```
/// use kingen::kinematics::{dh_fit, forward_kinematics};
/// use kingen::robot::{parse_robot, Convention};
/// let r = parse_robot(r#"chain = "Rz(q1) Tx(0.5) Rz(q2) Tx(0.25)""#, "planar").unwrap();
/// let fit = dh_fit(&r, Convention::Standard).unwrap();
/// assert!(fit.exact && fit.robot.chain.is_none() && fit.robot.joints.len() == 2);
/// assert_eq!(forward_kinematics(&fit.robot).unwrap().tool, forward_kinematics(&r).unwrap().tool);
/// ```
pub fn dh_fit(robot: &Robot, convention: Convention) -> Result<DhFit, DhFitError> {
    let derive = |r: &Robot| forward_kinematics(r).map_err(|e| DhFitError(format!("{}: {e}", robot.name)));
    if robot.dof() == 0 {
        return Err(DhFitError(format!("{} has no joints", robot.name)));
    }
    if !robot.parameters().is_empty() {
        return by_rows(robot, &derive(robot)?, convention);
    }
    if rational_geometry(robot) {
        // exact: the symbolic forward kinematics is cheap (no angle atoms) and is what the result is checked against
        let fk = derive(robot)?;
        if let Some(fit) = AtZero::exact(&fk, robot.dof()).and_then(|z| construct::<Q>(&z, convention)) {
            let exact = fit.angles_exact;
            let out = assemble(robot, convention, fit);
            if exact {
                if derive(&out)?.tool != fk.tool {
                    return Err(DhFitError(format!(
                        "{}: the DH table found does not reproduce the forward kinematics (an internal error)",
                        robot.name
                    )));
                }
                return Ok(DhFit { robot: out, method: FitMethod::ExactGeometry, exact: true, max_error: 0.0 });
            }
            let max_error = verify_numeric(robot, &out)?;
            return Ok(DhFit { robot: out, method: FitMethod::ExactGeometry, exact: false, max_error });
        }
    }
    // decimal geometry: the axes from the numeric path (the symbolic product of decimal angle atoms grows with
    // every joint), the check numeric
    let z = AtZero::numeric(robot)?;
    let fit = construct::<f64>(&z, convention).ok_or_else(|| {
        DhFitError(format!("{}: the joint axes are degenerate (a zero direction); no DH table", robot.name))
    })?;
    let out = assemble(robot, convention, fit);
    let max_error = verify_numeric(robot, &out)?;
    Ok(DhFit { robot: out, method: FitMethod::FloatGeometry, exact: false, max_error })
}

/// True when every fixed angle of the robot (at `q = 0`) has rational cosine and sine (multiples of `pi/2`) and
/// the base and tool are rational: then the axes at `q = 0` are rational constants.
fn rational_geometry(robot: &Robot) -> bool {
    let zero = zero_q(robot.dof());
    let rational_angle = |e: &Expr| {
        e.to_trig().ok().is_some_and(|p| {
            TrigPoly::cos_sin_of(&zero(&p)).is_ok_and(|(c, s)| c.as_constant().is_some() && s.as_constant().is_some())
        })
    };
    let rational = |e: &Expr| e.to_trig().ok().is_some_and(|p| zero(&p).as_constant().is_some());
    let fixed_ok = [&robot.base, &robot.tool].into_iter().flatten().all(|m| m.iter().flatten().all(&rational));
    if !fixed_ok {
        return false;
    }
    match &robot.chain {
        Some(chain) => chain.iter().all(|e| match e.motion {
            Motion::Rotation => rational_angle(&e.amount),
            Motion::Translation => rational(&e.amount),
        }),
        None => robot.joints.iter().all(|j| {
            let theta = if j.kind == JointKind::Revolute { &j.offset } else { &j.theta };
            rational_angle(theta) && rational_angle(&j.alpha) && rational(&j.a) && rational(&j.d)
        }),
    }
}

// ---------------------------------------------------------------------------------------------------------------
// Numbers: the construction runs on exact rationals or on floats.

/// The arithmetic the construction needs. Rationals are exact (`sqrt` only of squares); floats compare to a
/// tolerance.
trait Num: Clone + fmt::Debug {
    /// True for the exact rationals.
    const EXACT: bool;
    fn from_q(q: &Q) -> Self;
    /// A length as an expression: exact, or the shortest decimal within `1e-14` relative.
    fn length(&self) -> Expr;
    fn add(&self, o: &Self) -> Self;
    fn sub(&self, o: &Self) -> Self;
    fn mul(&self, o: &Self) -> Self;
    fn div(&self, o: &Self) -> Self;
    fn sqrt(&self) -> Option<Self>;
    /// Zero within `tol` (exactly zero for rationals).
    fn small(&self, tol: f64) -> bool;
    fn f(&self) -> f64;
    fn is_negative(&self) -> bool;
}

impl Num for Q {
    const EXACT: bool = true;
    fn from_q(q: &Q) -> Self {
        q.clone()
    }
    fn length(&self) -> Expr {
        Expr::Num(self.clone())
    }
    fn add(&self, o: &Self) -> Self {
        self.clone() + o.clone()
    }
    fn sub(&self, o: &Self) -> Self {
        self.clone() - o.clone()
    }
    fn mul(&self, o: &Self) -> Self {
        self.clone() * o.clone()
    }
    fn div(&self, o: &Self) -> Self {
        self.clone() / o.clone()
    }
    fn sqrt(&self) -> Option<Self> {
        if self.is_negative() {
            return None;
        }
        let (n, d) = self.parts();
        let (rn, rd) = (n.sqrt(), d.sqrt());
        if &rn * &rn != n || &rd * &rd != d {
            return None;
        }
        Some(Q::parse_decimal(&rn.to_string())? / Q::parse_decimal(&rd.to_string())?)
    }
    fn small(&self, _tol: f64) -> bool {
        self.is_zero()
    }
    fn f(&self) -> f64 {
        self.to_f64()
    }
    fn is_negative(&self) -> bool {
        Q::is_negative(self)
    }
}

impl Num for f64 {
    const EXACT: bool = false;
    fn from_q(q: &Q) -> Self {
        q.to_f64()
    }
    fn length(&self) -> Expr {
        Expr::Num(shortest_decimal(*self, 1e-14 * (1.0 + self.abs())))
    }
    fn add(&self, o: &Self) -> Self {
        self + o
    }
    fn sub(&self, o: &Self) -> Self {
        self - o
    }
    fn mul(&self, o: &Self) -> Self {
        self * o
    }
    fn div(&self, o: &Self) -> Self {
        self / o
    }
    fn sqrt(&self) -> Option<Self> {
        (self.is_finite() && *self >= 0.0).then(|| f64::sqrt(*self))
    }
    fn small(&self, tol: f64) -> bool {
        self.abs() <= tol
    }
    fn f(&self) -> f64 {
        *self
    }
    fn is_negative(&self) -> bool {
        *self < 0.0
    }
}

type V<S> = [S; 3];

fn zero<S: Num>() -> S {
    S::from_q(&Q::zero())
}
fn e<S: Num>(i: usize) -> V<S> {
    std::array::from_fn(|k| S::from_q(&Q::from(i64::from(k == i))))
}
fn add<S: Num>(a: &V<S>, b: &V<S>) -> V<S> {
    std::array::from_fn(|i| a[i].add(&b[i]))
}
fn sub<S: Num>(a: &V<S>, b: &V<S>) -> V<S> {
    std::array::from_fn(|i| a[i].sub(&b[i]))
}
fn scale<S: Num>(a: &V<S>, s: &S) -> V<S> {
    std::array::from_fn(|i| a[i].mul(s))
}
fn neg<S: Num>(a: &V<S>) -> V<S> {
    scale(a, &S::from_q(&Q::from(-1)))
}
fn dot<S: Num>(a: &V<S>, b: &V<S>) -> S {
    a[0].mul(&b[0]).add(&a[1].mul(&b[1])).add(&a[2].mul(&b[2]))
}
fn cross<S: Num>(a: &V<S>, b: &V<S>) -> V<S> {
    [
        a[1].mul(&b[2]).sub(&a[2].mul(&b[1])),
        a[2].mul(&b[0]).sub(&a[0].mul(&b[2])),
        a[0].mul(&b[1]).sub(&a[1].mul(&b[0])),
    ]
}
/// `v / |v|`, `None` when `|v|` is zero (within `tol`) or not exact.
fn unit<S: Num>(v: &V<S>, tol: f64) -> Option<V<S>> {
    let n2 = dot(v, v);
    if n2.small(tol * tol) {
        return None;
    }
    let n = n2.sqrt()?;
    Some(std::array::from_fn(|i| v[i].div(&n)))
}
/// The part of `v` perpendicular to the unit `n`.
fn perp<S: Num>(v: &V<S>, n: &V<S>) -> V<S> {
    sub(v, &scale(n, &dot(v, n)))
}
fn small_v<S: Num>(v: &V<S>, tol: f64) -> bool {
    v.iter().all(|x| x.small(tol))
}

// ---------------------------------------------------------------------------------------------------------------
// The axes at q = 0.

/// The joint axes and the tool pose at `q = 0`, as numbers of the construction.
struct AtZero<S> {
    /// `(point, unit direction, kind)` of each joint axis.
    axes: Vec<(V<S>, V<S>, JointKind)>,
    /// The tool frame: origin and the columns x, z of its rotation.
    tool: (V<S>, V<S>, V<S>),
    /// `1 + ` the largest coordinate: the size lengths are compared to.
    size: f64,
}

fn zero_q(n: usize) -> impl Fn(&TrigPoly) -> TrigPoly {
    move |p: &TrigPoly| {
        p.substitute(&|m| m.joint_index().filter(|i| *i <= n).map(|_| TrigPoly::zero()), &|m| {
            m.joint_index().filter(|i| *i <= n).map(|_| (TrigPoly::one(), TrigPoly::zero()))
        })
    }
}

impl AtZero<Q> {
    /// The axes as exact rationals, when every entry at `q = 0` is a rational constant.
    fn exact(fk: &Fk, n: usize) -> Option<Self> {
        let z = zero_q(n);
        let c = |p: &TrigPoly| z(p).as_constant();
        let v = |p: &[TrigPoly; 3]| -> Option<V<Q>> { Some([c(&p[0])?, c(&p[1])?, c(&p[2])?]) };
        let mut axes = Vec::with_capacity(n);
        for j in &fk.joints {
            axes.push((v(&j.origin)?, v(&j.axis)?, j.kind));
        }
        let col = |k: usize| v(&[fk.tool.r[0][k].clone(), fk.tool.r[1][k].clone(), fk.tool.r[2][k].clone()]);
        let tool = (v(&fk.tool.p)?, col(0)?, col(2)?);
        let size = size_of(&axes, &tool.0);
        Some(AtZero { axes, tool, size })
    }
}

impl AtZero<f64> {
    /// The axes from the numeric path at `q = 0`.
    fn numeric(robot: &Robot) -> Result<Self, DhFitError> {
        let num = robot.numeric(&|_| None).map_err(|n| DhFitError(format!("{}: `{n}` has no value", robot.name)))?;
        let q = vec![0.0; robot.dof()];
        let frames = crate::numeric::fk_all(&num, &q);
        let kinds = robot.joint_kinds();
        let axes = crate::numeric::joint_axes(&num, &frames)
            .iter()
            .zip(kinds)
            .map(|(a, k)| ([a.origin.x, a.origin.y, a.origin.z], [a.z.x, a.z.y, a.z.z], k))
            .collect::<Vec<_>>();
        let t = crate::numeric::fk(&num, &q);
        let tool =
            ([t[(0, 3)], t[(1, 3)], t[(2, 3)]], [t[(0, 0)], t[(1, 0)], t[(2, 0)]], [t[(0, 2)], t[(1, 2)], t[(2, 2)]]);
        let size = size_of(&axes, &tool.0);
        Ok(AtZero { axes, tool, size })
    }
}

fn size_of<S: Num>(axes: &[(V<S>, V<S>, JointKind)], tool: &V<S>) -> f64 {
    let m = axes.iter().flat_map(|(p, _, _)| p.iter()).chain(tool).map(|x| x.f().abs()).fold(0.0, f64::max);
    1.0 + m
}

// ---------------------------------------------------------------------------------------------------------------
// The construction.

/// A frame: origin and the unit x and z axes (y = z x x).
#[derive(Clone, Debug)]
struct Frame<S> {
    o: V<S>,
    x: V<S>,
    z: V<S>,
}

/// One row's numbers before they become expressions.
struct Row<S> {
    kind: JointKind,
    a: S,
    d: S,
    /// `(cos, sin)` of alpha and of theta.
    alpha: (S, S),
    theta: (S, S),
}

/// What the construction found, before it becomes a robot.
struct Found<S> {
    rows: Vec<Row<S>>,
    base: Frame<S>,
    /// The tool relative to the last frame: origin and the columns of its rotation.
    tool: (V<S>, [V<S>; 3]),
    angles_exact: bool,
}

/// Tolerance for directions (sines, cosines) in floating point.
const DIRECTION_TOL: f64 = 1e-9;

fn construct<S: Num>(z: &AtZero<S>, convention: Convention) -> Option<Found<S>> {
    let tol = DIRECTION_TOL;
    let len_tol = DIRECTION_TOL * z.size;
    let n = z.axes.len();
    let axes: Vec<(V<S>, V<S>, JointKind)> =
        z.axes.iter().map(|(p, u, k)| Some((p.clone(), unit(u, tol)?, *k))).collect::<Option<_>>()?;
    let (to, tx, tz) = (&z.tool.0, unit(&z.tool.1, tol)?, unit(&z.tool.2, tol)?);
    let tool = (to, &tx, &tz);
    let frames = match convention {
        Convention::Standard => standard_frames(&axes, tool, tol, len_tol)?,
        Convention::Modified => modified_frames(&axes, tool, tol, len_tol)?,
    };
    let mut angles_exact = S::EXACT;
    let mut rows = Vec::with_capacity(n);
    for i in 1..=n {
        let (f, g) = (&frames[i - 1], &frames[i]);
        let delta = sub(&g.o, &f.o);
        let kind = axes[i - 1].2;
        let row = match convention {
            Convention::Standard => Row {
                kind,
                d: dot(&delta, &f.z),
                a: dot(&delta, &g.x),
                theta: angle(&f.x, &g.x, &f.z),
                alpha: angle(&f.z, &g.z, &g.x),
            },
            Convention::Modified => Row {
                kind,
                a: dot(&delta, &f.x),
                d: dot(&delta, &g.z),
                alpha: angle(&f.z, &g.z, &f.x),
                theta: angle(&f.x, &g.x, &g.z),
            },
        };
        angles_exact &= quarter(&row.theta).is_some() && quarter(&row.alpha).is_some();
        rows.push(row);
    }
    // the tool relative to frame n: R_n^T (R_T, o_T - o_n)
    let last = &frames[n];
    let ly = cross(&last.z, &last.x);
    let ty = cross(&tz, &tx);
    let local = |v: &V<S>| -> V<S> { [dot(v, &last.x), dot(v, &ly), dot(v, &last.z)] };
    let tool = (local(&sub(to, &last.o)), [local(&tx), local(&ty), local(&tz)]);
    Some(Found { rows, base: frames[0].clone(), tool, angles_exact })
}

/// The standard convention's frames 0..=n on the axes (`z_i` on axis `i + 1`, `x_i` along the common normal of
/// axes `i` and `i + 1`), the last one the tool frame or the valid frame nearest it.
fn standard_frames<S: Num>(
    axes: &[(V<S>, V<S>, JointKind)],
    (to, tx, tz): (&V<S>, &V<S>, &V<S>),
    tol: f64,
    len_tol: f64,
) -> Option<Vec<Frame<S>>> {
    let n = axes.len();
    let mut frames: Vec<Frame<S>> = Vec::with_capacity(n + 1);
    // frame 0: on axis 1, nearest the base frame
    let (p1, u1, _) = &axes[0];
    let o = add(p1, &scale(u1, &dot(&neg(p1), u1)));
    let x = unit(&perp(&e(0), u1), tol).or_else(|| unit(&perp(&e(1), u1), tol))?;
    frames.push(Frame { o, x, z: u1.clone() });
    for i in 1..n {
        let prev = frames[i - 1].clone();
        let (p, u) = (&axes[i - 1].0, &axes[i - 1].1);
        let (q, w) = (&axes[i].0, &axes[i].1);
        let (o, x) = match normal(p, u, q, w, tol, len_tol)? {
            Normal::Skew { to, x, .. } => (to, x),
            Normal::Intersecting { point, n } => (point, least_turn(&prev.x, n)),
            Normal::Parallel => {
                let o = add(q, &scale(w, &dot(&sub(&prev.o, q), w)));
                match unit(&sub(&o, &prev.o), len_tol) {
                    Some(x) => (o, x),
                    None => (prev.o.clone(), prev.x.clone()),
                }
            }
        };
        frames.push(Frame { o, x, z: w.clone() });
    }
    // frame n: the tool frame when it is a valid DH frame, else the valid frame nearest it
    let prev = frames[n - 1].clone();
    let valid = dot(tx, &prev.z).small(tol) && dot(&sub(to, &prev.o), &cross(&prev.z, tx)).small(len_tol);
    if valid {
        frames.push(Frame { o: to.clone(), x: tx.clone(), z: tz.clone() });
    } else {
        let ty = cross(tz, tx);
        let x = unit(&perp(tx, &prev.z), tol).or_else(|| unit(&perp(&ty, &prev.z), tol))?;
        let zz = unit(&perp(tz, &x), tol).unwrap_or_else(|| prev.z.clone());
        let d = sub(to, &prev.o);
        let o = add(&add(&prev.o, &scale(&prev.z, &dot(&d, &prev.z))), &scale(&x, &dot(&d, &x)));
        frames.push(Frame { o, x, z: zz });
    }
    Some(frames)
}

/// The modified convention's frames 0..=n (`z_i` on axis `i`, `x_i` along the common normal of axes `i` and
/// `i + 1`), the last one the tool frame or the valid frame nearest it.
fn modified_frames<S: Num>(
    axes: &[(V<S>, V<S>, JointKind)],
    (to, tx, tz): (&V<S>, &V<S>, &V<S>),
    tol: f64,
    len_tol: f64,
) -> Option<Vec<Frame<S>>> {
    let n = axes.len();
    let mut frames: Vec<Frame<S>> = Vec::with_capacity(n + 1);
    // frame 0: any frame whose x line meets axis 1 square; the base frame when it is one
    let (p1, u1, _) = &axes[0];
    let world_ok = dot(&e(0), u1).small(tol) && dot(p1, &cross(&e(0), u1)).small(len_tol);
    let f0 = if world_ok {
        Frame { o: [zero(), zero(), zero()], x: e(0), z: e(2) }
    } else {
        let x = unit(&perp(&e(0), u1), tol).or_else(|| unit(&perp(&e(1), u1), tol))?;
        let zz = unit(&perp(&e(2), &x), tol).or_else(|| unit(&perp(&e(1), &x), tol))?;
        let m = cross(&x, u1); // unit: x is perpendicular to u1
        Frame { o: scale(&m, &dot(p1, &m)), x, z: zz }
    };
    // where the x line of the previous frame meets the current axis
    let mut foot = add(&f0.o, &scale(&f0.x, &dot(&sub(p1, &f0.o), &f0.x)));
    frames.push(f0);
    for i in 1..n {
        let prev_x = frames[i - 1].x.clone();
        let (p, u) = (&axes[i - 1].0, &axes[i - 1].1);
        let (q, w) = (&axes[i].0, &axes[i].1);
        let (o, x, next) = match normal(p, u, q, w, tol, len_tol)? {
            Normal::Skew { from, to, x } => (from, x, to),
            Normal::Intersecting { point, n } => (point.clone(), least_turn(&prev_x, n), point),
            Normal::Parallel => {
                let g = add(q, &scale(w, &dot(&sub(&foot, q), w)));
                match unit(&sub(&g, &foot), len_tol) {
                    Some(x) => (foot.clone(), x, g),
                    None => (foot.clone(), prev_x, foot.clone()),
                }
            }
        };
        foot = next;
        frames.push(Frame { o, x, z: u.clone() });
    }
    let (pn, un, _) = &axes[n - 1];
    let on_axis = small_v(&cross(&sub(to, pn), un), len_tol);
    let valid = small_v(&sub(tz, un), tol) && on_axis;
    if valid {
        frames.push(Frame { o: to.clone(), x: tx.clone(), z: tz.clone() });
    } else {
        let ty = cross(tz, tx);
        let x = unit(&perp(tx, un), tol).or_else(|| unit(&perp(&ty, un), tol))?;
        let o = add(pn, &scale(un, &dot(&sub(to, pn), un)));
        frames.push(Frame { o, x, z: un.clone() });
    }
    Some(frames)
}

/// How two joint axes lie, with their common normal.
enum Normal<S> {
    /// `from` on the first axis, `to` on the second, `x` the unit direction from one to the other.
    Skew { from: V<S>, to: V<S>, x: V<S> },
    /// They meet at `point`; `n` is the unit cross product of the directions.
    Intersecting { point: V<S>, n: V<S> },
    /// Parallel (possibly the same line).
    Parallel,
}

fn normal<S: Num>(p: &V<S>, u: &V<S>, q: &V<S>, w: &V<S>, tol: f64, len_tol: f64) -> Option<Normal<S>> {
    let c = cross(u, w);
    let c2 = dot(&c, &c);
    if c2.small(tol * tol) {
        return Some(Normal::Parallel);
    }
    let n = unit(&c, tol)?;
    let pq = sub(q, p);
    let s = dot(&cross(&pq, w), &c).div(&c2);
    let t = dot(&cross(&pq, u), &c).div(&c2);
    let from = add(p, &scale(u, &s));
    let to = add(q, &scale(w, &t));
    let gap = sub(&to, &from);
    if small_v(&gap, len_tol) {
        return Some(Normal::Intersecting { point: from, n });
    }
    let x = if dot(&gap, &n).is_negative() { neg(&n) } else { n };
    Some(Normal::Skew { from, to, x })
}

/// `n` or `-n`, whichever is nearer `prev` (`n` on a tie).
fn least_turn<S: Num>(prev: &V<S>, n: V<S>) -> V<S> {
    if dot(prev, &n).is_negative() {
        neg(&n)
    } else {
        n
    }
}

/// `(cos, sin)` of the angle from `a` to `b` about the unit `axis` (both perpendicular to it).
fn angle<S: Num>(a: &V<S>, b: &V<S>, axis: &V<S>) -> (S, S) {
    (dot(a, b), dot(&cross(a, b), axis))
}

/// The quarter turns `k` (0..4) when `(cos, sin)` is exactly one (within `1e-12` in floating point).
fn quarter<S: Num>(cs: &(S, S)) -> Option<i64> {
    let is = |x: &S, v: i64| x.sub(&S::from_q(&Q::from(v))).small(1e-12);
    let k = [(1, 0), (0, 1), (-1, 0), (0, -1)].iter().position(|(c, s)| is(&cs.0, *c) && is(&cs.1, *s))?;
    Some(k as i64)
}

// ---------------------------------------------------------------------------------------------------------------
// From numbers to the robot.

/// The shortest decimal within `tol` of `x`.
fn shortest_decimal(x: f64, tol: f64) -> Q {
    if x.abs() <= tol {
        return Q::zero();
    }
    for digits in 1..=17 {
        let s = format!("{:.*e}", digits - 1, x);
        if let (Ok(v), Some(q)) = (s.parse::<f64>(), Q::parse_decimal(&s)) {
            if (v - x).abs() <= tol {
                return q;
            }
        }
    }
    Q::parse_decimal(&format!("{x:e}")).unwrap_or_else(Q::zero)
}

/// An angle from its cosine and sine: a multiple of `pi/2` when it is one, else a multiple of `pi/12` when
/// within `1e-12` of one, else the shortest decimal of its value.
fn angle_expr<S: Num>(cs: &(S, S)) -> Expr {
    if let Some(k) = quarter(cs) {
        return pi_text(6 * if k == 3 { -1 } else { k });
    }
    let x = cs.1.f().atan2(cs.0.f());
    let q = shortest_decimal(x, 1e-15);
    let (snapped, what) = exact_radians(&q, &format!("{x}"), true);
    if let Some(what) = what {
        let back = snapped.eval(&|_| None, &[]).unwrap_or(f64::NAN);
        if (back - x).abs() <= 1e-12 {
            let _ = what;
            return snapped_text(&snapped).unwrap_or(snapped);
        }
    }
    Expr::Num(q)
}

/// A snapped multiple of pi rewritten as [`pi_text`] writes it.
fn snapped_text(e: &Expr) -> Option<Expr> {
    let x = e.eval(&|_| None, &[]).ok()?;
    let k = (x * 12.0 / std::f64::consts::PI).round();
    Some(pi_text(k as i64))
}

/// `k*pi/12` as it is written (`pi/2`, `-pi/2`, `2*pi/3`), so that it prints so.
fn pi_text(twelfths: i64) -> Expr {
    let k = Q::new(twelfths, 12);
    if k.is_zero() {
        return Expr::int(0);
    }
    let (n, d) = k.abs().parts();
    let pi = Expr::Sym(crate::sym::pi_name());
    let top = if n == 1.into() { pi } else { Expr::Mul(vec![Expr::Num(Q::from_big_parts(&n)), pi]) };
    let e = if d == 1.into() { top } else { Expr::Div(Box::new(top), Box::new(Expr::Num(Q::from_big_parts(&d)))) };
    if k.is_negative() {
        Expr::Neg(Box::new(e))
    } else {
        e
    }
}

/// A small whole number held as a big integer, as a rational.
trait FromBig {
    fn from_big_parts(n: &num_bigint::BigInt) -> Q;
}
impl FromBig for Q {
    fn from_big_parts(n: &num_bigint::BigInt) -> Q {
        Q::parse_decimal(&n.to_string()).unwrap_or_else(Q::zero)
    }
}

fn assemble<S: Num>(robot: &Robot, convention: Convention, found: Found<S>) -> Robot {
    let len = |x: &S| x.length();
    let joints = found
        .rows
        .iter()
        .map(|r| {
            let (theta, d, offset) = match r.kind {
                JointKind::Revolute => (Expr::int(0), len(&r.d), angle_expr(&r.theta)),
                JointKind::Prismatic => (angle_expr(&r.theta), Expr::int(0), len(&r.d)),
            };
            Joint { kind: r.kind, a: len(&r.a), alpha: angle_expr(&r.alpha), d, theta, offset, inertial: None }
        })
        .collect();
    let b = &found.base;
    let by = cross(&b.z, &b.x);
    let base = matrix(&[b.x.clone(), by, b.z.clone()], &b.o, &len);
    let tool = matrix(&found.tool.1, &found.tool.0, &len);
    Robot {
        name: robot.name.clone(),
        description: robot.description.clone(),
        convention,
        joints,
        chain: None,
        gravity: robot.gravity.clone(),
        base,
        tool,
        chain_inertial: Vec::new(),
        drives: Vec::new(),
        joint_labels: robot.joint_labels.clone(),
        notes: Vec::new(),
    }
}

/// The 4x4 of rotation columns `cols` and translation `o`; `None` for the identity.
fn matrix<S: Num>(cols: &[V<S>; 3], o: &V<S>, len: &dyn Fn(&S) -> Expr) -> Option<[[Expr; 4]; 4]> {
    let mut m: [[Expr; 4]; 4] = Default::default();
    for i in 0..3 {
        for (k, col) in cols.iter().enumerate() {
            m[i][k] = len(&col[i]);
        }
        m[i][3] = len(&o[i]);
    }
    m[3][3] = Expr::int(1);
    let identity = (0..4).all(|i| (0..4).all(|k| m[i][k] == Expr::int(i64::from(i == k))));
    (!identity).then_some(m)
}

/// Checks numerically that `found` has the pose of `robot` at eight configurations; the largest difference.
fn verify_numeric(robot: &Robot, found: &Robot) -> Result<f64, DhFitError> {
    let fail = |m: String| DhFitError(format!("{}: {m}", robot.name));
    let a = robot.numeric(&|_| None).map_err(|n| fail(format!("`{n}` has no value")))?;
    let b = found.numeric(&|_| None).map_err(|n| fail(format!("`{n}` has no value")))?;
    let n = robot.dof();
    let mut worst: f64 = 0.0;
    let mut size: f64 = 1.0;
    for sample in 0..8u32 {
        let q: Vec<f64> = (0..n).map(|j| (1.7 * f64::from(sample) + 0.9 * j as f64 + 0.3).sin() * 2.9).collect();
        let (ta, tb) = (crate::numeric::fk(&a, &q), crate::numeric::fk(&b, &q));
        for i in 0..3 {
            size = size.max(1.0 + ta[(i, 3)].abs());
            for k in 0..4 {
                worst = worst.max((ta[(i, k)] - tb[(i, k)]).abs());
            }
        }
    }
    if worst.is_finite() && worst <= 1e-12 * size {
        Ok(worst)
    } else {
        Err(fail(format!(
            "the DH table found misses the forward kinematics by {worst:.1e} (the axes are nearly parallel or \
             nearly intersecting, beyond what floating point separates); no table is given"
        )))
    }
}

// ---------------------------------------------------------------------------------------------------------------
// Symbolic robots: the motions read as rows.

/// The motions of a robot: its chain, or its DH rows written out as elementary motions.
fn motions(robot: &Robot) -> Vec<Elementary> {
    if let Some(chain) = &robot.chain {
        return chain.clone();
    }
    let m = |motion, axis, amount: Expr| Elementary { motion, axis, amount };
    let mut out = Vec::new();
    for (i, j) in robot.joints.iter().enumerate() {
        let q = Expr::Sym(Name::joint(i + 1));
        let (theta, d) = match j.kind {
            JointKind::Revolute => (Expr::add(vec![q, j.offset.clone()]), j.d.clone()),
            JointKind::Prismatic => (j.theta.clone(), Expr::add(vec![q, j.offset.clone()])),
        };
        let z = [m(Motion::Rotation, Axis::Z, theta), m(Motion::Translation, Axis::Z, d)];
        let x = [m(Motion::Translation, Axis::X, j.a.clone()), m(Motion::Rotation, Axis::X, j.alpha.clone())];
        let row: Vec<Elementary> = match robot.convention {
            Convention::Standard => z.into_iter().chain(x).collect(),
            Convention::Modified => x.into_iter().chain(z).collect(),
        };
        out.extend(row.into_iter().filter(|e| e.joint().is_some() || !e.amount.is_zero()));
    }
    out
}

/// A maximal run of motions along one axis: `Rz`/`Tz` runs and `Rx`/`Tx` runs alternate in a DH chain.
struct Run {
    axis: Axis,
    motions: Vec<Elementary>,
}

impl Run {
    fn joints(&self) -> usize {
        self.motions.iter().filter(|e| e.joint().is_some()).count()
    }
}

fn runs(motions: &[Elementary]) -> Vec<Run> {
    let mut out: Vec<Run> = Vec::new();
    for m in motions {
        match out.last_mut() {
            Some(r) if r.axis == m.axis => r.motions.push(m.clone()),
            _ => out.push(Run { axis: m.axis, motions: vec![m.clone()] }),
        }
    }
    out
}

fn trig(e: &Expr) -> Result<TrigPoly, DhFitError> {
    e.to_trig().map_err(DhFitError)
}

/// The rows of one `Rz Tz` run (one per joint in it; every fixed amount goes to the first) with the `(a,
/// alpha)` given.
fn z_rows(run: &Run, a: &Expr, alpha: &Expr, out: &mut Vec<Joint>) -> Result<(), DhFitError> {
    let mut theta = TrigPoly::zero();
    let mut d = TrigPoly::zero();
    let mut joints: Vec<(JointKind, TrigPoly)> = Vec::new();
    for m in &run.motions {
        let amount = trig(&m.amount)?;
        match m.joint() {
            Some(j) => joints.push((m.kind(), &amount - &TrigPoly::sym(Name::joint(j)))),
            None if m.motion == Motion::Rotation => theta = &theta + &amount,
            None => d = &d + &amount,
        }
    }
    for (k, (kind, offset)) in joints.into_iter().enumerate() {
        let (th, dd) = if k == 0 { (theta.clone(), d.clone()) } else { (TrigPoly::zero(), TrigPoly::zero()) };
        let (a, alpha) = if k == 0 { (a.clone(), alpha.clone()) } else { (Expr::int(0), Expr::int(0)) };
        let (theta, d, offset) = match kind {
            JointKind::Revolute => (Expr::int(0), present(&dd), present(&(&th + &offset))),
            JointKind::Prismatic => (present(&th), Expr::int(0), present(&(&dd + &offset))),
        };
        out.push(Joint { kind, a, alpha, d, theta, offset, inertial: None });
    }
    Ok(())
}

/// `(a, alpha)` of an `Rx Tx` run.
fn x_amounts(run: Option<&Run>) -> Result<(Expr, Expr), DhFitError> {
    let (mut a, mut alpha) = (TrigPoly::zero(), TrigPoly::zero());
    for m in run.map_or(&[][..], |r| &r.motions) {
        let amount = trig(&m.amount)?;
        match m.motion {
            Motion::Rotation => alpha = &alpha + &amount,
            Motion::Translation => a = &a + &amount,
        }
    }
    Ok((present(&a), present(&alpha)))
}

/// The product of fixed motions (and a fixed transform before or after them) as a 4x4; `None` for the identity.
fn fixed_product(
    before: &Option<[[Expr; 4]; 4]>,
    runs: &[Run],
    after: &Option<[[Expr; 4]; 4]>,
) -> Result<Option<[[Expr; 4]; 4]>, DhFitError> {
    let mut t = super::fk::fixed(before, "base").map_err(|e| DhFitError(e.to_string()))?;
    for m in runs.iter().flat_map(|r| &r.motions) {
        t = t.then(&elementary_transform(m).map_err(|e| DhFitError(format!("`{m}`: {e}")))?);
    }
    t = t.then(&super::fk::fixed(after, "tool").map_err(|e| DhFitError(e.to_string()))?);
    if t == Transform::identity() {
        return Ok(None);
    }
    let mut m: [[Expr; 4]; 4] = Default::default();
    for (i, row) in m.iter_mut().enumerate() {
        for (k, cell) in row.iter_mut().enumerate() {
            *cell = present(&t.entry(i, k));
        }
    }
    Ok(Some(m))
}

fn by_rows(robot: &Robot, fk: &Fk, convention: Convention) -> Result<DhFit, DhFitError> {
    let needs_numbers = |why: &str| {
        let params: Vec<String> = robot.parameters().iter().map(ToString::to_string).collect();
        DhFitError(format!(
            "{}: {why}; finding a DH table from the axes needs numbers for the parameters ({}): write them in the \
             robot file",
            robot.name,
            params.join(", ")
        ))
    };
    if robot.chain.is_none() && robot.convention == convention {
        // already a table in this convention
        let out = Robot { chain_inertial: Vec::new(), notes: Vec::new(), ..robot.clone() };
        return Ok(DhFit { robot: out, method: FitMethod::Rows, exact: true, max_error: 0.0 });
    }
    let all = runs(&motions(robot));
    let is_z = |r: &Run| r.axis == Axis::Z;
    let first = all.iter().position(|r| r.joints() > 0).ok_or_else(|| needs_numbers("no joint motion"))?;
    let last = all.iter().rposition(|r| r.joints() > 0).unwrap_or(first);
    if all.iter().any(|r| r.joints() > 0 && !is_z(r)) {
        return Err(needs_numbers("a joint turns or slides about an x or y axis of the motions, not a DH z axis"));
    }
    let mut joints = Vec::new();
    let (base_end, tool_start) = match convention {
        Convention::Standard => {
            // [base runs] (Z X)* with a joint in every Z; [tool runs]
            let mut k = first;
            while k <= last {
                if !is_z(&all[k]) || all[k].joints() == 0 {
                    return Err(needs_numbers("the motions do not alternate as DH rows"));
                }
                let x = all.get(k + 1).filter(|r| r.axis == Axis::X);
                let (a, alpha) = x_amounts(x)?;
                z_rows(&all[k], &a, &alpha, &mut joints)?;
                k += if x.is_some() { 2 } else { 1 };
            }
            (first, k)
        }
        Convention::Modified => {
            // [base runs] (X? Z)* with a joint in every Z; [tool runs]
            let start = if first > 0 && all[first - 1].axis == Axis::X { first - 1 } else { first };
            let mut k = start;
            while k <= last {
                let x = (all[k].axis == Axis::X).then(|| &all[k]);
                let zk = k + usize::from(x.is_some());
                if zk > last || !is_z(&all[zk]) || all[zk].joints() == 0 {
                    return Err(needs_numbers("the motions do not alternate as DH rows"));
                }
                let (a, alpha) = x_amounts(x)?;
                z_rows(&all[zk], &a, &alpha, &mut joints)?;
                k = zk + 1;
            }
            (start, k)
        }
    };
    let base = fixed_product(&robot.base, &all[..base_end], &None)?;
    let tool = fixed_product(&None, &all[tool_start..], &robot.tool)?;
    let out = Robot {
        convention,
        joints,
        chain: None,
        base,
        tool,
        chain_inertial: Vec::new(),
        notes: Vec::new(),
        ..robot.clone()
    };
    let mine = forward_kinematics(&out).map_err(|e| DhFitError(format!("{}: {e}", robot.name)))?;
    if mine.tool != fk.tool {
        return Err(DhFitError(format!(
            "{}: the rows read from the motions do not reproduce the forward kinematics (an internal error)",
            robot.name
        )));
    }
    Ok(DhFit { robot: out, method: FitMethod::Rows, exact: true, max_error: 0.0 })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::robot::{builtin, parse_robot};

    const UR5: &str = "Tz(0.089159) Rz(q1) Rx(pi/2) Rz(q2) Tx(-0.425) Rz(q3) Tx(-0.39225) Rz(q4) Tz(0.10915) \
                       Rx(pi/2) Rz(q5) Tz(0.09465) Rx(-pi/2) Rz(q6) Tz(0.0823)";

    fn chain(text: &str) -> Robot {
        parse_robot(&format!("chain = \"{text}\""), "test").unwrap()
    }

    #[test]
    fn ur5_exactly_with_identity_base_and_tool() {
        for convention in [Convention::Standard, Convention::Modified] {
            let fit = dh_fit(&chain(UR5), convention).unwrap();
            assert!(fit.exact, "{convention:?}");
            assert_eq!(fit.method, FitMethod::ExactGeometry);
            assert_eq!(fit.robot.base, None, "{convention:?}");
            assert_eq!(fit.robot.tool, None, "{convention:?}");
        }
        let fit = dh_fit(&chain(UR5), Convention::Standard).unwrap();
        let a: Vec<String> = fit.robot.joints.iter().map(|j| crate::sym::text(&j.a)).collect();
        assert_eq!(a, ["0", "0.425", "0.39225", "0", "0", "0"]);
    }

    #[test]
    fn dh_tables_convert_between_conventions() {
        for name in ["puma560", "stanford", "planar3r"] {
            let Some(r) = builtin(name) else { continue };
            if !r.parameters().is_empty() {
                // symbolic: read as rows
                let fit = dh_fit(&r, Convention::Modified);
                if let Ok(fit) = fit {
                    assert_eq!(fit.method, FitMethod::Rows);
                }
                continue;
            }
            for c in [Convention::Standard, Convention::Modified] {
                let fit = dh_fit(&r, c).unwrap();
                assert!(fit.exact);
            }
        }
    }

    #[test]
    fn symbolic_chains_read_as_rows_or_refused() {
        let r = chain("Tz(d1) Rz(q1) Rx(pi/2) Rz(q2) Tx(a2) Rz(q3) Tx(a3)");
        for c in [Convention::Standard, Convention::Modified] {
            let fit = dh_fit(&r, c).unwrap();
            assert_eq!((fit.method, fit.robot.joints.len()), (FitMethod::Rows, 3));
        }
        let e = dh_fit(&chain("Rz(q1) Ty(a) Ry(q2)"), Convention::Standard).unwrap_err();
        assert!(e.0.contains("needs numbers"), "{e}");
    }

    #[test]
    fn decimal_geometry_is_checked_numerically() {
        let r = chain("Rz(q1) Tx(0.3) Ry(0.7) Tz(0.2) Rz(q2) Tx(0.1) Rx(1.1) Tz(q3) Ty(0.05)");
        for c in [Convention::Standard, Convention::Modified] {
            let fit = dh_fit(&r, c).unwrap();
            assert_eq!(fit.method, FitMethod::FloatGeometry);
            assert!(fit.max_error < 1e-12);
            assert_eq!(fit.robot.joints[2].kind, JointKind::Prismatic);
        }
    }

    #[test]
    fn shortest_decimals() {
        assert_eq!(shortest_decimal(0.425_000_000_000_000_04, 1e-14), Q::new(425, 1000));
        assert_eq!(shortest_decimal(6.1e-17, 1e-14), Q::zero());
    }
}
