//! Forward dynamics: the derived program (Newton–Euler, then an unrolled `L D L^T` of `M`) against the numeric
//! path on random inputs — Newton–Euler's `tau` of its accelerations gives the torques back, and it equals the
//! articulated-body algorithm (which shares nothing with a mass matrix) — on the arms with inertial data, a chain
//! file with bodies, and the PUMA stretched out, where `M` is at its worst conditioned; the closed form printed
//! by `kingen dynamics planar2r-dyn --what forward` read back and evaluated; and the commands' errors.

use kingen::cli::{self, Format, Method};
use kingen::dynamics::{forward_dynamics_program, qd, torque_input};
use kingen::numeric::{forward_dynamics, rnea, NumRobot};
use kingen::robot::{builtin, load, Robot};
use kingen::sym::{parse, Name, Program};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::collections::BTreeMap;

fn program_qdd(p: &Program, values: &BTreeMap<Name, f64>, q: &[f64], qdot: &[f64], tau: &[f64]) -> Vec<f64> {
    let mut v = values.clone();
    for i in 0..q.len() {
        v.insert(Name::joint(i + 1), q[i]);
        v.insert(qd(i + 1), qdot[i]);
        v.insert(torque_input(i + 1), tau[i]);
    }
    p.eval(&|n| v.get(&n).copied()).unwrap()
}

fn close(a: &[f64], b: &[f64], what: &str) {
    let scale = 1.0 + b.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    for (x, y) in a.iter().zip(b) {
        assert!((x - y).abs() <= 1e-9 * scale, "{what}: {a:?} vs {b:?}");
    }
}

/// `count` random `(q, qd, tau)` through the program, against Newton–Euler and the articulated-body algorithm.
fn check(robot: &Robot, values: &BTreeMap<Name, f64>, count: usize, seed: u64) {
    let program = forward_dynamics_program(robot).unwrap();
    let num: NumRobot = robot.numeric(&|n| values.get(&n).copied()).unwrap();
    let n = robot.dof();
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    for _ in 0..count {
        let q: Vec<f64> = (0..n).map(|_| rng.gen_range(-3.1..3.1)).collect();
        let rates: Vec<f64> = (0..n).map(|_| rng.gen_range(-2.0..2.0)).collect();
        let tau: Vec<f64> = (0..n).map(|_| rng.gen_range(-20.0..20.0)).collect();
        let qdd = program_qdd(&program, values, &q, &rates, &tau);
        assert!(qdd.iter().all(|x| x.is_finite()), "{}: {qdd:?}", robot.name);
        let back: Vec<f64> = rnea(&num, &q, &rates, &qdd).iter().copied().collect();
        close(&back, &tau, &format!("{}: tau(qdd(tau)) at q = {q:?}", robot.name));
        let aba: Vec<f64> = forward_dynamics(&num, &q, &rates, &tau).iter().copied().collect();
        close(&qdd, &aba, &format!("{}: against ABA at q = {q:?}", robot.name));
    }
}

#[test]
fn the_program_inverts_newton_euler_and_equals_the_articulated_body_algorithm() {
    check(&builtin("puma560-dyn").unwrap(), &BTreeMap::new(), 10_000, 1);
    let planar = builtin("planar2r-dyn").unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(2);
    let values: BTreeMap<Name, f64> = planar.parameters().into_iter().map(|p| (p, rng.gen_range(0.2..2.0))).collect();
    check(&planar, &values, 10_000, 3);
    let chain = load(&format!("{}/../tests/data/puma560_dyn_chain.toml", env!("CARGO_MANIFEST_DIR"))).unwrap();
    check(&chain, &BTreeMap::new(), 1_000, 4);
}

#[test]
fn the_puma_stretched_out_is_solved_as_well() {
    // the arm straight up (q2 = -pi/2, q3 near its stretch) makes M's smallest pivot the smallest it gets
    let robot = builtin("puma560-dyn").unwrap();
    let program = forward_dynamics_program(&robot).unwrap();
    let num = robot.numeric(&|_| None).unwrap();
    for q3 in [-0.1, -0.047, 0.0, 0.05, std::f64::consts::PI] {
        let q = [0.4, -std::f64::consts::FRAC_PI_2, q3, 0.0, 0.0, 0.0];
        let (rates, tau) = ([0.3, -0.2, 0.1, 0.5, -0.4, 0.2], [10.0, -40.0, 5.0, 0.1, -0.2, 0.05]);
        let qdd = program_qdd(&program, &BTreeMap::new(), &q, &rates, &tau);
        let back: Vec<f64> = rnea(&num, &q, &rates, &qdd).iter().copied().collect();
        close(&back, &tau, &format!("stretched, q3 = {q3}"));
    }
}

