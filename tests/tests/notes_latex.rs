//! `kingen notes`: the document of every built-in robot compiles with `pdflatex -halt-on-error`, and no line is
//! more than 1pt wider than the page (no `Overfull \hbox` over 1pt in the log). Runs when `pdflatex` is on the
//! PATH (CI installs it), and says so when it is skipped; with `CI` set, a missing `pdflatex` fails.

use kingen::emit::notes::{notes, Figure, NotesOptions};
use kingen::robot::{builtin, builtin_names, parse_robot, Robot};
use std::path::Path;
use std::process::Command;

fn pdflatex_available() -> bool {
    Command::new("pdflatex").arg("--version").output().is_ok_and(|o| o.status.success())
}

/// Compiles `tex` in `dir` and returns the overfull boxes of the log (by how many pt each is too wide).
fn compile(dir: &Path, stem: &str, tex: &str) -> Vec<(f64, String)> {
    std::fs::write(dir.join(format!("{stem}.tex")), tex).unwrap();
    let out = Command::new("pdflatex")
        .args(["-halt-on-error", "-interaction=nonstopmode", &format!("{stem}.tex")])
        .current_dir(dir)
        .output()
        .unwrap();
    let log = std::fs::read_to_string(dir.join(format!("{stem}.log"))).unwrap_or_default();
    assert!(out.status.success(), "{stem}: pdflatex failed:\n{}", String::from_utf8_lossy(&out.stdout));
    overfull(&log)
}

/// `Overfull \hbox (12.3pt too wide) in paragraph at lines 3--4` -> (12.3, the line).
fn overfull(log: &str) -> Vec<(f64, String)> {
    log.lines()
        .filter_map(|l| {
            let rest = l.strip_prefix("Overfull \\hbox (")?;
            let pt: f64 = rest.split("pt too wide").next()?.parse().ok()?;
            Some((pt, l.to_string()))
        })
        .collect()
}

/// A made-up arm whose entries are long: symbolic twists (printed `\cos(\alpha_1)`), offsets, lengths.
fn long_arm() -> Robot {
    let text = r#"
name = "twisted3r"
description = "three revolute joints with symbolic twists and offsets"
[[joint]]
type = "revolute"
a = "a1"
alpha = "alpha1"
d = "d1"
[[joint]]
type = "revolute"
a = "a2"
alpha = "alpha2"
d = "d2"
offset = "pi/2"
[[joint]]
type = "revolute"
a = "a3"
alpha = "alpha3"
d = "d3"
"#;
    parse_robot(text, "twisted3r.toml").unwrap()
}

/// A made-up arm whose table is too wide to share a line with the picture (the picture becomes a float).
fn wide_table_arm() -> Robot {
    let text = r#"
name = "widetable"
[[joint]]
type = "revolute"
d = "b1 + b2 + b3 + b4 + b5 + b6"
offset = "pi/3"
[[joint]]
type = "prismatic"
a = "L1 + L2/2 + L3/3 + L4/4"
alpha = "pi/2"
"#;
    parse_robot(text, "widetable.toml").unwrap()
}

