//! Angles as users write them: decimals exported by other tools (`alpha = 1.5707963267948966`), decimals of any
//! length, degrees (`angles = "degrees"`, `-90deg`). Each is compared by meaning: the algebra's equality against
//! the same table written with `pi/2`, and numerically against a DH product of the numbers as written.

use kingen::kinematics::forward_kinematics;
use kingen::robot::{builtin, parse_robot, parse_robot_with, LoadOptions, Robot};
use kingen::sym::{present, Name, Program};
use kingen_tests::run_kingen;
use nalgebra::Matrix4;
use proptest::prelude::*;

/// The PUMA 560 with the Robotics Toolbox's numbers, written the way `SerialLink.dh` exports it.
const RTB_PUMA: &str = r#"
name = "rtb-puma560"
[[joint]]
type = "revolute"
alpha = 1.5707963267948966
[[joint]]
type = "revolute"
a = 0.4318
[[joint]]
type = "revolute"
a = 0.0203
d = 0.15005
alpha = -1.5707963267948966
[[joint]]
type = "revolute"
d = 0.4318
alpha = 1.5707963267948966
[[joint]]
type = "revolute"
alpha = -1.5707963267948966
[[joint]]
type = "revolute"
"#;

fn tool_fk(r: &Robot) -> kingen::kinematics::Transform {
    forward_kinematics(r).unwrap().tool
}

fn has_constant_angle(r: &Robot) -> bool {
    let t = tool_fk(r);
    let mut found = false;
    for row in t.r.iter() {
        for e in row.iter().chain(t.p.iter()) {
            found |= e.names().iter().any(Name::is_constant_angle);
        }
    }
    found
}

#[test]
fn exported_decimals_of_pi_are_the_multiples_they_stand_for() {
    let decimal = parse_robot(RTB_PUMA, "rtb.toml").unwrap();
    let exact = parse_robot(
        &RTB_PUMA.replace("-1.5707963267948966", "\"-pi/2\"").replace("1.5707963267948966", "\"pi/2\""),
        "exact.toml",
    )
    .unwrap();
    assert_eq!(tool_fk(&decimal), tool_fk(&exact), "the algebra's equality, not a tolerance");
    assert!(!has_constant_angle(&decimal), "no cos(1.5707963267948966) atoms");
    assert_eq!(decimal.notes.len(), 2, "one note per distinct decimal: {:?}", decimal.notes);
    assert!(decimal.notes.iter().any(|n| n.contains("1.5707963267948966 read as pi/2") && n.contains("joint 4")));
    assert!(decimal.notes.iter().any(|n| n.contains("-1.5707963267948966 read as -pi/2")));
    for short in ["1.57079632679", "1.570796325"] {
        let r = parse_robot(&RTB_PUMA.replace("1.5707963267948966", short), "short.toml").unwrap();
        assert_eq!(tool_fk(&r), tool_fk(&exact), "{short}");
    }
}

#[test]
fn angles_can_be_kept_as_written() {
    let keep = LoadOptions { angles_as_written: true, ..LoadOptions::default() };
    let by_option = parse_robot_with(RTB_PUMA, "rtb.toml", &keep).unwrap();
    let by_key = parse_robot(&format!("angles_as_written = true\n{RTB_PUMA}"), "rtb.toml").unwrap();
    assert_eq!(by_option, by_key);
    assert!(by_option.notes.is_empty());
    assert!(has_constant_angle(&by_option), "the decimal is its own exact angle");
    let exact = parse_robot(RTB_PUMA, "rtb.toml").unwrap();
    assert_ne!(tool_fk(&by_option), tool_fk(&exact), "1.5707963267948966 is not pi/2 exactly");
    let q = [0.3, -0.7, 1.1, 0.2, -1.3, 2.0];
    let (a, b) = (eval_fk(&by_option, &q), eval_fk(&exact, &q));
    assert!((a - b).abs().max() < 1e-14, "and it is within 1e-16 rad of it");
}

