//! Identification of the inertial parameters: which combinations of the standard parameters the joint torques
//! determine (the base parameters), and their estimation from measured torques.
//!
//! - [`base_parameters`]: exact elimination over the regressor's columns ([`crate::dynamics::regressor`]);
//! - [`Fraction`]: the exact coefficients of the combinations, fractions of the arm's constants;
//! - [`least_squares`] from measured samples, [`identified_robot`] to write the result back as a robot;
//! - [`excite`]: a Fourier trajectory that lowers the condition number of the stacked base regressor.

mod base;
// the `kingen identify` command's printing
#[cfg(feature = "cli")]
mod closed_forms;
#[cfg(feature = "cli")]
mod command;
mod excitation;
mod fraction;
mod identified_robot;
mod least_squares;

pub use base::{base_parameters, elimination_order, BaseParameter, BaseParameters};
#[cfg(feature = "cli")]
pub use closed_forms::{print_regressor, RegressorColumns};
#[cfg(feature = "cli")]
pub use command::{identify_command, print_base_parameters, print_estimate, print_excitation, IdentifyOptions};
pub use excitation::{condition_number, excite, ExcitationOptions, Trajectory};
pub use fraction::Fraction;
pub use identified_robot::identified_robot;
pub use least_squares::{
    least_squares, parse_samples, stack, weighted_least_squares, Estimate, Sample, RANK_TOLERANCE,
};

use crate::dynamics::standard_parameters::PER_BODY;
use crate::dynamics::{regressor, Regressor};
use crate::robot::Robot;
use crate::sym::TrigPoly;

/// The regressor of an arm, its expanded columns, and its base parameters.
#[derive(Clone, Debug)]
pub struct Identification {
    /// The regressor over the standard parameters.
    pub regressor: Regressor,
    /// Its columns in closed form (`columns[j][i]`).
    pub columns: Vec<Vec<TrigPoly>>,
    /// The base parameters.
    pub base: BaseParameters,
}

/// Derives the regressor of the arm and its base parameters.
///
/// # Errors
/// When a kinematic parameter is not a polynomial.
pub fn identify(robot: &Robot) -> Result<Identification, String> {
    let regressor = regressor(robot).map_err(|e| format!("{}: {e}", robot.name))?;
    let columns = regressor.expand();
    let order = elimination_order(columns.len(), PER_BODY, robot.dof());
    let base = base_parameters(&columns, regressor.parameters(), &order)?;
    Ok(Identification { regressor, columns, base })
}
