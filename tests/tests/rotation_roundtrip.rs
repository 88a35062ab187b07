//! Every symbolic rotation conversion against nalgebra on 10,000 random rotations, within 1e-12: the derived
//! matrices of all 24 fixed/Euler conventions, Rodrigues and the unit quaternion, and the extraction formulas
//! back (angles, quaternion, rotation vector), checked by rebuilding the rotation with nalgebra and by
//! comparing with nalgebra's own conversions.

use kingen::kinematics::rotation::quaternion_symbols;
use kingen::kinematics::{
    AngleConvention, AngleExtraction, NamedRotation, QuaternionExtraction, Rot3, RotationVectorExtraction,
};
use kingen::numeric::{angles_from_rotation, rotation_entries, rotation_from_angles, rotation_vector};
use kingen::sym::{present, Name, Program};
use nalgebra::{Matrix3, Quaternion, Rotation3, Unit, UnitQuaternion, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::f64::consts::PI;

const N: usize = 10_000;
const TOL: f64 = 1e-12;

fn program(m: &Rot3, inputs: &[&str]) -> Program {
    let outputs = (0..9).map(|k| (format!("r{k}"), present(&m[k / 3][k % 3]))).collect();
    Program::build(inputs.iter().map(|n| Name::new(n).unwrap()).collect(), outputs)
}

fn eval(p: &Program, values: &[(&str, f64)]) -> Matrix3<f64> {
    let out = p.eval(&|n| values.iter().find(|(k, _)| *k == n.as_str()).map(|(_, v)| *v)).unwrap();
    Matrix3::from_row_slice(&out)
}

fn random_unit_quaternion(rng: &mut ChaCha8Rng) -> UnitQuaternion<f64> {
    loop {
        let q = Quaternion::new(
            rng.gen_range(-1.0..1.0),
            rng.gen_range(-1.0..1.0),
            rng.gen_range(-1.0..1.0),
            rng.gen_range(-1.0..1.0),
        );
        if (0.01..1.0).contains(&q.norm()) {
            return UnitQuaternion::from_quaternion(q);
        }
    }
}

fn random_rotations(seed: u64) -> Vec<Rotation3<f64>> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    (0..N).map(|_| random_unit_quaternion(&mut rng).to_rotation_matrix()).collect()
}

fn max_diff(a: &Matrix3<f64>, b: &Matrix3<f64>) -> f64 {
    (a - b).abs().max()
}

/// The difference of two angles, modulo 2 pi.
fn angle_diff(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(2.0 * PI);
    d.min(2.0 * PI - d)
}

#[test]
fn derived_matrices_equal_nalgebras() {
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    let mut worst = 0.0f64;
    for c in AngleConvention::all() {
        let names = c.angle_names();
        let p = program(&c.matrix(), &["alpha", "beta", "gamma"]);
        for _ in 0..N {
            let angles: [f64; 3] = std::array::from_fn(|_| rng.gen_range(-PI..PI));
            let values: Vec<(&str, f64)> = names.iter().zip(angles).map(|(n, v)| (n.as_str(), v)).collect();
            let d = max_diff(&eval(&p, &values), rotation_from_angles(&c, angles).matrix());
            assert!(d < TOL, "{} at {angles:?}: {d:e}", c.name());
            worst = worst.max(d);
        }
    }
    // the lecture's fixed X-Y-Z is nalgebra's roll-pitch-yaw
    let rpy = program(&NamedRotation::from_name("rpy").unwrap().matrix(), &[]);
    let (g, b, a) = (0.3, -1.1, 2.5);
    let d = max_diff(
        &eval(&rpy, &[("gamma", g), ("beta", b), ("alpha", a)]),
        Rotation3::from_euler_angles(g, b, a).matrix(),
    );
    assert!(d < TOL);

    let axis_angle = program(&NamedRotation::AxisAngle.matrix(), &[]);
    let quaternion = program(&NamedRotation::Quaternion.matrix(), &[]);
    let q_names = quaternion_symbols().map(|s| s.to_string());
    for _ in 0..N {
        let axis = Unit::new_normalize(Vector3::new(
            rng.gen_range(-1.0..1.0),
            rng.gen_range(-1.0..1.0),
            rng.gen_range(-1.0..1.0),
        ));
        let theta = rng.gen_range(-PI..PI);
        let values = [("kx", axis.x), ("ky", axis.y), ("kz", axis.z), ("theta", theta)];
        let d = max_diff(&eval(&axis_angle, &values), Rotation3::from_axis_angle(&axis, theta).matrix());
        assert!(d < TOL, "Rodrigues: {d:e}");
        worst = worst.max(d);
        let q = random_unit_quaternion(&mut rng);
        let values: Vec<(&str, f64)> = q_names.iter().map(String::as_str).zip([q.w, q.i, q.j, q.k]).collect();
        let d = max_diff(&eval(&quaternion, &values), q.to_rotation_matrix().matrix());
        assert!(d < TOL, "quaternion: {d:e}");
        worst = worst.max(d);
    }
    eprintln!(
        "matrices: max |symbolic - nalgebra| = {worst:e} over 24 x {N} angle triples, {N} axis-angles, {N} quaternions"
    );
}

