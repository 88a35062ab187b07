//! The robot model: DH tables in the standard and modified conventions, robot files, the built-in library.

mod angle;
mod bind;
mod builtin;
mod chain;
mod dh;
mod file;
mod write;

pub use angle::{exact_degrees, exact_radians, pi_multiple, pi_multiple_text, AngleReading, Snapped, SNAP_TOLERANCE};
pub use builtin::{builtin, builtin_names, load, load_with, LoadOptions, BUILTIN};
pub use chain::{elementary_motion, parse_chain, Axis, ChainError, Elementary, Motion};
pub use dh::{Convention, Inertial, Joint, JointKind, Robot};
pub use file::{parse_robot, parse_robot_with, RobotFileError};
pub use write::robot_file;
