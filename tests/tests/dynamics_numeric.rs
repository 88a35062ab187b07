//! The closed-form equations of motion equal the numeric reference path (RNEA for `tau`, `C qd` and `G`, CRBA
//! for `M`) within 1e-9: on 1000 random `(q, qd, qdd)` for every built-in robot with inertial data, and on fewer
//! points for every built-in arm given random values of ten symbolic inertial parameters per link.

use kingen::dynamics::{
    has_inertia, lagrange, newton_euler, present_by_rates, qd, qdd, with_symbolic_inertia, Quantity,
};
use kingen::numeric::{coriolis_torques, gravity_torques, mass_matrix, rnea};
use kingen::robot::{builtin, builtin_names, Robot};
use kingen::sym::{Name, Program};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::collections::BTreeMap;

const TOLERANCE: f64 = 1e-9;

/// The reference values in the order of `Quantity::ALL` entries: M row by row, C qd, G, tau.
fn reference(robot: &Robot, values: &BTreeMap<Name, f64>, q: &[f64], qd: &[f64], qdd: &[f64]) -> Vec<f64> {
    let num = robot.numeric(&|n| values.get(&n).copied()).unwrap();
    let m = mass_matrix(&num, q);
    let mut out: Vec<f64> = (0..q.len()).flat_map(|i| (0..q.len()).map(move |j| (i, j))).map(|ij| m[ij]).collect();
    out.extend(coriolis_torques(&num, q, qd).iter());
    out.extend(gravity_torques(&num, q).iter());
    out.extend(rnea(&num, q, qd, qdd).iter());
    out
}

fn check(robot: &Robot, points: usize, seed: u64, with_presentation: bool) {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let n = robot.dof();
    let mut values: BTreeMap<Name, f64> = BTreeMap::new();
    for p in robot.parameters() {
        values.insert(p, rng.gen_range(0.1..1.0));
    }
    let eom = lagrange(robot).unwrap();
    let closed = eom.entries(&Quantity::ALL);
    // the drives' Coulomb friction of each torque entry, which the polynomial entries leave out
    let coulomb: Vec<Option<kingen::sym::Expr>> = closed
        .iter()
        .map(|(name, _)| {
            name.strip_prefix("tau")
                .and_then(|i| eom.coulomb_in(Quantity::Torque, i.parse::<usize>().ok()? - 1))
                .cloned()
        })
        .collect();
    let ne = newton_euler(robot, &Quantity::ALL).unwrap().program();
    let mut inputs = robot.joint_names();
    inputs.extend((1..=n).map(qd));
    inputs.extend((1..=n).map(qdd));
    let presented = with_presentation.then(|| {
        let forms = closed.iter().zip(&coulomb).map(|((name, p), c)| {
            let form = present_by_rates(p);
            (name.clone(), c.clone().map_or(form.clone(), |c| kingen::sym::Expr::add(vec![form, c])))
        });
        Program::build(inputs, forms.collect())
    });
    for _ in 0..points {
        let mut v = values.clone();
        let draw = |f: fn(usize) -> Name, v: &mut BTreeMap<Name, f64>, rng: &mut ChaCha8Rng| -> Vec<f64> {
            (1..=n)
                .map(|i| {
                    let x = rng.gen_range(-3.2..3.2);
                    v.insert(f(i), x);
                    x
                })
                .collect()
        };
        let q = draw(Name::joint, &mut v, &mut rng);
        let rates = draw(qd, &mut v, &mut rng);
        let accelerations = draw(qdd, &mut v, &mut rng);
        let expected = reference(robot, &values, &q, &rates, &accelerations);
        let lookup = |n: Name| v.get(&n).copied();
        let by_ne = ne.eval(&lookup).unwrap();
        let by_presented = presented.as_ref().map(|p| p.eval(&lookup).unwrap());
        for (k, (name, p)) in closed.iter().enumerate() {
            let friction = coulomb[k].as_ref().map_or(0.0, |c| c.eval(&lookup, &[]).unwrap());
            let by_lagrange = p.eval(&lookup).unwrap() + friction;
            let want = expected[k];
            let mut got = vec![("lagrange", by_lagrange), ("newton-euler", by_ne[k])];
            if let Some(bp) = &by_presented {
                got.push(("presented", bp[k]));
            }
            for (how, x) in got {
                assert!(
                    (x - want).abs() < TOLERANCE,
                    "{}: {name} by {how} = {x}, numeric {want}, at q = {q:?}, qd = {rates:?}, qdd = {accelerations:?}",
                    robot.name
                );
            }
        }
    }
}

