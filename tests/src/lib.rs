//! Workspace integration tests live in `tests/tests/`; this library holds what several of them share.

pub mod chains;

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

/// The `kingen` binary beside the running test executable (`target/<profile>/deps/..` ->
/// `target/<profile>/kingen`), built (or found up to date) once per test binary by the cargo running the tests:
/// cargo builds only the library of a dependency for another crate's tests, never its binaries.
///
/// # Panics
/// If the build fails.
pub fn kingen_binary() -> &'static Path {
    static BIN: OnceLock<PathBuf> = OnceLock::new();
    BIN.get_or_init(|| {
        let exe = std::env::current_exe().expect("the test executable");
        let dir = exe.parent().and_then(|deps| deps.parent()).expect("target/<profile>/deps");
        let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
        let mut build = Command::new(cargo);
        build.args(["build", "--quiet", "-p", "kingen", "--bin", "kingen"]);
        build.current_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/.."));
        if dir.file_name().is_some_and(|p| p == "release") {
            build.arg("--release");
        }
        assert!(build.status().expect("cargo runs").success(), "cargo build -p kingen --bin kingen failed");
        dir.join(format!("kingen{}", std::env::consts::EXE_SUFFIX))
    })
}

/// `kingen ARGS` as a process: its exit code, standard output and standard error.
///
/// # Panics
/// If the program cannot be started or prints something that is not UTF-8.
#[must_use]
pub fn run_kingen(args: &[&str]) -> (Option<i32>, String, String) {
    let out = Command::new(kingen_binary()).args(args).output().expect("kingen runs");
    (out.status.code(), String::from_utf8(out.stdout).expect("utf-8"), String::from_utf8(out.stderr).expect("utf-8"))
}
