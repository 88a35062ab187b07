//! A fitted DH table ([`DhFit`]) as `kingen dh` prints it: aligned text, a LaTeX `tabular`, or JSON, each with
//! the base and tool transforms that complete it and how the table was checked.

use super::{latex, text};
use crate::kinematics::DhFit;
use crate::robot::{Convention, JointKind};
use crate::sym::{Expr, Q};
use std::fmt::Write;

/// The table as aligned columns (`joint type a alpha d theta`), then `base = ..` and `tool = ..`.
#[must_use]
pub fn text_table(name: &str, fit: &DhFit, convention: Convention) -> String {
    let t = &fit.robot;
    let (a_head, alpha_head) =
        if convention == Convention::Modified { ("a(i-1)", "alpha(i-1)") } else { ("a", "alpha") };
    let mut out = String::new();
    let _ = writeln!(out, "# {}", headline(name, fit, convention));
    let head = ["joint".to_string(), "type".into(), a_head.into(), alpha_head.into(), "d".into(), "theta".into()];
    let mut table: Vec<Vec<String>> = vec![head.to_vec()];
    for (i, j) in t.joints.iter().enumerate() {
        let joint = |offset: &Expr| joint_plus(i + 1, &cell(offset, false));
        let (d, theta) = match j.kind {
            JointKind::Revolute => (cell(&j.d, false), joint(&j.offset)),
            JointKind::Prismatic => (joint(&j.offset), cell(&j.theta, false)),
        };
        table.push(vec![
            (i + 1).to_string(),
            kind_word(j.kind).into(),
            cell(&j.a, false),
            cell(&j.alpha, false),
            d,
            theta,
        ]);
    }
    let widths: Vec<usize> = (0..6).map(|k| table.iter().map(|l| l[k].chars().count()).max().unwrap_or(0)).collect();
    for line in &table {
        let cells: Vec<String> = line.iter().zip(&widths).map(|(c, w)| format!("{c:<w$}")).collect();
        let _ = writeln!(out, "{}", cells.join("  ").trim_end());
    }
    for (what, m) in [("base", &t.base), ("tool", &t.tool)] {
        let lines: Vec<String> = match m {
            None => vec!["identity".into()],
            Some(m) => m
                .iter()
                .map(|row| format!("[{}]", row.iter().map(|e| cell(e, false)).collect::<Vec<_>>().join(", ")))
                .collect(),
        };
        if lines.len() == 1 {
            let _ = writeln!(out, "{what} = {}", lines[0]);
        } else {
            let _ = writeln!(out, "{what} = [{}]", lines.join(",\n        "));
        }
    }
    out
}

/// The table as a LaTeX `tabular`, then `T_base` and `T_tool` as matrices (a comment where the identity).
#[must_use]
pub fn latex_table(name: &str, fit: &DhFit, convention: Convention) -> String {
    let t = &fit.robot;
    let mut out = String::new();
    let _ = writeln!(out, "% {}", headline(name, fit, convention));
    let (a_l, alpha_l) =
        if convention == Convention::Modified { ("a_{i-1}", "\\alpha_{i-1}") } else { ("a_i", "\\alpha_i") };
    out.push_str("\\begin{tabular}{cccccc}\n");
    let _ = writeln!(out, "$i$ & type & ${a_l}$ & ${alpha_l}$ & $d_i$ & $\\theta_i$ \\\\ \\hline");
    for (i, j) in t.joints.iter().enumerate() {
        let joint = |offset: &Expr| {
            joint_plus(i + 1, &cell(offset, true)).replace(&format!("q{}", i + 1), &format!("q_{{{}}}", i + 1))
        };
        let (d, theta) = match j.kind {
            JointKind::Revolute => (cell(&j.d, true), joint(&j.offset)),
            JointKind::Prismatic => (joint(&j.offset), cell(&j.theta, true)),
        };
        let kind = if j.kind == JointKind::Revolute { "R" } else { "P" };
        let _ = writeln!(
            out,
            "{} & {kind} & ${}$ & ${}$ & ${d}$ & ${theta}$ \\\\",
            i + 1,
            cell(&j.a, true),
            cell(&j.alpha, true)
        );
    }
    out.push_str("\\end{tabular}\n");
    for (what, m) in [("base", &t.base), ("tool", &t.tool)] {
        match m {
            None => {
                let _ = writeln!(out, "% {what}: identity");
            }
            Some(m) => {
                let body: Vec<String> =
                    m.iter().map(|row| row.iter().map(latex).collect::<Vec<_>>().join(" & ")).collect();
                let _ = writeln!(
                    out,
                    "T_{{\\mathrm{{{what}}}}} = \\begin{{bmatrix}} {} \\end{{bmatrix}}",
                    body.join(" \\\\ ")
                );
            }
        }
    }
    out
}

/// The table, the transforms and the check as a JSON object.
#[must_use]
pub fn json_table(name: &str, fit: &DhFit, convention: Convention) -> serde_json::Value {
    let t = &fit.robot;
    let joints: Vec<serde_json::Value> = t
        .joints
        .iter()
        .map(|j| {
            serde_json::json!({
                "type": kind_word(j.kind),
                "a": text(&j.a), "alpha": text(&j.alpha), "d": cell(&j.d, false),
                "theta": cell(&j.theta, false), "offset": text(&j.offset),
            })
        })
        .collect();
    let m = |m: &Option<[[Expr; 4]; 4]>| -> serde_json::Value {
        match m {
            None => serde_json::Value::Null,
            Some(m) => m.iter().map(|row| row.iter().map(text).collect::<Vec<_>>()).collect(),
        }
    };
    serde_json::json!({
        "robot": name, "convention": convention_word(convention), "method": fit.method.describe(), "exact": fit.exact,
        "max_error": fit.max_error, "joints": joints, "base": m(&t.base), "tool": m(&t.tool),
    })
}

/// `puma560: DH table, standard convention, from ..; forward kinematics checked equal exactly`.
fn headline(name: &str, fit: &DhFit, convention: Convention) -> String {
    let check = if fit.exact {
        "forward kinematics checked equal exactly".to_string()
    } else {
        format!("forward kinematics checked numerically (largest difference {:.1e})", fit.max_error)
    };
    format!("{name}: DH table, {} convention, from {}; {check}", convention_word(convention), fit.method.describe())
}

fn convention_word(convention: Convention) -> &'static str {
    match convention {
        Convention::Standard => "standard",
        Convention::Modified => "modified",
    }
}

fn kind_word(kind: JointKind) -> &'static str {
    match kind {
        JointKind::Revolute => "revolute",
        JointKind::Prismatic => "prismatic",
    }
}

/// A DH cell as text or LaTeX, lengths as decimals (`0.4`, not `2/5`): a number as the shortest decimal that
/// reads back to it exactly, else the expression.
fn cell(e: &Expr, tex: bool) -> String {
    if let Expr::Num(q) = e {
        let s = format!("{}", q.to_f64());
        if Q::parse_decimal(&s).as_ref() == Some(q) {
            return s;
        }
    }
    if tex {
        latex(e)
    } else {
        text(e)
    }
}

/// `q2`, `q2 + pi`, `q2 - pi/2`: joint `i`'s variable plus the printed offset.
fn joint_plus(i: usize, offset: &str) -> String {
    match offset {
        "0" => format!("q{i}"),
        o => match o.strip_prefix('-') {
            Some(rest) => format!("q{i} - {rest}"),
            None => format!("q{i} + {o}"),
        },
    }
}
