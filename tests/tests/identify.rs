//! Identification (#17): the regressor over the standard parameters, the base parameters, and least squares from
//! data. Every claim is checked against an independent derivation: the COM-based Newton–Euler of
//! `kingen::dynamics` (exactly, in the algebra) or the numeric RNEA of `kingen::numeric`.

use kingen::dynamics::drive_parameters::{drive_parameters, rate_step_of, DRIVE_KINDS};
use kingen::dynamics::standard_parameters::{standard_parameters, PER_BODY};
use kingen::dynamics::{newton_euler, Quantity};
use kingen::identify::{identify, least_squares, stack, Identification, Sample, RANK_TOLERANCE};
use kingen::numeric::rnea;
use kingen::robot::{builtin, parse_robot, Robot};
use kingen::sym::{parse, Name, TrigPoly};
use kingen_tests::run_kingen;
use nalgebra::DMatrix;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

fn t(s: &str) -> TrigPoly {
    parse(s).unwrap().to_trig().unwrap()
}

/// The torques of the COM-based Newton–Euler, expanded over single joint angles.
fn torques(robot: &Robot) -> Vec<TrigPoly> {
    newton_euler(robot, &[Quantity::Torque]).unwrap().expand().into_iter().map(|(_, p)| p.expand_runs()).collect()
}

/// `sum_j columns[j] * values[j]`, row by row.
fn times(columns: &[&Vec<TrigPoly>], values: &[TrigPoly]) -> Vec<TrigPoly> {
    let n = columns[0].len();
    (0..n).map(|i| columns.iter().zip(values).fold(TrigPoly::zero(), |acc, (c, v)| &acc + &(&c[i] * v))).collect()
}

/// `Y pi == tau` and `Y_b pi_b == tau`, both exactly, with `pi` converted from the robot's COM-based data.
fn check_exact(robot: &Robot) -> Identification {
    let id = identify(robot).unwrap();
    let pi: Vec<TrigPoly> = standard_parameters(robot).unwrap().into_iter().flatten().collect();
    let tau = torques(robot);
    let all: Vec<&Vec<TrigPoly>> = id.columns.iter().collect();
    assert_eq!(times(&all, &pi), tau, "{}: Y pi == tau", robot.name);
    let base_columns: Vec<&Vec<TrigPoly>> = id.base.columns().iter().map(|j| &id.columns[*j]).collect();
    let pi_b: Vec<TrigPoly> =
        id.base.values(&pi).into_iter().map(|f| f.as_poly().expect("polynomial coefficients").clone()).collect();
    assert_eq!(times(&base_columns, &pi_b), tau, "{}: Y_b pi_b == tau", robot.name);
    id
}

#[test]
fn the_regressor_and_the_base_regressor_give_the_torques_exactly_for_every_built_in_arm_with_inertia() {
    let mut checked = Vec::new();
    for name in kingen::robot::builtin_names() {
        let robot = builtin(name).unwrap().rigid();
        if kingen::dynamics::has_inertia(&robot) {
            check_exact(&robot);
            checked.push(name);
        }
    }
    assert_eq!(checked, ["planar2r-dyn", "puma560-dyn"]);
}

fn panda() -> Robot {
    let path = format!("{}/data/panda_dyn.toml", env!("CARGO_MANIFEST_DIR"));
    parse_robot(&std::fs::read_to_string(&path).unwrap(), &path).unwrap()
}

/// The Panda's exact check: its full torques expanded, about 2 s at the test profile.
#[test]
fn the_panda_regressor_gives_the_torques_exactly() {
    check_exact(&panda());
}

/// An arm with twists and offsets at pi/4, pi/3, pi/6 and 3 pi/4: exact (`Y_b pi_b == tau` in the algebra), as
/// many base parameters as the numeric rank, and every combination a polynomial: `cos(pi/4)^2 = 1/2`, `sin(pi/6) =
/// 1/2` and the like leave no denominator (with `cos` and `sin` of those angles as independent atoms the
/// elimination left fractions in them and took about two minutes).
#[test]
fn an_arm_with_twists_at_multiples_of_pi_over_12_has_exact_base_parameters_without_fractions() {
    let path = format!("{}/data/special_angles.toml", env!("CARGO_MANIFEST_DIR"));
    let robot = parse_robot(&std::fs::read_to_string(&path).unwrap(), &path).unwrap();
    let id = check_exact(&robot);
    assert_eq!(numeric_rank(&id, 3, &|_| None), id.base.base.len());
    let symbols: Vec<TrigPoly> = id.base.parameters.iter().map(|n| TrigPoly::sym(*n)).collect();
    for (b, v) in id.base.base.iter().zip(id.base.values(&symbols)) {
        assert!(v.as_poly().is_some(), "{}: {}", b.name, v.to_expr());
    }
}

