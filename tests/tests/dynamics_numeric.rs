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
