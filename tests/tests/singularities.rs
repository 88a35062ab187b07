//! The printed singularities of every built-in robot, read back from the command's text: the printed product
//! equals the determinant computed independently (in the base frame at the tool point, by plain Laplace
//! expansion), exactly in the algebra; and at a configuration solving each printed condition the numeric
//! determinant vanishes (below 1e-12) while it does not at the random configurations the roots are found from.
//! A seven-joint arm's printed minors are its numeric 6 x 6 minors, and the Jacobian loses rank where each
//! printed condition holds.

use kingen::kinematics::{determinant, forward_kinematics, measure, Measure};
use kingen::numeric::{self, JacobianFrame, NumRobot};
use kingen::robot::{builtin, builtin_names};
use kingen::sym::{parse, Name, TrigPoly};
use nalgebra::DMatrix;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::collections::BTreeMap;
use std::f64::consts::PI;

/// `(det, conditions)` read back from `kingen singularities NAME`.
fn printed(name: &str) -> (TrigPoly, Vec<TrigPoly>) {
    let out = kingen::cli::singularities(name, kingen::cli::Format::Text).unwrap();
    let mut lines = out.lines();
    let det = lines.next().unwrap().strip_prefix("det J = ").unwrap();
    let det = parse(det).unwrap().to_trig().unwrap();
    let conditions = lines
        .skip_while(|l| *l != "singular when:")
        .skip(1)
        .map(|l| {
            // `s5 = 0  (axes 4 and 6 parallel)`: the condition, then what it means where that is known
            let condition = l.trim().split("  (").next().unwrap();
            let lhs = condition.strip_suffix(" = 0").unwrap_or_else(|| panic!("`{l}` is a condition"));
            parse(lhs).unwrap().to_trig().unwrap()
        })
        .collect();
    (det, conditions)
}

/// The numeric determinant the measure stands for.
fn numeric_det(num: &NumRobot, q: &[f64], m: &Measure) -> f64 {
    let j = numeric::jacobian(num, q, JacobianFrame::Base);
    match m {
        Measure::Det => j.determinant(),
        Measure::Rows(rows) => DMatrix::from_fn(rows.len(), rows.len(), |r, c| j[(rows[r], c)]).determinant(),
        Measure::Gram(_) => numeric::manipulability_det(num, q),
    }
}

/// A root of `f` in the joint `k` (the others as in `q`) by a sign change on a grid and bisection.
fn solve(f: &TrigPoly, params: &BTreeMap<Name, f64>, q: &[f64], k: usize) -> Option<Vec<f64>> {
    let value = |x: f64| {
        let mut v = params.clone();
        v.extend(q.iter().enumerate().map(|(i, y)| (Name::joint(i + 1), if i == k { x } else { *y })));
        f.eval(&|n| v.get(&n).copied()).unwrap()
    };
    let steps = 720;
    let grid: Vec<f64> = (0..=steps).map(|i| -PI + 2.0 * PI * i as f64 / steps as f64).collect();
    for w in grid.windows(2) {
        let (mut a, mut b) = (w[0], w[1]);
        let (fa, fb) = (value(a), value(b));
        if fa == 0.0 {
            b = a;
        } else if fa.signum() == fb.signum() {
            continue;
        }
        for _ in 0..200 {
            let m = 0.5 * (a + b);
            if value(m) == 0.0 || m == a || m == b {
                a = m;
                b = m;
                break;
            }
            if value(m).signum() == value(a).signum() {
                a = m;
            } else {
                b = m;
            }
        }
        let mut out = q.to_vec();
        out[k] = 0.5 * (a + b);
        return Some(out);
    }
    None
}

#[test]
fn planar_2r_prints_l1_l2_s2() {
    let (det, conditions) = printed("planar2r");
    assert_eq!(det, parse("L1*L2*s2").unwrap().to_trig().unwrap());
    assert_eq!(conditions, vec![parse("s2").unwrap().to_trig().unwrap()]);
}

#[test]
fn conditions_that_align_axes_say_which() {
    let out = kingen::cli::singularities("puma560", kingen::cli::Format::Text).unwrap();
    assert!(out.contains("  s5 = 0  (axes 4 and 6 parallel)\n"), "{out}");
    let out = kingen::cli::singularities("ur5", kingen::cli::Format::Text).unwrap();
    assert!(out.contains("  s5 = 0  (axes 2, 3, 4 and 6 parallel)\n") && out.contains("  s3 = 0\n"), "{out}");
    let out = kingen::cli::singularities("iiwa14", kingen::cli::Format::Text).unwrap();
    assert!(out.contains("  s2 = 0 and s6 = 0  (axes 1 and 3 parallel; axes 5 and 7 parallel)\n"), "{out}");
}

