//! The algebra, knowing nothing of robots.
//!
//! - [`Q`]: exact rationals of any size; [`Name`]: symbol names.
//! - [`Poly`]: sparse polynomials over any atom; [`TrigPoly`]: the canonical algebra of symbols and `cos`/`sin`
//!   of single angles with `s^2 + c^2 = 1` applied, whose `==` decides equality exactly.
//! - [`Expr`]: general expression trees (division, `sqrt`, `atan2`), [`parse`]d from and printed to text.
//! - [`Matrix`], [`Value`], [`parse_value`]: exact matrices and the expression language of `kingen check`.
//! - presentation: [`present`] (angle-sum compaction and factoring), [`Program`] (common subexpressions), [`OpCount`].

pub mod budget;
mod derivative;
mod divide;
mod expr;
mod like_terms;
mod matrix;
pub(crate) mod name;
mod negation;
mod note;
mod ops;
mod parse;
mod poly;
mod precedence;
mod present;
mod print;
pub(crate) mod program;
mod rational;
mod regroup;
mod share;
pub(crate) mod trig;

pub use expr::{Angle, Expr, Func};
pub use matrix::{parse_value, Matrix, MatrixFunctions, Value};
pub use name::{Name, DET_M};
pub use note::{Note, Piece, Rel};
pub use ops::OpCount;
pub use parse::{parse, ParseError};
pub use poly::{Mono, Poly};
pub use present::{compact, factor, present, to_display, DAtom, DPoly};
pub use print::{latex, latex_in_decimals, latex_name, text, text_in_decimals, Decimals, Notation, Printer};
pub use program::{Output, Program};
pub use rational::Q;
pub use trig::{pi_name, Atom, TrigPoly};
