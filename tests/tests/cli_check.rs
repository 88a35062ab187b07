//! `kingen check` and `kingen rotation` as processes: check exits 0 when equal, 1 when not, 2 for bad input.

use kingen::sym::{parse_value, Value};

fn run(args: &[&str]) -> (Option<i32>, String, String) {
    kingen_tests::run_kingen(args)
}

fn value(s: &str) -> Value {
    parse_value(s, &kingen::kinematics::rotation::check_function).unwrap_or_else(|e| panic!("{s}: {e}"))
}

const LECTURE_RPY: &str = "[[cos(alpha)*cos(beta), cos(alpha)*sin(beta)*sin(gamma) - sin(alpha)*cos(gamma), cos(alpha)*sin(beta)*cos(gamma) + sin(alpha)*sin(gamma)], \
     [sin(alpha)*cos(beta), sin(alpha)*sin(beta)*sin(gamma) + cos(alpha)*cos(gamma), sin(alpha)*sin(beta)*cos(gamma) - cos(alpha)*sin(gamma)], \
     [-sin(beta), cos(beta)*sin(gamma), cos(beta)*cos(gamma)]]";

#[test]
fn fixed_xyz_equals_euler_zyx_in_the_opposite_order() {
    // the lecture's exercise, one call: three rotations about fixed axes X, Y, Z equal the same three about the
    // moving axes taken in the opposite order
    let (code, out, err) = run(&["check", "fixed_xyz(g, b, a)", "euler_zyx(a, b, g)"]);
    assert_eq!((code, out.as_str(), err.as_str()), (Some(0), "equal\n", ""));
    for (fixed, euler) in [("fixed_zyz(p, t, s)", "euler_zyz(s, t, p)"), ("fixed_yxz(a, b, c)", "euler_zxy(c, b, a)")] {
        assert_eq!(run(&["check", fixed, euler]).0, Some(0), "{fixed} = {euler}");
    }
    // and both are the lecture's expanded matrix
    assert_eq!(run(&["check", "rpy(gamma, beta, alpha)", LECTURE_RPY]).0, Some(0));
    assert_eq!(run(&["check", "Rz(alpha) Ry(beta) Rx(gamma)", LECTURE_RPY]).0, Some(0));
}

#[test]
fn a_wrong_variant_is_rejected_with_status_1_and_the_difference() {
    // the same angles in the same order about moving axes: not the same rotation
    let (code, out, _) = run(&["check", "fixed_xyz(g, b, a)", "euler_xyz(g, b, a)"]);
    assert_eq!(code, Some(1), "{out}");
    let (head, diff) = out.split_once('\n').unwrap();
    assert_eq!(head, "not equal; first - second =");
    // the printed difference is the difference
    let expected = value("fixed_xyz(g, b, a)").difference(&value("euler_xyz(g, b, a)")).unwrap();
    assert!(value(diff.trim()).difference(&expected).unwrap().is_zero(), "{diff}");
    // one sign wrong in the typed matrix
    let wrong = LECTURE_RPY.replacen("- sin(alpha)*cos(gamma)", "+ sin(alpha)*cos(gamma)", 1);
    let (code, out, _) = run(&["check", "rpy(gamma, beta, alpha)", &wrong]);
    assert_eq!(code, Some(1));
    assert!(out.contains("-2*sin(alpha)*cos(gamma)"), "{out}");
    // scalars too
    assert_eq!(run(&["check", "c1*c2 - s1*s2", "c12"]), (Some(0), "equal\n".into(), String::new()));
    assert_eq!(
        run(&["check", "c1*c2 + s1*s2", "c12"]),
        (Some(1), "not equal; first - second =\n2*s1*s2\n".into(), String::new())
    );
}

/// The multiples of pi/4 and pi/6 are exact; other constant angles are atoms the algebra knows only Pythagoras
/// of, so a true identity in them is "not shown equal" (status 1) with the numeric evidence, and a false one is
/// "not equal" as ever.
#[test]
fn constant_angles_are_decided_exactly_where_the_algebra_knows_their_values() {
    assert_eq!(run(&["check", "sin(pi/4)^2", "1/2"]), (Some(0), "equal\n".into(), String::new()));
    assert_eq!(run(&["check", "sin(pi/3)*2", "2*cos(pi/6)"]).0, Some(0));
    let (code, out, _) = run(&["check", "cos(pi/12)", "cos(pi/4)*cos(pi/6) + sin(pi/4)*sin(pi/6)"]);
    assert_eq!(code, Some(1), "{out}");
    assert!(out.starts_with("not shown equal; first - second =\n") && out.contains("most likely equal"), "{out}");
    let (code, out, _) = run(&["check", "cos(pi/12)", "cos(pi/4)*cos(pi/6)"]);
    assert_eq!(code, Some(1), "{out}");
    assert!(out.starts_with("not equal; first - second =\n"), "{out}");
}

#[test]
fn bad_input_is_status_2_with_a_message() {
    for (a, b, what) in [
        ("Rz(a", "1", "first expression"),
        ("1", "sqrt(x)", "outside the exact algebra"),
        ("Rz(a)", "1", "cannot compare them"),
        ("[[1, 2], [3]]", "1", "entries"),
        ("Qz(a)", "1", "unknown function `Qz`"),
        ("a/b", "1", "only constants divide"),
    ] {
        let (code, out, err) = run(&["check", a, b]);
        assert_eq!(code, Some(2), "{a} vs {b}: {out}");
        assert!(err.starts_with("kingen: error: ") && err.contains(what), "{a} vs {b}: {err}");
        assert!(out.is_empty());
    }
    // a leading minus is an expression, not a flag
    assert_eq!(run(&["check", "-sin(a)", "sin(-a)"]).0, Some(0));
}

#[test]
fn kingen_rotation_from_the_command_line() {
    let (code, out, _) = run(&["rotation", "rpy"]);
    assert_eq!(code, Some(0));
    // the printed entries, read back, are the lecture's matrix
    let entries: Vec<&str> =
        out.lines().filter(|l| l.len() > 5 && l.starts_with('r') && &l[3..6] == " = ").map(|l| &l[6..]).collect();
    assert_eq!(entries.len(), 9, "{out}");
    let printed =
        format!("[[{}], [{}], [{}]]", entries[0..3].join(", "), entries[3..6].join(", "), entries[6..9].join(", "));
    assert!(value(&printed).difference(&value(LECTURE_RPY)).unwrap().is_zero());
    let (code, list, _) = run(&["rotation", "--list"]);
    assert_eq!(code, Some(0));
    assert_eq!(list.lines().count(), 1 + 24 + 2 + 3);
    assert_eq!(run(&["rotation", "euler-zyz", "--format", "latex"]).0, Some(0));
    let (code, _, err) = run(&["rotation", "nope"]);
    assert_eq!(code, Some(2));
    assert!(err.contains("--list"), "{err}");
    // --format rust is tested in rotation_rust.rs; the elementary rotations have no generated form
    assert_eq!(run(&["rotation", "rx", "--format", "rust"]).0, Some(2));
}
