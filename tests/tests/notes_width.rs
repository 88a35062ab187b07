//! The layout's width estimate against TeX itself: every formula the notes print is measured by `pdflatex`
//! (`\settowidth`), and the estimate must be at least the real width (so a line judged to fit does fit) and not
//! wildly more (so lines are not broken for nothing). Skipped, with a note, when `pdflatex` is not installed.

use kingen::emit::latex;
use kingen::emit::latex_layout::Page;
use kingen::kinematics::forward_kinematics;
use kingen::robot::{builtin, builtin_names};
use kingen::sym::present;
use std::process::Command;

fn pdflatex_available() -> bool {
    Command::new("pdflatex").arg("--version").output().is_ok_and(|o| o.status.success())
}

/// Every entry of every frame of every built-in robot, printed.
fn formulas() -> Vec<String> {
    let mut out = Vec::new();
    for name in builtin_names() {
        let fk = forward_kinematics(&builtin(name).unwrap()).unwrap();
        for t in fk.frames.iter().chain([&fk.tool]) {
            for (_, p) in t.named_entries() {
                let s = latex(&present(&p));
                if !out.contains(&s) {
                    out.push(s);
                }
            }
        }
    }
    out.extend(
        ["\\frac{\\pi}{2}", "-\\frac{1}{2} \\pi", "\\cos\\left(q_{2} - q_{3}\\right)", "\\dot{q}_{2}"]
            .map(String::from),
    );
    out
}

#[test]
fn width_estimates_bound_what_tex_sets() {
    if !pdflatex_available() {
        println!("note: pdflatex is not on the PATH; the width calibration test is skipped");
        return;
    }
    let page = Page::a4();
    let formulas = formulas();
    let mut doc = String::from("\\documentclass[11pt]{article}\n\\usepackage{amsmath}\n\\begin{document}\n");
    for f in &formulas {
        doc.push_str(&format!("\\settowidth{{\\dimen0}}{{$\\displaystyle {f}$}}\\typeout{{KGW \\the\\dimen0}}\n"));
    }
    doc.push_str("\\end{document}\n");
    let dir = std::env::temp_dir().join(format!("kingen-width-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("w.tex"), doc).unwrap();
    let out = Command::new("pdflatex")
        .args(["-halt-on-error", "-interaction=nonstopmode", "w.tex"])
        .current_dir(&dir)
        .output()
        .unwrap();
    let log = String::from_utf8_lossy(&out.stdout).to_string();
    assert!(out.status.success(), "pdflatex failed:\n{log}");
    let measured: Vec<f64> = log
        .lines()
        .filter_map(|l| l.strip_prefix("KGW "))
        .map(|v| v.trim().trim_end_matches("pt").parse().unwrap())
        .collect();
    assert_eq!(measured.len(), formulas.len());
    let mut worst_over: f64 = 0.0;
    for (f, real) in formulas.iter().zip(&measured) {
        let est = page.width(f);
        println!("{real:8.2} {est:8.2} {:5.3} {f}", est / real.max(1e-9));
        {
            assert!(est >= *real * 0.995, "estimate {est:.1}pt below TeX's {real:.1}pt for {f}");
            worst_over = worst_over.max(est / real);
        }
    }
    println!("largest overestimate: {worst_over:.3}");
    assert!(worst_over < 1.25, "estimates more than 25% too wide: {worst_over:.3}");
    let _ = std::fs::remove_dir_all(&dir);
}
