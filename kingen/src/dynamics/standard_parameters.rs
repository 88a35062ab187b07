//! The standard inertial parameters of a moving body (Khalil & Dombre; Atkeson, An and Hollerbach): the ten
//! numbers in which the dynamics is linear,
//!
//! `XX XY XZ YY YZ ZZ` (the inertia tensor about the origin of the body's frame, in that frame),
//! `MX MY MZ` (the first moment `m c`, `c` the centre of mass in that frame) and `M` (the mass),
//!
//! named `XX1 .. M1` for body 1. The robot file gives each body's mass, centre of mass and inertia about the
//! centre of mass ([`Inertial`]); the two are related by the parallel-axis theorem
//! `I_O = I_C + m (|c|^2 1 - c c^T)`.

use crate::robot::{Inertial, Robot};
use crate::sym::{Expr, Name, TrigPoly};

/// The ten standard parameters of one body, in the order of [`PARAMETER_KINDS`].
pub type StandardParameters = [TrigPoly; 10];

/// The names of the ten parameters without the body's number, in their order.
pub const PARAMETER_KINDS: [&str; 10] = ["XX", "XY", "XZ", "YY", "YZ", "ZZ", "MX", "MY", "MZ", "M"];

/// The number of standard parameters per body.
pub const PER_BODY: usize = PARAMETER_KINDS.len();

/// The name of parameter `kind` (an index into [`PARAMETER_KINDS`]) of body `body` (1-based): `ZZ2`, `M3`.
#[must_use]
pub fn parameter_name(kind: usize, body: usize) -> Name {
    Name::raw(&format!("{}{body}", PARAMETER_KINDS[kind]))
}

/// Every parameter's name, body by body: `XX1 .. M1, XX2 .. Mn` (the columns of the regressor).
#[must_use]
pub fn parameter_names(dof: usize) -> Vec<Name> {
    (1..=dof).flat_map(|b| (0..PER_BODY).map(move |k| parameter_name(k, b))).collect()
}

fn poly(e: &Expr, what: &str) -> Result<TrigPoly, String> {
    e.to_trig().map_err(|m| format!("{what}: {m}"))
}

/// The standard parameters of a body from its mass, centre of mass and inertia about the centre of mass.
///
/// # Errors
/// When a value is not a polynomial (a division or a `sqrt` of parameters).
pub fn from_inertial(data: &Inertial) -> Result<StandardParameters, String> {
    let m = poly(&data.mass, "mass")?;
    let mut c: [TrigPoly; 3] = Default::default();
    for (k, e) in data.com.iter().enumerate() {
        c[k] = poly(e, &format!("com[{}]", k + 1))?;
    }
    let mut t: [TrigPoly; 6] = Default::default();
    for (k, e) in data.inertia.iter().enumerate() {
        t[k] = poly(e, &format!("inertia[{}]", k + 1))?;
    }
    // the robot file's order: [Ixx, Iyy, Izz, Ixy, Iyz, Ixz]
    let [ixx, iyy, izz, ixy, iyz, ixz] = t;
    let [x, y, z] = c;
    let sq = |a: &TrigPoly| a * a;
    let shift_diag = |a: &TrigPoly, b: &TrigPoly| &m * &(&sq(a) + &sq(b));
    let shift_off = |a: &TrigPoly, b: &TrigPoly| &(&m * a) * b;
    Ok([
        &ixx + &shift_diag(&y, &z),
        &ixy - &shift_off(&x, &y),
        &ixz - &shift_off(&x, &z),
        &iyy + &shift_diag(&x, &z),
        &iyz - &shift_off(&y, &z),
        &izz + &shift_diag(&x, &y),
        &m * &x,
        &m * &y,
        &m * &z,
        m,
    ])
}

