// A derivation error leaves a stub of every function asked for, with its arguments (the parameters left, the
// batch forms): the code using the module gets no "cannot find function" or "wrong number of arguments" errors,
// only the derivation's (here `ik`'s, on a spherical wrist after three skew axes).
kingen_macros::robot! {
    mod arm {
        joints: [
            revolute { a: 0.1, alpha: 0.3, d: 0.4, mass: 2, com: [0.1, 0, 0] },
            revolute { a: a2, alpha: 1.1, mass: 3 },
            revolute { a: 0.2, alpha: -0.7, d: 0.1, mass: 1 },
            revolute { alpha: -pi/2, d: 0.35, mass: 1 },
            revolute { alpha: pi/2, mass: 0.5 },
            revolute { d: 0.1, mass: 0.2 },
        ],
        functions: [fk, jacobian, inverse_dynamics, mass_matrix, ik],
        batch: true,
    }
}

fn main() {
    let p = arm::Params { a2: 0.5 };
    let q = [0.0; arm::DOF];
    let tau: [f64; 6] = arm::inverse_dynamics(&q, &q, &q, &p);
    let m: [[f64; 6]; 6] = arm::mass_matrix(&q, &p);
    let j = arm::jacobian(&q, &p);
    let t = arm::fk(&q, &p);
    let (branches, valid): ([[f64; 6]; 8], [bool; 8]) = arm::ik(&t, &p);
    let lanes: [[[f64; 4]; 4]; 4] = arm::fk_batch::<4>(&[[0.0; 4]; 6], &p);
    let mut out = vec![([[0.0; 6]; 8], [false; 8]); 2];
    arm::ik_many(&[t, t], &p, &mut out);
    let _ = (tau, m, j[0][0], branches, valid, lanes);
}
