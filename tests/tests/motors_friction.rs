//! Motors and friction: `puma560-dyn` with the drive data of Corke's `mdl_puma560` gives the Robotics Toolbox's
//! `rne`, the reference computed here independently from the toolbox's formulas as its sources state them
//! (`roboticstoolbox/robot/DHRobot.py`, `rne`, and `Link.friction`):
//!
//! ```text
//! tau_j = t_j + G^2 Jm qdd_j - friction(qd_j)
//! friction(qd) = -|G| (B |G| qd + Tc),   Tc = Tc[0] if qd > 0, Tc[1] if qd < 0, else 0
//! ```
//!
//! where `t_j` is the rigid-body Newton–Euler torque (here the numeric path of the rigid model, `--rigid`). The
//! drive values are typed below from the toolbox's `Puma560` model, not read from kingen's file. Also: the exact
//! structure in the algebra (`M` gains exactly `diag(G^2 Jm)`, Lagrange's viscous term equals Newton–Euler's),
//! forward dynamics with the drives, the generated program's branch-free Coulomb steps at rest, `--rigid`, the
//! URDF's `<dynamics>`, and the robot file's errors.

use kingen::dynamics::{forward_dynamics_program, lagrange, newton_euler, qd, qdd, torque_input, Quantity};
use kingen::numeric::{forward_dynamics, rnea};
use kingen::robot::{builtin, parse_robot, parse_urdf, LoadOptions};
use kingen::sym::{Name, Program, TrigPoly};
use kingen_tests::run_kingen;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::collections::BTreeMap;

/// Corke's `Puma560()` drive data, joint by joint: `(Jm, G, B, [Tc+, Tc-])`, motor side.
const RTB_PUMA_DRIVES: [(f64, f64, f64, [f64; 2]); 6] = [
    (200e-6, -62.6111, 1.48e-3, [0.395, -0.435]),
    (200e-6, 107.815, 0.817e-3, [0.126, -0.071]),
    (200e-6, -53.7063, 1.38e-3, [0.132, -0.105]),
    (33e-6, 76.0364, 71.2e-6, [11.2e-3, -16.9e-3]),
    (33e-6, 71.923, 82.6e-6, [9.26e-3, -14.5e-3]),
    (33e-6, 76.686, 36.7e-6, [3.96e-3, -10.5e-3]),
];

/// The toolbox's `Link.friction(qd)`, as its source states it (negative when `qd > 0`).
fn rtb_friction((_, g, b, tc): (f64, f64, f64, [f64; 2]), rate: f64) -> f64 {
    let mut tau = b * g.abs() * rate;
    if rate > 0.0 {
        tau += tc[0];
    } else if rate < 0.0 {
        tau += tc[1];
    }
    -g.abs() * tau
}

fn program_at(p: &Program, q: &[f64], rates: &[f64], accels: &[f64]) -> Vec<f64> {
    let mut v = BTreeMap::new();
    for i in 0..q.len() {
        v.insert(Name::joint(i + 1), q[i]);
        v.insert(qd(i + 1), rates[i]);
        v.insert(qdd(i + 1), accels[i]);
        v.insert(torque_input(i + 1), accels[i]);
    }
    p.eval(&|n| v.get(&n).copied()).unwrap()
}

fn close(a: &[f64], b: &[f64], what: &str) {
    let scale = 1.0 + b.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    for (x, y) in a.iter().zip(b) {
        assert!((x - y).abs() <= 1e-9 * scale, "{what}: {a:?} vs {b:?}");
    }
}

/// Random rates, some exactly zero (where Coulomb friction is zero, not a step).
fn random_rates(rng: &mut ChaCha8Rng, n: usize) -> Vec<f64> {
    (0..n).map(|_| if rng.gen_bool(0.15) { 0.0 } else { rng.gen_range(-2.0..2.0) }).collect()
}

#[test]
fn the_puma_with_its_drives_is_the_robotics_toolbox_rne() {
    let robot = builtin("puma560-dyn").unwrap();
    assert!(robot.has_drives());
    let rigid = robot.rigid().numeric(&|_| None).unwrap();
    let driven = robot.numeric(&|_| None).unwrap();
    let program = newton_euler(&robot, &[Quantity::Torque]).unwrap().program();
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    for _ in 0..10_000 {
        let q: Vec<f64> = (0..6).map(|_| rng.gen_range(-3.1..3.1)).collect();
        let rates = random_rates(&mut rng, 6);
        let accels: Vec<f64> = (0..6).map(|_| rng.gen_range(-3.0..3.0)).collect();
        let t = rnea(&rigid, &q, &rates, &accels);
        let reference: Vec<f64> = (0..6)
            .map(|j| {
                let drive = RTB_PUMA_DRIVES[j];
                t[j] + drive.1 * drive.1 * drive.0 * accels[j] - rtb_friction(drive, rates[j])
            })
            .collect();
        close(&program_at(&program, &q, &rates, &accels), &reference, &format!("program at q = {q:?}, qd = {rates:?}"));
        let numeric: Vec<f64> = rnea(&driven, &q, &rates, &accels).iter().copied().collect();
        close(&numeric, &reference, &format!("numeric path at q = {q:?}"));
    }
}

