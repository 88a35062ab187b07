//! The inverse-kinematics derivation ([`Ik`]) printed step by step, as text and as LaTeX, the way a model answer
//! to a homework problem reads: which equation is used, which unknown it gives, the formula, which sign choice
//! makes which branch.

use super::latex_layout::Equation;
use crate::ik::{ChainEquation, Entry, FactorName, Ik, Link, Source, Step, Term};
use crate::sym::{self, Expr, Name, Notation};
use std::fmt::Write;

/// The derivation in the text notation.
///
/// # Example
/// ```
/// let ik = kingen::ik::derive(&kingen::robot::builtin("planar2r").unwrap()).unwrap();
/// assert!(kingen::emit::ik_derivation::text(&ik).starts_with("Inverse kinematics of planar2r\n"));
/// ```
#[must_use]
pub fn text(ik: &Ik) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "Inverse kinematics of {}", ik.robot);
    let _ = writeln!(out, "Class: {}", ik.class_note);
    let _ = writeln!(out, "{}\n{}", inputs(ik, Notation::Text), branches_note(ik, Notation::Text));
    for (i, s) in ik.steps.iter().enumerate() {
        let _ = writeln!(out, "\nStep {}: {}", i + 1, s.title);
        let source = source(&s.source, Notation::Text);
        if s.equations.is_empty() {
            let _ = writeln!(out, "  {source}:");
        } else {
            let _ = writeln!(out, "  From {source}:");
            for (l, r) in &s.equations {
                let _ = writeln!(out, "    {} = {}", sym::text(l), sym::text(r));
            }
        }
        if let Some((l, r)) = new_pattern(s) {
            let end = if s.given.is_empty() { "." } else { "" };
            let _ = writeln!(out, "  This is {} = {}{end}", sym::text(l), sym::text(r));
        }
        if !s.given.is_empty() {
            let _ = writeln!(out, "  with");
            for (n, e) in &s.given {
                let _ = writeln!(out, "    {n} = {}", sym::text(e));
            }
        }
        if !s.equations.is_empty() {
            let _ = writeln!(out, "  so");
        }
        for (n, e) in &s.formula {
            let _ = writeln!(out, "    {n} = {}", sym::text(e));
        }
        if let Some(note) = &s.branch_note {
            let _ = writeln!(out, "  Note: {note}.");
        }
    }
    out
}

/// The derivation in LaTeX (a document body for amsmath, under its own heading).
#[must_use]
pub fn latex(ik: &Ik) -> String {
    let heading = format!("\\section*{{Inverse kinematics of {}}}\n", ik.robot.replace('_', "\\_"));
    heading + &latex_body(ik, &plain_align)
}

/// [`latex`] without its heading, every display set by `align` (the lecture notes break long rows to the page).
#[must_use]
pub fn latex_body(ik: &Ik, align: &dyn Fn(&[Equation]) -> String) -> String {
    let mut out = String::new();
    let name = |n: &Name| sym::latex_name(n.as_str());
    let _ = writeln!(out, "Class: {}\n", ik.class_note.latex());
    let _ = writeln!(out, "{}\n\n{}\n", inputs(ik, Notation::Latex), branches_note(ik, Notation::Latex));
    for (i, s) in ik.steps.iter().enumerate() {
        let _ = writeln!(out, "\\paragraph{{Step {}: {}.}}", i + 1, s.title.latex());
        let source = source(&s.source, Notation::Latex);
        if s.equations.is_empty() {
            let _ = writeln!(out, "{source}:");
        } else {
            let _ = writeln!(out, "From {source}:");
            let rows: Vec<Equation> =
                s.equations.iter().map(|(l, r)| Equation::new(sym::latex(l), sym::latex(r))).collect();
            out.push_str(&align(&rows));
        }
        if let Some((l, r)) = new_pattern(s) {
            let end = if s.given.is_empty() { "." } else { " with" };
            let _ = writeln!(out, "This is ${} = {}${end}", sym::latex(l), sym::latex(r));
        } else if !s.given.is_empty() {
            out.push_str("With\n");
        }
        if !s.given.is_empty() {
            let rows: Vec<Equation> = s.given.iter().map(|(n, e)| Equation::new(name(n), sym::latex(e))).collect();
            out.push_str(&align(&rows));
        }
        if !s.equations.is_empty() {
            out.push_str("so\n");
        }
        let rows: Vec<Equation> = s.formula.iter().map(|(n, e)| Equation::new(name(n), sym::latex(e))).collect();
        out.push_str(&align(&rows));
        if let Some(note) = &s.branch_note {
            let _ = writeln!(out, "Note: {}.", note.latex());
        }
        out.push('\n');
    }
    out
}

