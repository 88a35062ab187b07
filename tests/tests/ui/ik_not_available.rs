// Closed-form IK asked for an arm without one; for now the IK derivation is not available at all, so `ik` is
// refused for every arm (update this test when it lands: a planar arm with a closed form then passes, this one
// with no spherical wrist must still fail).
kingen_macros::robot! {
    mod arm {
        joints: [revolute { a: 0.5, alpha: 0.3 }, revolute { a: 0.4, alpha: 1.1 }, revolute { a: 0.3, d: 0.2 }],
        functions: [fk, ik],
    }
}

fn main() {}
