//! The extraction formulas at and next to their singular cases: gimbal lock of every fixed/Euler convention,
//! the half turn of the quaternion's trace branch, and the identity and half turn of the rotation vector.
//! Rotations are built with nalgebra at the singular value and at distances 1e-3 .. 1e-13 from it (the angle
//! tests with entrywise noise of one rounding added, as a matrix computed elsewhere carries).

use kingen::kinematics::{AngleConvention, AngleExtraction, QuaternionExtraction, RotationVectorExtraction};
use kingen::numeric::{rotation_entries, rotation_from_angles, rotation_vector};
use nalgebra::{Matrix3, Quaternion, Rotation3, Unit, UnitQuaternion, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::f64::consts::{FRAC_PI_2, PI};

const TOL: f64 = 1e-12;
const OFFSETS: [f64; 7] = [0.0, 1e-3, 1e-5, 1e-7, 1e-9, 1e-11, 1e-13];

fn max_diff(a: &Matrix3<f64>, b: &Matrix3<f64>) -> f64 {
    (a - b).abs().max()
}

fn random_axis(rng: &mut ChaCha8Rng) -> Unit<Vector3<f64>> {
    Unit::new_normalize(Vector3::new(rng.gen_range(-1.0..1.0), rng.gen_range(-1.0..1.0), rng.gen_range(-1.0..1.0)))
}

#[test]
fn gimbal_lock_at_and_next_to_it() {
    let mut rng = ChaCha8Rng::seed_from_u64(21);
    let (mut robust_worst, mut locked_worst) = (0.0f64, 0.0f64);
    let mut near: std::collections::BTreeMap<String, f64> = Default::default();
    for c in AngleConvention::all() {
        let x = AngleExtraction::derive(c);
        let names = c.angle_names();
        let position = |n: &str| ["alpha", "beta", "gamma"].iter().position(|p| *p == n).unwrap();
        let applied = |v: [f64; 3]| names.map(|n| v[position(n.as_str())]);
        let singular = if c.is_proper() { [0.0, PI] } else { [FRAC_PI_2, -FRAC_PI_2] };
        for (case, beta_star) in singular.iter().enumerate() {
            assert_eq!(
                kingen::emit::text(&x.singular[case].formulas[1].1),
                ["pi/2", "-pi/2", "0", "pi"][case + 2 * usize::from(c.is_proper())]
            );
            for delta in OFFSETS {
                for side in [1.0, -1.0] {
                    // both sides: outside the formulas' range of beta they return the equivalent angles
                    let beta = beta_star + side * delta;
                    for _ in 0..20 {
                        let product = [rng.gen_range(-PI..PI), beta, rng.gen_range(-PI..PI)];
                        let r = rotation_from_angles(&c, applied(product));
                        // entrywise noise of one rounding (2.2e-16), as a matrix computed elsewhere carries
                        let mut m = rotation_entries(r.matrix());
                        m.iter_mut().flatten().for_each(|e| *e += rng.gen_range(-1.0..1.0) * f64::EPSILON);
                        // the robust formulas: exact to rounding at any distance
                        let d = max_diff(rotation_from_angles(&c, applied(x.angles(&m))).matrix(), r.matrix());
                        assert!(d < TOL, "{} robust, beta = {beta_star} + {delta:e}: {d:e}", c.name());
                        robust_worst = robust_worst.max(d);
                        // the textbook ones: the gimbal-lock case is exact at the singular value; next to it the
                        // switch at 1e-9 leaves an error of about delta (locked) or 1e-16/delta (regular)
                        let tb = x.textbook_angles(&m, 1e-9);
                        let d = max_diff(rotation_from_angles(&c, applied(tb)).matrix(), r.matrix());
                        let bound = 4.0 * (delta + 1e-15 / delta.max(1e-9)) + TOL;
                        assert!(d < bound, "{} textbook, beta = {beta_star} + {delta:e}: {d:e}", c.name());
                        let e = near.entry(format!("{delta:e}")).or_default();
                        *e = e.max(d);
                        if delta == 0.0 {
                            locked_worst = locked_worst.max(d);
                            assert!((tb[0]).abs() < TOL, "alpha = 0 is chosen at gimbal lock");
                        }
                    }
                }
            }
        }
    }
    eprintln!("gimbal lock: robust rebuild error {robust_worst:e} at and next to it; textbook gimbal-lock case at it {locked_worst:e}");
    eprintln!("textbook rebuild error by distance from gimbal lock (switch at 1e-9): {near:?}");
}

#[test]
fn the_locked_case_states_the_determined_combination() {
    // at fixed X-Y-Z beta = pi/2 only gamma - alpha matters: two rotations with the same difference agree
    let c = AngleConvention::from_name("fixed-xyz").unwrap();
    let x = AngleExtraction::derive(c);
    assert_eq!(kingen::emit::text(&x.singular[0].determined), "gamma - alpha");
    let r1 = rotation_from_angles(&c, [0.9, FRAC_PI_2, 0.2]);
    let r2 = rotation_from_angles(&c, [1.4, FRAC_PI_2, 0.7]);
    assert!(max_diff(r1.matrix(), r2.matrix()) < TOL);
}

#[test]
fn quaternion_at_and_next_to_a_half_turn() {
    let mut rng = ChaCha8Rng::seed_from_u64(22);
    let qx = QuaternionExtraction::derive();
    let mut worst = 0.0f64;
    for delta in OFFSETS.into_iter().chain([PI]) {
        for _ in 0..200 {
            // delta = pi: the identity, where the trace branch is best
            let r = Rotation3::from_axis_angle(&random_axis(&mut rng), PI - delta);
            let [w, x, y, z] = qx.quaternion(&rotation_entries(r.matrix()));
            let ours = Quaternion::new(w, x, y, z);
            let theirs = UnitQuaternion::from_rotation_matrix(&r).into_inner();
            let d = (ours - theirs).norm().min((ours + theirs).norm());
            assert!(d < TOL, "pi - {delta:e}: {ours:?} vs {theirs:?}");
            worst = worst.max(d);
            let back = UnitQuaternion::from_quaternion(ours).to_rotation_matrix();
            assert!(max_diff(back.matrix(), r.matrix()) < TOL);
        }
    }
    eprintln!("quaternion next to and at a half turn: max |q - nalgebra's| {worst:e}");
}

#[test]
fn rotation_vector_at_and_next_to_zero_and_a_half_turn() {
    let mut rng = ChaCha8Rng::seed_from_u64(23);
    let rv = RotationVectorExtraction::new();
    assert_eq!(rv.rotation_vector(&rotation_entries(&Matrix3::identity())), [0.0; 3]);
    let (mut small, mut half) = (0.0f64, 0.0f64);
    for _ in 0..200 {
        let k = random_axis(&mut rng);
        // next to zero: r = theta k with a relative error of rounding
        for theta in [1e-3, 1e-6, 1e-9, 1e-12, 1e-15, 1e-100] {
            let r = Rotation3::from_axis_angle(&k, theta);
            let v = Vector3::from(rv.rotation_vector(&rotation_entries(r.matrix())));
            let rel = (v - k.into_inner() * theta).norm() / theta;
            assert!(rel < 1e-12, "theta = {theta:e}: {v:?}, relative error {rel:e}");
            small = small.max(rel);
        }
        // at and next to a half turn
        for delta in OFFSETS {
            let theta = PI - delta;
            let r = Rotation3::from_axis_angle(&k, theta);
            let v = Vector3::from(rv.rotation_vector(&rotation_entries(r.matrix())));
            let expected = k.into_inner() * theta;
            let d = if delta == 0.0 { (v - expected).norm().min((v + expected).norm()) } else { (v - expected).norm() };
            assert!(d < TOL, "pi - {delta:e}: {v:?} vs {expected:?}");
            let theirs = rotation_vector(&r);
            assert!((v - theirs).norm().min((v + theirs).norm()) < TOL, "nalgebra agrees");
            half = half.max(d);
            assert!(max_diff(Rotation3::from_scaled_axis(v).matrix(), r.matrix()) < TOL);
        }
    }
    eprintln!("rotation vector: max relative error near zero {small:e}; max error at and next to a half turn {half:e}");
}
