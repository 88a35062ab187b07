//! `kingen rotation NAME` rendered: the matrix of a convention and the formulas back, each case under its
//! condition, as text, LaTeX (a fragment for a document's body) or JSON.

use crate::kinematics::Derivation;
use crate::sym::{self, latex_name, present, Expr};
use std::fmt::Write;

/// The matrix's entries, presented.
fn entries(d: &Derivation) -> Vec<Vec<Expr>> {
    d.matrix.iter().map(|row| row.iter().map(present).collect()).collect()
}

/// One line per entry and formula, each case under a `#` heading.
#[must_use]
pub fn text(d: &Derivation) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "# {}: {}", d.name, d.title);
    if let Some(def) = &d.definition {
        let _ = writeln!(out, "{def}");
    }
    for (i, row) in entries(d).iter().enumerate() {
        for (j, e) in row.iter().enumerate() {
            let _ = writeln!(out, "r{}{} = {}", i + 1, j + 1, sym::text(e));
        }
    }
    for b in &d.blocks {
        let _ = writeln!(out, "# {}", b.heading);
        for (n, e) in &b.formulas {
            let _ = writeln!(out, "{n} = {}", sym::text(e));
        }
    }
    out
}

/// The matrix and each case's formulas in display math, each case's condition as a line of text before them.
#[must_use]
pub fn latex(d: &Derivation) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "% {}: {}", d.name, d.title);
    let rows: Vec<String> =
        entries(d).iter().map(|r| r.iter().map(sym::latex).collect::<Vec<_>>().join(" & ")).collect();
    let _ = writeln!(out, "\\[\n  R = \\begin{{bmatrix}}\n  {}\n\\end{{bmatrix}}\n\\]", rows.join(" \\\\\n  "));
    for b in &d.blocks {
        let _ = writeln!(out, "\n\\noindent {}:\n\\[\n\\begin{{aligned}}", capitalised(&b.heading.latex()));
        for (i, (n, e)) in b.formulas.iter().enumerate() {
            let end = if i + 1 < b.formulas.len() { " \\\\" } else { "" };
            let _ = writeln!(out, "  {} &= {}{end}", latex_name(n.as_str()), sym::latex(e));
        }
        out.push_str("\\end{aligned}\n\\]\n");
    }
    out
}

/// A sentence's first letter in upper case (`angles from ...` begins a line of its own).
fn capitalised(s: &str) -> String {
    let mut chars = s.chars();
    chars.next().map_or_else(String::new, |c| c.to_uppercase().chain(chars).collect())
}

/// The name, title, matrix and cases as one JSON object.
#[must_use]
pub fn json(d: &Derivation) -> String {
    let cases: Vec<serde_json::Value> = d
        .blocks
        .iter()
        .map(|b| {
            let f: Vec<serde_json::Value> = b
                .formulas
                .iter()
                .map(|(n, e)| serde_json::json!({ "name": n.as_str(), "expr": sym::text(e) }))
                .collect();
            serde_json::json!({ "when": b.heading.to_string(), "formulas": f })
        })
        .collect();
    let matrix: Vec<Vec<String>> = entries(d).iter().map(|r| r.iter().map(sym::text).collect()).collect();
    let json = serde_json::json!({ "name": d.name, "title": d.title, "matrix": matrix, "extraction": cases });
    format!("{}\n", serde_json::to_string_pretty(&json).expect("strings serialise"))
}
