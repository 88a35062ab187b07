//! Forward kinematics over cumulative angles (`q_i + .. + q_k` of a run of parallel revolute joints) means the
//! same as over single joint angles: on random DH tables and chains biased towards parallel runs, every frame,
//! axis and Jacobian entry expands exactly to the joint-angle form; the Jacobian's position rows are exactly the
//! derivative of the cumulative position (the chain rule through `d t_k / d q_j`); presenting gives the same
//! value; and a planar 32R arm, far beyond what the expanded form can hold, matches the numeric path.

use kingen::kinematics::{
    forward_kinematics, forward_kinematics_in, jacobian, position_jacobian_by_differentiation, Angles, Fk,
    JacobianFrame,
};
use kingen::robot::{parse_robot, Robot};
use kingen::sym::{present, Name};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// A DH table or a chain of `joints` joints where most consecutive axes are parallel (twists 0 or pi), with
/// prismatic joints, offsets and other twists mixed in.
fn random_robot(seed: u64, joints: usize) -> Robot {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let length = |rng: &mut ChaCha8Rng| ["0", "L1", "0.3", "-0.25", "a2"][rng.gen_range(0..5)].to_string();
    let twist = |rng: &mut ChaCha8Rng| ["0", "0", "0", "pi", "pi/2", "-pi/2", "0.4"][rng.gen_range(0..7)].to_string();
    let text = if rng.gen_bool(0.5) {
        let mut out = format!("convention = \"{}\"\n", if rng.gen_bool(0.5) { "standard" } else { "modified" });
        for _ in 0..joints {
            let prismatic = rng.gen_bool(0.2);
            out.push_str(&format!(
                "[[joint]]\ntype = \"{}\"\na = \"{}\"\nalpha = \"{}\"\nd = \"{}\"\noffset = \"{}\"\n",
                if prismatic { "prismatic" } else { "revolute" },
                length(&mut rng),
                twist(&mut rng),
                length(&mut rng),
                if prismatic { length(&mut rng) } else { ["0", "pi/2", "0.2"][rng.gen_range(0..3)].to_string() },
            ));
        }
        out
    } else {
        let mut motions = Vec::new();
        for i in 1..=joints {
            let axis = ["z", "z", "z", "x", "y"][rng.gen_range(0..5)];
            let offset = ["", " + pi/2", " - 0.3"][rng.gen_range(0..3)];
            let motion = if rng.gen_bool(0.2) { "T" } else { "R" };
            motions.push(format!(
                "{motion}{axis}(q{i}{offset}) T{}({})",
                ["x", "y", "z"][rng.gen_range(0..3)],
                length(&mut rng)
            ));
            if rng.gen_bool(0.3) {
                motions.push(format!("R{}({})", ["x", "y", "z"][rng.gen_range(0..3)], twist(&mut rng)));
            }
        }
        format!("chain = \"{}\"\n", motions.join(" "))
    };
    parse_robot(&text, &format!("random-{seed}")).unwrap_or_else(|e| panic!("{e}\n{text}"))
}

fn runs(fk: &Fk) -> bool {
    fk.tool.named_entries().iter().any(|(_, p)| p.has_runs())
}

#[test]
fn cumulative_forward_kinematics_expands_to_the_joint_angle_form() {
    let mut with_runs = 0;
    for seed in 0..120 {
        let joints = 2 + (seed as usize % 5);
        let r = random_robot(seed, joints);
        let (short, long) = (forward_kinematics_in(&r, Angles::Cumulative).unwrap(), forward_kinematics(&r).unwrap());
        with_runs += usize::from(runs(&short));
        for (a, b) in short.frames.iter().zip(&long.frames).chain([(&short.tool, &long.tool)]) {
            for ((name, x), (_, y)) in a.named_entries().iter().zip(b.named_entries()) {
                assert_eq!(x.expand_runs(), y, "seed {seed}, {name}");
                assert_eq!(present(x).to_trig().unwrap(), y, "seed {seed}, {name} presented");
            }
        }
        for (a, b) in short.joints.iter().zip(&long.joints) {
            for k in 0..3 {
                assert_eq!(a.axis[k].expand_runs(), b.axis[k], "seed {seed}");
                assert_eq!(a.origin[k].expand_runs(), b.origin[k], "seed {seed}");
            }
        }
        let (js, jl) = (jacobian(&short, JacobianFrame::Base), jacobian(&long, JacobianFrame::Base));
        for ((name, x), (_, y)) in js.named_entries().iter().zip(jl.named_entries()) {
            assert_eq!(x.expand_runs(), y, "seed {seed}, {name}");
        }
        // the chain rule: d/dq_j of the cumulative position is the geometric Jacobian's, exactly
        for (j, column) in position_jacobian_by_differentiation(&short).iter().enumerate() {
            for (row, entry) in column.iter().enumerate() {
                assert_eq!(*entry, js.entry(row, j), "seed {seed}, dp{row}/dq{}", j + 1);
            }
        }
    }
    assert!(with_runs >= 40, "the generator makes runs of parallel joints ({with_runs} of 120)");
}

#[test]
fn a_planar_32r_arm_is_linear_in_size_and_matches_the_numeric_path() {
    let motions: Vec<String> = (1..=32).map(|i| format!("Rz(q{i}) Tx(0.1)")).collect();
    let r = parse_robot(&format!("chain = \"{}\"", motions.join(" ")), "planar32").unwrap();
    let fk = forward_kinematics_in(&r, Angles::Cumulative).unwrap();
    assert_eq!(fk.tool.p[0].poly().len(), 32, "0.1 (c1 + c12 + ... + c1..32)");
    assert_eq!(fk.tool.r[0][0].poly().len(), 1, "cos(q1 + .. + q32)");
    let num = r.numeric(&|_| None).unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(32);
    let presented: Vec<_> = fk.tool.named_entries().into_iter().map(|(n, p)| (n, present(&p))).collect();
    for _ in 0..20 {
        let q: Vec<f64> = (0..32).map(|_| rng.gen_range(-3.0..3.0)).collect();
        let value = |n: Name| n.joint_index().map(|i| q[i - 1]);
        let expected = kingen::numeric::fk(&num, &q);
        for (k, (name, e)) in presented.iter().enumerate() {
            let got = e.eval(&value, &[]).unwrap();
            assert!((got - expected[(k % 3, k / 3)]).abs() < 1e-12, "{name}: {got} vs {}", expected[(k % 3, k / 3)]);
        }
    }
    let j = jacobian(&fk, JacobianFrame::Base);
    assert_eq!(j.entry(0, 31).poly().len(), 1, "dx/dq32 = -0.1 s1..32");
    assert_eq!(j.entry(0, 0).poly().len(), 32);
}
