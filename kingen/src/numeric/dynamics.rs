//! Dynamics: recursive Newton–Euler inverse dynamics, the composite-rigid-body mass matrix and the
//! articulated-body forward dynamics, each with the joints' motor inertia and friction ([`NumDrive`]) where the
//! arm has them (the velocity and gravity terms stay those of the rigid bodies).
//!
//! Everything is done in world coordinates (those of [`fk`](super::fk)) from the frames of [`fk_all`], with
//! the joint axes of [`joint_axes`], so neither algorithm knows which DH convention the arm uses.

use nalgebra::{DMatrix, DVector, Matrix3, Matrix6, Vector3, Vector6};

use super::chain::{fk_all, joint_axes, JointAxis};
use super::model::{NumDrive, NumRobot};
use crate::robot::JointKind;

/// What the dynamics needs of one link at one configuration, in world coordinates.
struct LinkGeometry {
    kind: JointKind,
    mass: f64,
    /// The axis the link's joint moves along or about.
    axis: JointAxis,
    /// Centre of mass, `p_i + R_i com_i`.
    com: Vector3<f64>,
    /// Inertia about the centre of mass, `R_i I_i R_i^T`.
    inertia: Matrix3<f64>,
}

fn link_geometry(robot: &NumRobot, q: &[f64]) -> Vec<LinkGeometry> {
    let frames = fk_all(robot, q);
    let axes = joint_axes(robot, &frames);
    robot
        .joints
        .iter()
        .zip(frames.iter().zip(axes))
        .map(|(joint, (frame, axis))| {
            let rotation: Matrix3<f64> = frame.fixed_view::<3, 3>(0, 0).into_owned();
            let origin: Vector3<f64> = frame.fixed_view::<3, 1>(0, 3).into_owned();
            LinkGeometry {
                kind: joint.kind,
                mass: joint.mass,
                axis,
                com: origin + rotation * joint.com,
                inertia: rotation * joint.inertia * rotation.transpose(),
            }
        })
        .collect()
}

/// Acceleration of the point `x` of a rigid body whose point `reference` accelerates at `reference_accel`.
fn point_acceleration(
    reference: &Vector3<f64>,
    reference_accel: &Vector3<f64>,
    omega: &Vector3<f64>,
    omega_dot: &Vector3<f64>,
    x: &Vector3<f64>,
) -> Vector3<f64> {
    let r = x - reference;
    reference_accel + omega_dot.cross(&r) + omega.cross(&omega.cross(&r))
}

/// Recursive Newton–Euler with an explicit gravity vector, so the velocity terms can be had without it.
fn rnea_with_gravity(robot: &NumRobot, q: &[f64], qd: &[f64], qdd: &[f64], gravity: &Vector3<f64>) -> DVector<f64> {
    let n = robot.dof();
    assert!(qd.len() == n && qdd.len() == n, "one joint velocity and acceleration per joint");
    let links = link_geometry(robot, q);

    // Outward pass: angular velocity and acceleration of each link, linear acceleration of its COM, and from
    // them the net force and the net moment about the COM that the link needs.
    let mut omega = Vector3::zeros();
    let mut omega_dot = Vector3::zeros();
    // Accelerating the fixed base by -g puts gravity on every link at once.
    let mut reference = Vector3::zeros();
    let mut reference_accel = -gravity;
    let mut net_wrenches = Vec::with_capacity(n);
    for (i, link) in links.iter().enumerate() {
        let z = link.axis.z;
        let com_accel = match link.kind {
            JointKind::Revolute => {
                // A point on the axis is a point of both links, so its acceleration carries over.
                let axis_accel =
                    point_acceleration(&reference, &reference_accel, &omega, &omega_dot, &link.axis.origin);
                omega_dot += z * qdd[i] + omega.cross(&z) * qd[i];
                omega += z * qd[i];
                point_acceleration(&link.axis.origin, &axis_accel, &omega, &omega_dot, &link.com)
            }
            JointKind::Prismatic => {
                // Sliding: the COM as if fixed to the previous link, plus the relative and Coriolis terms.
                point_acceleration(&reference, &reference_accel, &omega, &omega_dot, &link.com)
                    + z * qdd[i]
                    + omega.cross(&z) * (2.0 * qd[i])
            }
        };
        let force = link.mass * com_accel;
        let moment = link.inertia * omega_dot + omega.cross(&(link.inertia * omega));
        net_wrenches.push((force, moment));
        reference = link.com;
        reference_accel = com_accel;
    }

    // Inward pass: the force and the moment (about the joint's axis origin) that joint i must transmit to
    // move links i..n; the joint supplies their component along its axis.
    let mut tau = DVector::zeros(n);
    let mut force = Vector3::zeros();
    let mut moment = Vector3::zeros();
    let mut moment_point = Vector3::zeros();
    for (i, link) in links.iter().enumerate().rev() {
        let (link_force, link_moment) = net_wrenches[i];
        let o = link.axis.origin;
        moment = link_moment + (link.com - o).cross(&link_force) + moment + (moment_point - o).cross(&force);
        force += link_force;
        moment_point = o;
        tau[i] = match link.kind {
            JointKind::Revolute => link.axis.z.dot(&moment),
            JointKind::Prismatic => link.axis.z.dot(&force),
        };
    }
    tau
}

