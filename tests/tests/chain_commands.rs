//! Every command on chain robots (robots given as elementary motions, not DH rows) of 2 to 9 joints, the UR5
//! chain among them: no panic; exit 0, or exit 2 with one clear `kingen: error:` line. The macro on chain robot
//! files. `ik` of a chain is classified and solved as its DH table (`kingen dh`) is.
//!
//! `singularities` and `notes` (which includes the singularities) are run here where the Jacobian is square or
//! small (up to 4 joints, and 6): for 5 joints and for 7 and more the measure is a Gram determinant (`det(J^T J)`,
//! `det(J J^T)`), whose expansion takes minutes and gigabytes on a decimal chain of 5 joints, for a DH table as
//! much as for a chain; the ignored test runs them there.

use kingen_tests::chains::{chain_file, random_chain, ChainSpec, UR5};
use kingen_tests::run_kingen;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

fn data(name: &str) -> String {
    format!("{}/data/{name}", env!("CARGO_MANIFEST_DIR"))
}

fn temp(name: &str, text: &str) -> String {
    let dir = std::env::temp_dir().join(format!("kingen-chain-commands-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path.to_string_lossy().into_owned()
}

/// The chain files: the UR5, the PUMA chain, and seeded random chains of 2..=9 joints, decimal geometry at 2 and 3
/// joints and exact from 4 (decimal angles are atoms of their own, whose expansion makes a debug build take tens of
/// seconds per command from 5 joints).
fn chains() -> Vec<(String, usize)> {
    let mut out = vec![(data("ur5_chain.toml"), 6), (data("puma_chain.toml"), 6)];
    for joints in 2..=9 {
        let exact = joints >= 4;
        let mut rng = ChaCha8Rng::seed_from_u64(joints as u64 * 7 + 1);
        let spec = ChainSpec { joints, exact, degenerate: false, all_prismatic: false };
        let (text, _) = random_chain(&mut rng, &spec);
        out.push((temp(&format!("chain{joints}.toml"), &chain_file(&format!("chain{joints}"), &text)), joints));
    }
    out
}

fn q(n: usize) -> String {
    (0..n).map(|i| format!("{}", 0.3 + 0.2 * i as f64)).collect::<Vec<_>>().join(",")
}

/// Runs `kingen ARGS`: exit 0, or exit 2 with a one-line message; never a panic.
fn runs_cleanly(args: &[&str]) -> Option<i32> {
    let (code, _, err) = run_kingen(args);
    assert!(!err.contains("panicked"), "kingen {}: {err}", args.join(" "));
    match code {
        Some(0) => {}
        Some(2) => {
            assert!(err.starts_with("kingen: error: "), "kingen {}: {err}", args.join(" "));
            assert_eq!(err.trim_end().lines().count(), 1, "kingen {}: {err}", args.join(" "));
        }
        other => panic!("kingen {}: exit {other:?}: {err}", args.join(" ")),
    }
    code
}

fn every_command(file: &str, joints: usize, slow_ones: bool) {
    let qs = q(joints);
    let mut commands: Vec<Vec<&str>> = vec![
        vec!["fk", file],
        vec!["fk", file, "--format", "latex"],
        vec!["jacobian", file],
        vec!["ik", file],
        vec!["draw", file],
        vec!["rust", file],
        vec!["dynamics", file],
        vec!["dh", file],
        vec!["dh", file, "--convention", "modified"],
        vec!["eval", file, "--q", &qs],
        vec!["eval", file, "--q", &qs, "--numeric"],
    ];
    if slow_ones {
        commands.push(vec!["singularities", file]);
        commands.push(vec!["notes", file]);
    }
    for args in &commands {
        let code = runs_cleanly(args);
        if ["fk", "jacobian", "draw", "rust", "eval"].contains(&args[0]) {
            assert_eq!(code, Some(0), "kingen {} must answer for a chain", args.join(" "));
        }
    }
}

#[test]
fn every_command_on_chains_of_2_to_9_joints() {
    for (file, joints) in chains() {
        every_command(&file, joints, joints <= 4 || joints == 6);
    }
}

#[test]
#[ignore = "singularities and notes of 5- and 7- to 9-joint arms take minutes in a debug build (the 9-joint chain has 84 maximal minors to factor: 2 minutes in a release build)"]
fn singularities_and_notes_on_non_square_chains() {
    for (file, _) in chains().into_iter().filter(|(_, j)| *j == 5 || *j > 6) {
        runs_cleanly(&["singularities", &file]);
        runs_cleanly(&["notes", &file]);
    }
}

#[test]
fn ur5_chain_ik_is_classified_as_its_dh_table() {
    // axes 2, 3, 4 parallel: the three-parallel-axes class, derived on the chain's DH table
    let file = data("ur5_chain.toml");
    let (code, out, err) = run_kingen(&["ik", &file]);
    assert_eq!(code, Some(0), "{err}");
    assert!(out.contains("three parallel axes") && out.contains("kingen dh"), "{out}");
    let q = [0.3, -0.7, 1.1, 0.2, -0.4, 0.9];
    let qs: Vec<String> = q.iter().map(ToString::to_string).collect();
    let (code, out, err) = run_kingen(&["eval", &file, "--q", &qs.join(",")]);
    assert_eq!(code, Some(0), "{err}");
    let fk = &serde_json::from_str::<serde_json::Value>(&out).unwrap()["fk"];
    let pose: Vec<String> =
        (0..3).flat_map(|i| (0..4).map(move |k| (i, k))).map(|(i, k)| fk[i][k].as_f64().unwrap().to_string()).collect();
    let (code, out, err) = run_kingen(&["ik", &file, "--pose", &pose.join(",")]);
    assert_eq!(code, Some(0), "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let solutions = v["solutions"].as_array().unwrap();
    assert_eq!(solutions.len(), 8, "{out}");
    let found = solutions.iter().filter(|s| s["valid"].as_bool() == Some(true)).any(|s| {
        let got: Vec<f64> = s["q"].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
        got.iter().zip(&q).all(|(a, b)| {
            ((a - b + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU) - std::f64::consts::PI).abs() < 1e-9
        })
    });
    assert!(found, "the configuration the pose came from is a valid branch: {out}");
}

#[test]
fn puma_chain_gets_closed_form_ik_from_its_dh_table() {
    let file = data("puma_chain.toml");
    let (code, out, err) = run_kingen(&["ik", &file]);
    assert_eq!(code, Some(0), "{err}");
    assert!(out.contains("spherical wrist") && out.contains("kingen dh"), "{out}");
    let q = [0.3, -0.7, 1.1, 0.2, -0.4, 0.9];
    let qs: Vec<String> = q.iter().map(ToString::to_string).collect();
    let (_, out, _) = run_kingen(&["eval", &file, "--q", &qs.join(",")]);
    let fk = &serde_json::from_str::<serde_json::Value>(&out).unwrap()["fk"];
    let pose: Vec<String> =
        (0..3).flat_map(|i| (0..4).map(move |k| (i, k))).map(|(i, k)| fk[i][k].as_f64().unwrap().to_string()).collect();
    let (code, out, err) = run_kingen(&["ik", &file, "--pose", &pose.join(",")]);
    assert_eq!(code, Some(0), "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let found = v["solutions"].as_array().unwrap().iter().any(|s| {
        s["valid"] == true
            && s["q"].as_array().unwrap().iter().zip(q).all(|(a, b)| (a.as_f64().unwrap() - b).abs() < 1e-9)
    });
    assert!(found, "the configuration is among the branches: {out}");
}

#[test]
fn the_notes_of_a_chain_show_the_dh_table_found() {
    let (code, out, err) = run_kingen(&["notes", &data("ur5_chain.toml"), "--no-figure"]);
    assert_eq!(code, Some(0), "{err}");
    assert!(out.contains("found from the joint axes"), "{out}");
    assert!(out.contains("0.39225"), "{out}");
}

// The macro on chain robot files: the UR5 (fk, fk_all, jacobian) and the PUMA chain (with ik).
kingen_macros::robot! {
    mod ur5 { file: "data/ur5_chain.toml" }
}
kingen_macros::robot! {
    mod puma { file: "data/puma_chain.toml", functions: [fk, jacobian, ik] }
}

#[test]
fn the_macro_takes_chain_files() {
    let q = [0.3, -0.7, 1.1, 0.2, -0.4, 0.9];
    let t = ur5::fk(&q);
    let num = kingen::robot::load(&data("ur5_chain.toml")).unwrap().numeric(&|_| None).unwrap();
    let expected = kingen::numeric::fk(&num, &q);
    for i in 0..4 {
        for k in 0..4 {
            assert!((t[i][k] - expected[(i, k)]).abs() < 1e-12);
        }
    }
    let _ = ur5::jacobian(&q);
    let (solutions, valid) = puma::ik(&puma::fk(&q));
    let hit = solutions.iter().zip(valid).any(|(s, v)| v && s.iter().zip(q).all(|(a, b)| (a - b).abs() < 1e-9));
    assert!(hit, "{solutions:?}");
    let _ = (UR5, puma::jacobian(&q));
}
