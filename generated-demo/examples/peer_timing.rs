//! The Rust half of the CasADi peer benchmark (`peer/casadi/run.py`, see the README): times the generated
//! `puma560_dyn` kernels on the script's precomputed inputs and writes their outputs, and kingen's numeric path's,
//! for the script's check. Not a test and not part of CI.
//!
//! ```text
//! peer_timing time <inputs.bin> <repetitions>    # one line per kernel and repetition: `<kernel> <ns per call>`
//! peer_timing check <inputs.bin> <count> <generated.bin> <numeric.bin>
//! ```
//!
//! `inputs.bin` holds `n` samples as three little-endian `f64` arrays `q[n][6]`, `qd[n][6]`, `qdd[n][6]`, one after
//! the other. The check files hold, per sample, `fk` (16, row-major), `jacobian` (36, row-major), `mass_matrix`
//! (36, row-major) and `inverse_dynamics` (6): 94 `f64`.

use generated_demo::puma560_dyn;
use kingen::numeric::{self, JacobianFrame, NumRobot};
use std::hint::black_box;
use std::time::Instant;

type Joints = [f64; 6];

fn read_inputs(path: &str) -> (Vec<Joints>, Vec<Joints>, Vec<Joints>) {
    let bytes = std::fs::read(path).unwrap_or_else(|e| panic!("reading {path}: {e}"));
    assert_eq!(bytes.len() % (3 * 6 * 8), 0, "{path}: not three arrays of [f64; 6]");
    let n = bytes.len() / (3 * 6 * 8);
    let values: Vec<f64> = bytes.chunks_exact(8).map(|b| f64::from_le_bytes(b.try_into().unwrap())).collect();
    let array = |k: usize| -> Vec<Joints> {
        values[k * 6 * n..(k + 1) * 6 * n].chunks_exact(6).map(|c| c.try_into().unwrap()).collect()
    };
    (array(0), array(1), array(2))
}

/// Nanoseconds per call of `f` over every input.
fn per_call(n: usize, mut f: impl FnMut()) -> f64 {
    let start = Instant::now();
    f();
    start.elapsed().as_secs_f64() * 1e9 / n as f64
}

fn time(path: &str, repetitions: usize) {
    let (qs, qds, qdds) = read_inputs(path);
    let n = qs.len();
    for _ in 0..repetitions {
        let ns = per_call(n, || {
            for q in &qs {
                black_box(puma560_dyn::fk(black_box(q)));
            }
        });
        println!("fk {ns:.3}");
        let ns = per_call(n, || {
            for q in &qs {
                black_box(puma560_dyn::jacobian(black_box(q)));
            }
        });
        println!("jacobian {ns:.3}");
        let ns = per_call(n, || {
            for q in &qs {
                black_box(puma560_dyn::mass_matrix(black_box(q)));
            }
        });
        println!("mass_matrix {ns:.3}");
        let ns = per_call(n, || {
            for ((q, qd), qdd) in qs.iter().zip(&qds).zip(&qdds) {
                black_box(puma560_dyn::inverse_dynamics(black_box(q), black_box(qd), black_box(qdd)));
            }
        });
        println!("inverse_dynamics {ns:.3}");
    }
}

fn write(path: &str, values: &[f64]) {
    let bytes: Vec<u8> = values.iter().flat_map(|v| v.to_le_bytes()).collect();
    std::fs::write(path, bytes).unwrap_or_else(|e| panic!("writing {path}: {e}"));
}

fn check(path: &str, count: usize, generated_path: &str, numeric_path: &str) {
    let (qs, qds, qdds) = read_inputs(path);
    let robot: NumRobot = kingen::robot::builtin("puma560-dyn").unwrap().numeric(&|_| None).unwrap();
    let (mut generated, mut reference) = (Vec::new(), Vec::new());
    for ((q, qd), qdd) in qs.iter().zip(&qds).zip(&qdds).take(count) {
        generated.extend(puma560_dyn::fk(q).iter().flatten());
        generated.extend(puma560_dyn::jacobian(q).iter().flatten());
        generated.extend(puma560_dyn::mass_matrix(q).iter().flatten());
        generated.extend(puma560_dyn::inverse_dynamics(q, qd, qdd));
        let fk = numeric::fk(&robot, q);
        let jacobian = numeric::jacobian(&robot, q, JacobianFrame::Base);
        let mass = numeric::mass_matrix(&robot, q);
        reference.extend((0..16).map(|k| fk[(k / 4, k % 4)]));
        reference.extend((0..36).map(|k| jacobian[(k / 6, k % 6)]));
        reference.extend((0..36).map(|k| mass[(k / 6, k % 6)]));
        reference.extend(numeric::rnea(&robot, q, qd, qdd).iter());
    }
    write(generated_path, &generated);
    write(numeric_path, &reference);
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    match args.get(1).map(String::as_str) {
        Some("time") if args.len() == 4 => time(&args[2], args[3].parse().expect("repetitions")),
        Some("check") if args.len() == 6 => check(&args[2], args[3].parse().expect("count"), &args[4], &args[5]),
        _ => {
            eprintln!("usage: peer_timing time <inputs.bin> <repetitions> | check <inputs.bin> <count> <generated.bin> <numeric.bin>");
            std::process::exit(2);
        }
    }
}
