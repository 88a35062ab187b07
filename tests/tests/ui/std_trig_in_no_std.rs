// std's sin_cos cannot be used by a no_std module.
kingen_macros::robot! {
    mod arm {
        joints: [revolute { a: 0.5 }],
        no_std: true,
        trig: std,
    }
}

fn main() {}
