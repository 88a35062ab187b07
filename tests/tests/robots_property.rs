//! A bounded property test: random robots, DH tables and chains of 1 to 9 joints, degenerate ones included
//! (zero-length links, coincident and parallel axes, all-prismatic arms, angles within 1e-9 of multiples of pi),
//! through every library entry point the commands use: forward kinematics, the Jacobian, the IK classification
//! and derivation, the DH fit in both conventions, the numeric path, the generated kernels. Nothing panics and
//! every failure is an error value; what succeeds is checked against the numeric path.
//!
//! Bounds: the symbolic derivations run on exact geometry and on decimal arms of up to 3 joints (decimal angles
//! are atoms whose products grow with every joint); the singularities (a Gram determinant for non-square
//! Jacobians, minutes at 5 joints) up to 4 joints, the generated kernels up to 6.

use kingen::kinematics::{dh_fit, forward_kinematics, jacobian, singularities};
use kingen::numeric::{self, JacobianFrame};
use kingen::robot::{parse_robot, Convention, Robot};
use kingen_tests::chains::{chain_file, random_chain, ChainSpec};
use proptest::prelude::*;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// A random DH table file of `joints` rows.
fn random_table(rng: &mut ChaCha8Rng, joints: usize, degenerate: bool, all_prismatic: bool) -> String {
    let mut out = format!(
        "name = \"random-table\"\nconvention = \"{}\"\n",
        if rng.gen_bool(0.5) { "standard" } else { "modified" }
    );
    let length = |rng: &mut ChaCha8Rng| -> String {
        if degenerate && rng.gen_bool(0.4) {
            "0".into()
        } else {
            format!("{}", f64::from(rng.gen_range(-60..=60)) / 100.0)
        }
    };
    let angle = |rng: &mut ChaCha8Rng| -> String {
        match rng.gen_range(0..4) {
            0 => "0".into(),
            1 => ["pi/2", "-pi/2", "pi"][rng.gen_range(0..3)].into(),
            2 if degenerate => format!("{:.10}", std::f64::consts::PI * f64::from(rng.gen_range(-1..=1)) + 1e-9),
            _ => format!("{}", f64::from(rng.gen_range(-1400..=1400)) / 1000.0),
        }
    };
    for _ in 0..joints {
        let prismatic = all_prismatic || rng.gen_bool(0.25);
        let alpha = angle(rng);
        let quoted = |s: String| if s.contains("pi") { format!("\"{s}\"") } else { s };
        out.push_str(&format!(
            "[[joint]]\ntype = \"{}\"\na = {}\nalpha = {}\nd = {}\noffset = {}\n",
            if prismatic { "prismatic" } else { "revolute" },
            length(rng),
            quoted(alpha),
            length(rng),
            if prismatic { length(rng) } else { quoted(angle(rng)) },
        ));
        if prismatic && rng.gen_bool(0.5) {
            out.push_str(&format!("theta = {}\n", quoted(["0", "pi/2", "0.3"][rng.gen_range(0..3)].to_string())));
        }
    }
    out
}

fn robot(seed: u64, joints: usize, chain: bool, degenerate: bool, all_prismatic: bool) -> Option<Robot> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let text = if chain {
        let exact = rng.gen_bool(0.5);
        let (c, _) = random_chain(&mut rng, &ChainSpec { joints, exact, degenerate, all_prismatic });
        chain_file("random-chain", &c)
    } else {
        random_table(&mut rng, joints, degenerate, all_prismatic)
    };
    // a file the reader refuses (a decimal angle too long for the algebra to name, on this branch) is an error
    // value too
    parse_robot(&text, "random.toml").ok()
}

fn entry_points(r: &Robot, seed: u64) {
    let n = r.dof();
    let num = r.numeric(&|_| None).expect("numbers only");
    let mut rng = ChaCha8Rng::seed_from_u64(seed ^ 0x5eed);
    let q: Vec<f64> = (0..n).map(|_| rng.gen_range(-3.0..3.0)).collect();
    let t = numeric::fk(&num, &q);
    let _ = numeric::jacobian(&num, &q, JacobianFrame::Base);
    let values: std::collections::BTreeMap<kingen::sym::Name, f64> =
        q.iter().enumerate().map(|(i, v)| (kingen::sym::Name::joint(i + 1), *v)).collect();
    let mut exact = false;
    for convention in [Convention::Standard, Convention::Modified] {
        if let Ok(fit) = dh_fit(r, convention) {
            exact |= fit.method == kingen::kinematics::FitMethod::ExactGeometry;
            assert_eq!(fit.robot.joint_kinds(), r.joint_kinds());
            let b = fit.robot.numeric(&|_| None).unwrap();
            let tb = numeric::fk(&b, &q);
            let scale = 1.0 + (0..3).map(|i| t[(i, 3)].abs()).fold(0.0, f64::max);
            assert!((t - tb).abs().max() < 1e-9 * scale, "the DH table found gives another pose");
        }
    }
    // the symbolic derivations: on exact geometry, or on short arms (decimal angles are atoms of their own, whose
    // products grow with every joint: minutes at 9 joints in a debug build)
    if !(exact || n <= 3) {
        return;
    }
    // the symbolic forward kinematics (an error only for an angle the algebra cannot name yet)
    if let Ok(fk) = forward_kinematics(r) {
        for i in 0..3 {
            for k in 0..4 {
                let v = fk.tool.entry(i, k).eval(&|x| values.get(&x).copied()).unwrap();
                assert!((v - t[(i, k)]).abs() < 1e-9 * (1.0 + t[(i, 3)].abs()), "fk entry {i}{k}");
            }
        }
        let j = jacobian(&fk, JacobianFrame::Base);
        assert_eq!(j.dof(), n);
        if n <= 4 {
            let _ = singularities(&fk);
        }
    }
    let _ = kingen::ik::derive(r);
    if n <= 6 {
        let names = kingen::emit::module::available_for(r);
        let _ = kingen::emit::module::kernels(r, &names);
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 32, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn random_robots_never_panic(
        seed in any::<u64>(),
        joints in 1usize..=9,
        chain in any::<bool>(),
        degenerate in any::<bool>(),
        all_prismatic in proptest::bool::weighted(0.15),
    ) {
        if let Some(r) = robot(seed, joints, chain, degenerate, all_prismatic) {
            entry_points(&r, seed);
        }
    }
}
