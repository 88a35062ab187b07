//! `kingen dynamics` and the dynamics keys of `kingen eval`, called as library functions.

use kingen::cli::{self, Format, Method};
use kingen::numeric::{coriolis_torques, gravity_torques, mass_matrix, rnea};
use kingen::robot::builtin;
use serde_json::Value;

fn vector(v: &Value) -> Vec<f64> {
    v.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect()
}

#[test]
fn eval_prints_mass_coriolis_gravity_and_torque() {
    let (q, qd, qdd) =
        ([0.3, -1.1, 0.7, 0.2, -0.5, 1.3], [0.5, 1.0, -0.7, 2.0, 0.1, -1.5], [1.0, -2.0, 0.5, 0.0, 3.0, -1.0]);
    let join = |v: &[f64]| v.iter().map(f64::to_string).collect::<Vec<_>>().join(",");
    let out = cli::eval("puma560-dyn", &join(&q), None, Some(&join(&qd)), Some(&join(&qdd))).unwrap();
    let v: Value = serde_json::from_str(&out).unwrap();
    let robot = builtin("puma560-dyn").unwrap().numeric(&|_| None).unwrap();
    let m = mass_matrix(&robot, &q);
    for (i, row) in v["mass"].as_array().unwrap().iter().enumerate() {
        for (j, x) in vector(row).into_iter().enumerate() {
            assert!((x - m[(i, j)]).abs() < 1e-9, "M{}{}", i + 1, j + 1);
        }
    }
    let close = |key: &str, want: Vec<f64>| {
        let got = vector(&v[key]);
        assert_eq!(got.len(), want.len(), "{key}");
        for (g, w) in got.iter().zip(&want) {
            assert!((g - w).abs() < 1e-9, "{key}: {got:?} vs {want:?}");
        }
    };
    close("coriolis", coriolis_torques(&robot, &q, &qd).iter().copied().collect());
    close("gravity", gravity_torques(&robot, &q).iter().copied().collect());
    close("torque", rnea(&robot, &q, &qd, &qdd).iter().copied().collect());
    assert!(v["fk"].is_array(), "the FK key stays");
}

#[test]
fn eval_rates_default_to_zero_and_symbols_come_from_set() {
    let set = "L1=1,L2=0.8,m1=2,m2=1.5,lc1=0.5,lc2=0.4,I1=0.1,I2=0.05,g=9.81";
    let v: Value = serde_json::from_str(&cli::eval("planar2r-dyn", "0.3,0.5", Some(set), None, None).unwrap()).unwrap();
    let (c, g, tau) = (vector(&v["coriolis"]), vector(&v["gravity"]), vector(&v["torque"]));
    assert_eq!(c, vec![0.0, 0.0]);
    for k in 0..2 {
        assert!((tau[k] - g[k]).abs() < 1e-12, "at rest the torque holds gravity");
    }
    // textbook G2 = m2*lc2*g*c12
    assert!((g[1] - 1.5 * 0.4 * 9.81 * (0.8_f64).cos()).abs() < 1e-12);
    let missing = cli::eval("planar2r-dyn", "0.3,0.5", Some("L1=1"), None, None).unwrap_err();
    assert!(missing.contains("has no value"), "{missing}");
}

#[test]
fn eval_without_inertial_data_has_no_dynamics_keys() {
    let v: Value =
        serde_json::from_str(&cli::eval("planar2r", "0.3,0.5", Some("L1=1,L2=1"), None, None).unwrap()).unwrap();
    assert!(v.get("mass").is_none() && v.get("fk").is_some());
    let e = cli::eval("planar2r", "0.3,0.5", Some("L1=1,L2=1"), Some("1,2"), None).unwrap_err();
    assert!(e.contains("no inertial data"), "{e}");
    let e = cli::eval("puma560-dyn", "0,0,0,0,0,0", None, Some("1,2"), None).unwrap_err();
    assert!(e.contains("6 joints, but 2 values"), "{e}");
}

#[test]
fn dynamics_errors_are_one_clear_line() {
    let errors = [
        (cli::dynamics("puma560", Method::Lagrange, Format::Text, None, false).unwrap_err(), "no inertial data"),
        (
            cli::dynamics("planar2r-dyn", Method::Lagrange, Format::Text, Some("mass,inertia"), false).unwrap_err(),
            "--what: expected mass, coriolis, gravity, friction or torque (or forward or derivatives alone), found `inertia`",
        ),
        (cli::dynamics("nosuchrobot", Method::Lagrange, Format::Text, None, false).unwrap_err(), "unknown robot"),
    ];
    for (e, want) in errors {
        assert!(e.contains(want) && !e.contains('\n'), "{e}");
    }
}

#[test]
fn newton_euler_stats_count_the_torque_program() {
    let out = cli::dynamics("puma560-dyn", Method::NewtonEuler, Format::Text, Some("torque"), true).unwrap();
    let stats = out.lines().last().unwrap();
    assert!(stats.starts_with("# ops: ") && stats.contains(" trig"), "{stats}");
    assert_eq!(out.lines().filter(|l| l.starts_with("tau")).count(), 6);
}

