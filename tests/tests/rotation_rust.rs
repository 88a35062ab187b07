//! `kingen rotation NAME --format rust`: the generated modules are straight-line code that compiles, the checked-in
//! copies in `tests/src/generated/` are what kingen emits today (byte for byte), and on 10,000 seeded random
//! rotations (and at and next to every singular case) the generated functions agree with nalgebra and with the
//! library's extraction (`AngleExtraction::angles`, `QuaternionExtraction::quaternion`,
//! `RotationVectorExtraction::rotation_vector`) within 1e-12. The 22 conventions without a checked-in copy are
//! checked through their kernels' programs, which the emitter writes out one binding per line.

#[path = "../src/generated/euler_zyz.rs"]
#[rustfmt::skip] // byte for byte what kingen emits
mod euler_zyz;
#[path = "../src/generated/quaternion.rs"]
#[rustfmt::skip] // byte for byte what kingen emits
mod quaternion;
#[path = "../src/generated/rotation_vector.rs"]
#[rustfmt::skip] // byte for byte what kingen emits
mod rotation_vector;
#[path = "../src/generated/rpy.rs"]
#[rustfmt::skip] // byte for byte what kingen emits
mod rpy;

use kingen::emit::module::{Kernel, RustOptions, Scalar, Trig};
use kingen::emit::rotation::{rotation_file, rotation_kernels};
use kingen::kinematics::{
    AngleConvention, AngleExtraction, NamedRotation, QuaternionExtraction, RotationVectorExtraction,
};
use kingen::numeric::{rotation_entries, rotation_from_angles};
use nalgebra::{Matrix3, Quaternion, Rotation3, UnitQuaternion, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::f64::consts::{FRAC_PI_2, PI};
use std::process::Command;

const N: usize = 10_000;
const TOL: f64 = 1e-12;

type M3 = [[f64; 3]; 3];

fn max_diff(a: &M3, b: &M3) -> f64 {
    (0..9).map(|k| (a[k / 3][k % 3] - b[k / 3][k % 3]).abs()).fold(0.0, f64::max)
}

/// The difference of two angles, modulo 2 pi (`pi` and `-pi` are the same angle).
fn angle_diff(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(2.0 * PI);
    d.min(2.0 * PI - d)
}

fn convention(name: &str) -> AngleConvention {
    match NamedRotation::from_name(name) {
        Some(NamedRotation::Angles(c)) => c,
        other => panic!("{name}: {other:?}"),
    }
}

/// nalgebra's matrix for the product-order angles `[alpha, beta, gamma]`.
fn nalgebra_matrix(c: &AngleConvention, a: [f64; 3]) -> M3 {
    // rotation_from_angles takes the angles in the order the rotations are applied
    let applied = match c.kind {
        kingen::kinematics::AngleKind::Fixed => [a[2], a[1], a[0]],
        kingen::kinematics::AngleKind::Euler => a,
    };
    rotation_entries(rotation_from_angles(c, applied).matrix())
}

/// The middle angle at each gimbal lock and 1e-9 beside it, for a Tait–Bryan or a proper order.
fn beta_near_locks(proper: bool) -> Vec<f64> {
    let locks = if proper { [0.0, PI] } else { [FRAC_PI_2, -FRAC_PI_2] };
    locks.iter().flat_map(|b| [*b, b + 1e-9, b - 1e-9]).collect()
}

/// Random product-order angles: `N` spread over the whole range, then every lock (and 1e-9 off) with random
/// outer angles.
fn random_angles(seed: u64, proper: bool) -> Vec<[f64; 3]> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut out: Vec<[f64; 3]> = (0..N)
        .map(|_| {
            let beta = if proper { rng.gen_range(0.0..PI) } else { rng.gen_range(-FRAC_PI_2..FRAC_PI_2) };
            [rng.gen_range(-PI..PI), beta, rng.gen_range(-PI..PI)]
        })
        .collect();
    for beta in beta_near_locks(proper) {
        for _ in 0..200 {
            out.push([rng.gen_range(-PI..PI), beta, rng.gen_range(-PI..PI)]);
        }
        out.push([0.0, beta, 0.0]);
    }
    out
}

