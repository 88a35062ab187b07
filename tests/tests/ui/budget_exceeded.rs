// An arm whose derivation outgrows the `budget:` given is a compile error at the module's name, not a compiler
// that eats the machine (here a budget so small that the first product of two sums exceeds it).
kingen_macros::robot! {
    mod tiny_budget {
        joints: [revolute { a: 0.5 }, revolute { a: 0.4 }],
        budget: 0.00001,
    }
}

fn main() {
    let _ = tiny_budget::fk(&[0.0, 0.0]);
}