/// Generic constant twists and offsets (0.3 rad, pi/12, 0.3 + pi/4, a 17-digit decimal): their `cos` and `sin` stay
/// atoms and the combinations are fractions in them. They are found (the elimination used to grow past its
/// budget after minutes: `1 - cos^2` and `sin^2` were not seen as one), as many as the numeric rank, and
/// `Y_b pi_b == Y pi` at random samples; the sines common to a fraction's parts are cancelled.
#[test]
fn an_arm_with_generic_constant_twists_has_its_base_parameters() {
    let path = format!("{}/data/twisted.toml", env!("CARGO_MANIFEST_DIR"));
    let robot = parse_robot(&std::fs::read_to_string(&path).unwrap(), &path).unwrap();
    let id = identify(&robot).unwrap();
    assert_eq!(numeric_rank(&id, 3, &|_| None), id.base.base.len());
    let pi: Vec<TrigPoly> = standard_parameters(&robot).unwrap().into_iter().flatten().collect();
    let value = |p: &TrigPoly| p.eval(&|_| None).unwrap();
    let pi_b: Vec<f64> = id.base.values(&pi).iter().map(|f| f.eval(&|_| None).unwrap()).collect();
    let program = id.regressor.program(None);
    let (w, _) = stack(&program, id.columns.len(), &random_samples(3, 50, 11), &|_| None).unwrap();
    let full = &w * nalgebra::DVector::from_vec(pi.iter().map(value).collect());
    let mut base = nalgebra::DVector::zeros(w.nrows());
    for (k, j) in id.base.columns().into_iter().enumerate() {
        base += w.column(j) * pi_b[k];
    }
    assert!((&full - &base).norm() <= 1e-9 * (1.0 + full.norm()), "{} against {}", base, full);
    let (code, out, err) = run_kingen(&["identify", &path]);
    assert_eq!(code, Some(0), "{err}");
    assert!(out.contains("(1/2)*sin(0.3)/cos(0.3)*YY1"), "{out}");
    assert!(!out.contains("1 - cos(0.3)^2"), "{out}");
}

/// Random joint positions, rates and accelerations.
fn random_samples(n: usize, count: usize, seed: u64) -> Vec<Sample> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut v = |k: f64| (0..n).map(|_| rng.gen_range(-k..k)).collect::<Vec<f64>>();
    (0..count).map(|_| Sample { q: v(3.1), qd: v(2.0), qdd: v(4.0), tau: vec![0.0; n] }).collect()
}

/// The numeric rank of the full regressor stacked over 200 random samples: singular values above
/// [`RANK_TOLERANCE`] times the largest (1e-10; the smallest kept one of these arms is above 1e-4 of it, the
/// largest dropped one below 1e-14).
fn numeric_rank(id: &Identification, n: usize, constants: &dyn Fn(Name) -> Option<f64>) -> usize {
    let program = id.regressor.program(None);
    let (w, _) = stack(&program, id.columns.len(), &random_samples(n, 200, 7), constants).unwrap();
    let sv = w.svd(false, false).singular_values;
    let max = sv.max();
    sv.iter().filter(|s| **s > max * RANK_TOLERANCE).count()
}

const PLANAR_CONSTANTS: [(&str, f64); 2] = [("L1", 0.7), ("L2", 0.45)];

fn planar_constant(n: Name) -> Option<f64> {
    match n.as_str() {
        "g" => Some(9.81),
        s => PLANAR_CONSTANTS.iter().find(|(k, _)| *k == s).map(|(_, v)| *v),
    }
}

#[test]
fn the_number_of_base_parameters_is_the_numeric_rank_of_the_stacked_regressor() {
    let puma = identify(&builtin("puma560-dyn").unwrap().rigid()).unwrap();
    assert_eq!(puma.base.base.len(), 36, "the PUMA 560's 36 base parameters without motors and friction");
    assert_eq!(numeric_rank(&puma, 6, &|_| None), 36);
    let planar = identify(&builtin("planar2r-dyn").unwrap()).unwrap();
    assert_eq!(numeric_rank(&planar, 2, &planar_constant), planar.base.base.len());
}

