//! Singularities: the determinant of the Jacobian, factored into the conditions under which it vanishes.
//!
//! `det J` of a square 6 x 6 Jacobian does not change when the reference point moves (`v' = v - d x omega`, a
//! block transform `[[I, -[d]x], [0, I]]` of determinant 1) nor when both halves are expressed in another frame
//! (`diag(R^T, R^T)`, determinant 1). So the derivation looks for the point and the frames in which `J` falls
//! apart into small blocks: at a spherical wrist's centre the wrist columns have no linear part and
//! `J = [[A, 0], [B, C]]`, `det J = det A det C`; each block may split again in a frame where an axis is a
//! coordinate axis. Only zero tests in the exact algebra decide this, nothing is known in advance about an arm.
//!
//! Each block determinant is factored by pulling out its content (the numeric gcd and the monomial gcd, such as
//! `a2` or `s5`) and then by exact trial division ([`TrigPoly::exact_div`]) by candidate factors: the entries and
//! 2 x 2 minors of the blocks. This is not a general factoriser: a factor that is none of these candidates stays
//! as found, so a printed factor is irreducible only as far as these candidates show. What is printed is always
//! exact: the product of the factors equals the determinant (tested in the algebra).
//!
//! Jacobians that are not square (fewer than six joints) use what a textbook uses: the rows of `J` (base frame,
//! tool point) that are not identically zero when there are exactly `n` of them (planar 3R: `vx vy wz`); else
//! the linear-velocity rows that are not identically zero when there are exactly `n` of them, the position
//! Jacobian (planar 2R: `vx vy`, the lecture's `det = L1 L2 s2`); else the Gram determinant `det(J^T J)` of the
//! non-zero rows (`det(J J^T)` for more than six joints).

use super::jacobian::{jacobian, jacobian_at, rotate_into, Vec3, ROW_NAMES};
use super::rank::{rank_conditions, RankConditions};
use super::{DeriveError, Fk, JacobianFrame, Transform};
use crate::sym::{present, Atom, Expr, Mono, Name, TrigPoly, Q};
use std::collections::BTreeSet;

/// A square matrix of exact entries, by rows.
pub type Matrix = Vec<Vec<TrigPoly>>;

/// Which determinant measures the singularities.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Measure {
    /// `det J` of the square 6 x 6 Jacobian.
    Det,
    /// `det` of these rows (0-based, in `vx vy vz wx wy wz` order) of the Jacobian in the base frame at the tool
    /// point: the square part of a Jacobian with fewer than six joints.
    Rows(Vec<usize>),
    /// The Gram determinant of the rows of `J` (base frame, tool point) that are not identically zero, `J_r`
    /// (0-based row indices): `det(J_r^T J_r)` when there are at least as many rows as joints, else
    /// `det(J_r J_r^T)`. Zero exactly where `J_r` loses rank.
    Gram(Vec<usize>),
}

impl Measure {
    /// What the determinant is of, in words.
    #[must_use]
    pub fn describe(&self) -> String {
        match self {
            Measure::Det => "det J".into(),
            Measure::Rows(rows) => {
                let names: Vec<&str> = rows.iter().map(|r| ROW_NAMES[*r]).collect();
                format!("det of the rows {} of J, in the base frame at the tool point", names.join(", "))
            }
            Measure::Gram(rows) => {
                let names: Vec<&str> = rows.iter().map(|r| ROW_NAMES[*r]).collect();
                format!(
                    "the Gram determinant of the rows {} of J, in the base frame at the tool point",
                    names.join(", ")
                )
            }
        }
    }
}

/// One factor of the determinant and how often it divides it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Factor {
    /// The factor: a symbol or angle function, or a primitive polynomial with its sign normalised.
    pub poly: TrigPoly,
    /// Its multiplicity.
    pub exponent: u32,
}

impl Factor {
    /// True when the factor depends on a joint variable, so that `factor = 0` is a singular configuration
    /// (a factor of parameters alone, such as `a2`, is a degenerate arm instead).
    #[must_use]
    pub fn is_condition(&self) -> bool {
        self.poly.names().iter().any(|n| n.joint_index().is_some())
    }
    /// The factor in its presented (compact) form.
    #[must_use]
    pub fn present(&self) -> Expr {
        present(&self.poly)
    }
}

