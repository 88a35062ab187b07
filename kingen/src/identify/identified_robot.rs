//! A robot whose dynamics is an identified model: the estimate of each base parameter put back into standard
//! parameters, then into the robot file's mass, centre of mass and inertia.
//!
//! The base parameters fix only the combinations `pi_j + sum_k c_kj pi_k`; the folded parameters `pi_k` (masses
//! among them) keep the values the robot had (its prior), and each leading `pi_j` takes the value that makes its
//! combination equal the estimate. The torques of the result are therefore `Y_b pi_b` exactly, whatever the
//! prior, and the masses stay those of the prior (a massless prior with an identified first moment is refused).

use super::BaseParameters;
use crate::dynamics::drive_parameters::{drive_parameters, driven_joints, DRIVE_KINDS};
use crate::dynamics::standard_parameters::{standard_parameters, to_inertial, StandardParameters, PER_BODY};
use crate::robot::Robot;
use crate::sym::{Expr, TrigPoly, Q};

/// The robot with the inertial data that reproduces the estimated base parameters `estimate` (in the order of
/// `base.base`).
///
/// # Errors
/// A coefficient or a prior value that is not a number (symbolic constants), a non-finite estimate, a body left
/// with a first moment but no mass.
pub fn identified_robot(robot: &Robot, base: &BaseParameters, estimate: &[f64]) -> Result<Robot, String> {
    if estimate.len() != base.base.len() {
        return Err(format!("{} estimates for {} base parameters", estimate.len(), base.base.len()));
    }
    if robot.chain.is_some() {
        return Err(format!(
            "{} is a chain of elementary motions, whose robot file does not carry inertial data yet; `kingen dh` \
             gives its DH table, which does",
            robot.name
        ));
    }
    let mut prior: Vec<TrigPoly> = standard_parameters(robot)?.into_iter().flatten().collect();
    prior.extend(drive_parameters(robot)?);
    let number = |p: &TrigPoly, what: &str| {
        p.as_constant().ok_or_else(|| {
            format!(
                "{what} is not a number ({}): give the arm's constants numbers",
                crate::emit::text(&crate::sym::present(p))
            )
        })
    };
    let mut pi: Vec<Q> =
        prior.iter().enumerate().map(|(k, p)| number(p, base.parameters[k].as_str())).collect::<Result<_, _>>()?;
    for (b, v) in base.base.iter().zip(estimate) {
        let mut value =
            Q::parse_decimal(&format!("{v}")).ok_or_else(|| format!("{}: the estimate {v} is not a number", b.name))?;
        for (k, c) in &b.folded {
            let c = c.as_constant().ok_or_else(|| format!("{}: a coefficient is not a number", b.name))?;
            value = value - c * pi[*k].clone();
        }
        pi[b.leader] = value;
    }
    let mut out = robot.clone();
    let inertial_count = PER_BODY * robot.dof();
    write_drives(&mut out, &pi[inertial_count..])?;
    for (i, body) in pi[..inertial_count].chunks(PER_BODY).enumerate() {
        let params: StandardParameters = std::array::from_fn(|k| TrigPoly::constant(body[k].clone()));
        let inertial =
            to_inertial(&params).map_err(|e| format!("body {}: {e} (the prior has no mass there)", i + 1))?;
        out.joints[i].inertial = Some(inertial);
    }
    out.name = format!("{}-identified", robot.name);
    out.description = format!("{} with identified inertial parameters (kingen identify --data)", robot.name);
    Ok(out)
}

/// Puts the joint-side drive parameters (`Ia = G^2 Jm`, `Fv = G^2 B`, `Fcp`, `Fcn` = `|G| Tc+-`, in the order of
/// [`crate::dynamics::drive_parameters`]) back into the drives, motor side, through the prior's gear ratio.
fn write_drives(robot: &mut Robot, values: &[Q]) -> Result<(), String> {
    let joints = driven_joints(robot);
    if values.len() != joints.len() * DRIVE_KINDS.len() {
        return Err(format!("{} drive parameters for {} driven joints", values.len(), joints.len()));
    }
    for (i, v) in joints.into_iter().zip(values.chunks(DRIVE_KINDS.len())) {
        let drive = robot.drives[i].as_mut().expect("a driven joint");
        let g = match &drive.gear_ratio {
            Expr::Num(g) if !g.is_zero() => g.clone(),
            _ => return Err(format!("joint {}: the gear ratio is not a non-zero number", i + 1)),
        };
        let (g2, abs) = (g.clone() * g.clone(), g.abs());
        drive.motor_inertia = Expr::Num(v[0].clone() / g2.clone());
        drive.viscous = Expr::Num(v[1].clone() / g2);
        drive.coulomb = [Expr::Num(v[2].clone() / abs.clone()), Expr::Num(v[3].clone() / abs)];
    }
    Ok(())
}
