//! The textbook two-link arm: the derived equations of motion of `planar2r-dyn` equal the hand derivation typed
//! in as text, exactly (both sides parsed into the canonical algebra), by both methods, and as printed by the
//! command line.

use kingen::cli::{self, Format, Method};
use kingen::dynamics::{lagrange, newton_euler, Quantity};
use kingen::robot::builtin;
use kingen::sym::{parse, TrigPoly};
use std::collections::BTreeMap;

fn poly(s: &str) -> TrigPoly {
    parse(s).unwrap_or_else(|e| panic!("{s}: {e}")).to_trig().unwrap()
}

/// The two-link arm of every textbook (e.g. Spong, Hutchinson and Vidyasagar, section 7.4.1), with gravity
/// along -y, h = m2*L1*lc2*s2.
fn textbook() -> BTreeMap<&'static str, TrigPoly> {
    [
        ("M11", "m1*lc1^2 + m2*(L1^2 + lc2^2 + 2*L1*lc2*c2) + I1 + I2"),
        ("M12", "m2*(lc2^2 + L1*lc2*c2) + I2"),
        ("M21", "m2*(lc2^2 + L1*lc2*c2) + I2"),
        ("M22", "m2*lc2^2 + I2"),
        ("C1", "-m2*L1*lc2*s2*(2*qd1*qd2 + qd2^2)"),
        ("C2", "m2*L1*lc2*s2*qd1^2"),
        ("G1", "(m1*lc1 + m2*L1)*g*c1 + m2*lc2*g*c12"),
        ("G2", "m2*lc2*g*c12"),
    ]
    .into_iter()
    .map(|(n, s)| (n, poly(s)))
    .collect()
}

#[test]
fn lagrange_gives_the_textbook_equations() {
    let eom = lagrange(&builtin("planar2r-dyn").unwrap()).unwrap();
    let expected = textbook();
    let entries = eom.entries(&[Quantity::Mass, Quantity::Coriolis, Quantity::Gravity]);
    assert_eq!(entries.len(), expected.len());
    for (name, p) in &entries {
        assert_eq!(*p, expected[name.as_str()], "{name}");
    }
    // The Christoffel matrix itself: C = h [[-qd2, -(qd1 + qd2)], [qd1, 0]].
    let c = [["-h*qd2", "-h*(qd1 + qd2)"], ["h*qd1", "0"]];
    let h = poly("m2*L1*lc2*s2");
    for (k, row) in c.iter().enumerate() {
        for (j, e) in row.iter().enumerate() {
            assert_eq!(eom.coriolis_matrix[k][j], poly(e).subs(kingen::sym::Name::new("h").unwrap(), &h), "C{k}{j}");
        }
    }
    let tau = eom.torque();
    let t = |s: &str| expected[s].clone();
    let (qdd1, qdd2) = (poly("qdd1"), poly("qdd2"));
    assert_eq!(tau[0], &(&(&t("M11") * &qdd1) + &(&t("M12") * &qdd2)) + &(&t("C1") + &t("G1")));
    assert_eq!(tau[1], &(&(&t("M21") * &qdd1) + &(&t("M22") * &qdd2)) + &(&t("C2") + &t("G2")));
}

#[test]
fn newton_euler_gives_the_textbook_equations() {
    let ne = newton_euler(&builtin("planar2r-dyn").unwrap(), &[Quantity::Mass, Quantity::Coriolis, Quantity::Gravity])
        .unwrap();
    let expected = textbook();
    for (name, p) in ne.expand() {
        assert_eq!(p, expected[name.as_str()], "{name}");
    }
}

/// Reads `NAME = expression` lines, skipping comments.
fn read_lines(out: &str) -> BTreeMap<String, TrigPoly> {
    out.lines()
        .filter(|l| !l.starts_with('#'))
        .map(|l| {
            let (n, e) = l.split_once(" = ").unwrap_or_else(|| panic!("`{l}` is NAME = expression"));
            (n.to_string(), poly(e))
        })
        .collect()
}

#[test]
fn the_command_prints_the_textbook_equations() {
    let out = cli::dynamics("planar2r-dyn", Method::Lagrange, Format::Text, None, true).unwrap();
    let printed = read_lines(&out);
    let expected = textbook();
    assert_eq!(printed.len(), expected.len(), "{out}");
    for (name, p) in &printed {
        assert_eq!(*p, expected[name.as_str()], "{name} in\n{out}");
    }
    let ops = out.lines().find(|l| l.starts_with("# ops: ")).expect("--stats prints the op count");
    assert!(ops.contains(" mul, ") && ops.contains(" trig"), "{ops}");
}

#[test]
fn the_newton_euler_program_prints_and_evaluates_like_the_textbook() {
    let out = cli::dynamics("planar2r-dyn", Method::NewtonEuler, Format::Text, Some("torque"), false).unwrap();
    // t_i lines are bindings; substitute them in order to get tau as closed forms.
    let mut temps: Vec<(kingen::sym::Name, TrigPoly)> = Vec::new();
    let mut taus = BTreeMap::new();
    for line in out.lines() {
        let (n, e) = line.split_once(" = ").unwrap();
        // earlier temporaries are symbols t0, t1, ... whose values are already closed forms
        let mut value = parse(e).unwrap().to_trig().unwrap();
        for (t, v) in &temps {
            value = value.subs(*t, v);
        }
        if n.starts_with('t') && !n.starts_with("tau") {
            temps.push((kingen::sym::Name::new(n).unwrap(), value));
        } else {
            taus.insert(n.to_string(), value);
        }
    }
    let e = textbook();
    let (qdd1, qdd2) = (poly("qdd1"), poly("qdd2"));
    let tau1 = &(&(&e["M11"] * &qdd1) + &(&e["M12"] * &qdd2)) + &(&e["C1"] + &e["G1"]);
    let tau2 = &(&(&e["M21"] * &qdd1) + &(&e["M22"] * &qdd2)) + &(&e["C2"] + &e["G2"]);
    assert_eq!(taus["tau1"], tau1, "{out}");
    assert_eq!(taus["tau2"], tau2, "{out}");
}

#[test]
fn latex_and_json_name_every_entry() {
    let latex = cli::dynamics("planar2r-dyn", Method::Lagrange, Format::Latex, Some("mass,torque"), false).unwrap();
    assert!(latex.starts_with("\\begin{aligned}") && latex.contains("M_{11} &=") && latex.contains("\\tau_{2} &="));
    assert!(latex.contains("\\ddot{q}_{1}"), "{latex}");
    let json = cli::dynamics("planar2r-dyn", Method::Lagrange, Format::Json, Some("gravity"), true).unwrap();
    let v: serde_json::Value = serde_json::from_str(&json).unwrap();
    assert_eq!(poly(v["G2"].as_str().unwrap()), textbook()["G2"]);
    assert!(v["ops"]["mul"].as_u64().unwrap() > 0);
    let ne = cli::dynamics("planar2r-dyn", Method::NewtonEuler, Format::Json, None, true).unwrap();
    let v: serde_json::Value = serde_json::from_str(&ne).unwrap();
    assert!(v["outputs"]["tau1"].is_string() && v["lets"].is_array(), "{ne}");
}
