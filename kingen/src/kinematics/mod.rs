//! Kinematics derived symbolically from a robot: forward kinematics (and, as they land, Jacobians, IK).

mod chain;
mod extract;
mod fk;
pub mod rotation;
mod transform;

pub use chain::chain_fk;
pub use extract::{
    entry_name, entry_symbols, evaluate, AngleExtraction, Block, Derivation, Formula, QuaternionBranch,
    QuaternionExtraction, RotationVectorExtraction, SingularCase,
};
pub use fk::{forward_kinematics, link_transform, DeriveError, Fk, JointAxis};
pub use rotation::{elementary_transform, AngleConvention, AngleKind, NamedRotation, Rot3};
pub use transform::Transform;
