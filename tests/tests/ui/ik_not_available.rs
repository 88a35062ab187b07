// Closed-form IK asked for an arm without one: a 6R arm whose wrist axes do not meet (a4 != 0, twisted links)
// and whose other axes are neither parallel nor intersecting, so it is in no class kingen solves.
kingen_macros::robot! {
    mod arm {
        joints: [
            revolute { a: 0.1, alpha: 0.3, d: 0.4 },
            revolute { a: 0.5, alpha: 1.1 },
            revolute { a: 0.2, alpha: -0.7, d: 0.1 },
            revolute { a: 0.15, alpha: 0.9, d: 0.35 },
            revolute { a: 0.05, alpha: -1.2 },
            revolute { d: 0.1 },
        ],
        functions: [fk, ik],
    }
}

fn main() {}
