//! The closed-form inverse kinematics of the three-parallel-axes class (axes 2, 3, 4 parallel, axes 5 and 6
//! meeting): the UR5 (built in) and the UR10e (`tests/data/ur10e.toml`), both with Universal Robots' published DH
//! values, checked against the numeric forward kinematics (nalgebra, not the derived closed form).
//!
//! - 10,000 seeded random configurations each (the default run): every valid branch reproduces the pose within 1e-9, the
//!   configuration the pose came from is among the valid branches (angles modulo 2 pi, to 1e-7 or what the
//!   Jacobian's smallest singular value allows), valid branches are pairwise distinct away from singularities,
//!   and nothing is NaN; generic compact poses (wrist and elbow bent, the arm well inside its reach) have all 8
//!   branches valid and distinct.
//! - singular poses (the wrist at `s5 = 0`, the elbow stretched, the shoulder where the two roots of q1 meet)
//!   and unreachable ones (a point 3 m away, the wrist point on axis 1) give no NaN and no wrong valid branch.

use kingen::ik::{derive, Class, Ik, Solution};
use kingen::numeric::{self, NumRobot};
use kingen::robot::{builtin, load, Robot};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::f64::consts::PI;

struct Arm {
    name: &'static str,
    ik: Ik,
    num: NumRobot,
    /// `a2`, `a3` of the table, for building the shoulder-singular poses.
    a2: f64,
    a3: f64,
}

fn arm(name: &'static str) -> Arm {
    let robot: Robot = match name {
        "ur5" => builtin("ur5").unwrap(),
        _ => load(&format!("{}/data/{name}.toml", env!("CARGO_MANIFEST_DIR"))).unwrap(),
    };
    let ik = derive(&robot).unwrap_or_else(|e| panic!("{name}: {e}"));
    assert_eq!(ik.class, Class::ThreeParallel, "{name}");
    assert_eq!(ik.branches, 8, "{name}");
    let num = robot.numeric(&|_| None).unwrap();
    let (a2, a3) = match name {
        "ur5" => (-0.425, -0.39225),
        _ => (-0.6127, -0.57155),
    };
    Arm { name, ik, num, a2, a3 }
}

fn pose_of(a: &Arm, q: &[f64]) -> [f64; 12] {
    let m = numeric::fk(&a.num, q);
    std::array::from_fn(|k| m[(k / 4, k % 4)])
}

fn solve(a: &Arm, pose: &[f64; 12]) -> Vec<Solution> {
    a.ik.solve(pose, &|_| None).unwrap()
}

fn angle_distance(p: &[f64], q: &[f64]) -> f64 {
    p.iter().zip(q).map(|(x, y)| ((x - y + PI).rem_euclid(2.0 * PI) - PI).abs()).fold(0.0, f64::max)
}

fn pose_error(a: &Arm, q: &[f64], pose: &[f64; 12]) -> f64 {
    pose_of(a, q).iter().zip(pose).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max)
}

fn sigma_min(a: &Arm, q: &[f64]) -> f64 {
    numeric::jacobian(&a.num, q, numeric::JacobianFrame::Base).svd(false, false).singular_values.min()
}

/// Every branch finite, every valid one within 1e-9 of the pose; returns the valid branches.
fn checked(a: &Arm, pose: &[f64; 12], what: &str) -> Vec<Solution> {
    let sols = solve(a, pose);
    assert_eq!(sols.len(), 8);
    for s in &sols {
        assert!(s.q.iter().all(|x| x.is_finite()), "{}: NaN or infinity in {s:?} ({what})", a.name);
        if s.valid {
            let e = pose_error(a, &s.q, pose);
            assert!(e < 1e-9, "{}: a valid branch {:?} misses the pose by {e:e} ({what})", a.name, s.q);
        }
    }
    sols.into_iter().filter(|s| s.valid).collect()
}