#[test]
fn the_lecture_s_table_typed_in_degrees_is_the_puma() {
    let degrees = r#"
angles = "degrees"
[[joint]]
type = "revolute"
alpha = -90
[[joint]]
type = "revolute"
a = "a2"
d = "d2"
[[joint]]
type = "revolute"
a = "a3"
alpha = 90
[[joint]]
type = "revolute"
d = "d4"
alpha = -90
[[joint]]
type = "revolute"
alpha = 90
[[joint]]
type = "revolute"
d = "d6"
"#;
    let puma = builtin("puma560").unwrap();
    assert_eq!(tool_fk(&parse_robot(degrees, "lecture.toml").unwrap()), tool_fk(&puma));
    let suffix =
        degrees.replace("angles = \"degrees\"", "").replace("= -90", "= \"-90deg\"").replace("= 90", "= \"90deg\"");
    assert_eq!(tool_fk(&parse_robot(&suffix, "suffix.toml").unwrap()), tool_fk(&puma));
    // a chain in degrees: numbers are degrees, joint variables stay radians
    let chain = parse_robot("angles = \"degrees\"\nchain = \"Rz(q1 + 90) Tx(1) Rx(-90) Rz(q2)\"", "c.toml").unwrap();
    let same = parse_robot("chain = \"Rz(q1 + pi/2) Tx(1) Rx(-pi/2) Rz(q2)\"", "c.toml").unwrap();
    assert_eq!(tool_fk(&chain), tool_fk(&same));
    let bad = parse_robot("angles = \"grads\"\nchain = \"Rz(q1)\"", "bad.toml").unwrap_err();
    assert!(bad.to_string().contains("bad.toml:1") && bad.message.contains("\"degrees\""), "{bad}");
}

