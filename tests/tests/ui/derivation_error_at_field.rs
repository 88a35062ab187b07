// A derivation error about one element of a row's list is reported at that element: the second coordinate of
// the centre of mass, divided by a parameter left symbolic, is no polynomial.
kingen_macros::robot! {
    mod arm {
        joints: [revolute { a: 0.5, mass: 1, com: [0.1, 1 / m1, 0] }, revolute { a: 0.4, mass: 1 }],
        functions: [fk, inverse_dynamics],
    }
}

fn main() {
    let _ = arm::inverse_dynamics(&[0.0; 2], &[0.0; 2], &[0.0; 2], &arm::Params { m1: 2.0 });
}
