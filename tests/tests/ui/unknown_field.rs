// A field a row does not have is reported with the fields it may have.
kingen_macros::robot! {
    mod arm {
        joints: [revolute { a: 0.5, lenght: 0.2 }],
    }
}

fn main() {}
