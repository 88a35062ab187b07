//! Emitters: text and LaTeX printing of expressions and programs; Rust, C, NumPy, MATLAB and SymPy source.

pub mod base_parameters;
mod batch;
pub mod c;
pub mod dh_table;
pub mod ik_derivation;
pub mod infix;
pub mod matlab;
pub mod module;
pub mod python;
pub mod rank;
pub mod rust;
pub mod sympy;

pub use crate::sym::{latex, latex_name, text, Notation, Printer};
pub mod draw;
pub mod latex_layout;
pub mod notes;
pub mod rotation;
