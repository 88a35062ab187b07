//! The macro's compile-time errors: one small file per diagnostic in `tests/ui/`, each with its committed
//! `.stderr` (regenerate with `TRYBUILD=overwrite` and review the diff).

#[test]
fn compile_fail() {
    // a robot file nested 100,000 parentheses deep, written here rather than committed (200 kB)
    let deep = format!("{}a{}", "(".repeat(100_000), ")".repeat(100_000));
    std::fs::write(
        "tests/ui/deep_nesting.toml",
        format!("name = \"deep\"\n\n[[joint]]\ntype = \"revolute\"\na = \"{deep}\"\n"),
    )
    .expect("the test directory is writable");
    let t = trybuild::TestCases::new();
    t.compile_fail("tests/ui/*.rs");
}
