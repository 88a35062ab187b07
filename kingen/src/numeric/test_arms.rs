//! Arms shared by the tests of the numeric path.

use nalgebra::{Matrix3, Matrix4, Rotation3, Vector3};
use rand::Rng;
use rand_chacha::ChaCha8Rng;

use super::model::{NumDrive, NumElementary, NumJoint, NumRobot};
use crate::robot::{Convention, JointKind};

/// Six revolute joints.
pub const ALL_REVOLUTE: [JointKind; 6] = [JointKind::Revolute; 6];

/// Six joints, the third prismatic.
pub const ONE_PRISMATIC: [JointKind; 6] = [
    JointKind::Revolute,
    JointKind::Revolute,
    JointKind::Prismatic,
    JointKind::Revolute,
    JointKind::Revolute,
    JointKind::Revolute,
];

/// Inertial data of the textbook planar 2R arm: masses, COM distance from the joint along the link, and the
/// inertia about the COM about z.
#[derive(Clone, Copy, Debug)]
pub struct Planar2r {
    pub l: [f64; 2],
    pub m: [f64; 2],
    pub lc: [f64; 2],
    pub iz: [f64; 2],
    pub g: f64,
}

impl Planar2r {
    pub const EXAMPLE: Self = Self { l: [0.7, 0.4], m: [2.0, 1.3], lc: [0.3, 0.25], iz: [0.11, 0.05], g: 9.81 };

    /// The arm in the given convention, gravity along -y of the base.
    pub fn robot(&self, convention: Convention) -> NumRobot {
        let joint = |i: usize| {
            // Standard DH puts frame i at the distal end of link i, modified DH at joint i; x runs along the
            // link in both, so only the COM's x coordinate differs.
            let (a, com_x) = match convention {
                Convention::Standard => (self.l[i], self.lc[i] - self.l[i]),
                Convention::Modified => (if i == 0 { 0.0 } else { self.l[0] }, self.lc[i]),
            };
            NumJoint {
                kind: JointKind::Revolute,
                a,
                alpha: 0.0,
                d: 0.0,
                theta: 0.0,
                offset: 0.0,
                mass: self.m[i],
                com: Vector3::new(com_x, 0.0, 0.0),
                // Only Izz matters for planar motion; the others are there to be ignored.
                inertia: Matrix3::from_diagonal(&Vector3::new(0.02, 0.03, self.iz[i])),
                drive: NumDrive::default(),
            }
        };
        let tool = match convention {
            Convention::Standard => Matrix4::identity(),
            Convention::Modified => Matrix4::new_translation(&Vector3::new(self.l[1], 0.0, 0.0)),
        };
        NumRobot {
            convention,
            joints: vec![joint(0), joint(1)],
            chain: None,
            gravity: Vector3::new(0.0, -self.g, 0.0),
            base: Matrix4::identity(),
            tool,
        }
    }
}

/// A planar 2R arm with link lengths `l1`, `l2`, standard DH.
pub fn planar_2r(l1: f64, l2: f64) -> NumRobot {
    Planar2r { l: [l1, l2], ..Planar2r::EXAMPLE }.robot(Convention::Standard)
}

/// The same arm written in modified DH (the last link becomes the tool transform).
pub fn planar_2r_modified(l1: f64, l2: f64) -> NumRobot {
    Planar2r { l: [l1, l2], ..Planar2r::EXAMPLE }.robot(Convention::Modified)
}

fn random_vector(rng: &mut ChaCha8Rng, half_width: f64) -> Vector3<f64> {
    Vector3::from_fn(|_, _| rng.gen_range(-half_width..half_width))
}

fn random_pose(rng: &mut ChaCha8Rng) -> Matrix4<f64> {
    let rotation = Rotation3::from_scaled_axis(random_vector(rng, 3.0));
    Matrix4::new_translation(&random_vector(rng, 0.5)) * rotation.to_homogeneous()
}

/// A symmetric positive definite inertia tensor, with a random principal frame.
fn random_inertia(rng: &mut ChaCha8Rng) -> Matrix3<f64> {
    let rotation = Rotation3::from_scaled_axis(random_vector(rng, 3.0));
    let principal = Matrix3::from_diagonal(&Vector3::from_fn(|_, _| rng.gen_range(0.01..0.5)));
    rotation * principal * rotation.transpose()
}

