//! The closed-form FK of every built-in robot (and of `tests/data/special_angles.toml`) equals a plain numeric
//! product of the DH matrices (nalgebra).

use kingen::kinematics::forward_kinematics;
use kingen::numeric;
use kingen::robot::builtin_names;
use kingen::sym::{present, Name, Program};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::collections::BTreeMap;

#[test]
fn closed_form_fk_equals_numeric_chain_product() {
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    // and an arm with twists and offsets at pi/4, pi/3, pi/6 and 3 pi/4, whose cosines and sines are exact
    let special = format!("{}/data/special_angles.toml", env!("CARGO_MANIFEST_DIR"));
    for name in builtin_names().into_iter().chain([special.as_str()]) {
        let robot = kingen::robot::load(name).unwrap();
        let fk = forward_kinematics(&robot).unwrap();
        let entries: Vec<_> = fk.tool.named_entries().into_iter().map(|(n, p)| (n, present(&p))).collect();
        let program = Program::build(robot.joint_names(), entries);
        let mut values: BTreeMap<Name, f64> = BTreeMap::new();
        for p in robot.parameters() {
            values.insert(p, rng.gen_range(0.1..1.0));
        }
        let num = robot.numeric(&|n| values.get(&n).copied()).unwrap();
        for _ in 0..1000 {
            let q: Vec<f64> = (0..robot.dof()).map(|_| rng.gen_range(-3.2..3.2)).collect();
            let mut v = values.clone();
            for (i, qi) in q.iter().enumerate() {
                v.insert(Name::joint(i + 1), *qi);
            }
            let closed = program.eval(&|n| v.get(&n).copied()).unwrap();
            let reference = numeric::fk(&num, &q);
            for (k, c) in closed.iter().enumerate() {
                let r = reference[(k % 3, k / 3)];
                assert!((c - r).abs() < 1e-12, "{name} entry {k}: closed {c} vs numeric {r} at q = {q:?}");
            }
        }
    }
}
