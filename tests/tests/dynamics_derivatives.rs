//! The derivatives of the dynamics (forward mode over the Newton–Euler and forward-dynamics programs): equal to
//! central differences of the programs on random inputs, `d qdd / d tau` equal to `M^-1`, and on the planar arm
//! exactly equal to the derivatives of Lagrange's closed form.

use kingen::dynamics::{
    forward_dynamics_derivatives_program, forward_dynamics_program, inverse_dynamics_derivatives_program, lagrange,
    newton_euler, qd, qdd, torque_input, Quantity,
};
use kingen::robot::{builtin, Robot};
use kingen::sym::{Expr, Name, Program};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::collections::BTreeMap;

type Values = BTreeMap<Name, f64>;

fn run(p: &Program, v: &Values) -> Vec<f64> {
    p.eval(&|n| v.get(&n).copied()).unwrap()
}

/// The step of the central differences: their truncation error (`h^2 f'''`) is below 1e-8 here.
const H: f64 = 1e-4;

/// The central difference of `p`'s first `outputs` outputs by `x` at `v`, and the largest output's size.
fn central(p: &Program, v: &Values, x: Name, outputs: usize) -> (Vec<f64>, f64) {
    let at = |dx: f64| {
        let mut w = v.clone();
        *w.get_mut(&x).unwrap() += dx;
        run(p, &w)[..outputs].to_vec()
    };
    let size = at(0.0).iter().fold(0.0f64, |m, f| m.max(f.abs()));
    (at(H).iter().zip(at(-H)).map(|(a, b)| (a - b) / (2.0 * H)).collect(), size)
}

/// Within 1e-6 relative, plus the differences' own rounding (`eps |f| / h`: for the PUMA's wrist accelerations
/// of 10^5 rad/s^2, about 1e-7).
fn agrees(got: f64, fd: f64, size: f64) -> bool {
    (got - fd).abs() <= 1e-6 * (1.0 + fd.abs()) + 100.0 * f64::EPSILON * size / H
}

fn check_against_differences(robot: &Robot, params: &Values, count: usize, seed: u64) {
    let n = robot.dof();
    let tau = newton_euler(robot, &[Quantity::Torque]).unwrap().program();
    let dtau = inverse_dynamics_derivatives_program(robot).unwrap();
    let forward = forward_dynamics_program(robot).unwrap();
    let dforward = forward_dynamics_derivatives_program(robot).unwrap();
    let num = robot.numeric(&|p| params.get(&p).copied()).unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    for _ in 0..count {
        let mut v = params.clone();
        for i in 1..=n {
            v.insert(Name::joint(i), rng.gen_range(-3.0..3.0));
            // a difference across qd_i = 0 would measure the Coulomb friction's step, not a derivative
            let rate: f64 = rng.gen_range(-2.0..2.0);
            v.insert(qd(i), if rate.abs() < 10.0 * H { 10.0 * H } else { rate });
            v.insert(qdd(i), rng.gen_range(-2.0..2.0));
            v.insert(torque_input(i), rng.gen_range(-10.0..10.0));
        }
        // inverse dynamics: outputs tau_i, then per i: dq_1..n, dqd_1..n
        let d = run(&dtau, &v);
        assert_eq!(d.len(), n + 2 * n * n);
        let vars: Vec<Name> = (1..=n).map(Name::joint).chain((1..=n).map(qd)).collect();
        for (k, x) in vars.iter().enumerate() {
            let (fd, size) = central(&tau, &v, *x, n);
            for i in 0..n {
                let got = d[n + i * 2 * n + k];
                assert!(agrees(got, fd[i], size), "{}: dtau{}/d{x}: {got} vs {}", robot.name, i + 1, fd[i]);
            }
        }
        // forward dynamics: per i: dq, dqd, dtau
        let d = run(&dforward, &v);
        let vars: Vec<Name> = vars.iter().copied().chain((1..=n).map(torque_input)).collect();
        for (k, x) in vars.iter().enumerate() {
            let (fd, size) = central(&forward, &v, *x, n);
            for i in 0..n {
                let got = d[n + i * 3 * n + k];
                assert!(agrees(got, fd[i], size), "{}: dqdd{}/d{x}: {got} vs {}", robot.name, i + 1, fd[i]);
            }
        }
        // d qdd / d tau = M^-1
        let q: Vec<f64> = (1..=n).map(|i| v[&Name::joint(i)]).collect();
        let inverse = kingen::numeric::mass_matrix(&num, &q).try_inverse().unwrap();
        for i in 0..n {
            for j in 0..n {
                let got = d[n + i * 3 * n + 2 * n + j];
                assert!((got - inverse[(i, j)]).abs() < 1e-9 * (1.0 + inverse[(i, j)].abs()), "{}: M^-1", robot.name);
            }
        }
    }
}

#[test]
fn derivatives_equal_central_differences() {
    check_against_differences(&builtin("puma560-dyn").unwrap(), &Values::new(), 1_000, 1);
    let planar = builtin("planar2r-dyn").unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(2);
    let params: Values = planar.parameters().into_iter().map(|p| (p, rng.gen_range(0.2..2.0))).collect();
    check_against_differences(&planar, &params, 1_000, 3);
}

fn inline(p: &Program, e: &Expr) -> Expr {
    e.map_vars(&|j| inline(p, &p.lets[j]))
}

#[test]
fn derivatives_of_the_planar_arm_equal_the_closed_forms_exactly() {
    let robot = builtin("planar2r-dyn").unwrap();
    let torque = lagrange(&robot).unwrap().torque();
    let d = inverse_dynamics_derivatives_program(&robot).unwrap();
    for (i, tau) in torque.iter().enumerate() {
        for (k, x) in [Name::joint(1), Name::joint(2), qd(1), qd(2)].into_iter().enumerate() {
            let name = format!("dtau{}_d{x}", i + 1);
            let out = d.outputs.iter().find(|o| o.name == name).unwrap_or_else(|| panic!("{name}"));
            assert_eq!(d.outputs[2 + i * 4 + k].name, name);
            assert_eq!(inline(&d, &out.expr).to_trig().unwrap(), tau.diff(x), "{name}");
        }
    }
}
