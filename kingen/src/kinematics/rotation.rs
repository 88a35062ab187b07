//! Rotations derived symbolically: the elementary rotations and translations `Rx Ry Rz Tx Ty Tz`, fixed angles
//! and Euler angles of every order, the axis-angle (Rodrigues) matrix and the matrix of a unit quaternion.
//!
//! Each convention is derived from its definition, not typed in: fixed angles rotate about the axes of the fixed
//! frame {A} (each new rotation multiplies from the left), Euler angles about the axes of the moving frame {B}
//! as they are after the previous rotations (each a Rodrigues rotation about the current axis). That the two
//! give `R_Z(alpha) R_Y(beta) R_X(gamma)` alike for fixed X-Y-Z and Euler Z-Y-X is then a theorem the algebra
//! checks exactly (the lecture's exercise), not an assumption.

use super::Transform;
use crate::robot::{Axis, Elementary, Motion};
use crate::sym::{Matrix, Name, TrigPoly, Value};

/// A 3x3 matrix of exact entries, row-major; a rotation matrix when it comes from this module.
pub type Rot3 = [[TrigPoly; 3]; 3];

fn name(s: &str) -> Name {
    Name::new(s).expect("a valid name")
}

fn sym(s: &str) -> TrigPoly {
    TrigPoly::sym(name(s))
}

/// The identity rotation.
#[must_use]
pub fn identity() -> Rot3 {
    std::array::from_fn(|i| std::array::from_fn(|j| if i == j { TrigPoly::one() } else { TrigPoly::zero() }))
}

/// The rotation about `axis` by the angle whose cosine is `c` and sine `s`: `R e_i = e_i`,
/// `R e_j = c e_j + s e_k`, `R e_k = -s e_j + c e_k` for `(i, j, k)` a cyclic order of the axes.
#[must_use]
pub fn axis_rotation(axis: Axis, c: &TrigPoly, s: &TrigPoly) -> Rot3 {
    let i = axis.index();
    let (j, k) = ((i + 1) % 3, (i + 2) % 3);
    let mut r = identity();
    r[j][j] = c.clone();
    r[k][j] = s.clone();
    r[j][k] = -s;
    r[k][k] = c.clone();
    r
}

/// `R_axis(angle)`; the angle must be a whole combination of symbols (`q1 + pi/2`, `alpha`).
///
/// # Errors
/// When the angle is outside what `cos`/`sin` can expand.
pub fn rotation(axis: Axis, angle: &TrigPoly) -> Result<Rot3, String> {
    let (c, s) = TrigPoly::cos_sin_of(angle)?;
    Ok(axis_rotation(axis, &c, &s))
}

/// `a * b`.
#[must_use]
pub fn mul(a: &Rot3, b: &Rot3) -> Rot3 {
    std::array::from_fn(|i| {
        std::array::from_fn(|j| (0..3).fold(TrigPoly::zero(), |acc, k| &acc + &(&a[i][k] * &b[k][j])))
    })
}

/// `a^T`.
#[must_use]
pub fn transpose(a: &Rot3) -> Rot3 {
    std::array::from_fn(|i| std::array::from_fn(|j| a[j][i].clone()))
}

/// `a * v`.
#[must_use]
pub fn apply(a: &Rot3, v: &[TrigPoly; 3]) -> [TrigPoly; 3] {
    std::array::from_fn(|i| (0..3).fold(TrigPoly::zero(), |acc, k| &acc + &(&a[i][k] * &v[k])))
}

/// Column `j`.
#[must_use]
pub fn column(a: &Rot3, j: usize) -> [TrigPoly; 3] {
    std::array::from_fn(|i| a[i][j].clone())
}

fn cross(a: &[TrigPoly; 3], b: &[TrigPoly; 3]) -> [TrigPoly; 3] {
    std::array::from_fn(|i| {
        let (j, k) = ((i + 1) % 3, (i + 2) % 3);
        &(&a[j] * &b[k]) - &(&a[k] * &b[j])
    })
}