/// Joint torques (revolute) and forces (prismatic) `tau = M(q) qdd + C(q, qd) qd + G(q) + F(qd)` by recursive
/// Newton–Euler, gravity included, plus each joint's reflected motor inertia times `qdd` and friction `F`.
///
/// # Panics
/// If `q`, `qd` or `qdd` does not have one value per joint.
#[must_use]
pub fn rnea(robot: &NumRobot, q: &[f64], qd: &[f64], qdd: &[f64]) -> DVector<f64> {
    let mut tau = rnea_with_gravity(robot, q, qd, qdd, &robot.gravity);
    for (i, joint) in robot.joints.iter().enumerate() {
        tau[i] += joint.drive.armature * qdd[i] + joint.drive.friction(qd[i]);
    }
    tau
}

/// The friction torques `F(qd)` of the joints' drives (zero for a rigid arm).
///
/// # Panics
/// If `qd` does not have one value per joint.
#[must_use]
pub fn friction_torques(robot: &NumRobot, qd: &[f64]) -> DVector<f64> {
    assert_eq!(qd.len(), robot.dof(), "one joint rate per joint");
    DVector::from_iterator(robot.dof(), robot.joints.iter().zip(qd).map(|(j, &v)| j.drive.friction(v)))
}

/// The gravity term `G(q)`: the torques that hold the arm still.
///
/// # Panics
/// If `q` does not have one value per joint.
#[must_use]
pub fn gravity_torques(robot: &NumRobot, q: &[f64]) -> DVector<f64> {
    let zero = vec![0.0; robot.dof()];
    rnea(robot, q, &zero, &zero)
}

/// The velocity term `C(q, qd) qd` (Coriolis and centrifugal), without gravity.
///
/// # Panics
/// If `q` or `qd` does not have one value per joint.
#[must_use]
pub fn coriolis_torques(robot: &NumRobot, q: &[f64], qd: &[f64]) -> DVector<f64> {
    rnea_with_gravity(robot, q, qd, &vec![0.0; robot.dof()], &Vector3::zeros())
}

/// Spatial inertia about the world origin, acting on motion vectors `[omega; v_O]` (`v_O` the velocity of the
/// body point at the origin) and giving momentum `[angular momentum about O; linear momentum]`.
fn spatial_inertia(link: &LinkGeometry) -> Matrix6<f64> {
    let c = link.com.cross_matrix();
    let m = link.mass;
    let mut inertia = Matrix6::zeros();
    inertia.fixed_view_mut::<3, 3>(0, 0).copy_from(&(link.inertia - m * c * c));
    inertia.fixed_view_mut::<3, 3>(0, 3).copy_from(&(m * c));
    inertia.fixed_view_mut::<3, 3>(3, 0).copy_from(&(m * c.transpose()));
    inertia.fixed_view_mut::<3, 3>(3, 3).copy_from(&(Matrix3::identity() * m));
    inertia
}

