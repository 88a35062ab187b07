// `ik` for an arm of a class with closed forms whose derivation still fails: a spherical wrist after three skew
// axes (a general 3R position problem, which the algebraic steps do not solve). The error is the derivation's,
// reported at the `ik` token rather than at the module's name.
kingen_macros::robot! {
    mod arm {
        functions: [fk, ik],
        joints: [
            revolute(0.15, 0.4, 0.3, 0),
            revolute { a: 0.45, alpha: 1.2 },
            revolute(0.25, -0.6, 0.05, 0),
            revolute { alpha: -pi/2, d: 0.35 },
            revolute { alpha: pi/2 },
            revolute { d: 0.1 },
        ],
    }
}

fn main() {}