/// Rodrigues' rotation about the unit axis `k` by the angle with cosine `c` and sine `s`, built column by
/// column from the rotation formula `v' = v c + (k x v) s + k (k . v)(1 - c)` applied to `e_1, e_2, e_3`; it is
/// `c I + s [k]x + (1 - c) k k^T`. The axis must have unit length for this to be a rotation.
#[must_use]
pub fn rodrigues(k: &[TrigPoly; 3], c: &TrigPoly, s: &TrigPoly) -> Rot3 {
    let one_minus_c = &TrigPoly::one() - c;
    let columns: [[TrigPoly; 3]; 3] = std::array::from_fn(|j| {
        let e: [TrigPoly; 3] = std::array::from_fn(|i| if i == j { TrigPoly::one() } else { TrigPoly::zero() });
        let k_x_e = cross(k, &e);
        std::array::from_fn(|i| &(&(&e[i] * c) + &(&k_x_e[i] * s)) + &(&(&k[i] * &k[j]) * &one_minus_c))
    });
    transpose(&columns)
}

/// The axis-angle matrix in the symbols `kx ky kz` (the unit axis) and `theta`: the rotation vector is
/// `r = theta (kx, ky, kz)`.
#[must_use]
pub fn axis_angle_matrix() -> Rot3 {
    let theta = name("theta");
    rodrigues(&[sym("kx"), sym("ky"), sym("kz")], &TrigPoly::cos(theta), &TrigPoly::sin(theta))
}

/// The Hamilton product of quaternions `[w, x, y, z]`.
fn hamilton(a: &[TrigPoly; 4], b: &[TrigPoly; 4]) -> [TrigPoly; 4] {
    let [aw, ax, ay, az] = a;
    let [bw, bx, by, bz] = b;
    let t = |p: &TrigPoly, q: &TrigPoly| p * q;
    [
        &(&(&t(aw, bw) - &t(ax, bx)) - &t(ay, by)) - &t(az, bz),
        &(&(&t(aw, bx) + &t(ax, bw)) + &t(ay, bz)) - &t(az, by),
        &(&(&t(aw, by) - &t(ax, bz)) + &t(ay, bw)) + &t(az, bx),
        &(&(&t(aw, bz) + &t(ax, by)) - &t(ay, bx)) + &t(az, bw),
    ]
}

/// The matrix of `v -> q v q*` for any quaternion `q = [w, x, y, z]`, derived from Hamilton products: the
/// homogeneous form `[[w^2 + x^2 - y^2 - z^2, 2(xy - wz), ..], ..]`, which is `|q|^2` times a rotation.
#[must_use]
pub fn quaternion_matrix_homogeneous(q: &[TrigPoly; 4]) -> Rot3 {
    let conj = [q[0].clone(), -&q[1], -&q[2], -&q[3]];
    let columns: [[TrigPoly; 3]; 3] = std::array::from_fn(|j| {
        let v: [TrigPoly; 4] = std::array::from_fn(|i| if i == j + 1 { TrigPoly::one() } else { TrigPoly::zero() });
        let r = hamilton(&hamilton(q, &v), &conj);
        [r[1].clone(), r[2].clone(), r[3].clone()]
    });
    transpose(&columns)
}

/// The rotation matrix of a unit quaternion `q = [w, x, y, z]`: the homogeneous form plus `(1 - |q|^2) I`,
/// which is zero for a unit quaternion; this gives the usual `[[1 - 2(y^2 + z^2), 2(xy - wz), ..], ..]`.
#[must_use]
pub fn quaternion_matrix(q: &[TrigPoly; 4]) -> Rot3 {
    let norm2 = q.iter().fold(TrigPoly::zero(), |acc, x| &acc + &(x * x));
    let slack = &TrigPoly::one() - &norm2;
    let mut r = quaternion_matrix_homogeneous(q);
    for (i, row) in r.iter_mut().enumerate() {
        row[i] = &row[i] + &slack;
    }
    r
}

/// The quaternion symbols `qw qx qy qz`.
#[must_use]
pub fn quaternion_symbols() -> [TrigPoly; 4] {
    [sym("qw"), sym("qx"), sym("qy"), sym("qz")]
}

/// # Construction from rotations and elementary motions
impl Transform {
    /// `[R 0; 0 1]`.
    #[must_use]
    pub fn from_rotation(r: &Rot3) -> Transform {
        Transform { r: r.clone(), p: std::array::from_fn(|_| TrigPoly::zero()) }
    }
    /// `Trans` along `axis` by `d`.
    #[must_use]
    pub fn translation(axis: Axis, d: &TrigPoly) -> Transform {
        let mut t = Transform::identity();
        t.p[axis.index()] = d.clone();
        t
    }
    /// `Rot` about `axis` by `angle`.
    ///
    /// # Errors
    /// When the angle is outside what `cos`/`sin` can expand.
    pub fn rotation(axis: Axis, angle: &TrigPoly) -> Result<Transform, String> {
        Ok(Transform::from_rotation(&rotation(axis, angle)?))
    }
}