#[test]
fn puma_560_has_a_wrist_an_elbow_and_a_shoulder_condition() {
    let (_, conditions) = printed("puma560");
    assert_eq!(conditions.len(), 3, "{conditions:?}");
    let joints = |f: &TrigPoly| -> Vec<usize> { f.names().iter().filter_map(Name::joint_index).collect() };
    // wrist: q5 alone; elbow: q3 alone; shoulder: q2 and q3 (where the wrist centre is, not q1)
    assert_eq!(conditions[0], parse("s5").unwrap().to_trig().unwrap());
    assert_eq!(joints(&conditions[1]), vec![3]);
    assert_eq!(joints(&conditions[2]), vec![2, 3]);
}

#[test]
fn printed_product_is_the_determinant_and_each_condition_is_singular() {
    let mut rng = ChaCha8Rng::seed_from_u64(41);
    for name in builtin_names() {
        let robot = builtin(name).unwrap();
        let fk = forward_kinematics(&robot).unwrap();
        let (measure, square) = measure(&fk);
        let Some(square) = square else {
            // the seven-joint arms (panda, iiwa14) have a 6x7 Jacobian and no determinant to factor
            assert_eq!(robot.dof(), 7, "{name}: every built-in of six or fewer joints has a square determinant");
            continue;
        };
        let (det, conditions) = printed(name);
        assert_eq!(det, determinant(&square), "{name}: the printed product is det J");
        assert!(!conditions.is_empty(), "{name}");

        let params: BTreeMap<Name, f64> =
            robot.parameters().into_iter().map(|p| (p, rng.gen_range(0.1..1.0))).collect();
        let num = robot.numeric(&|n| params.get(&n).copied()).unwrap();
        for f in &conditions {
            let joints: Vec<usize> = f.names().iter().filter_map(Name::joint_index).collect();
            let mut solved = 0;
            for trial in 0..20 {
                let q: Vec<f64> = (0..robot.dof()).map(|_| rng.gen_range(-PI..PI)).collect();
                let generic = numeric_det(&num, &q, &measure).abs();
                // not identically zero (puma560-dyn's real lengths make |det J| small everywhere: ~1e-6)
                assert!(generic > 1e-9, "{name}: det {generic:e} at a random q = {q:?}");
                let k = joints[trial % joints.len()] - 1;
                let Some(root) = solve(f, &params, &q, k) else { continue };
                let d = numeric_det(&num, &root, &measure).abs();
                assert!(d < 1e-12, "{name}: det {d:e} at q = {root:?} where {f} = 0");
                solved += 1;
            }
            assert!(solved >= 5, "{name}: only {solved} roots of {f} found");
        }
    }
}

fn trig(s: &str) -> TrigPoly {
    parse(s).unwrap().to_trig().unwrap()
}

/// The UR5 as a DH table with symbolic lengths.
const UR5_SYMBOLIC: &str = r#"name = "ur5-symbolic"
[[joint]]
type = "revolute"
d = "d1"
alpha = "pi/2"
[[joint]]
type = "revolute"
a = "a2"
[[joint]]
type = "revolute"
a = "a3"
[[joint]]
type = "revolute"
d = "d4"
alpha = "pi/2"
[[joint]]
type = "revolute"
d = "d5"
alpha = "-pi/2"
[[joint]]
type = "revolute"
d = "d6"
"#;

fn temp_robot(name: &str, text: &str) -> String {
    let path = std::env::temp_dir().join(format!("kingen-sing-{}-{name}", std::process::id()));
    std::fs::write(&path, text).unwrap();
    path.to_str().unwrap().to_string()
}

#[test]
fn universal_robots_split_into_elbow_wrist_and_shoulder() {
    // symbolic: the textbook's a2 a3 s3 s5 (a2 c2 + a3 c23 + d5 s234), up to sign
    let (det, conditions) = printed(&temp_robot("ur5.toml", UR5_SYMBOLIC));
    let textbook = trig("a2*a3*s3*s5*(a2*c2 + a3*c23 + d5*s234)");
    assert!(det == textbook || det == -textbook.clone(), "{det}");
    assert_eq!(conditions[..2], [trig("s3"), trig("s5")]);
    let shoulder = trig("a2*c2 + a3*c23 + d5*s234");
    assert!(conditions[2] == shoulder || conditions[2] == -shoulder.clone(), "{}", conditions[2]);
    // with the published numbers (UR5 built-in, UR10e): the same three, the shoulder a multiple of the numbers'
    let ur10e = format!("{}/../tests/data/ur10e.toml", env!("CARGO_MANIFEST_DIR"));
    for (robot, [a2, a3, d5]) in
        [("ur5", ["-0.425", "-0.39225", "0.09465"]), (ur10e.as_str(), ["-0.6127", "-0.57155", "0.11985"])]
    {
        let (_, conditions) = printed(robot);
        assert_eq!(conditions.len(), 3, "{robot}: {conditions:?}");
        assert_eq!(conditions[..2], [trig("s3"), trig("s5")], "{robot}");
        let numbers = trig(&format!("({a2})*c2 + ({a3})*c23 + ({d5})*s234"));
        let ratio = conditions[2].exact_div(&numbers).and_then(|q| q.as_constant());
        assert!(ratio.is_some(), "{robot}: {} is the shoulder condition times a number", conditions[2]);
    }
}

