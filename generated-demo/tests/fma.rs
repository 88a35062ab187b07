//! `fma: true` writes `a * b + c` as `mul_add(a, b, c)`. Without fused hardware (the default x86-64 target) each
//! multiply-add is the product and the sum the plain kernel computes, so `puma560_dyn` must equal
//! `puma560_dyn_plain` to the bit; with it (`-C target-cpu=native`) one rounding fewer per step, so they agree to
//! rounding. On 10,000 random inputs.

use generated_demo::{puma560_dyn as fused, puma560_dyn_plain as plain};
use rand::{Rng, SeedableRng};

const FUSED_HARDWARE: bool = cfg!(any(target_feature = "fma", target_arch = "aarch64"));

fn same(what: &str, got: &[f64], want: &[f64]) {
    for (k, (g, w)) in got.iter().zip(want).enumerate() {
        if FUSED_HARDWARE {
            assert!((g - w).abs() <= 1e-12 * (1.0 + w.abs()), "{what}[{k}]: {g} fused, {w} plain");
        } else {
            assert_eq!(g.to_bits(), w.to_bits(), "{what}[{k}]: {g} fused, {w} plain");
        }
    }
}

#[test]
fn multiply_adds_equal_the_plain_kernels() {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(0xfa);
    for _ in 0..10_000 {
        let mut draw = |r: f64| -> [f64; 6] { std::array::from_fn(|_| rng.gen_range(-r..r)) };
        let (q, qd, qdd) = (draw(3.1), draw(2.0), draw(2.0));
        same("fk", fused::fk(&q).as_flattened(), plain::fk(&q).as_flattened());
        same("jacobian", fused::jacobian(&q).as_flattened(), plain::jacobian(&q).as_flattened());
        same("mass_matrix", fused::mass_matrix(&q).as_flattened(), plain::mass_matrix(&q).as_flattened());
        same("inverse_dynamics", &fused::inverse_dynamics(&q, &qd, &qdd), &plain::inverse_dynamics(&q, &qd, &qdd));
        let pose = plain::fk(&q);
        let ((a, va), (b, vb)) = (fused::ik(&pose), plain::ik(&pose));
        if !FUSED_HARDWARE {
            assert_eq!(va, vb, "ik validity");
            same("ik", a.as_flattened(), b.as_flattened());
        }
    }
}
