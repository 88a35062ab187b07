//! The regressor's closed forms, printed: every non-zero entry of the base regressor `Y_b` (or of the full `Y`),
//! named by its row and the parameter its column multiplies, so that `tau_i = sum_k Y_i[k] pi_k` reads off the
//! page; in text, LaTeX or JSON.

use super::Identification;
use crate::cli::{CliResult, Format};
use crate::dynamics::drive_parameters::rate_steps_as_calls;
use crate::emit::base_parameters::latex_parameter;
use crate::emit::{latex, text};
use crate::sym::present;
use std::fmt::Write;

/// Which regressor `kingen identify --regressor` prints.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RegressorColumns {
    /// `Y_b`, one column per base parameter (named after it: `ZZ1R`).
    Base,
    /// `Y`, one column per standard (and drive) parameter.
    Full,
}

/// The non-zero entries of the chosen regressor, printed.
///
/// # Errors
/// For the Rust format (the kernels come from `kingen rust --what regressor,base_regressor`).
pub fn print_regressor(robot: &str, id: &Identification, which: RegressorColumns, format: Format) -> CliResult {
    let columns: Vec<(String, usize)> = match which {
        RegressorColumns::Base => id.base.base.iter().map(|b| (b.name.clone(), b.leader)).collect(),
        RegressorColumns::Full => {
            id.base.parameters.iter().enumerate().map(|(j, n)| (n.as_str().to_string(), j)).collect()
        }
    };
    let rows = id.columns.first().map_or(0, Vec::len);
    // (row, parameter, closed form), row by row
    let mut entries = Vec::new();
    for i in 0..rows {
        for (name, j) in &columns {
            let p = &id.columns[*j][i];
            if !p.is_zero() {
                entries.push((i + 1, name.as_str(), rate_steps_as_calls(&present(p))));
            }
        }
    }
    let (symbol, what) = match which {
        RegressorColumns::Base => ("Y_b", "tau = Y_b pi_b"),
        RegressorColumns::Full => ("Y", "tau = Y pi"),
    };
    let mut out = String::new();
    match format {
        Format::Text => {
            let _ = writeln!(
                out,
                "{robot}: {symbol}, {rows} x {} ({what}), {} non-zero entries",
                columns.len(),
                entries.len()
            );
            for (i, name, e) in &entries {
                let _ = writeln!(out, "{symbol}[{i}, {name}] = {}", text(e));
            }
        }
        Format::Latex => {
            let head = if which == RegressorColumns::Base { "Y_{b," } else { "Y_{" };
            out.push_str("\\begin{align*}\n");
            let lines: Vec<String> = entries
                .iter()
                .map(|(i, name, e)| format!("{head}{i},{}}} &= {}", latex_parameter(name), latex(e)))
                .collect();
            out.push_str(&lines.join(" \\\\\n"));
            out.push_str("\n\\end{align*}\n");
        }
        Format::Json => {
            let list: Vec<serde_json::Value> = entries
                .iter()
                .map(|(i, name, e)| serde_json::json!({"row": i, "parameter": name, "value": text(e)}))
                .collect();
            let json = serde_json::json!({
                "robot": robot,
                "regressor": symbol,
                "rows": rows,
                "parameters": columns.iter().map(|(n, _)| n.clone()).collect::<Vec<_>>(),
                "entries": list,
            });
            let _ = writeln!(out, "{}", serde_json::to_string_pretty(&json).expect("strings serialise"));
        }
        Format::Rust => {
            return Err("kingen identify --regressor prints text, latex or json; `kingen rust ROBOT --what \
                        regressor,base_regressor` generates the kernels"
                .into())
        }
    }
    Ok(out)
}