#[test]
fn angle_extraction_round_trips() {
    let rotations = random_rotations(2);
    let (mut rebuild, mut textbook, mut angles) = (0.0f64, 0.0f64, 0.0f64);
    for c in AngleConvention::all() {
        let x = AngleExtraction::derive(c);
        let names = c.angle_names();
        // product order [alpha, beta, gamma] -> application order
        let applied =
            |v: [f64; 3]| names.map(|n| v[["alpha", "beta", "gamma"].iter().position(|p| *p == n.as_str()).unwrap()]);
        for r in &rotations {
            let m = rotation_entries(r.matrix());
            let robust = applied(x.angles(&m));
            let d = max_diff(rotation_from_angles(&c, robust).matrix(), r.matrix());
            assert!(d < TOL, "{} robust: {d:e}", c.name());
            rebuild = rebuild.max(d);
            let tb = applied(x.textbook_angles(&m, 1e-9));
            let d = max_diff(rotation_from_angles(&c, tb).matrix(), r.matrix());
            assert!(d < TOL, "{} textbook: {d:e}", c.name());
            textbook = textbook.max(d);
            // nalgebra's own angles (Tait–Bryan orders), away from gimbal lock where both are well conditioned
            if let Some((theirs, observable)) = angles_from_rotation(&c, r) {
                let middle = robust[1];
                if observable && middle.cos().abs() > 1e-3 {
                    for k in 0..3 {
                        let d = angle_diff(tb[k], theirs[k]);
                        assert!(d < TOL, "{} angle {k}: ours {tb:?}, nalgebra {theirs:?}", c.name());
                        angles = angles.max(d);
                    }
                }
            }
        }
    }
    eprintln!("angles: max rebuild error robust {rebuild:e}, textbook {textbook:e}; max |angle - nalgebra's| {angles:e} (24 conventions x {N})");
}

#[test]
fn quaternion_and_rotation_vector_round_trip() {
    let rotations = random_rotations(3);
    let qx = QuaternionExtraction::derive();
    let rv = RotationVectorExtraction::new();
    let (mut q_err, mut r_err, mut rebuild) = (0.0f64, 0.0f64, 0.0f64);
    for r in &rotations {
        let m = rotation_entries(r.matrix());
        let [w, x, y, z] = qx.quaternion(&m);
        let theirs = UnitQuaternion::from_rotation_matrix(r);
        let ours = Quaternion::new(w, x, y, z);
        let d = (ours - theirs.into_inner()).norm().min((ours + theirs.into_inner()).norm());
        assert!(d < TOL, "quaternion {ours:?} vs nalgebra {theirs:?}");
        q_err = q_err.max(d);
        let v = Vector3::from(rv.rotation_vector(&m));
        let theirs = rotation_vector(r);
        // at a half turn r and -r are the same rotation; elsewhere the vector is unique
        let d = (v - theirs).norm().min(if v.norm() > PI - 1e-6 { (v + theirs).norm() } else { f64::INFINITY });
        assert!(d < TOL, "rotation vector {v:?} vs nalgebra {theirs:?}");
        r_err = r_err.max(d);
        let back = max_diff(Rotation3::from_scaled_axis(v).matrix(), r.matrix());
        assert!(back < TOL);
        rebuild = rebuild.max(back);
    }
    eprintln!("quaternion: max |q - nalgebra's| {q_err:e}; rotation vector: max |r - nalgebra's| {r_err:e}, rebuild {rebuild:e} ({N} rotations)");
}