/// The Panda, numerically (its exact check is the test above): the count against the numeric rank, and
/// `Y_b pi_b` against the numeric RNEA on random inputs.
#[test]
fn the_panda_base_parameters_are_the_numeric_rank_and_give_the_torques() {
    let robot = panda();
    let id = identify(&robot).unwrap();
    assert_eq!(numeric_rank(&id, 7, &|_| None), id.base.base.len());
    let pi: Vec<TrigPoly> = standard_parameters(&robot).unwrap().into_iter().flatten().collect();
    let pi_b: Vec<f64> = id.base.values(&pi).iter().map(|f| f.as_constant().unwrap().to_f64()).collect();
    let program = id.regressor.program(Some(&id.base.columns()));
    let samples = random_samples(7, 50, 5);
    let (w, _) = stack(&program, pi_b.len(), &samples, &|_| None).unwrap();
    let num = robot.numeric(&|_| None).unwrap();
    for (s, sample) in samples.iter().enumerate() {
        let tau = rnea(&num, &sample.q, &sample.qd, &sample.qdd);
        for i in 0..7 {
            let predicted: f64 = (0..pi_b.len()).map(|j| w[(s * 7 + i, j)] * pi_b[j]).sum();
            assert!(
                (predicted - tau[i]).abs() <= 1e-9 * tau[i].abs().max(1.0),
                "tau{}: {predicted} vs {}",
                i + 1,
                tau[i]
            );
        }
    }
}

/// A planar 2R in Khalil and Dombre's frames (modified DH: frame i on joint i, link lengths L1 then L2), in the
/// vertical plane (gravity along -y) or in the horizontal one (gravity along the joint axes).
fn khalil_planar_2r(gravity: &str) -> Robot {
    let text = format!(
        "name = \"planar2r-khalil\"\ndescription = \"planar 2R, modified DH\"\nconvention = \"modified\"\n\
         gravity = {gravity}\n\
         [[joint]]\ntype = \"revolute\"\nmass = 1\ncom = [0, 0, 0]\ninertia = [0, 0, 1, 0, 0, 0]\n\
         [[joint]]\ntype = \"revolute\"\na = \"L1\"\nmass = 1\ncom = [0, 0, 0]\ninertia = [0, 0, 1, 0, 0, 0]\n"
    );
    parse_robot(&text, "planar2r-khalil").unwrap()
}

/// `(name, combination)` of every base parameter, combinations as exact polynomials in the standard
/// parameters' symbols.
fn combinations(id: &Identification) -> Vec<(String, TrigPoly)> {
    let symbols: Vec<TrigPoly> = id.base.parameters.iter().map(|n| TrigPoly::sym(*n)).collect();
    id.base
        .base
        .iter()
        .zip(id.base.values(&symbols))
        .map(|(b, v)| (b.name.clone(), v.as_poly().unwrap().clone()))
        .collect()
}

/// The textbook result: W. Khalil and E. Dombre, *Modeling, Identification and Control of Robots* (Hermes Penton,
/// 2002), ch. 9 "base inertial parameters", and M. Gautier and W. Khalil, "Direct calculation of minimum set of
/// inertial parameters of serial robots", IEEE Trans. Robotics and Automation 6(3), 1990: for a revolute joint j
/// with parallel axes the grouping relations `ZZR_{j-1} = ZZ_{j-1} + d_j^2 M_j` and `MXR_{j-1} = MX_{j-1} +
/// d_j M_j` (here `d_2 = L1`) fold the mass of link 2 into link 1; `M1` does not act (link 1's frame is on its
/// axis), neither do `XX YY XY XZ YZ MZ` of a planar arm. With gravity in the plane the six base parameters are
/// `ZZ1R, MX1R, MY1, ZZ2, MX2, MY2`; in the horizontal plane `MX1R` and `MY1` act only through gravity and drop,
/// leaving `ZZ1R, ZZ2, MX2, MY2` (the relations written by hand from the rules above, not copied from a table).
#[test]
fn the_planar_2r_base_parameters_are_the_textbook_ones_with_and_without_gravity() {
    let vertical = identify(&khalil_planar_2r("[0, \"-g\", 0]")).unwrap();
    let want = [
        ("ZZ1R", "ZZ1 + L1^2*M2"),
        ("MX1R", "MX1 + L1*M2"),
        ("MY1", "MY1"),
        ("ZZ2", "ZZ2"),
        ("MX2", "MX2"),
        ("MY2", "MY2"),
    ];
    let want: Vec<(String, TrigPoly)> = want.iter().map(|(n, c)| (n.to_string(), t(c))).collect();
    assert_eq!(combinations(&vertical), want);
    let horizontal = identify(&khalil_planar_2r("[0, 0, \"-g\"]")).unwrap();
    let want = [("ZZ1R", "ZZ1 + L1^2*M2"), ("ZZ2", "ZZ2"), ("MX2", "MX2"), ("MY2", "MY2")];
    let want: Vec<(String, TrigPoly)> = want.iter().map(|(n, c)| (n.to_string(), t(c))).collect();
    assert_eq!(combinations(&horizontal), want);
    // and the numeric rank agrees for both
    let constants = |n: Name| (n.as_str() == "L1").then_some(0.7).or((n.as_str() == "g").then_some(9.81));
    assert_eq!(numeric_rank(&vertical, 2, &constants), 6);
    assert_eq!(numeric_rank(&horizontal, 2, &constants), 4);
}

