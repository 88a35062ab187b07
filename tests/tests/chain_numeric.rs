//! The numeric reference path on general chains (robots given as elementary motions instead of DH rows): its
//! `fk`, `fk_all`, `joint_axes` and `jacobian` (both frames) equal the symbolic chain FK and Jacobian evaluated
//! with `TrigPoly::eval`, on 1000 seeded random configurations and parameter sets for each of the two sensor-head
//! files, the PUMA 560 written as a chain (also against the DH numeric path of the built-in `puma560`) and a
//! chain with a base and a tool; the Jacobian also equals central differences of the numeric `fk`; damped least
//! squares IK converges on a chain; `kingen eval --numeric` and `kingen ik --pose` answer for a chain file.

use kingen::kinematics::{forward_kinematics, jacobian, Transform};
use kingen::numeric::{self, DlsOptions, JacobianFrame, NumRobot};
use kingen::robot::{builtin, load, parse_robot, JointKind, Robot};
use kingen::sym::{Name, TrigPoly};
use kingen_tests::kingen_binary;
use nalgebra::{DMatrix, Matrix3, Matrix4, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::collections::BTreeMap;
use std::process::Command;

const SAMPLES: usize = 1000;

/// The standard-DH PUMA 560 (`Rz(theta) Tz(d) Tx(a) Rx(alpha)` per row) as one chain.
const PUMA_CHAIN: &str = "Rz(q1) Rx(-pi/2)  Rz(q2) Tz(d2) Tx(a2)  Rz(q3) Tx(a3) Rx(pi/2)  \
    Rz(q4) Tz(d4) Rx(-pi/2)  Rz(q5) Rx(pi/2)  Rz(q6) Tz(d6)";

fn file(name: &str) -> String {
    format!("{}/data/{name}", env!("CARGO_MANIFEST_DIR"))
}

fn puma_chain() -> Robot {
    parse_robot(&format!("name = \"puma560-chain\"\nchain = \"{PUMA_CHAIN}\""), "puma560-chain").unwrap()
}

/// A chain with a symbolic base and tool, the joints in between: revolute about x, prismatic along y, revolute
/// about y.
fn chain_with_base_and_tool() -> Robot {
    let text = r#"
name = "based"
chain = "Tz(h) Rx(q1 + 0.2) Ty(q2) Tx(l) Ry(q3 - pi/3) Tz(c)"
base = [[0, -1, 0, "bx"], [1, 0, 0, 0], [0, 0, 1, 0.1], [0, 0, 0, 1]]
tool = [[1, 0, 0, 0], [0, 0, -1, 0], [0, 1, 0, "t"], [0, 0, 0, 1]]
"#;
    parse_robot(text, "based.toml").unwrap()
}

fn robots() -> Vec<Robot> {
    vec![
        load(&file("sensor_head.toml")).unwrap(),
        load(&file("mobile_sensor_head.toml")).unwrap(),
        puma_chain(),
        chain_with_base_and_tool(),
    ]
}

/// Random values for every parameter of `robot`, and the same with joint values `q` added.
fn random_values(rng: &mut ChaCha8Rng, robot: &Robot) -> BTreeMap<Name, f64> {
    robot.parameters().into_iter().map(|n| (n, rng.gen_range(-2.0..2.0))).collect()
}

fn random_q(rng: &mut ChaCha8Rng, n: usize) -> Vec<f64> {
    (0..n).map(|_| rng.gen_range(-3.2..3.2)).collect()
}

fn with_q(values: &BTreeMap<Name, f64>, q: &[f64]) -> BTreeMap<Name, f64> {
    let mut out = values.clone();
    out.extend(q.iter().enumerate().map(|(i, v)| (Name::joint(i + 1), *v)));
    out
}

fn numeric_robot(robot: &Robot, values: &BTreeMap<Name, f64>) -> NumRobot {
    robot.numeric(&|n| values.get(&n).copied()).unwrap()
}

fn ev(p: &TrigPoly, values: &BTreeMap<Name, f64>) -> f64 {
    p.eval(&|n| values.get(&n).copied()).unwrap()
}

fn ev_transform(t: &Transform, values: &BTreeMap<Name, f64>) -> Matrix4<f64> {
    let mut m = Matrix4::identity();
    for i in 0..3 {
        for j in 0..3 {
            m[(i, j)] = ev(&t.r[i][j], values);
        }
        m[(i, 3)] = ev(&t.p[i], values);
    }
    m
}

fn ev_jacobian(j: &kingen::kinematics::Jacobian, values: &BTreeMap<Name, f64>) -> DMatrix<f64> {
    DMatrix::from_fn(6, j.dof(), |r, c| ev(&j.columns[c][r], values))
}

fn max_diff<'a>(a: impl IntoIterator<Item = &'a f64>, b: impl IntoIterator<Item = &'a f64>) -> f64 {
    a.into_iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max)
}

