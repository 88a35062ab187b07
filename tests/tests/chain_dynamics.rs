//! Chains with inertial data (`[[body]]` tables): the built-in `puma560-dyn` written as a chain has exactly the
//! `M`, `C` and `G` of its DH table; on seeded random chains with random bodies, Lagrange equals Newton–Euler
//! exactly and both equal the numeric RNEA/CRBA within 1e-9; `kingen dynamics`, `eval` (closed forms and
//! `--numeric`), `rust` and `notes` answer for a chain file with bodies, and the macro's dynamics functions of a
//! `file:` chain robot equal the numeric path; malformed `[[body]]` tables give one located line.

use kingen::dynamics::{lagrange, newton_euler, qd, qdd, with_symbolic_inertia, Lagrange, Quantity};
use kingen::numeric::{coriolis_torques, gravity_torques, mass_matrix, rnea, NumRobot};
use kingen::robot::{builtin, load, parse_robot, Robot};
use kingen::sym::{parse, Name, TrigPoly};
use kingen_tests::run_kingen;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::collections::BTreeMap;
use std::fmt::Write;

const TOLERANCE: f64 = 1e-9;

fn data(name: &str) -> String {
    format!("{}/data/{name}", env!("CARGO_MANIFEST_DIR"))
}

fn puma_chain() -> Robot {
    load(&data("puma560_dyn_chain.toml")).unwrap()
}

/// Lagrange and Newton–Euler agree exactly on every quantity; the Lagrangian equations are returned.
fn agreeing_equations(robot: &Robot) -> Lagrange {
    let eom = lagrange(robot).unwrap();
    let expected = eom.entries(&Quantity::ALL);
    let ne = newton_euler(robot, &Quantity::ALL).unwrap().expand();
    assert_eq!(ne.len(), expected.len());
    for ((n1, by_lagrange), (n2, by_ne)) in expected.iter().zip(&ne) {
        assert_eq!(n1, n2);
        assert!(by_lagrange == by_ne, "{}: {n1}: Lagrange - Newton-Euler = {}", robot.name, by_lagrange - by_ne);
    }
    eom
}

#[test]
fn the_puma_as_a_chain_has_the_dynamics_of_its_dh_table() {
    let (chain, dh) = (puma_chain(), builtin("puma560-dyn").unwrap());
    assert!(chain.chain.is_some() && chain.joints.is_empty() && chain.chain_inertial.len() == 6);
    let by_chain = agreeing_equations(&chain);
    let by_dh = lagrange(&dh).unwrap();
    for (i, (a, b)) in by_chain.mass.iter().zip(&by_dh.mass).enumerate() {
        for (j, (x, y)) in a.iter().zip(b).enumerate() {
            assert!(x == y, "M{}{}: chain - DH = {}", i + 1, j + 1, x - y);
        }
    }
    for (i, (x, y)) in by_chain.coriolis.iter().zip(&by_dh.coriolis).enumerate() {
        assert!(x == y, "C{}: chain - DH = {}", i + 1, x - y);
    }
    for (i, (x, y)) in by_chain.gravity.iter().zip(&by_dh.gravity).enumerate() {
        assert!(x == y, "G{}: chain - DH = {}", i + 1, x - y);
    }
}

#[test]
fn a_body_in_the_wrong_frame_is_caught() {
    // The same data left in the DH link frames (not carried into the chain's frames) gives other dynamics.
    let text = std::fs::read_to_string(data("puma560_dyn_chain.toml")).unwrap();
    let wrong = text.replace("com = [0.068, 0.006, 0.2275]", "com = [-0.3638, 0.006, 0.2275]");
    assert_ne!(wrong, text);
    let robot = parse_robot(&wrong, "wrong.toml").unwrap();
    let dh = builtin("puma560-dyn").unwrap();
    let (g_wrong, g_dh) = (lagrange(&robot).unwrap().gravity, lagrange(&dh).unwrap().gravity);
    assert_ne!(g_wrong, g_dh);
}

/// A decimal with two or three digits in `lo..hi` (hundredths or thousandths), written exactly.
fn decimal(rng: &mut ChaCha8Rng, lo: f64, hi: f64, digits: u32) -> String {
    let scale = 10f64.powi(digits as i32);
    let k = rng.gen_range((lo * scale) as i64..=(hi * scale) as i64);
    format!("{}", k as f64 / scale)
}