/// The factored determinant.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Singularities {
    /// Which determinant this is.
    pub measure: Measure,
    /// The determinant, in canonical form.
    pub det: TrigPoly,
    /// `det = constant * prod factor^exponent`.
    pub constant: Q,
    /// The factors: those without joint variables first, then by number of terms, else in the order found.
    pub factors: Vec<Factor>,
    /// For an arm of more than six joints (a Gram measure of all six rows): where its maximal minors vanish
    /// together, the readable form of the singular set.
    pub rank: Option<RankConditions>,
}

impl Singularities {
    /// `constant * prod factor^exponent`, multiplied out.
    #[must_use]
    pub fn product(&self) -> TrigPoly {
        self.factors.iter().fold(TrigPoly::constant(self.constant.clone()), |acc, f| &acc * &f.poly.pow(f.exponent))
    }
    /// The factors that are conditions on the configuration (see [`Factor::is_condition`]).
    pub fn conditions(&self) -> impl Iterator<Item = &Factor> {
        self.factors.iter().filter(|f| f.is_condition())
    }
    /// The determinant as a product of presented factors, e.g. `-a2*s5*(...)*(...)`.
    #[must_use]
    pub fn present(&self) -> Expr {
        let mut fs = vec![Expr::Num(self.constant.clone())];
        fs.extend(self.factors.iter().map(|f| Expr::pow(f.present(), f.exponent as i32)));
        Expr::mul(fs)
    }
}

/// The determinant of a square matrix by Laplace expansion over column subsets (each minor computed once, zero
/// entries skipped, so block structure costs nothing).
///
/// # Panics
/// If the matrix is not square or larger than 16 x 16.
#[must_use]
pub fn determinant(m: &[Vec<TrigPoly>]) -> TrigPoly {
    let n = m.len();
    assert!(n <= 16 && m.iter().all(|r| r.len() == n), "a square matrix of at most 16 rows");
    if n == 0 {
        return TrigPoly::one();
    }
    // minors[mask]: det of the first |mask| rows restricted to the columns in mask
    let mut minors: std::collections::BTreeMap<u32, TrigPoly> = [(0u32, TrigPoly::one())].into_iter().collect();
    for (k, row) in m.iter().enumerate() {
        let mut next = std::collections::BTreeMap::new();
        for (mask, minor) in &minors {
            for (j, entry) in row.iter().enumerate() {
                if mask & (1 << j) != 0 || entry.is_zero() {
                    continue;
                }
                // expanding along the last row: sign (-1)^(number of chosen columns after j)
                let after = (mask >> j).count_ones();
                let term = minor * entry;
                let slot = next.entry(mask | (1 << j)).or_insert_with(TrigPoly::zero);
                *slot = if after % 2 == 0 { &*slot + &term } else { &*slot - &term };
            }
        }
        next.retain(|_, v: &mut TrigPoly| !v.is_zero());
        minors = next;
        if minors.is_empty() {
            return TrigPoly::zero();
        }
        debug_assert!(minors.keys().all(|k2| k2.count_ones() as usize == k + 1));
    }
    minors.remove(&((1u32 << n) - 1)).unwrap_or_default()
}

/// A block of a matrix: row and column indices.
type Block = (Vec<usize>, Vec<usize>);

/// The sign of the permutation that moves the elements of `part` (a sub-list of `all`) to the front.
fn front_sign(all: &[usize], part: &[usize]) -> bool {
    let mut before = 0usize;
    let mut seen_outside = 0usize;
    for x in all {
        if part.contains(x) {
            before += seen_outside;
        } else {
            seen_outside += 1;
        }
    }
    before % 2 == 1
}

fn subsets(items: &[usize], k: usize) -> Vec<Vec<usize>> {
    if k == 0 {
        return vec![Vec::new()];
    }
    if items.len() < k {
        return Vec::new();
    }
    let mut out: Vec<Vec<usize>> = subsets(&items[1..], k - 1)
        .into_iter()
        .map(|mut s| {
            s.insert(0, items[0]);
            s
        })
        .collect();
    out.extend(subsets(&items[1..], k));
    out
}