/// The homogeneous transform of one elementary motion of a chain.
///
/// # Errors
/// When its amount is outside the algebra (not a polynomial; a rotation angle that is not a whole combination).
pub fn elementary_transform(e: &Elementary) -> Result<Transform, String> {
    let amount = e.amount.to_trig()?;
    match e.motion {
        Motion::Rotation => Transform::rotation(e.axis, &amount),
        Motion::Translation => Ok(Transform::translation(e.axis, &amount)),
    }
}

/// About the fixed axes of {A}, or about the moving axes of {B}.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum AngleKind {
    /// Fixed angles: each rotation about an axis of the fixed frame {A}.
    Fixed,
    /// Euler angles: each rotation about an axis of the moving frame {B}, as the earlier rotations left it.
    Euler,
}

/// A three-angle convention: fixed or Euler angles, and the axes in the order the rotations are applied.
///
/// Angle names follow Craig's book: fixed X-Y-Z turns by `gamma` about X, `beta` about Y, `alpha` about Z and
/// is `R_Z(alpha) R_Y(beta) R_X(gamma)`; Euler Z-Y-X turns by `alpha` about Z, `beta` about the new Y, `gamma`
/// about the newest X and is the same product. In general the matrix is `R_f1(alpha) R_f2(beta) R_f3(gamma)`
/// with `f` the product's [`factors`](AngleConvention::factors): `alpha` always comes first in the product.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct AngleConvention {
    /// Fixed or Euler.
    pub kind: AngleKind,
    /// The axes in the order the rotations are applied.
    pub axes: [Axis; 3],
}

impl AngleConvention {
    /// The twelve orders (six Tait–Bryan `xyz`-like, six proper Euler `zxz`-like) of each kind: fixed first.
    #[must_use]
    pub fn all() -> Vec<AngleConvention> {
        let mut out = Vec::with_capacity(24);
        for kind in [AngleKind::Fixed, AngleKind::Euler] {
            for proper in [false, true] {
                for a in Axis::ALL {
                    for b in Axis::ALL {
                        if b == a {
                            continue;
                        }
                        let c = if proper { a } else { Axis::ALL[3 - a.index() - b.index()] };
                        out.push(AngleConvention { kind, axes: [a, b, c] });
                    }
                }
            }
        }
        out
    }
    /// `fixed-xyz`, `euler-zyz`.
    #[must_use]
    pub fn name(&self) -> String {
        let kind = if self.kind == AngleKind::Fixed { "fixed" } else { "euler" };
        let axes: String = self.axes.iter().map(|a| a.letter()).collect();
        format!("{kind}-{axes}")
    }
    /// The convention named `fixed-xyz` or `euler_zyx` (either separator).
    #[must_use]
    pub fn from_name(s: &str) -> Option<AngleConvention> {
        AngleConvention::all().into_iter().find(|c| c.name() == s.replace('_', "-"))
    }
    /// True for the proper Euler orders, whose first and last axes agree (`zyz`).
    #[must_use]
    pub fn is_proper(&self) -> bool {
        self.axes[0] == self.axes[2]
    }
    /// The angle names in the order the rotations are applied: fixed `[gamma, beta, alpha]`, Euler
    /// `[alpha, beta, gamma]` (the lecture's `R_XYZ(gamma, beta, alpha)`).
    #[must_use]
    pub fn angle_names(&self) -> [Name; 3] {
        let [a, b, g] = product_names();
        match self.kind {
            AngleKind::Fixed => [g, b, a],
            AngleKind::Euler => [a, b, g],
        }
    }
    /// The factors of the product `R = R_f1(alpha) R_f2(beta) R_f3(gamma)`, left to right.
    #[must_use]
    pub fn factors(&self) -> [(Axis, Name); 3] {
        let [a, b, g] = product_names();
        let axes = match self.kind {
            AngleKind::Fixed => [self.axes[2], self.axes[1], self.axes[0]],
            AngleKind::Euler => self.axes,
        };
        [(axes[0], a), (axes[1], b), (axes[2], g)]
    }
    /// `Rz(alpha)*Ry(beta)*Rx(gamma)`.
    #[must_use]
    pub fn product_text(&self) -> String {
        let parts: Vec<String> = self.factors().iter().map(|(axis, n)| format!("R{}({n})", axis.letter())).collect();
        parts.join("*")
    }
    /// One line saying what the convention does.
    #[must_use]
    pub fn description(&self) -> String {
        let axes: Vec<String> = self.axes.iter().map(|a| a.letter().to_ascii_uppercase().to_string()).collect();
        let names = self.angle_names();
        let steps: Vec<String> = (0..3)
            .map(|i| {
                let new = if self.kind == AngleKind::Euler && i > 0 { "the new " } else { "" };
                format!("{} about {new}{}", names[i], axes[i])
            })
            .collect();
        let (kind, frame) = match self.kind {
            AngleKind::Fixed => ("fixed angles", "each about an axis of the fixed frame {A}"),
            AngleKind::Euler => ("Euler angles", "each about an axis of the moving frame {B}"),
        };
        let rpy = if self.name() == "fixed-xyz" { " (roll, pitch, yaw)" } else { "" };
        format!("{kind} {}{rpy}: {}, {frame}", axes.join("-"), steps.join(", then "))
    }
    /// The matrix for the angles `names` (in application order), derived from the definition.
    ///
    /// # Errors
    /// When an angle is outside what `cos`/`sin` can expand.
    pub fn matrix_of(&self, angles: &[TrigPoly; 3]) -> Result<Rot3, String> {
        let mut r = identity();
        for (axis, angle) in self.axes.iter().zip(angles) {
            let (c, s) = TrigPoly::cos_sin_of(angle)?;
            r = match self.kind {
                // about the fixed axis: the new rotation acts on everything so far
                AngleKind::Fixed => mul(&axis_rotation(*axis, &c, &s), &r),
                // about the moving axis, which the rotations so far have carried to column `axis` of R
                AngleKind::Euler => mul(&rodrigues(&column(&r, axis.index()), &c, &s), &r),
            };
        }
        Ok(r)
    }
    /// The matrix in the symbols `alpha beta gamma`.
    #[must_use]
    pub fn matrix(&self) -> Rot3 {
        let angles = self.angle_names().map(TrigPoly::sym);
        self.matrix_of(&angles).expect("single angles always expand")
    }
}

