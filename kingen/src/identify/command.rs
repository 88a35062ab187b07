//! `kingen identify ROBOT`: the base parameters and how the standard ones fold into them, as text, LaTeX or
//! JSON.

use super::{identify, BaseParameters, Identification};
use crate::cli::{CliResult, Format};
use crate::emit::{latex, text};
use crate::sym::{Expr, Name};
use std::fmt::Write;

/// A base parameter's combination `pi_j + sum c_k pi_k`, with each parameter printed by `symbol`.
fn combination(base: &BaseParameters, index: usize, symbol: &dyn Fn(usize) -> Expr) -> Expr {
    let b = &base.base[index];
    let mut terms = vec![symbol(b.leader)];
    terms.extend(b.folded.iter().map(|(k, c)| Expr::mul(vec![c.to_expr(), symbol(*k)])));
    Expr::add(terms)
}

/// A parameter's name in LaTeX: `ZZ2R -> \mathrm{ZZ}_{2R}`.
fn latex_parameter(name: &str) -> String {
    let split = name.find(|c: char| c.is_ascii_digit()).unwrap_or(name.len());
    let (head, tail) = name.split_at(split);
    if tail.is_empty() {
        format!("\\mathrm{{{head}}}")
    } else {
        format!("\\mathrm{{{head}}}_{{{tail}}}")
    }
}

/// A stand-in symbol for parameter `k` in LaTeX, replaced by its name after printing (the printer would read
/// `ZZ2` as `Z` with index `Z2`); no robot constant is spelled like it.
fn placeholder(k: usize) -> Name {
    Name::raw(&format!("Wkgparam{k}"))
}

fn latex_combination(base: &BaseParameters, index: usize) -> String {
    let mut s = latex(&combination(base, index, &|k| Expr::Sym(placeholder(k))));
    for k in (0..base.parameters.len()).rev() {
        s = s.replace(&format!("W_{{kgparam{k}}}"), &latex_parameter(base.parameters[k].as_str()));
    }
    s
}

fn names(base: &BaseParameters, columns: &[usize]) -> Vec<String> {
    columns.iter().map(|k| base.parameters[*k].as_str().to_string()).collect()
}

/// The base parameters of an identification, printed.
///
/// # Errors
/// For the Rust format, which this command does not print.
pub fn print_base_parameters(robot: &str, id: &Identification, format: Format) -> CliResult {
    let base = &id.base;
    let text_symbol = |k: usize| Expr::Sym(base.parameters[k]);
    let mut out = String::new();
    match format {
        Format::Text => {
            let _ = writeln!(
                out,
                "{robot}: {} standard parameters, {} base parameters",
                base.parameters.len(),
                base.base.len()
            );
            for (i, b) in base.base.iter().enumerate() {
                let _ = writeln!(out, "{} = {}", b.name, text(&combination(base, i, &text_symbol)));
            }
            if !base.unidentifiable.is_empty() {
                let _ = writeln!(out, "no effect on the torques: {}", names(base, &base.unidentifiable).join(" "));
            }
        }
        Format::Latex => {
            out.push_str("\\begin{align*}\n");
            let rows: Vec<String> = (0..base.base.len())
                .map(|i| format!("{} &= {}", latex_parameter(&base.base[i].name), latex_combination(base, i)))
                .collect();
            out.push_str(&rows.join(" \\\\\n"));
            out.push_str("\n\\end{align*}\n");
        }
        Format::Json => {
            let list: Vec<serde_json::Value> = (0..base.base.len())
                .map(|i| {
                    serde_json::json!({
                        "name": base.base[i].name,
                        "combination": text(&combination(base, i, &text_symbol)),
                    })
                })
                .collect();
            let json = serde_json::json!({
                "robot": robot,
                "standard_parameters": names(base, &(0..base.parameters.len()).collect::<Vec<_>>()),
                "base_parameters": list,
                "unidentifiable": names(base, &base.unidentifiable),
            });
            let _ = writeln!(out, "{}", serde_json::to_string_pretty(&json).expect("strings serialise"));
        }
        Format::Rust => {
            return Err("kingen identify prints text, latex or json; `kingen rust ROBOT --what \
                        regressor,base_regressor` generates the kernels"
                .into())
        }
    }
    Ok(out)
}

/// `kingen identify ROBOT [--format ..] [--data samples.csv]`.
///
/// # Errors
/// An unknown robot, a kinematic parameter that is not a polynomial, the Rust format, a bad data file.
pub fn identify_command(name: &str, format: Format, data: Option<&str>) -> CliResult {
    let robot = crate::cli::robot(name)?;
    let id = identify(&robot)?;
    match data {
        None => print_base_parameters(&robot.name, &id, format),
        Some(path) => Err(format!("--data {path}: estimation from data is not available yet")),
    }
}