/// A random chain robot file of `n` joints: joints about or along random axes (some with a `+ pi/2` offset),
/// random fixed motions between them (right angles, pi/3, decimal lengths), a fixed motion after the last joint,
/// random bodies (every joint's, or only some with `joint = k`), sometimes a gravity of its own.
fn random_chain_file(rng: &mut ChaCha8Rng, n: usize, numbered: bool) -> String {
    let mut chain = Vec::new();
    for i in 1..=n {
        for _ in 0..rng.gen_range(0..=2) {
            let fixed = match rng.gen_range(0..6) {
                0 => "Rx(pi/2)".to_string(),
                1 => "Ry(-pi/2)".to_string(),
                2 => "Rz(pi/3)".to_string(),
                axis => format!("T{}({})", ["x", "y", "z"][axis - 3], decimal(rng, -0.5, 0.5, 2)),
            };
            chain.push(fixed);
        }
        let axis = ["x", "y", "z"][rng.gen_range(0..3)];
        let joint = match rng.gen_range(0..6) {
            0 => format!("T{axis}(q{i})"),
            1 => format!("R{axis}(q{i} + pi/2)"),
            _ => format!("R{axis}(q{i})"),
        };
        chain.push(joint);
    }
    chain.push(format!("Tz({})", decimal(rng, 0.05, 0.3, 2)));
    let mut text = format!("name = \"random-chain\"\nchain = \"{}\"\n", chain.join(" "));
    if rng.gen_bool(0.3) {
        text.push_str("gravity = [0, -9.81, 1.5]\n");
    }
    for i in 1..=n {
        if numbered && rng.gen_bool(0.4) && i != n {
            continue; // a massless body
        }
        text.push_str("\n[[body]]\n");
        if numbered {
            let _ = writeln!(text, "joint = {i}");
        }
        let com: Vec<String> = (0..3).map(|_| decimal(rng, -0.3, 0.3, 2)).collect();
        let diagonal: Vec<String> = (0..3).map(|_| decimal(rng, 0.01, 0.2, 3)).collect();
        let products: Vec<String> = (0..3).map(|_| decimal(rng, -0.01, 0.01, 3)).collect();
        let _ = writeln!(text, "mass = {}", decimal(rng, 0.2, 3.0, 2));
        let _ = writeln!(text, "com = [{}]", com.join(", "));
        let _ = writeln!(text, "inertia = [{}, {}]", diagonal.join(", "), products.join(", "));
    }
    text
}

/// Random values for the parameters of `robot` (none for a numeric one).
fn random_values(rng: &mut ChaCha8Rng, robot: &Robot) -> BTreeMap<Name, f64> {
    robot.parameters().into_iter().map(|n| (n, rng.gen_range(0.1..1.0))).collect()
}

/// `M` row by row, `C qd`, `G`, `tau` by the numeric CRBA and RNEA.
fn numeric_reference(num: &NumRobot, q: &[f64], rates: &[f64], accelerations: &[f64]) -> Vec<f64> {
    let n = q.len();
    let m = mass_matrix(num, q);
    let mut out: Vec<f64> = (0..n * n).map(|k| m[(k / n, k % n)]).collect();
    out.extend(coriolis_torques(num, q, rates).iter());
    out.extend(gravity_torques(num, q).iter());
    out.extend(rnea(num, q, rates, accelerations).iter());
    out
}

/// The closed forms (Lagrange's, and Newton–Euler's program) equal the numeric reference on `points` random
/// configurations, rates and accelerations; returns the largest difference.
fn closed_forms_match_numeric(robot: &Robot, eom: &Lagrange, points: usize, seed: u64) -> f64 {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let n = robot.dof();
    let closed = eom.entries(&Quantity::ALL);
    let program = newton_euler(robot, &Quantity::ALL).unwrap().program();
    let mut worst = 0.0f64;
    for _ in 0..points {
        let mut values = random_values(&mut rng, robot);
        let num = robot.numeric(&|n| values.get(&n).copied()).unwrap();
        let mut draw = |f: fn(usize) -> Name, v: &mut BTreeMap<Name, f64>| -> Vec<f64> {
            (1..=n).map(|i| *v.entry(f(i)).or_insert(rng.gen_range(-3.2..3.2))).collect()
        };
        let (q, rates, accelerations) = (draw(Name::joint, &mut values), draw(qd, &mut values), draw(qdd, &mut values));
        let want = numeric_reference(&num, &q, &rates, &accelerations);
        let lookup = |n: Name| values.get(&n).copied();
        let by_ne = program.eval(&lookup).unwrap();
        for (k, (name, p)) in closed.iter().enumerate() {
            for (how, x) in [("lagrange", p.eval(&lookup).unwrap()), ("newton-euler", by_ne[k])] {
                let d = (x - want[k]).abs();
                assert!(d < TOLERANCE, "{}: {name} by {how} = {x}, numeric {}, at q = {q:?}", robot.name, want[k]);
                worst = worst.max(d);
            }
        }
    }
    worst
}

