//! A general chain (a pan-tilt sensor head on a mobile base, given as elementary motions instead of DH rows):
//! the closed-form FK of every frame and the Jacobian built from `Fk.joints` equal the numeric path, here the
//! chain multiplied out directly in nalgebra and differentiated by central differences.

use kingen::kinematics::{forward_kinematics, Fk, Transform};
use kingen::robot::{load, JointKind, Robot};
use kingen::sym::{present, Name, Program, TrigPoly};
use nalgebra::{Isometry3, Matrix3, Translation3, UnitQuaternion, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::collections::BTreeMap;

fn file(name: &str) -> String {
    format!("{}/data/{name}", env!("CARGO_MANIFEST_DIR"))
}

fn t(v: Vector3<f64>) -> Isometry3<f64> {
    Isometry3::from_parts(Translation3::from(v), UnitQuaternion::identity())
}
fn tx(d: f64) -> Isometry3<f64> {
    t(Vector3::new(d, 0.0, 0.0))
}
fn ty(d: f64) -> Isometry3<f64> {
    t(Vector3::new(0.0, d, 0.0))
}
fn tz(d: f64) -> Isometry3<f64> {
    t(Vector3::new(0.0, 0.0, d))
}
fn rot(axis: nalgebra::Unit<Vector3<f64>>, a: f64) -> Isometry3<f64> {
    Isometry3::from_parts(Translation3::identity(), UnitQuaternion::from_axis_angle(&axis, a))
}
fn ry(a: f64) -> Isometry3<f64> {
    rot(Vector3::y_axis(), a)
}
fn rz(a: f64) -> Isometry3<f64> {
    rot(Vector3::z_axis(), a)
}

/// The numeric chains, written out by hand from the two files: (frame after each joint, tool).
fn sensor_head(p: &BTreeMap<&str, f64>, q: &[f64]) -> (Vec<Isometry3<f64>>, Isometry3<f64>) {
    let f1 = tx(p["x"]) * ty(p["y"]) * rz(p["yaw"]) * tz(p["h"]) * rz(q[0]);
    let f2 = f1 * tx(p["a1"]) * ry(q[1]);
    (vec![f1, f2], f2 * tx(p["l"]) * tz(p["c"]))
}
fn mobile_sensor_head(p: &BTreeMap<&str, f64>, q: &[f64]) -> (Vec<Isometry3<f64>>, Isometry3<f64>) {
    let f1 = tx(q[0]);
    let f2 = f1 * ty(q[1]);
    let f3 = f2 * rz(q[2]);
    let f4 = f3 * tz(p["h"]) * rz(q[3]);
    let f5 = f4 * tx(p["a1"]) * ry(q[4] - std::f64::consts::FRAC_PI_2);
    (vec![f1, f2, f3, f4, f5], f5 * tx(p["l"]) * tz(p["c"]))
}

type NumericChain = fn(&BTreeMap<&str, f64>, &[f64]) -> (Vec<Isometry3<f64>>, Isometry3<f64>);

fn pose_entries(t: &Transform) -> Vec<TrigPoly> {
    t.named_entries().into_iter().map(|(_, p)| p).collect()
}

/// The geometric Jacobian `[v; omega]` of the tool origin from the joint axes: `[z x (p - o); z]` for a
/// revolute joint, `[z; 0]` for a prismatic one.
fn jacobian_from_axes(fk: &Fk) -> Vec<[TrigPoly; 6]> {
    let p = &fk.tool.p;
    fk.joints
        .iter()
        .map(|j| {
            let z = &j.axis;
            let zero = TrigPoly::zero;
            match j.kind {
                JointKind::Revolute => {
                    let d: [TrigPoly; 3] = std::array::from_fn(|i| &p[i] - &j.origin[i]);
                    let c = |a: usize, b: usize| &(&z[a] * &d[b]) - &(&z[b] * &d[a]);
                    [c(1, 2), c(2, 0), c(0, 1), z[0].clone(), z[1].clone(), z[2].clone()]
                }
                JointKind::Prismatic => [z[0].clone(), z[1].clone(), z[2].clone(), zero(), zero(), zero()],
            }
        })
        .collect()
}

/// `[v; omega]` by central differences: `v = dp/dq`, `[omega]x = dR/dq R^T`.
fn numeric_jacobian(chain: NumericChain, p: &BTreeMap<&str, f64>, q: &[f64]) -> Vec<[f64; 6]> {
    let h = 1e-5;
    let r0: Matrix3<f64> = chain(p, q).1.rotation.to_rotation_matrix().into_inner();
    (0..q.len())
        .map(|i| {
            let at = |s: f64| {
                let mut qq = q.to_vec();
                qq[i] += s * h;
                chain(p, &qq).1
            };
            let (plus, minus) = (at(1.0), at(-1.0));
            let v = (plus.translation.vector - minus.translation.vector) / (2.0 * h);
            let dr = (plus.rotation.to_rotation_matrix().into_inner()
                - minus.rotation.to_rotation_matrix().into_inner())
                / (2.0 * h);
            let w = dr * r0.transpose();
            [v.x, v.y, v.z, w[(2, 1)], w[(0, 2)], w[(1, 0)]]
        })
        .collect()
}

fn check_chain(robot: &Robot, chain: NumericChain, dof: usize, seed: u64) -> (f64, f64) {
    assert_eq!(robot.dof(), dof);
    let fk = forward_kinematics(robot).unwrap();
    assert_eq!((fk.frames.len(), fk.joints.len()), (dof, dof));
    // one program for every frame, the tool, and the Jacobian
    let mut outputs = Vec::new();
    for (k, f) in fk.frames.iter().chain([&fk.tool]).enumerate() {
        for (e, p) in pose_entries(f).iter().enumerate() {
            outputs.push((format!("T{k}_{e}"), present(p)));
        }
    }
    for (i, col) in jacobian_from_axes(&fk).iter().enumerate() {
        for (r, p) in col.iter().enumerate() {
            outputs.push((format!("J{r}{i}"), present(p)));
        }
    }
    let program = Program::build(robot.joint_names(), outputs);
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let (mut fk_err, mut jac_err) = (0.0f64, 0.0f64);
    for _ in 0..300 {
        let params: BTreeMap<&str, f64> =
            ["x", "y", "yaw", "h", "a1", "l", "c"].iter().map(|n| (*n, rng.gen_range(-2.0..2.0))).collect();
        let q: Vec<f64> = (0..dof).map(|_| rng.gen_range(-3.2..3.2)).collect();
        let mut values: BTreeMap<Name, f64> = params.iter().map(|(n, v)| (Name::new(n).unwrap(), *v)).collect();
        for (i, v) in q.iter().enumerate() {
            values.insert(Name::joint(i + 1), *v);
        }
        let out = program.eval(&|n| values.get(&n).copied()).unwrap();
        let (frames, tool) = chain(&params, &q);
        for (k, iso) in frames.iter().chain([&tool]).enumerate() {
            let m = iso.to_homogeneous();
            for e in 0..12 {
                fk_err = fk_err.max((out[12 * k + e] - m[(e % 3, e / 3)]).abs());
            }
        }
        let jac = numeric_jacobian(chain, &params, &q);
        let base = 12 * (dof + 1);
        for (i, col) in jac.iter().enumerate() {
            for (r, v) in col.iter().enumerate() {
                jac_err = jac_err.max((out[base + 6 * i + r] - v).abs());
            }
        }
    }
    (fk_err, jac_err)
}

#[test]
fn sensor_head_on_a_mobile_base() {
    let robot = load(&file("sensor_head.toml")).unwrap();
    assert_eq!(robot.parameters().iter().map(Name::as_str).collect::<Vec<_>>(), ["a1", "c", "h", "l", "x", "y", "yaw"]);
    let (fk_err, jac_err) = check_chain(&robot, sensor_head, 2, 11);
    eprintln!("sensor head: max |FK - numeric| = {fk_err:e}, max |J - central differences| = {jac_err:e}");
    assert!(fk_err < 1e-12, "FK differs from the numeric chain by {fk_err:e}");
    // central differences with h = 1e-5 are good to about 1e-10
    assert!(jac_err < 1e-8, "Jacobian differs from central differences by {jac_err:e}");
}

#[test]
fn mobile_base_with_prismatic_and_revolute_joints() {
    let robot = load(&file("mobile_sensor_head.toml")).unwrap();
    let kinds: Vec<JointKind> = forward_kinematics(&robot).unwrap().joints.iter().map(|j| j.kind).collect();
    use JointKind::{Prismatic as P, Revolute as R};
    assert_eq!(kinds, [P, P, R, R, R]);
    let (fk_err, jac_err) = check_chain(&robot, mobile_sensor_head, 5, 12);
    eprintln!("mobile sensor head: max |FK - numeric| = {fk_err:e}, max |J - central differences| = {jac_err:e}");
    assert!(fk_err < 1e-12, "FK differs from the numeric chain by {fk_err:e}");
    assert!(jac_err < 1e-8, "Jacobian differs from central differences by {jac_err:e}");
}

#[test]
fn the_commands_work_on_chain_files() {
    use kingen::cli::{eval, fk, Format};
    let path = file("sensor_head.toml");
    let text = fk(&path, Format::Text, None).unwrap();
    assert!(text.lines().count() == 12 && text.starts_with("n_x = "), "{text}");
    assert!(fk(&path, Format::Text, Some(2)).is_ok());
    assert!(fk(&path, Format::Text, Some(3)).unwrap_err().contains("from 1 to 2"));
    let set = "x=0.5,y=-0.25,yaw=0.3,h=1.2,a1=0.1,l=0.2,c=0.05";
    let json: serde_json::Value =
        serde_json::from_str(&eval(&path, "0.4,-0.7", Some(set), None, None).unwrap()).unwrap();
    let p: BTreeMap<&str, f64> =
        [("x", 0.5), ("y", -0.25), ("yaw", 0.3), ("h", 1.2), ("a1", 0.1), ("l", 0.2), ("c", 0.05)]
            .into_iter()
            .collect();
    let m = sensor_head(&p, &[0.4, -0.7]).1.to_homogeneous();
    for i in 0..4 {
        for j in 0..4 {
            let v = json["fk"][i][j].as_f64().unwrap();
            assert!((v - m[(i, j)]).abs() < 1e-12, "fk[{i}][{j}] = {v}, numeric {}", m[(i, j)]);
        }
    }
    // the numeric reference path reads the chain too (`eval --numeric`)
    let numeric: serde_json::Value =
        serde_json::from_str(&kingen::cli::eval_numeric(&path, "0.4,-0.7", Some(set), None, None).unwrap()).unwrap();
    for i in 0..4 {
        for j in 0..4 {
            let v = numeric["fk"][i][j].as_f64().unwrap();
            assert!((v - m[(i, j)]).abs() < 1e-12, "--numeric fk[{i}][{j}] = {v}, hand-written chain {}", m[(i, j)]);
        }
    }
}

#[test]
fn chain_mistakes_are_located_in_the_file() {
    let bad = "name = \"bad\"\nchain = \"Rz(q1) Rx(q1)\"\n";
    let e = kingen::robot::parse_robot(bad, "bad.toml").unwrap_err().to_string();
    assert!(e.starts_with("bad.toml:2:17: chain: Rx(q1): expected q2 next"), "{e}");
    let both = "chain = \"Rz(q1)\"\n[[joint]]\ntype = \"revolute\"\n";
    let e = kingen::robot::parse_robot(both, "both.toml").unwrap_err().to_string();
    assert!(e.contains("either `chain` or [[joint]]"), "{e}");
}
