// A joint is revolute or prismatic.
kingen_macros::robot! {
    mod arm {
        joints: [revolute { a: 0.5 }, spherical { a: 0.4 }],
    }
}

fn main() {}