/// An arm with random DH values, inertial data, base, tool and gravity direction.
pub fn random_arm(rng: &mut ChaCha8Rng, convention: Convention, kinds: &[JointKind]) -> NumRobot {
    let joints = kinds
        .iter()
        .map(|&kind| NumJoint {
            kind,
            a: rng.gen_range(-0.6..0.6),
            alpha: rng.gen_range(-3.1..3.1),
            d: rng.gen_range(-0.4..0.4),
            theta: rng.gen_range(-3.1..3.1),
            offset: rng.gen_range(-0.5..0.5),
            mass: rng.gen_range(0.5..3.0),
            com: random_vector(rng, 0.3),
            inertia: random_inertia(rng),
            drive: NumDrive::default(),
        })
        .collect();
    NumRobot {
        convention,
        joints,
        chain: None,
        gravity: random_vector(rng, 1.0).normalize() * 9.81,
        base: random_pose(rng),
        tool: random_pose(rng),
    }
}

/// Random joint values in a range sensible for both revolute and prismatic joints.
pub fn random_q(rng: &mut ChaCha8Rng, n: usize) -> Vec<f64> {
    (0..n).map(|_| rng.gen_range(-1.5..1.5)).collect()
}

/// The DH table of `robot` written as a general chain (`Rz(q+offset) Tz(d) Tx(a) Rx(alpha)` per standard row,
/// `Tx(a) Rx(alpha) Tz(d) Rz(q+offset)` per modified one; a prismatic row slides in `Tz` instead), with the same
/// base, tool, gravity and inertial data, the latter moved from each DH link frame into the chain's link frame
/// (the frame right after the joint's motion).
pub fn as_chain(robot: &NumRobot) -> NumRobot {
    use crate::robot::{Axis, Motion};
    let fixed = |motion, axis, amount| NumElementary { motion, axis, joint: None, amount };
    let mut chain = Vec::new();
    // per row: the DH link frame in the chain's link frame
    let mut link_frames = Vec::new();
    for (i, j) in robot.joints.iter().enumerate() {
        let (turn, slide) = match j.kind {
            JointKind::Revolute => (
                NumElementary { motion: Motion::Rotation, axis: Axis::Z, joint: Some(i), amount: j.offset },
                fixed(Motion::Translation, Axis::Z, j.d),
            ),
            JointKind::Prismatic => (
                fixed(Motion::Rotation, Axis::Z, j.theta),
                NumElementary { motion: Motion::Translation, axis: Axis::Z, joint: Some(i), amount: j.offset },
            ),
        };
        let (a, alpha) = (fixed(Motion::Translation, Axis::X, j.a), fixed(Motion::Rotation, Axis::X, j.alpha));
        let row = match robot.convention {
            Convention::Standard => [turn, slide, a, alpha],
            Convention::Modified => [a, alpha, slide, turn],
        };
        let after = row.iter().position(|e| e.joint.is_some()).unwrap() + 1;
        link_frames.push(NumRobot::from_chain(
            row[after..].to_vec(),
            Vector3::zeros(),
            Matrix4::identity(),
            Matrix4::identity(),
        ));
        chain.extend(row);
    }
    let mut out = NumRobot::from_chain(chain, robot.gravity, robot.base, robot.tool);
    for ((to, from), frame) in out.joints.iter_mut().zip(&robot.joints).zip(&link_frames) {
        let f = super::fk(frame, &[]);
        let r: Matrix3<f64> = f.fixed_view::<3, 3>(0, 0).into_owned();
        to.mass = from.mass;
        to.com = r * from.com + f.fixed_view::<3, 1>(0, 3);
        to.inertia = r * from.inertia * r.transpose();
    }
    out
}

/// A chain of `kinds.len()` joints, each about or along a random axis, with up to three random fixed motions
/// before each joint and after the last, and a random base and tool.
pub fn random_chain(rng: &mut ChaCha8Rng, kinds: &[JointKind]) -> NumRobot {
    use crate::robot::{Axis, Motion};
    let motion = |rng: &mut ChaCha8Rng, joint: Option<(usize, JointKind)>| {
        let axis = Axis::ALL[rng.gen_range(0..3)];
        let kind = joint.map(|(_, k)| k);
        let rotation = match kind {
            Some(k) => k == JointKind::Revolute,
            None => rng.gen_bool(0.5),
        };
        let (motion, amount) = if rotation {
            (Motion::Rotation, rng.gen_range(-3.1..3.1))
        } else {
            (Motion::Translation, rng.gen_range(-0.5..0.5))
        };
        NumElementary { motion, axis, joint: joint.map(|(i, _)| i), amount }
    };
    let mut chain = Vec::new();
    for (i, &kind) in kinds.iter().enumerate() {
        for _ in 0..rng.gen_range(0..=3) {
            chain.push(motion(rng, None));
        }
        chain.push(motion(rng, Some((i, kind))));
    }
    for _ in 0..rng.gen_range(0..=3) {
        chain.push(motion(rng, None));
    }
    NumRobot::from_chain(chain, random_vector(rng, 1.0).normalize() * 9.81, random_pose(rng), random_pose(rng))
}
