//! Generated kernels for the PUMA 560 with its dynamics: a header-only C file and a NumPy module written into a
//! directory (the first argument, or the system's temporary directory), as `kingen c` and `kingen python` write
//! them (`cargo run -p kingen --example generate_c [-- DIR]`).

use kingen::emit::module::kernels;

fn main() {
    let dir = std::env::args().nth(1).map_or_else(std::env::temp_dir, std::path::PathBuf::from);
    let robot = kingen::robot::builtin("puma560-dyn").expect("a built-in robot");
    let ks = kernels(&robot, &["fk", "jacobian", "inverse_dynamics", "ik"]).expect("the derivations");

    let options = kingen::emit::c::COptions { prefix: Some("puma".into()), ..Default::default() };
    let header = kingen::emit::c::header(&robot, &ks, &options).expect("C");
    let python = kingen::emit::python::module(&robot, &ks).expect("NumPy");
    for (file, text) in [("puma.h", &header), ("puma.py", &python)] {
        let path = dir.join(file);
        std::fs::write(&path, text).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        println!("wrote {} ({} lines)", path.display(), text.lines().count());
    }
    for line in header.lines().filter(|l| l.starts_with("static inline void puma_")) {
        println!("{line}");
    }
}
