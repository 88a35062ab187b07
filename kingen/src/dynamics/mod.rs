//! Equations of motion `tau = M(q) qdd + C(q, qd) qd + G(q)`, derived two ways that agree exactly:
//!
//! - [`lagrange`]: `M` from the link Jacobians, `C` from the Christoffel symbols of `M`, `G` from the potential
//!   energy, every entry an exact canonical polynomial;
//! - [`newton_euler`]: the recursive Newton–Euler algorithm as one straight-line program with shared
//!   temporaries, the fast path for `tau` (and, by specialising rates and gravity, for `M`, `C qd` and `G`).
//!
//! [`forward_dynamics_program`] solves them for `qdd` as one straight-line program (Newton–Euler, then an
//! unrolled `L D L^T` of `M`); [`inverse_dynamics_derivatives_program`] and
//! [`forward_dynamics_derivatives_program`] differentiate both programs by forward mode.
//!
//! Joint rates are the symbols `qd1 .. qdn`, accelerations `qdd1 .. qddn`. Both derivations read the arm from
//! its forward kinematics (frames and joint axes), never from the DH convention.

mod composite;
mod derivatives;
mod display;
pub mod drive_parameters;
mod forward;
mod forward_closed_form;
mod friction;
mod grouping;
mod lagrange;
mod model;
mod newton_euler;
mod recorder;
pub(crate) use recorder::Recorder;
mod regressor;
pub mod standard_parameters;
mod vec3;

pub use derivatives::{forward_dynamics_derivatives_program, inverse_dynamics_derivatives_program};
pub use display::present_by_rates;
pub use forward::{forward_dynamics_program, mass_matrix_inverse_program, torque_input};
pub use forward_closed_form::{closed_form_inputs, forward_dynamics_closed_form, DET_M, MAX_FORWARD_CLOSED_FORM};
pub use friction::friction_torques;
pub use lagrange::{lagrange, Lagrange};
pub use newton_euler::{newton_euler, NewtonEuler};
pub use regressor::{regressor, regressor_entry_name, torques_of_standard_parameters, Regressor};

use crate::robot::{Inertial, Robot};
use crate::sym::{Expr, Name};

/// The joint rate `qd{i}` (1-based).
#[must_use]
pub fn qd(i: usize) -> Name {
    Name::raw(&format!("qd{i}"))
}

/// The joint acceleration `qdd{i}` (1-based).
#[must_use]
pub fn qdd(i: usize) -> Name {
    Name::raw(&format!("qdd{i}"))
}

/// A term of the equations of motion.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Quantity {
    /// The mass matrix `M(q)`, entries `M11 .. Mnn`.
    Mass,
    /// The velocity term `C(q, qd) qd`, entries `C1 .. Cn`.
    Coriolis,
    /// The gravity term `G(q)`, entries `G1 .. Gn`.
    Gravity,
    /// The drives' friction `F(qd)`, entries `F1 .. Fn` (zero for a rigid arm; see [`crate::robot::Drive`]).
    Friction,
    /// The joint torques `tau = M qdd + C qd + G + F`, entries `tau1 .. taun`.
    Torque,
}

impl Quantity {
    /// The four every arm with inertia has, in the order `tau = M qdd + C qd + G` names them (the friction
    /// [`Quantity::Friction`] of the drives is asked for by name).
    pub const ALL: [Quantity; 4] = [Quantity::Mass, Quantity::Coriolis, Quantity::Gravity, Quantity::Torque];

    /// Reads `mass`, `coriolis`, `gravity`, `friction` or `torque`.
    #[must_use]
    pub fn parse(s: &str) -> Option<Quantity> {
        match s {
            "mass" => Some(Quantity::Mass),
            "coriolis" => Some(Quantity::Coriolis),
            "gravity" => Some(Quantity::Gravity),
            "friction" => Some(Quantity::Friction),
            "torque" => Some(Quantity::Torque),
            _ => None,
        }
    }

    /// The word [`Quantity::parse`] reads (and the key `kingen eval` prints).
    #[must_use]
    pub fn word(self) -> &'static str {
        match self {
            Quantity::Mass => "mass",
            Quantity::Coriolis => "coriolis",
            Quantity::Gravity => "gravity",
            Quantity::Friction => "friction",
            Quantity::Torque => "torque",
        }
    }
}

