// Every bad row and option is reported in one build, and the stub keeps `arm::fk` defined (no cascade below).
kingen_macros::robot! {
    mod arm {
        joints: [
            revolute { a: 0.5, b: 1 },
            telescopic { a: 0.4 },
            prismatic(0, 0, 0),
            revolute { theta: 0.1 },
        ],
        functions: [fk, fkk],
        scalar: f16,
    }
}

fn main() {
    let _ = arm::fk(&[0.0; 4]);
}