/// The spatial motion of the links after a joint per unit joint velocity, in the coordinates of
/// [`spatial_inertia`].
fn motion_subspace(link: &LinkGeometry) -> Vector6<f64> {
    let JointAxis { z, origin } = link.axis;
    let (angular, linear) = match link.kind {
        // The body point at the world origin circles the axis: v_O = z x (0 - o).
        JointKind::Revolute => (z, origin.cross(&z)),
        JointKind::Prismatic => (Vector3::zeros(), z),
    };
    Vector6::new(angular.x, angular.y, angular.z, linear.x, linear.y, linear.z)
}

/// The joint-space mass matrix `M(q)` by the composite-rigid-body algorithm.
///
/// Because every spatial quantity is expressed about the same world origin, the composite inertia of links
/// `i..n` is a plain sum and `M_ij = S_i^T Ic_max(i,j) S_j`.
///
/// # Panics
/// If `q` does not have one value per joint.
#[must_use]
pub fn mass_matrix(robot: &NumRobot, q: &[f64]) -> DMatrix<f64> {
    let links = link_geometry(robot, q);
    let n = links.len();
    let subspaces: Vec<Vector6<f64>> = links.iter().map(motion_subspace).collect();

    let mut composite = vec![Matrix6::zeros(); n];
    let mut outboard = Matrix6::zeros();
    for i in (0..n).rev() {
        outboard += spatial_inertia(&links[i]);
        composite[i] = outboard;
    }

    let armature = |i: usize| robot.joints[i].drive.armature;
    DMatrix::from_fn(n, n, |i, j| {
        subspaces[i].dot(&(composite[i.max(j)] * subspaces[j])) + if i == j { armature(i) } else { 0.0 }
    })
}

/// `v x` on motion vectors, for the spatial motion `v = [omega; v_O]`.
fn motion_cross(v: &Vector6<f64>) -> Matrix6<f64> {
    let w = Vector3::new(v[0], v[1], v[2]).cross_matrix();
    let v0 = Vector3::new(v[3], v[4], v[5]).cross_matrix();
    let mut out = Matrix6::zeros();
    out.fixed_view_mut::<3, 3>(0, 0).copy_from(&w);
    out.fixed_view_mut::<3, 3>(3, 0).copy_from(&v0);
    out.fixed_view_mut::<3, 3>(3, 3).copy_from(&w);
    out
}

/// Forward dynamics `qdd = M(q)^-1 (tau - C(q, qd) qd - G(q))` by Featherstone's articulated-body algorithm,
/// in world coordinates (every spatial quantity about the world origin, as in [`mass_matrix`], so no transform
/// between links is needed): an O(n) reference that shares nothing with the mass matrix or a linear solve.
///
/// # Panics
/// If `q`, `qd` or `tau` does not have one value per joint.
#[must_use]
pub fn forward_dynamics(robot: &NumRobot, q: &[f64], qd: &[f64], tau: &[f64]) -> DVector<f64> {
    let n = robot.dof();
    assert!(qd.len() == n && tau.len() == n, "one joint velocity and torque per joint");
    let links = link_geometry(robot, q);
    let s: Vec<Vector6<f64>> = links.iter().map(motion_subspace).collect();
    // outward: velocities, velocity-product accelerations c_i = v_i x (S_i qd_i), bias forces v x* I v
    let mut v = Vector6::zeros();
    let mut c = Vec::with_capacity(n);
    let mut inertia: Vec<Matrix6<f64>> = Vec::with_capacity(n);
    let mut bias: Vec<Vector6<f64>> = Vec::with_capacity(n);
    for (i, link) in links.iter().enumerate() {
        let joint = s[i] * qd[i];
        v += joint;
        c.push(motion_cross(&v) * joint);
        let body = spatial_inertia(link);
        bias.push(-motion_cross(&v).transpose() * (body * v));
        inertia.push(body);
    }
    // inward: articulated inertias and bias forces
    let (mut u_vec, mut d, mut u) = (Vec::with_capacity(n), vec![0.0; n], vec![0.0; n]);
    for i in (0..n).rev() {
        let ui = inertia[i] * s[i];
        let NumDrive { armature, .. } = robot.joints[i].drive;
        // the rotor spins with the joint alone: its reflected inertia adds to the joint's own
        d[i] = s[i].dot(&ui) + armature;
        u[i] = tau[i] - robot.joints[i].drive.friction(qd[i]) - s[i].dot(&bias[i]);
        if i > 0 {
            let articulated = inertia[i] - ui * ui.transpose() / d[i];
            let passed = bias[i] + articulated * c[i] + ui * (u[i] / d[i]);
            inertia[i - 1] += articulated;
            bias[i - 1] += passed;
        }
        u_vec.push(ui);
    }
    u_vec.reverse();
    // outward: accelerations, the base accelerating at -g so that gravity acts on every link
    let g = robot.gravity;
    let mut a = Vector6::new(0.0, 0.0, 0.0, -g.x, -g.y, -g.z);
    let mut qdd = DVector::zeros(n);
    for i in 0..n {
        let a_before = a + c[i];
        qdd[i] = (u[i] - u_vec[i].dot(&a_before)) / d[i];
        a = a_before + s[i] * qdd[i];
    }
    qdd
}

