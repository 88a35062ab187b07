//! Exact checks of the equations of motion in the canonical algebra: `M` symmetric, `Mdot - 2C`
//! skew-symmetric, and the Lagrangian and Newton–Euler derivations equal term by term, for arms with numeric and
//! with fully symbolic inertial parameters, in both DH conventions, with revolute and prismatic joints.

use kingen::dynamics::{lagrange, newton_euler, with_symbolic_inertia, Lagrange, Quantity};
use kingen::robot::{builtin, builtin_names, Robot};
use kingen::sym::TrigPoly;

#[allow(clippy::needless_range_loop)] // M[k][j] against M[j][k]
fn check_structure(name: &str, eom: &Lagrange) {
    let n = eom.mass.len();
    let mdot = eom.mass_dot();
    for k in 0..n {
        for j in 0..n {
            assert_eq!(eom.mass[k][j], eom.mass[j][k], "{name}: M{}{} = M{}{}", k + 1, j + 1, j + 1, k + 1);
            // N = Mdot - 2C is skew-symmetric: N_kj + N_jk = 0
            let nkj = &mdot[k][j] - &eom.coriolis_matrix[k][j].scale(&2.into());
            let njk = &mdot[j][k] - &eom.coriolis_matrix[j][k].scale(&2.into());
            assert!((&nkj + &njk).is_zero(), "{name}: Mdot - 2C not skew at ({}, {})", k + 1, j + 1);
        }
    }
}

/// Lagrange and Newton–Euler agree on every quantity, exactly.
fn check_agreement(robot: &Robot, what: &[Quantity]) {
    let eom = lagrange(robot).unwrap();
    check_structure(&robot.name, &eom);
    let expected = eom.entries(what);
    let ne = newton_euler(robot, what).unwrap().expand();
    assert_eq!(ne.len(), expected.len());
    for ((n1, lagrange_form), (n2, ne_form)) in expected.iter().zip(&ne) {
        assert_eq!(n1, n2);
        if lagrange_form != ne_form {
            panic!("{}: {n1} differs: Lagrange - Newton-Euler = {}", robot.name, lagrange_form - ne_form);
        }
    }
}

#[test]
fn planar_arms_with_symbolic_parameters() {
    check_agreement(&builtin("planar2r-dyn").unwrap(), &Quantity::ALL);
    // planar3r has symbolic link lengths; give it ten symbolic inertial parameters per link
    check_agreement(&with_symbolic_inertia(&builtin("planar3r").unwrap()), &Quantity::ALL);
}

#[test]
fn puma560_with_published_parameters() {
    check_agreement(&builtin("puma560-dyn").unwrap(), &Quantity::ALL);
}

#[test]
fn every_builtin_arm_with_symbolic_inertia() {
    // rrp: modified DH with a prismatic joint and a tool; stanford: standard DH with a prismatic joint; scara.
    // The PUMAs have a test of their own.
    for name in builtin_names() {
        let robot = with_symbolic_inertia(&builtin(name).unwrap());
        // the six-joint arms' symbolic dynamics are checked numerically (dynamics_numeric), not exactly here
        if name.starts_with("puma560") || name == "ur5" {
            continue;
        }
        check_agreement(&robot, &Quantity::ALL);
    }
}

/// The PUMA 560 with sixty inertial symbols; and the lecture's PUMA, whose kinematics is symbolic too.
#[test]
fn the_symbolic_puma_agrees_exactly() {
    check_agreement(&with_symbolic_inertia(&builtin("puma560-dyn").unwrap()), &Quantity::ALL);
    check_agreement(&with_symbolic_inertia(&builtin("puma560").unwrap()), &[Quantity::Torque]);
}

#[test]
fn a_wrong_inertia_is_caught() {
    // The checks can fail: perturbing one link's inertia in the Lagrangian side only breaks the agreement.
    let robot = builtin("planar2r-dyn").unwrap();
    let mut heavier = robot.clone();
    heavier.joints[1].inertial.as_mut().unwrap().mass = kingen::sym::parse("m2 + 1").unwrap();
    let lhs = lagrange(&heavier).unwrap().torque();
    let rhs: Vec<TrigPoly> =
        newton_euler(&robot, &[Quantity::Torque]).unwrap().expand().into_iter().map(|(_, p)| p).collect();
    assert_ne!(lhs, rhs);
}