#[test]
fn no_printed_factor_splits_further() {
    let mut robots: Vec<String> = builtin_names().iter().map(|s| (*s).to_string()).collect();
    robots.push(temp_robot("ur5-split.toml", UR5_SYMBOLIC));
    robots.push(format!("{}/../tests/data/ur10e.toml", env!("CARGO_MANIFEST_DIR")));
    for name in &robots {
        let robot = kingen::robot::load(name).unwrap();
        let s = kingen::kinematics::singularities(&forward_kinematics(&robot).unwrap());
        // a redundant arm prints its minors' factors (its Gram determinant's rest is a sum of squares)
        let factors: Vec<TrigPoly> = match &s.rank {
            Some(rank) => {
                let mut fs: Vec<TrigPoly> = Vec::new();
                for f in rank.minors.iter().flat_map(|m| &m.factors) {
                    if !fs.contains(&f.poly) {
                        fs.push(f.poly.clone());
                    }
                }
                fs
            }
            None => s.factors.iter().map(|f| f.poly.clone()).collect(),
        };
        // s_i, c_i, s_ij, c_ij of the joints, and the other factors
        let joints: Vec<usize> = (1..=robot.dof()).collect();
        let mut divisors: Vec<TrigPoly> = Vec::new();
        for (k, i) in joints.iter().enumerate() {
            for j in std::iter::once(None).chain(joints[k + 1..].iter().map(Some)) {
                let digits = j.map_or(format!("{i}"), |j| format!("{i}{j}"));
                if j.is_some_and(|j| *j >= 10) || *i >= 10 {
                    continue;
                }
                divisors.extend([trig(&format!("s{digits}")), trig(&format!("c{digits}"))]);
            }
        }
        for (i, f) in factors.iter().enumerate() {
            let others = factors.iter().enumerate().filter(|(k, _)| *k != i).map(|(_, g)| g);
            for g in divisors.iter().chain(others) {
                if g == f || f.poly().len() == 1 && g.poly().len() == 1 {
                    continue;
                }
                let q = f.exact_div(g);
                assert!(q.is_none_or(|q| q.as_constant().is_some()), "{name}: the factor {f} is divisible by {g}");
            }
        }
    }
}

/// `kingen singularities` of a seven-joint arm read back: each printed minor (the named factors `F1, F2, ...`
/// substituted) by the joint left out, and each printed condition as its equations.
struct Redundant {
    minors: Vec<(usize, TrigPoly)>,
    conditions: Vec<Vec<TrigPoly>>,
}

fn printed_redundant(name: &str) -> Redundant {
    let out = kingen::cli::singularities(name, kingen::cli::Format::Text).unwrap();
    let section = |header: &str| -> Vec<String> {
        out.lines()
            .skip_while(|l| !l.starts_with(header))
            .skip(1)
            .take_while(|l| l.starts_with("  "))
            .map(|l| l.trim().to_string())
            .collect()
    };
    let named: Vec<(Name, TrigPoly)> = section("with")
        .iter()
        .map(|l| {
            let (n, f) = l.split_once(" = ").unwrap();
            (Name::new(n).unwrap(), trig(f))
        })
        .collect();
    let read = |s: &str| named.iter().fold(trig(s), |acc, (n, f)| acc.subs(*n, f));
    let minors = section("6 x 6 minors")
        .iter()
        .map(|l| {
            let (k, m) = l.strip_prefix("without joint ").unwrap().split_once(": ").unwrap();
            (k.parse().unwrap(), read(m))
        })
        .collect();
    let conditions = section("singular (rank J < 6) when:")
        .iter()
        .map(|l| {
            l.split("  (").next().unwrap().split(" and ").map(|eq| read(eq.strip_suffix(" = 0").unwrap())).collect()
        })
        .collect();
    Redundant { minors, conditions }
}

