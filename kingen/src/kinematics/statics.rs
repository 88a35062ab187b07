//! Static forces: the joint torques that hold a wrench at the tool, `tau = J^T F` (the lecture's virtual work
//! argument: `F . dX = tau . dq` with `dX = J dq`).

use super::Jacobian;
use crate::sym::{present, Expr, Name, TrigPoly};

/// The names of the wrench components `F = [fx, fy, fz, nx, ny, nz]`: force, then moment, at the tool point, in
/// the frame the Jacobian is expressed in.
pub const WRENCH: [&str; 6] = ["fx", "fy", "fz", "nx", "ny", "nz"];

/// The wrench components as symbols.
#[must_use]
pub fn wrench_names() -> [Name; 6] {
    WRENCH.map(|s| Name::new(s).expect("valid names"))
}

/// `tau_j = sum_k J_kj F_k` for every joint, in canonical form.
#[must_use]
pub fn joint_torques(j: &Jacobian) -> Vec<TrigPoly> {
    let f = wrench_names();
    j.columns
        .iter()
        .map(|c| c.iter().zip(f).fold(TrigPoly::zero(), |acc, (x, n)| &acc + &(x * &TrigPoly::sym(n))))
        .collect()
}

/// The torques grouped the way `J^T F` reads: `tau_j = J_1j*fx + J_2j*fy + ...`, each `J_kj` presented.
#[must_use]
pub fn presented_torques(j: &Jacobian) -> Vec<Expr> {
    let f = wrench_names();
    j.columns
        .iter()
        .map(|c| {
            let terms = c
                .iter()
                .zip(f)
                .filter(|(x, _)| !x.is_zero())
                .map(|(x, n)| Expr::mul(vec![present(x), Expr::Sym(n)]))
                .collect();
            Expr::add(terms)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::{forward_kinematics, jacobian, JacobianFrame};
    use crate::robot::{builtin, builtin_names};
    use crate::sym::parse;

    #[test]
    fn planar_2r_torques() {
        let fk = forward_kinematics(&builtin("planar2r").unwrap()).unwrap();
        let tau = joint_torques(&jacobian(&fk, JacobianFrame::Base));
        let tp = |s: &str| parse(s).unwrap().to_trig().unwrap();
        assert_eq!(tau[0], tp("-(L1*s1 + L2*s12)*fx + (L1*c1 + L2*c12)*fy + nz"));
        assert_eq!(tau[1], tp("-L2*s12*fx + L2*c12*fy + nz"));
    }

    #[test]
    fn grouped_form_is_the_same_polynomial() {
        for name in builtin_names() {
            let fk = forward_kinematics(&builtin(name).unwrap()).unwrap();
            let j = jacobian(&fk, JacobianFrame::Tool);
            for (e, t) in presented_torques(&j).iter().zip(joint_torques(&j)) {
                assert_eq!(e.to_trig().unwrap(), t, "{name}");
            }
        }
    }
}
