//! Rotations in nalgebra's own types, for checking the symbolic conventions: nothing here is computed that
//! nalgebra already computes; this only maps a [`AngleConvention`] onto nalgebra's axes and orders.

use nalgebra::{Matrix3, Rotation3, Unit, UnitQuaternion, Vector3};

use crate::kinematics::{AngleConvention, AngleKind};
use crate::robot::Axis;

/// The unit vector of an axis.
#[must_use]
pub fn unit_axis(axis: Axis) -> Unit<Vector3<f64>> {
    match axis {
        Axis::X => Vector3::x_axis(),
        Axis::Y => Vector3::y_axis(),
        Axis::Z => Vector3::z_axis(),
    }
}

/// The rotation of `convention` for `angles` given in the order the rotations are applied (fixed X-Y-Z:
/// `[gamma, beta, alpha]`), as nalgebra's product of `Rotation3::from_axis_angle`: fixed angles multiply each
/// new rotation from the left, Euler angles from the right.
#[must_use]
pub fn rotation_from_angles(convention: &AngleConvention, angles: [f64; 3]) -> Rotation3<f64> {
    convention.axes.iter().zip(angles).fold(Rotation3::identity(), |r, (axis, angle)| {
        let step = Rotation3::from_axis_angle(&unit_axis(*axis), angle);
        match convention.kind {
            AngleKind::Fixed => step * r,
            AngleKind::Euler => r * step,
        }
    })
}

/// nalgebra's angles of `convention` (`Rotation3::euler_angles_ordered`), in application order, and whether
/// they are observable (no gimbal lock). `None` for the proper Euler orders (`zyz`), which nalgebra's function
/// does not take: it requires three orthogonal axes.
#[must_use]
pub fn angles_from_rotation(convention: &AngleConvention, r: &Rotation3<f64>) -> Option<([f64; 3], bool)> {
    if convention.is_proper() {
        return None;
    }
    let seq = convention.axes.map(unit_axis);
    Some(r.euler_angles_ordered(seq, convention.kind == AngleKind::Fixed))
}

/// The rotation vector `theta k` (`theta` in `[0, pi]`) through nalgebra's unit quaternion, which stays accurate
/// near the identity where `Rotation3::scaled_axis` does not.
#[must_use]
pub fn rotation_vector(r: &Rotation3<f64>) -> Vector3<f64> {
    UnitQuaternion::from_rotation_matrix(r).scaled_axis()
}

/// The entries of a rotation as rows, the input of the symbolic extraction formulas.
#[must_use]
pub fn rotation_entries(r: &Matrix3<f64>) -> [[f64; 3]; 3] {
    std::array::from_fn(|i| std::array::from_fn(|j| r[(i, j)]))
}
