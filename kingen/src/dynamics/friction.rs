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

/// The Coulomb torque of joint `i` (0-based) as a program computes it: `Tc+` where `qd > 0`, else `Tc-` where
/// `qd < 0`, else 0. Two choices instead of the steps' two products and sum: the value of
/// [`coulomb_torque`] at every rate, for three operations fewer.
pub(crate) fn coulomb_choice(coulomb: &[Expr; 2], i: usize) -> Expr {
    let rate = Expr::Sym(qd(i + 1));
    let [plus, minus] = coulomb.clone();
    let choose = |flag: Expr, a: Expr, b: Expr| Expr::call(Func::Select, vec![flag, a, b]);
    let below = choose(Expr::call(Func::Gt, vec![Expr::int(0), rate.clone()]), minus, Expr::int(0));
    choose(Expr::call(Func::Gt, vec![rate, Expr::int(0)]), plus, below)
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sym::{parse, OpCount};

    #[test]
    fn the_choices_are_the_steps_at_every_rate_for_fewer_operations() {
        let coulomb = [parse("0.3").unwrap(), parse("-0.8*g").unwrap()];
        let (steps, choice) = (coulomb_torque(&coulomb, 0), coulomb_choice(&coulomb, 0));
        for rate in [2.5, 1e-300, 0.0, -0.0, -1e-300, -4.0] {
            let v = |n: crate::sym::Name| match n.as_str() {
                "qd1" => Some(rate),
                "g" => Some(1.5),
                _ => None,
            };
            assert_eq!(steps.eval(&v, &[]).unwrap(), choice.eval(&v, &[]).unwrap(), "at qd1 = {rate}");
        }
        let ops = |e: &Expr| OpCount::of(e).arithmetic();
        assert!(ops(&choice) + 3 <= ops(&steps), "{} against {}", ops(&choice), ops(&steps));
        // the text form reads back
        assert_eq!(parse(&crate::sym::text(&choice)).unwrap().eval(&|_| Some(-1.0), &[]).unwrap(), 0.8);
    }
}