/// Rows in one `align*`, one per line, as they are.
fn plain_align(rows: &[Equation]) -> String {
    let mut out = String::from("\\begin{align*}\n");
    for (i, e) in rows.iter().enumerate() {
        let end = if i + 1 < rows.len() { " \\\\" } else { "" };
        let _ = writeln!(out, "  {} &= {}{end}", e.lhs, e.rhs);
    }
    out.push_str("\\end{align*}\n");
    out
}

/// What the program reads: the pose and the robot's parameters.
fn inputs(ik: &Ik, notation: Notation) -> String {
    let pose = match notation {
        Notation::Text => "[r11 r12 r13 px; r21 r22 r23 py; r31 r32 r33 pz; 0 0 0 1]",
        Notation::Latex => {
            "$T = \\begin{bmatrix} r_{11} & r_{12} & r_{13} & p_{x} \\\\ r_{21} & r_{22} & r_{23} & p_{y} \\\\ r_{31} & \
             r_{32} & r_{33} & p_{z} \\\\ 0 & 0 & 0 & 1 \\end{bmatrix}$"
        }
    };
    let list: Vec<String> = ik.parameters.iter().map(|p| inline_name(*p, notation)).collect();
    let parameters = if list.is_empty() { String::new() } else { format!(" and the parameters {}", list.join(", ")) };
    format!("Inputs: the pose {pose}{parameters}.")
}

fn branches_note(ik: &Ik, notation: Notation) -> String {
    let signs: Vec<String> = ik.signs.iter().map(|s| inline_name(*s, notation)).collect();
    if signs.is_empty() {
        return "One solution (no sign choices).".to_string();
    }
    format!(
        "Branches: {}, one per choice of the signs {}; branch b has the binary digits of b as the signs \
         (0 = +1, 1 = -1), {} the most significant.",
        ik.branches,
        signs.join(", "),
        signs[0]
    )
}

/// A name in running text: `sigma1`, `$\sigma_{1}$`.
fn inline_name(n: Name, notation: Notation) -> String {
    inline(&symbol(n.as_str(), notation), notation)
}

/// The step's pattern equation, unless it is the one equation shown above it (`wy*c1 - wx*s1 = d2` twice).
fn new_pattern(s: &Step) -> Option<&(Expr, Expr)> {
    let (l, r) = s.pattern.as_ref()?;
    let repeated =
        matches!(s.equations.as_slice(), [(el, er)] if sym::text(el) == sym::text(l) && sym::text(er) == sym::text(r));
    (!repeated).then_some(s.pattern.as_ref()?)
}