#[test]
fn every_builtin_robot_s_notes_compile_within_the_page() {
    if !pdflatex_available() {
        // CI installs texlive: there a missing pdflatex is a broken set-up, not a reason to skip
        assert!(std::env::var_os("CI").is_none(), "CI is set but pdflatex is not on the PATH");
        println!("note: pdflatex is not on the PATH; the notes are not compiled (CI installs texlive)");
        return;
    }
    let dir = std::env::temp_dir().join(format!("kingen-notes-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut robots: Vec<Robot> = builtin_names().into_iter().map(|n| builtin(n).unwrap()).collect();
    robots.push(long_arm());
    robots.push(wide_table_arm());
    // general chains: their motions take the DH table's place
    for file in ["sensor_head.toml", "mobile_sensor_head.toml"] {
        let path = format!("{}/data/{file}", env!("CARGO_MANIFEST_DIR"));
        robots.push(kingen::robot::load(&path).unwrap());
    }
    for robot in &robots {
        if robot.chain.is_some() {
            assert!(tex_has_chain_section(&notes(robot, &NotesOptions::default()).unwrap()), "{}", robot.name);
        }
        let tex = notes(robot, &NotesOptions::default()).unwrap();
        let bad: Vec<_> = compile(&dir, &robot.name, &tex).into_iter().filter(|(pt, _)| *pt > 1.0).collect();
        assert!(bad.is_empty(), "{}: overfull lines:\n{bad:#?}", robot.name);
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_overfull_check_can_fail() {
    let log = "Overfull \\hbox (23.5pt too wide) in paragraph at lines 7--7\nOverfull \\hbox (0.4pt too wide) detected";
    let found = overfull(log);
    assert_eq!(found.iter().map(|(pt, _)| *pt).collect::<Vec<_>>(), vec![23.5, 0.4]);
    if !pdflatex_available() {
        return;
    }
    // a formula far wider than the page, set without the layout, is reported by TeX and by this test
    let dir = std::env::temp_dir().join(format!("kingen-notes-wide-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let wide = ["a_{1} c_{1} c_{2} c_{3}"; 40].join(" + ");
    let doc = format!("\\documentclass{{article}}\n\\begin{{document}}\n\\[ x = {wide} \\]\n\\end{{document}}\n");
    assert!(compile(&dir, "wide", &doc).iter().any(|(pt, _)| *pt > 1.0));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_document_has_the_sections_in_order_and_the_picture() {
    let robot = builtin("stanford").unwrap();
    let tex = notes(&robot, &NotesOptions::default()).unwrap();
    let order = [
        "\\section{The Denavit--Hartenberg table}",
        "\\section{Link transforms}",
        "\\section{Forward kinematics}",
        "\\section{The Jacobian, column by column}",
    ];
    let at: Vec<usize> = order.iter().map(|s| tex.find(s).unwrap_or_else(|| panic!("missing {s}"))).collect();
    assert!(at.windows(2).all(|w| w[0] < w[1]), "sections in order");
    assert!(tex.contains("\\newcommand{\\kingenarm}") && tex.contains("\\kingenarm\n"), "the picture is placed");
    assert!(tex.contains("\\paragraph{Joint 3 (prismatic).}"));
    let without = notes(&robot, &NotesOptions { figure: Figure::None, ..NotesOptions::default() }).unwrap();
    assert!(!without.contains("\\newcommand{\\kingenarm}"));
    let bad = NotesOptions { q: Some(vec![0.0]), ..NotesOptions::default() };
    assert!(notes(&robot, &bad).unwrap_err().contains("6 joints"));
    // the table beside the picture, or (too wide) the picture floated below it
    assert!(tex.contains("\\begin{minipage}[c]"));
    let wide = notes(&wide_table_arm(), &NotesOptions::default()).unwrap();
    assert!(wide.contains("\\begin{figure}[htbp]") && !wide.contains("\\begin{minipage}[c]"));
}

#[test]
fn the_command_writes_the_file() {
    let dir = std::env::temp_dir().join(format!("kingen-notes-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("p.tex");
    let printed = kingen::cli::notes("planar2r", path.to_str(), Some("L1=2"), None, false, false).unwrap();
    assert_eq!(printed, "");
    let tex = std::fs::read_to_string(&path).unwrap();
    assert!(tex.starts_with("% @generated by kingen") && tex.contains("$L_{1} = 2$"));
    assert!(kingen::cli::notes("nosuchrobot", None, None, None, false, false).unwrap_err().contains("unknown robot"));
    let _ = std::fs::remove_dir_all(&dir);
}

fn tex_has_chain_section(tex: &str) -> bool {
    tex.contains("\\section{The chain of elementary motions}") && !tex.contains("Denavit--Hartenberg parameters")
}

/// `kingen rotation NAME --format latex` is a fragment for a document's body: every convention's, put in one
/// document, compiles (the cases' conditions are lines of text, their formulas display math).
#[test]
fn every_rotation_s_latex_fragment_compiles() {
    if !pdflatex_available() {
        assert!(std::env::var_os("CI").is_none(), "CI is set but pdflatex is not on the PATH");
        return;
    }
    let mut doc = String::from("\\documentclass{article}\n\\usepackage{amsmath}\n\\begin{document}\n");
    for (name, _) in kingen::kinematics::NamedRotation::list() {
        doc.push_str(&kingen::cli::rotation(Some(&name), false, kingen::cli::Format::Latex).unwrap());
    }
    doc.push_str("\\end{document}\n");
    let dir = std::env::temp_dir().join(format!("kingen-rotations-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    compile(&dir, "rotations", &doc);
    let _ = std::fs::remove_dir_all(&dir);
}