#[test]
fn standard_parameters_convert_back_to_the_robot_files_data() {
    let robot = builtin("puma560-dyn").unwrap().rigid();
    for (i, s) in standard_parameters(&robot).unwrap().iter().enumerate() {
        let back = kingen::dynamics::standard_parameters::to_inertial(s).unwrap();
        let data = robot.inertial(i).unwrap();
        let same = |a: &kingen::sym::Expr, b: &kingen::sym::Expr| a.to_trig().unwrap() == b.to_trig().unwrap();
        assert!(same(&back.mass, &data.mass), "joint {}", i + 1);
        if !data.mass.is_zero() {
            assert!((0..3).all(|k| same(&back.com[k], &data.com[k])), "joint {}", i + 1);
        }
        assert!((0..6).all(|k| same(&back.inertia[k], &data.inertia[k])), "joint {}", i + 1);
    }
    assert_eq!(PER_BODY, 10);
}

/// Synthetic measurements of the PUMA 560 by the numeric RNEA (independent of the regressor), optionally with
/// seeded Gaussian-like noise of relative size `noise` on every torque.
fn puma_measurements(count: usize, noise: f64, seed: u64) -> Vec<Sample> {
    measurements(&builtin("puma560-dyn").unwrap().rigid(), count, noise, seed)
}

/// Synthetic measurements of `robot` (its drives included) by the numeric RNEA.
fn measurements(robot: &Robot, count: usize, noise: f64, seed: u64) -> Vec<Sample> {
    let robot = robot.numeric(&|_| None).unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(seed + 1);
    random_samples(robot.dof(), count, seed)
        .into_iter()
        .map(|mut s| {
            let tau = rnea(&robot, &s.q, &s.qd, &s.qdd);
            // the sum of four uniforms: bell-shaped, zero mean
            s.tau = tau
                .iter()
                .map(|x| x + noise * x.abs().max(1.0) * (0..4).map(|_| rng.gen_range(-0.5..0.5)).sum::<f64>())
                .collect();
            s
        })
        .collect()
}

/// The PUMA's true base parameters, from its robot file.
fn puma_truth(id: &Identification) -> Vec<f64> {
    let robot = builtin("puma560-dyn").unwrap().rigid();
    let pi: Vec<TrigPoly> = standard_parameters(&robot).unwrap().into_iter().flatten().collect();
    id.base.values(&pi).iter().map(|f| f.as_constant().unwrap().to_f64()).collect()
}

fn estimate(id: &Identification, samples: &[Sample]) -> kingen::identify::Estimate {
    let program = id.regressor.program(Some(&id.base.columns()));
    let (w, tau): (DMatrix<f64>, _) = stack(&program, id.base.base.len(), samples, &|_| None).unwrap();
    least_squares(&w, &tau).unwrap()
}

#[test]
fn least_squares_recovers_the_puma_base_parameters_from_synthetic_torques() {
    let id = identify(&builtin("puma560-dyn").unwrap().rigid()).unwrap();
    let truth = puma_truth(&id);
    let scale = truth.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    // noise-free: exact up to rounding
    let e = estimate(&id, &puma_measurements(300, 0.0, 11));
    for (b, (got, want)) in id.base.base.iter().zip(e.values.iter().zip(&truth)) {
        assert!((got - want).abs() <= 1e-9 * scale.max(1.0), "{}: {got} vs {want}", b.name);
    }
    assert!(e.relative_residual < 1e-12, "{}", e.relative_residual);
    // 1% noise: each estimate within 1% of the largest parameter
    let e = estimate(&id, &puma_measurements(2000, 0.01, 12));
    for (b, (got, want)) in id.base.base.iter().zip(e.values.iter().zip(&truth)) {
        assert!((got - want).abs() <= 0.01 * scale, "{}: {got} vs {want}", b.name);
    }
}

