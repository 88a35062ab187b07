//! The rank conditions of a redundant arm ([`RankConditions`]) as text and LaTeX: the maximal minors factored,
//! the polynomial factors named `F1, F2, ...` once, and the singular set as the common factors and the sets of
//! factors that vanish together.

use super::{latex, text};
use crate::kinematics::{Minor, RankConditions};
use crate::sym::{present, Expr, Name, TrigPoly};
use std::fmt::Write;

/// A rank-condition printout's pieces, each factor of several terms replaced by its name.
pub struct Rendered {
    /// `(joints left out, the minor)`, zero minors as `0`.
    pub minors: Vec<(String, Expr)>,
    /// `(name, factor)` for every named factor, in order of first use.
    pub named: Vec<(Name, Expr)>,
    /// The common factors, each a condition alone, with what each means where that is known.
    pub common: Vec<(Expr, Option<String>)>,
    /// The sets of factors that vanish together, with the meanings of their members that have one.
    pub sets: Vec<(Vec<Expr>, Option<String>)>,
    /// False when the sets were too large to enumerate: then rank drops where every minor vanishes together.
    pub enumerated: bool,
}

/// The condition printed when the sets were not enumerated.
pub const EVERY_MINOR: &str =
    "every minor above = 0 (the sets of factors that make them vanish together are too large \
                               to list)";

/// What a condition means, where that is known ([`crate::kinematics::meaning`]).
pub type Meaning<'a> = &'a dyn Fn(&TrigPoly) -> Option<String>;

/// Names the polynomial factors and presents the rest.
#[must_use]
pub fn render(rank: &RankConditions, meaning: Meaning<'_>) -> Rendered {
    let named: Vec<(TrigPoly, Name)> = rank
        .named()
        .into_iter()
        .enumerate()
        .map(|(i, p)| (p, Name::new(&format!("F{}", i + 1)).expect("F1, F2, ... are names")))
        .collect();
    let show = |p: &TrigPoly| named.iter().find(|(q, _)| q == p).map_or_else(|| present(p), |(_, n)| Expr::Sym(*n));
    let minor = |m: &Minor| {
        let mut fs = vec![Expr::Num(m.constant.clone())];
        fs.extend(m.factors.iter().map(|f| Expr::pow(show(&f.poly), f.exponent as i32)));
        let without: Vec<String> = m.without.iter().map(usize::to_string).collect();
        (without.join(", "), Expr::mul(fs))
    };
    Rendered {
        minors: rank.minors.iter().map(minor).collect(),
        named: named.iter().map(|(p, n)| (*n, present(p))).collect(),
        common: rank.common.iter().map(|f| (present(&f.poly), meaning(&f.poly))).collect(),
        sets: rank
            .sets
            .iter()
            .flatten()
            .map(|s| {
                let meanings: Vec<String> = s.iter().filter_map(meaning).collect();
                // the single atoms as the set has them, then the named factors in the order of their names
                let mut members: Vec<&TrigPoly> = s.iter().collect();
                members.sort_by_key(|p| named.iter().position(|(q, _)| q == *p));
                (members.into_iter().map(&show).collect(), (!meanings.is_empty()).then(|| meanings.join("; ")))
            })
            .collect(),
        enumerated: rank.sets.is_some(),
    }
}

