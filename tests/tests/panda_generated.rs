//! The Franka Panda (`data/panda_dyn.toml`: seven joints, modified DH, published inertias) through `robot!`: every
//! generated function equals kingen's numeric path on 10,000 random inputs, to 1e-9 relative. The module's
//! documentation summarises the closed forms too long to read; the kernels are the full programs all the same.

use kingen::numeric::{coriolis_torques, fk, gravity_torques, jacobian, mass_matrix, rnea, JacobianFrame, NumRobot};
use kingen::robot::load;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

kingen_macros::robot! {
    /// The Panda's kernels, generated at compile time.
    mod panda {
        file: "data/panda_dyn.toml",
        functions: [fk, jacobian, mass_matrix, gravity, coriolis, inverse_dynamics],
    }
}

/// `|x - y| <= 1e-9 max(1, |y|)`: relative, and absolute near zero.
fn close(x: f64, y: f64) -> bool {
    (x - y).abs() <= 1e-9 * y.abs().max(1.0)
}

fn numeric_panda() -> NumRobot {
    let file = concat!(env!("CARGO_MANIFEST_DIR"), "/data/panda_dyn.toml");
    load(file).unwrap().numeric(&|_| None).unwrap()
}

#[test]
fn every_generated_function_equals_the_numeric_path() {
    let num = numeric_panda();
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    for _ in 0..10_000 {
        let mut v = || std::array::from_fn::<f64, 7, _>(|_| rng.gen_range(-3.2..3.2));
        let (q, qd, qdd) = (v(), v(), v());
        let t = fk(&num, &q);
        for (i, row) in panda::fk(&q).iter().enumerate() {
            for (j, x) in row.iter().enumerate() {
                assert!(close(*x, t[(i, j)]), "fk[{i}][{j}]: {x} vs {} at q = {q:?}", t[(i, j)]);
            }
        }
        let jac = jacobian(&num, &q, JacobianFrame::Base);
        for (i, row) in panda::jacobian(&q).iter().enumerate() {
            for (j, x) in row.iter().enumerate() {
                assert!(close(*x, jac[(i, j)]), "J[{i}][{j}]: {x} vs {} at q = {q:?}", jac[(i, j)]);
            }
        }
        let m = mass_matrix(&num, &q);
        for (i, row) in panda::mass_matrix(&q).iter().enumerate() {
            for (j, x) in row.iter().enumerate() {
                assert!(close(*x, m[(i, j)]), "M[{i}][{j}]: {x} vs {} at q = {q:?}", m[(i, j)]);
            }
        }
        let vectors = [
            ("G", panda::gravity(&q), gravity_torques(&num, &q)),
            ("C qd", panda::coriolis(&q, &qd), coriolis_torques(&num, &q, &qd)),
            ("tau", panda::inverse_dynamics(&q, &qd, &qdd), rnea(&num, &q, &qd, &qdd)),
        ];
        for (what, got, want) in vectors {
            for (i, x) in got.iter().enumerate() {
                assert!(close(*x, want[i]), "{what}[{i}]: {x} vs {} at q = {q:?}", want[i]);
            }
        }
    }
}
