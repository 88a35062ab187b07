// A row written as DH columns needs exactly four: a, alpha, d, theta.
kingen_macros::robot! {
    mod arm {
        joints: [
            revolute(0.5, 0, 0, 0),
            revolute(0.4, 0, 0),
        ],
    }
}

fn main() {}
