//! Inverse kinematics by damped least squares on the full 6-D pose error.

use nalgebra::{DMatrix, DVector, Matrix3, Matrix4, Rotation3, UnitQuaternion, Vector3};

use super::chain::fk;
use super::jacobian::{jacobian, JacobianFrame};
use super::model::NumRobot;

/// Settings of [`dls_ik`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DlsOptions {
    /// Give up after this many updates.
    pub max_iterations: usize,
    /// Converged once the pose error's norm (metres and radians mixed) is at most this.
    pub tolerance: f64,
    /// The damping `lambda`: larger is steadier near singularities, smaller converges faster.
    pub damping: f64,
}

impl Default for DlsOptions {
    /// 200 iterations, tolerance `1e-12`, damping `1e-2`.
    fn default() -> Self {
        Self { max_iterations: 200, tolerance: 1e-12, damping: 1e-2 }
    }
}

/// What [`dls_ik`] found.
#[derive(Clone, Debug, PartialEq)]
pub struct DlsResult {
    /// The last joint values.
    pub q: Vec<f64>,
    /// Whether the pose error fell within the tolerance.
    pub converged: bool,
    /// How many updates were made.
    pub iterations: usize,
    /// The norm of the pose error at `q`.
    pub error: f64,
}

/// The axis-angle vector of `rotation`, accurate for tiny angles.
///
/// `Rotation3::scaled_axis` takes the angle from `acos` of the trace, which resolves angles only to about
/// `1e-8` near the identity and is NaN once roundoff pushes the trace past 3, exactly where an IK loop ends
/// up. Going through the unit quaternion `(cos(t/2), sin(t/2) axis)` and taking `t = 2 atan2(|v|, w)` keeps
/// full precision from zero to pi.
fn rotation_vector(rotation: &Rotation3<f64>) -> Vector3<f64> {
    let quaternion = UnitQuaternion::from_rotation_matrix(rotation);
    // q and -q are the same rotation; w >= 0 picks the angle in [0, pi].
    let (w, v) =
        if quaternion.w < 0.0 { (-quaternion.w, -quaternion.imag()) } else { (quaternion.w, quaternion.imag()) };
    let sin_half = v.norm();
    if sin_half == 0.0 {
        return Vector3::zeros();
    }
    v * (2.0 * sin_half.atan2(w) / sin_half)
}

/// The 6-D error `[p_target - p; axis-angle of R_target R^T]` of `pose` against `target`, world coordinates,
/// in the row order of [`jacobian`].
fn pose_error(target: &Matrix4<f64>, pose: &Matrix4<f64>) -> DVector<f64> {
    let position: Vector3<f64> = (target.fixed_view::<3, 1>(0, 3) - pose.fixed_view::<3, 1>(0, 3)).into_owned();
    let r_target: Matrix3<f64> = target.fixed_view::<3, 3>(0, 0).into_owned();
    let r: Matrix3<f64> = pose.fixed_view::<3, 3>(0, 0).into_owned();
    let orientation = rotation_vector(&Rotation3::from_matrix_unchecked(r_target * r.transpose()));
    DVector::from_iterator(6, position.iter().chain(orientation.iter()).copied())
}

/// Solve `fk(q) = target` from `seed` by damped least squares: `dq = J^T (J J^T + lambda^2 I)^-1 e`.
///
/// A local method: it finds the solution near `seed`, if any, and reports rather than hides failure.
///
/// # Panics
/// If `seed` does not have one value per joint.
#[must_use]
pub fn dls_ik(robot: &NumRobot, target: &Matrix4<f64>, seed: &[f64], opts: &DlsOptions) -> DlsResult {
    let mut q = seed.to_vec();
    let mut error = pose_error(target, &fk(robot, &q));
    let mut iterations = 0;
    while error.norm() > opts.tolerance && iterations < opts.max_iterations {
        let jac = jacobian(robot, &q, JacobianFrame::Base);
        let damped = &jac * jac.transpose() + DMatrix::identity(6, 6) * opts.damping.powi(2);
        // Damped, the system is positive definite; undamped at a singularity it may not be solvable at all.
        let Some(step) = damped.lu().solve(&error) else {
            break;
        };
        let dq = jac.transpose() * step;
        for (qi, dqi) in q.iter_mut().zip(dq.iter()) {
            *qi += dqi;
        }
        iterations += 1;
        error = pose_error(target, &fk(robot, &q));
    }
    let error = error.norm();
    DlsResult { converged: error <= opts.tolerance, q, iterations, error }
}

