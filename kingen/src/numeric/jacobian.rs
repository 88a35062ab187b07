//! The geometric Jacobian of the tool-frame origin and its determinant-based manipulability.

use nalgebra::{DMatrix, Matrix3, Vector3};

use super::chain::{fk, fk_all, joint_axes};
use super::model::NumRobot;
use crate::robot::JointKind;

/// The coordinates a Jacobian is expressed in.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum JacobianFrame {
    /// World coordinates (those of [`fk`]).
    Base,
    /// The tool frame's own axes.
    Tool,
}

/// The 6 x n geometric Jacobian: rows 0..3 the linear velocity of the tool-frame origin, rows 3..6 the
/// angular velocity.
///
/// Column `i` is `[z x (p_tool - o); z]` for a revolute joint and `[z; 0]` for a prismatic one, `(z, o)` being
/// the joint's axis from [`joint_axes`]. [`JacobianFrame::Tool`] rotates both halves by `R^T`, `R` the tool
/// orientation.
///
/// # Panics
/// If `q` does not have one value per joint.
#[must_use]
pub fn jacobian(robot: &NumRobot, q: &[f64], frame: JacobianFrame) -> DMatrix<f64> {
    let tool = fk(robot, q);
    let p_tool: Vector3<f64> = tool.fixed_view::<3, 1>(0, 3).into_owned();
    let axes = joint_axes(robot, &fk_all(robot, q));

    let mut jac = DMatrix::zeros(6, robot.dof());
    for (i, (joint, axis)) in robot.joints.iter().zip(&axes).enumerate() {
        let (linear, angular) = match joint.kind {
            JointKind::Revolute => (axis.z.cross(&(p_tool - axis.origin)), axis.z),
            JointKind::Prismatic => (axis.z, Vector3::zeros()),
        };
        jac.fixed_view_mut::<3, 1>(0, i).copy_from(&linear);
        jac.fixed_view_mut::<3, 1>(3, i).copy_from(&angular);
    }

    if frame == JacobianFrame::Tool {
        let r_t: Matrix3<f64> = tool.fixed_view::<3, 3>(0, 0).transpose();
        for half in [0, 3] {
            let rotated = r_t * jac.fixed_rows::<3>(half);
            jac.fixed_rows_mut::<3>(half).copy_from(&rotated);
        }
    }
    jac
}

/// A determinant measure of how far `q` is from a singularity: `det J` for a square (6-joint) Jacobian,
/// otherwise the Gram determinant of the smaller side, `det(J J^T)` for more than six joints and `det(J^T J)`
/// for fewer (where `det(J J^T)` would be identically zero). Either way the product of the squared singular
/// values when not square. The frame does not matter: rotating rows changes neither.
///
/// # Panics
/// If `q` does not have one value per joint.
#[must_use]
pub fn manipulability_det(robot: &NumRobot, q: &[f64]) -> f64 {
    let jac = jacobian(robot, q, JacobianFrame::Base);
    match jac.ncols() {
        6 => jac.determinant(),
        n if n > 6 => (&jac * jac.transpose()).determinant(),
        _ => (jac.transpose() * &jac).determinant(),
    }
}

#[cfg(test)]
mod tests {
    use approx::assert_relative_eq;
    use nalgebra::{DMatrix, Matrix3, Matrix4, Vector3};
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    use super::*;
    use crate::numeric::test_arms::{
        as_chain, planar_2r, planar_2r_modified, random_arm, random_chain, random_q, ALL_REVOLUTE, ONE_PRISMATIC,
    };
    use crate::robot::Convention;

    /// The Jacobian by central differences of `fk`: position directly, angular velocity from the skew part
    /// of `dR/dq_i R^T`.
    fn numeric_jacobian(robot: &NumRobot, q: &[f64]) -> DMatrix<f64> {
        let h = 1e-6;
        let r: Matrix3<f64> = fk(robot, q).fixed_view::<3, 3>(0, 0).into_owned();
        let mut jac = DMatrix::zeros(6, q.len());
        for i in 0..q.len() {
            let shifted = |delta: f64| -> Matrix4<f64> {
                let mut q = q.to_vec();
                q[i] += delta;
                fk(robot, &q)
            };
            let d = (shifted(h) - shifted(-h)) / (2.0 * h);
            let dp: Vector3<f64> = d.fixed_view::<3, 1>(0, 3).into_owned();
            let w = d.fixed_view::<3, 3>(0, 0) * r.transpose();
            let omega = Vector3::new(w[(2, 1)] - w[(1, 2)], w[(0, 2)] - w[(2, 0)], w[(1, 0)] - w[(0, 1)]) / 2.0;
            jac.fixed_view_mut::<3, 1>(0, i).copy_from(&dp);
            jac.fixed_view_mut::<3, 1>(3, i).copy_from(&omega);
        }
        jac
    }