/// The finest block-triangular split of `m[rows][cols]`: `det = (-1)^sign prod det(block)`. `None` when the zero
/// pattern alone makes the determinant zero (some `k` rows are non-zero in fewer than `k` columns).
fn split(m: &[Vec<TrigPoly>], rows: &[usize], cols: &[usize]) -> Option<(bool, Vec<Block>)> {
    for k in 1..rows.len() {
        for t in subsets(rows, k) {
            let support: Vec<usize> = cols.iter().copied().filter(|c| t.iter().any(|r| !m[*r][*c].is_zero())).collect();
            if support.len() < k {
                return None;
            }
            if support.len() == k {
                let rest_rows: Vec<usize> = rows.iter().copied().filter(|r| !t.contains(r)).collect();
                let rest_cols: Vec<usize> = cols.iter().copied().filter(|c| !support.contains(c)).collect();
                let (s1, mut b1) = split(m, &t, &support)?;
                let (s2, b2) = split(m, &rest_rows, &rest_cols)?;
                b1.extend(b2);
                let sign = front_sign(rows, &t) ^ front_sign(cols, &support) ^ s1 ^ s2;
                return Some((sign, b1));
            }
        }
    }
    if rows.len() == 1 && m[rows[0]][cols[0]].is_zero() {
        return None;
    }
    Some((false, vec![(rows.to_vec(), cols.to_vec())]))
}

fn submatrix(m: &[Vec<TrigPoly>], (rows, cols): &Block) -> Matrix {
    rows.iter().map(|r| cols.iter().map(|c| m[*r][*c].clone()).collect()).collect()
}

fn all(n: usize) -> Vec<usize> {
    (0..n).collect()
}

fn terms(m: &[Vec<TrigPoly>]) -> usize {
    m.iter().flatten().map(|p| p.poly().len()).sum()
}

/// A matrix split into blocks: the sign, the blocks' matrices.
struct Split {
    negative: bool,
    blocks: Vec<Matrix>,
}

impl Split {
    fn of(m: &[Vec<TrigPoly>]) -> Option<Split> {
        let n = m.len();
        let (negative, blocks) = split(m, &all(n), &all(n))?;
        Some(Split { negative, blocks: blocks.iter().map(|b| submatrix(m, b)).collect() })
    }
    /// More blocks is better, then fewer terms.
    fn score(&self) -> (usize, std::cmp::Reverse<usize>) {
        (self.blocks.len(), std::cmp::Reverse(self.blocks.iter().map(|b| terms(b)).sum()))
    }
}

/// The rows of a Jacobian by rows.
fn matrix(j: &super::Jacobian) -> Matrix {
    j.rows()
}

/// Splits the 6 x 6 Jacobian of the joints `cols` (0-based) as finely as changing the reference point and the
/// frames allows, into blocks whose determinants multiply to its determinant. `None` when that is identically
/// zero.
pub(super) fn split_square(fk: &Fk, cols: &[usize]) -> Option<(bool, Vec<Matrix>)> {
    let mut points: Vec<Vec3> = Vec::new();
    for p in fk.joints.iter().map(|j| &j.origin).chain(fk.frames.iter().map(|f| &f.p)).chain([&fk.tool.p]) {
        if !points.contains(p) {
            points.push(p.clone());
        }
    }
    let mut best: Option<(Matrix, (usize, std::cmp::Reverse<usize>))> = None;
    for p in &points {
        let j = jacobian_at(fk, p);
        let m: Matrix = (0..6).map(|r| cols.iter().map(|c| j.columns[*c][r].clone()).collect()).collect();
        let s = Split::of(&m)?;
        if best.as_ref().is_none_or(|(_, b)| s.score() > *b) {
            best = Some((m, s.score()));
        }
    }
    let (m, _) = best?;
    // each block made of whole halves (all of v, all of omega) may be rotated into any frame
    let frames: Vec<&Transform> = fk.frames.iter().chain([&fk.tool]).collect();
    let (mut negative, blocks) = split(&m, &all(6), &all(6))?;
    let mut leaves = Vec::new();
    for (rows, cols) in blocks {
        let halves: Vec<usize> = [0, 3].into_iter().filter(|h| rows.contains(h)).collect();
        let whole = rows.len() == 3 * halves.len() && halves.iter().all(|h| (*h..h + 3).all(|r| rows.contains(&r)));
        let mut choice = Split::of(&submatrix(&m, &(rows.clone(), cols.clone())))?;
        if whole {
            for f in &frames {
                let rotated = rotate_block(&m, &halves, &cols, f);
                let s = Split::of(&rotated)?;
                if s.score() > choice.score() {
                    choice = s;
                }
            }
        }
        negative ^= choice.negative;
        leaves.extend(choice.blocks);
    }
    Some((negative, leaves))
}

