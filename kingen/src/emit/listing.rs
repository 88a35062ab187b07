//! Named closed forms and straight-line programs as listings: one line per entry (text), an amsmath `aligned`
//! block (LaTeX) or a JSON object, with the operation count where asked. What `kingen fk`, `jacobian`,
//! `statics` and `dynamics` print.

use crate::sym::{latex, text, Decimals, Expr, Notation, Printer, Program};
use std::fmt::Write;

/// The formats a listing prints in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Listing {
    /// The seed notation, one line per entry.
    Text,
    /// An amsmath `aligned` block.
    Latex,
    /// A JSON object.
    Json,
}

/// An entry as printed: its presented form, or only its size when it is too large to be worth reading.
pub enum Shown {
    /// The presented form.
    Form(Expr),
    /// The number of terms of the expanded form.
    TooLarge(usize),
}

/// The most terms of an expanded closed form `kingen dynamics` presents by default (the PUMA 560's largest has
/// 313; a Panda's Coriolis terms have up to 8,497, which print as 200 kB lines and take seconds to factor).
pub const MAX_PRESENTED_TERMS: usize = 400;

fn too_large_note(n: &str, terms: usize) -> String {
    format!("{n}: {terms} terms, too large to be worth reading (--full prints it; `kingen rust` and `kingen eval` compute it)")
}

fn ops_line(p: &Program) -> String {
    let c = p.op_count();
    format!("{c} ({} bindings)", p.lets.len())
}

fn ops_json(p: &Program) -> serde_json::Value {
    let c = p.op_count();
    serde_json::json!({ "mul": c.muls, "add": c.adds, "neg": c.negs, "trig": c.trig, "bindings": p.lets.len() })
}

/// Named entries (names through `latex_name` in LaTeX); with `ops`, the operation count of that program after
/// them (a comment, or the key `ops`).
#[must_use]
pub fn named(
    entries: &[(String, Shown)],
    listing: Listing,
    latex_name: &dyn Fn(&str) -> String,
    ops: Option<&Program>,
) -> String {
    let mut out = String::new();
    match listing {
        Listing::Text => {
            for (n, e) in entries {
                let _ = match e {
                    Shown::Form(e) => writeln!(out, "{n} = {}", text(e)),
                    Shown::TooLarge(terms) => writeln!(out, "# {}", too_large_note(n, *terms)),
                };
            }
            if let Some(p) = ops {
                let _ = writeln!(out, "# ops: {}", ops_line(p));
            }
        }
        Listing::Latex => {
            out.push_str("\\begin{aligned}\n");
            let forms = entries.iter().filter(|(_, e)| matches!(e, Shown::Form(_))).count();
            let mut printed = 0;
            for (n, e) in entries {
                match e {
                    Shown::Form(e) => {
                        printed += 1;
                        let end = if printed < forms { " \\\\" } else { "" };
                        let _ = writeln!(out, "  {} &= {}{end}", latex_name(n), latex(e));
                    }
                    Shown::TooLarge(terms) => {
                        let _ = writeln!(out, "  % {}", too_large_note(n, *terms));
                    }
                }
            }
            out.push_str("\\end{aligned}\n");
            if let Some(p) = ops {
                let _ = writeln!(out, "% ops: {}", ops_line(p));
            }
        }
        Listing::Json => {
            let mut map: serde_json::Map<String, serde_json::Value> = serde_json::Map::new();
            let mut sizes: serde_json::Map<String, serde_json::Value> = serde_json::Map::new();
            for (n, e) in entries {
                match e {
                    Shown::Form(e) => {
                        map.insert(n.clone(), serde_json::Value::String(text(e)));
                    }
                    Shown::TooLarge(terms) => {
                        map.insert(n.clone(), serde_json::Value::Null);
                        sizes.insert(n.clone(), serde_json::json!(terms));
                    }
                }
            }
            if !sizes.is_empty() {
                map.insert("too_large_terms".into(), serde_json::Value::Object(sizes));
            }
            if let Some(p) = ops {
                map.insert("ops".into(), ops_json(p));
            }
            let _ = writeln!(out, "{}", serde_json::to_string_pretty(&map).expect("strings serialise"));
        }
    }
    out
}

/// A straight-line program as `t{i} = ..` lines and its outputs (text), an `aligned` block (LaTeX) or its
/// inputs, bindings and outputs (JSON); with `stats`, its operation count.
#[must_use]
pub fn program(p: &Program, listing: Listing, stats: bool) -> String {
    let mut out = String::new();
    match listing {
        Listing::Text => {
            for (i, l) in p.lets.iter().enumerate() {
                let _ = writeln!(out, "t{i} = {}", text(l));
            }
            for o in &p.outputs {
                let _ = writeln!(out, "{} = {}", o.name, text(&o.expr));
            }
            if stats {
                let _ = writeln!(out, "# ops: {}", ops_line(p));
            }
        }
        Listing::Latex => {
            let var = |i: usize| format!("t_{{{i}}}");
            let printer = Printer { notation: Notation::Latex, decimals: Decimals::Measured, var_name: &var };
            let rows: Vec<(String, String)> = p
                .lets
                .iter()
                .enumerate()
                .map(|(i, l)| (var(i), printer.print(l)))
                .chain(p.outputs.iter().map(|o| (crate::sym::latex_name(&o.name), printer.print(&o.expr))))
                .collect();
            out.push_str("\\begin{aligned}\n");
            for (i, (n, e)) in rows.iter().enumerate() {
                let end = if i + 1 < rows.len() { " \\\\" } else { "" };
                let _ = writeln!(out, "  {n} &= {e}{end}");
            }
            out.push_str("\\end{aligned}\n");
            if stats {
                let _ = writeln!(out, "% ops: {}", ops_line(p));
            }
        }
        Listing::Json => {
            let mut outputs = serde_json::Map::new();
            for o in &p.outputs {
                outputs.insert(o.name.clone(), serde_json::Value::String(text(&o.expr)));
            }
            let mut map = serde_json::Map::new();
            map.insert("inputs".into(), p.inputs.iter().map(|n| n.to_string()).collect());
            map.insert("lets".into(), p.lets.iter().map(text).collect());
            map.insert("outputs".into(), serde_json::Value::Object(outputs));
            if stats {
                map.insert("ops".into(), ops_json(p));
            }
            let _ = writeln!(out, "{}", serde_json::to_string_pretty(&map).expect("strings serialise"));
        }
    }
    out
}