#[test]
fn every_builtin_robot_with_inertial_data_matches_rnea_and_crba() {
    let mut checked = 0;
    for name in builtin_names() {
        let robot = builtin(name).unwrap();
        if has_inertia(&robot) {
            check(&robot, 1000, 11 + checked, true);
            checked += 1;
        }
    }
    assert!(checked >= 2, "planar2r-dyn and puma560-dyn at least");
}

#[test]
fn every_builtin_arm_with_symbolic_inertia_matches_rnea_and_crba() {
    for (i, name) in builtin_names().into_iter().enumerate() {
        check(&with_symbolic_inertia(&builtin(name).unwrap()), 50, 100 + i as u64, false);
    }
}

/// A last link that no turn about its joint's axis changes (its centre of mass on the axis, its inertia symmetric
/// about it) is written in its frame at the joint's zero, so the torques never need that joint's sine and cosine:
/// they must still equal the numeric path, with a twist and an angle offset on that joint, in both conventions.
#[test]
fn a_last_link_symmetric_about_its_axis_matches_rnea_without_its_joints_trig() {
    let standard = r#"
        name = "symmetric-flange"
        convention = "standard"
        [[joint]]
        type = "revolute"
        alpha = "pi/2"
        mass = 1.5
        com = [0, -0.1, 0.05]
        inertia = [0.02, 0.03, 0.04, 0.001, 0, 0]
        [[joint]]
        type = "revolute"
        a = 0.5
        mass = 3
        com = [-0.25, 0.01, 0.02]
        inertia = [0.01, 0.2, 0.21, 0, 0.002, 0]
        [[joint]]
        type = "revolute"
        a = 0.3
        d = 0.1
        alpha = "pi/2"
        offset = "pi/4"
        mass = 2
        com = [-0.3, 0.2, 0]
        inertia = [0.05, 0.02, 0.05, 0, 0, 0]
    "#;
    let modified = r#"
        name = "symmetric-flange-modified"
        convention = "modified"
        [[joint]]
        type = "revolute"
        mass = 1.5
        com = [0.1, 0, 0.05]
        inertia = [0.02, 0.03, 0.04, 0, 0.001, 0]
        [[joint]]
        type = "revolute"
        alpha = "pi/2"
        mass = 3
        com = [0.25, 0.01, 0]
        inertia = [0.01, 0.2, 0.21, 0, 0, 0.002]
        [[joint]]
        type = "revolute"
        a = 0.5
        d = 0.1
        alpha = "-pi/2"
        offset = "pi/4"
        mass = 2
        com = [0, 0, 0.15]
        inertia = [0.05, 0.05, 0.02, 0, 0, 0]
    "#;
    for (k, text) in [standard, modified].into_iter().enumerate() {
        let robot = kingen::robot::parse_robot(text, "symmetric.toml").unwrap();
        check(&robot, 300, 40 + k as u64, true);
        let tau = newton_euler(&robot, &[Quantity::Torque]).unwrap().program();
        let q3 = kingen::sym::Expr::Sym(Name::joint(3));
        let trig_of_q3 = tau.lets.iter().any(|l| {
            matches!(l, kingen::sym::Expr::Call(kingen::sym::Func::Sin | kingen::sym::Func::Cos, args) if args[0] == q3)
        });
        assert!(!trig_of_q3, "{}: the torques compute sin/cos of q3", robot.name);
    }
}
