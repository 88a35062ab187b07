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