#[test]
fn random_chains_with_random_bodies_lagrange_newton_euler_and_numeric_agree() {
    let mut rng = ChaCha8Rng::seed_from_u64(12);
    for (k, (n, numbered)) in [(2, false), (3, false), (3, true), (4, false), (4, true)].into_iter().enumerate() {
        let text = random_chain_file(&mut rng, n, numbered);
        let robot = parse_robot(&text, "random-chain.toml").unwrap_or_else(|e| panic!("{e}\n{text}"));
        assert_eq!((robot.dof(), robot.chain_inertial.len()), (n, n));
        assert!(numbered || robot.chain_inertial.iter().all(Option::is_some), "a body per joint");
        let eom = agreeing_equations(&robot);
        let worst = closed_forms_match_numeric(&robot, &eom, 200, 40 + k as u64);
        eprintln!("random chain {k} ({n} joints): max |closed form - numeric| = {worst:e}\n{text}");
    }
}

#[test]
fn a_random_chain_with_symbolic_bodies_agrees_exactly_and_numerically() {
    let mut rng = ChaCha8Rng::seed_from_u64(13);
    let robot = with_symbolic_inertia(&parse_robot(&random_chain_file(&mut rng, 3, false), "r.toml").unwrap());
    assert!(robot.parameters().iter().any(|p| p.as_str() == "Ixy2"));
    let eom = agreeing_equations(&robot);
    closed_forms_match_numeric(&robot, &eom, 50, 14);
}

#[test]
fn the_numeric_chain_carries_its_bodies() {
    let (chain, dh) = (puma_chain(), builtin("puma560-dyn").unwrap());
    let (chain, dh) = (chain.numeric(&|_| None).unwrap(), dh.numeric(&|_| None).unwrap());
    assert!(chain.chain.is_some());
    assert!((chain.joints[1].mass - 17.4).abs() < 1e-15 && (chain.joints[1].com.x - 0.068).abs() < 1e-15);
    let mut rng = ChaCha8Rng::seed_from_u64(15);
    for _ in 0..1000 {
        let mut v = || (0..6).map(|_| rng.gen_range(-3.2..3.2)).collect::<Vec<f64>>();
        let (q, rates, accelerations) = (v(), v(), v());
        let (a, b) =
            (numeric_reference(&chain, &q, &rates, &accelerations), numeric_reference(&dh, &q, &rates, &accelerations));
        for (x, y) in a.iter().zip(&b) {
            assert!((x - y).abs() < TOLERANCE, "chain {x} vs DH {y} at q = {q:?}");
        }
    }
}

/// `NAME = EXPR` lines of `kingen dynamics` text, read back by the algebra.
fn read_back(out: &str) -> BTreeMap<String, TrigPoly> {
    out.lines()
        .filter_map(|l| l.split_once(" = "))
        .map(|(name, e)| (name.to_string(), parse(e).unwrap().to_trig().unwrap()))
        .collect()
}

#[test]
fn kingen_dynamics_of_a_chain_file_prints_the_dh_tables_equations() {
    let file = data("puma560_dyn_chain.toml");
    // the friction's Coulomb steps are no polynomial to read back: the rigid-body terms are compared here
    let (code, out, err) = run_kingen(&["dynamics", &file, "--what", "mass,coriolis,gravity"]);
    assert_eq!(code, Some(0), "{err}");
    let printed = read_back(&out);
    let expected = lagrange(&builtin("puma560-dyn").unwrap()).unwrap().entries(&[
        Quantity::Mass,
        Quantity::Coriolis,
        Quantity::Gravity,
    ]);
    assert_eq!(printed.len(), expected.len());
    for (name, p) in &expected {
        assert!(printed.get(name) == Some(p), "{name} as printed differs from the DH table's");
    }
    let (code, out, err) = run_kingen(&["dynamics", &file, "--method", "newton-euler", "--stats"]);
    assert_eq!(code, Some(0), "{err}");
    assert_eq!(out.lines().filter(|l| l.starts_with("tau")).count(), 6);
}

