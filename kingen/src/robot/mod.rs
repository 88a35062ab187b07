//! The robot model: DH tables in the standard and modified conventions, robot files, the built-in library.

mod bind;
mod builtin;
mod dh;
mod file;

pub use builtin::{builtin, builtin_names, load, BUILTIN};
pub use dh::{Convention, Inertial, Joint, JointKind, Robot};
pub use file::{parse_robot, RobotFileError};