/// The checks on one convention: `matrix` is nalgebra's, `matrix(angles(R)) = R`, `angles` is the library's.
fn check_angles(name: &str, matrix: &dyn Fn(&[f64; 3]) -> M3, angles: &dyn Fn(&M3) -> [f64; 3], n: usize) {
    let c = convention(name);
    let lib = AngleExtraction::derive(c);
    let mut worst = [0.0f64; 3];
    for (k, a) in random_angles(7, c.is_proper()).into_iter().enumerate().filter(|(k, _)| *k < n || *k >= N) {
        let m = matrix(&a);
        let reference = nalgebra_matrix(&c, a);
        let got = angles(&m);
        let expected = lib.angles(&m);
        let d = [
            max_diff(&m, &reference),
            max_diff(&matrix(&got), &m),
            (0..3).map(|i| angle_diff(got[i], expected[i])).fold(0.0, f64::max),
        ];
        for i in 0..3 {
            worst[i] = worst[i].max(d[i]);
        }
        assert!(d[0] < TOL, "{name} #{k} {a:?}: matrix differs from nalgebra's by {}", d[0]);
        assert!(d[1] < TOL, "{name} #{k} {a:?}: matrix(angles(R)) differs from R by {}", d[1]);
        assert!(d[2] < TOL, "{name} #{k} {a:?}: angles {got:?}, the library's {expected:?}");
    }
    assert!(worst.iter().all(|w| w.is_finite()), "{name}: {worst:?}");
}

/// `matrix`/`angles` of a kernel pair, evaluated through the kernels' programs.
fn program_fn<const I: usize, const O: usize>(k: &Kernel) -> impl Fn(&[f64; I]) -> [f64; O] + '_ {
    move |x: &[f64; I]| {
        let names = &k.args[0].elements;
        let out = k.program.eval(&|n| names.iter().position(|m| *m == n).map(|i| x[i])).expect("every input given");
        std::array::from_fn(|i| out[i])
    }
}

fn flat(m: &M3) -> [f64; 9] {
    std::array::from_fn(|k| m[k / 3][k % 3])
}

fn rows(v: [f64; 9]) -> M3 {
    std::array::from_fn(|i| std::array::from_fn(|j| v[3 * i + j]))
}

#[test]
fn generated_rpy_and_euler_zyz_agree_with_nalgebra_and_the_library() {
    check_angles("rpy", &rpy::matrix, &rpy::angles, N);
    check_angles("euler-zyz", &euler_zyz::matrix, &euler_zyz::angles, N);
}

#[test]
fn every_convention_through_its_kernels() {
    for c in AngleConvention::all() {
        let ks = rotation_kernels(NamedRotation::Angles(c)).unwrap();
        let (m, a) = (program_fn::<3, 9>(&ks[0]), program_fn::<9, 3>(&ks[1]));
        check_angles(&c.name(), &|x| rows(m(x)), &|r| a(&flat(r)), 500);
    }
}

#[test]
fn exact_gimbal_lock_matrices() {
    // entries that are exact zeros (and signed zeros), as a user's matrix may have: R_y(+-pi/2) between
    // elementary rotations built from exact cos/sin pairs
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    let c = convention("rpy");
    let lib = AngleExtraction::derive(c);
    for _ in 0..1000 {
        let (a, g) = (rng.gen_range(-PI..PI), rng.gen_range(-PI..PI));
        for s in [1.0, -1.0] {
            let rz = Matrix3::new(a.cos(), -a.sin(), 0.0, a.sin(), a.cos(), 0.0, 0.0, 0.0, 1.0);
            let ry = Matrix3::new(0.0, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, 0.0);
            let rx = Matrix3::new(1.0, 0.0, 0.0, 0.0, g.cos(), -g.sin(), 0.0, g.sin(), g.cos());
            let m = rotation_entries(&(rz * ry * rx));
            let got = rpy::angles(&m);
            assert!(max_diff(&rpy::matrix(&got), &m) < TOL, "{m:?}: {got:?}");
            let expected = lib.angles(&m);
            assert!((0..3).all(|i| angle_diff(got[i], expected[i]) < TOL), "{m:?}: {got:?} vs {expected:?}");
        }
    }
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

/// Random rotations, then the special ones: the identity, half turns about each axis and a random one, quarter
/// turns (two radicands tie), and rotations by 1e-9 and pi - 1e-9.
fn test_rotations(seed: u64) -> Vec<UnitQuaternion<f64>> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut out: Vec<UnitQuaternion<f64>> = (0..N).map(|_| random_unit_quaternion(&mut rng)).collect();
    let axes = [Vector3::x_axis(), Vector3::y_axis(), Vector3::z_axis()];
    out.push(UnitQuaternion::identity());
    for axis in axes {
        for angle in [PI, FRAC_PI_2, -FRAC_PI_2, 1e-9, PI - 1e-9] {
            out.push(UnitQuaternion::from_axis_angle(&axis, angle));
        }
    }
    for _ in 0..200 {
        let axis = random_unit_quaternion(&mut rng).axis().unwrap_or(Vector3::x_axis());
        for angle in [PI, 1e-9, PI - 1e-9, 1e-300] {
            out.push(UnitQuaternion::from_axis_angle(&axis, angle));
        }
    }
    out
}