#[cfg(test)]
mod tests {
    use approx::assert_relative_eq;
    use nalgebra::{DMatrix, DVector, Matrix3, Vector3};
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    use super::*;
    use crate::numeric::test_arms::{
        as_chain, random_arm, random_chain, random_q, Planar2r, ALL_REVOLUTE, ONE_PRISMATIC,
    };
    use crate::robot::Convention;

    fn random_arms(seed: u64) -> Vec<NumRobot> {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let mut arms = Vec::new();
        for convention in [Convention::Standard, Convention::Modified] {
            for kinds in [&ALL_REVOLUTE, &ONE_PRISMATIC] {
                arms.push(random_arm(&mut rng, convention, kinds));
            }
        }
        arms
    }

    #[test]
    fn planar_2r_is_the_textbook_arm() {
        let arm = Planar2r::EXAMPLE;
        let ([l1, _], [m1, m2], [lc1, lc2], [i1, i2], g) = (arm.l, arm.m, arm.lc, arm.iz, arm.g);
        for convention in [Convention::Standard, Convention::Modified] {
            let robot = arm.robot(convention);
            for (q, qd) in [([0.3_f64, 1.1], [0.7, -1.3]), ([-2.0, 0.4], [2.0, 0.5]), ([1.0, -2.5], [-0.4, 1.9])] {
                let (s2, c2) = q[1].sin_cos();
                let (c1, c12) = (q[0].cos(), (q[0] + q[1]).cos());
                let m11 = m1 * lc1 * lc1 + m2 * (l1 * l1 + lc2 * lc2 + 2.0 * l1 * lc2 * c2) + i1 + i2;
                let m12 = m2 * (lc2 * lc2 + l1 * lc2 * c2) + i2;
                let m22 = m2 * lc2 * lc2 + i2;
                let expected_m = DMatrix::from_row_slice(2, 2, &[m11, m12, m12, m22]);
                assert_relative_eq!(mass_matrix(&robot, &q), expected_m, epsilon = 1e-12);

                let h = m2 * l1 * lc2 * s2;
                let expected_c = DVector::from_vec(vec![-h * (2.0 * qd[0] * qd[1] + qd[1] * qd[1]), h * qd[0] * qd[0]]);
                assert_relative_eq!(coriolis_torques(&robot, &q, &qd), expected_c, epsilon = 1e-12);

                let g2 = m2 * lc2 * g * c12;
                let expected_g = DVector::from_vec(vec![(m1 * lc1 + m2 * l1) * g * c1 + g2, g2]);
                assert_relative_eq!(gravity_torques(&robot, &q), expected_g, epsilon = 1e-12);

                let qdd = [0.9, -0.6];
                let expected_tau = &expected_m * DVector::from_row_slice(&qdd) + expected_c + expected_g;
                assert_relative_eq!(rnea(&robot, &q, &qd, &qdd), expected_tau, epsilon = 1e-12);
            }
        }
    }

