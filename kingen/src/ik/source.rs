//! Where a step's equations come from, as data: the entries of a matrix equation the solver read, or the
//! construction a solver class makes (the wrist centre, the rotation the wrist makes, the planar arm). The
//! emitters word each in their notation.

use super::notation::{ChainEquation, Entry, FactorName};
use crate::sym::Expr;

/// Where a [`super::Step`]'s equations come from.
#[derive(Clone, Debug, PartialEq)]
pub enum Source {
    /// Entries of a matrix equation: `entries (1,4) and (2,4) of M = A2*A3*A4`.
    Entries {
        /// The entries used, in order.
        entries: Vec<Entry>,
        /// The matrix equation they belong to.
        equation: ChainEquation,
    },
    /// The wrist centre of a spherical wrist, at `u` in the tool frame and `v` in frame 3: `w = p + R u`.
    WristCentre {
        /// Its coordinates in the tool frame.
        u: [Expr; 3],
        /// Its coordinates in frame 3.
        v: [Expr; 3],
    },
    /// A wrist at the base: the point where `axes` meet, at `u` in the base frame and `v` in frame 3; read
    /// backwards, `inv(T) = chain` is an arm with that point as its wrist centre, `w = inv(T) u`, which depends
    /// on the joints `first` only.
    BaseCentre {
        /// The meeting axes, in increasing order.
        axes: Vec<usize>,
        /// The point in the base frame.
        u: [Expr; 3],
        /// The point in frame 3 of the reversed chain.
        v: [Expr; 3],
        /// The reversed chain, `inv(Tool) inv(A6) .. inv(Base)`.
        chain: Vec<FactorName>,
        /// The joints (numbers, in the order solved) the point's position gives.
        first: Vec<usize>,
    },
    /// `M = R_03^T R` (read backwards `R_03^T R^T`), the rotation the wrist (or the axes `axes`) makes, once the
    /// joints `known` are known.
    WristRotation {
        /// The joints solved before (numbers, in the order solved).
        known: Vec<usize>,
        /// The wrist's axes, in increasing order.
        axes: Vec<usize>,
        /// True for a chain read backwards.
        reversed: bool,
        /// The product whose rotation `R_03` is, when it is not plainly `A1*A2*A3` (read backwards, or a free
        /// joint merged in).
        r03_chain: Option<Vec<FactorName>>,
    },
    /// Axes 2, 3, 4 parallel and axes 5 and 6 meeting, at `u` in the tool frame and `v` in frame 5: `w = p + R u`
    /// depends on q1..q5 only.
    MeetingPoint {
        /// The point in the tool frame.
        u: [Expr; 3],
        /// The point in frame 5.
        v: [Expr; 3],
    },
    /// With q1, q5, q6 known, `M = motion` is the motion of the planar 3R arm of joints 2, 3, 4; the entries that
    /// move.
    PlanarArm {
        /// `inv(Base*A1)*T*inv(A5*A6*Tool) = A2*A3*A4`.
        motion: ChainEquation,
    },
}
