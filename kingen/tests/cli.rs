//! The `kingen` program run as a user runs it: output on success, one clear line and exit status 2 on bad input.

use std::io::Write;
use std::process::{Command, Output};

fn kingen(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_kingen")).args(args).output().expect("runs")
}

fn robot_file(name: &str, text: &str) -> String {
    let dir = std::env::temp_dir().join(format!("kingen-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::File::create(&path).unwrap().write_all(text.as_bytes()).unwrap();
    path.to_string_lossy().into_owned()
}

/// Asserts a failure with exit status 2, one line on stderr containing every fragment, and no panic.
fn fails_with(out: &Output, fragments: &[&str]) {
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "exit status for: {err}");
    assert!(!err.contains("panicked") && !err.contains("RUST_BACKTRACE"), "no panic: {err}");
    assert_eq!(err.trim_end().lines().count(), 1, "one line: {err}");
    for f in fragments {
        assert!(err.contains(f), "`{f}` in: {err}");
    }
    assert!(out.stdout.is_empty(), "nothing on stdout");
}

#[test]
fn fk_puma560_prints_twelve_entries() {
    let out = kingen(&["fk", "puma560"]);
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    let names: Vec<&str> = text.lines().map(|l| l.split(" = ").next().unwrap()).collect();
    assert_eq!(names, ["n_x", "n_y", "n_z", "s_x", "s_y", "s_z", "a_x", "a_y", "a_z", "p_x", "p_y", "p_z"]);
}

#[test]
fn eval_prints_the_fk_matrix_as_json() {
    let out = kingen(&["eval", "planar2r", "--q", "0,0", "--set", "L1=1,L2=0.5"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["fk"][0][3].as_f64(), Some(1.5));
    assert_eq!(v["fk"][3][3].as_f64(), Some(1.0));
}

#[test]
fn a_robot_file_with_a_syntax_error_names_the_line() {
    let path = robot_file("syntax.toml", "name = \"x\"\n[[joint]]\ntype = \"revolute\"\na = = 1\n");
    fails_with(&kingen(&["fk", &path]), &[&path, ":4:"]);
}

#[test]
fn an_unknown_key_names_the_line_and_the_key() {
    let path = robot_file("key.toml", "[[joint]]\ntype = \"revolute\"\nalfa = 0\n");
    fails_with(&kingen(&["fk", &path]), &[&path, ":3:", "alfa"]);
}

#[test]
fn a_bad_value_names_the_line_the_joint_and_the_field() {
    let path =
        robot_file("value.toml", "[[joint]]\ntype = \"revolute\"\n\n[[joint]]\ntype = \"revolute\"\nalpha = \"pi/\"\n");
    fails_with(&kingen(&["fk", &path]), &[&path, ":6:", "joint 2", "alpha"]);
    let path = robot_file("kind.toml", "[[joint]]\ntype = \"rotary\"\n");
    fails_with(&kingen(&["fk", &path]), &[":2:", "joint 1", "type", "\"revolute\" or \"prismatic\""]);
    let path = robot_file("array.toml", "[[joint]]\ntype = \"revolute\"\na = [1, 2]\n");
    fails_with(&kingen(&["fk", &path]), &[":3:", "`a`", "expected a number or an expression string"]);
}

#[test]
fn an_unknown_robot_lists_the_built_in_ones() {
    fails_with(&kingen(&["fk", "puma650"]), &["puma650", "unknown robot", "puma560"]);
    fails_with(&kingen(&["fk", "missing/arm.toml"]), &["missing/arm.toml", "cannot read"]);
}

#[test]
fn eval_rejects_a_wrong_number_of_joint_values() {
    fails_with(&kingen(&["eval", "planar2r", "--q", "1,2,3", "--set", "L1=1,L2=1"]), &["--q", "2 joints", "3 values"]);
}

#[test]
fn eval_names_a_symbol_without_a_value() {
    fails_with(&kingen(&["eval", "planar2r", "--q", "1,2", "--set", "L1=1"]), &["`L2`", "--set L2="]);
}

#[test]
fn eval_rejects_a_value_that_is_not_a_number() {
    fails_with(&kingen(&["eval", "planar2r", "--q", "1,x"]), &["--q", "`x` is not a number"]);
    fails_with(&kingen(&["eval", "planar2r", "--q", "1,2", "--set", "L1=one"]), &["--set L1", "`one`"]);
    fails_with(&kingen(&["eval", "planar2r", "--q", "1,2", "--set", "L1"]), &["--set", "NAME=VALUE"]);
}

#[test]
fn fk_rejects_a_frame_out_of_range() {
    fails_with(&kingen(&["fk", "planar2r", "--frame", "3"]), &["--frame 3", "from 1 to 2"]);
}