    #[test]
    fn articulated_bodies_invert_newton_euler() {
        let mut rng = ChaCha8Rng::seed_from_u64(22);
        let mut arms = random_arms(23);
        arms.extend(random_arms(24).iter().map(as_chain));
        for robot in arms {
            for _ in 0..5 {
                let (q, qd, qdd) = (random_q(&mut rng, 6), random_q(&mut rng, 6), random_q(&mut rng, 6));
                let tau = rnea(&robot, &q, &qd, &qdd);
                let back = forward_dynamics(&robot, &q, &qd, tau.as_slice());
                assert_relative_eq!(back, DVector::from_row_slice(&qdd), epsilon = 1e-9, max_relative = 1e-9);
                // and against the mass matrix: M qdd = tau - (C qd + G)
                let rest = &tau - rnea(&robot, &q, &qd, &[0.0; 6]);
                let solved = mass_matrix(&robot, &q).cholesky().expect("M is positive definite").solve(&rest);
                assert_relative_eq!(back, solved, epsilon = 1e-9, max_relative = 1e-9);
            }
        }
    }

    #[test]
    fn crba_matches_rnea_and_is_symmetric_positive_definite() {
        let mut rng = ChaCha8Rng::seed_from_u64(20);
        for robot in random_arms(21) {
            for _ in 0..3 {
                let q = random_q(&mut rng, 6);
                let zero = [0.0; 6];
                let bias = rnea(&robot, &q, &zero, &zero);
                let by_rnea = DMatrix::from_fn(6, 6, |i, j| {
                    let mut unit = [0.0; 6];
                    unit[j] = 1.0;
                    rnea(&robot, &q, &zero, &unit)[i] - bias[i]
                });
                let m = mass_matrix(&robot, &q);
                assert_relative_eq!(m, by_rnea, epsilon = 1e-10);
                assert_relative_eq!(m, m.transpose(), epsilon = 1e-12);
                assert!(m.clone().symmetric_eigenvalues().min() > 0.0, "M positive definite");
            }
        }
    }

    #[test]
    fn rnea_splits_into_mass_coriolis_and_gravity() {
        let mut rng = ChaCha8Rng::seed_from_u64(22);
        for robot in random_arms(23) {
            let (q, qd, qdd) = (random_q(&mut rng, 6), random_q(&mut rng, 6), random_q(&mut rng, 6));
            let split = mass_matrix(&robot, &q) * DVector::from_row_slice(&qdd)
                + coriolis_torques(&robot, &q, &qd)
                + gravity_torques(&robot, &q);
            assert_relative_eq!(rnea(&robot, &q, &qd, &qdd), split, epsilon = 1e-10);
        }
    }

    /// Kinetic energy `1/2 qd^T M qd`.
    fn kinetic_energy(robot: &NumRobot, q: &[f64], qd: &[f64]) -> f64 {
        let qd = DVector::from_row_slice(qd);
        0.5 * qd.dot(&(mass_matrix(robot, q) * &qd))
    }

    #[test]
    fn power_of_the_non_gravity_torques_is_the_rate_of_kinetic_energy() {
        let mut rng = ChaCha8Rng::seed_from_u64(24);
        let dt = 1e-5;
        for robot in random_arms(25) {
            let (q, qd, qdd) = (random_q(&mut rng, 6), random_q(&mut rng, 6), random_q(&mut rng, 6));
            // Energy along q(t) = q + qd t + qdd t^2 / 2 at t = -dt and +dt.
            let energy_at = |t: f64| {
                let q_t: Vec<f64> = (0..6).map(|i| q[i] + qd[i] * t + 0.5 * qdd[i] * t * t).collect();
                let qd_t: Vec<f64> = (0..6).map(|i| qd[i] + qdd[i] * t).collect();
                kinetic_energy(&robot, &q_t, &qd_t)
            };
            let rate = (energy_at(dt) - energy_at(-dt)) / (2.0 * dt);
            let power = DVector::from_row_slice(&qd).dot(&(rnea(&robot, &q, &qd, &qdd) - gravity_torques(&robot, &q)));
            assert_relative_eq!(rate, power, epsilon = 1e-6, max_relative = 1e-7);
        }
    }