/// The name of an entry: `M{i}{j}` (0-based indices, printed 1-based; `M{i}_{j}` past nine joints), `C{i}`,
/// `G{i}`, `tau{i}`.
#[must_use]
pub fn entry_name(quantity: Quantity, i: usize, j: Option<usize>, dof: usize) -> String {
    match quantity {
        Quantity::Mass => {
            let j = j.unwrap_or(0);
            if dof > 9 {
                format!("M{}_{}", i + 1, j + 1)
            } else {
                format!("M{}{}", i + 1, j + 1)
            }
        }
        Quantity::Coriolis => format!("C{}", i + 1),
        Quantity::Gravity => format!("G{}", i + 1),
        Quantity::Friction => format!("F{}", i + 1),
        Quantity::Torque => format!("tau{}", i + 1),
    }
}

/// True when some link of the robot has inertial data.
#[must_use]
pub fn has_inertia(robot: &Robot) -> bool {
    (0..robot.dof()).any(|i| robot.inertial(i).is_some())
}

/// The robot with every inertial parameter a symbol of its own: for link `i` the mass `m{i}`, the centre of
/// mass `rx{i} ry{i} rz{i}` and the inertia `Ixx{i} Iyy{i} Izz{i} Ixy{i} Iyz{i} Ixz{i}` (ten per link); the
/// kinematics is kept. The fully general model, for checking and benchmarking the derivations.
#[must_use]
pub fn with_symbolic_inertia(robot: &Robot) -> Robot {
    let mut out = robot.clone();
    let symbolic = |n: usize| {
        let s = |base: &str| Expr::sym(&format!("{base}{n}"));
        Inertial {
            mass: s("m"),
            com: [s("rx"), s("ry"), s("rz")],
            inertia: [s("Ixx"), s("Iyy"), s("Izz"), s("Ixy"), s("Iyz"), s("Ixz")],
        }
    };
    for (i, j) in out.joints.iter_mut().enumerate() {
        j.inertial = Some(symbolic(i + 1));
    }
    if out.chain.is_some() {
        out.chain_inertial = (1..=robot.dof()).map(|n| Some(symbolic(n))).collect();
    }
    out.name = format!("{}-symbolic", robot.name);
    out
}

impl Lagrange {
    /// The Coulomb friction in entry `i` of `quantity` (in `F_i` and `tau_i`), which the polynomial entries of
    /// [`Lagrange::entries`] leave out.
    #[must_use]
    pub fn coulomb_in(&self, quantity: Quantity, i: usize) -> Option<&Expr> {
        match quantity {
            Quantity::Friction | Quantity::Torque => self.coulomb.get(i).and_then(Option::as_ref),
            _ => None,
        }
    }

    /// The named entries of `what`, in the order given (a matrix row by row); for the friction and the torques
    /// without the Coulomb friction ([`Lagrange::coulomb_in`]).
    #[must_use]
    pub fn entries(&self, what: &[Quantity]) -> Vec<(String, crate::sym::TrigPoly)> {
        let n = self.mass.len();
        let mut out = Vec::new();
        for q in what {
            match q {
                Quantity::Mass => {
                    for i in 0..n {
                        for j in 0..n {
                            out.push((entry_name(*q, i, Some(j), n), self.mass[i][j].clone()));
                        }
                    }
                }
                Quantity::Coriolis => {
                    out.extend(self.coriolis.iter().enumerate().map(|(i, p)| (entry_name(*q, i, None, n), p.clone())));
                }
                Quantity::Gravity => {
                    out.extend(self.gravity.iter().enumerate().map(|(i, p)| (entry_name(*q, i, None, n), p.clone())));
                }
                Quantity::Friction => {
                    out.extend(self.viscous.iter().enumerate().map(|(i, p)| (entry_name(*q, i, None, n), p.clone())));
                }
                Quantity::Torque => {
                    out.extend(self.torque().into_iter().enumerate().map(|(i, p)| (entry_name(*q, i, None, n), p)));
                }
            }
        }
        out
    }
}