#[test]
fn the_numeric_dynamics_keys_match_the_closed_forms() {
    use kingen::sym::Name;
    use std::collections::BTreeMap;
    let robot = builtin("puma560-dyn").unwrap();
    let values: BTreeMap<Name, f64> = (1..=6).map(|i| (Name::joint(i), 0.1 * i as f64 - 0.2)).collect();
    let (qd, qdd) = (Some("1,-1,0.5,2,0,-0.3"), Some("0.2,0.4,-1,1,3,-2"));
    let closed = cli::closed_form_dynamics(&robot, &values, qd, qdd).unwrap().unwrap();
    let numeric = cli::numeric_dynamics(&robot, &values, qd, qdd).unwrap().unwrap();
    // C(q, qd) qd, G, F, tau
    for (k, (a, b)) in closed.vectors.iter().zip(&numeric.vectors).enumerate() {
        for (x, y) in a.iter().zip(b) {
            assert!((x - y).abs() < 1e-9, "vector {k}: {x} vs {y}");
        }
    }
    for (ra, rb) in closed.mass.iter().zip(&numeric.mass) {
        for (a, b) in ra.iter().zip(rb) {
            assert!((a - b).abs() < 1e-9, "mass");
        }
    }
}

#[test]
fn format_rust_generates_the_dynamics_functions() {
    let src = cli::dynamics("puma560-dyn", Method::NewtonEuler, Format::Rust, None, false).unwrap();
    for f in ["pub fn mass_matrix", "pub fn coriolis", "pub fn gravity", "pub fn inverse_dynamics"] {
        assert!(src.contains(f), "{f} in the generated module");
    }
    let only = cli::dynamics("puma560-dyn", Method::Lagrange, Format::Rust, Some("gravity"), false).unwrap();
    assert!(only.contains("pub fn gravity") && !only.contains("pub fn mass_matrix"));
}

/// The printed entries read back: `(name, expanded form)` of each `NAME = form` line.
type Forms = Vec<(String, kingen::sym::TrigPoly)>;

/// `(name, expanded form)` of every `NAME = form` line, and the `(name, terms)` of every too-large note.
fn read_entries(out: &str) -> (Forms, Vec<(String, usize)>) {
    let mut forms = Vec::new();
    let mut sizes = Vec::new();
    for line in out.lines() {
        if let Some(note) = line.strip_prefix("# ") {
            let (name, rest) = note.split_once(": ").unwrap();
            let terms = rest.split_once(" terms, too large").map(|(n, _)| n.parse().unwrap());
            sizes.push((name.to_string(), terms.unwrap_or_else(|| panic!("a size note: {line}"))));
        } else if let Some((name, form)) = line.split_once(" = ") {
            forms.push((name.to_string(), kingen::sym::parse(form).unwrap().to_trig().unwrap()));
        }
    }
    (forms, sizes)
}

#[test]
fn entries_too_large_to_read_are_reported_by_size_and_full_prints_them() {
    use kingen::dynamics::{lagrange, with_symbolic_inertia, Quantity};
    // every entry of the PUMA with its published inertias is printed
    let out = cli::dynamics("puma560-dyn", Method::Lagrange, Format::Text, None, false).unwrap();
    assert!(!out.contains("too large"), "{out}");
    // with every inertial parameter a symbol some are not, and `--full` prints them: each equal to the derivation
    let what = Some("mass,gravity");
    let short = cli::dynamics_symbolic_inertia("puma560-dyn", Method::Lagrange, Format::Text, what, false).unwrap();
    let options = cli::DynamicsOptions { symbolic_inertia: true, full: true };
    let full = cli::dynamics_with("puma560-dyn", Method::Lagrange, Format::Text, what, false, &options).unwrap();
    let (printed, too_large) = read_entries(&short);
    let (all, none) = read_entries(&full);
    assert!(!too_large.is_empty() && none.is_empty() && !printed.is_empty(), "{short}");
    let derived = lagrange(&with_symbolic_inertia(&builtin("puma560-dyn").unwrap())).unwrap();
    let derived = derived.entries(&[Quantity::Mass, Quantity::Gravity]);
    assert_eq!(all.len(), derived.len());
    for ((name, form), (want_name, want)) in all.iter().zip(&derived) {
        assert_eq!((name, form), (want_name, want), "{name}");
    }
    for (name, terms) in &too_large {
        let (_, p) = derived.iter().find(|(n, _)| n == name).unwrap();
        assert_eq!((*terms, p.poly().len() > cli::MAX_PRESENTED_TERMS), (p.poly().len(), true), "{name}");
    }
    // the JSON names them with their sizes
    let json = cli::dynamics_symbolic_inertia("puma560-dyn", Method::Lagrange, Format::Json, what, false).unwrap();
    let v: Value = serde_json::from_str(&json).unwrap();
    let (name, terms) = &too_large[0];
    assert!(v[name].is_null() && v["too_large_terms"][name] == serde_json::json!(terms), "{json}");
}