/// The distinct solutions [`dls_ik`] converges to from `seeds` deterministic seeds spread over the joint space,
/// revolute joints wrapped into `(-pi, pi]` as the closed forms give them (a slide stays as it is); two
/// solutions are distinct when some joint differs by more than `1e-6`.
#[must_use]
pub fn dls_ik_from_seeds(robot: &NumRobot, target: &Matrix4<f64>, seeds: u32) -> Vec<Vec<f64>> {
    use std::f64::consts::{PI, TAU};
    let mut found: Vec<Vec<f64>> = Vec::new();
    for seed in 0..seeds {
        let q0: Vec<f64> =
            (0..robot.joints.len()).map(|j| ((f64::from(seed) + 1.0) * (0.9 + 0.61 * j as f64)).sin() * 2.5).collect();
        let out = dls_ik(robot, target, &q0, &DlsOptions::default());
        if !out.converged {
            continue;
        }
        let wrapped: Vec<f64> = out
            .q
            .iter()
            .zip(&robot.joints)
            .map(|(q, j)| match j.kind {
                crate::robot::JointKind::Revolute => (q + PI).rem_euclid(TAU) - PI,
                crate::robot::JointKind::Prismatic => *q,
            })
            .collect();
        if found.iter().all(|f| f.iter().zip(&wrapped).any(|(a, b)| (a - b).abs() > 1e-6)) {
            found.push(wrapped);
        }
    }
    found
}

#[cfg(test)]
mod tests {
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    use super::*;
    use crate::numeric::test_arms::{random_arm, random_chain, random_q, ALL_REVOLUTE, ONE_PRISMATIC};
    use crate::robot::Convention;

    #[test]
    fn converges_from_a_nearby_seed() {
        let mut rng = ChaCha8Rng::seed_from_u64(30);
        for convention in [Convention::Standard, Convention::Modified] {
            for kinds in [&ALL_REVOLUTE, &ONE_PRISMATIC] {
                let robot = random_arm(&mut rng, convention, kinds);
                for _ in 0..3 {
                    let q = random_q(&mut rng, 6);
                    let target = fk(&robot, &q);
                    let seed: Vec<f64> = q.iter().map(|qi| qi + rng.gen_range(-0.1..0.1)).collect();
                    let result = dls_ik(&robot, &target, &seed, &DlsOptions::default());
                    assert!(result.converged, "{result:?}");
                    assert!(result.iterations > 0);
                    let reached = fk(&robot, &result.q);
                    assert!((reached - target).abs().max() < 1e-9, "{reached} vs {target}");
                    assert!(result.error <= DlsOptions::default().tolerance);
                }
            }
        }
    }

    #[test]
    fn reports_failure_when_out_of_iterations() {
        let mut rng = ChaCha8Rng::seed_from_u64(31);
        let robot = random_arm(&mut rng, Convention::Standard, &ALL_REVOLUTE);
        let q = random_q(&mut rng, 6);
        let target = fk(&robot, &q);
        let seed: Vec<f64> = q.iter().map(|qi| qi + 0.3).collect();
        let opts = DlsOptions { max_iterations: 1, ..DlsOptions::default() };
        let result = dls_ik(&robot, &target, &seed, &opts);
        assert!(!result.converged);
        assert_eq!(result.iterations, 1);
        assert!(result.error > opts.tolerance);
        // Already at the target: nothing to do.
        let exact = dls_ik(&robot, &target, &q, &opts);
        assert!(exact.converged && exact.iterations == 0);
    }

    #[test]
    fn rotation_vector_is_exact_for_tiny_and_large_angles() {
        for angle in [1e-13, 1e-9, 1e-4, 1.0, 3.0, std::f64::consts::PI - 1e-9] {
            let scaled = Vector3::new(0.48, -0.6, 0.64) * angle;
            let recovered = rotation_vector(&Rotation3::from_scaled_axis(scaled));
            approx::assert_relative_eq!(recovered, scaled, max_relative = 1e-7, epsilon = 1e-20);
        }
        assert_eq!(rotation_vector(&Rotation3::identity()), Vector3::zeros());
    }

    #[test]
    fn orientation_error_is_the_rotation_still_to_go() {
        // Rotating a pose about world z by 0.3 rad leaves an error of 0.3 about z and no translation error.
        let pose = Matrix4::new_translation(&Vector3::new(0.1, 0.2, 0.3));
        let target = Matrix4::new_rotation(Vector3::z() * 0.3) * pose;
        let rotated_origin = target.fixed_view::<3, 1>(0, 3).into_owned();
        let e = pose_error(&target, &pose);
        approx::assert_relative_eq!(e.fixed_rows::<3>(3).into_owned(), Vector3::z() * 0.3, epsilon = 1e-12);
        approx::assert_relative_eq!(
            e.fixed_rows::<3>(0).into_owned(),
            rotated_origin - Vector3::new(0.1, 0.2, 0.3),
            epsilon = 1e-12
        );
    }

    #[test]
    fn converges_on_a_chain() {
        let mut rng = ChaCha8Rng::seed_from_u64(32);
        for kinds in [&ALL_REVOLUTE, &ONE_PRISMATIC] {
            let robot = random_chain(&mut rng, kinds);
            for _ in 0..3 {
                let q = random_q(&mut rng, 6);
                let target = fk(&robot, &q);
                let seed: Vec<f64> = q.iter().map(|qi| qi + rng.gen_range(-0.1..0.1)).collect();
                let result = dls_ik(&robot, &target, &seed, &DlsOptions::default());
                assert!(result.converged, "{result:?}");
                assert!((fk(&robot, &result.q) - target).abs().max() < 1e-9);
            }
        }
    }
}