/// The block of `m` with the rows of `halves` (0 for v, 3 for omega) and the columns `cols`, each half's
/// 3-vectors expressed in the axes of `frame`.
fn rotate_block(m: &[Vec<TrigPoly>], halves: &[usize], cols: &[usize], frame: &Transform) -> Matrix {
    let mut out: Matrix = vec![Vec::with_capacity(cols.len()); 3 * halves.len()];
    for c in cols {
        for (k, h) in halves.iter().enumerate() {
            let v = rotate_into(&frame.r, &[m[*h][*c].clone(), m[h + 1][*c].clone(), m[h + 2][*c].clone()]);
            for (i, x) in v.into_iter().enumerate() {
                out[3 * k + i].push(x);
            }
        }
    }
    out
}

fn nonzero_rows(j: &super::Jacobian) -> Vec<usize> {
    (0..6).filter(|r| j.columns.iter().any(|c| !c[*r].is_zero())).collect()
}

/// The rows whose square matrix measures the singularities of an arm with fewer than six joints, or `None` for
/// the Gram case.
fn reduced_rows(j: &super::Jacobian) -> Option<Vec<usize>> {
    let n = j.dof();
    let nonzero = nonzero_rows(j);
    if nonzero.len() == n {
        return Some(nonzero);
    }
    let linear: Vec<usize> = nonzero.iter().copied().filter(|r| *r < 3).collect();
    (linear.len() == n).then_some(linear)
}

/// The measure used for an arm (see the module documentation), and its square matrix when it has one
/// (base frame, tool point).
#[must_use]
pub fn measure(fk: &Fk) -> (Measure, Option<Matrix>) {
    let j = jacobian(fk, JacobianFrame::Base);
    let m = matrix(&j);
    if j.dof() == 6 {
        return (Measure::Det, Some(m));
    }
    if j.dof() < 6 {
        if let Some(rows) = reduced_rows(&j) {
            let sq = rows.iter().map(|r| m[*r].clone()).collect();
            return (Measure::Rows(rows), Some(sq));
        }
    }
    (Measure::Gram(nonzero_rows(&j)), None)
}

/// The minors whose squares sum to the Gram determinant (Cauchy–Binet): those of the `n` x `n` row subsets of
/// `J_r` when it has at least `n` rows, else those of its column subsets; each as the blocks of its split. (With
/// all six rows and more joints, [`rank_conditions`] takes the minors as square Jacobians instead.)
fn gram_minors(fk: &Fk, rows: &[usize]) -> Vec<(bool, Vec<Matrix>)> {
    let j = jacobian(fk, JacobianFrame::Base);
    let n = j.dof();
    let entry = |r: usize, c: usize| j.columns[c][r].clone();
    if rows.len() >= n {
        subsets(rows, n)
            .iter()
            .filter_map(|rs| Split::of(&rs.iter().map(|r| (0..n).map(|c| entry(*r, c)).collect()).collect::<Matrix>()))
            .map(|s| (s.negative, s.blocks))
            .collect()
    } else {
        subsets(&all(n), rows.len())
            .iter()
            .filter_map(|cs| {
                Split::of(&rows.iter().map(|r| cs.iter().map(|c| entry(*r, *c)).collect()).collect::<Matrix>())
            })
            .map(|s| (s.negative, s.blocks))
            .collect()
    }
}

/// A determinant as `constant * prod factors`, and multiplied out.
pub(super) struct Factored {
    pub(super) det: TrigPoly,
    pub(super) constant: Q,
    pub(super) factors: Vec<Factor>,
}