#[test]
fn kingen_identify_prints_the_base_parameters_as_text_latex_and_json() {
    let (code, out, err) = run_kingen(&["identify", "planar2r-dyn"]);
    assert_eq!(code, Some(0), "{err}");
    assert!(out.starts_with("planar2r-dyn: 20 standard parameters, 6 base parameters"), "{out}");
    assert!(out.contains("MX2R = MX2 + L2*M2"), "{out}");
    let (code, out, _) = run_kingen(&["identify", "puma560-dyn", "--rigid", "--format", "json"]);
    assert_eq!(code, Some(0));
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let list = v["base_parameters"].as_array().unwrap();
    assert_eq!(list.len(), 36);
    assert!(list.iter().all(|b| b["name"].is_string() && b["combination"].is_string()));
    let (code, out, _) = run_kingen(&["identify", "puma560-dyn", "--rigid", "--format", "latex"]);
    assert_eq!(code, Some(0));
    assert!(out.contains("\\mathrm{XX}_{2R} &= \\mathrm{XX}_{2} - \\mathrm{YY}_{2}"), "{out}");
    let (code, _, err) = run_kingen(&["identify", "no-such-robot"]);
    assert_eq!(code, Some(2));
    assert!(err.contains("no-such-robot"), "{err}");
}

/// The samples as the CSV `kingen identify --data` reads.
fn csv_of(samples: &[Sample]) -> String {
    let mut csv = String::new();
    let n = samples[0].q.len();
    let names = |p: &str| (1..=n).map(|i| format!("{p}{i}")).collect::<Vec<_>>();
    csv.push_str(&[names("q"), names("qd"), names("qdd"), names("tau")].concat().join(","));
    csv.push('\n');
    for s in samples {
        let row: Vec<String> =
            [&s.q, &s.qd, &s.qdd, &s.tau].iter().flat_map(|v| v.iter().map(|x| format!("{x:e}"))).collect();
        csv.push_str(&row.join(","));
        csv.push('\n');
    }
    csv
}

/// `kingen eval FILE` of the identified robot predicts what the numeric RNEA of `original` gives, on 3 samples.
fn eval_predicts(file: &std::path::Path, original: &Robot) {
    let original = original.numeric(&|_| None).unwrap();
    let join = |v: &[f64]| v.iter().map(f64::to_string).collect::<Vec<_>>().join(",");
    for s in random_samples(6, 3, 99) {
        let (code, out, err) = run_kingen(&[
            "eval",
            file.to_str().unwrap(),
            "--q",
            &join(&s.q),
            "--qd",
            &join(&s.qd),
            "--qdd",
            &join(&s.qdd),
        ]);
        assert_eq!(code, Some(0), "{err}");
        let v: serde_json::Value = serde_json::from_str(&out).unwrap();
        let want = rnea(&original, &s.q, &s.qd, &s.qdd);
        for (i, got) in v["torque"].as_array().unwrap().iter().enumerate() {
            let got = got.as_f64().unwrap();
            assert!((got - want[i]).abs() <= 1e-8 * want[i].abs().max(1.0), "tau{}: {got} vs {}", i + 1, want[i]);
        }
    }
}

