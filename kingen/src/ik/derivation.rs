//! A derivation as a list of steps, printed in text and LaTeX the way a model answer to a homework problem reads:
//! which equation is used, which unknown it gives, the formula, which sign choice makes which branch.

use super::Ik;
use crate::emit::{latex, latex_name, text};
use crate::sym::{Angle, Expr, Name};
use std::fmt::Write;

/// One step of a derivation.
#[derive(Clone, Debug)]
pub struct Step {
    /// A short heading: `q1`, `the wrist centre`.
    pub title: String,
    /// What the step determines: one joint variable, or named intermediate quantities (`wx`, `wy`, `wz`).
    pub unknown: Vec<Name>,
    /// Where its equations come from, in text and in LaTeX, e.g. `entry z of inv(A1)*w = A2*A3*v`.
    pub source: (String, String),
    /// The equations used, `lhs = rhs`, as the forward kinematics gives them.
    pub equations: Vec<(Expr, Expr)>,
    /// The pattern recognised in them, written with the abbreviations of `given`: `A_1*c1 + B_1*s1 = D_1`.
    pub pattern: Option<(Expr, Expr)>,
    /// The abbreviations the formula uses, in order.
    pub given: Vec<(Name, Expr)>,
    /// The result: each unknown's closed form, in terms of `given`, the inputs and earlier unknowns.
    pub formula: Vec<(Name, Expr)>,
    /// Which sign choice makes which branch, what a solution needs, the convention where it is undetermined.
    pub branch_note: Option<Note>,
    /// The sign symbol of a branching step (`sigma1`), `None` for a step with one solution.
    pub sign: Option<Name>,
    /// How the program computes the step.
    pub(crate) eval: Eval,
}

/// A remark mixing words and formulas, printable in both notations.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Note(pub Vec<Piece>);

/// A part of a [`Note`].
#[derive(Clone, Debug, PartialEq)]
pub enum Piece {
    /// Plain words.
    Words(String),
    /// A formula.
    Math(Expr),
    /// `lhs = rhs` (`false`) or `lhs >= rhs` (`true`).
    Relation(Expr, bool, Expr),
}

impl Note {
    /// Appends words.
    #[must_use]
    pub fn words(mut self, w: &str) -> Note {
        self.0.push(Piece::Words(w.to_string()));
        self
    }
    /// Appends a formula.
    #[must_use]
    pub fn math(mut self, e: Expr) -> Note {
        self.0.push(Piece::Math(e));
        self
    }
    /// Appends `lhs = rhs`.
    #[must_use]
    pub fn equals(mut self, lhs: Expr, rhs: Expr) -> Note {
        self.0.push(Piece::Relation(lhs, false, rhs));
        self
    }
    /// Appends `lhs >= rhs`.
    #[must_use]
    pub fn at_least(mut self, lhs: Expr, rhs: Expr) -> Note {
        self.0.push(Piece::Relation(lhs, true, rhs));
        self
    }
    /// The note in the text notation.
    #[must_use]
    pub fn text(&self) -> String {
        self.0
            .iter()
            .map(|p| match p {
                Piece::Words(w) => w.clone(),
                Piece::Math(e) => text(e),
                Piece::Relation(l, ge, r) => format!("{} {} {}", text(l), if *ge { ">=" } else { "=" }, text(r)),
            })
            .collect()
    }
    /// The note in LaTeX (formulas in `$..$`).
    #[must_use]
    pub fn latex(&self) -> String {
        self.0
            .iter()
            .map(|p| match p {
                Piece::Words(w) => w.replace('_', "\\_"),
                Piece::Math(e) => format!("${}$", latex(e)),
                Piece::Relation(l, ge, r) => format!("${} {} {}$", latex(l), if *ge { "\\ge" } else { "=" }, latex(r)),
            })
            .collect()
    }
}