/// Factors the determinant of a split matrix: each block's determinant by its content and by trial division by
/// the blocks' entries and 2 x 2 minors.
pub(super) fn factor_blocks(negative: bool, blocks: &[Matrix]) -> Factored {
    let mut candidates: Vec<TrigPoly> = Vec::new();
    for b in blocks {
        candidates.extend(b.iter().flatten().cloned());
        let n = b.len();
        if n >= 3 {
            for (i, k) in (0..n).flat_map(|i| (i + 1..n).map(move |k| (i, k))) {
                for (c, d) in (0..n).flat_map(|c| (c + 1..n).map(move |d| (c, d))) {
                    candidates.push(&(&b[i][c] * &b[k][d]) - &(&b[i][d] * &b[k][c]));
                }
            }
        }
    }
    let dets: Vec<TrigPoly> = blocks.iter().map(|b| determinant(b)).collect();
    let mut candidates = candidate_factors(candidates);
    // the angle functions a textbook pulls out (`s3`, `c5`, `s23`): in the canonical form they need not show as a
    // monomial factor (`s2 (c3^2 - 1) + c2 s3 c3 = s3 c23`), so they are tried by exact division too
    let angles: BTreeSet<Name> = dets.iter().flat_map(TrigPoly::names).filter(|n| n.joint_index().is_some()).collect();
    candidates.splice(0..0, angle_functions(&angles));
    let mut constant = if negative { -Q::one() } else { Q::one() };
    let mut det = TrigPoly::constant(constant.clone());
    let mut factors: Vec<Factor> = Vec::new();
    for d in dets {
        det = &det * &d;
        let (c, fs) = factor_poly(&d, &candidates);
        constant = constant * c;
        for f in fs {
            push_factor(&mut factors, f, 1);
        }
    }
    Factored { det, constant, factors }
}

/// The Gram determinant as the sum of the squared minors, with the factors common to every non-zero minor
/// pulled out (squared); the rest, a sum of squares, vanishes exactly where every reduced minor does.
fn factor_gram(minors: Vec<Factored>) -> Factored {
    let minors: Vec<Factored> = minors.into_iter().filter(|f| !f.det.is_zero()).collect();
    let Some(first) = minors.first() else {
        return Factored { det: TrigPoly::zero(), constant: Q::zero(), factors: Vec::new() };
    };
    let exponent_in = |m: &Factored, p: &TrigPoly| m.factors.iter().find(|f| f.poly == *p).map_or(0, |f| f.exponent);
    let common: Vec<Factor> = first
        .factors
        .iter()
        .map(|f| Factor {
            poly: f.poly.clone(),
            exponent: minors.iter().map(|m| exponent_in(m, &f.poly)).min().unwrap_or(0),
        })
        .filter(|f| f.exponent > 0)
        .collect();
    let mut det = TrigPoly::zero();
    let mut rest = TrigPoly::zero();
    for m in &minors {
        det = &det + &(&m.det * &m.det);
        let reduced = m.factors.iter().fold(TrigPoly::constant(m.constant.clone()), |acc, f| {
            &acc * &f.poly.pow(f.exponent - exponent_in_common(&common, &f.poly))
        });
        rest = &rest + &(&reduced * &reduced);
    }
    let mut factors: Vec<Factor> = common.into_iter().map(|f| Factor { exponent: 2 * f.exponent, ..f }).collect();
    let (constant, fs) = factor_poly(&rest, &[]);
    for f in fs {
        push_factor(&mut factors, f, 1);
    }
    Factored { det, constant, factors }
}

fn exponent_in_common(common: &[Factor], p: &TrigPoly) -> u32 {
    common.iter().find(|f| f.poly == *p).map_or(0, |f| f.exponent)
}

/// The singularities of an arm: its determinant measure, factored.
///
/// # Example
/// ```
/// use kingen::kinematics::{forward_kinematics, singularities};
/// let fk = forward_kinematics(&kingen::robot::builtin("planar2r").unwrap()).unwrap();
/// let s = singularities(&fk);
/// assert_eq!(kingen::sym::text(&s.present()), "L1*L2*s2");
/// ```
#[must_use]
pub fn singularities(fk: &Fk) -> Singularities {
    let (measure, square) = measure(fk);
    let parts = match (&measure, square) {
        (Measure::Det, _) => split_square(fk, &all(6)),
        (Measure::Rows(_), Some(m)) => Split::of(&m).map(|s| (s.negative, s.blocks)),
        (Measure::Gram(rows), _) => {
            let redundant = rows.len() == 6 && fk.joints.len() > 6;
            let rank = redundant.then(|| rank_conditions(fk));
            let minors = match &rank {
                Some(r) => r
                    .minors
                    .iter()
                    .map(|m| Factored { det: m.det.clone(), constant: m.constant.clone(), factors: m.factors.clone() })
                    .collect(),
                None => gram_minors(fk, rows).iter().map(|(neg, b)| factor_blocks(*neg, b)).collect(),
            };
            let Factored { det, constant, mut factors } = factor_gram(minors);
            factors.sort_by(reading_order);
            return Singularities { measure, det, constant, factors, rank };
        }
        (Measure::Rows(_), None) => unreachable!("a row measure has its square matrix"),
    };
    let Some((negative, blocks)) = parts else {
        return Singularities { measure, det: TrigPoly::zero(), constant: Q::zero(), factors: Vec::new(), rank: None };
    };
    let Factored { det, constant, mut factors } = factor_blocks(negative, &blocks);
    if det.is_zero() {
        return Singularities { measure, det, constant: Q::zero(), factors: Vec::new(), rank: None };
    }
    factors.sort_by(reading_order);
    Singularities { measure, det, constant, factors, rank: None }
}

