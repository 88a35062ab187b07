// `tip:` chooses a URDF's tip link: beside a robot file that is not a URDF it is reported at the value.
kingen_macros::robot! {
    mod arm {
        file: "../../../../kingen/robots/planar2r.toml",
        tip: "tool0",
    }
}

fn main() {}
