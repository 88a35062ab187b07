//! Closed-form inverse kinematics of seven-joint arms with one joint held fixed (`--free`, `ik(free: ..)`) and
//! of arms whose first three axes meet (a wrist at the base, solved read backwards), checked against the numeric
//! forward kinematics (nalgebra, not the derived closed form).
//!
//! - the Franka Panda (modified DH, the Robotics Toolbox's `Panda()`, flange as the tool) with q7 given: joints 1,
//!   2, 3 meet at the shoulder; the KUKA iiwa 14 (standard DH) with q3 given: axes 5, 6, 7 are a spherical wrist.
//!   10,000 random configurations each: every valid branch
//!   reproduces the pose within 1e-9, the configuration the pose came from is among the valid branches, nothing
//!   is NaN; unreachable poses give no valid branch and no NaN.
//! - a PUMA 560 written the other way round (its DH read from the tool to the base) and a random arm whose
//!   first three axes meet: the same checks.
//! - the free-joint choices `kingen ik panda` lists, and the messages for a wrong `--free`.

use kingen::ik::{derive, derive_free, free_choices, Class, Ik, Solution};
use kingen::kinematics::forward_kinematics;
use kingen::numeric::{self, NumRobot};
use kingen::robot::{builtin, parse_robot, Robot};
use kingen::sym::Name;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::f64::consts::PI;

struct Arm {
    name: String,
    ik: Ik,
    num: NumRobot,
    free: Option<usize>,
}

fn arm(robot: &Robot, free: Option<usize>, class: Class) -> Arm {
    let ik = derive_free(robot, free).unwrap_or_else(|e| panic!("{}: {e}", robot.name));
    assert_eq!(ik.class, class, "{}", robot.name);
    assert_eq!(ik.branches, 8, "{}", robot.name);
    let num = robot.numeric(&|_| None).unwrap();
    Arm { name: robot.name.clone(), ik, num, free }
}

fn pose_of(a: &Arm, q: &[f64]) -> [f64; 12] {
    let m = numeric::fk(&a.num, q);
    std::array::from_fn(|k| m[(k / 4, k % 4)])
}

fn solve(a: &Arm, pose: &[f64; 12], free_value: f64) -> Vec<Solution> {
    let free = a.free.map(|f| Name::joint(f + 1));
    a.ik.solve(pose, &|n| (Some(n) == free).then_some(free_value)).unwrap()
}

fn angle_distance(p: &[f64], q: &[f64]) -> f64 {
    p.iter().zip(q).map(|(x, y)| ((x - y + PI).rem_euclid(2.0 * PI) - PI).abs()).fold(0.0, f64::max)
}

fn pose_error(a: &Arm, q: &[f64], pose: &[f64; 12]) -> f64 {
    pose_of(a, q).iter().zip(pose).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max)
}

/// The smallest singular value of the Jacobian of the solved joints (the free joint's column left out).
fn sigma_min(a: &Arm, q: &[f64]) -> f64 {
    let j = numeric::jacobian(&a.num, q, numeric::JacobianFrame::Base);
    let j = match a.free {
        Some(f) => j.remove_column(f),
        None => j,
    };
    j.svd(false, false).singular_values.min()
}

/// Every branch finite, every valid one within 1e-9 of the pose (the free joint at its value); returns the
/// valid branches.
fn checked(a: &Arm, pose: &[f64; 12], free_value: f64, what: &str) -> Vec<Solution> {
    let sols = solve(a, pose, free_value);
    assert_eq!(sols.len(), 8);
    for s in &sols {
        assert!(s.q.iter().all(|x| x.is_finite()), "{}: NaN or infinity in {s:?} ({what})", a.name);
        if let Some(f) = a.free {
            assert_eq!(s.q[f], free_value, "{}: the free joint is copied to its place", a.name);
        }
        if s.valid {
            let e = pose_error(a, &s.q, pose);
            assert!(e < 1e-9, "{}: a valid branch {:?} misses the pose by {e:e} ({what})", a.name, s.q);
        }
    }
    sols.into_iter().filter(|s| s.valid).collect()
}

