//! The macro's compile-time errors: one small file per diagnostic in `tests/ui/`, each with its committed
//! `.stderr` (regenerate with `TRYBUILD=overwrite` and review the diff).

#[test]
fn compile_fail() {
    let t = trybuild::TestCases::new();
    t.compile_fail("tests/ui/*.rs");
}