#[test]
fn kingen_identify_data_estimates_the_base_parameters_from_a_csv() {
    let path = std::env::temp_dir().join(format!("kingen-identify-{}.csv", std::process::id()));
    std::fs::write(&path, csv_of(&puma_measurements(200, 0.0, 21))).unwrap();
    let (code, out, err) =
        run_kingen(&["identify", "puma560-dyn", "--rigid", "--data", path.to_str().unwrap(), "--format", "json"]);
    assert_eq!(code, Some(0), "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert!(v["condition_number"].as_f64().unwrap() > 1.0);
    assert!(v["relative_residual"].as_f64().unwrap() < 1e-9);
    let id = identify(&builtin("puma560-dyn").unwrap().rigid()).unwrap();
    let truth = puma_truth(&id);
    for (b, want) in v["base_parameters"].as_array().unwrap().iter().zip(&truth) {
        let got = b["value"].as_f64().unwrap();
        assert!((got - want).abs() < 1e-9, "{}: {got} vs {want}", b["name"]);
    }
    // -o: a robot file whose dynamics is the identified model, evaluated by `kingen eval`
    let toml = path.with_extension("toml");
    let (code, _, err) = run_kingen(&[
        "identify",
        "puma560-dyn",
        "--rigid",
        "--data",
        path.to_str().unwrap(),
        "-o",
        toml.to_str().unwrap(),
    ]);
    assert_eq!(code, Some(0), "{err}");
    eval_predicts(&toml, &builtin("puma560-dyn").unwrap().rigid());
    std::fs::remove_file(&toml).ok();
    // a file with a bad header is refused with the line named
    std::fs::write(&path, "q1,q2\n1,2\n").unwrap();
    let (code, _, err) = run_kingen(&["identify", "puma560-dyn", "--rigid", "--data", path.to_str().unwrap()]);
    assert_eq!(code, Some(2));
    assert!(err.contains("line 1: no column"), "{err}");
    std::fs::remove_file(&path).ok();
}

kingen_macros::robot! {
    /// The PUMA 560's identification kernels.
    mod puma_ident {
        file: "../kingen/robots/puma560-dyn.toml",
        functions: [regressor, base_regressor],
        friction: false,
    }
}

/// `|x - y| <= 1e-9 max(1, |y|)`.
fn close(x: f64, y: f64) -> bool {
    (x - y).abs() <= 1e-9 * y.abs().max(1.0)
}

#[test]
fn the_generated_regressor_kernels_match_the_symbolic_program_and_give_the_torques() {
    let id = identify(&builtin("puma560-dyn").unwrap().rigid()).unwrap();
    let full = id.regressor.program(None);
    let base = id.regressor.program(Some(&id.base.columns()));
    let truth = puma_truth(&id);
    let num = builtin("puma560-dyn").unwrap().rigid().numeric(&|_| None).unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    for k in 0..10_000 {
        let mut v = || std::array::from_fn::<f64, 6, _>(|_| rng.gen_range(-3.2..3.2));
        let (q, qd, qdd) = (v(), v(), v());
        let y = puma_ident::regressor(&q, &qd, &qdd);
        let yb = puma_ident::base_regressor(&q, &qd, &qdd);
        // the symbolic programs at every 100th input (the interpreter is slow), the torques at every one
        if k % 100 == 0 {
            let value = |n: Name| {
                let s = n.as_str();
                let at =
                    |p: &str, v: &[f64; 6]| s.strip_prefix(p).and_then(|d| d.parse::<usize>().ok()).map(|i| v[i - 1]);
                at("qdd", &qdd).or_else(|| at("qd", &qd)).or_else(|| at("q", &q))
            };
            let want = full.eval(&value).unwrap();
            let want_b = base.eval(&value).unwrap();
            for i in 0..6 {
                for j in 0..60 {
                    assert!(close(y[i][j], want[i * 60 + j]), "Y[{i}][{j}]");
                }
                for j in 0..id.base.base.len() {
                    assert!(close(yb[i][j], want_b[i * id.base.base.len() + j]), "Y_b[{i}][{j}]");
                }
            }
        }
        let tau = rnea(&num, &q, &qd, &qdd);
        for i in 0..6 {
            let predicted: f64 = yb[i].iter().zip(&truth).map(|(a, b)| a * b).sum();
            assert!(
                (predicted - tau[i]).abs() <= 1e-9 * tau[i].abs().max(1.0),
                "tau{}: {predicted} vs {}",
                i + 1,
                tau[i]
            );
        }
    }
}

#[test]
fn the_excitation_search_lowers_the_condition_number_it_reports() {
    use kingen::identify::{condition_number, excite, ExcitationOptions};
    let id = identify(&builtin("puma560-dyn").unwrap().rigid()).unwrap();
    let program = id.regressor.program(Some(&id.base.columns()));
    let options = ExcitationOptions { iterations: 40, samples: 60, ..ExcitationOptions::default() };
    let (t, first, best) = excite(&program, id.base.base.len(), 6, &options).unwrap();
    assert!(best < first, "{best} vs {first}");
    let again = condition_number(&program, id.base.base.len(), &t.samples(options.samples)).unwrap();
    assert!((again - best).abs() <= 1e-9 * best, "{again} vs {best}");
    // the trajectory is periodic and its rates are the derivative of its positions
    let (a, b) = (t.at(0.3), t.at(0.3 + t.period));
    assert!(a.q.iter().zip(&b.q).all(|(x, y)| (x - y).abs() < 1e-9));
    let h = 1e-6;
    let (p, m) = (t.at(0.3 + h), t.at(0.3 - h));
    for i in 0..6 {
        assert!(((p.q[i] - m.q[i]) / (2.0 * h) - a.qd[i]).abs() < 1e-6);
        assert!(((p.qd[i] - m.qd[i]) / (2.0 * h) - a.qdd[i]).abs() < 1e-5);
    }
    // the printed form (the command's default search is longer: 300 steps of 100 samples)
    let out = kingen::identify::print_excitation("puma560-dyn", &id, 6, &options, kingen::cli::Format::Json).unwrap();
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["condition_number"].as_f64().unwrap(), best);
    assert_eq!(v["a"].as_array().unwrap().len(), 6);
    let (code, _, err) = run_kingen(&["identify", "puma560-dyn", "--rigid", "--excite", "--data", "samples.csv"]);
    assert_eq!(code, Some(2));
    assert!(err.contains("--excite"), "{err}");
}

