//! What a derivation names, as data: the factors of a chain (`A1`, `Base`, `A2*A3`, `inv(A6)`), its matrix
//! equations (`inv(A1)*w = A2*A3*v`) and their entries (`(1,3)`, `x`, `|x,y|^2`). The emitters print them in
//! each notation.

use crate::sym::Name;

/// A matrix of a chain.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Link {
    /// The link transform `A_i` of joint `i` (1-based).
    Joint(usize),
    /// The robot's fixed base transform.
    Base,
    /// The robot's fixed tool transform.
    Tool,
}

/// The name of one factor of a chain: one link, or the product of links merged into one factor (a free joint
/// joins its neighbour: `A2*A3`), maybe inverted (a chain read backwards: `inv(A6)`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FactorName {
    /// The links, in the order of the product.
    pub links: Vec<Link>,
    /// True for the inverse of their product.
    pub inverse: bool,
}

impl FactorName {
    /// One link.
    pub(crate) fn link(link: Link) -> FactorName {
        FactorName { links: vec![link], inverse: false }
    }

    /// `self*other`, one factor (both read forward).
    pub(crate) fn then(mut self, other: FactorName) -> FactorName {
        self.links.extend(other.links);
        self
    }

    /// The inverse.
    pub(crate) fn inverse(&self) -> FactorName {
        FactorName { links: self.links.clone(), inverse: !self.inverse }
    }

    /// True for a single link read forward (`A1`, not `A2*A3` or `inv(A1)`).
    pub(crate) fn is_plain(&self) -> bool {
        self.links.len() == 1 && !self.inverse
    }
}

/// One factor of a side of a [`ChainEquation`].
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Term {
    /// A factor of the chain.
    Factor(FactorName),
    /// The inverse of a product of factors, written as one: `inv(A1*A2)`.
    InverseOf(Vec<FactorName>),
    /// A named matrix or point: the pose `T`, the rotation `M`, the points `w` and `v`.
    Symbol(Name),
}

/// A matrix (or point) equation `lhs = rhs`, each side a product.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ChainEquation {
    /// The side holding the pose.
    pub lhs: Vec<Term>,
    /// The side holding the chain.
    pub rhs: Vec<Term>,
}

/// The product of `factors` as terms.
pub(crate) fn product(factors: &[FactorName]) -> Vec<Term> {
    factors.iter().cloned().map(Term::Factor).collect()
}

/// The inverse of the product of `factors` as terms: one factor, or a chain of inverses (read backwards, the
/// inverse of `inv(A7)*inv(A6)` is `A6*A7`), is inverted factor by factor; any other product as a whole.
pub(crate) fn inverse_of(factors: &[FactorName]) -> Vec<Term> {
    if factors.len() == 1 || factors.iter().all(|f| f.inverse) {
        factors.iter().rev().map(|f| Term::Factor(f.inverse())).collect()
    } else {
        vec![Term::InverseOf(factors.to_vec())]
    }
}

/// Which entry of its matrix equation a scalar equation is.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Entry {
    /// Row and column of a matrix, 1-based: `(1,3)`.
    Matrix(usize, usize),
    /// A coordinate of a point, by axis (0 is `x`).
    Coordinate(usize),
    /// The squared length of the coordinates on these axes: `|x,y|^2`.
    SquaredLength(Vec<usize>),
}