/// Largest differences of the numeric path from the symbolic closed forms over `SAMPLES` random inputs:
/// (fk and fk_all, joint axes, Jacobians in both frames).
fn numeric_vs_symbolic(robot: &Robot, seed: u64) -> (f64, f64, f64) {
    let fk = forward_kinematics(robot).unwrap();
    let (jac_base, jac_tool) = (jacobian(&fk, JacobianFrame::Base), jacobian(&fk, JacobianFrame::Tool));
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let (mut fk_err, mut axis_err, mut jac_err) = (0.0f64, 0.0f64, 0.0f64);
    for _ in 0..SAMPLES {
        let params = random_values(&mut rng, robot);
        let num = numeric_robot(robot, &params);
        assert_eq!(num.dof(), robot.dof());
        let q = random_q(&mut rng, robot.dof());
        let values = with_q(&params, &q);

        fk_err = fk_err.max(max_diff(numeric::fk(&num, &q).iter(), ev_transform(&fk.tool, &values).iter()));
        let frames = numeric::fk_all(&num, &q);
        assert_eq!(frames.len(), fk.frames.len());
        for (frame, symbolic) in frames.iter().zip(&fk.frames) {
            fk_err = fk_err.max(max_diff(frame.iter(), ev_transform(symbolic, &values).iter()));
        }
        let axes = numeric::joint_axes(&num, &frames);
        assert_eq!(axes.len(), fk.joints.len());
        for ((axis, symbolic), joint) in axes.iter().zip(&fk.joints).zip(&num.joints) {
            assert_eq!(joint.kind, symbolic.kind);
            let z = Vector3::from_fn(|i, _| ev(&symbolic.axis[i], &values));
            let o = Vector3::from_fn(|i, _| ev(&symbolic.origin[i], &values));
            axis_err = axis_err.max((axis.z - z).amax()).max((axis.origin - o).amax());
        }
        let base = numeric::jacobian(&num, &q, JacobianFrame::Base);
        let tool = numeric::jacobian(&num, &q, JacobianFrame::Tool);
        jac_err = jac_err.max(max_diff(base.iter(), ev_jacobian(&jac_base, &values).iter()));
        jac_err = jac_err.max(max_diff(tool.iter(), ev_jacobian(&jac_tool, &values).iter()));
    }
    (fk_err, axis_err, jac_err)
}

#[test]
fn numeric_chains_equal_the_symbolic_chains() {
    for (k, robot) in robots().iter().enumerate() {
        let (fk_err, axis_err, jac_err) = numeric_vs_symbolic(robot, 100 + k as u64);
        eprintln!("{}: max |numeric - symbolic|: fk {fk_err:e}, axes {axis_err:e}, jacobian {jac_err:e}", robot.name);
        assert!(fk_err < 1e-12, "{}: fk differs by {fk_err:e}", robot.name);
        assert!(axis_err < 1e-12, "{}: joint axes differ by {axis_err:e}", robot.name);
        assert!(jac_err < 1e-12, "{}: jacobian differs by {jac_err:e}", robot.name);
    }
}

#[test]
fn the_puma_as_a_chain_is_the_puma_dh_table() {
    let (chain, dh) = (puma_chain(), builtin("puma560").unwrap());
    assert_eq!(chain.parameters(), dh.parameters());
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let mut err = 0.0f64;
    for _ in 0..SAMPLES {
        let params = random_values(&mut rng, &dh);
        let (num_chain, num_dh) = (numeric_robot(&chain, &params), numeric_robot(&dh, &params));
        assert!(num_chain.chain.is_some() && num_dh.chain.is_none());
        let q = random_q(&mut rng, 6);
        err = err.max(max_diff(numeric::fk(&num_chain, &q).iter(), numeric::fk(&num_dh, &q).iter()));
        for frame in [JacobianFrame::Base, JacobianFrame::Tool] {
            let (a, b) = (numeric::jacobian(&num_chain, &q, frame), numeric::jacobian(&num_dh, &q, frame));
            err = err.max(max_diff(a.iter(), b.iter()));
        }
        // a standard DH row turns about the z axis of the frame before it, which is where the chain's Rz is
        let axes_chain = numeric::joint_axes(&num_chain, &numeric::fk_all(&num_chain, &q));
        let axes_dh = numeric::joint_axes(&num_dh, &numeric::fk_all(&num_dh, &q));
        for (a, b) in axes_chain.iter().zip(&axes_dh) {
            err = err.max((a.z - b.z).amax()).max((a.origin - b.origin).amax());
        }
        let (det_chain, det_dh) =
            (numeric::manipulability_det(&num_chain, &q), numeric::manipulability_det(&num_dh, &q));
        err = err.max((det_chain - det_dh).abs());
    }
    eprintln!("puma560 as a chain vs its DH table, numeric: max difference {err:e}");
    assert!(err < 1e-12, "the chain and the DH table differ by {err:e}");
}

