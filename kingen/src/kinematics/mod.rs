//! Kinematics derived symbolically from a robot: forward kinematics (and, as they land, Jacobians, IK).

mod fk;
mod transform;

pub use fk::{forward_kinematics, link_transform, DeriveError, Fk, JointAxis};
pub use transform::Transform;
