//! How the derivation grows with the number of joints: FK and the Jacobian of planar NR chains (one run of
//! parallel axes: cumulative angles keep it polynomial) and of N-joint snakes (`Rz(qi) Tx(0.1) Rx(pi/2)`: no two
//! axes parallel, so the expanded closed forms, about 1.6^N terms an entry, grow exponentially until the budget
//! stops them); and the generated `fk` and `jacobian` kernels of both (`kingen rust --what fk,jacobian`: past
//! the closed forms' budget the kernels come from the recorded product of the link transforms, linear in N).
//!
//! `cargo bench -p kingen --bench growth` runs criterion on each size, then prints the growth fitted to the
//! medians: the exponent `k` of `time ~ N^k` between the smallest and the largest size that finished.

use criterion::{black_box, Criterion};
use kingen::kinematics::{forward_kinematics_in, jacobian, Angles, JacobianFrame};
use kingen::robot::{parse_robot, Robot};
use kingen::sym::{budget, present};
use std::time::{Duration, Instant};

fn chain(n: usize, link: &str) -> Robot {
    let motions: Vec<String> = (1..=n).map(|i| format!("Rz(q{i}) {link}")).collect();
    parse_robot(&format!("chain = \"{}\"", motions.join(" ")), &format!("chain{n}")).expect("a valid chain")
}

/// What `kingen fk` and `kingen jacobian` do: derive, then present every entry.
fn fk_and_jacobian(r: &Robot) -> usize {
    let fk = forward_kinematics_in(r, Angles::Cumulative).expect("derives");
    let j = jacobian(&fk, JacobianFrame::Base);
    let fk_entries = fk.tool.named_entries().into_iter().map(|(_, p)| present(&p));
    let j_entries = j.named_entries().into_iter().map(|(_, p)| present(&p));
    fk_entries.chain(j_entries).count()
}

/// What `kingen rust ROBOT --what fk,jacobian` derives: the two kernels, programs included.
fn fk_and_jacobian_kernels(r: &Robot) -> usize {
    let kernels = kingen::emit::module::kernels(r, &["fk", "jacobian"]).expect("derives");
    kernels.iter().map(|k| k.program.op_count().arithmetic()).sum()
}

fn median_seconds(r: &Robot, measure: fn(&Robot) -> usize) -> Option<f64> {
    let mut times = Vec::new();
    for _ in 0..5 {
        let start = Instant::now();
        budget::within(budget::Budget::DEFAULT, || measure(r)).ok()?;
        times.push(start.elapsed().as_secs_f64());
    }
    times.sort_by(f64::total_cmp);
    Some(times[2])
}

fn growth(name: &str, link: &str, sizes: &[usize], measure: fn(&Robot) -> usize) {
    let done: Vec<(usize, f64)> =
        sizes.iter().filter_map(|&n| Some((n, median_seconds(&chain(n, link), measure)?))).collect();
    for (n, t) in &done {
        println!("growth {name} N={n}: median {:.3} ms", t * 1e3);
    }
    for n in sizes.iter().filter(|n| !done.iter().any(|(m, _)| m == *n)) {
        println!("growth {name} N={n}: stopped by the derivation budget");
    }
    if done.len() >= 2 {
        // least squares of ln t on ln N (a power law) and on N (an exponential), over every size that finished
        let fit = |x: &dyn Fn(f64) -> f64| {
            let pts: Vec<(f64, f64)> = done.iter().map(|(n, t)| (x(*n as f64), t.ln())).collect();
            let m = pts.len() as f64;
            let (mx, my) = (pts.iter().map(|p| p.0).sum::<f64>() / m, pts.iter().map(|p| p.1).sum::<f64>() / m);
            let sxy: f64 = pts.iter().map(|(a, b)| (a - mx) * (b - my)).sum();
            let sxx: f64 = pts.iter().map(|(a, _)| (a - mx) * (a - mx)).sum();
            sxy / sxx
        };
        let (k, r) = (fit(&f64::ln), fit(&|n| n));
        let (first, last) = (done[0].0, done[done.len() - 1].0);
        println!(
            "growth {name}: time ~ N^{k:.2} (least squares, N = {first}..{last}); as an exponential, doubling every {:.1} joints",
            std::f64::consts::LN_2 / r
        );
    }
}

fn benches(c: &mut Criterion) {
    let mut g = c.benchmark_group("growth");
    g.sample_size(10).measurement_time(Duration::from_secs(2)).warm_up_time(Duration::from_millis(200));
    for n in [4, 8, 16, 32] {
        let r = chain(n, "Tx(0.1)");
        g.bench_function(format!("planar {n}R fk + jacobian"), |b| b.iter(|| fk_and_jacobian(black_box(&r))));
    }
    for n in [6, 12] {
        let r = chain(n, "Tx(0.1) Rx(pi/2)");
        g.bench_function(format!("snake {n} fk + jacobian"), |b| b.iter(|| fk_and_jacobian(black_box(&r))));
    }
    for n in [6, 12, 24, 48] {
        let r = chain(n, "Tx(0.1) Rx(pi/2)");
        g.bench_function(format!("snake {n} fk + jacobian kernels"), |b| {
            b.iter(|| fk_and_jacobian_kernels(black_box(&r)));
        });
    }
    g.finish();
    growth("planar", "Tx(0.1)", &[4, 8, 16, 32], fk_and_jacobian);
    growth("snake", "Tx(0.1) Rx(pi/2)", &[6, 12, 24], fk_and_jacobian);
    growth("planar kernels", "Tx(0.1)", &[4, 8, 16, 32], fk_and_jacobian_kernels);
    growth("snake kernels", "Tx(0.1) Rx(pi/2)", &[6, 12, 24, 48], fk_and_jacobian_kernels);
}

criterion::criterion_group!(growth_benches, benches);
criterion::criterion_main!(growth_benches);