/// Random configurations: the source among the valid branches. Returns the mean number of valid branches.
fn round_trip(a: &Arm, configurations: usize, seed: u64) -> f64 {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let n = a.num.joints.len();
    let mut total = 0;
    for _ in 0..configurations {
        let q: Vec<f64> = (0..n).map(|_| rng.gen_range(-PI..PI)).collect();
        let free_value = a.free.map_or(0.0, |f| q[f]);
        let pose = pose_of(a, &q);
        let valid = checked(a, &pose, free_value, &format!("q = {q:?}"));
        let nearest = valid.iter().map(|s| angle_distance(&s.q, &q)).fold(f64::INFINITY, f64::min);
        // near a singularity a pose known to 1e-9 fixes the joints to 1e-9 / sigma_min
        let smin = sigma_min(a, &q);
        let tolerance = 1e-7_f64.max(1e-9 / smin);
        assert!(
            nearest < tolerance,
            "{}: no branch is q = {q:?} (nearest {nearest:e}, sigma_min {smin:e}); branches {valid:?}",
            a.name
        );
        total += valid.len();
    }
    total as f64 / configurations as f64
}

/// Poses out of reach: no valid branch, no NaN.
fn unreachable(a: &Arm, seed: u64) {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let n = a.num.joints.len();
    for k in 0..200 {
        let q: Vec<f64> = (0..n).map(|_| rng.gen_range(-PI..PI)).collect();
        let free_value = a.free.map_or(0.0, |f| q[f]);
        let mut pose = pose_of(a, &q);
        // the same orientation 2 to 5 m away: beyond any of these arms' reach
        let far = 2.0 + 3.0 * rng.gen::<f64>();
        let dir: [f64; 3] = std::array::from_fn(|_| rng.gen_range(-1.0..1.0));
        let len = dir.iter().map(|x| x * x).sum::<f64>().sqrt();
        for i in 0..3 {
            pose[4 * i + 3] += far * dir[i] / len;
        }
        let valid = checked(a, &pose, free_value, &format!("unreachable pose {k}"));
        assert!(valid.is_empty(), "{}: an unreachable pose has valid branches {valid:?}", a.name);
    }
}

fn panda() -> Arm {
    arm(&builtin("panda").unwrap(), Some(6), Class::BaseWrist)
}

fn iiwa() -> Arm {
    arm(&builtin("iiwa14").unwrap(), Some(2), Class::SphericalWrist)
}

fn round_trips(configurations: usize) {
    for (k, a) in [panda(), iiwa()].iter().enumerate() {
        let mean = round_trip(a, configurations, 900 + k as u64);
        println!(
            "{} (q{} free): {configurations} random poses, {mean:.2} valid branches on average",
            a.name,
            a.free.unwrap() + 1
        );
    }
}

/// The issue's 10,000 random configurations per arm (under 2 s at the test profile).
#[test]
fn ten_thousand_configurations_round_trip() {
    round_trips(10_000);
}

#[test]
fn unreachable_poses_give_no_valid_branch() {
    unreachable(&panda(), 31);
    unreachable(&iiwa(), 32);
}

/// The Panda's URDF (the chain classified through its fitted DH table) with q7 held fixed.
#[test]
fn panda_urdf_with_q7_free() {
    let path = format!("{}/data/panda.urdf", env!("CARGO_MANIFEST_DIR"));
    let options = kingen::robot::LoadOptions { tip: Some("panda_link8".into()), ..Default::default() };
    let robot = kingen::robot::load_with(&path, &options).unwrap();
    assert_eq!(robot.dof(), 7);
    let a = arm(&robot, Some(6), Class::BaseWrist);
    round_trip(&a, 300, 77);
}

/// `kingen ik panda` (no free joint) names the joints that can be held fixed.
#[test]
fn seven_joints_list_the_free_choices() {
    let robot = builtin("panda").unwrap();
    let fk = forward_kinematics(&robot).unwrap();
    let choices: Vec<usize> = free_choices(&robot, &fk).iter().map(|(f, _)| f + 1).collect();
    // q1..q3 leave no meeting axes; q5, q6 leave axes 1, 2, 3 meeting, but a position problem of skew axes
    assert_eq!(choices, [4, 7]);
    let e = derive(&robot).unwrap_err().to_string();
    assert!(e.contains("--free q") && e.contains("q7 (a wrist at the base)"), "{e}");
    assert!(e.contains("with q5 held fixed, the axes fit a wrist at the base but"), "{e}");
    let robot = builtin("iiwa14").unwrap();
    let fk = forward_kinematics(&robot).unwrap();
    let choices = free_choices(&robot, &fk);
    assert!(choices.contains(&(2, Class::SphericalWrist)), "{choices:?}");
    // with the elbow q4 held, the wrist centre keeps its distance from the shoulder: no six-joint solution
    assert!(choices.iter().all(|(f, _)| *f != 3), "{choices:?}");
    for (f, _) in &choices {
        let ik = derive_free(&robot, Some(*f)).unwrap();
        assert_eq!(ik.free, Some(Name::joint(f + 1)));
    }
}

