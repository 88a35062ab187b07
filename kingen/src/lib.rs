//! kingen derives the closed forms of robot-arm kinematics and dynamics symbolically from a Denavit–Hartenberg
//! table, prints them as text and LaTeX, and generates branch-free Rust kernels from them.
//!
//! Data flows one way: [`robot`] (a DH table) → derivations ([`kinematics`]) on the exact algebra of [`sym`] →
//! presentation (compaction, factoring, common subexpressions) into one straight-line [`sym::Program`] →
//! emitters ([`emit`]: text, LaTeX, Rust) and the evaluator. [`numeric`] is the independent reference path.
#![warn(missing_docs)]

pub mod build;
pub mod cli;
pub mod cli_emit;
pub mod dynamics;
pub mod emit;
pub mod fastmath;
pub mod identify;
pub mod ik;
pub mod kinematics;
pub mod numeric;
pub mod robot;
pub mod sym;
