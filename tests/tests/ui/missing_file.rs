// A robot file that does not exist (paths are relative to the using crate's Cargo.toml).
kingen_macros::robot! {
    mod arm {
        file: "robots/no_such_arm.toml",
    }
}

fn main() {}