/// The drives' columns (#17 item 1): with the PUMA's motors and friction (Corke's `mdl_puma560`: `Jm`, `G`, `B`,
/// `Tc+-`), `Y pi == tau` exactly for everything polynomial (rigid body, reflected rotor inertia `G^2 Jm qdd`,
/// viscous `G^2 B qd`) against the COM-based Newton–Euler with its drives, the Coulomb columns are the rate's
/// steps, and the whole `Y pi` (steps as branch-free `gt`) equals the numeric RNEA with its friction.
#[test]
fn the_regressor_with_drives_gives_the_torques_with_motors_and_friction() {
    let robot = builtin("puma560-dyn").unwrap();
    assert!(robot.has_drives());
    let id = identify(&robot).unwrap();
    let mut pi: Vec<TrigPoly> = standard_parameters(&robot).unwrap().into_iter().flatten().collect();
    let drives = drive_parameters(&robot).unwrap();
    assert_eq!(drives.len(), DRIVE_KINDS.len() * 6);
    pi.extend(drives);
    assert_eq!(pi.len(), id.columns.len());
    // the polynomial part, exactly: the Coulomb columns (the rate steps) left out on both sides
    let steps = |c: &Vec<TrigPoly>| c.iter().any(|p| p.names().iter().any(|n| rate_step_of(*n).is_some()));
    let (polynomial, values): (Vec<&Vec<TrigPoly>>, Vec<TrigPoly>) =
        id.columns.iter().zip(&pi).filter(|(c, _)| !steps(c)).map(|(c, v)| (c, v.clone())).unzip();
    assert_eq!(id.columns.len() - polynomial.len(), 12, "two Coulomb columns per joint");
    assert_eq!(times(&polynomial, &values), torques(&robot), "Y pi == tau without the Coulomb friction");
    // and with it, numerically against the RNEA (independent of the regressor)
    let program = id.regressor.program(None);
    let samples = measurements(&robot, 50, 0.0, 21);
    let pi: Vec<f64> = pi.iter().map(|p| p.as_constant().unwrap().to_f64()).collect();
    let (w, tau) = stack(&program, pi.len(), &samples, &|_| None).unwrap();
    let predicted = &w * nalgebra::DVector::from_vec(pi);
    let scale = tau.amax();
    assert!((predicted - &tau).amax() <= 1e-9 * scale, "Y pi == RNEA with friction");
}

/// Identification with the drives: synthetic torques of the PUMA with its motors and friction, noise-free, give
/// its base parameters (the armature folded into `YY1R` and `ZZ2R` as the grouping rules say) within 1e-9.
#[test]
fn least_squares_recovers_the_drive_parameters_too() {
    let robot = builtin("puma560-dyn").unwrap();
    let id = identify(&robot).unwrap();
    let names: Vec<&str> = id.base.base.iter().map(|b| b.name.as_str()).collect();
    assert!(names.contains(&"Fv1") && names.contains(&"Fcp6") && names.contains(&"Ia3"), "{names:?}");
    let folded = |leader: &str, k: &str| {
        let b = id.base.base.iter().find(|b| b.name == leader).unwrap();
        b.folded.iter().any(|(j, _)| id.base.parameters[*j].as_str() == k)
    };
    assert!(folded("YY1R", "Ia1") && folded("ZZ2R", "Ia2"));
    let mut pi: Vec<TrigPoly> = standard_parameters(&robot).unwrap().into_iter().flatten().collect();
    pi.extend(drive_parameters(&robot).unwrap());
    let truth: Vec<f64> = id.base.values(&pi).iter().map(|f| f.as_constant().unwrap().to_f64()).collect();
    let scale = truth.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let e = estimate(&id, &measurements(&robot, 400, 0.0, 31));
    for (b, (got, want)) in id.base.base.iter().zip(e.values.iter().zip(&truth)) {
        assert!((got - want).abs() <= 1e-9 * scale.max(1.0), "{}: {got} vs {want}", b.name);
    }
}

