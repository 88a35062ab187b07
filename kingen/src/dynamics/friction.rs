//! The joints' drives in the equations of motion: the reflected rotor inertia `G^2 Jm` on `M`'s diagonal, and the
//! friction `F(qd) = G^2 B qd + |G| Tc(qd)` beside `C qd` and `G` (see [`crate::robot::Drive`] for the
//! conventions). The viscous part is a polynomial like the rest; the Coulomb part steps with the sign of the
//! rate, so it is an expression of branch-free steps, added to the programs' torques and written apart in the
//! closed forms.

use super::qd;
use crate::kinematics::DeriveError;
use crate::robot::Robot;
use crate::sym::{Expr, Func, TrigPoly};

/// What joint `i`'s drive adds, joint side.
#[derive(Clone, Debug, Default)]
pub(crate) struct JointDrive {
    /// `G^2 Jm`, on `M_ii`.
    pub armature: TrigPoly,
    /// `G^2 B`, the coefficient of `qd_i`.
    pub viscous: TrigPoly,
    /// `[|G| Tc+, |G| Tc-]`, when not both zero.
    pub coulomb: Option<[Expr; 2]>,
}

/// Reads joint `i`'s drive (0-based); zero for a joint without one.
///
/// # Errors
/// When a drive value is not a polynomial of the parameters.
pub(crate) fn joint_drive(robot: &Robot, i: usize) -> Result<JointDrive, DeriveError> {
    let Some(d) = robot.drive(i) else { return Ok(JointDrive::default()) };
    let n = i + 1;
    let poly = |e: &Expr, what: &str| e.to_trig().map_err(|m| DeriveError::at(n, what, m));
    let coulomb = d.joint_coulomb();
    let coulomb = (!coulomb.iter().all(Expr::is_zero)).then_some(coulomb);
    Ok(JointDrive {
        armature: poly(&d.reflected_inertia(), "motor inertia")?,
        viscous: poly(&d.joint_viscous(), "viscous friction")?,
        coulomb,
    })
}

/// The Coulomb torque of joint `i` (0-based) at its rate `qd_i`: `Tc+ [qd > 0] + Tc- [qd < 0]`, each bracket a
/// branch-free step (`gt`), so zero at rest.
pub(crate) fn coulomb_torque(coulomb: &[Expr; 2], i: usize) -> Expr {
    let rate = Expr::Sym(qd(i + 1));
    let [plus, minus] = coulomb;
    let step = |a: Expr, b: Expr| Expr::call(Func::Gt, vec![a, b]);
    Expr::add(vec![
        Expr::mul(vec![plus.clone(), step(rate.clone(), Expr::int(0))]),
        Expr::mul(vec![minus.clone(), step(Expr::int(0), rate)]),
    ])
}

/// The friction `F_i(qd)` of every joint as expressions (zero where a joint has no drive): the `friction`
/// kernel's outputs.
#[must_use]
pub fn friction_torques(robot: &Robot) -> Vec<Expr> {
    (0..robot.dof())
        .map(|i| match robot.drive(i) {
            None => Expr::int(0),
            Some(d) => {
                let coulomb = d.joint_coulomb();
                let coulomb =
                    if coulomb.iter().all(Expr::is_zero) { Expr::int(0) } else { coulomb_torque(&coulomb, i) };
                Expr::add(vec![Expr::mul(vec![d.joint_viscous(), Expr::Sym(qd(i + 1))]), coulomb])
            }
        })
        .collect()
}
