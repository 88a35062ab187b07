//! URDF in: the UR5 and the Panda (and a small arm with every kind of axis) read by kingen, against an
//! independent reading of the same files written here: `urdf-rs` parses them (kingen reads them with
//! roxmltree), the pose and the Jacobian are nalgebra products of each joint's `origin * motion about its
//! axis`, and the dynamics is a recursive Newton–Euler in world coordinates over the URDF's own link frames,
//! with the links that hang off each moving body merged into it here, by the parallel-axis theorem.
//!
//! kingen's side is the closed-form program (what `kingen eval` prints) and the numeric path
//! (`Robot::numeric`), on 1000 seeded configurations per robot.
//!
//! Tolerances. Where kingen reads the angles as written (`--angles-as-written`) both sides compute the same
//! numbers: 1e-8. By default the UR5's `1.570796325` (pi/2 to 9 digits, 1.8e-9 rad short) is read as pi/2,
//! while the reference uses the file's digits, so the two describe arms 1e-9 rad apart: the pose and Jacobian
//! still agree within 1e-8, the dynamics within 1e-7 relative to the size of the quantity (a `C qd` of 10 N m
//! moves by some 1e-7 for such a turn; the test of the same arm read as written holds it to 1e-8). The Panda's
//! decimals are pi/2 and pi/4 to the last bit of an f64: 1e-8 throughout.