#[test]
fn a_wrong_free_joint_is_told_so() {
    let e = derive_free(&builtin("puma560").unwrap(), Some(2)).unwrap_err().to_string();
    assert!(e.contains("seven joints"), "{e}");
    for (free, want) in [("q9", "expected a joint q1..q7"), ("q7=a", "--free q7"), ("x", "expected a joint")] {
        let e = kingen::cli::ik_free(
            "panda",
            kingen::cli::Format::Text,
            Some("1,0,0,0.3,0,1,0,0,0,0,1,0.5"),
            None,
            Some(free),
        )
        .unwrap_err();
        assert!(e.contains(want), "--free {free}: {e}");
    }
    let e = kingen::cli::ik_free("ur5", kingen::cli::Format::Text, None, None, Some("q3")).unwrap_err();
    assert!(e.contains("seven-joint arm") && !e.contains("numeric"), "{e}");
    let e =
        kingen::cli::ik_free("panda", kingen::cli::Format::Json, Some("1,0,0,0.3,0,1,0,0,0,0,1,0.5"), None, Some("q7"))
            .unwrap_err();
    assert!(e.contains("needs the joint's value"), "{e}");
    let ok = kingen::cli::ik_free(
        "panda",
        kingen::cli::Format::Json,
        Some("1,0,0,0.3,0,-1,0,0,0,0,-1,0.5"),
        None,
        Some("q7=0.3"),
    )
    .unwrap();
    assert!(ok.contains("\"solutions\"") && !ok.contains("numeric"), "{ok}");
}

/// A PUMA 560 written the other way round: its DH table read from the tool to the base (the modified
/// convention's rows are the inverses of the standard ones), so axes 1, 2, 3 are the PUMA's wrist.
#[test]
fn reversed_puma_is_a_wrist_at_the_base() {
    // PUMA (standard): a = [0, a2, a3, 0, 0, 0], alpha = [-pi/2, 0, pi/2, -pi/2, pi/2, 0], d = [0, d2, 0, d4, 0, d6];
    // inv(A_i) = Rx(-alpha) Tx(-a) Tz(-d) Rz(-theta): a modified row (a_{i-1} = -a, alpha_{i-1} = -alpha,
    // d = -d) with the joint turning the other way, here taken as its own variable.
    let text = r#"
name = "puma-reversed"
description = "the PUMA 560 read from the tool to the base"
convention = "modified"
[[joint]]
type = "revolute"
d = "-0.05625"
[[joint]]
type = "revolute"
alpha = "-pi/2"
[[joint]]
type = "revolute"
alpha = "pi/2"
d = "-0.4318"
[[joint]]
type = "revolute"
alpha = "-pi/2"
a = "-0.0203"
[[joint]]
type = "revolute"
a = "-0.4318"
d = "-0.15005"
[[joint]]
type = "revolute"
alpha = "pi/2"
"#;
    let robot = parse_robot(text, "puma-reversed").unwrap();
    let a = arm(&robot, None, Class::BaseWrist);
    let mean = round_trip(&a, 2_000, 5);
    assert!(mean > 4.0, "a PUMA pose has 8 branches in most of its workspace, here {mean}");
    unreachable(&a, 6);
    assert!(a.ik.class_note.to_string().contains("not a spherical wrist (axes 4, 5, 6"), "{}", a.ik.class_note);
}