#[test]
fn every_command_takes_an_exported_table() {
    let dir = std::env::temp_dir().join(format!("kingen-angles-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("rtb.toml");
    std::fs::write(&file, RTB_PUMA).unwrap();
    let f = file.to_str().unwrap();
    let q = "0.1,0.2,0.3,0.4,0.5,0.6";
    for args in [
        vec!["fk", f],
        vec!["jacobian", f],
        vec!["singularities", f],
        vec!["ik", f],
        vec!["notes", f],
        vec!["draw", f],
        vec!["rust", f],
        vec!["eval", f, "--q", q],
    ] {
        let (code, out, err) = run_kingen(&args);
        assert_eq!(code, Some(0), "kingen {args:?}: {err}");
        // (a generated module lists the table's numbers, pi/2 among them, as f64: 1.5707963267948966)
        if args[0] != "rust" {
            assert!(!out.contains("1.5707963"), "kingen {args:?} printed the decimal instead of pi/2");
        }
    }
    let (_, fk, _) = run_kingen(&["fk", f]);
    assert!(fk.contains("c23"), "{fk}");
    let long = dir.join("long.toml");
    std::fs::write(&long, "chain = \"Rz(q1) Rx(0.7853981) Tx(0.5) Rz(q2 + 1.2345678901234567) Rx(-0.3) Tx(0.2)\"")
        .unwrap();
    let l = long.to_str().unwrap();
    let (code, closed, err) = run_kingen(&["eval", l, "--q", "0.4,-1.1"]);
    assert_eq!(code, Some(0), "{err}");
    let (_, numeric, _) = run_kingen(&["eval", l, "--q", "0.4,-1.1", "--numeric"]);
    let (a, b): (serde_json::Value, serde_json::Value) =
        (serde_json::from_str(&closed).unwrap(), serde_json::from_str(&numeric).unwrap());
    for (x, y) in a["fk"]
        .as_array()
        .unwrap()
        .iter()
        .flat_map(|r| r.as_array().unwrap())
        .zip(b["fk"].as_array().unwrap().iter().flat_map(|r| r.as_array().unwrap()))
    {
        assert!((x.as_f64().unwrap() - y.as_f64().unwrap()).abs() < 1e-12);
    }
    let (_, text, _) = run_kingen(&["fk", l]);
    assert!(text.contains("cos(q2 + 1.2345678901234567)"), "printed as written, the offset last: {text}");
    std::fs::remove_dir_all(&dir).ok();
}

/// The tool pose by the derived closed form, as a matrix.
fn eval_fk(r: &Robot, q: &[f64]) -> Matrix4<f64> {
    let fk = forward_kinematics(r).unwrap();
    let entries: Vec<_> = fk.tool.named_entries().into_iter().map(|(n, p)| (n, present(&p))).collect();
    let program = Program::build(r.joint_names(), entries);
    let v = program.eval(&|n| n.joint_index().map(|i| q[i - 1])).unwrap_or_else(|n| panic!("no value for {n}"));
    let mut m = Matrix4::identity();
    for (k, x) in v.iter().enumerate() {
        m[(k % 3, k / 3)] = *x;
    }
    m
}

/// Standard DH, `Rz(theta) Tz(d) Tx(a) Rx(alpha)`, of the numbers as written (f64): independent of kingen.
fn dh_product(rows: &[(f64, f64, f64, f64)], q: &[f64]) -> Matrix4<f64> {
    let mut t = Matrix4::identity();
    for ((a, alpha, d, offset), qi) in rows.iter().zip(q) {
        let th = qi + offset;
        let (ct, st, ca, sa) = (th.cos(), th.sin(), alpha.cos(), alpha.sin());
        #[rustfmt::skip]
        let a_i = Matrix4::new(
            ct, -st * ca, st * sa, a * ct,
            st, ct * ca, -ct * sa, a * st,
            0.0, sa, ca, *d,
            0.0, 0.0, 0.0, 1.0,
        );
        t *= a_i;
    }
    t
}

/// A decimal angle as an exporter writes it: any value, or a multiple of pi/12 off by less than 1e-9.
fn angle_text() -> impl Strategy<Value = String> {
    prop_oneof![
        (-3.2f64..3.2).prop_map(|x| format!("{x:?}")),
        (-12i32..=12, -1e-9f64..1e-9)
            .prop_map(|(k, e)| format!("{:?}", f64::from(k) * std::f64::consts::PI / 12.0 + e)),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]
    #[test]
    fn random_decimal_tables_match_the_numbers_as_written(
        rows in prop::collection::vec((-1.0f64..1.0, angle_text(), -1.0f64..1.0, angle_text()), 1..5),
        q in prop::collection::vec(-3.2f64..3.2, 5),
    ) {
        let mut file = String::new();
        let mut numbers = Vec::new();
        for (a, alpha, d, offset) in &rows {
            file.push_str(&format!("[[joint]]\ntype = \"revolute\"\na = {a:?}\nalpha = {alpha}\nd = {d:?}\noffset = {offset}\n"));
            numbers.push((*a, alpha.parse::<f64>().unwrap(), *d, offset.parse::<f64>().unwrap()));
        }
        let robot = parse_robot(&file, "random.toml").unwrap();
        let q = &q[..rows.len()];
        let closed = eval_fk(&robot, q);
        let reference = dh_product(&numbers, q);
        // a snapped angle moves by at most 1e-9 here
        prop_assert!((closed - reference).abs().max() < 1e-7, "{file}\n{closed}\n{reference}");
        let kept = parse_robot_with(&file, "random.toml", &LoadOptions { angles_as_written: true, ..LoadOptions::default() }).unwrap();
        prop_assert!((eval_fk(&kept, q) - reference).abs().max() < 1e-12);
        let numeric = kingen::numeric::fk(&robot.numeric(&|_| None).unwrap(), q);
        prop_assert!((closed.fixed_view::<3, 4>(0, 0) - numeric.fixed_view::<3, 4>(0, 0)).abs().max() < 1e-12);
    }
}

kingen_macros::robot! {
    /// The Robotics Toolbox's PUMA as it exports it, inline: the twists are decimals of pi.
    mod rtb_puma {
        joints: [
            //         a       alpha                 d        theta
            revolute(  0,      1.5707963267948966,   0,       0),
            revolute(  0.4318, 0,                    0,       0),
            revolute(  0.0203, -1.5707963267948966,  0.15005, 0),
            revolute(  0,      1.5707963267948966,   0.4318,  0),
            revolute(  0,      -1.5707963267948966,  0,       0),
            revolute(  0,      0,                    0,       0),
        ],
        functions: [fk],
    }
}

#[test]
fn the_macro_reads_exported_decimals_too() {
    let written: Vec<(f64, f64, f64, f64)> = vec![
        (0.0, std::f64::consts::FRAC_PI_2, 0.0, 0.0),
        (0.4318, 0.0, 0.0, 0.0),
        (0.0203, -std::f64::consts::FRAC_PI_2, 0.15005, 0.0),
        (0.0, std::f64::consts::FRAC_PI_2, 0.4318, 0.0),
        (0.0, -std::f64::consts::FRAC_PI_2, 0.0, 0.0),
        (0.0, 0.0, 0.0, 0.0),
    ];
    let q = [0.3, -0.7, 1.1, 0.2, -1.3, 2.0];
    let t = rtb_puma::fk(&q);
    let r = dh_product(&written, &q);
    for i in 0..3 {
        for j in 0..4 {
            assert!((t[i][j] - r[(i, j)]).abs() < 1e-12, "entry {i},{j}");
        }
    }
}
