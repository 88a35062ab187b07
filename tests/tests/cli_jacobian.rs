//! The `jacobian`, `singularities`, `statics` and `eval` commands: what they print means what it should (read
//! back and compared in the algebra or numerically), and bad input is refused with a message. Most cases call
//! `kingen::cli` directly; a few run the built `kingen` program to check the exit status and the error line.

use kingen::cli::{self, Format};
use kingen::kinematics::{forward_kinematics, jacobian, JacobianFrame};
use kingen::robot::builtin;
use kingen::sym::{parse, TrigPoly};
use kingen_tests::kingen_binary;
use std::process::Command;

fn tp(s: &str) -> TrigPoly {
    parse(s).unwrap_or_else(|e| panic!("`{s}`: {e}")).to_trig().unwrap()
}

/// The `name = expr` lines (a name is letters then digits, such as `J11` or `tau2`; headers are skipped) read back.
fn entries(out: &str) -> Vec<(String, TrigPoly)> {
    let is_entry = |n: &str| {
        let digits = n.trim_start_matches(|c: char| c.is_ascii_alphabetic());
        digits.len() < n.len() && !digits.is_empty() && digits.bytes().all(|b| b.is_ascii_digit() || b == b'_')
    };
    out.lines()
        .filter_map(|l| l.split_once(" = "))
        .filter(|(n, _)| is_entry(n))
        .map(|(n, e)| (n.to_string(), tp(e)))
        .collect()
}

#[test]
fn jacobian_text_reads_back_as_the_derived_matrix() {
    for (name, frame) in
        [("puma560", JacobianFrame::Base), ("rrp", JacobianFrame::Tool), ("scara", JacobianFrame::Base)]
    {
        let fk = forward_kinematics(&builtin(name).unwrap()).unwrap();
        let expected = jacobian(&fk, frame).named_entries();
        let printed = entries(&cli::jacobian(name, Format::Text, frame, false).unwrap());
        assert_eq!(printed, expected, "{name}");
    }
}

#[test]
fn jacobian_json_and_latex() {
    let json: serde_json::Value =
        serde_json::from_str(&cli::jacobian("planar2r", Format::Json, JacobianFrame::Base, false).unwrap()).unwrap();
    assert_eq!(json.as_object().unwrap().len(), 12);
    assert_eq!(tp(json["J21"].as_str().unwrap()), tp("L1*c1 + L2*c12"));
    let latex = cli::jacobian("planar2r", Format::Latex, JacobianFrame::Base, false).unwrap();
    assert!(latex.starts_with("\\begin{aligned}") && latex.contains("J_{22} &= L_{2} c_{12}"), "{latex}");
}

#[test]
fn planar_2r_inverse_is_the_lecture_slide() {
    let out = cli::jacobian("planar2r", Format::Text, JacobianFrame::Base, true).unwrap();
    assert!(out.starts_with("J^-1 = 1/(L1*L2*s2) * adj"), "{out}");
    let adj = entries(&out);
    let expected =
        [("adj11", "L2*c12"), ("adj12", "L2*s12"), ("adj21", "-L1*c1 - L2*c12"), ("adj22", "-L1*s1 - L2*s12")];
    assert_eq!(adj, expected.iter().map(|(n, e)| (n.to_string(), tp(e))).collect::<Vec<_>>());
    let latex = cli::jacobian("planar2r", Format::Latex, JacobianFrame::Base, true).unwrap();
    assert!(latex.contains("J^{-1} = \\frac{1}{L_{1} L_{2} s_{2}} \\begin{bmatrix}"), "{latex}");
}

#[test]
fn statics_reads_back_as_j_transpose_f() {
    let out = cli::statics("planar2r", Format::Text, JacobianFrame::Base).unwrap();
    let tau = entries(&out);
    assert_eq!(tau[0], ("tau1".to_string(), tp("-(L1*s1 + L2*s12)*fx + (L1*c1 + L2*c12)*fy + nz")));
    assert_eq!(tau[1], ("tau2".to_string(), tp("-L2*s12*fx + L2*c12*fy + nz")));
}