/// `[alpha, beta, gamma]`: the names of the product's three angles, left to right.
#[must_use]
pub fn product_names() -> [Name; 3] {
    [name("alpha"), name("beta"), name("gamma")]
}

/// `R_f1(a1) R_f2(a2) R_f3(a3)` for the product's factors.
///
/// # Errors
/// When an angle is outside what `cos`/`sin` can expand.
pub fn product(axes: [Axis; 3], angles: &[TrigPoly; 3]) -> Result<Rot3, String> {
    let mut r = identity();
    for (axis, angle) in axes.iter().zip(angles) {
        r = mul(&r, &rotation(*axis, angle)?);
    }
    Ok(r)
}

/// Everything `kingen rotation NAME` can print.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NamedRotation {
    /// `R_axis(theta)`.
    Elementary(Axis),
    /// Fixed or Euler angles of some order.
    Angles(AngleConvention),
    /// The axis-angle (rotation vector) matrix.
    AxisAngle,
    /// The matrix of a unit quaternion.
    Quaternion,
}

impl NamedRotation {
    /// Every name, in the order `--list` shows them, with a one-line description; aliases come after.
    #[must_use]
    pub fn list() -> Vec<(String, String)> {
        let mut out =
            vec![("rpy".to_string(), "fixed angles X-Y-Z (roll, pitch, yaw), the same as fixed-xyz".to_string())];
        for c in AngleConvention::all() {
            out.push((c.name(), c.description()));
        }
        out.push(("axis-angle".into(), "the rotation by theta about the unit axis (kx, ky, kz), Rodrigues' formula; also `rodrigues`, `rotation-vector`".into()));
        out.push(("quaternion".into(), "the rotation of the unit quaternion (qw, qx, qy, qz)".into()));
        for a in Axis::ALL {
            out.push((
                format!("r{}", a.letter()),
                format!("the elementary rotation about {} by theta", a.letter().to_ascii_uppercase()),
            ));
        }
        out
    }
    /// The rotation called `name` (see [`NamedRotation::list`]).
    #[must_use]
    pub fn from_name(name: &str) -> Option<NamedRotation> {
        match name {
            "rpy" | "roll-pitch-yaw" => AngleConvention::from_name("fixed-xyz").map(NamedRotation::Angles),
            "axis-angle" | "rodrigues" | "rotation-vector" => Some(NamedRotation::AxisAngle),
            "quaternion" | "unit-quaternion" => Some(NamedRotation::Quaternion),
            "rx" => Some(NamedRotation::Elementary(Axis::X)),
            "ry" => Some(NamedRotation::Elementary(Axis::Y)),
            "rz" => Some(NamedRotation::Elementary(Axis::Z)),
            other => AngleConvention::from_name(other).map(NamedRotation::Angles),
        }
    }
    /// The matrix, derived.
    #[must_use]
    pub fn matrix(&self) -> Rot3 {
        match self {
            NamedRotation::Elementary(a) => rotation(*a, &sym("theta")).expect("a single angle"),
            NamedRotation::Angles(c) => c.matrix(),
            NamedRotation::AxisAngle => axis_angle_matrix(),
            NamedRotation::Quaternion => quaternion_matrix(&quaternion_symbols()),
        }
    }
}