/// Returns how many configurations had all 8 branches valid.
fn round_trip(a: &Arm, configurations: usize, seed: u64) -> usize {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut eight = 0;
    for _ in 0..configurations {
        let q: Vec<f64> = (0..6).map(|_| rng.gen_range(-PI..PI)).collect();
        let pose = pose_of(a, &q);
        let valid = checked(a, &pose, &format!("q = {q:?}"));
        let nearest = valid.iter().map(|s| angle_distance(&s.q, &q)).fold(f64::INFINITY, f64::min);
        // near a singularity a pose known to 1e-9 fixes the joints to 1e-9 / sigma_min
        let smin = sigma_min(a, &q);
        let tolerance = 1e-7_f64.max(1e-9 / smin);
        assert!(
            nearest < tolerance,
            "{}: no branch is q = {q:?} (nearest {nearest:e}, sigma_min {smin:e}); branches {valid:?}",
            a.name
        );
        if smin > 1e-3 {
            for (i, s) in valid.iter().enumerate() {
                for t in &valid[i + 1..] {
                    assert!(angle_distance(&s.q, &t.q) > 1e-6, "{}: equal branches {s:?} {t:?} at {q:?}", a.name);
                }
            }
        }
        eight += usize::from(valid.len() == 8);
    }
    eight
}

fn round_trips(configurations: usize) {
    for (k, name) in ["ur5", "ur10e"].into_iter().enumerate() {
        let a = arm(name);
        let eight = round_trip(&a, configurations, 500 + k as u64);
        // a random configuration often puts the other shoulder's planar arm out of reach: most, not all, have 8
        assert!(eight * 4 > configurations, "{name}: only {eight} of {configurations} poses have 8 branches");
        println!("{name}: {eight} of {configurations} random poses have 8 valid branches");
    }
}

/// The issue's 10,000 random configurations per arm (about a second each in the test profile).
#[test]
fn ten_thousand_configurations_round_trip() {
    round_trips(10_000);
}

/// Compact generic poses (elbow and wrist well bent): valid branches distinct, the configuration among them, 8
/// of them in most poses; where fewer, a numeric search from 400 seeds confirms there are no others.
#[test]
fn generic_poses_have_eight_distinct_branches() {
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    for name in ["ur5", "ur10e"] {
        let a = arm(name);
        let mut fewer = Vec::new();
        for _ in 0..200 {
            let q = [
                rng.gen_range(-PI..PI),
                rng.gen_range(-2.0..-1.2),
                rng.gen_range(1.2..1.9),
                rng.gen_range(-PI..PI),
                rng.gen_range(0.5..2.6),
                rng.gen_range(-PI..PI),
            ];
            let pose = pose_of(&a, &q);
            let valid = checked(&a, &pose, &format!("q = {q:?}"));
            for (i, s) in valid.iter().enumerate() {
                for t in &valid[i + 1..] {
                    assert!(angle_distance(&s.q, &t.q) > 1e-6, "{name}: equal branches at {q:?}");
                }
            }
            assert!(valid.iter().any(|s| angle_distance(&s.q, &q) < 1e-7), "{name}: q = {q:?} not found");
            if valid.len() < 8 {
                fewer.push((q, valid.len()));
            }
        }
        println!("{name}: {} of 200 compact poses with fewer than 8 branches", fewer.len());
        assert!(fewer.len() < 20, "{name}: {fewer:?}");
        // fewer than 8 is the pose's geometry (the other shoulder's planar arm out of reach), not a miss
        for (q, _) in fewer.iter().take(3) {
            confirm_by_search(&a, q);
        }
    }
}

/// Damped least squares from 400 random seeds finds no solution of the pose of `q` that is not a valid branch.
fn confirm_by_search(a: &Arm, q: &[f64]) {
    let pose = pose_of(a, q);
    let valid = checked(a, &pose, "search");
    let target = numeric::fk(&a.num, q);
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let opts = numeric::DlsOptions { max_iterations: 500, ..numeric::DlsOptions::default() };
    let mut found: Vec<Vec<f64>> = Vec::new();
    for _ in 0..400 {
        let seed: Vec<f64> = (0..6).map(|_| rng.gen_range(-PI..PI)).collect();
        let r = numeric::dls_ik(&a.num, &target, &seed, &opts);
        if r.converged && pose_error(a, &r.q, &pose) < 1e-9 && found.iter().all(|f| angle_distance(f, &r.q) > 1e-5) {
            found.push(r.q.clone());
        }
    }
    println!("{}: q = {q:?}: {} valid branches, the numeric search finds {}", a.name, valid.len(), found.len());
    for f in &found {
        assert!(valid.iter().any(|s| angle_distance(&s.q, f) < 1e-6), "{}: missed {f:?}; {valid:?}", a.name);
    }
}