/// Where a step's equations come from, in running text: formulas in `$..$` in LaTeX.
fn source(source: &Source, n: Notation) -> String {
    match source {
        Source::Entries { entries, equation } => {
            format!("{} of {}", which(entries, n), inline(&chain_equation(equation, n), n))
        }
        Source::WristCentre { u, v } => format!(
            "It lies at {} in the tool frame (and at {} in frame 3), so {}",
            inline(&format!("u = {}", point(u, n)), n),
            inline(&format!("v = {}", point(v, n)), n),
            inline(&format!("w = p + {}", product(&["R", "u"], n)), n)
        ),
        Source::BaseCentre { axes, u, v, chain, first } => {
            let t_inverse = inverse_of_pose(n);
            format!(
                "Axes {} meet in one point, at {} in the base frame (and at {} in frame 3). Read backwards, {} is an \
                 arm whose last three axes meet there: its wrist centre, at {} in the tool frame, depends on {} only",
                numbers(axes),
                inline(&format!("u = {}", point(u, n)), n),
                inline(&format!("v = {}", point(v, n)), n),
                inline(&format!("{t_inverse} = {}", factors(chain, n)), n),
                inline(&format!("w = {} = {}", product(&[&t_inverse, "u"], n), product(&["R^T", "(u - p)"], n)), n),
                inline(&joints(first, n), n)
            )
        }
        Source::WristRotation { known, axes, reversed, r03_chain } => {
            let r03 = symbol("R_03", n);
            let rotation = if *reversed { "R^T" } else { "R" };
            let what = if *reversed { format!("axes {} make", numbers(axes)) } else { "the wrist makes".to_string() };
            let of = r03_chain
                .as_ref()
                .map(|c| format!(" ({} the rotation of {})", inline(&r03, n), inline(&factors(c, n), n)));
            format!(
                "With {} known, {} is the rotation {what}{}",
                inline(&joints(known, n), n),
                inline(&format!("M = {r03}^T {rotation}"), n),
                of.unwrap_or_default()
            )
        }
        Source::MeetingPoint { u, v } => format!(
            "Axes 2, 3, 4 are parallel and axes 5 and 6 meet, at {} in the tool frame (and at {} in frame 5); its \
             position {} depends on {} only",
            inline(&format!("u = {}", point(u, n)), n),
            inline(&format!("v = {}", point(v, n)), n),
            inline(&format!("w = p + {}", product(&["R", "u"], n)), n),
            match n {
                Notation::Text => "q1..q5",
                Notation::Latex => "$q_1, \\dots, q_5$",
            }
        ),
        Source::PlanarArm { motion } => format!(
            "With {} known, {} is the motion of a planar 3R arm; the entries that move",
            inline(&joints(&[1, 5, 6], n), n),
            inline(&format!("M = {}", chain_equation(motion, n)), n)
        ),
    }
}

/// A formula in running text: as it is in the text notation, in `$..$` in LaTeX.
fn inline(formula: &str, n: Notation) -> String {
    match n {
        Notation::Text => formula.to_string(),
        Notation::Latex => format!("${formula}$"),
    }
}

/// The joints `q6, q5, q4` (in LaTeX `q_6, q_5, q_4`).
fn joints(js: &[usize], n: Notation) -> String {
    let one = |j: &usize| match n {
        Notation::Text => format!("q{j}"),
        Notation::Latex => format!("q_{j}"),
    };
    js.iter().map(one).collect::<Vec<_>>().join(", ")
}

/// `inv(T)`, `T^{-1}`.
fn inverse_of_pose(n: Notation) -> String {
    match n {
        Notation::Text => "inv(T)".to_string(),
        Notation::Latex => "T^{-1}".to_string(),
    }
}

/// Factors already printed, as a product.
fn product(parts: &[&str], n: Notation) -> String {
    joined(parts.iter().map(ToString::to_string), n)
}

/// A symbol's name: `R_03`, `R_{03}`.
fn symbol(s: &str, n: Notation) -> String {
    match n {
        Notation::Text => s.to_string(),
        Notation::Latex => sym::latex_name(s),
    }
}

fn numbers(ns: &[usize]) -> String {
    ns.iter().map(ToString::to_string).collect::<Vec<_>>().join(", ")
}

/// `(x, y, z)`.
fn point(v: &[Expr; 3], notation: Notation) -> String {
    let parts: Vec<String> = v.iter().map(|x| expr(x, notation)).collect();
    format!("({})", parts.join(", "))
}

fn expr(e: &Expr, notation: Notation) -> String {
    match notation {
        Notation::Text => sym::text(e),
        Notation::Latex => sym::latex(e),
    }
}

