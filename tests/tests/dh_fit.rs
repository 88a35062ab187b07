//! `kingen dh`: the DH table found from the joint axes reproduces the robot's forward kinematics, exactly (the
//! algebra's equality of the tool pose) where the geometry is exact and to 1e-12 numerically where it is
//! decimal; on the UR5 chain it is Universal Robots' published table up to the usual sign choices; the file
//! written with `-o` reads back to the same forward kinematics.

use kingen::kinematics::{dh_fit, forward_kinematics, FitMethod};
use kingen::numeric;
use kingen::robot::{parse_robot, robot_file, Convention, Robot};
use kingen::sym::{Expr, TrigPoly};
use kingen_tests::chains::{chain_file, random_chain, ChainSpec, Gap, UR5};
use kingen_tests::run_kingen;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

const CONVENTIONS: [Convention; 2] = [Convention::Standard, Convention::Modified];

fn chain(name: &str, text: &str) -> Robot {
    parse_robot(&chain_file(name, text), name).unwrap_or_else(|e| panic!("{text}: {e}"))
}

fn value(e: &Expr) -> f64 {
    e.eval(&|_| None, &[]).unwrap_or_else(|n| panic!("`{n}` has no value"))
}

/// The largest difference of the two robots' numeric poses at 100 seeded configurations, relative to `1 + |p|`.
fn numeric_gap(a: &Robot, b: &Robot, seed: u64) -> f64 {
    let (na, nb) = (a.numeric(&|_| None).unwrap(), b.numeric(&|_| None).unwrap());
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut worst: f64 = 0.0;
    for _ in 0..100 {
        let q: Vec<f64> = (0..a.dof()).map(|_| rng.gen_range(-3.0..3.0)).collect();
        let (ta, tb) = (numeric::fk(&na, &q), numeric::fk(&nb, &q));
        let scale = 1.0 + (0..3).map(|i| ta[(i, 3)].abs()).fold(0.0, f64::max);
        worst = worst.max((ta - tb).abs().max() / scale);
    }
    worst
}

