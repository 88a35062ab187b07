//! How the derivations grow with the arm: each command's whole work (load, derive, present, print) for the
//! PUMA 560 with its published inertias (6 joints), the Franka Panda (7 joints, modified DH, URDF inertias) and
//! a mobile manipulator (a base sliding in x and y and turning, carrying the PUMA: 9 joints). The robot files
//! are `tests/data/panda_dyn.toml` and `tests/data/mobile_puma_dyn.toml`.
//!
//! One group per command, the arms side by side (`BenchmarkId::new("fk", "panda")`); ten samples each, so the
//! whole group runs in a few minutes even though the Panda's Lagrange equations take seconds per iteration.

use criterion::{black_box, BenchmarkId, Criterion, SamplingMode};
use kingen::cli::{self, Format, Method, RustArgs};
use kingen::kinematics::JacobianFrame;
use std::time::Duration;

/// `(label, robot argument as the command line takes it)`.
fn arms() -> [(&'static str, String); 3] {
    let data = |f: &str| format!("{}/../tests/data/{f}", env!("CARGO_MANIFEST_DIR"));
    [
        ("puma560-dyn", "puma560-dyn".to_string()),
        ("panda", data("panda_dyn.toml")),
        ("mobile-puma (9 joints)", data("mobile_puma_dyn.toml")),
    ]
}

type Command = fn(&str) -> cli::CliResult;

/// The commands timed, as `kingen` runs them: `fk`, `jacobian`, `dynamics` (Lagrange, the default; and with every
/// inertial parameter a symbol), `dynamics --method newton-euler` and `rust` (every function).
const COMMANDS: [(&str, Command); 6] = [
    ("fk", |r| cli::fk(r, Format::Text, None)),
    ("jacobian", |r| cli::jacobian(r, Format::Text, JacobianFrame::Base, false)),
    ("dynamics lagrange", |r| cli::dynamics(r, Method::Lagrange, Format::Text, None, false)),
    ("dynamics lagrange --symbolic-inertia", |r| {
        cli::dynamics_symbolic_inertia(r, Method::Lagrange, Format::Text, None, false)
    }),
    ("dynamics newton-euler", |r| cli::dynamics(r, Method::NewtonEuler, Format::Text, None, false)),
    ("rust module", |r| cli::rust(r, &RustArgs::default())),
];

/// Criterion group "scaling".
pub fn benches(c: &mut Criterion) {
    let mut g = c.benchmark_group("scaling");
    g.sample_size(10).sampling_mode(SamplingMode::Flat).warm_up_time(Duration::from_millis(500));
    g.measurement_time(Duration::from_secs(3));
    for (command, run) in COMMANDS {
        for (label, robot) in arms() {
            // a failure is a bug to see, not a time to report
            if let Err(e) = run(&robot) {
                panic!("{command} {label}: {e}");
            }
            g.bench_with_input(BenchmarkId::new(command, label), &robot, |b, r| {
                b.iter(|| run(black_box(r)).map(|s| s.len()))
            });
        }
    }
    g.finish();
}
