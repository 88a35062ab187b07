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
mod units;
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

    /// The generated function that computes it: `mass_matrix`, `coriolis`, `gravity`, `friction`,
    /// `inverse_dynamics`.
    #[must_use]
    pub fn function(self) -> &'static str {
        match self {
            Quantity::Mass => "mass_matrix",
            Quantity::Coriolis => "coriolis",
            Quantity::Gravity => "gravity",
            Quantity::Friction => "friction",
            Quantity::Torque => "inverse_dynamics",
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

/// One entry of a quantity of the equations of motion, by its indices (0-based): `M12` is
/// `Entry { quantity: Mass, row: 0, col: Some(1) }`. Names and LaTeX are made from it, never read back.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Entry {
    /// The quantity.
    pub quantity: Quantity,
    /// The row (the joint, for a vector).
    pub row: usize,
    /// The column of a matrix entry (of `M`).
    pub col: Option<usize>,
}

impl Entry {
    /// Entry `k` of `quantity`'s entries in row-major order (`M` has `dof * dof`, the vectors `dof`).
    #[must_use]
    pub fn nth(quantity: Quantity, k: usize, dof: usize) -> Entry {
        match quantity {
            Quantity::Mass => Entry { quantity, row: k / dof, col: Some(k % dof) },
            _ => Entry { quantity, row: k, col: None },
        }
    }

    /// On or above the diagonal (every vector entry is): the entries a symmetric `M` is shown by.
    #[must_use]
    pub fn upper(self) -> bool {
        self.col.is_none_or(|c| self.row <= c)
    }

    /// The letter and the 1-based indices: `("M", "12")`, `("M", "1_10")` past nine joints, `("tau", "3")`.
    fn parts(self, dof: usize) -> (&'static str, String) {
        let head = match self.quantity {
            Quantity::Mass => "M",
            Quantity::Coriolis => "C",
            Quantity::Gravity => "G",
            Quantity::Friction => "F",
            Quantity::Torque => "tau",
        };
        let index = match self.col {
            Some(c) if dof > 9 => format!("{}_{}", self.row + 1, c + 1),
            Some(c) => format!("{}{}", self.row + 1, c + 1),
            None => format!("{}", self.row + 1),
        };
        (head, index)
    }

    /// The name: `M{i}{j}` (`M{i}_{j}` past nine joints), `C{i}`, `G{i}`, `F{i}`, `tau{i}`, 1-based.
    #[must_use]
    pub fn name(self, dof: usize) -> String {
        let (head, index) = self.parts(dof);
        format!("{head}{index}")
    }

    /// The name in LaTeX: `M_{12}`, `M_{1,10}`, `\tau_{3}`.
    #[must_use]
    pub fn latex(self, dof: usize) -> String {
        let (head, index) = self.parts(dof);
        let head = if head == "tau" { "\\tau" } else { head };
        format!("{head}_{{{}}}", index.replace('_', ","))
    }
}

/// The name of an entry (0-based indices, `j` the column of `M`): [`Entry::name`].
#[must_use]
pub fn entry_name(quantity: Quantity, i: usize, j: Option<usize>, dof: usize) -> String {
    Entry { quantity, row: i, col: j.or((quantity == Quantity::Mass).then_some(0)) }.name(dof)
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
        self.keyed_entries(what).into_iter().map(|(e, p)| (e.name(n), p)).collect()
    }

    /// [`Lagrange::entries`] by their [`Entry`] keys.
    #[must_use]
    pub fn keyed_entries(&self, what: &[Quantity]) -> Vec<(Entry, crate::sym::TrigPoly)> {
        let n = self.mass.len();
        let mut out = Vec::new();
        for &quantity in what {
            let values: Vec<crate::sym::TrigPoly> = match quantity {
                Quantity::Mass => self.mass.iter().flatten().cloned().collect(),
                Quantity::Coriolis => self.coriolis.clone(),
                Quantity::Gravity => self.gravity.clone(),
                Quantity::Friction => self.viscous.clone(),
                Quantity::Torque => self.torque(),
            };
            out.extend(values.into_iter().enumerate().map(|(k, p)| (Entry::nth(quantity, k, n), p)));
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::{Entry, Quantity};

    #[test]
    fn entries_are_named_from_their_indices_past_nine_joints_too() {
        let m = |k, dof| Entry::nth(Quantity::Mass, k, dof);
        assert_eq!((m(5, 6).name(6), m(5, 6).latex(6)), ("M16".to_string(), "M_{16}".to_string()));
        // joint 1 with joint 10, and joint 10 with joint 1: only the first is above the diagonal
        assert_eq!(
            (m(9, 10).name(10), m(9, 10).latex(10), m(9, 10).upper()),
            ("M1_10".into(), "M_{1,10}".into(), true)
        );
        assert_eq!((m(90, 10).name(10), m(90, 10).upper()), ("M10_1".into(), false));
        let tau = Entry::nth(Quantity::Torque, 10, 11);
        assert_eq!((tau.name(11), tau.latex(11), tau.upper()), ("tau11".into(), "\\tau_{11}".into(), true));
    }
}