/// `kingen identify ROBOT --regressor`: every printed entry of `Y_b` (JSON) parses back to exactly the column
/// entry the derivation holds, and the entries not printed are zero.
#[test]
fn kingen_identify_regressor_prints_the_closed_forms_of_the_base_regressor() {
    let (code, out, err) = run_kingen(&["identify", "planar2r-dyn", "--regressor", "--format", "json"]);
    assert_eq!(code, Some(0), "{err}");
    let json: serde_json::Value = serde_json::from_str(&out).unwrap();
    let id = identify(&builtin("planar2r-dyn").unwrap()).unwrap();
    let names: Vec<&str> = id.base.base.iter().map(|b| b.name.as_str()).collect();
    assert_eq!(json["parameters"].as_array().unwrap().len(), names.len());
    let mut printed = vec![vec![TrigPoly::zero(); names.len()]; 2];
    for e in json["entries"].as_array().unwrap() {
        let row = e["row"].as_u64().unwrap() as usize - 1;
        let k = names.iter().position(|n| *n == e["parameter"].as_str().unwrap()).unwrap();
        printed[row][k] = t(e["value"].as_str().unwrap());
    }
    for (k, b) in id.base.base.iter().enumerate() {
        for (row, p) in printed.iter().enumerate() {
            assert_eq!(p[k], id.columns[b.leader][row], "Y_b[{}, {}]", row + 1, b.name);
        }
    }
    // the text names the shape; LaTeX is one align* block
    let (_, text, _) = run_kingen(&["identify", "planar2r-dyn", "--regressor"]);
    assert!(text.starts_with("planar2r-dyn: Y_b, 2 x 6"), "{text}");
    let (_, latex, _) = run_kingen(&["identify", "planar2r-dyn", "--regressor", "--format", "latex"]);
    assert!(
        latex.starts_with("\\begin{align*}") && latex.contains("Y_{b,1,\\mathrm{ZZ}_{1R}} &= \\ddot{q}_{1}"),
        "{latex}"
    );
}

/// With the drives: `kingen identify puma560-dyn --data .. -o ..` writes a robot file whose motors and friction
/// (motor side, through the prior's gear ratios) and inertias reproduce the measured torques, Coulomb included.
#[test]
fn kingen_identify_data_writes_the_identified_drives_back() {
    let robot = builtin("puma560-dyn").unwrap();
    let path = std::env::temp_dir().join(format!("kingen-identify-drives-{}.csv", std::process::id()));
    std::fs::write(&path, csv_of(&measurements(&robot, 300, 0.0, 41))).unwrap();
    let toml = path.with_extension("toml");
    let (code, _, err) =
        run_kingen(&["identify", "puma560-dyn", "--data", path.to_str().unwrap(), "-o", toml.to_str().unwrap()]);
    assert_eq!(code, Some(0), "{err}");
    eval_predicts(&toml, &robot);
    let text = std::fs::read_to_string(&toml).unwrap();
    assert!(text.contains("coulomb_friction") && text.contains("motor_inertia"), "{text}");
    std::fs::remove_file(&toml).ok();
    std::fs::remove_file(&path).ok();
}

/// Weighted least squares (Gautier): with one joint ten times noisier than the others, weighting each joint's
/// rows by its residual deviation estimates the base parameters at least as well as the ordinary fit (seeded),
/// and the deviations found separate the noisy joint.
#[test]
fn weighted_least_squares_counts_a_noisy_joint_less() {
    let robot = builtin("puma560-dyn").unwrap().rigid();
    let id = identify(&robot).unwrap();
    let truth = puma_truth(&id);
    let mut samples = measurements(&robot, 600, 0.002, 51);
    let mut rng = ChaCha8Rng::seed_from_u64(52);
    for s in &mut samples {
        s.tau[0] += 2.0 * (0..4).map(|_| rng.gen_range(-0.5..0.5)).sum::<f64>();
    }
    let program = id.regressor.program(Some(&id.base.columns()));
    let (w, tau) = stack(&program, id.base.base.len(), &samples, &|_| None).unwrap();
    let ols = least_squares(&w, &tau).unwrap();
    let wls = kingen::identify::weighted_least_squares(&w, &tau, 6).unwrap();
    let error = |v: &[f64]| v.iter().zip(&truth).map(|(a, b)| (a - b).powi(2)).sum::<f64>().sqrt();
    assert!(error(&wls.values) <= error(&ols.values), "WLS {} vs OLS {}", error(&wls.values), error(&ols.values));
    let d = &wls.joint_deviations;
    assert!(d[0] > 5.0 * d[1..].iter().fold(0.0f64, |m, x| m.max(*x)), "{d:?}");
    assert!(ols.joint_deviations.is_empty());
}