/// Parameters first (they read as a coefficient), then the conditions, shorter ones first; single atoms as a
/// textbook writes them: symbols before angle functions, those by joint (`q3^2 s2 s5`, `s3 s5`).
pub(super) fn reading_order(a: &Factor, b: &Factor) -> std::cmp::Ordering {
    let atom = |f: &Factor| -> Option<(bool, Vec<Name>)> {
        let (m, _) = f.poly.poly().terms().next().filter(|_| f.poly.poly().len() == 1)?;
        let trig = m.pairs().iter().any(|(x, _)| !matches!(x, Atom::Sym(_)));
        let mut names: Vec<Name> = f.poly.names().into_iter().collect();
        names.sort_by(Name::natural_cmp);
        Some((trig, names))
    };
    let key = |f: &Factor| (f.is_condition(), f.poly.poly().len());
    key(a).cmp(&key(b)).then_with(|| match (atom(a), atom(b)) {
        (Some((ta, na)), Some((tb, nb))) => ta.cmp(&tb).then_with(|| {
            na.iter().zip(&nb).map(|(x, y)| x.natural_cmp(y)).find(|o| o.is_ne()).unwrap_or(na.len().cmp(&nb.len()))
        }),
        _ => std::cmp::Ordering::Equal,
    })
}

fn push_factor(factors: &mut Vec<Factor>, poly: TrigPoly, exponent: u32) {
    match factors.iter_mut().find(|f| f.poly == poly) {
        Some(f) => f.exponent += exponent,
        None => factors.push(Factor { poly, exponent }),
    }
}

/// `s_i, c_i` of every joint angle that occurs, then `s_ij, c_ij` of every pair of them and `s_ijk, c_ijk` of every
/// three (joints in a run of parallel axes make such sums).
fn angle_functions(angles: &BTreeSet<Name>) -> Vec<TrigPoly> {
    let angles: Vec<Name> = angles.iter().copied().collect();
    let mut sums: Vec<Vec<Name>> = angles.iter().map(|a| vec![*a]).collect();
    for k in [2, 3] {
        for pick in subsets(&(0..angles.len()).collect::<Vec<_>>(), k) {
            sums.push(pick.iter().map(|i| angles[*i]).collect());
        }
    }
    let mut out = Vec::new();
    for sum in sums {
        let angle = sum.iter().fold(TrigPoly::zero(), |acc, n| &acc + &TrigPoly::sym(*n));
        let (c, s) = TrigPoly::cos_sin_of(&angle).expect("a sum of joint angles is linear");
        out.extend([s, c]);
    }
    out
}

/// The primitive, sign-normalised, distinct candidates with at least two terms that involve a joint variable,
/// fewest terms first.
fn candidate_factors(raw: Vec<TrigPoly>) -> Vec<TrigPoly> {
    let mut out: Vec<TrigPoly> = Vec::new();
    for p in raw {
        if p.is_zero() {
            continue;
        }
        let (_, _, prim) = content(&p);
        let prim = normalise_sign(prim).1;
        if prim.poly().len() >= 2 && prim.names().iter().any(|n| n.joint_index().is_some()) && !out.contains(&prim) {
            out.push(prim);
        }
    }
    out.sort_by_key(|p| p.poly().len());
    out
}

/// `p = g * m * primitive`: the signed numeric gcd (negative when every coefficient is), the monomial gcd, the rest.
fn content(p: &TrigPoly) -> (Q, Mono<Atom>, TrigPoly) {
    let (mut g, m) = p.poly().content();
    if p.poly().terms().all(|(_, c)| c.is_negative()) {
        g = -g;
    }
    let prim = TrigPoly::reduce(p.poly().div_term(&g, &m));
    (g, m, prim)
}