#[test]
fn the_printed_closed_form_of_the_planar_arm_is_the_forward_dynamics() {
    let out = cli::dynamics("planar2r-dyn", Method::Lagrange, Format::Text, Some("forward"), false).unwrap();
    let forms: BTreeMap<&str, kingen::sym::Expr> =
        out.lines().map(|l| l.split_once(" = ").unwrap()).map(|(n, e)| (n, parse(e).unwrap())).collect();
    assert_eq!(forms.keys().copied().collect::<Vec<_>>(), ["det_M", "qdd1", "qdd2"]);
    let robot = builtin("planar2r-dyn").unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    for _ in 0..200 {
        let mut values: BTreeMap<Name, f64> =
            robot.parameters().into_iter().map(|p| (p, rng.gen_range(0.2..2.0))).collect();
        let num = robot.numeric(&|n| values.get(&n).copied()).unwrap();
        let (q, rates, tau): (Vec<f64>, Vec<f64>, Vec<f64>) =
            ((0..2).map(|_| rng.gen_range(-3.0..3.0)).collect(), vec![rng.gen_range(-2.0..2.0); 2], vec![1.5, -0.7]);
        for i in 0..2 {
            values.insert(Name::joint(i + 1), q[i]);
            values.insert(qd(i + 1), rates[i]);
            values.insert(torque_input(i + 1), tau[i]);
        }
        let det = forms["det_M"].eval(&|n| values.get(&n).copied(), &[]).unwrap();
        values.insert(Name::raw("det_M"), det);
        let printed: Vec<f64> =
            ["qdd1", "qdd2"].iter().map(|k| forms[k].eval(&|n| values.get(&n).copied(), &[]).unwrap()).collect();
        let aba: Vec<f64> = forward_dynamics(&num, &q, &rates, &tau).iter().copied().collect();
        close(&printed, &aba, "printed closed form");
    }
}

#[test]
fn eval_tau_adds_qdd_and_errors_are_clear() {
    let args = ("0.3,-1.1,0.7,0.2,-0.5,1.3", "0.5,1,-0.7,2,0.1,-1.5", "1,-2,0.5,0,3,-1");
    let closed = cli::eval_forward("puma560-dyn", args.0, None, Some(args.1), args.2, false).unwrap();
    let numeric = cli::eval_forward("puma560-dyn", args.0, None, Some(args.1), args.2, true).unwrap();
    let qdd = |s: &str| -> Vec<f64> {
        let v: serde_json::Value = serde_json::from_str(s).unwrap();
        assert!(v["fk"].is_array(), "the rest of eval's keys are kept");
        v["qdd"].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect()
    };
    close(&qdd(&closed), &qdd(&numeric), "eval --tau");
    // every other number is printed as `eval` prints it, digit for digit (they were once read back from the text,
    // which changed the last digit of some)
    let without_qdd = |s: &str| {
        let (head, rest) = s.split_at(s.find("\"qdd\":[").unwrap());
        format!("{head}{}", &rest[rest.find("],").unwrap() + 2..])
    };
    for (with_tau, numeric) in [(&closed, false), (&numeric, true)] {
        let plain =
            if numeric { cli::eval_numeric } else { cli::eval }("puma560-dyn", args.0, None, Some(args.1), None);
        assert_eq!(without_qdd(with_tau), plain.unwrap(), "eval --tau (numeric: {numeric})");
    }
    let no_inertia = cli::eval_forward("puma560", args.0, None, None, args.2, false).unwrap_err();
    assert!(no_inertia.contains("--tau") && no_inertia.contains("no inertial data"), "{no_inertia}");
    let short = cli::eval_forward("puma560-dyn", args.0, None, None, "1,2", false).unwrap_err();
    assert!(short.contains("--tau") && short.contains("6 joints"), "{short}");
    let big = cli::dynamics("puma560-dyn", Method::Lagrange, Format::Text, Some("forward"), false).unwrap_err();
    assert!(big.contains("up to 3 joints") && big.contains("--method newton-euler"), "{big}");
    let program = cli::dynamics("puma560-dyn", Method::NewtonEuler, Format::Text, Some("forward"), true).unwrap();
    assert!(program.contains("qdd6 = ") && program.contains("# ops:"), "{program}");
}