use kingen::dynamics::{newton_euler, Quantity};
use kingen::kinematics::{forward_kinematics, jacobian, JacobianFrame};
use kingen::robot::{parse_robot_with, LoadOptions, Robot};
use kingen::sym::{present, Name, Program, Q};
use kingen_tests::run_kingen;
use nalgebra::{DVector, Isometry3, Matrix3, Matrix4, Translation3, Unit, UnitQuaternion, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::collections::BTreeMap;

const UR5: &str = include_str!("../data/ur5.urdf");
const PANDA: &str = include_str!("../data/panda.urdf");

/// A small arm with every way of writing an axis: `0 -1 0`, `0 0 -1`, a general unit axis, a prismatic joint
/// along `-x`, fixed links with rotated inertial frames, a locked finger, and rpy angles that are not multiples
/// of pi/2.
const ODD_AXES: &str = r#"<?xml version="1.0"?>
<robot name="odd_axes">
  <link name="base"><inertial><mass value="5"/><inertia ixx="1" iyy="1" izz="1" ixy="0" iyz="0" ixz="0"/></inertial></link>
  <link name="l1"><inertial><origin xyz="0.01 0.02 0.1" rpy="0.1 0.2 0.3"/><mass value="2.5"/>
    <inertia ixx="0.03" iyy="0.025" izz="0.011" ixy="0.001" iyz="-0.002" ixz="0.0005"/></inertial></link>
  <link name="l2"><inertial><origin xyz="0.2 0 0.01"/><mass value="1.75"/>
    <inertia ixx="0.01" iyy="0.04" izz="0.035" ixy="0" iyz="0" ixz="0.001"/></inertial></link>
  <link name="l2_cover"><inertial><origin xyz="0 0.05 0" rpy="0 0 1.5707963267948966"/><mass value="0.3"/>
    <inertia ixx="0.002" iyy="0.001" izz="0.0015" ixy="0.0001" iyz="0" ixz="0"/></inertial></link>
  <link name="l3"><inertial><origin xyz="0 0.1 -0.05"/><mass value="1.2"/>
    <inertia ixx="0.012" iyy="0.008" izz="0.009" ixy="0.0003" iyz="0.0002" ixz="-0.0001"/></inertial></link>
  <link name="slider"><inertial><origin xyz="-0.05 0 0"/><mass value="0.8"/>
    <inertia ixx="0.001" iyy="0.002" izz="0.002" ixy="0" iyz="0" ixz="0"/></inertial></link>
  <link name="wrist"><inertial><origin xyz="0 0 0.03" rpy="0.4 -0.3 0.2"/><mass value="0.5"/>
    <inertia ixx="0.0011" iyy="0.0012" izz="0.0007" ixy="0.00001" iyz="0.00002" ixz="0.00003"/></inertial></link>
  <link name="finger"><inertial><origin xyz="0 0.01 0.02"/><mass value="0.05"/>
    <inertia ixx="0.00001" iyy="0.00001" izz="0.000005" ixy="0" iyz="0" ixz="0"/></inertial></link>
  <link name="flange"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/>
    <origin xyz="0 0 0.3"/><axis xyz="0 0 1"/></joint>
  <joint name="j2" type="continuous"><parent link="l1"/><child link="l2"/>
    <origin xyz="0 0.1 0.2" rpy="1.5707963267948966 0 0"/><axis xyz="0 -1 0"/></joint>
  <joint name="cover" type="fixed"><parent link="l2"/><child link="l2_cover"/>
    <origin xyz="0.1 0 0" rpy="0 0.5 0"/></joint>
  <joint name="j3" type="revolute"><parent link="l2"/><child link="l3"/>
    <origin xyz="0.4 0 0" rpy="0 0 0.3"/><axis xyz="0 0 -1"/></joint>
  <joint name="j4" type="prismatic"><parent link="l3"/><child link="slider"/>
    <origin xyz="0 0.3 0"/><axis xyz="-1 0 0"/></joint>
  <joint name="j5" type="revolute"><parent link="slider"/><child link="wrist"/>
    <origin xyz="0.05 0 0.1" rpy="-0.2 0.1 0.7"/><axis xyz="0.6 0 0.8"/></joint>
  <joint name="grip" type="prismatic"><parent link="wrist"/><child link="finger"/>
    <origin xyz="0 0 0.05"/><axis xyz="0 1 0"/></joint>
  <joint name="tool" type="fixed"><parent link="wrist"/><child link="flange"/>
    <origin xyz="0 0 0.08" rpy="0 3.141592653589793 0"/></joint>
</robot>
"#;

// ---------------------------------------------------------------------------------------------------------------
// The independent reading: urdf-rs and nalgebra.

/// One joint on the chain, as the reference reads it.
struct RefJoint {
    origin: Isometry3<f64>,
    kind: urdf_rs::JointType,
    axis: Vector3<f64>,
}

/// A moving body: mass, centre of mass and inertia about it, in the URDF link frame of the joint's child.
#[derive(Clone, Copy)]
struct RefBody {
    mass: f64,
    com: Vector3<f64>,
    inertia: Matrix3<f64>,
}

/// A moving joint at a configuration: its world axis, its world origin, the world pose of its child link.
type JointPose = (Vector3<f64>, Vector3<f64>, Isometry3<f64>);

/// The chain from the root to `tip` and one merged body per moving joint.
struct Reference {
    joints: Vec<RefJoint>,
    bodies: Vec<RefBody>,
}

fn pose(p: &urdf_rs::Pose) -> Isometry3<f64> {
    let r = UnitQuaternion::from_euler_angles(p.rpy[0], p.rpy[1], p.rpy[2]); // Rz(y) Ry(p) Rx(r)
    Isometry3::from_parts(Translation3::new(p.xyz[0], p.xyz[1], p.xyz[2]), r)
}

fn moves(kind: &urdf_rs::JointType) -> bool {
    !matches!(kind, urdf_rs::JointType::Fixed)
}

impl Reference {
    fn read(text: &str, tip: &str) -> Reference {
        let robot = urdf_rs::read_from_string(text).expect("urdf-rs reads the file");
        let parent_joint = |link: &str| robot.joints.iter().position(|j| j.child.link == link);
        let mut path = Vec::new();
        let mut at = tip.to_string();
        while let Some(k) = parent_joint(&at) {
            path.push(k);
            at = robot.joints[k].parent.link.clone();
        }
        path.reverse();
        let joints: Vec<RefJoint> = path
            .iter()
            .map(|&k| {
                let j = &robot.joints[k];
                RefJoint {
                    origin: pose(&j.origin),
                    kind: j.joint_type.clone(),
                    axis: Vector3::new(j.axis.xyz[0], j.axis.xyz[1], j.axis.xyz[2]).normalize(),
                }
            })
            .collect();
        let moving: Vec<usize> = path.iter().copied().filter(|&k| moves(&robot.joints[k].joint_type)).collect();
        let mut bodies = Vec::new();
        for &k in &moving {
            // every link below the joint's child, down to the next moving joint of the chain, at q = 0
            let mut parts = Vec::new();
            let mut stack = vec![(robot.joints[k].child.link.clone(), Isometry3::identity())];
            while let Some((link, at)) = stack.pop() {
                let l = robot.links.iter().find(|l| l.name == link).expect("the link exists");
                let i = &l.inertial;
                let frame = at * pose(&i.origin);
                let t = &i.inertia;
                let inertia = Matrix3::new(t.ixx, t.ixy, t.ixz, t.ixy, t.iyy, t.iyz, t.ixz, t.iyz, t.izz);
                let r = frame.rotation.to_rotation_matrix();
                parts.push(RefBody {
                    mass: i.mass.value,
                    com: frame.translation.vector,
                    inertia: r.matrix() * inertia * r.matrix().transpose(),
                });
                for (c, j) in robot.joints.iter().enumerate() {
                    if j.parent.link == link && !(moving.contains(&c)) {
                        stack.push((j.child.link.clone(), at * pose(&j.origin)));
                    }
                }
            }
            let mass: f64 = parts.iter().map(|p| p.mass).sum();
            let com = if mass > 0.0 {
                parts.iter().map(|p| p.com * p.mass).sum::<Vector3<f64>>() / mass
            } else {
                Vector3::zeros()
            };
            let inertia = parts
                .iter()
                .map(|p| {
                    let d = p.com - com;
                    p.inertia + p.mass * (Matrix3::identity() * d.dot(&d) - d * d.transpose())
                })
                .sum();
            bodies.push(RefBody { mass, com, inertia });
        }
        Reference { joints, bodies }
    }

    fn dof(&self) -> usize {
        self.bodies.len()
    }

    /// The world pose of the tip, and per moving joint its world axis, its world origin and the world pose of
    /// its child link.
    fn kinematics(&self, q: &[f64]) -> (Isometry3<f64>, Vec<JointPose>) {
        let mut t = Isometry3::identity();
        let mut out = Vec::new();
        let mut i = 0;
        for j in &self.joints {
            t *= j.origin;
            if moves(&j.kind) {
                let axis = t.rotation * j.axis;
                let origin = t.translation.vector;
                let motion = match j.kind {
                    urdf_rs::JointType::Prismatic => {
                        Isometry3::from_parts(Translation3::from(j.axis * q[i]), UnitQuaternion::identity())
                    }
                    _ => Isometry3::from_parts(
                        Translation3::identity(),
                        UnitQuaternion::from_axis_angle(&Unit::new_normalize(j.axis), q[i]),
                    ),
                };
                t *= motion;
                out.push((axis, origin, t));
                i += 1;
            }
        }
        (t, out)
    }

    fn prismatic(&self) -> Vec<bool> {
        self.joints.iter().filter(|j| moves(&j.kind)).map(|j| matches!(j.kind, urdf_rs::JointType::Prismatic)).collect()
    }

    /// The geometric Jacobian `[v; w]` of the tip's origin in world coordinates.
    fn jacobian(&self, q: &[f64]) -> Vec<[f64; 6]> {
        let (tip, joints) = self.kinematics(q);
        let p = tip.translation.vector;
        joints
            .iter()
            .zip(self.prismatic())
            .map(|((z, o, _), prismatic)| {
                let (v, w) = if prismatic { (*z, Vector3::zeros()) } else { (z.cross(&(p - o)), *z) };
                [v.x, v.y, v.z, w.x, w.y, w.z]
            })
            .collect()
    }

    /// Recursive Newton–Euler in world coordinates: the joint forces for `q, qd, qdd` under gravity `g`.
    fn rnea(&self, q: &[f64], qd: &[f64], qdd: &[f64], g: Vector3<f64>) -> DVector<f64> {
        let (_, joints) = self.kinematics(q);
        let prismatic = self.prismatic();
        let n = self.dof();
        // forward: angular velocity and acceleration, and the acceleration of the joint's origin (a point of
        // the body it moves)
        let (mut w, mut dw, mut point, mut a_point) = (Vector3::zeros(), Vector3::zeros(), Vector3::zeros(), -g);
        let mut forces = Vec::with_capacity(n);
        for i in 0..n {
            let (z, o, frame) = &joints[i];
            let r = o - point;
            let mut a_o = a_point + dw.cross(&r) + w.cross(&w.cross(&r));
            if prismatic[i] {
                a_o += z * qdd[i] + 2.0 * w.cross(&(z * qd[i]));
            } else {
                dw += z * qdd[i] + w.cross(&(z * qd[i]));
                w += z * qd[i];
            }
            point = *o;
            a_point = a_o;
            let b = &self.bodies[i];
            let c = frame * nalgebra::Point3::from(b.com);
            let rc = c.coords - o;
            let a_c = a_o + dw.cross(&rc) + w.cross(&w.cross(&rc));
            let rot = frame.rotation.to_rotation_matrix();
            let inertia = rot.matrix() * b.inertia * rot.matrix().transpose();
            forces.push((c.coords, b.mass * a_c, inertia * dw + w.cross(&(inertia * w))));
        }
        // backward: force and moment about each joint's origin
        let mut tau = DVector::zeros(n);
        let (mut f_next, mut n_next, mut o_next) = (Vector3::zeros(), Vector3::zeros(), Vector3::zeros());
        for i in (0..n).rev() {
            let (z, o, _) = &joints[i];
            let (c, force, moment) = &forces[i];
            let f = force + f_next;
            let m = moment + (c - o).cross(force) + n_next + (o_next - o).cross(&f_next);
            tau[i] = if prismatic[i] { z.dot(&f) } else { z.dot(&m) };
            (f_next, n_next, o_next) = (f, m, *o);
        }
        tau
    }

    /// M row by row, C qd, G and tau, in the order of kingen's `Quantity::ALL` program.
    fn dynamics(&self, q: &[f64], qd: &[f64], qdd: &[f64]) -> Vec<f64> {
        let n = self.dof();
        let g = Vector3::new(0.0, 0.0, -9.81);
        let zero = vec![0.0; n];
        let columns: Vec<DVector<f64>> = (0..n)
            .map(|j| {
                let mut e = zero.clone();
                e[j] = 1.0;
                self.rnea(q, &zero, &e, Vector3::zeros())
            })
            .collect();
        let mut out: Vec<f64> = (0..n).flat_map(|i| columns.iter().map(move |c| c[i])).collect();
        out.extend(self.rnea(q, qd, &zero, Vector3::zeros()).iter());
        out.extend(self.rnea(q, &zero, &zero, g).iter());
        out.extend(self.rnea(q, qd, qdd, g).iter());
        out
    }
}

fn matrix(iso: &Isometry3<f64>) -> Matrix4<f64> {
    iso.to_homogeneous()
}

// ---------------------------------------------------------------------------------------------------------------
// kingen's side.

fn load(text: &str, file: &str, tip: &str, angles_as_written: bool) -> Robot {
    // the reference below is rigid-body: the URDF's <dynamics> friction is checked in motors_friction.rs
    let options = LoadOptions { tip: Some(tip.to_string()), angles_as_written, rigid: true };
    parse_robot_with(text, file, &options).unwrap_or_else(|e| panic!("{e}"))
}

/// The closed-form programs of the tool pose (12 entries, column by column) and the Jacobian (row by row).
fn kinematics_programs(r: &Robot) -> (Program, Program) {
    let fk = forward_kinematics(r).unwrap();
    let pose = fk.tool.named_entries().into_iter().map(|(n, p)| (n, present(&p))).collect();
    let j = jacobian(&fk, JacobianFrame::Base).named_entries().into_iter().map(|(n, p)| (n, present(&p))).collect();
    (Program::build(r.joint_names(), pose), Program::build(r.joint_names(), j))
}

fn random_q(rng: &mut ChaCha8Rng, n: usize) -> Vec<f64> {
    (0..n).map(|_| rng.gen_range(-3.2..3.2)).collect()
}

fn close(what: &str, got: &[f64], expected: &[f64], abs: f64, rel: f64) {
    assert_eq!(got.len(), expected.len(), "{what}: lengths");
    let scale = expected.iter().fold(1.0_f64, |m, x| m.max(x.abs()));
    for (k, (g, e)) in got.iter().zip(expected).enumerate() {
        assert!((g - e).abs() <= abs.max(rel * scale), "{what}[{k}]: {g} vs {e} (difference {:e})", (g - e).abs());
    }
}

/// 1000 seeded configurations: the closed-form pose and Jacobian and the numeric path's against the reference.
fn kinematics_agree(r: &Robot, reference: &Reference, seed: u64, tolerance: f64) {
    let n = r.dof();
    assert_eq!(n, reference.dof());
    let (pose_program, jacobian_program) = kinematics_programs(r);
    let num = r.numeric(&|_| None).unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    for _ in 0..1000 {
        let q = random_q(&mut rng, n);
        let values = |name: Name| name.joint_index().map(|i| q[i - 1]);
        let (tip, _) = reference.kinematics(&q);
        let t = matrix(&tip);
        let expected_pose: Vec<f64> = (0..12).map(|k| t[(k % 3, k / 3)]).collect();
        let jac = reference.jacobian(&q);
        let expected_jacobian: Vec<f64> = (0..6).flat_map(|row| jac.iter().map(move |c| c[row])).collect();
        close("closed-form pose", &pose_program.eval(&values).unwrap(), &expected_pose, tolerance, 0.0);
        close("closed-form jacobian", &jacobian_program.eval(&values).unwrap(), &expected_jacobian, tolerance, 0.0);
        let t = kingen::numeric::fk(&num, &q);
        close("numeric pose", &(0..12).map(|k| t[(k % 3, k / 3)]).collect::<Vec<_>>(), &expected_pose, tolerance, 0.0);
        let j = kingen::numeric::jacobian(&num, &q, JacobianFrame::Base);
        let numeric_jacobian: Vec<f64> = (0..6).flat_map(|row| (0..n).map(move |c| (row, c))).map(|rc| j[rc]).collect();
        close("numeric jacobian", &numeric_jacobian, &expected_jacobian, tolerance, 0.0);
    }
}

/// 1000 seeded `(q, qd, qdd)`: kingen's Newton–Euler program (what `kingen eval` prints) against the reference.
fn closed_form_dynamics_agree(r: &Robot, reference: &Reference, seed: u64, relative: f64) {
    let n = r.dof();
    let program = newton_euler(r, &Quantity::ALL).unwrap().program();
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    for _ in 0..1000 {
        let (q, qd, qdd) = (random_q(&mut rng, n), random_q(&mut rng, n), random_q(&mut rng, n));
        let mut values: BTreeMap<Name, f64> = BTreeMap::new();
        for i in 0..n {
            values.insert(Name::joint(i + 1), q[i]);
            values.insert(kingen::dynamics::qd(i + 1), qd[i]);
            values.insert(kingen::dynamics::qdd(i + 1), qdd[i]);
        }
        let got = program.eval(&|name| values.get(&name).copied()).unwrap();
        close("closed-form dynamics", &got, &reference.dynamics(&q, &qd, &qdd), 1e-8, relative);
    }
}

/// 1000 seeded `(q, qd, qdd)`: the numeric RNEA and CRBA of `Robot::numeric` against the reference.
fn numeric_dynamics_agree(r: &Robot, reference: &Reference, seed: u64, relative: f64) {
    use kingen::numeric::{coriolis_torques, gravity_torques, mass_matrix, rnea};
    let n = r.dof();
    let num = r.numeric(&|_| None).unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    for _ in 0..1000 {
        let (q, qd, qdd) = (random_q(&mut rng, n), random_q(&mut rng, n), random_q(&mut rng, n));
        let m = mass_matrix(&num, &q);
        let mut got: Vec<f64> = (0..n).flat_map(|i| (0..n).map(move |j| (i, j))).map(|ij| m[ij]).collect();
        got.extend(coriolis_torques(&num, &q, &qd).iter());
        got.extend(gravity_torques(&num, &q).iter());
        got.extend(rnea(&num, &q, &qd, &qdd).iter());
        close("numeric dynamics", &got, &reference.dynamics(&q, &qd, &qdd), 1e-8, relative);
    }
}

// ---------------------------------------------------------------------------------------------------------------
// The tests.

#[test]
fn ur5_kinematics_equal_the_urdf_transforms() {
    let reference = Reference::read(UR5, "tool0");
    kinematics_agree(&load(UR5, "ur5.urdf", "tool0", false), &reference, 1, 1e-8);
    kinematics_agree(&load(UR5, "ur5.urdf", "tool0", true), &reference, 2, 1e-8);
}

#[test]
fn panda_kinematics_equal_the_urdf_transforms() {
    for (tip, seed) in [("panda_link8", 3), ("panda_hand_tcp", 4)] {
        kinematics_agree(&load(PANDA, "panda.urdf", tip, false), &Reference::read(PANDA, tip), seed, 1e-8);
    }
}

/// [`ODD_AXES`] with joint 5 about `(1/2, 1/2, 1/sqrt 2)`: turned onto z by `Rz(pi/4) Ry(pi/4)`, multiples of
/// pi that the algebra names today.
fn odd_axes_at_pi_multiples() -> String {
    ODD_AXES.replace("0.6 0 0.8", "0.5 0.5 0.7071067811865476")
}

#[test]
fn every_kind_of_axis_gives_the_urdf_transforms() {
    let text = odd_axes_at_pi_multiples();
    let r = load(&text, "odd.urdf", "flange", false);
    let chain: Vec<String> = r.chain.as_ref().unwrap().iter().map(ToString::to_string).collect();
    let chain = chain.join(" ");
    for motions in [
        "Rz(pi) Ry(q2) Rz(-pi)",
        "Rx(pi) Rz(q3) Rx(-pi)",
        "Rz(pi) Tx(q4) Rz(-pi)",
        "Rz(pi/4) Ry(pi/4) Rz(q5) Ry(-pi/4) Rz(-pi/4) Tz(0.08) Ry(pi)",
    ] {
        assert!(chain.contains(motions), "{motions} in {chain}");
    }
    kinematics_agree(&r, &Reference::read(&text, "flange"), 5, 1e-8);
}

#[test]
fn a_general_axis_gives_the_urdf_transforms_and_dynamics() {
    let reference = Reference::read(ODD_AXES, "flange");
    let r = load(ODD_AXES, "odd.urdf", "flange", false);
    kinematics_agree(&r, &reference, 13, 1e-8);
    closed_form_dynamics_agree(&r, &reference, 14, 1e-8);
}

#[test]
fn ur5_closed_form_dynamics_equal_rnea_on_the_urdf_inertials() {
    let reference = Reference::read(UR5, "tool0");
    // the same arm: the angles as written
    closed_form_dynamics_agree(&load(UR5, "ur5.urdf", "tool0", true), &reference, 6, 1e-8);
    // pi/2 in place of 1.570796325: an arm turned by 1.8e-9 rad at three joints, so a C qd of 10 N m moves by
    // some 1e-7 (1e-8 relative)
    closed_form_dynamics_agree(&load(UR5, "ur5.urdf", "tool0", false), &reference, 15, 1e-7);
}

#[test]
fn panda_closed_form_dynamics_equal_rnea_with_the_hand_and_fingers_merged() {
    let reference = Reference::read(PANDA, "panda_link8");
    closed_form_dynamics_agree(&load(PANDA, "panda.urdf", "panda_link8", false), &reference, 7, 1e-8);
}

#[test]
fn every_kind_of_axis_gives_the_urdf_dynamics() {
    let text = odd_axes_at_pi_multiples();
    let r = load(&text, "odd.urdf", "flange", false);
    assert!(
        r.notes.iter().any(|n| n.contains("joint grip (prismatic, off the chain to flange) locked at 0")),
        "{:?}",
        r.notes
    );
    closed_form_dynamics_agree(&r, &Reference::read(&text, "flange"), 8, 1e-8);
}

#[test]
fn numeric_dynamics_of_urdf_robots_equal_rnea_on_the_urdf_inertials() {
    let ur5 = Reference::read(UR5, "tool0");
    numeric_dynamics_agree(&load(UR5, "ur5.urdf", "tool0", true), &ur5, 9, 1e-8);
    let panda = Reference::read(PANDA, "panda_link8");
    numeric_dynamics_agree(&load(PANDA, "panda.urdf", "panda_link8", false), &panda, 10, 1e-8);
    let odd = odd_axes_at_pi_multiples();
    numeric_dynamics_agree(&load(&odd, "odd.urdf", "flange", false), &Reference::read(&odd, "flange"), 11, 1e-8);
}

#[test]
fn numbers_are_read_exactly_and_the_model_is_the_urdf() {
    let r = load(UR5, "ur5.urdf", "tool0", false);
    let chain: Vec<String> = r.chain.as_ref().unwrap().iter().map(ToString::to_string).collect();
    assert_eq!(
        chain.join(" "),
        "Tz(0.089159) Rz(q1) Ty(0.13585) Ry(pi/2) Ry(q2) Ty(-0.1197) Tz(0.425) Ry(q3) Tz(0.39225) Ry(pi/2) Ry(q4) \
         Ty(0.093) Rz(q5) Tz(0.09465) Ry(q6) Ty(0.0823) Rx(-pi/2)"
    );
    let first = &r.chain.as_ref().unwrap()[0].amount;
    assert_eq!(*first, kingen::sym::Expr::Num(Q::new(89159, 1_000_000)), "0.089159 is exactly 89159/1000000");
    assert_eq!(r.name, "ur5");
    assert_eq!(
        r.joint_labels,
        ["shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint", "wrist_1_joint", "wrist_2_joint", "wrist_3_joint"]
    );
    assert_eq!(
        r.notes[0],
        "ur5.urdf: joints q1 = shoulder_pan_joint, q2 = shoulder_lift_joint, q3 = elbow_joint, q4 = wrist_1_joint, \
         q5 = wrist_2_joint, q6 = wrist_3_joint"
    );
    // every UR5 body is one link (tool0 and ee_link have no mass), its inertial data exactly as written
    let upper_arm = r.inertial(1).unwrap();
    assert_eq!(upper_arm.mass, kingen::sym::Expr::Num(Q::new(8393, 1000)));
    assert_eq!(upper_arm.com[2], kingen::sym::Expr::Num(Q::new(28, 100)));
    assert_eq!(r.chain_inertial.len(), 6);
    // the base link (4 kg) is fixed to the world: it is no body of the chain
    assert!(r.notes.iter().any(|n| n == "ur5.urdf: joint shoulder_lift_joint origin rpy 1.570796325 read as pi/2"));
    assert!(r.notes.iter().any(|n| n.contains("wrist_3_link-tool0_fixed_joint origin rpy -1.570796325 read as -pi/2")));

    // the Panda's hand and fingers are merged into link 7's body: 0.735522 + 0.73 + 2 * 0.015 kg, exactly
    let p = load(PANDA, "panda.urdf", "panda_link8", false);
    assert_eq!(p.dof(), 7);
    assert_eq!(p.inertial(6).unwrap().mass, kingen::sym::Expr::Num(Q::new(1_495_522, 1_000_000)));
    let locked: Vec<&String> = p.notes.iter().filter(|n| n.contains("locked at 0")).collect();
    assert_eq!(locked.len(), 2, "{:?}", p.notes);
    assert!(locked[0].contains("panda_finger_joint") && locked[0].contains("panda_joint7"), "{}", locked[0]);
    assert!(p
        .notes
        .iter()
        .any(|n| n == "panda.urdf: joint panda_hand_joint origin rpy -0.7853981633974483 read as -pi/4"));
}

#[test]
fn a_missing_inertial_is_no_error_until_dynamics_is_asked() {
    let arm = r#"<robot name="bare"><link name="a"/><link name="b"/>
        <joint name="j" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/></joint></robot>"#;
    let r = parse_robot_with(arm, "bare.urdf", &LoadOptions::default()).unwrap();
    assert_eq!(r.chain_inertial, [None]);
    assert!(!kingen::dynamics::has_inertia(&r));
}

/// `(urdf text, tip, words the message must hold)`.
const BAD: &[(&str, Option<&str>, &[&str])] = &[
    ("<html><body/></html>", None, &["not a URDF file", "expected a <robot> element", "<html>"]),
    ("<robot name='x'><link name='a'>", None, &["not a URDF file", "does not parse"]),
    ("name = 'not xml'", None, &["not a URDF file", "does not parse"]),
    (
        "<robot name='x'><link name='a'/><link name='b'/><joint name='free' type='floating'><parent link='a'/><child link='b'/></joint></robot>",
        None,
        &["joint free is floating", "serial chain"],
    ),
    (
        "<robot name='x'><link name='a'/><link name='b'/><joint name='plane' type='planar'><parent link='a'/><child link='b'/></joint></robot>",
        None,
        &["joint plane is planar"],
    ),
    (
        "<robot name='x'><link name='a'/><link name='b'/><link name='c'/>
         <joint name='j1' type='revolute'><parent link='a'/><child link='b'/></joint>
         <joint name='j2' type='revolute'><parent link='b'/><child link='c'/><mimic joint='j1'/></joint></robot>",
        None,
        &["joint j2 mimics joint j1", "mimic"],
    ),
    (
        "<robot name='x'><link name='a'/><link name='b'/><link name='c'/>
         <joint name='j1' type='revolute'><parent link='a'/><child link='c'/></joint>
         <joint name='j2' type='revolute'><parent link='b'/><child link='c'/></joint></robot>",
        None,
        &["link c has two parent joints, j1 and j2", "loops are not supported"],
    ),
    (
        "<robot name='x'><link name='a'/><link name='b'/>
         <joint name='j1' type='revolute'><parent link='a'/><child link='b'/></joint>
         <joint name='j2' type='revolute'><parent link='b'/><child link='a'/></joint></robot>",
        None,
        &["no root link", "loop"],
    ),
    (
        "<robot name='x'><link name='a'/><link name='b'/><link name='c'/><link name='d'/>
         <joint name='j1' type='revolute'><parent link='a'/><child link='b'/></joint>
         <joint name='j2' type='revolute'><parent link='c'/><child link='d'/></joint></robot>",
        None,
        &["several root links (a, c)"],
    ),
    (
        "<robot name='x'><link name='a'/><link name='b'/><link name='c'/><link name='d'/>
         <joint name='j1' type='revolute'><parent link='a'/><child link='b'/></joint>
         <joint name='j2' type='revolute'><parent link='c'/><child link='d'/></joint>
         <joint name='j3' type='revolute'><parent link='d'/><child link='c'/></joint></robot>",
        None,
        &["links c, d are joined in a loop", "not to the root link a"],
    ),
    (
        "<robot name='x'><link name='a'/><link name='b'/><joint name='j' type='revolute'><parent link='a'/><child link='b'/></joint></robot>",
        Some("nope"),
        &["tip nope: there is no link nope", "the links are a, b"],
    ),
    (
        "<robot name='x'><link name='a'/><link name='b'/><joint name='j' type='fixed'><parent link='a'/><child link='b'/></joint></robot>",
        None,
        &["no moving joint"],
    ),
    (
        "<robot name='x'><link name='a'/><link name='b'/><link name='c'/>
         <joint name='j1' type='fixed'><parent link='a'/><child link='b'/></joint>
         <joint name='j2' type='revolute'><parent link='b'/><child link='c'/></joint></robot>",
        Some("b"),
        &["no moving joint between the root link a and the tip b"],
    ),
    (
        "<robot name='x'><link name='a'/><link name='b'/><link name='c'/>
         <joint name='j1' type='revolute'><parent link='a'/><child link='b'/></joint>
         <joint name='j2' type='prismatic'><parent link='a'/><child link='c'/></joint></robot>",
        None,
        &["several links (b, c)", "--tip LINK", "tip: \"LINK\""],
    ),
    (
        "<robot name='x'><link name='a'/><joint name='j' type='revolute'><parent link='a'/><child link='ghost'/></joint></robot>",
        None,
        &["joint j: its child link ghost is not defined"],
    ),
    (
        "<robot name='x'><link name='a'/><link name='b'/><joint name='j' type='revolute'><parent link='a'/><child link='b'/><origin xyz='0 0.1 x'/></joint></robot>",
        None,
        &["joint j origin xyz: expected 3 numbers", "`0 0.1 x`"],
    ),
    (
        "<robot name='x'><link name='a'/><link name='b'/><joint name='j' type='revolute'><parent link='a'/><child link='b'/><origin xyz='0 0 1e999999999'/></joint></robot>",
        None,
        &["joint j origin xyz: expected 3 numbers", "1e999999999"],
    ),
    (
        "<robot name='x'><link name='a'/><link name='b'/><joint name='j' type='hinge'><parent link='a'/><child link='b'/></joint></robot>",
        None,
        &["joint j: unknown joint type `hinge`"],
    ),
    (
        "<robot name='x'><link name='a'><inertial><mass value='heavy'/><inertia ixx='1' iyy='1' izz='1' ixy='0' iyz='0' ixz='0'/></inertial></link></robot>",
        None,
        &["link a inertial mass value: expected a number, found `heavy`"],
    ),
    (
        "<robot name='x'><link name='a'/><link name='b'/><joint name='j' type='revolute'><parent link='a'/><child link='b'/><axis xyz='0 0 0'/></joint></robot>",
        None,
        &["joint j: the axis 0 0 0 has no direction"],
    ),
];

#[test]
fn every_bad_urdf_gets_one_clear_line() {
    for (text, tip, words) in BAD {
        let options = LoadOptions { tip: tip.map(str::to_string), ..LoadOptions::default() };
        let e = parse_robot_with(text, "bad.urdf", &options).map(|_| ()).unwrap_err();
        let line = e.to_string();
        assert!(line.starts_with("bad.urdf"), "{line}");
        assert!(!line.contains('\n'), "one line: {line}");
        for w in *words {
            assert!(line.contains(w), "`{w}` in: {line}");
        }
    }
    // the panda's two fingers end the moving joints: the candidates are named
    let e = parse_robot_with(PANDA, "panda.urdf", &LoadOptions::default()).unwrap_err();
    assert!(e.to_string().contains("(panda_leftfinger, panda_rightfinger)"), "{e}");
    // located: the line of the offending joint
    let e = parse_robot_with(BAD[5].0, "bad.urdf", &LoadOptions::default()).unwrap_err();
    assert_eq!(e.line, Some(3), "{e}");
}

#[test]
fn the_command_line_reads_urdf_with_tip_and_notes() {
    let (code, out, err) = run_kingen(&["fk", "data/ur5.urdf", "--tip", "tool0"]);
    assert_eq!(code, Some(0), "{err}");
    for atom in ["c234", "s23", "c1", "0.39225"] {
        assert!(out.contains(atom), "{atom} in:\n{out}");
    }
    assert!(err.contains("note: ur5.urdf: joint shoulder_lift_joint origin rpy 1.570796325 read as pi/2\n"), "{err}");
    assert_eq!(err.matches("shoulder_lift_joint origin rpy").count(), 1, "each note once: {err}");
    // its meaning: p_z is the reference's at a configuration
    let p_z = out.lines().find_map(|l| l.strip_prefix("p_z = ")).expect("a p_z line");
    let p_z = kingen::sym::parse(p_z).unwrap();
    let q = [0.3, -0.7, 1.1, 0.2, -0.4, 0.9];
    let values = |n: Name| n.joint_index().map(|i| q[i - 1]);
    let (tip, _) = Reference::read(UR5, "tool0").kinematics(&q);
    assert!((p_z.eval(&values, &[]).unwrap() - tip.translation.z).abs() < 1e-8);

    // eval: --tip after the command, as a global option; --angles-as-written keeps the decimals (no notes)
    let (code, out, err) = run_kingen(&["eval", "data/panda.urdf", "--tip", "panda_link8", "--q", "0,0,0,-1,0,1,0"]);
    assert_eq!(code, Some(0), "{err}");
    let json: serde_json::Value = serde_json::from_str(&out).unwrap();
    let (tip, _) = Reference::read(PANDA, "panda_link8").kinematics(&[0.0, 0.0, 0.0, -1.0, 0.0, 1.0, 0.0]);
    assert!((json["fk"][0][3].as_f64().unwrap() - tip.translation.x).abs() < 1e-8, "{out}");
    let (code, _, err) = run_kingen(&["--angles-as-written", "fk", "data/ur5.urdf", "--tip", "tool0"]);
    assert_eq!(code, Some(0), "{err}");
    assert!(!err.contains("read as"), "{err}");

    // errors: one line, exit 2
    let (code, _, err) = run_kingen(&["fk", "data/panda.urdf"]);
    assert_eq!(code, Some(2));
    assert!(err.contains("panda_leftfinger, panda_rightfinger") && err.contains("--tip"), "{err}");
    let (code, _, err) = run_kingen(&["jacobian", "data/ur5.urdf", "--tip", "no_such_link"]);
    assert_eq!(code, Some(2));
    assert!(err.contains("tip no_such_link: there is no link no_such_link"), "{err}");
}

kingen_macros::robot! {
    /// The UR5 from its URDF, to the tool flange.
    mod ur5 {
        file: "data/ur5.urdf",
        tip: "tool0",
        functions: [fk, jacobian],
    }
}

kingen_macros::robot! {
    /// The Panda from its URDF, to the flange.
    mod panda {
        file: "data/panda.urdf",
        tip: "panda_link8",
        functions: [fk],
    }
}

#[test]
fn the_macro_reads_urdf_files() {
    let mut rng = ChaCha8Rng::seed_from_u64(12);
    let (ur5_ref, panda_ref) = (Reference::read(UR5, "tool0"), Reference::read(PANDA, "panda_link8"));
    for _ in 0..100 {
        let q: [f64; 6] = std::array::from_fn(|_| rng.gen_range(-3.2..3.2));
        let t = matrix(&ur5_ref.kinematics(&q).0);
        let got = ur5::fk(&q);
        for i in 0..3 {
            for k in 0..4 {
                assert!((got[i][k] - t[(i, k)]).abs() < 1e-8, "ur5 fk[{i}][{k}]");
            }
        }
        let j = ur5::jacobian(&q);
        let expected = ur5_ref.jacobian(&q);
        for row in 0..6 {
            for col in 0..6 {
                assert!((j[row][col] - expected[col][row]).abs() < 1e-8, "ur5 jacobian[{row}][{col}]");
            }
        }
        let q: [f64; 7] = std::array::from_fn(|_| rng.gen_range(-3.2..3.2));
        let t = matrix(&panda_ref.kinematics(&q).0);
        let got = panda::fk(&q);
        for i in 0..3 {
            for k in 0..4 {
                assert!((got[i][k] - t[(i, k)]).abs() < 1e-8, "panda fk[{i}][{k}]");
            }
        }
    }
}