/// Which entries: `entry (1,3)`, `entries (1,4) and (2,4)`, `the squared length |x,y|^2 and entry z`.
fn which(entries: &[Entry], notation: Notation) -> String {
    let shown: Vec<String> = entries.iter().map(entry).collect();
    if entries.iter().all(|e| !matches!(e, Entry::SquaredLength(_))) {
        return if shown.len() == 1 {
            format!("entry {}", shown[0])
        } else {
            format!("entries {}", shown.join(" and "))
        };
    }
    let parts: Vec<String> = entries
        .iter()
        .zip(&shown)
        .map(|(e, s)| match e {
            Entry::SquaredLength(_) => format!("the squared length {}", inline(s, notation)),
            _ => format!("entry {s}"),
        })
        .collect();
    parts.join(" and ")
}

/// An entry, the same in both notations: `(1,3)`, `x`, `|x,y|^2`.
fn entry(e: &Entry) -> String {
    const AXES: [&str; 3] = ["x", "y", "z"];
    match e {
        Entry::Matrix(r, c) => format!("({r},{c})"),
        Entry::Coordinate(i) => AXES[*i].to_string(),
        Entry::SquaredLength(axes) => {
            let names: Vec<&str> = axes.iter().map(|&i| AXES[i]).collect();
            format!("|{}|^2", names.join(","))
        }
    }
}

/// `inv(A1)*w = A2*A3*v`, `A_{1}^{-1} w = A_{2} A_{3} v`.
fn chain_equation(e: &ChainEquation, notation: Notation) -> String {
    format!("{} = {}", side(&e.lhs, notation), side(&e.rhs, notation))
}

/// A product: `*` between factors in text, a space in LaTeX.
fn joined(parts: impl Iterator<Item = String>, notation: Notation) -> String {
    parts.collect::<Vec<_>>().join(match notation {
        Notation::Text => "*",
        Notation::Latex => " ",
    })
}

fn side(terms: &[Term], notation: Notation) -> String {
    joined(terms.iter().map(|t| term(t, notation)), notation)
}

fn term(t: &Term, notation: Notation) -> String {
    match (t, notation) {
        (Term::Factor(f), _) => factor(f, notation),
        (Term::InverseOf(fs), Notation::Text) => format!("inv({})", factors(fs, notation)),
        (Term::InverseOf(fs), Notation::Latex) => format!("({})^{{-1}}", factors(fs, notation)),
        (Term::Symbol(n), _) => symbol(n.as_str(), notation),
    }
}

fn factors(fs: &[FactorName], notation: Notation) -> String {
    joined(fs.iter().map(|f| factor(f, notation)), notation)
}

/// A factor: `A1`, `A2*A3`, `inv(A6)` in text; `A_{1}`, `(A_{2} A_{3})`, `A_{6}^{-1}` in LaTeX.
fn factor(f: &FactorName, notation: Notation) -> String {
    let links = joined(f.links.iter().map(|l| link(*l, notation)), notation);
    match notation {
        Notation::Text if f.inverse => format!("inv({links})"),
        Notation::Text => links,
        Notation::Latex => {
            let body = if f.links.len() == 1 { links } else { format!("({links})") };
            if f.inverse {
                format!("{body}^{{-1}}")
            } else {
                body
            }
        }
    }
}

fn link(l: Link, notation: Notation) -> String {
    match (l, notation) {
        (Link::Joint(i), Notation::Text) => format!("A{i}"),
        (Link::Joint(i), Notation::Latex) => format!("A_{{{i}}}"),
        (Link::Base, Notation::Text) => "Base".to_string(),
        (Link::Base, Notation::Latex) => "T_{\\mathrm{base}}".to_string(),
        (Link::Tool, Notation::Text) => "Tool".to_string(),
        (Link::Tool, Notation::Latex) => "T_{\\mathrm{tool}}".to_string(),
    }
}
