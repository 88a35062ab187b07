//! A robot whose dynamics is an identified model: the estimate of each base parameter put back into standard
//! parameters, then into the robot file's mass, centre of mass and inertia.
//!
//! The base parameters fix only the combinations `pi_j + sum_k c_kj pi_k`; the folded parameters `pi_k` (masses
//! among them) keep the values the robot had (its prior), and each leading `pi_j` takes the value that makes its
//! combination equal the estimate. The torques of the result are therefore `Y_b pi_b` exactly, whatever the
//! prior, and the masses stay those of the prior (a massless prior with an identified first moment is refused).

use super::BaseParameters;
use crate::dynamics::standard_parameters::{standard_parameters, to_inertial, StandardParameters, PER_BODY};
use crate::robot::Robot;
use crate::sym::{TrigPoly, Q};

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
    let prior: Vec<TrigPoly> = standard_parameters(robot)?.into_iter().flatten().collect();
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
    for (i, body) in pi.chunks(PER_BODY).enumerate() {
        let params: StandardParameters = std::array::from_fn(|k| TrigPoly::constant(body[k].clone()));
        let inertial =
            to_inertial(&params).map_err(|e| format!("body {}: {e} (the prior has no mass there)", i + 1))?;
        out.joints[i].inertial = Some(inertial);
    }
    out.name = format!("{}-identified", robot.name);
    out.description = format!("{} with identified inertial parameters (kingen identify --data)", robot.name);
    Ok(out)
}
