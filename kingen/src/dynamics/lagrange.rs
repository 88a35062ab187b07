//! The Lagrangian derivation: `M(q)` from the link Jacobians, `C(q, qd)` from the Christoffel symbols of `M`,
//! `G(q)` from the potential energy. Every entry is an exact canonical polynomial.

use super::friction::coulomb_torque;
use super::model::{model, Model};
use super::vec3::{self, V3};
use super::{qd, qdd};
use crate::kinematics::DeriveError;
use crate::robot::{JointKind, Robot};
use crate::sym::{Expr, Name, TrigPoly, Q};

/// `tau = M(q) qdd + C(q, qd) qd + G(q)`, derived by Lagrange's equations.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Lagrange {
    /// The mass matrix `M(q)` (symmetric, `n x n`).
    pub mass: Vec<Vec<TrigPoly>>,
    /// The Coriolis/centrifugal matrix `C(q, qd)` of the Christoffel symbols of the first kind,
    /// `C_kj = sum_i 1/2 (dM_kj/dq_i + dM_ki/dq_j - dM_ij/dq_k) qd_i`; with it `Mdot - 2C` is skew-symmetric.
    pub coriolis_matrix: Vec<Vec<TrigPoly>>,
    /// The velocity term `V = C(q, qd) qd`.
    pub coriolis: Vec<TrigPoly>,
    /// The gravity term `G(q) = dP/dq`, `P` the potential energy.
    pub gravity: Vec<TrigPoly>,
    /// The drives' viscous friction `G^2 B qd` (zero for a rigid arm; the motors' inertia is in `mass`).
    pub viscous: Vec<TrigPoly>,
    /// The drives' Coulomb friction, which steps with the sign of each rate (`None` where a joint has none); an
    /// expression in `qd_i` (see [`super::friction_torques`]), written beside the polynomial closed forms.
    pub coulomb: Vec<Option<Expr>>,
}

impl Lagrange {
    /// The joint torques (forces, for a prismatic joint) `M qdd + C qd + G` plus the viscous friction; the
    /// Coulomb friction, not a polynomial, is [`Lagrange::coulomb`].
    #[must_use]
    pub fn torque(&self) -> Vec<TrigPoly> {
        let n = self.mass.len();
        (0..n)
            .map(|k| {
                let mut t = &(&self.coriolis[k] + &self.gravity[k]) + &self.viscous[k];
                for j in 0..n {
                    t = t + &self.mass[k][j] * &TrigPoly::sym(qdd(j + 1));
                }
                t
            })
            .collect()
    }

    /// The time derivative `Mdot = sum_i dM/dq_i qd_i`.
    #[must_use]
    pub fn mass_dot(&self) -> Vec<Vec<TrigPoly>> {
        let n = self.mass.len();
        let mut out = vec![vec![TrigPoly::zero(); n]; n];
        for i in 0..n {
            let rate = TrigPoly::sym(qd(i + 1));
            for (row, m_row) in out.iter_mut().zip(&self.mass) {
                for (o, m) in row.iter_mut().zip(m_row) {
                    *o = &*o + &(&m.diff(Name::joint(i + 1)) * &rate);
                }
            }
        }
        out
    }
}

/// Derives `M`, `C`, `C qd` and `G` of the arm.
///
/// # Errors
/// When a kinematic or inertial parameter is not a polynomial.
///
/// # Example
/// ```
/// use kingen::dynamics::lagrange;
/// use kingen::robot::builtin;
/// use kingen::sym::parse;
/// let eom = lagrange(&builtin("planar2r-dyn").unwrap()).unwrap();
/// let m22 = parse("m2*lc2^2 + I2").unwrap().to_trig().unwrap();
/// assert_eq!(eom.mass[1][1], m22);
/// ```
pub fn lagrange(robot: &Robot) -> Result<Lagrange, DeriveError> {
    let model = model(robot)?;
    let mass = mass_matrix(&model);
    let coriolis_matrix = christoffel(&mass);
    let n = mass.len();
    let coriolis = (0..n)
        .map(|k| (0..n).fold(TrigPoly::zero(), |acc, j| acc + &coriolis_matrix[k][j] * &TrigPoly::sym(qd(j + 1))))
        .collect();
    let gravity = gravity(&model);
    let viscous = model.bodies.iter().enumerate().map(|(i, b)| &b.drive.viscous * &TrigPoly::sym(qd(i + 1))).collect();
    let coulomb =
        model.bodies.iter().enumerate().map(|(i, b)| b.drive.coulomb.as_ref().map(|c| coulomb_torque(c, i))).collect();
    Ok(Lagrange { mass, coriolis_matrix, coriolis, gravity, viscous, coulomb })
}