/// `matrix(q)` is nalgebra's, `quaternion` is the library's and rebuilds the rotation.
fn check_quaternion(matrix: &dyn Fn(&[f64; 4]) -> M3, quaternion: &dyn Fn(&M3) -> [f64; 4]) {
    let lib = QuaternionExtraction::derive();
    for (k, uq) in test_rotations(3).into_iter().enumerate() {
        let q = [uq.w, uq.i, uq.j, uq.k];
        let m = matrix(&q);
        let reference = rotation_entries(uq.to_rotation_matrix().matrix());
        assert!(max_diff(&m, &reference) < TOL, "#{k} {q:?}: matrix {m:?}, nalgebra {reference:?}");
        let got = quaternion(&m);
        let expected = lib.quaternion(&m);
        assert!((0..4).all(|i| (got[i] - expected[i]).abs() < TOL), "#{k} {q:?}: {got:?}, the library {expected:?}");
        assert!(max_diff(&matrix(&got), &m) < TOL, "#{k} {q:?}: matrix(quaternion(R)) != R");
    }
}

#[test]
fn quaternion_agrees_with_nalgebra_and_the_library() {
    check_quaternion(&quaternion::matrix, &quaternion::quaternion);
    let ks = rotation_kernels(NamedRotation::Quaternion).unwrap();
    let (m, q) = (program_fn::<4, 9>(&ks[0]), program_fn::<9, 4>(&ks[1]));
    check_quaternion(&|x| rows(m(x)), &|r| q(&flat(r)));
}

/// `matrix(v)` is nalgebra's, `rotation_vector` is the library's, finite, and rebuilds the rotation.
fn check_rotation_vector(matrix: &dyn Fn(&[f64; 3]) -> M3, rotation_vector: &dyn Fn(&M3) -> [f64; 3]) {
    let lib = RotationVectorExtraction::new();
    for (k, uq) in test_rotations(5).into_iter().enumerate() {
        let v = uq.scaled_axis();
        let v = [v.x, v.y, v.z];
        let m = matrix(&v);
        let reference = rotation_entries(Rotation3::from_scaled_axis(Vector3::from(v)).matrix());
        assert!(max_diff(&m, &reference) < TOL, "#{k} {v:?}: matrix {m:?}, nalgebra {reference:?}");
        let got = rotation_vector(&m);
        let expected = lib.rotation_vector(&m);
        assert!((0..3).all(|i| (got[i] - expected[i]).abs() < TOL), "#{k} {v:?}: {got:?}, the library {expected:?}");
        assert!(max_diff(&matrix(&got), &m) < TOL, "#{k} {v:?}: matrix(rotation_vector(R)) != R");
    }
    // the zero vector is the identity, and back
    assert_eq!(matrix(&[0.0; 3]), [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]);
    assert_eq!(rotation_vector(&matrix(&[0.0; 3])), [0.0; 3]);
}

#[test]
fn rotation_vector_agrees_with_nalgebra_and_the_library() {
    check_rotation_vector(&rotation_vector::matrix, &rotation_vector::rotation_vector);
    let ks = rotation_kernels(NamedRotation::AxisAngle).unwrap();
    let (m, v) = (program_fn::<3, 9>(&ks[0]), program_fn::<9, 3>(&ks[1]));
    check_rotation_vector(&|x| rows(m(x)), &|r| v(&flat(r)));
}

/// Every name with a generated form (aliases left out).
fn generated_names() -> Vec<String> {
    NamedRotation::list().into_iter().map(|(n, _)| n).filter(|n| !matches!(n.as_str(), "rx" | "ry" | "rz")).collect()
}

const OPTION_SETS: [RustOptions; 3] = [
    RustOptions {
        scalar: Scalar::F64,
        trig: Trig::Fast,
        no_std: false,
        source_consts: false,
        batch: false,
        fma: false,
    },
    RustOptions { scalar: Scalar::F32, trig: Trig::Std, no_std: false, source_consts: false, batch: false, fma: false },
    RustOptions { scalar: Scalar::F32, trig: Trig::Fast, no_std: true, source_consts: false, batch: false, fma: false },
];