fn vector(v: &serde_json::Value) -> Vec<f64> {
    v.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect()
}

#[test]
fn kingen_eval_of_a_chain_file_gives_the_numeric_dynamics_of_the_dh_table() {
    let file = data("puma560_dyn_chain.toml");
    let dh = builtin("puma560-dyn").unwrap().numeric(&|_| None).unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(16);
    for numeric in [false, true] {
        for _ in 0..3 {
            let mut v = || (0..6).map(|_| rng.gen_range(-3.2..3.2)).collect::<Vec<f64>>();
            let (q, rates, accelerations) = (v(), v(), v());
            let join = |v: &[f64]| v.iter().map(f64::to_string).collect::<Vec<_>>().join(",");
            let (jq, jqd, jqdd) = (join(&q), join(&rates), join(&accelerations));
            let mut args = vec!["eval", &file, "--q", &jq, "--qd", &jqd, "--qdd", &jqdd];
            if numeric {
                args.push("--numeric");
            }
            let (code, out, err) = run_kingen(&args);
            assert_eq!(code, Some(0), "{err}");
            let json: serde_json::Value = serde_json::from_str(&out).unwrap();
            let mut got: Vec<f64> = json["mass"].as_array().unwrap().iter().flat_map(vector).collect();
            for key in ["coriolis", "gravity", "torque"] {
                got.extend(vector(&json[key]));
            }
            let want = numeric_reference(&dh, &q, &rates, &accelerations);
            assert_eq!(got.len(), want.len());
            for (k, (x, y)) in got.iter().zip(&want).enumerate() {
                assert!((x - y).abs() < TOLERANCE, "entry {k} (--numeric {numeric}): {x} vs {y}");
            }
        }
    }
}