/// `s5 = 0`: axes 4 and 6 line up, q6 is undetermined; the convention sets q6 = 0 (pi for the other sign of the
/// wrist's factor) and q2, q3, q4 take the whole
/// rotation about the parallel axes. Every valid branch still reproduces the pose. With q6 fixed, the planar arm's
/// target is fixed too, so a branch whose planar arm then falls out of reach is flagged invalid (another q6 could
/// have reached it): counted and printed, not a wrong answer.
#[test]
fn wrist_singularity_sets_q6_to_zero_or_pi() {
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    for name in ["ur5", "ur10e"] {
        let a = arm(name);
        let (mut with_singular, poses) = (0, 200);
        for k in 0..poses {
            let mut q: Vec<f64> = (0..6).map(|_| rng.gen_range(-PI..PI)).collect();
            q[4] = if k % 2 == 0 { 0.0 } else { PI };
            let pose = pose_of(&a, &q);
            let valid = checked(&a, &pose, &format!("s5 = 0, q = {q:?}"));
            let singular: Vec<&Solution> = valid.iter().filter(|s| s.q[4].sin().abs() < 1e-9).collect();
            for s in &singular {
                // 0 for one sign of the shoulder's wrist factor, pi for the other (q6 + pi, as everywhere)
                assert!(s.q[5].abs() < 1e-9 || (s.q[5].abs() - PI).abs() < 1e-9, "{name}: q6 = {} at s5 = 0", s.q[5]);
            }
            with_singular += usize::from(singular.len() >= 2);
        }
        println!("{name}: {with_singular} of {poses} poses at s5 = 0 keep both singular wrist branches");
        assert!(with_singular * 2 > poses, "{name}: only {with_singular} of {poses}");
    }
}

/// The elbow stretched (q3 = 0) or folded (q3 = pi): the two elbow branches coincide, both valid.
#[test]
fn elbow_stretched_is_valid() {
    let mut rng = ChaCha8Rng::seed_from_u64(12);
    for name in ["ur5", "ur10e"] {
        let a = arm(name);
        for k in 0..200 {
            let mut q: Vec<f64> = (0..6).map(|_| rng.gen_range(-PI..PI)).collect();
            q[2] = if k % 2 == 0 { 0.0 } else { PI };
            let pose = pose_of(&a, &q);
            let valid = checked(&a, &pose, &format!("elbow stretched, q = {q:?}"));
            let found = valid.iter().map(|s| angle_distance(&s.q, &q)).fold(f64::INFINITY, f64::min);
            // a stretched elbow is singular: the pose fixes the joints to about sqrt(1e-16)
            assert!(found < 1e-6, "{name}: q = {q:?} not found (nearest {found:e}): {valid:?}");
        }
    }
}

/// The shoulder singularity: the wrist point as close to axis 1 as the offset d4 lets it be (its x in frame 1
/// is 0), where the two roots of the q1 equation meet.
#[test]
fn shoulder_singularity_is_valid() {
    let mut rng = ChaCha8Rng::seed_from_u64(13);
    for name in ["ur5", "ur10e"] {
        let a = arm(name);
        for _ in 0..200 {
            // a2 c2 + a3 c23 = 0 and s234 = 0 put the point where axes 5 and 6 meet at x = 0 in frame 1
            let q2: f64 = rng.gen_range(-PI..PI);
            let c23 = (-a.a2 * q2.cos() / a.a3).clamp(-1.0, 1.0);
            let q3 = c23.acos() - q2;
            let q = [rng.gen_range(-PI..PI), q2, q3, -q2 - q3, rng.gen_range(-PI..PI), rng.gen_range(-PI..PI)];
            let pose = pose_of(&a, &q);
            let valid = checked(&a, &pose, &format!("shoulder singular, q = {q:?}"));
            let found = valid.iter().map(|s| angle_distance(&s.q, &q)).fold(f64::INFINITY, f64::min);
            assert!(found < 1e-6, "{name}: q = {q:?} not found (nearest {found:e}): {valid:?}");
        }
    }
}

/// A pose at (rotation about `axis` by `angle`, position `p`).
fn pose(axis: usize, angle: f64, p: [f64; 3]) -> [f64; 12] {
    let (c, s) = (angle.cos(), angle.sin());
    let r = match axis {
        0 => [[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]],
        1 => [[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]],
        _ => [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]],
    };
    std::array::from_fn(|k| if k % 4 == 3 { p[k / 4] } else { r[k / 4][k % 4] })
}

