//! `kingen singularities` rendered: `det J` (or `det(J J^T)`) factored, and the conditions under which it
//! vanishes with what each means, as text, LaTeX or JSON. An arm with more than six joints names the long rest
//! of `det(J J^T)` `R` and lists the maximal minors and their conditions ([`super::rank`]).

use super::rank::Meaning;
use crate::kinematics::{Measure, RankConditions, Singularities};
use crate::sym::{latex, text, Expr, Name};
use std::fmt::Write;

/// The measure's name in text and LaTeX: `det J`, `det(J J^T)` (more joints than task rows), `det(J^T J)`.
fn labels(s: &Singularities, dof: usize) -> (&'static str, &'static str) {
    match &s.measure {
        _ if s.rank.is_some() => ("det(J J^T)", "\\det(J J^T)"),
        Measure::Gram(rows) if rows.len() < dof => ("det(J J^T)", "\\det(J J^T)"),
        Measure::Gram(_) => ("det(J^T J)", "\\det(J^T J)"),
        _ => ("det J", "\\det J"),
    }
}

/// What the measure is, when it is not `det J`.
fn note(s: &Singularities) -> Option<String> {
    match &s.measure {
        Measure::Det => None,
        m => Some(m.describe()),
    }
}

/// The conditions presented, each with its meaning.
fn conditions(s: &Singularities, meaning: Meaning<'_>) -> Vec<(Expr, Option<String>)> {
    s.conditions().map(|f| (f.present(), meaning(&f.poly))).collect()
}

/// The text report.
#[must_use]
pub fn text_report(s: &Singularities, meaning: Meaning<'_>, dof: usize) -> String {
    let (label, _) = labels(s, dof);
    if let Some(rank) = &s.rank {
        let (det, about) = redundant_det(s, rank);
        return format!("{label} = {}\n  ({about})\n{}", text(&det), super::rank::to_text(rank, meaning));
    }
    let mut out = String::new();
    let _ = writeln!(out, "{label} = {}", text(&s.present()));
    if let Some(note) = note(s) {
        let _ = writeln!(out, "  ({note})");
    }
    let conditions = conditions(s, meaning);
    if s.det.is_zero() {
        out.push_str("singular in every configuration\n");
    } else if conditions.is_empty() {
        out.push_str("never singular\n");
    } else {
        out.push_str("singular when:\n");
        for (c, m) in &conditions {
            let why = m.as_ref().map_or_else(String::new, |m| format!("  ({m})"));
            let _ = writeln!(out, "  {} = 0{why}", text(c));
        }
    }
    out
}

/// The LaTeX report: the measure, then the conditions in an `aligned` block.
#[must_use]
pub fn latex_report(s: &Singularities, meaning: Meaning<'_>, dof: usize) -> String {
    let (_, label) = labels(s, dof);
    if let Some(rank) = &s.rank {
        let (det, about) = redundant_det(s, rank);
        return format!("% {about}\n{label} = {}\n{}", latex(&det), super::rank::to_latex(rank, meaning));
    }
    let mut out = String::new();
    if let Some(note) = note(s) {
        let _ = writeln!(out, "% {note}");
    }
    let _ = writeln!(out, "{label} = {}", latex(&s.present()));
    let conditions = conditions(s, meaning);
    if !conditions.is_empty() {
        out.push_str("\\begin{aligned}\n");
        for (i, (c, m)) in conditions.iter().enumerate() {
            let end = if i + 1 < conditions.len() { " \\\\" } else { "" };
            let why = m.as_ref().map_or_else(String::new, |m| format!(" \\quad \\text{{({m})}}"));
            let _ = writeln!(out, "  {} &= 0{why}{end}", latex(c));
        }
        out.push_str("\\end{aligned}\n");
    }
    out
}

/// The JSON report: the measure, its factors, the conditions and their meanings.
#[must_use]
pub fn json_report(s: &Singularities, meaning: Meaning<'_>) -> serde_json::Value {
    if let Some(rank) = &s.rank {
        let (det, _) = redundant_det(s, rank);
        let r = super::rank::render(rank, meaning);
        return serde_json::json!({
            "measure": s.measure.describe(),
            "det": text(&det),
            "minors": r.minors.iter().map(|(k, m)| serde_json::json!({"without": k, "minor": text(m)}))
                .collect::<Vec<_>>(),
            "named": r.named.iter().map(|(n, f)| serde_json::json!({"name": n.to_string(), "factor": text(f)}))
                .collect::<Vec<_>>(),
            "conditions": r.common.iter().map(|(c, _)| vec![format!("{} = 0", text(c))])
                .chain(r.sets.iter().map(|(set, _)| set.iter().map(|e| format!("{} = 0", text(e))).collect()))
                .collect::<Vec<Vec<String>>>(),
            "meanings": r.common.iter().map(|(_, m)| m).chain(r.sets.iter().map(|(_, m)| m)).collect::<Vec<_>>(),
            "conditions_complete": r.enumerated,
        });
    }
    let conditions = conditions(s, meaning);
    serde_json::json!({
        "measure": s.measure.describe(),
        "det": text(&s.present()),
        "factors": s.factors.iter().map(|f| serde_json::json!({
            "factor": text(&f.present()),
            "exponent": f.exponent,
            "condition": f.is_condition(),
        })).collect::<Vec<_>>(),
        "conditions": conditions.iter().map(|(c, _)| format!("{} = 0", text(c))).collect::<Vec<_>>(),
        "meanings": conditions.iter().map(|(_, m)| m).collect::<Vec<_>>(),
    })
}

/// `det(J J^T)` of a redundant arm with its common factors and the rest named `R` (far too long a sum of squares
/// to present), and a line on what `R` is.
fn redundant_det(s: &Singularities, rank: &RankConditions) -> (Expr, String) {
    let rest = Name::new("R").expect("R is a name");
    let mut fs = vec![Expr::Num(s.constant.clone())];
    let mut rest_terms = 0;
    for f in &s.factors {
        let e = if rank.common.iter().any(|c| c.poly == f.poly) || f.poly.poly().len() == 1 {
            f.present()
        } else {
            rest_terms += f.poly.poly().len();
            Expr::Sym(rest)
        };
        fs.push(Expr::pow(e, f.exponent as i32));
    }
    let about = format!(
        "{}; R: the sum of the squares of the minors below with the common factors divided out, {rest_terms} terms",
        s.measure.describe()
    );
    (Expr::mul(fs), about)
}