    #[test]
    fn coriolis_matches_the_lagrangian_of_the_mass_matrix() {
        // C(q, qd) qd = Mdot qd - 1/2 d/dq (qd^T M qd), derivatives by central differences of the CRBA.
        let mut rng = ChaCha8Rng::seed_from_u64(26);
        let h = 1e-6;
        for robot in random_arms(27) {
            let (q, qd) = (random_q(&mut rng, 6), random_q(&mut rng, 6));
            let qd_v = DVector::from_row_slice(&qd);
            let mut m_dot = DMatrix::zeros(6, 6);
            let mut energy_gradient = DVector::zeros(6);
            for k in 0..6 {
                let shifted = |delta: f64| {
                    let mut q = q.clone();
                    q[k] += delta;
                    mass_matrix(&robot, &q)
                };
                let dm_dqk = (shifted(h) - shifted(-h)) / (2.0 * h);
                m_dot += &dm_dqk * qd[k];
                energy_gradient[k] = 0.5 * qd_v.dot(&(&dm_dqk * &qd_v));
            }
            let expected = m_dot * &qd_v - energy_gradient;
            assert_relative_eq!(coriolis_torques(&robot, &q, &qd), expected, epsilon = 1e-6);
        }
    }

    #[test]
    fn gravity_is_the_gradient_of_potential_energy() {
        // V(q) = -sum m_j g . c_j(q), with c_j from fk_all directly; G = dV/dq.
        let potential = |robot: &NumRobot, q: &[f64]| -> f64 {
            fk_all(robot, q)
                .iter()
                .zip(&robot.joints)
                .map(|(frame, joint)| {
                    let r: Matrix3<f64> = frame.fixed_view::<3, 3>(0, 0).into_owned();
                    let p: Vector3<f64> = frame.fixed_view::<3, 1>(0, 3).into_owned();
                    -joint.mass * robot.gravity.dot(&(p + r * joint.com))
                })
                .sum()
        };
        let mut rng = ChaCha8Rng::seed_from_u64(28);
        let h = 1e-6;
        for robot in random_arms(29) {
            let q = random_q(&mut rng, 6);
            let gradient = DVector::from_fn(6, |k, _| {
                let (mut plus, mut minus) = (q.clone(), q.clone());
                plus[k] += h;
                minus[k] -= h;
                (potential(&robot, &plus) - potential(&robot, &minus)) / (2.0 * h)
            });
            assert_relative_eq!(gravity_torques(&robot, &q), gradient, epsilon = 1e-7);
        }
    }

    #[test]
    fn a_chain_with_the_same_links_has_the_same_dynamics() {
        let mut rng = ChaCha8Rng::seed_from_u64(23);
        for dh in random_arms(24) {
            let chain = as_chain(&dh);
            let (q, qd, qdd) = (random_q(&mut rng, 6), random_q(&mut rng, 6), random_q(&mut rng, 6));
            assert_relative_eq!(rnea(&chain, &q, &qd, &qdd), rnea(&dh, &q, &qd, &qdd), epsilon = 1e-10);
            assert_relative_eq!(mass_matrix(&chain, &q), mass_matrix(&dh, &q), epsilon = 1e-10);
        }
    }

    #[test]
    fn a_chain_without_inertial_data_has_massless_links() {
        let mut rng = ChaCha8Rng::seed_from_u64(25);
        let robot = random_chain(&mut rng, &ONE_PRISMATIC);
        let (q, qd) = (random_q(&mut rng, 6), random_q(&mut rng, 6));
        assert_eq!(rnea(&robot, &q, &qd, &qd), DVector::zeros(6));
        assert_eq!(mass_matrix(&robot, &q), DMatrix::zeros(6, 6));
    }
}
