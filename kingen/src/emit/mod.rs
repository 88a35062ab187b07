//! Emitters: text and LaTeX printing of expressions and programs, Rust source.

pub mod precedence;
mod print;

pub use print::{latex, latex_name, text, Notation, Printer};
pub mod latex_layout;
pub mod draw;
pub mod notes;