#[test]
fn the_checked_in_modules_are_what_kingen_emits() {
    let files = [
        ("rpy", include_str!("../src/generated/rpy.rs"), "rpy.rs"),
        ("euler-zyz", include_str!("../src/generated/euler_zyz.rs"), "euler_zyz.rs"),
        ("quaternion", include_str!("../src/generated/quaternion.rs"), "quaternion.rs"),
        ("rotation-vector", include_str!("../src/generated/rotation_vector.rs"), "rotation_vector.rs"),
    ];
    for (name, checked_in, file) in files {
        let now = rotation_file(NamedRotation::from_name(name).unwrap(), name, &RustOptions::default()).unwrap();
        assert!(
            now == checked_in,
            "tests/src/generated/{file} is stale: after reviewing the change, regenerate it with \
             `kingen rotation {name} --format rust -o tests/src/generated/{file}`"
        );
    }
}

#[test]
fn straight_line_code_only() {
    for name in generated_names() {
        for opts in &OPTION_SETS {
            let src = rotation_file(NamedRotation::from_name(&name).unwrap(), &name, opts).unwrap();
            assert!(src.starts_with("// @generated by kingen"), "{name}");
            // `sincos_all`'s fixed-length lane walk is the one loop; it is unrolled (generated-demo's branch_free
            // test checks the machine code), so it is left out here
            let src = match src.find("fn sincos_all") {
                Some(at) => {
                    let end = at + src[at..].find("\n}\n").unwrap();
                    format!("{}{}", &src[..at], &src[end..])
                }
                None => src,
            };
            let code: String = src.lines().filter(|l| !l.trim_start().starts_with("//")).collect::<Vec<_>>().join("\n");
            for banned in ["if ", "match ", "for ", "while ", "loop ", "panic", "unwrap", "expect(", "Vec", "unsafe"] {
                assert!(!code.contains(banned), "{name} {opts:?}: `{banned}` in\n{code}");
            }
            if opts.no_std {
                assert!(!code.contains(".sqrt()") && !code.contains("std::"), "{name}: std in a no_std module");
            }
        }
    }
    let err = rotation_kernels(NamedRotation::from_name("rx").unwrap()).unwrap_err();
    assert!(err.contains("rx, ry, rz"), "{err}");
}

/// Every module (f64 fast, f32 std) compiles as a library crate with warnings denied.
#[test]
fn every_module_compiles() {
    let dir = std::env::temp_dir().join(format!("kingen-rotation-rust-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut lib = String::from("#![deny(warnings)]\n");
    for (i, name) in generated_names().iter().enumerate() {
        for (j, opts) in OPTION_SETS[..2].iter().enumerate() {
            let src = rotation_file(NamedRotation::from_name(name).unwrap(), name, opts).unwrap();
            std::fs::write(dir.join(format!("m{i}_{j}.rs")), src).unwrap();
            lib.push_str(&format!("pub mod m{i}_{j};\n"));
        }
    }
    std::fs::write(dir.join("lib.rs"), lib).unwrap();
    let out = Command::new(std::env::var("RUSTC").unwrap_or_else(|_| "rustc".into()))
        .args(["--edition", "2021", "--crate-type", "lib", "--emit", "metadata", "--crate-name", "rotations"])
        .arg("--out-dir")
        .arg(&dir)
        .arg(dir.join("lib.rs"))
        .output()
        .expect("rustc runs");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "rustc failed:\n{stderr}");
    let _ = std::fs::remove_dir_all(&dir);
}

fn run(args: &[&str]) -> (Option<i32>, String, String) {
    kingen_tests::run_kingen(args)
}

#[test]
fn from_the_command_line() {
    let (code, out, _) = run(&["rotation", "euler-zyz", "--format", "rust"]);
    assert_eq!((code, out.as_str()), (Some(0), include_str!("../src/generated/euler_zyz.rs")));
    let (code, out, _) = run(&["rotation", "rpy", "--format", "rust", "--scalar", "f32", "--no-std"]);
    assert_eq!(code, Some(0));
    assert!(out.contains("pub fn angles(r: &[[f32; 3]; 3]) -> [f32; 3]") && out.contains("::libm::sqrtf"), "{out}");
    // the argument parser knows the choices
    let (code, _, err) = run(&["rotation", "rpy", "--format", "rust", "--scalar", "f16"]);
    assert_eq!(code, Some(2));
    assert!(err.contains("invalid value 'f16' for '--scalar <SCALAR>'") && err.contains("f64, f32"), "{err}");
    for (args, says) in [
        (&["rotation", "rpy", "--format", "rust", "--trig", "std", "--no-std"][..], "no_std"),
        (&["rotation", "rz", "--format", "rust"][..], "no generated form"),
    ] {
        let (code, out, err) = run(args);
        assert_eq!((code, out.as_str()), (Some(2), ""), "{args:?}");
        assert!(err.starts_with("kingen: error: ") && err.contains(says) && err.lines().count() == 1, "{err}");
    }
}
