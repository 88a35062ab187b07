//! The robot model: DH tables in the standard and modified conventions, robot files, the built-in library.

mod bind;
mod builtin;
mod chain;
mod dh;
mod file;

pub use builtin::{builtin, builtin_names, load, BUILTIN};
pub use chain::{elementary_motion, parse_chain, Axis, ChainError, Elementary, Motion};
pub use dh::{Convention, Inertial, Joint, JointKind, Robot};
pub use file::{parse_robot, RobotFileError};