#[test]
fn eval_closed_form_and_numeric_agree() {
    let (q, set) = ("0.1,-0.7,1.2,0.4,-2.0,0.6", Some("a2=0.4318,a3=0.0203,d2=0.1501,d4=0.4318,d6=0.056"));
    let closed: serde_json::Value = serde_json::from_str(&cli::eval("puma560", q, set, None, None).unwrap()).unwrap();
    let numeric: serde_json::Value =
        serde_json::from_str(&cli::eval_numeric("puma560", q, set, None, None).unwrap()).unwrap();
    for key in ["fk", "jacobian"] {
        let (a, b) = (closed[key].as_array().unwrap(), numeric[key].as_array().unwrap());
        assert_eq!(a.len(), if key == "fk" { 4 } else { 6 });
        for (ra, rb) in a.iter().zip(b) {
            let (ra, rb) = (ra.as_array().unwrap(), rb.as_array().unwrap());
            assert_eq!(ra.len(), if key == "fk" { 4 } else { 6 });
            for (x, y) in ra.iter().zip(rb) {
                assert!((x.as_f64().unwrap() - y.as_f64().unwrap()).abs() < 1e-12, "{key}: {x} vs {y}");
            }
        }
    }
}

#[test]
fn bad_input_is_refused_with_a_message() {
    let base = JacobianFrame::Base;
    let err = cli::jacobian("nosuch", Format::Text, base, false).unwrap_err();
    assert!(err.contains("unknown robot"), "{err}");
    let src = cli::jacobian("puma560", Format::Rust, base, false).unwrap();
    assert!(src.contains("pub fn jacobian"), "--format rust prints the generated module");
    let err = cli::jacobian("puma560", Format::Rust, JacobianFrame::Tool, false).unwrap_err();
    assert!(err.contains("--format rust"), "{err}");
    let err = cli::jacobian("puma560", Format::Text, base, true).unwrap_err();
    assert!(err.contains("--inverse") && err.contains("6 x 6"), "{err}");
    let err = cli::jacobian("planar2r", Format::Text, JacobianFrame::Tool, true).unwrap_err();
    assert!(err.contains("--inverse"), "{err}");
    let err = cli::jacobian("planar2r", Format::Rust, base, true).unwrap_err();
    assert!(err.contains("--what jacobian"), "the inverse has no kernel; the message says what to run: {err}");
    let err = cli::singularities("puma560", Format::Rust).unwrap_err();
    assert!(err.contains("--format rust"), "{err}");
    let err = cli::eval_numeric("puma560", "0,0,0", None, None, None).unwrap_err();
    assert!(err.contains("6 joints, but 3 values"), "{err}");
    let err = cli::eval_numeric("puma560", "0,0,0,0,0,x", None, None, None).unwrap_err();
    assert!(err.contains("`x` is not a number"), "{err}");
    let err = cli::eval_numeric("puma560", "0,0,0,0,0,0", Some("a2=1"), None, None).unwrap_err();
    assert!(err.contains("has no value; give it with --set"), "{err}");

    let file = std::env::temp_dir().join(format!("kingen-wrench-{}.toml", std::process::id()));
    std::fs::write(&file, "name = \"w\"\ndescription = \"a length named like a force\"\nconvention = \"standard\"\n\n[[joint]]\ntype = \"revolute\"\na = \"fx\"\n").unwrap();
    let err = cli::statics(file.to_str().unwrap(), Format::Text, base).unwrap_err();
    std::fs::remove_file(&file).ok();
    assert!(err.contains("`fx`") && err.contains("wrench"), "{err}");
}

#[test]
fn the_program_prints_results_and_refuses_bad_input_with_status_2() {
    let out = Command::new(kingen_binary()).args(["singularities", "planar2r"]).output().unwrap();
    assert!(out.status.success());
    let stdout = String::from_utf8(out.stdout).unwrap();
    assert_eq!(stdout.lines().next(), Some("det J = L1*L2*s2"), "{stdout}");

    let out = Command::new(kingen_binary())
        .args(["eval", "planar2r", "--q", "0.3,1.1", "--set", "L1=1,L2=0.5", "--numeric"])
        .output()
        .unwrap();
    assert!(out.status.success());
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(json["jacobian"].as_array().unwrap().len(), 6);

    for args in [
        &["jacobian", "nosuch"][..],
        &["jacobian", "puma560", "--frame", "sideways"],
        &["singularities", "puma560", "--format", "rust"],
        &["statics", "planar2r", "--format", "nope"],
        &["jacobian", "puma560", "--inverse"],
    ] {
        let out = Command::new(kingen_binary()).args(args).output().unwrap();
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let stderr = String::from_utf8(out.stderr).unwrap();
        assert!(stderr.contains("error"), "{args:?}: {stderr}");
        assert!(out.stdout.is_empty(), "{args:?}");
    }
}
