//! The two-link arm's equations of motion `tau = M(q) qdd + C(q, qd) qd + G(q)` by Lagrange, printed, and checked
//! at one configuration against the numeric path's Newton–Euler (`cargo run -p kingen --example dynamics`).

use kingen::emit::text;
use kingen::sym::{present, Name};

fn main() {
    let arm = kingen::robot::builtin("planar2r-dyn").expect("a built-in robot");
    let eom = kingen::dynamics::lagrange(&arm).expect("the derivation");
    let n = arm.dof();
    for i in 0..n {
        for j in 0..n {
            println!("M{}{} = {}", i + 1, j + 1, text(&present(&eom.mass[i][j])));
        }
    }
    for i in 0..n {
        println!("C{} = {}", i + 1, text(&present(&eom.coriolis[i])));
        println!("G{} = {}", i + 1, text(&present(&eom.gravity[i])));
    }

    // with values for the arm's symbols, the closed forms at q = (0.3, -0.7), qd = (0.5, 1), qdd = (-1, 2)
    // equal the numeric path's recursive Newton–Euler
    let parameters = [
        ("L1", 1.0),
        ("L2", 0.8),
        ("m1", 2.0),
        ("m2", 1.5),
        ("lc1", 0.5),
        ("lc2", 0.4),
        ("I1", 0.2),
        ("I2", 0.1),
        ("g", 9.81),
    ];
    let parameter = |name: Name| parameters.iter().find(|(p, _)| *p == name.as_str()).map(|(_, v)| *v);
    let (q, qd, qdd) = ([0.3, -0.7], [0.5, 1.0], [-1.0, 2.0]);
    let value = |name: Name| {
        let s = name.as_str();
        let pick = |v: &[f64; 2], prefix: &str| s.strip_prefix(prefix)?.parse::<usize>().ok().map(|i| v[i - 1]);
        pick(&qdd, "qdd").or_else(|| pick(&qd, "qd")).or_else(|| pick(&q, "q")).or_else(|| parameter(name))
    };
    let num = arm.numeric(&parameter).expect("every parameter has a value");
    let want = kingen::numeric::rnea(&num, &q, &qd, &qdd);
    for (i, tau) in eom.torque().iter().enumerate() {
        let got = tau.eval(&value).expect("every symbol has a value");
        println!("tau{} = {got:.6} (numeric {:.6})", i + 1, want[i]);
        assert!((got - want[i]).abs() < 1e-9 * (1.0 + want[i].abs()));
    }
}
