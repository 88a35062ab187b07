//! What the derivation derives, checked in the algebra: the equations and formulas of the textbook solutions come
//! out of the robots' own forward kinematics, the classes and axis relations are recognised, and arms written
//! differently (modified DH, base and tool transforms) are solved too.

use kingen::ik::{axis_relations, derive, Class, Relation, Step};
use kingen::kinematics::forward_kinematics;
use kingen::numeric;
use kingen::robot::{builtin, parse_robot, JointKind, Robot};
use kingen::sym::{parse, Expr, Name, TrigPoly};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::collections::BTreeMap;
use std::f64::consts::PI;

fn tp(s: &str) -> TrigPoly {
    parse(s).unwrap().to_trig().unwrap()
}

fn trig(e: &Expr) -> TrigPoly {
    e.to_trig().unwrap()
}

fn step<'a>(steps: &'a [Step], unknown: &str) -> &'a Step {
    steps
        .iter()
        .find(|s| s.unknown.iter().any(|n| n.as_str() == unknown))
        .unwrap_or_else(|| panic!("no step for {unknown}"))
}

#[test]
fn puma_follows_the_textbook() {
    let ik = derive(&builtin("puma560").unwrap()).unwrap();
    let order: Vec<&str> = ik.steps.iter().flat_map(|s| s.unknown.iter().map(|n| n.as_str())).collect();
    assert_eq!(
        order,
        [
            "wx", "wy", "wz", "q1", "q3", "q2", "m11", "m12", "m13", "m21", "m22", "m23", "m31", "m32", "m33", "q4",
            "q5", "q6"
        ]
    );
    // the wrist centre p - d6 a
    let w = step(&ik.steps, "wx");
    for (k, (n, e)) in w.formula.iter().enumerate() {
        assert_eq!(trig(e), tp(&format!("p{} - d6*r{}3", ["x", "y", "z"][k], k + 1)), "{n}");
    }
    // q1 from -s1 wx + c1 wy = d2
    let q1 = step(&ik.steps, "q1");
    let (l, r) = &q1.equations[0];
    assert_eq!(&trig(l) - &trig(r), tp("c1*wy - s1*wx - d2"));
    assert_eq!(q1.sign.map(|s| s.to_string()), Some("sigma1".into()));
    // q3 from the distance |w|^2, which holds no other joint
    let q3 = step(&ik.steps, "q3");
    let (l, r) = &q3.equations[0];
    assert_eq!(trig(l), tp("wx^2 + wy^2 + wz^2"));
    assert_eq!(trig(r), tp("a2^2 + a3^2 + d2^2 + d4^2 + 2*a2*a3*c3 + 2*a2*d4*s3"));
    // the wrist: q4 from (m13, m23) = s5 (c4, s4), the sign of s5 the wrist flip
    let q4 = step(&ik.steps, "q4");
    assert_eq!(
        q4.equations.iter().map(|(l, r)| (trig(l), trig(r))).collect::<Vec<_>>(),
        [(tp("m13"), tp("c4*s5")), (tp("m23"), tp("s4*s5"))]
    );
    assert!(q4.branch_note.as_ref().unwrap().to_string().contains("sign of s5"));
    assert_eq!(ik.signs.iter().map(|s| s.to_string()).collect::<Vec<_>>(), ["sigma1", "sigma3", "sigma4"]);
}

#[test]
fn planar_2r_elbow_is_the_law_of_cosines() {
    let ik = derive(&builtin("planar2r").unwrap()).unwrap();
    let q2 = step(&ik.steps, "q2");
    assert_eq!(trig(&q2.pattern.as_ref().unwrap().0), tp("c2"));
    // c2 = (px^2 + py^2 - L1^2 - L2^2) / (2 L1 L2), compared at a point
    let d = &q2.given.iter().find(|(n, _)| n.as_str() == "D_2").unwrap().1;
    let at = |n: Name| match n.as_str() {
        "px" => Some(0.7),
        "py" => Some(-0.4),
        "L1" => Some(0.6),
        "L2" => Some(0.5),
        _ => None,
    };
    let expect = (0.7f64.powi(2) + 0.4f64.powi(2) - 0.36 - 0.25) / (2.0 * 0.6 * 0.5);
    assert!((d.eval(&at, &[]).unwrap() - expect).abs() < 1e-15);
    assert_eq!(ik.steps.len(), 2);
}

#[test]
fn classes_and_axis_relations() {
    use Relation::{Intersecting as I, Parallel as P, Skew as S};
    let expect: [(&str, Class, &[Relation]); 6] = [
        ("puma560", Class::SphericalWrist, &[I, P, S, I, I]),
        ("planar2r", Class::ParallelAxes { revolute: 2, prismatic: 0 }, &[P]),
        ("planar3r", Class::ParallelAxes { revolute: 3, prismatic: 0 }, &[P, P]),
        ("rrp", Class::ParallelAxes { revolute: 2, prismatic: 1 }, &[P, P]),
        ("scara", Class::ParallelAxes { revolute: 3, prismatic: 1 }, &[P, P, P]),
        ("stanford", Class::SphericalWrist, &[I, I, P, I, I]),
    ];
    for (name, class, relations) in expect {
        let r = builtin(name).unwrap();
        let fk = forward_kinematics(&r).unwrap();
        assert_eq!(axis_relations(&r, &fk), relations, "{name}");
        assert_eq!(derive(&r).unwrap().class, class, "{name}");
    }
}

