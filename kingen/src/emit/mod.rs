//! Emitters: text and LaTeX printing of expressions and programs; Rust, C, NumPy, MATLAB and SymPy source.

pub mod base_parameters;
mod batch;
pub mod c;
pub mod dh_table;
pub mod evaluation;
pub mod ik_derivation;
pub mod infix;
pub mod jacobian_inverse;
pub mod matlab;
pub mod module;
pub mod pose_solutions;
pub mod python;
pub mod rank;
pub mod rust;
mod sum;
pub mod sympy;
mod truth;

pub use crate::sym::{latex, latex_name, text, Notation, Printer};
pub mod draw;
pub mod latex_layout;
pub mod listing;
pub mod notes;
pub mod rotation;
pub mod rotation_derivation;
pub mod singularity_report;

/// A matrix or vector entry's name in LaTeX, its indices as a subscript: `M12 -> M_{12}`, `J1_10 -> J_{1,10}`,
/// `tau2 -> \tau_{2}`, `adj12 -> (\operatorname{adj} J)_{12}`.
pub fn latex_entry_name(n: &str) -> String {
    let (head, digits) = n.split_at(n.trim_end_matches(|c: char| c.is_ascii_digit() || c == '_').len());
    let digits = digits.replace('_', ",");
    match head {
        "tau" => format!("\\tau_{{{digits}}}"),
        "adj" => format!("(\\operatorname{{adj}} J)_{{{digits}}}"),
        h => format!("{h}_{{{digits}}}"),
    }
}
