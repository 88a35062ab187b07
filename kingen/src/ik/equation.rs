//! The equations the solver reads, all taken from the robot's own forward kinematics.
//!
//! A chain `F_1 F_2 .. F_L = T` (link transforms `A_i`, maybe fixed factors) gives one matrix equation per way
//! of moving known factors to the left, `(F_1..F_k)^-1 T (F_{L-j+1}..F_L)^-1 = F_{k+1} .. F_{L-j}` (Paul's
//! method of inverse transforms): the left side holds the pose and the joints `1..k`, `L-j+1..L`, the right side
//! the others, so some entries depend on fewer unknowns than `T` itself. A point carried by a chain,
//! `F_1 .. F_L v = w`, gives `(F_1..F_k)^-1 w = F_{k+1} .. F_L v`, and the squared length of either side of any
//! of those (or of two of its coordinates) loses every joint that only turns the vector: the classical
//! "distance equation".

use super::notation::{inverse_of, product as product_name, ChainEquation, Entry, FactorName, Term};
use crate::kinematics::Transform;
use crate::sym::{Name, TrigPoly};

/// One scalar equation `lhs = rhs`.
#[derive(Clone, Debug)]
pub(crate) struct Equation {
    /// The side holding the pose.
    pub lhs: TrigPoly,
    /// The side holding the chain.
    pub rhs: TrigPoly,
    /// `rhs - lhs`, the polynomial the solver reads (the chain's side first, so coefficients keep its signs).
    pub zero: TrigPoly,
    /// Which entry of its matrix equation: `(1,3)`, `x`, `|x,y|^2`.
    pub entry: Entry,
    /// True for an entry of a rotation, or a position that uses the pose's orientation (the wrist point `p -
    /// R v`); such equations come after position ones of the same rank, and arms that cannot choose their
    /// orientation do without them.
    pub rotation: bool,
}

/// The entries of one matrix (or vector) equation.
#[derive(Clone, Debug)]
pub(crate) struct EquationSet {
    /// The matrix equation, e.g. `inv(A1)*w = A2*A3*v`.
    pub name: ChainEquation,
    /// Its scalar entries (identities dropped).
    pub equations: Vec<Equation>,
}

/// A factor of a chain with its name.
#[derive(Clone, Debug)]
pub(crate) struct Factor {
    /// `A1`.
    pub name: FactorName,
    /// The transform.
    pub t: Transform,
}

/// `R v + p`.
pub(crate) fn apply(t: &Transform, v: &[TrigPoly; 3]) -> [TrigPoly; 3] {
    std::array::from_fn(|i| (0..3).fold(t.p[i].clone(), |acc, k| &acc + &(&t.r[i][k] * &v[k])))
}

fn product(fs: &[Factor]) -> Transform {
    fs.iter().fold(Transform::identity(), |acc, f| acc.then(&f.t))
}

fn names(fs: &[Factor]) -> Vec<FactorName> {
    fs.iter().map(|f| f.name.clone()).collect()
}

/// True when `p` uses the pose's rotation entries `r11 .. r33`.
fn uses_orientation(p: &TrigPoly) -> bool {
    p.names().iter().any(|n| {
        let b = n.as_str().as_bytes();
        b.len() == 3 && b[0] == b'r' && (b'1'..=b'3').contains(&b[1]) && (b'1'..=b'3').contains(&b[2])
    })
}

fn push(out: &mut Vec<Equation>, lhs: TrigPoly, rhs: TrigPoly, entry: Entry, rotation: bool) {
    let zero = &rhs - &lhs;
    if !zero.is_zero() {
        let rotation = rotation || uses_orientation(&lhs);
        out.push(Equation { lhs, rhs, zero, entry, rotation });
    }
}

/// The squared lengths of the vector `(lhs_i) = (rhs_i)` and of each pair of its coordinates.
fn norms(out: &mut Vec<Equation>, lhs: &[TrigPoly; 3], rhs: &[TrigPoly; 3]) {
    for rows in [&[0usize, 1, 2][..], &[0, 1], &[0, 2], &[1, 2]] {
        let sq = |v: &[TrigPoly; 3]| rows.iter().fold(TrigPoly::zero(), |acc, &i| &acc + &(&v[i] * &v[i]));
        push(out, sq(lhs), sq(rhs), Entry::SquaredLength(rows.to_vec()), false);
    }
}

/// The equations of `chain * v = w` for a point `v` fixed in the last frame of the chain and its position `w`:
/// `(F_1..F_k)^-1 w = F_{k+1}..F_L v` for `k = 0..L-1`, each with its squared lengths.
pub(crate) fn point_sets(chain: &[Factor], v: &[TrigPoly; 3], w: &[TrigPoly; 3]) -> Vec<EquationSet> {
    let mut out = Vec::new();
    let mut left = w.clone();
    for k in 0..chain.len() {
        if k > 0 {
            left = apply(&chain[k - 1].t.inverse(), &left);
        }
        let right = apply(&product(&chain[k..]), v);
        let mut equations = Vec::new();
        for i in 0..3 {
            push(&mut equations, left[i].clone(), right[i].clone(), Entry::Coordinate(i), false);
        }
        norms(&mut equations, &left, &right);
        let mut lhs = inverse_of(&names(&chain[..k]));
        lhs.push(Term::Symbol(point("w")));
        let mut rhs = product_name(&names(&chain[k..]));
        rhs.push(Term::Symbol(point("v")));
        out.push(EquationSet { name: ChainEquation { lhs, rhs }, equations });
    }
    out
}

/// The equations of `chain = target`: for every split `k` known factors on the left and `j` on the right (at
/// least one factor left on the right side), the entries of the rotation and, unless `rotation_only`, of the
/// position with their squared lengths.
pub(crate) fn matrix_sets(
    chain: &[Factor],
    target: &Transform,
    target_name: Name,
    rotation_only: bool,
) -> Vec<EquationSet> {
    let l = chain.len();
    let mut out = Vec::new();
    let mut pre = target.clone();
    for k in 0..l {
        if k > 0 {
            pre = chain[k - 1].t.inverse().then(&pre);
        }
        let mut left = pre.clone();
        for j in 0..l - k {
            if j > 0 {
                left = left.then(&chain[l - j].t.inverse());
            }
            let right = product(&chain[k..l - j]);
            let mut equations = Vec::new();
            for r in 0..3 {
                for c in 0..3 {
                    push(
                        &mut equations,
                        left.r[r][c].clone(),
                        right.r[r][c].clone(),
                        Entry::Matrix(r + 1, c + 1),
                        true,
                    );
                }
            }
            if !rotation_only {
                for i in 0..3 {
                    push(&mut equations, left.p[i].clone(), right.p[i].clone(), Entry::Matrix(i + 1, 4), false);
                }
                norms(&mut equations, &left.p, &right.p);
            }
            let mut lhs = inverse_of(&names(&chain[..k]));
            lhs.push(Term::Symbol(target_name));
            lhs.extend(inverse_of(&names(&chain[l - j..])));
            out.push(EquationSet {
                name: ChainEquation { lhs, rhs: product_name(&names(&chain[k..l - j])) },
                equations,
            });
        }
    }
    out
}

fn point(name: &str) -> Name {
    Name::new(name).expect("valid name")
}
