//! The generated scalar kernels are branch-free in the machine code, not only in the source: builds the example
//! `kernels_asm` (the PUMA 560's `fk`, `jacobian`, `ik`, and `mass_matrix`, `inverse_dynamics`, `ik` of the arm with
//! its inertias, each behind a `#[no_mangle]` wrapper) in release for the target the tests run on, disassembles
//! each wrapper with `objdump -d` and counts its conditional jumps (`j*` other than `jmp`).
//!
//! Ignored by default (it runs a release build and needs `objdump`):
//! `cargo test -p generated-demo --test branch_free -- --ignored --nocapture`.

use std::path::PathBuf;
use std::process::Command;

/// The scalar kernels' wrappers in `examples/kernels_asm.rs`.
const KERNELS: &[&str] = &[
    "kingen_asm_fk",
    "kingen_asm_jacobian",
    "kingen_asm_ik",
    "kingen_asm_mass_matrix",
    "kingen_asm_inverse_dynamics",
    "kingen_asm_dyn_ik",
];

fn target_dir() -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../target"))
}

/// `(conditional jumps, instructions)` of the function `symbol` in `binary`.
fn count(binary: &PathBuf, symbol: &str) -> (usize, usize) {
    let out = Command::new("objdump")
        .args(["-d", "--no-show-raw-insn", &format!("--disassemble={symbol}")])
        .arg(binary)
        .output()
        .expect("objdump runs");
    assert!(out.status.success(), "objdump: {}", String::from_utf8_lossy(&out.stderr));
    let text = String::from_utf8_lossy(&out.stdout);
    let instructions: Vec<&str> = text
        .lines()
        .filter_map(|l| {
            let (addr, rest) = l.split_once(':')?;
            (addr.trim().chars().all(|c| c.is_ascii_hexdigit()) && !addr.trim().is_empty()).then_some(rest.trim())
        })
        .collect();
    let jumps = instructions
        .iter()
        .filter(|i| {
            let op = i.split_whitespace().next().unwrap_or("");
            op.starts_with('j') && op != "jmp" && op != "jmpq"
        })
        .count();
    (jumps, instructions.len())
}

#[test]
#[ignore = "builds the release example and disassembles it with objdump"]
fn scalar_kernels_have_no_conditional_jump() {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let status = Command::new(cargo)
        .args(["build", "--release", "-p", "generated-demo", "--example", "kernels_asm"])
        .status()
        .expect("cargo runs");
    assert!(status.success(), "the release build of kernels_asm failed");
    let binary = target_dir().join("release/examples/kernels_asm");
    let mut failures = Vec::new();
    for symbol in KERNELS {
        let (jumps, instructions) = count(&binary, symbol);
        println!("{symbol}: {jumps} conditional jumps in {instructions} instructions");
        assert!(instructions > 0, "{symbol} not found in {}", binary.display());
        if jumps > 0 {
            failures.push(format!("{symbol}: {jumps}"));
        }
    }
    assert!(failures.is_empty(), "conditional jumps: {}", failures.join(", "));
}