/// The minors, the named factors and the conditions, as `kingen singularities` prints them.
#[must_use]
pub fn to_text(rank: &RankConditions, meaning: Meaning<'_>) -> String {
    let r = render(rank, meaning);
    let mut out = String::new();
    let (joints, n) = (rank.joints(), rank.left_out());
    let _ = writeln!(
        out,
        "J is 6 x {joints}: it loses rank exactly where all {} of its 6 x 6 minors vanish (det(J J^T) is the sum of \
         their squares)",
        r.minors.len()
    );
    let plural = if n > 1 { "s" } else { "" };
    let columns = if n > 1 { "the named joints' columns" } else { "the named joint's column" };
    let _ = writeln!(out, "6 x 6 minors (J without {columns}):");
    for (k, m) in &r.minors {
        let _ = writeln!(out, "  without joint{plural} {k}: {}", text(m));
    }
    if !r.named.is_empty() {
        out.push_str("with\n");
        for (name, f) in &r.named {
            let _ = writeln!(out, "  {name} = {}", text(f));
        }
    }
    if r.common.is_empty() && r.sets.is_empty() && r.enumerated {
        out.push_str("never singular\n");
        return out;
    }
    out.push_str("singular (rank J < 6) when:\n");
    let why = |m: &Option<String>| m.as_ref().map_or_else(String::new, |m| format!("  ({m})"));
    for (c, m) in &r.common {
        let _ = writeln!(out, "  {} = 0{}", text(c), why(m));
    }
    for (set, m) in &r.sets {
        let eqs: Vec<String> = set.iter().map(|e| format!("{} = 0", text(e))).collect();
        let _ = writeln!(out, "  {}{}", eqs.join(" and "), why(m));
    }
    if !r.enumerated {
        let _ = writeln!(out, "  {EVERY_MINOR}");
    }
    out
}

/// One row of an `aligned` block: `lhs &= rhs`.
pub type LatexRow = (String, String);

/// The LaTeX rows `(lhs, rhs)`: the minors `\det J_{(k)}` and the named factors; and the conditions, each set
/// as `s_{2} = 0,\ s_{6} = 0`.
#[must_use]
pub fn latex_rows(rank: &RankConditions, meaning: Meaning<'_>) -> (Vec<LatexRow>, Vec<LatexRow>) {
    let r = render(rank, meaning);
    let why = |m: &Option<String>| m.as_ref().map_or_else(String::new, |m| format!(" \\quad \\text{{({m})}}"));
    let mut rows: Vec<(String, String)> =
        r.minors.iter().map(|(k, m)| (format!("\\det J_{{({})}}", k.replace(' ', "")), latex(m))).collect();
    rows.extend(r.named.iter().map(|(name, f)| (latex(&Expr::Sym(*name)), latex(f))));
    let mut conditions: Vec<(String, String)> =
        r.common.iter().map(|(c, m)| (latex(c), format!("0{}", why(m)))).collect();
    conditions.extend(r.sets.iter().map(|(set, m)| {
        let (last, first) = set.split_last().expect("a set has members");
        let lhs: Vec<String> = first.iter().map(|e| format!("{} = 0,\\ ", latex(e))).collect();
        (format!("{}{}", lhs.concat(), latex(last)), format!("0{}", why(m)))
    }));
    if !r.enumerated {
        conditions.push(("\\det J_{(k)}".to_string(), "0 \\text{ for every } k".to_string()));
    }
    (rows, conditions)
}

/// The same as LaTeX: the minors and the named factors in one `aligned` block, the conditions in another.
#[must_use]
pub fn to_latex(rank: &RankConditions, meaning: Meaning<'_>) -> String {
    let (rows, conditions) = latex_rows(rank, meaning);
    let mut out = String::new();
    let _ =
        writeln!(out, "% J_(k): J without the columns of the joints k; rank J < 6 exactly where every det J_(k) = 0");
    push_aligned(&mut out, &rows);
    if !conditions.is_empty() {
        out.push_str("% singular where one of these holds\n");
        push_aligned(&mut out, &conditions);
    }
    out
}

fn push_aligned(out: &mut String, rows: &[(String, String)]) {
    out.push_str("\\begin{aligned}\n");
    for (i, (lhs, rhs)) in rows.iter().enumerate() {
        let end = if i + 1 < rows.len() { " \\\\" } else { "" };
        let _ = writeln!(out, "  {lhs} &= {rhs}{end}");
    }
    out.push_str("\\end{aligned}\n");
}
