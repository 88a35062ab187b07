//! The drives' parameters in the regressor: per joint with a drive, the reflected rotor inertia `Ia = G^2 Jm`,
//! the viscous coefficient `Fv = G^2 B` and the Coulomb torques `Fcp = |G| Tc+`, `Fcn = |G| Tc-` (joint side, the
//! conventions of [`crate::robot::Drive`]), each a column after the `10 n` inertial ones: row `i` of joint `i`'s
//! columns is `qdd_i`, `qd_i`, `[qd_i > 0]` and `[qd_i < 0]`.
//!
//! The two steps are symbols of their own in the columns ([`rate_step`]), so the columns stay polynomials (exact
//! equality, exact elimination: a step is a variable of the motion like a rate); the program replaces them by
//! branch-free steps of the rate ([`with_rate_steps`]).

use super::{qd, qdd};
use crate::robot::Robot;
use crate::sym::{Expr, Func, Name, Program, TrigPoly};

/// The drive parameters' kinds, in their column order per joint.
pub const DRIVE_KINDS: [&str; 4] = ["Ia", "Fv", "Fcp", "Fcn"];

/// The symbol of `[qd_i > 0]` (`positive`) or `[qd_i < 0]` for joint `i` (1-based), in the regressor's columns:
/// spelt so that no robot file can name it.
#[must_use]
pub fn rate_step(i: usize, positive: bool) -> Name {
    Name::raw(&if positive { format!("[qd{i}>0]") } else { format!("[qd{i}<0]") })
}

/// The joint whose rate step `n` is ([`rate_step`]), with the step's sign.
#[must_use]
pub fn rate_step_of(n: Name) -> Option<(usize, bool)> {
    let inner = n.as_str().strip_prefix("[qd")?.strip_suffix("0]")?;
    let (digits, positive) = match (inner.strip_suffix('>'), inner.strip_suffix('<')) {
        (Some(d), _) => (d, true),
        (_, Some(d)) => (d, false),
        _ => return None,
    };
    digits.parse().ok().filter(|i: &usize| *i >= 1).map(|i| (i, positive))
}

/// The joints (0-based) that have a drive, in order: each contributes [`DRIVE_KINDS`] columns.
#[must_use]
pub fn driven_joints(robot: &Robot) -> Vec<usize> {
    (0..robot.dof()).filter(|i| robot.drive(*i).is_some()).collect()
}

/// The names of the drive columns: `Ia1 Fv1 Fcp1 Fcn1 Ia2 ..` for the driven joints.
#[must_use]
pub fn drive_parameter_names(robot: &Robot) -> Vec<Name> {
    driven_joints(robot)
        .into_iter()
        .flat_map(|i| DRIVE_KINDS.iter().map(move |k| Name::raw(&format!("{k}{}", i + 1))))
        .collect()
}

/// The drive columns, each `n` rows.
#[must_use]
pub fn drive_columns(robot: &Robot) -> Vec<Vec<TrigPoly>> {
    let n = robot.dof();
    let mut out = Vec::new();
    for i in driven_joints(robot) {
        let j = i + 1;
        for entry in [
            TrigPoly::sym(qdd(j)),
            TrigPoly::sym(qd(j)),
            TrigPoly::sym(rate_step(j, true)),
            TrigPoly::sym(rate_step(j, false)),
        ] {
            let mut column = vec![TrigPoly::zero(); n];
            column[i] = entry;
            out.push(column);
        }
    }
    out
}

/// The drive parameters' values from the robot's drives (`G^2 Jm`, `G^2 B`, `|G| Tc+`, `|G| Tc-`), in the order
/// of [`drive_parameter_names`].
///
/// # Errors
/// When a value is not a polynomial (`|G|` of a symbolic gear ratio).
pub fn drive_parameters(robot: &Robot) -> Result<Vec<TrigPoly>, String> {
    let mut out = Vec::new();
    for i in driven_joints(robot) {
        let d = robot.drive(i).expect("a driven joint");
        let [plus, minus] = d.joint_coulomb();
        for (what, e) in [
            ("motor inertia", d.reflected_inertia()),
            ("viscous friction", d.joint_viscous()),
            ("Coulomb friction", plus),
            ("Coulomb friction", minus),
        ] {
            out.push(e.to_trig().map_err(|m| format!("joint {}, {what}: {m}", i + 1))?);
        }
    }
    Ok(out)
}

/// The branch-free step a rate step symbol stands for: `[qd_i > 0]` is `gt(qd_i, 0)`.
fn step_call(n: Name) -> Option<Expr> {
    rate_step_of(n).map(|(i, positive)| {
        let rate = Expr::Sym(qd(i));
        let args = if positive { vec![rate, Expr::int(0)] } else { vec![Expr::int(0), rate] };
        Expr::call(Func::Gt, args)
    })
}

/// `e` with every rate step symbol replaced by its step ([`step_call`]), for printing and programs.
#[must_use]
pub fn rate_steps_as_calls(e: &Expr) -> Expr {
    e.substitute(&step_call)
}

/// The program with every rate step symbol replaced by its branch-free step.
#[must_use]
pub fn with_rate_steps(program: Program) -> Program {
    Program {
        inputs: program.inputs,
        lets: program.lets.iter().map(rate_steps_as_calls).collect(),
        outputs: program
            .outputs
            .into_iter()
            .map(|mut o| {
                o.expr = rate_steps_as_calls(&o.expr);
                o
            })
            .collect(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rate_steps_name_their_joint_and_sign() {
        assert_eq!(rate_step_of(rate_step(3, true)), Some((3, true)));
        assert_eq!(rate_step_of(rate_step(12, false)), Some((12, false)));
        assert_eq!(rate_step_of(qd(3)), None);
        assert_eq!(rate_step_of(Name::raw("[qd0>0]")), None);
    }
}
