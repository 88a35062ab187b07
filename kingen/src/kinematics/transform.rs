//! Symbolic homogeneous transforms: a rotation and a translation of canonical trig polynomials.

use crate::sym::TrigPoly;

/// `[R p; 0 1]` with exact entries.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Transform {
    /// Rotation, row-major.
    pub r: [[TrigPoly; 3]; 3],
    /// Translation.
    pub p: [TrigPoly; 3],
}

impl Transform {
    /// The identity.
    #[must_use]
    pub fn identity() -> Transform {
        let e = |i: usize, j: usize| if i == j { TrigPoly::one() } else { TrigPoly::zero() };
        Transform {
            r: std::array::from_fn(|i| std::array::from_fn(|j| e(i, j))),
            p: std::array::from_fn(|_| TrigPoly::zero()),
        }
    }
    /// From the top three rows of a 4x4 matrix.
    #[must_use]
    pub fn from_rows(m: &[[TrigPoly; 4]; 3]) -> Transform {
        Transform {
            r: std::array::from_fn(|i| std::array::from_fn(|j| m[i][j].clone())),
            p: std::array::from_fn(|i| m[i][3].clone()),
        }
    }
    /// `self * other`.
    #[must_use]
    pub fn then(&self, other: &Transform) -> Transform {
        let dot = |i: usize, col: &dyn Fn(usize) -> TrigPoly| -> TrigPoly {
            (0..3).fold(TrigPoly::zero(), |acc, k| {
                let term = &self.r[i][k] * &col(k);
                &acc + &term
            })
        };
        Transform {
            r: std::array::from_fn(|i| std::array::from_fn(|j| dot(i, &|k| other.r[k][j].clone()))),
            p: std::array::from_fn(|i| &dot(i, &|k| other.p[k].clone()) + &self.p[i]),
        }
    }
    /// The inverse `[R^T, -R^T p; 0 1]`.
    #[must_use]
    pub fn inverse(&self) -> Transform {
        let rt: [[TrigPoly; 3]; 3] = std::array::from_fn(|i| std::array::from_fn(|j| self.r[j][i].clone()));
        let p = std::array::from_fn(|i| -(0..3).fold(TrigPoly::zero(), |acc, k| &acc + &(&rt[i][k] * &self.p[k])));
        Transform { r: rt, p }
    }
    /// Entry `(i, j)` of the 4x4 matrix.
    #[must_use]
    pub fn entry(&self, i: usize, j: usize) -> TrigPoly {
        match (i, j) {
            (3, 3) => TrigPoly::one(),
            (3, _) => TrigPoly::zero(),
            (_, 3) => self.p[i].clone(),
            _ => self.r[i][j].clone(),
        }
    }
    /// The twelve entries in the seed's order `n_x n_y n_z s_x .. a_z p_x p_y p_z`, with their names.
    #[must_use]
    pub fn named_entries(&self) -> Vec<(String, TrigPoly)> {
        let mut out = Vec::with_capacity(12);
        for (j, col) in ["n", "s", "a", "p"].iter().enumerate() {
            for (i, axis) in ["x", "y", "z"].iter().enumerate() {
                out.push((format!("{col}_{axis}"), self.entry(i, j)));
            }
        }
        out
    }
}
