//! Input that would exhaust the machine stops with a message: a chain whose expanded closed forms outgrow the
//! derivation budget, expressions nested 100,000 levels deep, joint variables inside constant parameters.

use kingen_tests::run_kingen;

fn temp(name: &str, text: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("kingen-bounded-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn a_snake_that_outgrows_the_budget_stops_with_a_message() {
    let chain: Vec<String> = (1..=30).map(|i| format!("Rz(q{i}) Tx(0.1) Rx(pi/2)")).collect();
    let file = temp("snake30.toml", &format!("chain = \"{}\"", chain.join(" ")));
    // a twentieth of the default budget keeps the debug build fast; the default stops the release build in
    // about 7 s at 1.3 GB (README)
    let (code, out, err) = run_kingen(&["fk", file.to_str().unwrap(), "--budget", "0.05"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(out.is_empty());
    assert!(err.contains("outgrew its budget") && err.contains("terms") && err.contains("--budget"), "{err}");
    assert!(!err.contains("panicked") && !err.contains("backtrace"), "{err}");
    // a small arm is untouched by the same budget
    let (code, _, err) = run_kingen(&["fk", "puma560", "--budget", "0.05"]);
    assert_eq!(code, Some(0), "{err}");
}

#[test]
fn the_default_budget_stops_the_snake_within_two_gigabytes() {
    let chain: Vec<String> = (1..=30).map(|i| format!("Rz(q{i}) Tx(0.1) Rx(pi/2)")).collect();
    let file = temp("snake30-limited.toml", &format!("chain = \"{}\"", chain.join(" ")));
    // under the OS's address-space limit of 2 GiB an allocation past it aborts the process (a signal, no exit
    // code); the budget must stop it first, with its message and exit 2
    let out = std::process::Command::new("sh")
        .args(["-c", "ulimit -v 2097152 && exec \"$0\" fk \"$1\""])
        .arg(kingen_tests::kingen_binary())
        .arg(&file)
        .output()
        .expect("sh runs");
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains("outgrew its budget") && err.contains("the limit is 50000"), "{err}");
}

#[test]
fn deep_nesting_is_a_clear_error_everywhere() {
    let deep = format!("{}a{}", "(".repeat(100_000), ")".repeat(100_000));
    let file = temp("deep.toml", &format!("[[joint]]\ntype = \"revolute\"\na = \"{deep}\"\n"));
    let (code, _, err) = run_kingen(&["fk", file.to_str().unwrap()]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("deep.toml:3") && err.contains("deeper than 200"), "{err}");
    // (too long for a command line: the library function behind `kingen check`)
    let err = kingen::cli::check(&deep, "a").map(|o| o.text).unwrap_err().to_string();
    assert!(err.contains("deeper than"), "{err}");
    let (code, _, err) = run_kingen(&["check", &format!("{}a{}", "(".repeat(20_000), ")".repeat(20_000)), "a"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("deeper than"), "{err}");
    let chain = temp("deepchain.toml", &format!("chain = \"Rz(q1) Tx({deep})\""));
    let (code, _, err) = run_kingen(&["fk", chain.to_str().unwrap()]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("deeper than"), "{err}");
}

#[test]
fn a_constant_parameter_may_not_move_with_a_joint() {
    let file = temp("qq.toml", "[[joint]]\ntype = \"revolute\"\nd = \"q1 + q1\"\n");
    let (code, _, err) = run_kingen(&["fk", file.to_str().unwrap()]);
    assert_eq!(code, Some(2));
    assert!(err.contains("qq.toml:3:5") && err.contains("`q1` is a joint variable"), "{err}");
}

#[test]
fn a_long_snake_gets_its_kinematic_kernels_from_the_recorded_product() {
    // 40 joints: the closed forms would have about 1.6^40 terms an entry; the kernels grow linearly
    let n = 40;
    let chain: Vec<String> = (1..=n).map(|i| format!("Rz(q{i}) Tx(0.1) Rx(pi/2)")).collect();
    let robot = kingen::robot::parse_robot(&format!("chain = \"{}\"", chain.join(" ")), "snake40").unwrap();
    recorded_kernels_are_the_numeric_path(&robot);
}

#[test]
fn long_dh_tables_with_slides_get_recorded_kernels_in_both_conventions() {
    // 16 joints, two of them prismatic, twisted links: past the closed forms' budget
    for convention in ["standard", "modified"] {
        let mut text = format!("convention = \"{convention}\"\n");
        for i in 0..16 {
            let alpha = ["pi/2", "-pi/2", "0.7", "1.1"][i % 4];
            let (a, d) = (0.05 + 0.013 * i as f64, 0.21 - 0.017 * i as f64);
            let row = if i == 3 || i == 9 {
                format!("type = \"prismatic\"\na = \"{a}\"\nalpha = \"{alpha}\"")
            } else {
                format!("type = \"revolute\"\na = \"{a}\"\nd = \"{d}\"\nalpha = \"{alpha}\"")
            };
            text.push_str(&format!("[[joint]]\n{row}\n"));
        }
        let robot = kingen::robot::parse_robot(&text, "dh16").unwrap();
        recorded_kernels_are_the_numeric_path(&robot);
    }
}

/// The arm's `fk`, `fk_all`, `jacobian` and `jacobian_dot_qd` are recorded kernels (no closed forms in their
/// documentation, cost linear in the joints) equal to the numeric FK, frames and Jacobian (1e-12) and to a
/// central difference of the Jacobian along `qd` (1e-6), at random inputs.
fn recorded_kernels_are_the_numeric_path(robot: &kingen::robot::Robot) {
    use kingen::numeric::{self, JacobianFrame};
    use kingen::sym::Name;
    use rand::{Rng, SeedableRng};
    let n = robot.dof();
    let kernels = kingen::emit::module::kernels(robot, &["fk", "fk_all", "jacobian", "jacobian_dot_qd"]).unwrap();
    for k in &kernels {
        let ops = k.program.op_count().arithmetic();
        // linear: for the snake about 20 (fk), 22 (fk_all), 43 (jacobian) and 95 (jacobian_dot_qd) a joint
        assert!(ops < 120 * n, "{}: {ops} operations for {n} joints", k.name);
        assert!(k.entries.is_empty(), "{}: no closed forms in the documentation", k.name);
    }
    let num = robot.numeric(&|_| None).unwrap();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
    for _ in 0..20 {
        let q: Vec<f64> = (0..n).map(|_| rng.gen_range(-3.2..3.2)).collect();
        let qd: Vec<f64> = (0..n).map(|_| rng.gen_range(-1.0..1.0)).collect();
        let value = |name: Name| {
            let rate = name.as_str().strip_prefix("qd").and_then(|i| i.parse::<usize>().ok());
            rate.map(|i| qd[i - 1]).or_else(|| name.joint_index().map(|i| q[i - 1]))
        };
        let [fk, fk_all, jac, jdot] = [0, 1, 2, 3].map(|i| kernels[i].program.eval(&value).unwrap());
        let t = numeric::fk(&num, &q);
        let frames = numeric::fk_all(&num, &q);
        let j = numeric::jacobian(&num, &q, JacobianFrame::Base);
        for r in 0..4 {
            for c in 0..4 {
                assert!((fk[4 * r + c] - t[(r, c)]).abs() < 1e-12, "fk[{r}][{c}]");
                for (f, frame) in frames.iter().enumerate() {
                    assert!((fk_all[16 * f + 4 * r + c] - frame[(r, c)]).abs() < 1e-12, "fk_all[{f}][{r}][{c}]");
                }
            }
        }
        for r in 0..6 {
            for c in 0..n {
                assert!((jac[n * r + c] - j[(r, c)]).abs() < 1e-12, "J[{r}][{c}]");
            }
        }
        // Jdot qd by central differences of the numeric Jacobian along qd
        let h = 1e-6;
        let shifted = |s: f64| -> Vec<f64> { q.iter().zip(&qd).map(|(a, b)| a + s * h * b).collect() };
        let dj = (numeric::jacobian(&num, &shifted(1.0), JacobianFrame::Base)
            - numeric::jacobian(&num, &shifted(-1.0), JacobianFrame::Base))
            / (2.0 * h);
        let expected = dj * nalgebra::DVector::from_vec(qd.clone());
        for r in 0..6 {
            assert!((jdot[r] - expected[r]).abs() < 1e-6, "Jdot qd [{r}]: {} vs {}", jdot[r], expected[r]);
        }
    }
}