/// `M = sum_i m_i Jv_i^T Jv_i + Jw_i^T I_i Jw_i`, each link's Jacobians taken in its own frame, where the link's
/// inertia tensor is constant and every joint axis depends only on the joints in between.
fn mass_matrix(model: &Model) -> Vec<Vec<TrigPoly>> {
    let n = model.bodies.len();
    let mut m = vec![vec![TrigPoly::zero(); n]; n];
    // (axis, point on it) of joints 1..=i in frame i, carried from frame to frame
    let mut axes: Vec<(V3, V3)> = Vec::with_capacity(n);
    for (i, body) in model.bodies.iter().enumerate() {
        for (w, r) in &mut axes {
            *w = vec3::mul_t(&body.rot, w);
            *r = vec3::mul_t(&body.rot, &vec3::sub(r, &body.pos));
        }
        axes.push((body.axis.clone(), body.point.clone()));
        if body.mass.is_zero() && body.inertia.iter().flatten().all(TrigPoly::is_zero) {
            continue;
        }
        let kinds: Vec<JointKind> = model.bodies[..=i].iter().map(|b| b.kind).collect();
        let linear: Vec<V3> = axes
            .iter()
            .zip(&kinds)
            .map(|((w, r), kind)| match kind {
                JointKind::Revolute => vec3::cross(w, &vec3::sub(&body.com, r)),
                JointKind::Prismatic => w.clone(),
            })
            .collect();
        let angular: Vec<Option<&V3>> =
            axes.iter().zip(&kinds).map(|((w, _), kind)| (*kind == JointKind::Revolute).then_some(w)).collect();
        let inertia_times: Vec<Option<V3>> = angular.iter().map(|w| w.map(|w| vec3::mul(&body.inertia, w))).collect();
        // every entry, both triangles: that M comes out symmetric is a check of the derivation, not an assumption
        for j in 0..=i {
            for k in 0..=i {
                let mut e = &body.mass * &vec3::dot(&linear[j], &linear[k]);
                if let (Some(wj), Some(iwk)) = (angular[j], &inertia_times[k]) {
                    e = e + vec3::dot(wj, iwk);
                }
                m[j][k] = &m[j][k] + &e;
            }
        }
    }
    // each rotor turns with its own joint alone: kinetic energy 1/2 G^2 Jm qd_i^2
    for (i, body) in model.bodies.iter().enumerate() {
        m[i][i] = &m[i][i] + &body.drive.armature;
    }
    m
}

/// `C_kj = 1/2 sum_i (D_i[k][j] + D_j[k][i] - D_k[i][j]) qd_i` with `D_i = dM/dq_i`.
#[allow(clippy::needless_range_loop)] // the indices are the formula's
fn christoffel(m: &[Vec<TrigPoly>]) -> Vec<Vec<TrigPoly>> {
    let n = m.len();
    // d[i][k][j] = dM_kj / dq_i
    let d: Vec<Vec<Vec<TrigPoly>>> = (0..n)
        .map(|i| {
            let q = Name::joint(i + 1);
            let mut di = vec![vec![TrigPoly::zero(); n]; n];
            for (row, m_row) in di.iter_mut().zip(m) {
                for (d, entry) in row.iter_mut().zip(m_row) {
                    *d = entry.diff(q);
                }
            }
            di
        })
        .collect();
    let half = Q::new(1, 2);
    (0..n)
        .map(|k| {
            (0..n)
                .map(|j| {
                    let mut c = TrigPoly::zero();
                    for i in 0..n {
                        let symbol = &d[i][k][j] + &d[j][k][i];
                        let symbol = &symbol - &d[k][i][j];
                        if !symbol.is_zero() {
                            c = c + &symbol * &TrigPoly::sym(qd(i + 1));
                        }
                    }
                    c.scale(&half)
                })
                .collect()
        })
        .collect()
}

/// `G = dP/dq` with `P = -sum_i m_i g . c_i(q)`, `c_i` the centre of mass of link `i` in world coordinates.
fn gravity(model: &Model) -> Vec<TrigPoly> {
    let mut potential = TrigPoly::zero();
    for (body, frame) in model.bodies.iter().zip(&model.fk.frames) {
        if body.mass.is_zero() {
            continue;
        }
        let centre = vec3::add(&frame.p, &vec3::mul(&frame.r, &body.com));
        potential = potential - &body.mass * &vec3::dot(&model.gravity, &centre);
    }
    (1..=model.bodies.len()).map(|k| potential.diff(Name::joint(k))).collect()
}
