//! `kingen eval` rendered: the numbers of one configuration (the tool pose, the Jacobian and, with inertial
//! data, the dynamics; with `--tau`, the accelerations) as one JSON object, from the closed forms or the numeric
//! path alike.

use crate::dynamics::Quantity;

/// What `kingen eval` computes at one configuration.
#[derive(Clone, Debug, PartialEq)]
pub struct Evaluation {
    /// The tool pose, row by row (4 x 4).
    pub fk: Vec<Vec<f64>>,
    /// The base-frame Jacobian, row by row (6 x n).
    pub jacobian: Vec<Vec<f64>>,
    /// `M`, `C(q, qd) qd`, `G`, `F` and `tau`, for an arm with inertial data.
    pub dynamics: Option<DynamicsValues>,
    /// The accelerations the torques `--tau` give.
    pub qdd: Option<Vec<f64>>,
}

/// The dynamics at one state.
#[derive(Clone, Debug, PartialEq)]
pub struct DynamicsValues {
    /// The mass matrix, row by row.
    pub mass: Vec<Vec<f64>>,
    /// `C(q, qd) qd`, `G`, `F` (friction) and `tau`, in that order.
    pub vectors: [Vec<f64>; 4],
}

/// The JSON object on one line (and a newline): `fk`, `jacobian`, the dynamics under their
/// [`Quantity::word`] (`mass`, `coriolis`, `gravity`, `friction`, `torque`), `qdd`.
#[must_use]
pub fn json(e: &Evaluation) -> String {
    let mut map = serde_json::Map::new();
    map.insert("fk".into(), serde_json::json!(e.fk));
    map.insert("jacobian".into(), serde_json::json!(e.jacobian));
    if let Some(d) = &e.dynamics {
        map.insert(Quantity::Mass.word().into(), serde_json::json!(d.mass));
        let vector_quantities = [Quantity::Coriolis, Quantity::Gravity, Quantity::Friction, Quantity::Torque];
        for (q, v) in vector_quantities.into_iter().zip(&d.vectors) {
            map.insert(q.word().into(), serde_json::json!(v));
        }
    }
    if let Some(qdd) = &e.qdd {
        map.insert("qdd".into(), serde_json::json!(qdd));
    }
    format!("{}\n", serde_json::Value::Object(map))
}
