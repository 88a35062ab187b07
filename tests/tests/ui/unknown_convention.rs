// An unknown DH convention is reported at its name, with the two that exist.
kingen_macros::robot! {
    mod arm {
        convention: craig,
        joints: [revolute { a: 0.5 }],
    }
}

fn main() {}
