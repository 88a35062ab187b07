// A derivation error about one row's data is reported at that row: a mass divided by a parameter left symbolic
// is no polynomial, which only the dynamics' derivation finds.
kingen_macros::robot! {
    mod arm {
        joints: [revolute { a: 0.5, mass: 1 / m1 }, revolute { a: 0.4, mass: 1 }],
        functions: [fk, mass_matrix],
    }
}

fn main() {
    let _ = arm::mass_matrix(&[0.0; 2], &arm::Params { m1: 2.0 });
}