fn scalars<const N: usize>(name: &str, args: &[Value], what: &str) -> Result<[TrigPoly; N], String> {
    if args.len() != N {
        return Err(format!("{name} takes {N} argument(s) ({what}), got {}", args.len()));
    }
    let mut out: [TrigPoly; N] = std::array::from_fn(|_| TrigPoly::zero());
    for (slot, a) in out.iter_mut().zip(args) {
        *slot = a.as_scalar().ok_or_else(|| format!("{name} takes scalars ({what}), got {}", a.describe()))?.clone();
    }
    Ok(out)
}

fn rot3(r: &Rot3) -> Value {
    Value::Matrix(Matrix::from_rows(r))
}

fn transform4(t: &Transform) -> Value {
    Value::Matrix(Matrix::from_rows(&std::array::from_fn::<[TrigPoly; 4], 4, _>(|i| {
        std::array::from_fn(|j| t.entry(i, j))
    })))
}

/// The matrix functions of `kingen check`: `Rx(t) Ry(t) Rz(t)` (also `Rotx ..`, 3x3), `Tx(d) Ty(d) Tz(d)`
/// (also `Transx ..`) and `Trans(u, v, w)` (4x4), `fixed_xyz(gamma, beta, alpha)` .. `euler_zyz(alpha, beta,
/// gamma)` with the angles in the order the rotations are applied (also `rpy(gamma, beta, alpha)`),
/// `rodrigues(kx, ky, kz, theta)` (also `axis_angle`), `quat(w, x, y, z)` (the unit-quaternion form).
/// `None` for any other name.
#[must_use]
pub fn check_function(name: &str, args: &[Value]) -> Option<Result<Value, String>> {
    if let Some((motion, axis)) = crate::robot::elementary_motion(name) {
        return Some(scalars::<1>(name, args, "an amount").and_then(|[x]| match motion {
            Motion::Rotation => rotation(axis, &x).map(|r| rot3(&r)),
            Motion::Translation => Ok(transform4(&Transform::translation(axis, &x))),
        }));
    }
    let r = match name {
        "Trans" => scalars::<3>(name, args, "u, v, w").map(|p| {
            let mut t = Transform::identity();
            t.p = p;
            transform4(&t)
        }),
        "rodrigues" | "axis_angle" => scalars::<4>(name, args, "kx, ky, kz, theta").and_then(|[kx, ky, kz, theta]| {
            let (c, s) = TrigPoly::cos_sin_of(&theta)?;
            Ok(rot3(&rodrigues(&[kx, ky, kz], &c, &s)))
        }),
        "quat" | "quaternion" => scalars::<4>(name, args, "w, x, y, z").map(|q| rot3(&quaternion_matrix(&q))),
        _ => {
            let convention =
                if name == "rpy" { AngleConvention::from_name("fixed-xyz") } else { AngleConvention::from_name(name) };
            let c = convention?;
            scalars::<3>(name, args, "the angles in the order the rotations are applied")
                .and_then(|a| c.matrix_of(&a))
                .map(|r| rot3(&r))
        }
    };
    Some(r)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sym::parse;

    fn poly(s: &str) -> TrigPoly {
        parse(s).unwrap().to_trig().unwrap()
    }

    #[test]
    fn elementary_rotations_are_the_lectures() {
        let rz = rotation(Axis::Z, &sym("psi")).unwrap();
        let expected = [["cos(psi)", "-sin(psi)", "0"], ["sin(psi)", "cos(psi)", "0"], ["0", "0", "1"]];
        assert_eq!(rz, expected.map(|r| r.map(poly)));
        let ry = rotation(Axis::Y, &sym("phi")).unwrap();
        let expected = [["cos(phi)", "0", "sin(phi)"], ["0", "1", "0"], ["-sin(phi)", "0", "cos(phi)"]];
        assert_eq!(ry, expected.map(|r| r.map(poly)));
    }

    #[test]
    fn twenty_four_conventions_derived_from_their_definitions() {
        let all = AngleConvention::all();
        assert_eq!(all.len(), 24);
        for c in &all {
            let r = c.matrix();
            // the definition (fixed: premultiply; Euler: Rodrigues about the moving axis) gives the product
            let names = product_names().map(TrigPoly::sym);
            let axes = c.factors().map(|(a, _)| a);
            assert_eq!(r, product(axes, &names).unwrap(), "{}", c.name());
            assert_eq!(mul(&r, &transpose(&r)), identity(), "{} is orthonormal", c.name());
            assert_eq!(AngleConvention::from_name(&c.name()), Some(*c));
        }
    }

    #[test]
    fn fixed_angles_equal_euler_angles_in_the_opposite_order() {
        for c in AngleConvention::all().into_iter().filter(|c| c.kind == AngleKind::Fixed) {
            let mut reversed = c.axes;
            reversed.reverse();
            let euler = AngleConvention { kind: AngleKind::Euler, axes: reversed };
            let [g, b, a] = c.angle_names().map(TrigPoly::sym);
            assert_eq!(c.matrix_of(&[g.clone(), b.clone(), a.clone()]), euler.matrix_of(&[a, b, g]), "{}", c.name());
        }
    }

    #[test]
    fn rodrigues_and_quaternions() {
        // about a coordinate axis Rodrigues is the elementary rotation
        let t = name("theta");
        let (c, s) = (TrigPoly::cos(t), TrigPoly::sin(t));
        let ez = [TrigPoly::zero(), TrigPoly::zero(), TrigPoly::one()];
        assert_eq!(rodrigues(&ez, &c, &s), axis_rotation(Axis::Z, &c, &s));
        // a unit axis written with angles u, v makes the matrix exactly orthonormal
        let (u, v) = (name("u"), name("v"));
        let k = [&TrigPoly::cos(u) * &TrigPoly::cos(v), &TrigPoly::sin(u) * &TrigPoly::cos(v), TrigPoly::sin(v)];
        let r = rodrigues(&k, &c, &s);
        assert_eq!(mul(&r, &transpose(&r)), identity());
        assert_eq!(apply(&r, &k), k, "the axis is fixed");
        // the quaternion (cos t, sin t k) has the matrix of Rodrigues by 2t
        let q = [TrigPoly::cos(t), &TrigPoly::sin(t) * &k[0], &TrigPoly::sin(t) * &k[1], &TrigPoly::sin(t) * &k[2]];
        let two_t = TrigPoly::sym(t).scale(&crate::sym::Q::from(2));
        let (c2, s2) = TrigPoly::cos_sin_of(&two_t).unwrap();
        assert_eq!(quaternion_matrix(&q), rodrigues(&k, &c2, &s2));
        assert_eq!(quaternion_matrix_homogeneous(&q), quaternion_matrix(&q), "equal for a unit quaternion");
        let unit = quaternion_matrix(&quaternion_symbols());
        assert_eq!(unit[0][0], poly("1 - 2*qy^2 - 2*qz^2"));
        assert_eq!(unit[0][1], poly("2*(qx*qy - qw*qz)"));
        assert_eq!(unit[2][1], poly("2*(qy*qz + qw*qx)"));
    }

    #[test]
    fn names_and_check_functions() {
        for (n, _) in NamedRotation::list() {
            assert!(NamedRotation::from_name(&n).is_some(), "{n}");
        }
        assert_eq!(NamedRotation::from_name("rpy"), NamedRotation::from_name("fixed-xyz"));
        assert!(NamedRotation::from_name("fixed-xxy").is_none());
        let s = |e: &str| Value::Scalar(poly(e));
        assert_eq!(check_function("Rotz", &[s("a")]), check_function("Rz", &[s("a")]));
        assert!(check_function("Rz", &[s("a"), s("b")]).unwrap().is_err());
        assert!(check_function("nope", &[]).is_none());
        let Some(Ok(Value::Matrix(t))) = check_function("Tz", &[s("d")]) else { panic!() };
        assert_eq!((t.rows(), t.get(2, 3).clone()), (4, poly("d")));
    }
}
