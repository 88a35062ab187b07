//! Kinematics derived symbolically from a robot: forward kinematics (and, as they land, Jacobians, IK).

mod chain;
mod dh_fit;
mod extract;
mod fk;
mod jacobian;
mod meaning;
mod rank;
pub mod rotation;
mod singularities;
mod statics;
mod transform;

use chain::chain_fk;
pub use dh_fit::{dh_fit, DhFit, DhFitError, FitMethod};
pub use extract::{
    entry_name, entry_symbols, evaluate, AngleExtraction, Block, Derivation, Formula, QuaternionBranch,
    QuaternionExtraction, RotationVectorExtraction, SingularCase,
};
pub use fk::{
    forward_kinematics, forward_kinematics_bound, forward_kinematics_in, link_transform, Angles, DeriveError, Fk,
    JointAxis, RowField,
};
pub use jacobian::{
    jacobian, jacobian_at, position_jacobian_by_differentiation, rotate_into, Jacobian, JacobianFrame, Vec3, ROW_NAMES,
};
pub use meaning::meaning;
pub use rank::{rank_conditions, Minor, RankConditions};
pub use rotation::{elementary_transform, AngleConvention, AngleKind, NamedRotation, Rot3};
pub use singularities::{
    determinant, inverse_jacobian, measure, singularities, Factor, InverseJacobian, Matrix, Measure, Singularities,
    MAX_INVERSE,
};
pub use statics::{joint_torques, presented_torques, wrench_names, WRENCH};
pub use transform::Transform;
