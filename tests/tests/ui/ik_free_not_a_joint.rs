// `ik(free: ..)` naming a joint the arm does not have (the Panda has q1 .. q7), and a free joint on a
// six-joint arm: each reported at its token.
kingen_macros::robot! {
    mod panda {
        file: "../../../../kingen/robots/panda.toml",
        functions: [fk, ik(free: q9)],
    }
}

kingen_macros::robot! {
    mod ur5 {
        file: "../../../../kingen/robots/ur5.toml",
        functions: [ik(free: q3)],
    }
}

fn main() {}