/// The sign that makes more terms positive (ties: the first term in canonical order), and the factor times it.
fn normalise_sign(p: TrigPoly) -> (Q, TrigPoly) {
    let positive = p.poly().terms().filter(|(_, c)| !c.is_negative()).count();
    let negative = p.poly().len() - positive;
    let first_negative = p.poly().terms().next().is_some_and(|(_, c)| c.is_negative());
    if negative > positive || (negative == positive && first_negative) {
        (-Q::one(), -p)
    } else {
        (Q::one(), p)
    }
}

/// Factors one block determinant: `p = constant * prod factors`.
fn factor_poly(p: &TrigPoly, candidates: &[TrigPoly]) -> (Q, Vec<TrigPoly>) {
    let (g, m, prim) = content(p);
    let mut constant = g;
    let mut out = Vec::new();
    for (a, e) in m.pairs() {
        let atom = TrigPoly::reduce(crate::sym::Poly::atom(*a));
        out.extend((0..*e).map(|_| atom.clone()));
    }
    if let Some(c) = prim.as_constant() {
        return (constant * c, out);
    }
    let (sign, prim) = normalise_sign(prim);
    constant = constant * sign;
    let mut pending = vec![prim];
    while let Some(f) = pending.pop() {
        let names = f.names();
        let split = candidates.iter().filter(|g| **g != f && g.names().is_subset(&names)).find_map(|g| {
            let q = f.exact_div(g)?;
            q.as_constant().is_none().then(|| (g.clone(), q))
        });
        match split {
            Some((g, q)) => {
                let (c, qs) = factor_poly(&q, candidates);
                constant = constant * c;
                pending.push(g);
                out.extend(qs);
            }
            None => out.push(f),
        }
    }
    (constant, out)
}

/// The inverse of the square Jacobian of [`measure`] as `adj / det`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct InverseJacobian {
    /// Which rows of `J` (base frame, tool point) the inverted matrix has.
    pub measure: Measure,
    /// The factored determinant.
    pub det: Singularities,
    /// The adjugate, by rows: `J^-1 = adjugate / det`.
    pub adjugate: Matrix,
}

/// The largest Jacobian whose closed-form inverse is derived (the adjugate of a 6 x 6 has 5 x 5 minors as entries:
/// correct, but no one reads it).
pub const MAX_INVERSE: usize = 4;