/// What the program computes for a step: bindings in order (the formula with every root clamped, `sqrt(max(0,
/// x))`, and singular guards) and the conditions (each 1 or 0) a branch needs to be valid.
#[derive(Clone, Debug, Default)]
pub(crate) struct Eval {
    pub lets: Vec<(Name, Expr)>,
    pub conditions: Vec<Expr>,
    /// `Some((K, u))` when the step reads off an angle sum: its unknown's binding is `atan2(..)` of `u q + K`
    /// (`u` = 1 or -1), and the program subtracts `K` (a sum of solved joints), multiplies by `u` and brings `q`
    /// back into `(-pi, pi]`.
    pub sum: Option<(Angle, i64)>,
    /// `Some(h)` when the step's angle `atan2(y, x)` has `|(x, y)| = h` by construction (`a c + b s = d` solved
    /// with its root: `h = a^2 + b^2` wherever the root is real), so the program takes its cosine and sine as
    /// `x/h`, `y/h` without a square root (where the root is not real the branch is invalid anyway).
    pub norm: Option<Expr>,
}

impl Step {
    /// A step defining named quantities (no branch, no condition).
    pub(crate) fn define(title: &str, source: (String, String), entries: Vec<(Name, Expr)>) -> Step {
        Step {
            title: title.to_string(),
            unknown: entries.iter().map(|(n, _)| *n).collect(),
            source,
            equations: Vec::new(),
            pattern: None,
            given: Vec::new(),
            formula: entries.clone(),
            branch_note: None,
            sign: None,
            eval: Eval { lets: entries, conditions: Vec::new(), sum: None, norm: None },
        }
    }
}

/// The derivation in the text notation.
#[must_use]
pub fn to_text(ik: &Ik) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "Inverse kinematics of {}", ik.robot);
    let _ = writeln!(out, "Class: {}", ik.class_note);
    let _ = writeln!(
        out,
        "Inputs: the pose [r11 r12 r13 px; r21 r22 r23 py; r31 r32 r33 pz; 0 0 0 1]{}.",
        params_note(ik, false)
    );
    let _ = writeln!(out, "{}", branches_note(ik, false));
    for (i, s) in ik.steps.iter().enumerate() {
        let _ = writeln!(out, "\nStep {}: {}", i + 1, s.title);
        if s.equations.is_empty() {
            let _ = writeln!(out, "  {}:", s.source.0);
        } else {
            let _ = writeln!(out, "  From {}:", s.source.0);
            for (l, r) in &s.equations {
                let _ = writeln!(out, "    {} = {}", text(l), text(r));
            }
        }
        if let Some((l, r)) = new_pattern(s) {
            let _ = writeln!(out, "  This is {} = {}{}", text(l), text(r), if s.given.is_empty() { "." } else { "" });
        }
        if !s.given.is_empty() {
            let _ = writeln!(out, "  with");
            for (n, e) in &s.given {
                let _ = writeln!(out, "    {n} = {}", text(e));
            }
        }
        if !s.equations.is_empty() {
            let _ = writeln!(out, "  so");
        }
        for (n, e) in &s.formula {
            let _ = writeln!(out, "    {n} = {}", text(e));
        }
        if let Some(note) = &s.branch_note {
            let _ = writeln!(out, "  Note: {}.", note.text());
        }
    }
    out
}