fn temp(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("kingen-dh-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

/// Universal Robots' standard DH table of the UR5, from "DH parameters for calculations of kinematics and
/// dynamics" (Universal Robots support article, universal-robots.com/articles/ur/application-installation/
/// dh-parameters-for-calculations-of-kinematics-and-dynamics/): `(a, d, alpha)` per joint, theta_i = q_i.
const UR5_PUBLISHED: [(f64, f64, f64); 6] = [
    (0.0, 0.089159, std::f64::consts::FRAC_PI_2),
    (-0.425, 0.0, 0.0),
    (-0.39225, 0.0, 0.0),
    (0.0, 0.10915, std::f64::consts::FRAC_PI_2),
    (0.0, 0.09465, -std::f64::consts::FRAC_PI_2),
    (0.0, 0.0823, 0.0),
];

#[test]
fn ur5_gives_the_published_table_up_to_sign_choices() {
    let r = chain("ur5", UR5);
    let fit = dh_fit(&r, Convention::Standard).unwrap();
    assert!(fit.exact);
    assert_eq!(fit.method, FitMethod::ExactGeometry);
    assert_eq!((&fit.robot.base, &fit.robot.tool), (&None, &None), "the UR5 chain's own frames are DH frames");
    assert_eq!(forward_kinematics(&fit.robot).unwrap().tool, forward_kinematics(&r).unwrap().tool);
    // The sign choices: kingen's a is a distance (>= 0, x from one axis to the next), so where UR writes
    // a2 = -0.425, a3 = -0.39225 with theta = q, kingen has a = 0.425, 0.39225 and the turn of pi moved into
    // theta2's offset; at intersecting axes x is the cross product turned least from the previous x, which flips
    // alpha4 and alpha5 against UR's choice. |a|, |d| and |alpha| are the same.
    for (i, (j, (a, d, alpha))) in fit.robot.joints.iter().zip(UR5_PUBLISHED).enumerate() {
        assert!((value(&j.a).abs() - a.abs()).abs() < 1e-15, "a{}", i + 1);
        assert!((value(&j.d).abs() - d.abs()).abs() < 1e-15, "d{}", i + 1);
        assert!((value(&j.alpha).abs() - alpha.abs()).abs() < 1e-15, "alpha{}", i + 1);
        let offset = value(&j.offset);
        assert!(offset.abs() < 1e-15 || (offset.abs() - std::f64::consts::PI).abs() < 1e-15, "theta{}", i + 1);
    }
}

#[test]
fn ur5_round_trip_through_the_command() {
    let input = temp("ur5.toml");
    std::fs::write(&input, chain_file("ur5", UR5)).unwrap();
    let r = chain("ur5", UR5);
    for (convention, flag) in [(Convention::Standard, "standard"), (Convention::Modified, "modified")] {
        let out = temp(&format!("ur5-dh-{flag}.toml"));
        let (code, text, err) =
            run_kingen(&["dh", input.to_str().unwrap(), "--convention", flag, "-o", out.to_str().unwrap()]);
        assert_eq!(code, Some(0), "{err}");
        assert!(text.contains("checked equal exactly"), "{text}");
        assert!(text.contains("0.39225") && text.contains("0.10915"), "{text}");
        let back = parse_robot(&std::fs::read_to_string(&out).unwrap(), "back").unwrap();
        assert_eq!(back.convention, convention);
        assert!(back.chain.is_none());
        assert_eq!(forward_kinematics(&back).unwrap().tool, forward_kinematics(&r).unwrap().tool, "{flag}");
        // and the read-back file answers the commands with the chain's numbers
        let q = "0.3,-0.7,1.1,0.2,-0.4,0.9";
        let (c1, e1, _) = run_kingen(&["eval", out.to_str().unwrap(), "--q", q]);
        let (c2, e2, _) = run_kingen(&["eval", input.to_str().unwrap(), "--q", q]);
        assert_eq!((c1, c2), (Some(0), Some(0)));
        let fk = |s: &str| serde_json::from_str::<serde_json::Value>(s).unwrap()["fk"].clone();
        let (a, b) = (fk(&e1), fk(&e2));
        for i in 0..4 {
            for k in 0..4 {
                assert!((a[i][k].as_f64().unwrap() - b[i][k].as_f64().unwrap()).abs() < 1e-12);
            }
        }
    }
    // JSON and LaTeX print the same table
    let (code, json, _) = run_kingen(&["dh", input.to_str().unwrap(), "--format", "json"]);
    assert_eq!(code, Some(0));
    let v: serde_json::Value = serde_json::from_str(&json).unwrap();
    assert_eq!(v["joints"].as_array().unwrap().len(), 6);
    assert_eq!(v["exact"], true);
    let (code, tex, _) = run_kingen(&["dh", input.to_str().unwrap(), "--format", "latex"]);
    assert_eq!(code, Some(0));
    assert!(tex.contains("\\begin{tabular}"), "{tex}");
}

/// Three seeded random chains with exact geometry and three with decimal geometry, each with parallel,
/// intersecting and skew neighbours and a prismatic joint.
fn seeded_chains(exact: bool) -> Vec<(String, Vec<Gap>)> {
    let mut out = Vec::new();
    let mut seed = if exact { 100 } else { 200 };
    while out.len() < 3 {
        seed += 1;
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let spec = ChainSpec { joints: 5, exact, degenerate: false, all_prismatic: false };
        let (text, gaps) = random_chain(&mut rng, &spec);
        let all = [Gap::Parallel, Gap::Intersecting, Gap::Skew].iter().all(|g| gaps.contains(g));
        if all && text.contains("T") && text.split(' ').any(|m| m.starts_with('T') && m.contains("(q")) {
            out.push((text, gaps));
        }
    }
    out
}

#[test]
fn random_exact_chains_are_reproduced_exactly() {
    for (k, (text, gaps)) in seeded_chains(true).into_iter().enumerate() {
        let r = chain(&format!("exact{k}"), &text);
        let fk = forward_kinematics(&r).unwrap();
        for convention in CONVENTIONS {
            let fit = dh_fit(&r, convention).unwrap_or_else(|e| panic!("{text}: {e}"));
            assert!(fit.exact, "{text} ({gaps:?})");
            assert_eq!(fit.method, FitMethod::ExactGeometry);
            assert_eq!(fit.robot.joint_kinds(), r.joint_kinds(), "joint kinds kept");
            assert_eq!(forward_kinematics(&fit.robot).unwrap().tool, fk.tool, "{text} {convention:?}");
            // the written file reads back to the same forward kinematics
            let back = parse_robot(&robot_file(&fit.robot), "back").unwrap();
            assert_eq!(forward_kinematics(&back).unwrap().tool, fk.tool, "{text} {convention:?}, read back");
        }
    }
}

#[test]
fn random_decimal_chains_are_reproduced_to_1e_12() {
    for (k, (text, gaps)) in seeded_chains(false).into_iter().enumerate() {
        let r = chain(&format!("decimal{k}"), &text);
        for convention in CONVENTIONS {
            let fit = dh_fit(&r, convention).unwrap_or_else(|e| panic!("{text}: {e}"));
            assert_eq!(fit.method, FitMethod::FloatGeometry, "{text}");
            assert_eq!(fit.robot.joint_kinds(), r.joint_kinds());
            let gap = numeric_gap(&r, &fit.robot, k as u64);
            assert!(gap < 1e-12, "{text} ({gaps:?}) {convention:?}: {gap:e}");
            let back = parse_robot(&robot_file(&fit.robot), "back").unwrap();
            let gap = numeric_gap(&r, &back, k as u64 + 10);
            assert!(gap < 1e-12, "{text} {convention:?}, read back: {gap:e}");
        }
    }
}

#[test]
fn a_dh_table_converts_to_the_other_convention_exactly() {
    // the PUMA 560 with numbers (Craig's dimensions), standard -> modified -> standard
    let mut toml = String::from("name = \"puma\"\n");
    for (a, alpha, d) in [
        (0.0, "-pi/2", 0.0),
        (0.4318, "0", 0.15005),
        (0.0203, "pi/2", 0.0),
        (0.0, "-pi/2", 0.4318),
        (0.0, "pi/2", 0.0),
        (0.0, "0", 0.0),
    ] {
        toml.push_str(&format!("[[joint]]\ntype = \"revolute\"\na = {a}\nalpha = \"{alpha}\"\nd = {d}\n"));
    }
    let r = parse_robot(&toml, "puma").unwrap();
    let fk = forward_kinematics(&r).unwrap();
    let modified = dh_fit(&r, Convention::Modified).unwrap();
    assert!(modified.exact);
    assert_eq!(forward_kinematics(&modified.robot).unwrap().tool, fk.tool);
    let standard = dh_fit(&modified.robot, Convention::Standard).unwrap();
    assert_eq!(forward_kinematics(&standard.robot).unwrap().tool, fk.tool);
}

#[test]
fn symbolic_chains_are_read_as_rows_or_refused_clearly() {
    let r = chain("ur5-symbolic", "Tz(d1) Rz(q1) Rx(pi/2) Rz(q2) Tx(a2) Rz(q3) Tx(a3) Rz(q4) Tz(d4) Rx(pi/2) Rz(q5) Tz(d5) Rx(-pi/2) Rz(q6) Tz(d6)");
    let fit = dh_fit(&r, Convention::Standard).unwrap();
    assert_eq!(fit.method, FitMethod::Rows);
    // exactly UR's table, symbol by symbol (a2 and a3 keep their signs: the rows are read as they stand)
    let ad: Vec<String> =
        fit.robot.joints.iter().map(|j| format!("{} {}", kingen::sym::text(&j.a), kingen::sym::text(&j.d))).collect();
    assert_eq!(ad, ["0 d1", "a2 0", "a3 0", "0 d4", "0 d5", "0 d6"]);
    assert_eq!(forward_kinematics(&fit.robot).unwrap().tool, forward_kinematics(&r).unwrap().tool);
    let alphas: Vec<TrigPoly> = fit.robot.joints.iter().map(|j| j.alpha.to_trig().unwrap()).collect();
    let half = kingen::sym::parse("pi/2").unwrap().to_trig().unwrap();
    let zero = TrigPoly::zero();
    assert_eq!(alphas, [half.clone(), zero.clone(), zero.clone(), half.clone(), -half, zero]);
    // a symbolic chain whose motions are not DH rows: the construction needs numbers
    let (code, _, err) = {
        let f = temp("ty.toml");
        std::fs::write(&f, chain_file("ty", "Rz(q1) Ty(b) Ry(q2)")).unwrap();
        run_kingen(&["dh", f.to_str().unwrap()])
    };
    assert_eq!(code, Some(2));
    assert!(err.contains("needs numbers"), "{err}");
}
