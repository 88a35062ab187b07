//! The geometric Jacobian, built from the joint axes that forward kinematics records.
//!
//! Column `i` is `[z_i x (p - o_i); z_i]` for a revolute joint and `[z_i; 0]` for a prismatic one, `(z_i, o_i)`
//! the joint's axis ([`JointAxis`]) and `p` the reference point (the tool origin unless asked otherwise). Only
//! the axes in base coordinates are used, never the DH table, so any chain whose [`Fk`] records its axes (both DH
//! conventions, general transform chains) gets a Jacobian. Rows are `[v; omega]`.

use super::{Fk, JointAxis, Transform};
use crate::robot::JointKind;
use crate::sym::{Name, TrigPoly};

pub use crate::numeric::JacobianFrame;

/// A 3-vector of exact entries.
pub type Vec3 = [TrigPoly; 3];

/// A 6 x n Jacobian with exact entries, stored by columns (one per joint); rows `[v; omega]`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Jacobian {
    /// `columns[j]` is `[vx, vy, vz, wx, wy, wz]` of joint `j + 1`.
    pub columns: Vec<[TrigPoly; 6]>,
}

pub(super) fn cross(a: &Vec3, b: &Vec3) -> Vec3 {
    let m = |i: usize, j: usize| &(&a[i] * &b[j]) - &(&a[j] * &b[i]);
    [m(1, 2), m(2, 0), m(0, 1)]
}

fn sub(a: &Vec3, b: &Vec3) -> Vec3 {
    std::array::from_fn(|i| &a[i] - &b[i])
}

/// `R^T v`: the base-frame vector `v` in the coordinates of a frame with orientation `R`.
#[must_use]
pub fn rotate_into(r: &[[TrigPoly; 3]; 3], v: &Vec3) -> Vec3 {
    std::array::from_fn(|i| (0..3).fold(TrigPoly::zero(), |acc, k| &acc + &(&r[k][i] * &v[k])))
}

fn column(joint: &JointAxis, point: &Vec3) -> [TrigPoly; 6] {
    let (v, w) = match joint.kind {
        JointKind::Revolute => (cross(&joint.axis, &sub(point, &joint.origin)), joint.axis.clone()),
        JointKind::Prismatic => (joint.axis.clone(), std::array::from_fn(|_| TrigPoly::zero())),
    };
    let [v0, v1, v2] = v;
    let [w0, w1, w2] = w;
    [v0, v1, v2, w0, w1, w2]
}

/// The Jacobian of the velocity of the point `point` (base coordinates) and of the angular velocity, in base
/// coordinates. `det` of a square one does not depend on the point (see [`crate::kinematics::singularities`]).
#[must_use]
pub fn jacobian_at(fk: &Fk, point: &Vec3) -> Jacobian {
    Jacobian { columns: fk.joints.iter().map(|j| column(j, point)).collect() }
}

/// The geometric Jacobian of the tool frame: the velocity of its origin and its angular velocity, in base
/// coordinates or in the tool frame's own axes.
///
/// # Example
/// ```
/// use kingen::kinematics::{forward_kinematics, jacobian, JacobianFrame};
/// use kingen::sym::{parse, present};
/// let fk = forward_kinematics(&kingen::robot::builtin("planar2r").unwrap()).unwrap();
/// let j = jacobian(&fk, JacobianFrame::Base);
/// // the lecture's dx/dq1 = -L1 s1 - L2 s12
/// assert_eq!(j.entry(0, 0), parse("-L1*s1 - L2*s12").unwrap().to_trig().unwrap());
/// assert_eq!(kingen::sym::text(&present(&j.entry(1, 1))), "L2*c12");
/// ```
#[must_use]
pub fn jacobian(fk: &Fk, frame: JacobianFrame) -> Jacobian {
    let base = jacobian_at(fk, &fk.tool.p);
    match frame {
        JacobianFrame::Base => base,
        JacobianFrame::Tool => base.rotated_into(&fk.tool),
    }
}

/// The analytic form of the position rows: `dp/dq_j` of the tool position, by differentiating the FK closed form
/// (column `j` for joint `q{j+1}`). Equal to the first three rows of the geometric Jacobian.
#[must_use]
pub fn position_jacobian_by_differentiation(fk: &Fk) -> Vec<Vec3> {
    (1..=fk.joints.len())
        .map(|j| {
            let q = Name::joint(j);
            std::array::from_fn(|i| fk.tool.p[i].diff(q))
        })
        .collect()
}