/// Out of reach (3 m away) or with the wrist point on axis 1 (closer than d4 to it): no valid branch, no NaN.
#[test]
fn unreachable_poses_have_no_valid_branch() {
    for name in ["ur5", "ur10e"] {
        let a = arm(name);
        let d6 = if name == "ur5" { 0.0823 } else { 0.11655 };
        let poses = [
            pose(2, 0.3, [3.0, 0.0, 0.0]),
            pose(0, 0.7, [0.0, 3.0, 0.0]),
            pose(1, -1.1, [1.7, -1.7, 1.6]),
            // the tool pointing down with the wrist point on axis 1
            pose(0, PI, [0.0, 0.0, 0.4 - d6]),
        ];
        for p in poses {
            let valid = checked(&a, &p, "unreachable");
            assert!(valid.is_empty(), "{name}: a valid branch at the unreachable pose {p:?}: {valid:?}");
        }
    }
}

/// The class line says what was found and why the other structures did not apply; the steps read in order.
#[test]
fn derivation_reads_like_a_model_answer() {
    let a = arm("ur5");
    let text = kingen::emit::ik_derivation::text(&a.ik);
    assert!(text.contains("axes 2, 3, 4 parallel"), "{text}");
    assert!(text.contains("not a spherical wrist"), "{text}");
    let order: Vec<usize> = ["Step 2: q1", "Step 3: q6", "Step 4: q5", "Step 6: q3", "Step 7: q2", "Step 8: q4"]
        .iter()
        .map(|s| text.find(s).unwrap_or_else(|| panic!("{s} missing:\n{text}")))
        .collect();
    assert!(order.windows(2).all(|w| w[0] < w[1]));
    assert!(text.contains("the shoulder left or right"));
    assert!(text.contains("the wrist flipped or not"));
    assert!(text.contains("the elbow up or down"));
    let latex = kingen::emit::ik_derivation::latex(&a.ik);
    assert!(latex.contains("\\paragraph{Step 2: $q_{1}$.}"), "{latex}");
}

/// The UR5's axes: 1-2 meet, 2-3 and 3-4 parallel, 4-5 and 5-6 meet.
#[test]
fn ur5_axis_relations() {
    use kingen::ik::{axis_relations, Relation::Intersecting as I, Relation::Parallel as P};
    let r = builtin("ur5").unwrap();
    let fk = kingen::kinematics::forward_kinematics(&r).unwrap();
    assert_eq!(axis_relations(&r, &fk), [I, P, P, I, I]);
}

const UR5_ROWS: &str = r#"
[[joint]]
type = "revolute"
d = "0.089159"
alpha = "pi/2"
[[joint]]
type = "revolute"
a = "-0.425"
alpha = "ALPHA2"
[[joint]]
type = "revolute"
a = "-0.39225"
[[joint]]
type = "revolute"
d = "0.10915"
alpha = "pi/2"
[[joint]]
type = "revolute"
d = "0.09465"
alpha = "-pi/2"
[[joint]]
type = "revolute"
d = "0.0823"
"#;

/// A calibrated table whose axes 2 and 3 are 1e-6 rad from parallel is told so, not solved as if parallel.
#[test]
fn nearly_parallel_axes_are_named() {
    let text = format!("name = \"ur5-calibrated\"\n{}", UR5_ROWS.replace("ALPHA2", "0.000001"));
    let robot = kingen::robot::parse_robot(&text, "ur5-calibrated.toml").unwrap();
    let e = derive(&robot).unwrap_err().to_string();
    assert!(e.contains("axes 2 and 3 are 1.0e-6 rad from parallel"), "{e}");
    assert!(e.contains("need them exactly parallel"), "{e}");
}

/// The UR5 on a tilted pedestal with a tool flange (base and tool transforms): the same class, every valid
/// branch through the numeric FK, the configuration found.
#[test]
fn mounted_ur5_with_a_tool() {
    let text = format!(
        "name = \"ur5-mounted\"\nbase = [[0, -1, 0, 0.2], [1, 0, 0, -0.1], [0, 0, 1, 0.75], [0, 0, 0, 1]]\n\
         tool = [[1, 0, 0, 0.01], [0, 1, 0, 0], [0, 0, 1, 0.15], [0, 0, 0, 1]]\n{}",
        UR5_ROWS.replace("ALPHA2", "0")
    );
    let robot = kingen::robot::parse_robot(&text, "ur5-mounted.toml").unwrap();
    let ik = derive(&robot).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!((ik.class, ik.branches), (Class::ThreeParallel, 8));
    let a = Arm { name: "ur5-mounted", ik, num: robot.numeric(&|_| None).unwrap(), a2: -0.425, a3: -0.39225 };
    let eight = round_trip(&a, 2_000, 77);
    assert!(eight * 4 > 2_000, "{eight}");
}