    #[test]
    fn planar_2r_is_the_textbook_jacobian() {
        let (l1, l2) = (0.7, 0.4);
        for robot in [planar_2r(l1, l2), planar_2r_modified(l1, l2)] {
            for q in [[0.3_f64, 1.1], [-2.0, 0.4], [1.0, -2.5]] {
                let (s1, c1) = q[0].sin_cos();
                let (s12, c12) = (q[0] + q[1]).sin_cos();
                let jac = jacobian(&robot, &q, JacobianFrame::Base);
                #[rustfmt::skip]
                let expected = nalgebra::Matrix2::new(
                    -l1 * s1 - l2 * s12, -l2 * s12,
                     l1 * c1 + l2 * c12,  l2 * c12);
                let block = jac.fixed_view::<2, 2>(0, 0).into_owned();
                assert_relative_eq!(block, expected, epsilon = 1e-12);
                assert_relative_eq!(block.determinant(), l1 * l2 * q[1].sin(), epsilon = 1e-12);
                // Out of plane: no z velocity, rotation about z only.
                assert_relative_eq!(jac.row(2).norm() + jac.rows(3, 2).norm(), 0.0, epsilon = 1e-12);
                assert_relative_eq!(jac[(5, 0)] * jac[(5, 1)], 1.0, epsilon = 1e-12);
                // Fewer joints than six: det(J^T J), whose only nonzero rows are the planar block and the
                // two unit z rotations.
                let gram = (expected.transpose() * expected + nalgebra::Matrix2::repeat(1.0)).determinant();
                assert_relative_eq!(manipulability_det(&robot, &q), gram, epsilon = 1e-12);
            }
        }
    }

    #[test]
    fn matches_finite_differences_in_both_conventions_and_frames() {
        let mut rng = ChaCha8Rng::seed_from_u64(10);
        for convention in [Convention::Standard, Convention::Modified] {
            for kinds in [&ALL_REVOLUTE, &ONE_PRISMATIC] {
                let robot = random_arm(&mut rng, convention, kinds);
                for _ in 0..5 {
                    let q = random_q(&mut rng, 6);
                    let base = jacobian(&robot, &q, JacobianFrame::Base);
                    assert_relative_eq!(base, numeric_jacobian(&robot, &q), epsilon = 1e-7);

                    let r_t = fk(&robot, &q).fixed_view::<3, 3>(0, 0).transpose();
                    let tool = jacobian(&robot, &q, JacobianFrame::Tool);
                    assert_relative_eq!(
                        tool.fixed_rows::<3>(0).into_owned(),
                        r_t * base.fixed_rows::<3>(0),
                        epsilon = 1e-12
                    );
                    assert_relative_eq!(
                        tool.fixed_rows::<3>(3).into_owned(),
                        r_t * base.fixed_rows::<3>(3),
                        epsilon = 1e-12
                    );

                    assert_relative_eq!(manipulability_det(&robot, &q), base.determinant(), epsilon = 1e-12);
                }
            }
        }
    }

    #[test]
    fn prismatic_column_is_a_pure_translation() {
        let mut rng = ChaCha8Rng::seed_from_u64(11);
        let robot = random_arm(&mut rng, Convention::Standard, &ONE_PRISMATIC);
        let jac = jacobian(&robot, &random_q(&mut rng, 6), JacobianFrame::Base);
        assert_relative_eq!(jac.fixed_view::<3, 1>(3, 2).norm(), 0.0);
        assert_relative_eq!(jac.fixed_view::<3, 1>(0, 2).norm(), 1.0, epsilon = 1e-12);
    }

    #[test]
    fn singular_at_a_stretched_elbow() {
        // Planar 2R with q2 = 0: the 2x2 block loses rank.
        let jac = jacobian(&planar_2r(0.7, 0.4), &[0.5, 0.0], JacobianFrame::Base);
        assert_relative_eq!(jac.fixed_view::<2, 2>(0, 0).determinant(), 0.0, epsilon = 1e-12);
    }

    #[test]
    fn a_chain_matches_finite_differences_and_its_dh_table() {
        let mut rng = ChaCha8Rng::seed_from_u64(12);
        for kinds in [&ALL_REVOLUTE, &ONE_PRISMATIC, &[JointKind::Prismatic, JointKind::Revolute][..]] {
            for _ in 0..3 {
                let robot = random_chain(&mut rng, kinds);
                let q = random_q(&mut rng, kinds.len());
                assert_relative_eq!(
                    jacobian(&robot, &q, JacobianFrame::Base),
                    numeric_jacobian(&robot, &q),
                    epsilon = 1e-7
                );
            }
        }
        for convention in [Convention::Standard, Convention::Modified] {
            let dh = random_arm(&mut rng, convention, &ONE_PRISMATIC);
            let chain = as_chain(&dh);
            let q = random_q(&mut rng, 6);
            for frame in [JacobianFrame::Base, JacobianFrame::Tool] {
                assert_relative_eq!(jacobian(&chain, &q, frame), jacobian(&dh, &q, frame), epsilon = 1e-12);
            }
            assert_relative_eq!(manipulability_det(&chain, &q), manipulability_det(&dh, &q), epsilon = 1e-12);
        }
    }
}