/// The names of the rows, as the Jacobian's linear and angular velocity components.
pub const ROW_NAMES: [&str; 6] = ["vx", "vy", "vz", "wx", "wy", "wz"];

impl Jacobian {
    /// The number of columns (joints).
    #[must_use]
    pub fn dof(&self) -> usize {
        self.columns.len()
    }
    /// Entry `(row, column)`, both 0-based.
    #[must_use]
    pub fn entry(&self, row: usize, col: usize) -> TrigPoly {
        self.columns[col][row].clone()
    }
    /// The matrix by rows.
    #[must_use]
    pub fn rows(&self) -> Vec<Vec<TrigPoly>> {
        (0..6).map(|r| self.columns.iter().map(|c| c[r].clone()).collect()).collect()
    }
    /// Both halves expressed in the axes of `frame` (`R^T v`, `R^T omega`). The reference point stays.
    #[must_use]
    pub fn rotated_into(&self, frame: &Transform) -> Jacobian {
        let columns = self
            .columns
            .iter()
            .map(|c| {
                let [v0, v1, v2] = rotate_into(&frame.r, &[c[0].clone(), c[1].clone(), c[2].clone()]);
                let [w0, w1, w2] = rotate_into(&frame.r, &[c[3].clone(), c[4].clone(), c[5].clone()]);
                [v0, v1, v2, w0, w1, w2]
            })
            .collect();
        Jacobian { columns }
    }
    /// The name of entry `(row, col)` (0-based): `J11 .. J6n`, 1-based row then column; `J1_10` once a column
    /// number has two digits, so that names stay unambiguous.
    #[must_use]
    pub fn entry_name(&self, row: usize, col: usize) -> String {
        if self.dof() >= 10 {
            format!("J{}_{}", row + 1, col + 1)
        } else {
            format!("J{}{}", row + 1, col + 1)
        }
    }
    /// Every entry with its name, row-major.
    #[must_use]
    pub fn named_entries(&self) -> Vec<(String, TrigPoly)> {
        let mut out = Vec::with_capacity(6 * self.dof());
        for r in 0..6 {
            for c in 0..self.dof() {
                out.push((self.entry_name(r, c), self.entry(r, c)));
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::forward_kinematics;
    use crate::robot::{builtin, builtin_names};
    use crate::sym::parse;

    fn tp(s: &str) -> TrigPoly {
        parse(s).unwrap().to_trig().unwrap()
    }

    #[test]
    fn planar_2r_is_the_lecture_jacobian() {
        let fk = forward_kinematics(&builtin("planar2r").unwrap()).unwrap();
        let j = jacobian(&fk, JacobianFrame::Base);
        assert_eq!(j.entry(0, 0), tp("-L1*s1 - L2*s12"));
        assert_eq!(j.entry(0, 1), tp("-L2*s12"));
        assert_eq!(j.entry(1, 0), tp("L1*c1 + L2*c12"));
        assert_eq!(j.entry(1, 1), tp("L2*c12"));
        for r in [2, 3, 4] {
            assert!(j.entry(r, 0).is_zero() && j.entry(r, 1).is_zero());
        }
        assert_eq!((j.entry(5, 0), j.entry(5, 1)), (TrigPoly::one(), TrigPoly::one()));
        assert_eq!(j.entry_name(5, 1), "J62");
    }

    #[test]
    fn geometric_position_rows_equal_the_derivative_of_fk() {
        for name in builtin_names() {
            let fk = forward_kinematics(&builtin(name).unwrap()).unwrap();
            let j = jacobian(&fk, JacobianFrame::Base);
            for (c, d) in position_jacobian_by_differentiation(&fk).iter().enumerate() {
                for (r, dr) in d.iter().enumerate() {
                    assert_eq!(j.entry(r, c), *dr, "{name} J{}{}", r + 1, c + 1);
                }
            }
        }
    }

    #[test]
    fn tool_frame_rotates_back_to_base() {
        let fk = forward_kinematics(&builtin("rrp").unwrap()).unwrap();
        let base = jacobian(&fk, JacobianFrame::Base);
        let tool = jacobian(&fk, JacobianFrame::Tool);
        // R R^T = I, so R (R^T v) is v again
        let inverse = Transform {
            r: std::array::from_fn(|i| std::array::from_fn(|k| fk.tool.r[k][i].clone())),
            p: fk.tool.p.clone(),
        };
        assert_eq!(tool.rotated_into(&inverse), base);
    }
}
