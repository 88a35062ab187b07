//! Forward dynamics of a small arm in closed form, the lecture's way: `qdd = adj(M) (tau - C qd - G - F) / det M`,
//! every entry of `adj(M)` a cofactor of Lagrange's exact `M`. Past three joints the cofactors are larger than
//! anyone reads; [`super::forward_dynamics_program`] is the form to compute with.

use super::{present_by_rates, qd, torque_input, Lagrange};
use crate::kinematics::determinant;
use crate::sym::{present, Expr, Name, TrigPoly};

/// The most joints for which the closed form is written.
pub const MAX_FORWARD_CLOSED_FORM: usize = 3;

pub use crate::sym::DET_M;

/// `det_M = det M`, then `qdd_i = (sum_j adj(M)_ij u_j) / det_M` with `u_j = tau_j - C_j - G_j - F_j`; where a joint
/// has Coulomb friction (a step, not a polynomial) the torque it leaves, `u_j = tau_j - Fc_j(qd_j)`, comes first
/// as an entry of its own and the numerators use it. `None` past [`MAX_FORWARD_CLOSED_FORM`] joints.
#[must_use]
pub fn forward_dynamics_closed_form(eom: &Lagrange) -> Option<Vec<(String, Expr)>> {
    let n = eom.mass.len();
    if n > MAX_FORWARD_CLOSED_FORM {
        return None;
    }
    let mut entries = Vec::new();
    let torque = |i: usize| match &eom.coulomb[i] {
        None => TrigPoly::sym(torque_input(i + 1)),
        Some(_) => TrigPoly::sym(Name::raw(&format!("u{}", i + 1))),
    };
    for (i, coulomb) in eom.coulomb.iter().enumerate() {
        if let Some(c) = coulomb {
            entries.push((format!("u{}", i + 1), Expr::sub(Expr::Sym(torque_input(i + 1)), c.clone())));
        }
    }
    let rhs: Vec<TrigPoly> =
        (0..n).map(|i| &(&(&torque(i) - &eom.coriolis[i]) - &eom.gravity[i]) - &eom.viscous[i]).collect();
    let minor = |skip_row: usize, skip_col: usize| -> Vec<Vec<TrigPoly>> {
        (0..n)
            .filter(|i| *i != skip_row)
            .map(|i| (0..n).filter(|j| *j != skip_col).map(|j| eom.mass[i][j].clone()).collect())
            .collect()
    };
    entries.push((DET_M.to_string(), present(&determinant(&eom.mass))));
    for i in 0..n {
        // (adj M)_ij = (-1)^(i+j) det(M without row j and column i)
        let numerator = (0..n).fold(TrigPoly::zero(), |acc, j| {
            let cofactor = determinant(&minor(j, i));
            let signed = if (i + j) % 2 == 0 { cofactor } else { -cofactor };
            &acc + &(&signed * &rhs[j])
        });
        entries.push((format!("qdd{}", i + 1), Expr::div(present_by_rates(&numerator), Expr::Sym(Name::raw(DET_M)))));
    }
    Some(entries)
}

/// The inputs the closed form's entries use: `q`, `qd`, `tau`.
#[must_use]
pub fn closed_form_inputs(joints: Vec<Name>) -> Vec<Name> {
    let n = joints.len();
    let mut inputs = joints;
    inputs.extend((1..=n).map(qd));
    inputs.extend((1..=n).map(torque_input));
    inputs
}