#[test]
fn the_drives_add_exactly_the_reflected_inertia_and_the_viscous_term() {
    let robot = builtin("puma560-dyn").unwrap();
    let (driven, rigid) = (lagrange(&robot).unwrap(), lagrange(&robot.rigid()).unwrap());
    for i in 0..6 {
        let d = robot.drive(i).unwrap();
        let armature = d.reflected_inertia().to_trig().unwrap();
        for j in 0..6 {
            let expected = if i == j { &rigid.mass[i][j] + &armature } else { rigid.mass[i][j].clone() };
            assert_eq!(driven.mass[i][j], expected, "M{}{}", i + 1, j + 1);
        }
        assert_eq!(driven.coriolis[i], rigid.coriolis[i], "C{}", i + 1);
        let viscous = &d.joint_viscous().to_trig().unwrap() * &TrigPoly::sym(qd(i + 1));
        assert_eq!(driven.viscous[i], viscous, "viscous F{}", i + 1);
    }
    // Newton–Euler's closed forms (Coulomb aside) equal Lagrange's exactly
    let ne = newton_euler(&robot, &[Quantity::Mass, Quantity::Friction, Quantity::Torque]).unwrap().expand();
    let lagrange_torque = driven.torque();
    for (name, p) in &ne {
        let expected = match name.as_bytes()[0] {
            b'M' => {
                let (i, j) = ((name.as_bytes()[1] - b'1') as usize, (name.as_bytes()[2] - b'1') as usize);
                driven.mass[i][j].clone()
            }
            b'F' => driven.viscous[name[1..].parse::<usize>().unwrap() - 1].clone(),
            _ => lagrange_torque[name[3..].parse::<usize>().unwrap() - 1].clone(),
        };
        assert_eq!(*p, expected, "{name}");
    }
}

#[test]
fn forward_dynamics_with_the_drives_inverts_them_and_equals_the_articulated_body_algorithm() {
    let robot = builtin("puma560-dyn").unwrap();
    let program = forward_dynamics_program(&robot).unwrap();
    let num = robot.numeric(&|_| None).unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(8);
    for _ in 0..10_000 {
        let q: Vec<f64> = (0..6).map(|_| rng.gen_range(-3.1..3.1)).collect();
        let rates = random_rates(&mut rng, 6);
        let tau: Vec<f64> = (0..6).map(|_| rng.gen_range(-40.0..40.0)).collect();
        let accels = program_at(&program, &q, &rates, &tau);
        let back: Vec<f64> = rnea(&num, &q, &rates, &accels).iter().copied().collect();
        close(&back, &tau, &format!("tau(qdd(tau)) at q = {q:?}"));
        let aba: Vec<f64> = forward_dynamics(&num, &q, &rates, &tau).iter().copied().collect();
        close(&accels, &aba, &format!("against ABA at q = {q:?}"));
    }
}

#[test]
fn coulomb_friction_is_zero_at_rest_and_steps_with_the_sign_of_the_rate() {
    let robot = builtin("puma560-dyn").unwrap();
    let p = newton_euler(&robot, &[Quantity::Friction]).unwrap().program();
    let zero = [0.0; 6];
    assert!(program_at(&p, &zero, &zero, &zero).iter().all(|f| *f == 0.0));
    let tiny = 1e-300;
    let up = program_at(&p, &zero, &[tiny; 6], &zero);
    let down = program_at(&p, &zero, &[-tiny; 6], &zero);
    for j in 0..6 {
        let (_, g, _, tc) = RTB_PUMA_DRIVES[j];
        assert!((up[j] - g.abs() * tc[0]).abs() < 1e-12, "F{} just above rest: {}", j + 1, up[j]);
        assert!((down[j] - g.abs() * tc[1]).abs() < 1e-12, "F{} just below rest: {}", j + 1, down[j]);
    }
}

