//! `kingen check` as a process: exit status 0 when equal, 1 when not, 2 for bad input.

use std::path::PathBuf;
use std::process::{Command, Output};
use std::sync::OnceLock;

/// The `kingen` binary beside this test's executable (`target/<profile>/kingen`), built (or brought up to
/// date) once per run: cargo builds only the library of a dependency, never its binaries.
fn kingen() -> &'static PathBuf {
    static BIN: OnceLock<PathBuf> = OnceLock::new();
    BIN.get_or_init(|| {
        let exe = std::env::current_exe().expect("the test executable");
        let dir = exe.parent().and_then(|deps| deps.parent()).expect("target/<profile>/deps");
        let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
        let mut build = Command::new(cargo);
        build.args(["build", "-p", "kingen", "--bin", "kingen"]);
        if dir.file_name().is_some_and(|p| p == "release") {
            build.arg("--release");
        }
        let status = build.status().expect("cargo runs");
        assert!(status.success(), "cargo build -p kingen --bin kingen failed");
        dir.join(format!("kingen{}", std::env::consts::EXE_SUFFIX))
    })
}

fn run(args: &[&str]) -> Output {
    Command::new(kingen()).args(args).output().expect("kingen runs")
}

#[test]
fn binary_is_there() {
    let out = run(&["check", "1", "1"]);
    assert_eq!(out.status.code(), Some(0));
}
