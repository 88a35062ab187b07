//! The Denavit–Hartenberg model: conventions, joint kinds, and a robot whose every parameter is an expression.

use super::{Drive, Elementary};
use crate::sym::{Expr, Name};

/// Which DH convention a table is written in.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Convention {
    /// `A_i = Rotz(theta_i) Transz(d_i) Transx(a_i) Rotx(alpha_i)`.
    Standard,
    /// Craig's modified DH: `A_i = Transx(a_{i-1}) Rotx(alpha_{i-1}) Transz(d_i) Rotz(theta_i)`; row `i` holds
    /// `a_{i-1}` and `alpha_{i-1}`.
    Modified,
}

/// Whether a joint turns or slides.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum JointKind {
    /// `theta = q_i + offset`.
    Revolute,
    /// `d = q_i + offset`.
    Prismatic,
}

/// Mass, centre of mass (link frame) and inertia tensor `[Ixx, Iyy, Izz, Ixy, Iyz, Ixz]` about the centre of
/// mass, in the link frame.
#[derive(Clone, Debug, PartialEq)]
pub struct Inertial {
    /// Mass of the link.
    pub mass: Expr,
    /// Centre of mass in the link's frame.
    pub com: [Expr; 3],
    /// `[Ixx, Iyy, Izz, Ixy, Iyz, Ixz]` about the centre of mass, in the link's frame.
    pub inertia: [Expr; 6],
}

/// One row of a DH table. For a revolute joint `theta` is ignored in favour of `q_i + offset`, for a prismatic
/// one `d` is.
#[derive(Clone, Debug, PartialEq)]
pub struct Joint {
    /// Revolute or prismatic.
    pub kind: JointKind,
    /// Link length (`a_{i-1}` in the modified convention).
    pub a: Expr,
    /// Link twist (`alpha_{i-1}` in the modified convention).
    pub alpha: Expr,
    /// Link offset.
    pub d: Expr,
    /// Joint angle.
    pub theta: Expr,
    /// Constant added to the joint variable.
    pub offset: Expr,
    /// Inertial data, when given.
    pub inertial: Option<Inertial>,
}

/// A serial arm: a DH table (or a general chain of elementary motions), optional fixed base and tool
/// transforms, gravity.
#[derive(Clone, Debug, PartialEq)]
pub struct Robot {
    /// Short name, such as `puma560`.
    pub name: String,
    /// One line saying what the arm is.
    pub description: String,
    /// The convention of the table.
    pub convention: Convention,
    /// The rows, base to tip (empty when the arm is given as a `chain`).
    pub joints: Vec<Joint>,
    /// A general chain of elementary motions in place of DH rows; its joints are `q1..qn` in order.
    pub chain: Option<Vec<Elementary>>,
    /// Gravity in the base frame.
    pub gravity: [Expr; 3],
    /// A fixed transform before joint 1 (row-major 4x4).
    pub base: Option<[[Expr; 4]; 4]>,
    /// A fixed transform after the last joint (row-major 4x4).
    pub tool: Option<[[Expr; 4]; 4]>,
    /// The inertial data of a chain's moving bodies, one entry per joint (body `i` is the link joint `i` moves,
    /// described in frame `i`, the pose right after joint `i`'s motion); empty for a DH table, whose rows carry
    /// their own, and for a chain without masses.
    pub chain_inertial: Vec<Option<Inertial>>,
    /// Each joint's motor and friction ([`Drive`]), base to tip; empty, or `None` for a joint, when there are
    /// none (a rigid-body model).
    pub drives: Vec<Option<Drive>>,
    /// The joints' own names, base to tip (a URDF's `shoulder_pan_joint`), shown beside `q1 .. qn`; empty when
    /// the joints have no names of their own.
    pub joint_labels: Vec<String>,
    /// What reading the description decided for the user (`1.570796325 read as pi/2`, a gripper joint locked
    /// at 0), one line each, for the command line to say once on stderr.
    pub notes: Vec<String>,
}

impl Robot {
    /// The number of joints.
    #[must_use]
    pub fn dof(&self) -> usize {
        match &self.chain {
            Some(chain) => chain.iter().filter(|e| e.joint().is_some()).count(),
            None => self.joints.len(),
        }
    }
    /// The joint variables `q1 .. qn`.
    #[must_use]
    pub fn joint_names(&self) -> Vec<Name> {
        (1..=self.dof()).map(Name::joint).collect()
    }
    /// The inertial data of the body joint `i` (0-based) moves, from its DH row or the chain's list.
    #[must_use]
    pub fn inertial(&self, i: usize) -> Option<&Inertial> {
        match &self.chain {
            Some(_) => self.chain_inertial.get(i).and_then(Option::as_ref),
            None => self.joints.get(i).and_then(|j| j.inertial.as_ref()),
        }
    }
    /// The motor and friction of joint `i` (0-based), when it has any.
    #[must_use]
    pub fn drive(&self, i: usize) -> Option<&Drive> {
        self.drives.get(i).and_then(Option::as_ref).filter(|d| !d.is_none())
    }
    /// True when some joint has motor or friction data.
    #[must_use]
    pub fn has_drives(&self) -> bool {
        (0..self.dof()).any(|i| self.drive(i).is_some())
    }
    /// The rigid-body model: the same arm without its motors and friction (`--rigid`).
    #[must_use]
    pub fn rigid(&self) -> Robot {
        Robot { drives: Vec::new(), ..self.clone() }
    }
    /// Each joint's kind, base to tip (from the DH rows, or from the chain's joint motions).
    #[must_use]
    pub fn joint_kinds(&self) -> Vec<JointKind> {
        match &self.chain {
            Some(chain) => chain.iter().filter(|e| e.joint().is_some()).map(Elementary::kind).collect(),
            None => self.joints.iter().map(|j| j.kind).collect(),
        }
    }
}