/// The closed-form inverse of the square Jacobian (the lecture's planar 2R: `1/(L1 L2 s2) [...]`).
///
/// # Errors
/// When the Jacobian has no square form (see [`measure`]) or is larger than [`MAX_INVERSE`].
pub fn inverse_jacobian(fk: &Fk) -> Result<InverseJacobian, DeriveError> {
    let (measure, square) = measure(fk);
    let Some(m) = square else {
        return Err(DeriveError::new(format!(
            "the Jacobian ({} joints) has no square part to invert",
            fk.joints.len()
        )));
    };
    let n = m.len();
    if n > MAX_INVERSE {
        return Err(DeriveError::new(format!(
            "the closed-form inverse is derived for Jacobians up to {MAX_INVERSE} x {MAX_INVERSE}; this one is {n} x {n} (invert it numerically)"
        )));
    }
    let minor = |skip_row: usize, skip_col: usize| -> TrigPoly {
        let sub: Matrix = (0..n)
            .filter(|r| *r != skip_row)
            .map(|r| (0..n).filter(|c| *c != skip_col).map(|c| m[r][c].clone()).collect())
            .collect();
        determinant(&sub)
    };
    let adjugate =
        (0..n).map(|i| (0..n).map(|k| if (i + k) % 2 == 0 { minor(k, i) } else { -minor(k, i) }).collect()).collect();
    Ok(InverseJacobian { measure, det: singularities(fk), adjugate })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::forward_kinematics;
    use crate::robot::builtin;
    use crate::sym::parse;
    use crate::sym::text;

    fn tp(s: &str) -> TrigPoly {
        parse(s).unwrap().to_trig().unwrap()
    }

    fn fk(name: &str) -> Fk {
        forward_kinematics(&builtin(name).unwrap()).unwrap()
    }

    #[test]
    fn determinant_of_small_matrices() {
        let m = vec![vec![tp("a"), tp("b")], vec![tp("c"), tp("d")]];
        assert_eq!(determinant(&m), tp("a*d - b*c"));
        let m3 =
            vec![vec![tp("1"), tp("2"), tp("3")], vec![tp("0"), tp("x"), tp("4")], vec![tp("5"), tp("6"), tp("0")]];
        assert_eq!(determinant(&m3), tp("-24 + 40 - 15*x"));
    }

    #[test]
    fn trial_division_splits_a_product_whose_expansion_hides_it() {
        let (elbow, shoulder) = (tp("a3*s3 - d4*c3"), tp("a2*c2 + a3*c23 + d4*s23"));
        let det = (&(&elbow * &shoulder) * &tp("s5")).scale(&Q::from(-3));
        let (constant, mut factors) = factor_poly(&det, &candidate_factors(vec![tp("2*(d4*c3 - a3*s3)")]));
        factors.sort_by_key(|f| f.poly().len());
        assert_eq!(factors, vec![tp("s5"), elbow, shoulder]);
        assert_eq!(constant, Q::from(-3));
        // without the candidate the product stays one factor
        assert_eq!(factor_poly(&det, &[]).1.len(), 2);
    }

    #[test]
    fn split_keeps_the_determinant() {
        // rows 1 and 2 only reach columns 0 and 2
        let m = vec![vec![tp("a"), tp("b"), tp("c")], vec![tp("d"), tp("0"), tp("e")], vec![tp("f"), tp("0"), tp("g")]];
        let s = Split::of(&m).unwrap();
        assert_eq!(s.blocks.len(), 2);
        let product =
            s.blocks.iter().fold(TrigPoly::int(if s.negative { -1 } else { 1 }), |acc, b| &acc * &determinant(b));
        assert_eq!(product, determinant(&m));
    }

    #[test]
    fn planar_2r_is_l1_l2_s2() {
        let s = singularities(&fk("planar2r"));
        assert_eq!(s.measure, Measure::Rows(vec![0, 1]));
        assert_eq!(text(&s.present()), "L1*L2*s2");
        assert_eq!(s.conditions().map(|f| text(&f.present())).collect::<Vec<_>>(), ["s2"]);
    }

    #[test]
    fn product_of_factors_is_the_determinant() {
        for name in ["planar2r", "planar3r", "rrp", "scara", "puma560", "stanford"] {
            let fk = fk(name);
            let s = singularities(&fk);
            assert_eq!(s.product(), s.det, "{name}");
            if let (Measure::Rows(_), Some(m)) = measure(&fk) {
                assert_eq!(determinant(&m), s.det, "{name}");
            }
        }
    }

    #[test]
    fn a_redundant_planar_arm_has_the_gram_determinant() {
        let text4 = "name = \"p4\"\nconvention = \"standard\"\n".to_string()
            + &(1..=4).map(|i| format!("[[joint]]\ntype = \"revolute\"\na = \"L{i}\"\n")).collect::<String>();
        let fk = forward_kinematics(&crate::robot::parse_robot(&text4, "p4").unwrap()).unwrap();
        let s = singularities(&fk);
        assert_eq!(s.measure, Measure::Gram(vec![0, 1, 5]));
        assert_eq!(s.product(), s.det);
        // against det(J_r J_r^T) multiplied out directly
        let j = jacobian(&fk, JacobianFrame::Base).rows();
        let jr: Vec<&Vec<TrigPoly>> = [0, 1, 5].iter().map(|r| &j[*r]).collect();
        let dot =
            |a: &[TrigPoly], b: &[TrigPoly]| a.iter().zip(b).fold(TrigPoly::zero(), |acc, (x, y)| &acc + &(x * y));
        let gram: Matrix = jr.iter().map(|a| jr.iter().map(|b| dot(a, b)).collect()).collect();
        assert_eq!(determinant(&gram), s.det);
        assert!(s.conditions().count() >= 1);
    }

    #[test]
    fn planar_2r_inverse_is_the_lecture_one() {
        let inv = inverse_jacobian(&fk("planar2r")).unwrap();
        let expect = [["L2*c12", "L2*s12"], ["-L1*c1 - L2*c12", "-L1*s1 - L2*s12"]];
        for (i, row) in expect.iter().enumerate() {
            for (k, e) in row.iter().enumerate() {
                assert_eq!(inv.adjugate[i][k], tp(e), "adj{}{}", i + 1, k + 1);
            }
        }
        assert!(inverse_jacobian(&fk("puma560")).is_err());
    }
}