/// The derivation in LaTeX (a document body for amsmath).
#[must_use]
pub fn to_latex(ik: &Ik) -> String {
    let mut out = String::new();
    let name = |n: &Name| latex_name(n.as_str());
    let align = |out: &mut String, rows: &[(String, String)]| {
        out.push_str("\\begin{align*}\n");
        for (i, (l, r)) in rows.iter().enumerate() {
            let end = if i + 1 < rows.len() { " \\\\" } else { "" };
            let _ = writeln!(out, "  {l} &= {r}{end}");
        }
        out.push_str("\\end{align*}\n");
    };
    let _ = writeln!(out, "\\section*{{Inverse kinematics of {}}}", ik.robot.replace('_', "\\_"));
    let _ = writeln!(out, "Class: {}\n", text_with_math(&ik.class_note));
    let _ = writeln!(
        out,
        "Inputs: the pose $T = \\begin{{bmatrix}} r_{{11}} & r_{{12}} & r_{{13}} & p_{{x}} \\\\ r_{{21}} & r_{{22}} & r_{{23}} & p_{{y}} \\\\ r_{{31}} & r_{{32}} & r_{{33}} & p_{{z}} \\\\ 0 & 0 & 0 & 1 \\end{{bmatrix}}${}.\n",
        params_note(ik, true)
    );
    let _ = writeln!(out, "{}\n", branches_note(ik, true));
    for (i, s) in ik.steps.iter().enumerate() {
        let title = match s.unknown.as_slice() {
            [n] if s.title == n.as_str() => format!("${}$", name(n)),
            _ => s.title.clone(),
        };
        let _ = writeln!(out, "\\paragraph{{Step {}: {title}.}}", i + 1);
        if s.equations.is_empty() {
            let _ = writeln!(out, "{}:", s.source.1);
        } else {
            let _ = writeln!(out, "From {}:", s.source.1);
            let rows: Vec<(String, String)> = s.equations.iter().map(|(l, r)| (latex(l), latex(r))).collect();
            align(&mut out, &rows);
        }
        if let Some((l, r)) = new_pattern(s) {
            let _ = writeln!(
                out,
                "This is ${} = {}${}",
                latex(l),
                latex(r),
                if s.given.is_empty() { "." } else { " with" }
            );
        } else if !s.given.is_empty() {
            out.push_str("With\n");
        }
        if !s.given.is_empty() {
            let rows: Vec<(String, String)> = s.given.iter().map(|(n, e)| (name(n), latex(e))).collect();
            align(&mut out, &rows);
        }
        if !s.equations.is_empty() {
            out.push_str("so\n");
        }
        let rows: Vec<(String, String)> = s.formula.iter().map(|(n, e)| (name(n), latex(e))).collect();
        align(&mut out, &rows);
        if let Some(note) = &s.branch_note {
            let _ = writeln!(out, "Note: {}.", note.latex());
        }
        out.push('\n');
    }
    out
}

fn params_note(ik: &Ik, tex: bool) -> String {
    if ik.parameters.is_empty() {
        return String::new();
    }
    let list: Vec<String> = ik
        .parameters
        .iter()
        .map(|p| if tex { format!("${}$", latex_name(p.as_str())) } else { p.to_string() })
        .collect();
    format!(" and the parameters {}", list.join(", "))
}

fn branches_note(ik: &Ik, tex: bool) -> String {
    let signs: Vec<String> =
        ik.signs.iter().map(|s| if tex { format!("${}$", latex_name(s.as_str())) } else { s.to_string() }).collect();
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

/// Plain prose for LaTeX: words such as `q1`, `R_36`, `R_03^T` become math (`$q_{1}$`, `$R_{36}$`,
/// `$R_{03}^{T}$`) and any other `_`, `^`, `&`, `%`, `#` is escaped, so the class note compiles.
fn text_with_math(s: &str) -> String {
    s.split(' ')
        .map(|word| {
            let core = word.trim_end_matches([',', '.', ':', ';', ')']);
            let punct = &word[core.len()..];
            let (core, open) = match core.strip_prefix('(') {
                Some(c) => (c, "("),
                None => (core, ""),
            };
            let (body, transpose) = match core.strip_suffix("^T") {
                Some(b) => (b, "^{T}"),
                None => (core, ""),
            };
            let head = body.trim_end_matches(|c: char| c.is_ascii_digit());
            let digits = &body[head.len()..];
            let head_clean = head.trim_end_matches('_');
            let is_symbol = !digits.is_empty()
                && !head_clean.is_empty()
                && head_clean.len() <= 2
                && head_clean.chars().all(|c| c.is_ascii_alphabetic());
            if is_symbol {
                format!("{open}${head_clean}_{{{digits}}}{transpose}${punct}")
            } else {
                word.replace('\\', "\\textbackslash{}")
                    .replace('_', "\\_")
                    .replace('^', "\\^{}")
                    .replace('&', "\\&")
                    .replace('%', "\\%")
                    .replace('#', "\\#")
            }
        })
        .collect::<Vec<_>>()
        .join(" ")
}

/// The step's pattern equation, unless it is the one equation shown above it (`wy*c1 - wx*s1 = d2` twice).
fn new_pattern(s: &Step) -> Option<&(Expr, Expr)> {
    let (l, r) = s.pattern.as_ref()?;
    let repeated = matches!(s.equations.as_slice(), [(el, er)] if text(el) == text(l) && text(er) == text(r));
    (!repeated).then_some(s.pattern.as_ref()?)
}