/// Random arms whose axes 1, 2, 3 meet and whose axes 5, 6 meet (random twists and lengths elsewhere), in both
/// conventions: read backwards, a spherical wrist after a shoulder of two meeting axes and an offset elbow, which
/// the algebraic steps solve (a general 3R position problem would need a quartic, outside them).
#[test]
fn random_arms_with_a_wrist_at_the_base() {
    let mut rng = ChaCha8Rng::seed_from_u64(2024);
    let twist = |rng: &mut ChaCha8Rng| ["pi/2", "-pi/2"][rng.gen_range(0..2)];
    let length = |rng: &mut ChaCha8Rng| format!("{:.3}", rng.gen_range(0.05..0.6));
    for k in 0..4 {
        let modified = k % 2 == 1;
        let mut rows = Vec::new();
        // axes 1, 2, 3 through one point: no offsets along or across them until joint 3's frame
        if modified {
            rows.push(format!("d = \"{}\"", length(&mut rng)));
            rows.push(format!("alpha = \"{}\"", twist(&mut rng)));
            rows.push(format!("alpha = \"{}\"", twist(&mut rng)));
            rows.push(format!(
                "alpha = \"{}\"\na = \"{}\"\nd = \"{}\"",
                twist(&mut rng),
                length(&mut rng),
                length(&mut rng)
            ));
            rows.push(format!(
                "alpha = \"{}\"\na = \"{}\"\nd = \"{}\"",
                twist(&mut rng),
                length(&mut rng),
                length(&mut rng)
            ));
            rows.push(format!("alpha = \"{}\"\nd = \"{}\"", twist(&mut rng), length(&mut rng)));
        } else {
            rows.push(format!("alpha = \"{}\"", twist(&mut rng)));
            rows.push(format!("alpha = \"{}\"", twist(&mut rng)));
            rows.push(format!(
                "alpha = \"{}\"\na = \"{}\"\nd = \"{}\"",
                twist(&mut rng),
                length(&mut rng),
                length(&mut rng)
            ));
            rows.push(format!(
                "alpha = \"{}\"\na = \"{}\"\nd = \"{}\"",
                twist(&mut rng),
                length(&mut rng),
                length(&mut rng)
            ));
            rows.push(format!("alpha = \"{}\"\nd = \"{}\"", twist(&mut rng), length(&mut rng)));
            rows.push(format!("d = \"{}\"", length(&mut rng)));
        }
        let mut text = format!(
            "name = \"random-{k}\"\ndescription = \"random arm\"\nconvention = \"{}\"\n",
            if modified { "modified" } else { "standard" }
        );
        for r in &rows {
            text.push_str(&format!("[[joint]]\ntype = \"revolute\"\n{r}\n"));
        }
        let robot = parse_robot(&text, "random").unwrap();
        let a = arm(&robot, None, Class::BaseWrist);
        round_trip(&a, 300, 40 + k);
    }
}

/// The class line names the structure found and why each other class does not apply, with the arm's own joint
/// numbers when a joint is held fixed.
#[test]
fn the_class_line_says_why_the_other_classes_do_not_apply() {
    let ur5 = derive(&builtin("ur5").unwrap()).unwrap();
    for want in [
        "axes 2, 3, 4 parallel",
        "Not the other classes",
        "not a spherical wrist (axes 4, 5, 6",
        "not a wrist at the base",
    ] {
        assert!(ur5.class_note.to_string().contains(want), "ur5: `{want}` in {}", ur5.class_note);
    }
    let puma = derive(&builtin("puma560").unwrap()).unwrap();
    assert!(
        puma.class_note
            .to_string()
            .contains("not three parallel axes (axes 2 and 3 parallel, axes 3 and 4 not parallel"),
        "{}",
        puma.class_note
    );
    let iiwa = derive_free(&builtin("iiwa14").unwrap(), Some(2)).unwrap();
    for want in ["with q3 held fixed", "not a wrist at the base (axes 1, 2, 4"] {
        assert!(iiwa.class_note.to_string().contains(want), "iiwa14: `{want}` in {}", iiwa.class_note);
    }
}

/// `kingen ik panda --free q1=..` : with q1 held the other six have no closed form, so the general 6R method
/// solves them (the derivation says so; `--pose` lists every solution, all seven joints).
#[test]
fn a_held_joint_without_a_closed_form_gets_the_general_method() {
    let text = kingen::cli::ik_free("panda", kingen::cli::Format::Text, None, None, Some("q1")).unwrap();
    assert!(text.contains("with q1 held fixed") && text.contains("General 6R method"), "{text}");
    let num = builtin("panda").unwrap().numeric(&|_| None).unwrap();
    let q = [0.3, -0.5, 0.7, -1.4, -0.9, 1.3, 0.4];
    let t = kingen::numeric::fk(&num, &q);
    let pose: Vec<String> = (0..12).map(|k| t[(k / 4, k % 4)].to_string()).collect();
    let out =
        kingen::cli::ik_free("panda", kingen::cli::Format::Json, Some(&pose.join(",")), None, Some("q1=0.3")).unwrap();
    let json: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(json["method"], "general 6R");
    let solutions: Vec<Vec<f64>> = json["solutions"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s["q"].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect())
        .collect();
    for s in &solutions {
        assert!((kingen::numeric::fk(&num, s) - t).abs().max() < 1e-9, "{s:?}");
    }
    assert!(solutions.iter().any(|s| s.iter().zip(&q).all(|(a, b)| (a - b).abs() < 1e-9)), "{out}");
}