/// `[v; omega]` by central differences of the numeric `fk`: `v = dp/dq`, `[omega]x = dR/dq R^T`.
fn central_differences(num: &NumRobot, q: &[f64]) -> DMatrix<f64> {
    let h = 1e-6;
    let r0: Matrix3<f64> = numeric::fk(num, q).fixed_view::<3, 3>(0, 0).into_owned();
    let mut jac = DMatrix::zeros(6, q.len());
    for i in 0..q.len() {
        let at = |s: f64| {
            let mut qq = q.to_vec();
            qq[i] += s * h;
            numeric::fk(num, &qq)
        };
        let d = (at(1.0) - at(-1.0)) / (2.0 * h);
        let w = d.fixed_view::<3, 3>(0, 0) * r0.transpose();
        let column = [d[(0, 3)], d[(1, 3)], d[(2, 3)], w[(2, 1)], w[(0, 2)], w[(1, 0)]];
        jac.column_mut(i).copy_from_slice(&column);
    }
    jac
}

#[test]
fn numeric_chain_jacobians_equal_central_differences() {
    for (k, robot) in robots().iter().enumerate() {
        let mut rng = ChaCha8Rng::seed_from_u64(200 + k as u64);
        let mut err = 0.0f64;
        for _ in 0..SAMPLES {
            let num = numeric_robot(robot, &random_values(&mut rng, robot));
            let q = random_q(&mut rng, robot.dof());
            let jac = numeric::jacobian(&num, &q, JacobianFrame::Base);
            err = err.max(max_diff(jac.iter(), central_differences(&num, &q).iter()));
        }
        eprintln!("{}: max |J - central differences of fk| = {err:e}", robot.name);
        assert!(err < 1e-6, "{}: the Jacobian differs from central differences by {err:e}", robot.name);
    }
}

#[test]
fn damped_least_squares_reaches_a_pose_of_the_sensor_heads() {
    for (k, name) in ["sensor_head.toml", "mobile_sensor_head.toml"].iter().enumerate() {
        let robot = load(&file(name)).unwrap();
        let mut rng = ChaCha8Rng::seed_from_u64(300 + k as u64);
        let (mut converged, mut iterations) = (0, 0);
        for _ in 0..100 {
            let num = numeric_robot(&robot, &random_values(&mut rng, &robot));
            let q = random_q(&mut rng, robot.dof());
            let target = numeric::fk(&num, &q);
            let seed: Vec<f64> = q.iter().map(|qi| qi + rng.gen_range(-0.2..0.2)).collect();
            let out = numeric::dls_ik(&num, &target, &seed, &DlsOptions::default());
            assert!(out.converged, "{name}: no convergence from {seed:?} to the pose of {q:?}: {out:?}");
            let reached = numeric::fk(&num, &out.q);
            assert!((reached - target).amax() < 1e-9, "{name}: reached {reached}, wanted {target}");
            converged += 1;
            iterations += out.iterations;
        }
        eprintln!("{name}: {converged} of 100 converged, {iterations} iterations in all");
    }
}

#[test]
fn a_chain_carries_no_inertial_data_so_its_links_are_massless() {
    let robot = load(&file("mobile_sensor_head.toml")).unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(400);
    let num = numeric_robot(&robot, &random_values(&mut rng, &robot));
    assert!(num.joints.iter().all(|j| j.mass == 0.0));
    let kinds: Vec<JointKind> = num.joints.iter().map(|j| j.kind).collect();
    use JointKind::{Prismatic as P, Revolute as R};
    assert_eq!(kinds, [P, P, R, R, R]);
    let q = random_q(&mut rng, 5);
    assert_eq!(numeric::rnea(&num, &q, &q, &q).amax(), 0.0);
    assert_eq!(numeric::mass_matrix(&num, &q).amax(), 0.0);
}