fn smallest_singular_value(num: &NumRobot, q: &[f64]) -> f64 {
    let j = numeric::jacobian(num, q, JacobianFrame::Base);
    j.singular_values().iter().copied().fold(f64::INFINITY, f64::min)
}

/// A configuration where every equation of `set` holds: single angle functions set exactly (`s2 = 0`: q2 = 0
/// or pi), the rest by damped minimum-norm Newton steps (Levenberg–Marquardt) from `q` on the joints left free.
fn solve_set(set: &[TrigPoly], q: &[f64], rng: &mut ChaCha8Rng) -> Option<Vec<f64>> {
    let mut q = q.to_vec();
    let mut fixed = Vec::new();
    let mut equations = Vec::new();
    for f in set {
        let text = f.to_string();
        let joint = |p: &str| text.strip_prefix(p).and_then(|d| d.parse::<usize>().ok());
        if let Some(k) = joint("s") {
            q[k - 1] = if rng.gen_bool(0.5) { 0.0 } else { PI };
            fixed.push(k - 1);
        } else if let Some(k) = joint("c") {
            q[k - 1] = if rng.gen_bool(0.5) { PI / 2.0 } else { -PI / 2.0 };
            fixed.push(k - 1);
        } else {
            equations.push(f.clone());
        }
    }
    let free: Vec<usize> = (0..q.len()).filter(|k| !fixed.contains(k)).collect();
    let eval = |f: &TrigPoly, q: &[f64]| f.eval(&|n| n.joint_index().map(|i| q[i - 1])).unwrap();
    let scale: Vec<f64> = equations.iter().map(|f| f.poly().terms().map(|(_, c)| c.abs().to_f64()).sum()).collect();
    let gradients: Vec<Vec<TrigPoly>> =
        equations.iter().map(|f| free.iter().map(|k| f.diff(Name::joint(k + 1))).collect()).collect();
    let identity = DMatrix::<f64>::identity(equations.len(), equations.len());
    for _ in 0..500 {
        let r = DMatrix::from_fn(equations.len(), 1, |i, _| eval(&equations[i], &q) / scale[i]);
        if r.amax() < 1e-14 {
            return Some(q);
        }
        let jac = DMatrix::from_fn(equations.len(), free.len(), |i, j| eval(&gradients[i][j], &q) / scale[i]);
        let damping = 1e-3 * r.norm();
        let step = jac.transpose() * (&jac * jac.transpose() + &identity * damping).try_inverse()? * r;
        for (j, k) in free.iter().enumerate() {
            q[*k] -= step[j];
        }
    }
    None
}

#[test]
fn a_redundant_arms_minors_are_the_numeric_ones_and_its_conditions_drop_the_rank() {
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    for name in ["iiwa14", "panda"] {
        let robot = builtin(name).unwrap();
        let num = robot.numeric(&|_| None).unwrap();
        let printed = printed_redundant(name);
        assert_eq!(printed.minors.len(), 7, "{name}");
        for _ in 0..20 {
            let q: Vec<f64> = (0..7).map(|_| rng.gen_range(-PI..PI)).collect();
            let j = numeric::jacobian(&num, &q, JacobianFrame::Base);
            for (k, minor) in &printed.minors {
                let cols: Vec<usize> = (0..7).filter(|c| c + 1 != *k).collect();
                let numeric = DMatrix::from_fn(6, 6, |r, c| j[(r, cols[c])]).determinant();
                let printed = minor.eval(&|n| n.joint_index().map(|i| q[i - 1])).unwrap();
                assert!((numeric - printed).abs() < 1e-12, "{name} without {k}: {printed} vs {numeric}");
            }
            assert!(smallest_singular_value(&num, &q) > 1e-6, "{name}: singular at a random q = {q:?}");
        }
        assert!(!printed.conditions.is_empty(), "{name}");
        for set in &printed.conditions {
            let mut solved = 0;
            for _ in 0..20 {
                let q: Vec<f64> = (0..7).map(|_| rng.gen_range(-PI..PI)).collect();
                let Some(root) = solve_set(set, &q, &mut rng) else { continue };
                let sigma = smallest_singular_value(&num, &root);
                assert!(sigma < 1e-9, "{name}: rank not lost (sigma {sigma:e}) at {root:?} where {set:?} vanish");
                solved += 1;
            }
            // every printed set has real solutions on these arms (the Panda's sets of five and six equations are
            // found from fewer of the starts)
            let polynomials = set.iter().filter(|f| f.poly().len() > 1).count();
            let enough = if polynomials > 1 { 1 } else { 5 };
            assert!(solved >= enough, "{name}: only {solved} configurations where {set:?} vanish");
        }
    }
}