#[test]
fn kingen_rust_and_notes_of_a_chain_file_have_the_dynamics() {
    let file = data("puma560_dyn_chain.toml");
    let functions = "fk,mass_matrix,gravity,coriolis,inverse_dynamics";
    let (code, out, err) = run_kingen(&["rust", &file, "--what", functions]);
    assert_eq!(code, Some(0), "{err}");
    for f in ["pub fn mass_matrix(q: &[f64; 6])", "pub fn gravity(", "pub fn coriolis(", "pub fn inverse_dynamics("] {
        assert!(out.contains(f), "{f} in the module");
    }
    let dir = std::env::temp_dir().join(format!("kingen-chain-dynamics-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let tex = dir.join("notes.tex");
    let (code, _, err) = run_kingen(&["notes", &file, "-o", tex.to_str().unwrap()]);
    assert_eq!(code, Some(0), "{err}");
    let notes = std::fs::read_to_string(&tex).unwrap();
    assert!(notes.contains("\\section{Equations of motion}"), "the notes have the dynamics section");
    for entry in ["M_{11}", "M_{66}", "G_{2}"] {
        assert!(notes.contains(entry), "{entry} in the notes");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

kingen_macros::robot! {
    /// The PUMA 560 chain file's dynamics, generated at compile time.
    mod puma_chain {
        file: "data/puma560_dyn_chain.toml",
        functions: [mass_matrix, gravity, coriolis, inverse_dynamics],
    }
}

#[test]
fn the_macros_dynamics_of_a_chain_file_equal_the_numeric_dh_table() {
    let dh = builtin("puma560-dyn").unwrap().numeric(&|_| None).unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(17);
    for _ in 0..1000 {
        let mut v = || std::array::from_fn::<f64, 6, _>(|_| rng.gen_range(-3.2..3.2));
        let (q, rates, accelerations) = (v(), v(), v());
        let mut got: Vec<f64> = puma_chain::mass_matrix(&q).iter().flatten().copied().collect();
        got.extend(puma_chain::coriolis(&q, &rates));
        got.extend(puma_chain::gravity(&q));
        got.extend(puma_chain::inverse_dynamics(&q, &rates, &accelerations));
        let want = numeric_reference(&dh, &q, &rates, &accelerations);
        for (k, (x, y)) in got.iter().zip(&want).enumerate() {
            assert!((x - y).abs() < TOLERANCE, "entry {k}: generated {x} vs numeric {y} at q = {q:?}");
        }
    }
}

#[test]
fn malformed_bodies_give_one_located_line() {
    let chain = "chain = \"Rz(q1) Tx(0.5) Rz(q2) Tx(0.4)\"\n";
    let cases = [
        (format!("{chain}\n[[body]]\nmass = 2\n"), 3, "1 [[body]] table for a chain of 2 joints"),
        (format!("{chain}[[body]]\n[[body]]\n[[body]]\n"), 4, "3 [[body]] tables for a chain of 2 joints"),
        (format!("{chain}\n[[body]]\njoint = 3\nmass = 2\n"), 4, "body `joint = 3`: expected a joint number, 1 to 2"),
        (format!("{chain}\n[[body]]\njoint = 0\nmass = 2\n"), 4, "1 to 2"),
        (format!("{chain}\n[[body]]\njoint = \"two\"\nmass = 2\n"), 4, "expected a joint number"),
        (format!("{chain}\n[[body]]\njoint = 2\ncom = [1, 0, 0]\n"), 3, "`com` or `inertia` given without `mass`"),
        (
            format!("{chain}\n[[body]]\njoint = 2\nmass = 1\n\n[[body]]\nmass = 2\n"),
            7,
            "give it in every [[body]] or in none",
        ),
        (
            format!("{chain}\n[[body]]\njoint = 2\nmass = 1\n\n[[body]]\njoint = 2\nmass = 2\n"),
            8,
            "joint 2 has a [[body]] already",
        ),
        (format!("{chain}\n[[body]]\njoint = 1\n\n[[body]]\njoint = 1\n"), 7, "joint 1 has a [[body]] already"),
        ("[[joint]]\ntype = \"revolute\"\n\n[[body]]\nmass = 2\n".into(), 4, "[[body]] tables go with a `chain`"),
        (format!("{chain}\n[[body]]\nmass = 1\nmasss = 3\n\n[[body]]\n"), 5, "unknown field `masss`"),
        (format!("{chain}\n[[body]]\nmass = 1\ncom = [1, 2]\n\n[[body]]\n"), 5, "body 1, field `com`: expected 3"),
        (format!("{chain}\n[[body]]\nmass = \"m +\"\n\n[[body]]\n"), 4, "body 1, field `mass`: cannot read"),
    ];
    for (text, line, want) in cases {
        let e = parse_robot(&text, "arm.toml").unwrap_err();
        assert_eq!(e.line, Some(line), "{e}\n{text}");
        assert!(e.message.contains(want) && !e.to_string().contains('\n'), "{e}");
    }
    // through the command line: exit 2, one line naming the file and the line
    let dir = std::env::temp_dir().join(format!("kingen-chain-bodies-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("arm.toml");
    std::fs::write(&path, format!("{chain}\n[[body]]\njoint = 5\nmass = 2\n")).unwrap();
    for command in ["dynamics", "eval"] {
        let mut args = vec![command, path.to_str().unwrap()];
        if command == "eval" {
            args.extend(["--q", "0,0"]);
        }
        let (code, out, err) = run_kingen(&args);
        assert_eq!(code, Some(2), "{command}: {out}");
        assert_eq!(err.trim().lines().count(), 1, "{err}");
        assert!(err.contains("arm.toml:4:9: body `joint = 5`"), "{err}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn empty_and_numbered_bodies_are_massless_links() {
    // one body per joint, the first empty; or only joint 2's, numbered: the same robot
    let chain = "chain = \"Rz(q1) Tx(0.5) Ry(q2) Tx(0.4)\"\n";
    let body = "mass = 1.5\ncom = [0.2, 0, 0]\ninertia = [0.01, 0.02, 0.02, 0, 0, 0]\n";
    let listed = parse_robot(&format!("{chain}[[body]]\n[[body]]\n{body}"), "a.toml").unwrap();
    let numbered = parse_robot(&format!("{chain}[[body]]\njoint = 2\n{body}"), "b.toml").unwrap();
    assert_eq!(listed.chain_inertial, numbered.chain_inertial);
    assert!(listed.inertial(0).is_none() && listed.inertial(1).is_some());
    let (a, b) = (lagrange(&listed).unwrap(), lagrange(&numbered).unwrap());
    assert_eq!(a.mass, b.mass);
    // link 2 alone, turning about y: its COM 0.2 along x' = (c2, 0, -s2) is at height -0.2 s2, so
    // V = -m g 0.2 s2 and G2 = dV/dq2 = -1.5 * 9.81 * 0.2 c2; about its axis M22 = Iyy + m 0.2^2
    let poly = |s: &str| parse(s).unwrap().to_trig().unwrap();
    assert_eq!(a.gravity, vec![TrigPoly::zero(), poly("-2.943*c2")]);
    assert_eq!(a.mass[1][1], poly("0.02 + 1.5*0.2^2"));
}
