//! `kingen jacobian --inverse` rendered: `J^-1 = adj / det` of the Jacobian's rows that form a small square
//! matrix (base frame, tool point), as text, LaTeX or JSON.

use crate::kinematics::{InverseJacobian, Measure, ROW_NAMES};
use crate::sym::{latex, present, text, Expr};
use std::fmt::Write;

/// The rows of `J` the inverted matrix has, by name (`vx`, `vy`, `wz`, ...).
fn row_names(inv: &InverseJacobian) -> Vec<&'static str> {
    match &inv.measure {
        Measure::Rows(rows) => rows.iter().map(|k| ROW_NAMES[*k]).collect(),
        _ => ROW_NAMES.to_vec(),
    }
}

/// The adjugate's entries presented, row by row.
fn adjugate(inv: &InverseJacobian) -> Vec<Vec<Expr>> {
    inv.adjugate.iter().map(|row| row.iter().map(present).collect()).collect()
}

/// `J^-1 = 1/det * adj` and the adjugate's entries, one a line.
#[must_use]
pub fn text_report(inv: &InverseJacobian) -> String {
    let (rows, adj) = (row_names(inv), adjugate(inv));
    let one_over = Expr::div(Expr::int(1), inv.det.present());
    let mut out = String::new();
    let _ = writeln!(
        out,
        "J^-1 = {} * adj, the inverse of the rows {} of J (base frame, tool point): [{}] = J^-1 [{}]",
        text(&one_over),
        rows.join(", "),
        (1..=adj.len()).map(|i| format!("qd{i}")).collect::<Vec<_>>().join(", "),
        rows.join(", ")
    );
    for (i, row) in adj.iter().enumerate() {
        for (k, e) in row.iter().enumerate() {
            let _ = writeln!(out, "adj{}{} = {}", i + 1, k + 1, text(e));
        }
    }
    out
}

/// `J^{-1} = \frac{1}{det} \begin{bmatrix} .. \end{bmatrix}`, after a comment naming the rows.
#[must_use]
pub fn latex_report(inv: &InverseJacobian) -> String {
    let (rows, adj) = (row_names(inv), adjugate(inv));
    let one_over = Expr::div(Expr::int(1), inv.det.present());
    let body: Vec<String> = adj.iter().map(|row| row.iter().map(latex).collect::<Vec<_>>().join(" & ")).collect();
    format!(
        "% the inverse of the rows {} of J (base frame, tool point)\nJ^{{-1}} = {} \\begin{{bmatrix}} {} \\end{{bmatrix}}\n",
        rows.join(", "),
        latex(&one_over),
        body.join(" \\\\ ")
    )
}

/// The rows, the determinant and the adjugate.
#[must_use]
pub fn json_report(inv: &InverseJacobian) -> serde_json::Value {
    let adj = adjugate(inv);
    serde_json::json!({
        "rows": row_names(inv),
        "det": text(&inv.det.present()),
        "adjugate": adj.iter().map(|row| row.iter().map(text).collect::<Vec<_>>()).collect::<Vec<_>>(),
    })
}
