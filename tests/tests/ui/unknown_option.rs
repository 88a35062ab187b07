// An option the macro does not know is reported with the ones it does.
kingen_macros::robot! {
    mod arm {
        joints: [revolute { a: 0.5 }],
        precision: f64,
    }
}

fn main() {}
