//! The robot model: DH tables in the standard and modified conventions, robot files, the built-in library.

mod angle;
mod bind;
mod builtin;
mod chain;
mod dh;
mod drive;
mod file;
mod urdf;
mod urdf_inertia;
mod write;

pub use angle::{
    exact_degrees, exact_radians, pi_multiple, pi_multiple_text, read_angle, read_table_angles, AngleReading, Snapped,
    SNAP_TOLERANCE,
};
pub use builtin::{builtin, builtin_names, load, load_with, LoadOptions, BUILTIN};
pub use chain::{elementary_motion, parse_chain, Axis, ChainError, Elementary, Motion};
pub use dh::{Convention, Inertial, Joint, JointKind, Robot};
pub use drive::Drive;
pub use file::{parse_robot, parse_robot_with, RobotFileError};
pub use urdf::parse_urdf;
pub use write::robot_file;
