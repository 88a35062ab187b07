//! `kingen::build::Generator` in a real build: after `touch src/lib.rs` cargo does not run the build script of
//! `tests/build-user` again (its `output` file keeps its time), after `touch robots/arm3.toml` it does. It runs
//! cargo three times (about 20 s once the workspace is built).

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::SystemTime;

const CRATE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/build-user");

fn build() {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let status = Command::new(cargo)
        .args(["build", "--quiet", "-p", "kingen-build-user"])
        .current_dir(CRATE)
        .status()
        .expect("cargo runs");
    assert!(status.success(), "cargo build -p kingen-build-user failed");
}

/// The newest `target/debug/build/kingen-build-user-*/output` (what the build script printed, rewritten at
/// every run) and its modification time.
fn script_output() -> (PathBuf, SystemTime) {
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("../target"), PathBuf::from);
    let mut newest: Option<(PathBuf, SystemTime)> = None;
    for entry in std::fs::read_dir(target.join("debug/build")).expect("target/debug/build").flatten() {
        let output = entry.path().join("output");
        if !entry.file_name().to_string_lossy().starts_with("kingen-build-user-") || !output.exists() {
            continue;
        }
        let time = std::fs::metadata(&output).and_then(|m| m.modified()).expect("a time");
        if newest.as_ref().is_none_or(|(_, t)| time > *t) {
            newest = Some((output, time));
        }
    }
    newest.expect("the build script ran")
}

fn touch(path: &str) {
    let file = std::fs::OpenOptions::new().append(true).open(Path::new(CRATE).join(path)).expect("the file");
    file.set_modified(SystemTime::now()).expect("set the time");
}

#[test]
fn touching_a_source_file_does_not_rerun_the_derivation() {
    build();
    let (output, before) = script_output();
    std::thread::sleep(std::time::Duration::from_millis(1100));
    touch("src/lib.rs");
    build();
    let after_source = std::fs::metadata(&output).unwrap().modified().unwrap();
    assert_eq!(after_source, before, "the build script ran again after touching src/lib.rs");
    touch("robots/arm3.toml");
    build();
    let (_, after_robot) = script_output();
    assert!(after_robot > before, "the build script did not run after touching robots/arm3.toml");
}