/// The mass, centre of mass and inertia about the centre of mass of a body given by its standard parameters
/// (`c = MS / M`, `I_C = I_O - (|MS|^2 1 - MS MS^T) / M`); a massless body has its centre of mass at the origin.
///
/// # Errors
/// When the mass is zero but the first moment is not (no body has that).
pub fn to_inertial(p: &StandardParameters) -> Result<Inertial, String> {
    let e = |t: &TrigPoly| crate::sym::present(t);
    let [xx, xy, xz, yy, yz, zz, mx, my, mz, m] = p;
    if m.is_zero() {
        if !(mx.is_zero() && my.is_zero() && mz.is_zero()) {
            return Err("a body of zero mass cannot have a non-zero first moment (MX, MY, MZ)".into());
        }
        return Ok(Inertial {
            mass: Expr::int(0),
            com: [Expr::int(0), Expr::int(0), Expr::int(0)],
            inertia: [e(xx), e(yy), e(zz), e(xy), e(yz), e(xz)],
        });
    }
    let over_m = |t: TrigPoly| match m.as_constant() {
        // a numeric mass divides exactly in the algebra
        Some(k) => e(&t.scale(&(crate::sym::Q::one() / k))),
        None => Expr::div(e(&t), e(m)),
    };
    let sq = |a: &TrigPoly| a * a;
    Ok(Inertial {
        mass: e(m),
        com: [over_m(mx.clone()), over_m(my.clone()), over_m(mz.clone())],
        inertia: [
            Expr::sub(e(xx), over_m(&sq(my) + &sq(mz))),
            Expr::sub(e(yy), over_m(&sq(mx) + &sq(mz))),
            Expr::sub(e(zz), over_m(&sq(mx) + &sq(my))),
            Expr::add(vec![e(xy), over_m(mx * my)]),
            Expr::add(vec![e(yz), over_m(my * mz)]),
            Expr::add(vec![e(xz), over_m(mx * mz)]),
        ],
    })
}

/// The standard parameters of every moving body of the robot, base to tip (zero for a body without data).
///
/// # Errors
/// When an inertial value is not a polynomial; the message names the joint.
pub fn standard_parameters(robot: &Robot) -> Result<Vec<StandardParameters>, String> {
    (0..robot.dof())
        .map(|i| match robot.inertial(i) {
            None => Ok(Default::default()),
            Some(data) => from_inertial(data).map_err(|m| format!("joint {}, {m}", i + 1)),
        })
        .collect()
}

/// The same body with symbolic standard parameters `XX{b} .. M{b}`.
#[must_use]
pub fn symbolic(body: usize) -> StandardParameters {
    std::array::from_fn(|k| TrigPoly::sym(parameter_name(k, body)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sym::parse;

    fn inertial(mass: &str, com: [&str; 3], inertia: [&str; 6]) -> Inertial {
        let p = |s: &str| parse(s).unwrap();
        Inertial { mass: p(mass), com: com.map(p), inertia: inertia.map(p) }
    }

    #[test]
    fn a_point_mass_off_the_origin_has_the_parallel_axis_inertia() {
        let s = from_inertial(&inertial("m", ["a", "0", "0"], ["0", "0", "0", "0", "0", "0"])).unwrap();
        let p = |s: &str| parse(s).unwrap().to_trig().unwrap();
        assert_eq!(s[0], TrigPoly::zero()); // XX
        assert_eq!(s[3], p("m*a^2")); // YY
        assert_eq!(s[5], p("m*a^2")); // ZZ
        assert_eq!(s[6], p("m*a")); // MX
        assert_eq!(s[9], p("m"));
    }

    #[test]
    fn converting_there_and_back_gives_the_same_body() {
        let body = inertial("2", ["0.1", "-0.3", "0.25"], ["0.5", "0.4", "0.3", "0.01", "-0.02", "0.03"]);
        let s = from_inertial(&body).unwrap();
        let back = to_inertial(&s).unwrap();
        let same = |a: &Expr, b: &Expr| assert_eq!(a.to_trig().unwrap(), b.to_trig().unwrap());
        same(&back.mass, &body.mass);
        for k in 0..3 {
            same(&back.com[k], &body.com[k]);
        }
        for k in 0..6 {
            same(&back.inertia[k], &body.inertia[k]);
        }
        assert_eq!(from_inertial(&back).unwrap(), s);
    }

    #[test]
    fn a_massless_body_with_a_first_moment_is_refused() {
        let mut s = symbolic(1).map(|_| TrigPoly::zero());
        s[6] = TrigPoly::int(1);
        assert!(to_inertial(&s).unwrap_err().contains("zero mass"));
    }
}