#[test]
fn rigid_leaves_the_drives_out_everywhere() {
    let args = ["--q", "0.1,0.2,0.3,0.4,0.5,0.6", "--qd", "1,-1,0,1,-2,3", "--qdd", "0.5,0.1,0.2,0.3,0.4,0.5"];
    let json = |extra: &[&str]| {
        let mut all = vec!["eval", "puma560-dyn"];
        all.extend(args);
        all.extend(extra);
        let (code, out, err) = run_kingen(&all);
        assert_eq!(code, Some(0), "{err}");
        serde_json::from_str::<serde_json::Value>(&out).unwrap()
    };
    let (driven, rigid) = (json(&[]), json(&["--rigid"]));
    let torque = |v: &serde_json::Value, k: usize| v["torque"][k].as_f64().unwrap();
    let friction = |v: &serde_json::Value, k: usize| v["friction"][k].as_f64().unwrap();
    for k in 0..6 {
        let (jm, g, _, _) = RTB_PUMA_DRIVES[k];
        let accel = [0.5, 0.1, 0.2, 0.3, 0.4, 0.5][k];
        assert_eq!(friction(&rigid, k), 0.0);
        let expected = torque(&rigid, k) + g * g * jm * accel + friction(&driven, k);
        assert!((torque(&driven, k) - expected).abs() < 1e-9, "tau{}", k + 1);
    }
    let (code, out, _) = run_kingen(&["rust", "puma560-dyn", "--rigid"]);
    assert_eq!(code, Some(0));
    assert!(!out.contains("pub fn friction"), "a rigid module has no friction kernel");
    let (code, out, _) = run_kingen(&["rust", "puma560-dyn"]);
    assert_eq!(code, Some(0));
    assert!(out.contains("pub fn friction"), "the driven module has one");
}

#[test]
fn a_urdf_dynamics_element_is_joint_side_viscous_and_coulomb_friction() {
    let urdf = r#"<robot name="arm">
      <link name="base"/>
      <link name="upper"><inertial><mass value="2"/><origin xyz="0.1 0 0"/>
        <inertia ixx="0.01" iyy="0.02" izz="0.03" ixy="0" iyz="0" ixz="0"/></inertial></link>
      <joint name="shoulder" type="revolute">
        <parent link="base"/> <child link="upper"/> <axis xyz="0 0 1"/>
        <dynamics damping="0.7" friction="0.25"/>
      </joint>
    </robot>"#;
    let r = parse_urdf(urdf, "arm.urdf", &LoadOptions::default()).unwrap();
    let d = r.drive(0).expect("the joint has a drive");
    let num = r.numeric(&|_| None).unwrap();
    for (rate, expected) in [(2.0, 0.7 * 2.0 + 0.25), (-1.0, -0.7 - 0.25), (0.0, 0.0)] {
        let tau = rnea(&num, &[0.3], &[rate], &[0.0])[0];
        assert!((tau - expected).abs() < 1e-12, "rate {rate}: {tau}, drive {d:?}");
    }
    let bad = urdf.replace("damping=\"0.7\"", "damping=\"-0.7\"");
    let e = parse_urdf(&bad, "arm.urdf", &LoadOptions::default()).unwrap_err();
    assert!(e.to_string().contains("joint shoulder dynamics damping: expected a value >= 0"), "{e}");
    assert_eq!(e.line, Some(7), "{e}");
}

#[test]
fn drive_fields_that_make_no_sense_are_errors_at_their_line() {
    let file = |field: &str| format!("[[joint]]\ntype = \"revolute\"\nmass = 1\n{field}\n");
    for (field, says) in [
        ("gear_ratio = 0", "joint 1, field `gear_ratio`: expected a non-zero gear ratio"),
        ("motor_inertia = -1e-4", "joint 1, field `motor_inertia`: expected a rotor inertia >= 0"),
        ("viscous_friction = -2", "joint 1, field `viscous_friction`: expected a viscous coefficient >= 0"),
        ("coulomb_friction = [-0.1, -0.2]", "expected [Tc+, Tc-] with Tc+ >= 0 and Tc- <= 0"),
        ("coulomb_friction = [0.1, 0.2]", "expected [Tc+, Tc-] with Tc+ >= 0 and Tc- <= 0"),
        ("coulomb_friction = [0.1]", "expected 2 values, found 1"),
    ] {
        let e = parse_robot(&file(field), "drive.toml").unwrap_err();
        assert!(e.message.contains(says), "{field}: {e}");
        assert_eq!(e.line, Some(4), "{field}: {e}");
    }
    let ok = parse_robot(&file("gear_ratio = \"G1\"\nviscous_friction = 1e-3"), "drive.toml").unwrap();
    assert_eq!(ok.parameters().iter().map(Name::as_str).collect::<Vec<_>>(), ["G1"]);
}