#[test]
fn a_parameter_without_a_value_is_named() {
    let robot = load(&file("sensor_head.toml")).unwrap();
    let missing = robot.numeric(&|n| (n.as_str() != "l").then_some(0.5)).unwrap_err();
    assert_eq!(missing.as_str(), "l");
    // a value given for a joint variable does not leak into the chain's constants
    let num = robot.numeric(&|_| Some(0.5)).unwrap();
    let chain = num.chain.as_ref().unwrap();
    let joint_amounts: Vec<f64> = chain.iter().filter(|e| e.joint.is_some()).map(|e| e.amount).collect();
    assert_eq!(joint_amounts, [0.0, 0.0]);
}

// ---------------------------------------------------------------------------------------------------------
// The command line

const SET: &str = "x=0.5,y=-0.25,yaw=0.3,h=1.2,a1=0.1,l=0.2,c=0.05";

fn matrix(json: &serde_json::Value, rows: usize, cols: usize) -> DMatrix<f64> {
    DMatrix::from_fn(rows, cols, |i, j| json[i][j].as_f64().unwrap_or_else(|| panic!("[{i}][{j}] in {json}")))
}

#[test]
fn eval_numeric_on_a_chain_file_prints_the_numeric_answer() {
    let path = file("sensor_head.toml");
    let q = "0.4,-0.7";
    let out =
        Command::new(kingen_binary()).args(["eval", &path, "--q", q, "--set", SET, "--numeric"]).output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{stderr}");
    assert!(stderr.is_empty(), "{stderr}");
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let (fk, jac) = (matrix(&json["fk"], 4, 4), matrix(&json["jacobian"], 6, 2));

    let robot = load(&path).unwrap();
    let values: BTreeMap<Name, f64> = SET
        .split(',')
        .map(|kv| kv.split_once('=').unwrap())
        .map(|(k, v)| (Name::new(k).unwrap(), v.parse().unwrap()))
        .collect();
    let num = numeric_robot(&robot, &values);
    let q = [0.4, -0.7];
    assert!((&fk - numeric::fk(&num, &q)).amax() < 1e-15);
    assert!((&jac - numeric::jacobian(&num, &q, JacobianFrame::Base)).amax() < 1e-15);

    // and it agrees with the closed form that plain `eval` prints
    let closed: serde_json::Value =
        serde_json::from_str(&kingen::cli::eval(&path, "0.4,-0.7", Some(SET), None, None).unwrap()).unwrap();
    assert!((matrix(&closed["fk"], 4, 4) - &fk).amax() < 1e-12);
    assert!((matrix(&closed["jacobian"], 6, 2) - jac).amax() < 1e-12);
}

#[test]
fn eval_numeric_on_a_chain_names_a_missing_value_and_refuses_rates() {
    let path = file("sensor_head.toml");
    let run = |extra: &[&str]| {
        let out =
            Command::new(kingen_binary()).args(["eval", &path, "--q", "0.4,-0.7", "--numeric"]).args(extra).output();
        let out = out.unwrap();
        (out.status.code(), String::from_utf8(out.stderr).unwrap())
    };
    let (code, stderr) = run(&["--set", "x=0.5"]);
    assert_eq!(code, Some(2));
    assert_eq!(stderr.lines().count(), 1, "{stderr}");
    assert!(stderr.contains("`y` has no value"), "{stderr}");
    let (code, stderr) = run(&["--set", SET, "--qd", "1,2"]);
    assert_eq!(code, Some(2));
    assert!(stderr.contains("no inertial data"), "{stderr}");
}

#[test]
fn ik_with_a_pose_on_a_chain_file_gives_the_numeric_solutions() {
    let path = file("sensor_head.toml");
    let robot = load(&path).unwrap();
    let values: BTreeMap<Name, f64> = SET
        .split(',')
        .map(|kv| kv.split_once('=').unwrap())
        .map(|(k, v)| (Name::new(k).unwrap(), v.parse().unwrap()))
        .collect();
    let num = numeric_robot(&robot, &values);
    let target = numeric::fk(&num, &[0.4, -0.7]);
    let pose: Vec<String> =
        (0..3).flat_map(|i| (0..4).map(move |j| (i, j))).map(|(i, j)| target[(i, j)].to_string()).collect();
    let out = kingen::cli::ik(&path, kingen::cli::Format::Json, Some(&pose.join(",")), Some(SET)).unwrap();
    let json: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(json["method"], "numeric");
    let solutions = json["solutions"].as_array().unwrap();
    assert!(!solutions.is_empty(), "{out}");
    for s in solutions {
        let q: Vec<f64> = s["q"].as_array().unwrap().iter().map(|v| v.as_f64().unwrap()).collect();
        assert!((numeric::fk(&num, &q) - target).amax() < 1e-9, "{q:?} does not reach the pose: {out}");
    }
}
