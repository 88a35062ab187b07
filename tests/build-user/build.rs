//! Generates the kernels of two arms into OUT_DIR: the built-in PUMA 560 with its usual geometry, and this
//! crate's own robot file (cargo reruns this script when `robots/arm3.toml` changes, and only then).
fn main() {
    kingen::build::Generator::new()
        .robot("puma560")
        .robot_file("robots/arm3.toml")
        .set("a2", 0.4318)
        .set("a3", 0.0203)
        .set("d2", 0.15005)
        .set("d4", 0.4318)
        .set("d6", 0.05625)
        .functions(&["fk", "jacobian"])
        .generate()
        .unwrap_or_else(|e| panic!("kingen: {e}"));
}