/// Craig's PUMA 560 in modified DH, with a base offset and a tool flange: the same class, other equations.
const CRAIG_PUMA: &str = r#"
name = "craig_puma"
description = "PUMA 560 after Craig (modified DH), mounted on a pedestal, with a tool"
convention = "modified"
base = [[0, -1, 0, 0.1], [1, 0, 0, 0], [0, 0, 1, "h"], [0, 0, 0, 1]]
tool = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, "t"], [0, 0, 0, 1]]
[[joint]]
type = "revolute"
[[joint]]
type = "revolute"
alpha = "-pi/2"
[[joint]]
type = "revolute"
a = "a2"
d = "d3"
[[joint]]
type = "revolute"
alpha = "-pi/2"
a = "a3"
d = "d4"
[[joint]]
type = "revolute"
alpha = "pi/2"
[[joint]]
type = "revolute"
alpha = "-pi/2"
"#;

/// A SCARA whose second joint has an offset, on a tilted base.
const TILTED_SCARA: &str = r#"
name = "tilted_scara"
description = "SCARA on a tilted base, with a joint offset"
base = [[1, 0, 0, 0], [0, 0, -1, 0], [0, 1, 0, 0.5], [0, 0, 0, 1]]
[[joint]]
type = "revolute"
a = "a1"
d = "d1"
[[joint]]
type = "revolute"
a = "a2"
alpha = "pi"
offset = "pi/2"
[[joint]]
type = "prismatic"
[[joint]]
type = "revolute"
d = "d4"
"#;

fn round_trip(robot: &Robot, configurations: usize, seed: u64) -> usize {
    let ik = derive(robot).unwrap_or_else(|e| panic!("{}: {e}", robot.name));
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let params: BTreeMap<Name, f64> = robot.parameters().into_iter().map(|p| (p, rng.gen_range(0.2..1.0))).collect();
    let num = robot.numeric(&|n| params.get(&n).copied()).unwrap();
    for _ in 0..configurations {
        let q: Vec<f64> = robot
            .joints
            .iter()
            .map(|j| if j.kind == JointKind::Revolute { rng.gen_range(-PI..PI) } else { rng.gen_range(-1.0..1.0) })
            .collect();
        let m = numeric::fk(&num, &q);
        let pose: [f64; 12] = std::array::from_fn(|k| m[(k / 4, k % 4)]);
        let sols = ik.solve(&pose, &|n| params.get(&n).copied()).unwrap();
        let mut found = false;
        for s in sols.iter().filter(|s| s.valid) {
            let b = numeric::fk(&num, &s.q);
            let e = (0..12).map(|k| (b[(k / 4, k % 4)] - pose[k]).abs()).fold(0.0, f64::max);
            assert!(e < 1e-9, "{}: {s:?} misses by {e:e}", robot.name);
            found |=
                s.q.iter()
                    .zip(&q)
                    .all(|(a, b)| ((a - b + PI).rem_euclid(2.0 * PI) - PI).abs() < 1e-6 || (a - b).abs() < 1e-6);
        }
        assert!(found, "{}: no branch is {q:?}: {sols:?}", robot.name);
    }
    ik.branches
}

#[test]
fn modified_dh_base_and_tool_are_solved_too() {
    let craig = parse_robot(CRAIG_PUMA, "craig_puma.toml").unwrap();
    assert_eq!(round_trip(&craig, 1000, 1), 8);
    let scara = parse_robot(TILTED_SCARA, "tilted_scara.toml").unwrap();
    assert_eq!(round_trip(&scara, 1000, 2), 2);
}

/// The last joint of a run of parallel axes is read off the angle sum, as a textbook does (`q3 = phi - q1 - q2`
/// for the planar 3R arm, `q4 = atan2(m13, m11) - q2 - q3` for the UR5, `q4 = q1 + q2 - atan2(r12, r11)` for
/// SCARA): the formula is the atan2 of the sum's cosine and sine entries less the solved joints.
#[test]
fn angle_sums_are_read_off_at_once() {
    let atan2 = |y: &str, x: &str| Expr::call(kingen::sym::Func::Atan2, vec![parse(y).unwrap(), parse(x).unwrap()]);
    let sym = |n: &str| Expr::Sym(Name::new(n).unwrap());
    for (robot, unknown, y, x, sign, others) in [
        ("planar3r", "q3", "r21", "r11", 1, ["q1", "q2"]),
        ("ur5", "q4", "m13", "m11", 1, ["q2", "q3"]),
        ("scara", "q4", "r12", "r11", -1, ["q1", "q2"]),
    ] {
        let ik = derive(&builtin(robot).unwrap()).unwrap();
        let (name, formula) = &step(&ik.steps, unknown).formula[0];
        assert_eq!(name.as_str(), unknown);
        let a = if sign < 0 { Expr::neg(atan2(y, x)) } else { atan2(y, x) };
        let mut terms = vec![a];
        terms.extend(others.iter().map(|n| if sign < 0 { sym(n) } else { Expr::neg(sym(n)) }));
        // compared as sums of the same terms (the printer's order aside)
        let key = |e: &Expr| {
            let mut ts: Vec<String> = match e {
                Expr::Add(ts) => ts.iter().map(|t| format!("{t:?}")).collect(),
                e => vec![format!("{e:?}")],
            };
            ts.sort();
            ts
        };
        assert_eq!(key(formula), key(&Expr::add(terms)), "{robot}: {unknown} = {formula:?}");
    }
}
