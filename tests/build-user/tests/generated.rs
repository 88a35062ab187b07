//! The modules `build.rs` generated equal kingen's numeric path on 10,000 random inputs, and the build script
//! asked cargo to rerun it only when the robot file changes (not when a source file of the crate does).

use kingen::numeric::{self, JacobianFrame, NumRobot};
use kingen::sym::Name;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

const SAMPLES: usize = 10_000;

fn reference(robot: kingen::robot::Robot, values: &[(&str, f64)]) -> NumRobot {
    robot.numeric(&|n: Name| values.iter().find(|(k, _)| *k == n.as_str()).map(|(_, v)| *v)).unwrap()
}

fn close(what: &str, got: f64, want: f64) {
    assert!((got - want).abs() <= 1e-12, "{what}: generated {got} vs numeric {want}");
}

#[test]
fn the_builtin_arm_equals_the_numeric_path() {
    let values = [("a2", 0.4318), ("a3", 0.0203), ("d2", 0.15005), ("d4", 0.4318), ("d6", 0.05625)];
    let num = reference(kingen::robot::builtin("puma560").unwrap(), &values);
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    for _ in 0..SAMPLES {
        let q: [f64; 6] = std::array::from_fn(|_| rng.gen_range(-3.0..3.0));
        let (t, r) = (kingen_build_user::puma560::fk(&q), numeric::fk(&num, &q));
        let (j, rj) = (kingen_build_user::puma560::jacobian(&q), numeric::jacobian(&num, &q, JacobianFrame::Base));
        for i in 0..4 {
            for k in 0..4 {
                close("puma560 fk", t[i][k], r[(i, k)]);
            }
        }
        for i in 0..6 {
            for k in 0..6 {
                close("puma560 jacobian", j[i][k], rj[(i, k)]);
            }
        }
    }
}

#[test]
fn the_robot_file_equals_the_numeric_path() {
    let file = concat!(env!("CARGO_MANIFEST_DIR"), "/robots/arm3.toml");
    let mut rng = ChaCha8Rng::seed_from_u64(2);
    for _ in 0..SAMPLES / 100 {
        let p = kingen_build_user::arm3::Params { L2: rng.gen_range(0.1..1.0) };
        let num = reference(kingen::robot::load(file).unwrap(), &[("L2", p.L2)]);
        for _ in 0..100 {
            let q = [rng.gen_range(-3.0..3.0), rng.gen_range(-3.0..3.0), rng.gen_range(-0.5..0.5)];
            let (t, r) = (kingen_build_user::arm3::fk(&q, &p), numeric::fk(&num, &q));
            for i in 0..4 {
                for k in 0..4 {
                    close("arm3 fk", t[i][k], r[(i, k)]);
                }
            }
        }
    }
}

/// Cargo keeps the build script's instructions in `OUT_DIR/../output`: the script names the robot file and
/// nothing else, so editing `src/` does not rerun the derivation.
#[test]
fn the_build_script_reruns_only_for_the_robot_file() {
    let output = std::path::Path::new(env!("OUT_DIR")).join("../output");
    let text = std::fs::read_to_string(&output).unwrap();
    let reruns: Vec<&str> = text.lines().filter_map(|l| l.strip_prefix("cargo:rerun-if-changed=")).collect();
    assert_eq!(reruns, ["robots/arm3.toml"], "{text}");
}
