// A row whose geometry cannot be derived is reported at the column at fault: a twist divided by a parameter is
// no angle the algebra can take the sine of.
kingen_macros::robot! {
    mod arm {
        joints: [revolute(0.5, 0, 0, 0), revolute(0.4, 1 / l, 0, 0)],
        functions: [fk],
    }
}

fn main() {
    let _ = arm::fk(&[0.0; 2], &arm::Params { l: 2.0 });
}
