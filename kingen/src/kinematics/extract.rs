//! Back from a rotation matrix: the angles of any fixed/Euler convention, the unit quaternion and the rotation
//! vector, as formulas with `atan2` and `sqrt` in the entries `r11 .. r33`, with their singular cases.
//!
//! The angle formulas are derived from the convention's symbolic matrix, not tabulated: the program finds the
//! entry that is `±sin(beta)` (Tait–Bryan orders) or `±cos(beta)` (proper Euler orders), then the entries of its
//! column and row that are that factor times `cos`/`sin` of the outer angles; the gimbal-lock cases come from
//! substituting the singular `beta`. The quaternion branches are found the same way from the quaternion's
//! matrix. Beside the textbook formulas each convention has a numerically robust set (the first angle from the
//! column, the last from `R_f1(alpha)^T R`), exact to rounding everywhere, gimbal lock included.

use super::rotation::{
    mul, product, product_names, quaternion_matrix_homogeneous, quaternion_symbols, rotation, transpose,
    AngleConvention, NamedRotation, Rot3,
};
use crate::sym::{present, Angle, Expr, Func, Name, Note, Rel, TrigPoly, Q};
use std::collections::BTreeMap;

/// A formula `name = expr`; later formulas of a list may use the names of earlier ones.
pub type Formula = (Name, Expr);

/// The symbol `r{i+1}{j+1}` of entry `(i, j)` (0-based).
#[must_use]
pub fn entry_name(i: usize, j: usize) -> Name {
    Name::raw(&format!("r{}{}", i + 1, j + 1))
}

fn name(s: &str) -> Name {
    Name::new(s).expect("a valid name")
}

fn r(i: usize, j: usize) -> Expr {
    Expr::Sym(entry_name(i, j))
}

fn signed(sign: i64, e: Expr) -> Expr {
    if sign < 0 {
        Expr::neg(e)
    } else {
        e
    }
}

fn atan2(y: Expr, x: Expr) -> Expr {
    Expr::call(Func::Atan2, vec![y, x])
}

fn sqrt(e: Expr) -> Expr {
    Expr::call(Func::Sqrt, vec![e])
}

/// `a^2 + b^2 + ..`
fn sum_of_squares(terms: Vec<Expr>) -> Expr {
    Expr::Add(terms.into_iter().map(|t| Expr::pow(t, 2)).collect())
}

/// A sum in the order given (the smart constructor would move constants last).
fn sum(terms: Vec<Expr>) -> Expr {
    if terms.len() == 1 {
        terms.into_iter().next().expect("one term")
    } else {
        Expr::Add(terms)
    }
}

/// The matrix of the symbols `r11 .. r33`.
#[must_use]
pub fn entry_symbols() -> Rot3 {
    std::array::from_fn(|i| std::array::from_fn(|j| TrigPoly::sym(entry_name(i, j))))
}

/// An entry that is `sign * factor * cos(x)` or `sign * factor * sin(x)`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Hit {
    at: (usize, usize),
    sign: i64,
    angle: Name,
    is_sin: bool,
}

fn recognise(e: &TrigPoly, at: (usize, usize), factor: &TrigPoly, angles: &[Name]) -> Option<Hit> {
    for &angle in angles {
        for is_sin in [false, true] {
            let t = if is_sin { TrigPoly::sin(angle) } else { TrigPoly::cos(angle) };
            let target = factor * &t;
            for sign in [1, -1] {
                if *e == target.scale(&Q::from(sign)) {
                    return Some(Hit { at, sign, angle, is_sin });
                }
            }
        }
    }
    None
}

/// `x = atan2(±r_s, ±r_c)` from a sine entry and a cosine entry of the same angle.
fn angle_formula(sin: Hit, cos: Hit, entry: &dyn Fn((usize, usize)) -> Expr) -> Formula {
    debug_assert!(sin.is_sin && !cos.is_sin && sin.angle == cos.angle);
    (sin.angle, atan2(signed(sin.sign, entry(sin.at)), signed(cos.sign, entry(cos.at))))
}

/// The sine and cosine entries of `x` in `m` (both `±factor * trig(x)`): the first sine in reading order, then
/// a cosine in its column, else its row, else anywhere (the textbook's choice, `atan2(r12, r22)`).
fn find_pair(m: &Rot3, factor: &TrigPoly, x: Name) -> Option<(Hit, Hit)> {
    let hits: Vec<Hit> = (0..9).filter_map(|k| recognise(&m[k / 3][k % 3], (k / 3, k % 3), factor, &[x])).collect();
    let sin = *hits.iter().find(|h| h.is_sin)?;
    let coss: Vec<&Hit> = hits.iter().filter(|h| !h.is_sin).collect();
    let cos = coss
        .iter()
        .find(|h| h.at.1 == sin.at.1)
        .or_else(|| coss.iter().find(|h| h.at.0 == sin.at.0))
        .or_else(|| coss.first())?;
    Some((sin, **cos))
}

/// The two entries of a line (a column or a row) other than the pivot, recognised as `±factor * trig(x)`.
fn line_angle(m: &Rot3, cells: [(usize, usize); 2], factor: &TrigPoly, angles: &[Name]) -> Option<(Hit, Hit)> {
    let a = recognise(&m[cells[0].0][cells[0].1], cells[0], factor, angles)?;
    let b = recognise(&m[cells[1].0][cells[1].1], cells[1], factor, angles)?;
    if a.angle != b.angle || a.is_sin == b.is_sin {
        return None;
    }
    Some(if a.is_sin { (a, b) } else { (b, a) })
}

/// A gimbal-lock case of an angle convention.
#[derive(Clone, Debug, PartialEq)]
pub struct SingularCase {
    /// The pivot entry `(i, j)`, 0-based, and the value it takes here (`r31 = -1`).
    pub entry: ((usize, usize), i64),
    /// The middle angle here (`pi/2`).
    pub beta: Expr,
    /// The only combination of the outer angles the matrix still determines (`gamma - alpha`).
    pub determined: Expr,
    /// `alpha = 0` (the choice), `beta = ..`, `gamma = atan2(..)`.
    pub formulas: Vec<Formula>,
}

/// The angles of a fixed/Euler convention from its matrix.
#[derive(Clone, Debug, PartialEq)]
pub struct AngleExtraction {
    /// The convention.
    pub convention: AngleConvention,
    /// The entry `(i, j)` that is `sign * sin(beta)` (Tait–Bryan) or `sign * cos(beta)` (proper Euler), and the
    /// sign.
    pub pivot: ((usize, usize), i64),
    /// The textbook formulas `beta, alpha, gamma`, valid when `cos(beta) != 0` (Tait–Bryan, taking
    /// `cos(beta) > 0`) or `sin(beta) != 0` (proper, taking `sin(beta) > 0`).
    pub regular: Vec<Formula>,
    /// The singular cases: `beta = ±pi/2` (Tait–Bryan) or `beta = 0, pi` (proper).
    pub singular: Vec<SingularCase>,
    /// `beta, alpha, gamma` again, with `gamma` read from `R_f1(alpha)^T R`: exact to rounding for every
    /// rotation, at and near the singular cases too (there `alpha = atan2(0, 0) = 0` when the zeros are exact).
    pub robust: Vec<Formula>,
}

fn half_pi(sign: i64) -> (TrigPoly, Expr) {
    let pi = TrigPoly::sym(crate::sym::pi_name());
    let e = Expr::div(Expr::sym("pi"), Expr::int(2));
    (pi.scale(&Q::new(sign, 2)), signed(sign, e))
}

impl AngleExtraction {
    /// Derives the extraction of `convention`.
    ///
    /// # Panics
    /// Never for the conventions of [`AngleConvention::all`] (each is derived in the tests); the derivation
    /// states what it expects to find in the matrix.
    #[must_use]
    pub fn derive(convention: AngleConvention) -> AngleExtraction {
        let [a, b, g] = product_names();
        let m = convention.matrix();
        let axes = convention.factors().map(|(axis, _)| axis);
        let proper = convention.is_proper();
        let (cb, sb) = (TrigPoly::cos(b), TrigPoly::sin(b));
        let (pivot_factor, line_factor) = if proper { (&cb, &sb) } else { (&sb, &cb) };
        let pivot = (0..9)
            .find_map(|k| {
                let at = (k / 3, k % 3);
                [1, -1].into_iter().find(|s| m[at.0][at.1] == pivot_factor.scale(&Q::from(*s))).map(|s| (at, s))
            })
            .expect("one entry is ±sin(beta) or ±cos(beta) alone");
        let ((p, q), sigma) = pivot;
        let others = |k: usize| -> [usize; 2] {
            let v: Vec<usize> = (0..3).filter(|x| *x != k).collect();
            [v[0], v[1]]
        };
        let column = others(p).map(|i| (i, q));
        let row = others(q).map(|j| (p, j));
        let (col_sin, col_cos) =
            line_angle(&m, column, line_factor, &[a, g]).expect("the pivot's column holds one outer angle");
        let (row_sin, row_cos) = line_angle(&m, row, line_factor, &[a, g]).expect("the pivot's row holds the other");
        assert!(col_sin.angle == a && row_sin.angle == g, "alpha is read from the column, gamma from the row");

        let entry = |at: (usize, usize)| r(at.0, at.1);
        let pivot_entry = signed(sigma, r(p, q));
        // Craig's choices: the column for Tait–Bryan (beta = atan2(-r31, sqrt(r11^2 + r21^2))), the row for
        // proper Euler (beta = atan2(sqrt(r31^2 + r32^2), r33))
        let beta = if proper {
            atan2(sqrt(sum_of_squares(row.map(entry).to_vec())), pivot_entry)
        } else {
            atan2(pivot_entry, sqrt(sum_of_squares(column.map(entry).to_vec())))
        };
        let alpha = angle_formula(col_sin, col_cos, &entry);
        let gamma = angle_formula(row_sin, row_cos, &entry);
        let regular = vec![(b, beta.clone()), alpha.clone(), gamma];

        let singular_betas: Vec<(TrigPoly, Expr)> = if proper {
            vec![(TrigPoly::zero(), Expr::int(0)), (TrigPoly::sym(crate::sym::pi_name()), Expr::sym("pi"))]
        } else {
            vec![half_pi(1), half_pi(-1)]
        };
        let singular = singular_betas
            .into_iter()
            .map(|(beta_value, beta_expr)| {
                let (c, s) = TrigPoly::cos_sin_of(&beta_value).expect("a multiple of pi/2");
                let value =
                    (if proper { &c } else { &s }).scale(&Q::from(sigma)).as_constant().and_then(|v| v.to_i64());
                let locked =
                    product(axes, &[TrigPoly::zero(), beta_value.clone(), TrigPoly::sym(g)]).expect("angles expand");
                let (s_hit, c_hit) =
                    find_pair(&locked, &TrigPoly::one(), g).expect("gamma alone is left at gimbal lock");
                let full =
                    product(axes, &[TrigPoly::sym(a), beta_value.clone(), TrigPoly::sym(g)]).expect("angles expand");
                let (ga, gm) = (TrigPoly::sym(g), TrigPoly::sym(a));
                let determined =
                    if product(axes, &[TrigPoly::zero(), beta_value.clone(), &ga - &gm]).ok() == Some(full.clone()) {
                        Expr::sub(Expr::Sym(g), Expr::Sym(a))
                    } else {
                        assert_eq!(
                            product(axes, &[TrigPoly::zero(), beta_value, &ga + &gm]).ok(),
                            Some(full),
                            "gamma ± alpha"
                        );
                        Expr::add(vec![Expr::Sym(g), Expr::Sym(a)])
                    };
                SingularCase {
                    entry: ((p, q), value.expect("±1")),
                    beta: beta_expr.clone(),
                    determined,
                    formulas: vec![(a, Expr::int(0)), (b, beta_expr), angle_formula(s_hit, c_hit, &entry)],
                }
            })
            .collect();

        // robust: N = R_f1(alpha)^T R = R_f2(beta) R_f3(gamma), gamma from N's entries that are ±sin/cos(gamma)
        let first_t = transpose(&rotation(axes[0], &TrigPoly::sym(a)).expect("a single angle"));
        let n_true = mul(&first_t, &m);
        let n_of_entries = mul(&first_t, &entry_symbols());
        let (s_hit, c_hit) =
            find_pair(&n_true, &TrigPoly::one(), g).expect("R_f2(beta) R_f3(gamma) holds ±sin, cos(gamma)");
        let n_entry = |h: Hit| present(&n_of_entries[h.at.0][h.at.1].scale(&Q::from(h.sign)));
        let robust = vec![(b, beta), alpha, (g, atan2(n_entry(s_hit), n_entry(c_hit)))];
        AngleExtraction { convention, pivot, regular, singular, robust }
    }

    /// `[alpha, beta, gamma]` (product order) of `m` by the robust formulas.
    #[must_use]
    pub fn angles(&self, m: &[[f64; 3]; 3]) -> [f64; 3] {
        by_name(&evaluate(&self.robust, m))
    }

    /// `[alpha, beta, gamma]` of `m` by the textbook formulas: the regular ones, or the gimbal-lock case when
    /// the factor `cos(beta)` (Tait–Bryan) or `sin(beta)` (proper) computed from the matrix is below `tol`.
    #[must_use]
    pub fn textbook_angles(&self, m: &[[f64; 3]; 3], tol: f64) -> [f64; 3] {
        let ((p, q), sigma) = self.pivot;
        let others: Vec<usize> = (0..3).filter(|k| *k != if self.convention.is_proper() { q } else { p }).collect();
        let factor = if self.convention.is_proper() {
            others.iter().map(|j| m[p][*j].powi(2)).sum::<f64>().sqrt()
        } else {
            others.iter().map(|i| m[*i][q].powi(2)).sum::<f64>().sqrt()
        };
        if factor >= tol {
            return by_name(&evaluate(&self.regular, m));
        }
        // the pivot is sin(beta) = ±1 (Tait–Bryan: pi/2 first) or cos(beta) = ±1 (proper: 0 first)
        let case = &self.singular[usize::from((sigma as f64) * m[p][q] < 0.0)];
        by_name(&evaluate(&case.formulas, m))
    }
}

fn by_name(values: &BTreeMap<Name, f64>) -> [f64; 3] {
    product_names().map(|n| values[&n])
}

/// Evaluates formulas in order at the matrix `m`, each seeing the entries `r11 .. r33` and the earlier results.
///
/// # Panics
/// When a formula uses a symbol that is neither an entry nor an earlier result (a derivation error).
#[must_use]
pub fn evaluate(formulas: &[Formula], m: &[[f64; 3]; 3]) -> BTreeMap<Name, f64> {
    let mut values = BTreeMap::new();
    for (i, row) in m.iter().enumerate() {
        for (j, v) in row.iter().enumerate() {
            values.insert(entry_name(i, j), *v);
        }
    }
    for (n, e) in formulas {
        let v = e.eval(&|x| values.get(&x).copied(), &[]).unwrap_or_else(|x| panic!("{n} uses the unknown {x}"));
        values.insert(*n, v);
    }
    values
}

/// One branch of the quaternion extraction: used when its radicand is the largest of the four.
#[derive(Clone, Debug, PartialEq)]
pub struct QuaternionBranch {
    /// The component computed by the square root (`qw` for the trace branch).
    pub component: Name,
    /// `4 component^2`, in the entries: `1 + r11 + r22 + r33` for `qw`.
    pub radicand: Expr,
    /// `component = sqrt(radicand)/2` first, then the other three divided by `4 component`.
    pub formulas: Vec<Formula>,
}

/// The unit quaternion `(qw, qx, qy, qz)` from a rotation matrix (Shepperd's four branches, derived).
#[derive(Clone, Debug, PartialEq)]
pub struct QuaternionExtraction {
    /// The trace branch (`qw` largest) first, then `qx`, `qy`, `qz`.
    pub branches: Vec<QuaternionBranch>,
}

impl QuaternionExtraction {
    /// Derives the branches from the quaternion's matrix `H` (`|q|^2` times the rotation): for each component
    /// `q_k` the signs with `|q|^2 + ±H11 ±H22 ±H33 = 4 q_k^2`, and for each other component `q_m` the
    /// entries with `H_ij ± H_ji = ±4 q_k q_m`.
    ///
    /// # Panics
    /// Never (the identities exist and are tested); the derivation states what it expects.
    #[must_use]
    pub fn derive() -> QuaternionExtraction {
        let q = quaternion_symbols();
        let names = ["qw", "qx", "qy", "qz"].map(name);
        let h = quaternion_matrix_homogeneous(&q);
        let norm2 = q.iter().fold(TrigPoly::zero(), |acc, x| &acc + &(x * x));
        let signs: Vec<[i64; 3]> = (0..8).map(|b| [0, 1, 2].map(|i| if b >> i & 1 == 1 { -1 } else { 1 })).collect();
        let branches = (0..4)
            .map(|k| {
                let four_qk2 = (&q[k] * &q[k]).scale(&Q::from(4));
                let eps = signs
                    .iter()
                    .find(|e| (0..3).fold(norm2.clone(), |acc, i| &acc + &h[i][i].scale(&Q::from(e[i]))) == four_qk2)
                    .expect("a sign pattern of the diagonal gives 4 q_k^2");
                let mut terms = vec![Expr::int(1)];
                terms.extend((0..3).map(|i| signed(eps[i], r(i, i))));
                let radicand = sum(terms);
                let mut formulas = vec![(names[k], Expr::div(sqrt(radicand.clone()), Expr::int(2)))];
                for m in (0..4).filter(|m| *m != k) {
                    let target = (&q[k] * &q[m]).scale(&Q::from(4));
                    let found = [(0, 1), (0, 2), (1, 2)].into_iter().find_map(|(i, j)| {
                        [1i64, -1].into_iter().find_map(|s| {
                            let combo = &h[i][j] + &h[j][i].scale(&Q::from(s));
                            [1i64, -1].into_iter().find(|c| combo == target.scale(&Q::from(*c))).map(|c| (i, j, s, c))
                        })
                    });
                    let (i, j, s, c) = found.expect("an off-diagonal pair gives 4 q_k q_m");
                    // c (r_ij + s r_ji), written with a positive term first
                    let (first, second) = ((c, r(i, j)), (c * s, r(j, i)));
                    let (first, second) = if first.0 < 0 && second.0 > 0 { (second, first) } else { (first, second) };
                    let numerator = sum(vec![signed(first.0, first.1), signed(second.0, second.1)]);
                    let numerator =
                        if first.0 < 0 && second.0 < 0 { Expr::neg(sum(vec![r(i, j), r(j, i)])) } else { numerator };
                    let denominator = Expr::mul(vec![Expr::int(4), Expr::Sym(names[k])]);
                    formulas.push((names[m], Expr::div(numerator, denominator)));
                }
                QuaternionBranch { component: names[k], radicand, formulas }
            })
            .collect();
        QuaternionExtraction { branches }
    }

    /// `[qw, qx, qy, qz]` of `m` by the branch with the largest radicand (at least 1, so never near zero); that
    /// branch's component comes out positive, so the result is `q` or `-q` (the same rotation).
    #[must_use]
    pub fn quaternion(&self, m: &[[f64; 3]; 3]) -> [f64; 4] {
        let radicand = |b: &QuaternionBranch| evaluate(&[(b.component, b.radicand.clone())], m)[&b.component];
        let best = self.branches.iter().max_by(|x, y| radicand(x).total_cmp(&radicand(y))).expect("four branches");
        let v = evaluate(&best.formulas, m);
        ["qw", "qx", "qy", "qz"].map(|n| v[&name(n)])
    }
}

/// The rotation vector `r = theta k` from a rotation matrix.
#[derive(Clone, Debug, PartialEq)]
pub struct RotationVectorExtraction {
    /// `theta` in `[0, pi]` from `atan2(|vee(R - R^T)|, tr R - 1)`, `k = vee(R - R^T) / (2 sin(theta))`, then
    /// `rx ry rz`; valid when `sin(theta) != 0`, accurate while `tr R >= 1` (`theta <= pi/2`).
    pub regular: Vec<Formula>,
    /// Near a half turn: `k k^T = (sym(R) - cos(theta) I)/(1 - cos(theta))` read on the largest diagonal entry
    /// (one branch each for `r11`, `r22`, `r33` largest), the sign of `theta` from `k . vee(R - R^T)`; exact for
    /// every `theta != 0`, and at `theta = pi` it is `k_i = sqrt((1 + r_ii)/2)`.
    pub near_half_turn: Vec<Vec<Formula>>,
}

impl RotationVectorExtraction {
    /// The formulas.
    #[must_use]
    pub fn new() -> RotationVectorExtraction {
        let vee = [
            sum(vec![r(2, 1), Expr::neg(r(1, 2))]),
            sum(vec![r(0, 2), Expr::neg(r(2, 0))]),
            sum(vec![r(1, 0), Expr::neg(r(0, 1))]),
        ];
        let trace_minus_one = sum(vec![r(0, 0), r(1, 1), r(2, 2), Expr::int(-1)]);
        let theta = name("theta");
        let k = ["kx", "ky", "kz"].map(name);
        let rv = ["rx", "ry", "rz"].map(name);
        let vector = |formulas: &mut Vec<Formula>| {
            for i in 0..3 {
                formulas.push((rv[i], Expr::mul(vec![Expr::Sym(theta), Expr::Sym(k[i])])));
            }
        };
        let mut regular = vec![(theta, atan2(sqrt(sum_of_squares(vee.to_vec())), trace_minus_one.clone()))];
        for i in 0..3 {
            let two_sin = Expr::mul(vec![Expr::int(2), Expr::Sin(crate::sym::Angle::single(theta))]);
            regular.push((k[i], Expr::div(vee[i].clone(), two_sin)));
        }
        vector(&mut regular);
        let three_minus_trace = sum(vec![Expr::int(3), Expr::neg(r(0, 0)), Expr::neg(r(1, 1)), Expr::neg(r(2, 2))]);
        let near_half_turn = (0..3)
            .map(|i| {
                let (j, l) = ((i + 1) % 3, (i + 2) % 3);
                let diag = sum(vec![Expr::int(1), r(i, i), Expr::neg(r(j, j)), Expr::neg(r(l, l))]);
                let mut f = vec![(k[i], sqrt(Expr::div(diag, three_minus_trace.clone())))];
                for m in [j, l] {
                    let den = Expr::mul(vec![three_minus_trace.clone(), Expr::Sym(k[i])]);
                    f.push((k[m], Expr::div(sum(vec![r(i, m), r(m, i)]), den)));
                }
                let dot = sum((0..3).map(|x| Expr::mul(vec![Expr::Sym(k[x]), vee[x].clone()])).collect());
                f.push((theta, atan2(dot, trace_minus_one.clone())));
                vector(&mut f);
                f
            })
            .collect();
        RotationVectorExtraction { regular, near_half_turn }
    }

    /// `[rx, ry, rz]` of `m`: zero for the identity, the regular formulas while `tr R >= 1`, else the
    /// half-turn branch of the largest diagonal entry.
    #[must_use]
    pub fn rotation_vector(&self, m: &[[f64; 3]; 3]) -> [f64; 3] {
        let trace = m[0][0] + m[1][1] + m[2][2];
        let vee2 = (m[2][1] - m[1][2]).powi(2) + (m[0][2] - m[2][0]).powi(2) + (m[1][0] - m[0][1]).powi(2);
        let formulas = if trace >= 1.0 {
            if vee2 == 0.0 {
                return [0.0; 3];
            }
            &self.regular
        } else {
            let i = (0..3).max_by(|a, b| m[*a][*a].total_cmp(&m[*b][*b])).expect("three");
            &self.near_half_turn[i]
        };
        let v = evaluate(formulas, m);
        ["rx", "ry", "rz"].map(|n| v[&name(n)])
    }
}

impl Default for RotationVectorExtraction {
    fn default() -> Self {
        RotationVectorExtraction::new()
    }
}

/// A titled group of formulas in a derivation.
#[derive(Clone, Debug, PartialEq)]
pub struct Block {
    /// When these formulas hold: words and formulas, for each notation to print its way.
    pub heading: Note,
    /// The formulas, in evaluation order.
    pub formulas: Vec<Formula>,
}

/// What `kingen rotation NAME` prints: the matrix, derived, and the formulas back with their cases.
#[derive(Clone, Debug, PartialEq)]
pub struct Derivation {
    /// The name asked for.
    pub name: String,
    /// One line saying what it is.
    pub title: String,
    /// How the matrix is composed (`R = Rz(alpha)*Ry(beta)*Rx(gamma)`), when that says more than the title.
    pub definition: Option<String>,
    /// The matrix, in canonical form.
    pub matrix: Rot3,
    /// The extraction formulas, regular case first.
    pub blocks: Vec<Block>,
}

fn angle_blocks(e: &AngleExtraction) -> Vec<Block> {
    let ((p, q), sigma) = e.pivot;
    let sym = |n: &str| Expr::Sym(name(n));
    let beta = Angle::single(name("beta"));
    let pi = sym("pi");
    let half_pi = Expr::Div(Box::new(pi.clone()), Box::new(Expr::int(2)));
    let (factor, what, (lo, hi)) = if e.convention.is_proper() {
        (Expr::Sin(beta.clone()), Expr::Cos(beta), (Expr::int(0), pi))
    } else {
        (Expr::Cos(beta.clone()), Expr::Sin(beta), (Expr::neg(half_pi.clone()), half_pi))
    };
    let what = if sigma < 0 { Expr::neg(what) } else { what };
    let zero = Expr::int(0);
    let mut blocks = vec![Block {
        heading: Note::default()
            .words("angles from ")
            .math(sym("R"))
            .words(" (")
            .equals(Expr::Sym(entry_name(p, q)), what)
            .words("), when ")
            .relation(factor.clone(), Rel::Ne, zero.clone())
            .words(", taking ")
            .relation(factor, Rel::Gt, zero.clone())
            .words(" (")
            .within(sym("beta"), lo, hi)
            .words(")"),
        formulas: e.regular.clone(),
    }];
    for case in &e.singular {
        let ((i, j), value) = case.entry;
        blocks.push(Block {
            heading: Note::default()
                .words("singular (gimbal lock): ")
                .equals(Expr::Sym(entry_name(i, j)), Expr::int(value))
                .words(" (")
                .equals(sym("beta"), case.beta.clone())
                .words("); only ")
                .math(case.determined.clone())
                .words(" is determined, ")
                .equals(sym("alpha"), zero.clone())
                .words(" is chosen"),
            formulas: case.formulas.clone(),
        });
    }
    let first = e.convention.factors()[0].0.letter();
    blocks.push(Block {
        heading: Note::default().words(&format!(
            "numerically robust, for every R including gimbal lock: gamma from R{first}(alpha)^T R (exact to rounding)"
        )),
        formulas: e.robust.clone(),
    });
    blocks
}

impl Derivation {
    /// Derives everything for a named rotation.
    #[must_use]
    pub fn of(named: NamedRotation, called: &str) -> Derivation {
        let matrix = named.matrix();
        let (title, definition, blocks) = match named {
            NamedRotation::Angles(c) => {
                (c.description(), Some(format!("R = {}", c.product_text())), angle_blocks(&AngleExtraction::derive(c)))
            }
            NamedRotation::Elementary(axis) => {
                let theta = Name::new("theta").expect("name");
                let (s, c) = find_pair(&matrix, &TrigPoly::one(), theta).expect("R_axis(theta) holds ±sin, cos(theta)");
                let f = angle_formula(s, c, &|at| r(at.0, at.1));
                let title = format!("the elementary rotation about {} by theta", axis.letter().to_ascii_uppercase());
                (title, None, vec![Block { heading: Note::default().words("theta from R"), formulas: vec![f] }])
            }
            NamedRotation::AxisAngle => {
                let x = RotationVectorExtraction::new();
                let sym = |n: &str| Expr::Sym(name(n));
                let sine = Expr::Sin(Angle::single(name("theta")));
                let trace = Expr::add(vec![sym("r11"), sym("r22"), sym("r33")]);
                let mut blocks = vec![Block {
                    heading: Note::default()
                        .words("rotation vector r = theta k from R, when ")
                        .relation(sine.clone(), Rel::Ne, Expr::int(0))
                        .words(" (")
                        .within(sym("theta"), Expr::int(0), sym("pi"))
                        .words("; accurate while ")
                        .at_least(trace.clone(), Expr::int(1))
                        .words(")"),
                    formulas: x.regular.clone(),
                }];
                blocks.push(Block {
                    heading: Note::default()
                        .words("singular: ")
                        .equals(sym("theta"), Expr::int(0))
                        .words(" (")
                        .equals(trace.clone(), Expr::int(3))
                        .words("): r = 0, the axis is undetermined"),
                    formulas: ["rx", "ry", "rz"].map(|n| (name(n), Expr::int(0))).to_vec(),
                });
                for (i, f) in x.near_half_turn.iter().enumerate() {
                    blocks.push(Block {
                        heading: Note::default()
                            .words("singular: near and at a half turn (")
                            .equals(sine.clone(), Expr::int(0))
                            .words(" at ")
                            .equals(sym("theta"), sym("pi"))
                            .words("; use when ")
                            .relation(trace.clone(), Rel::Lt, Expr::int(1))
                            .words("), ")
                            .math(Expr::Sym(entry_name(i, i)))
                            .words(" the largest diagonal entry; exact for every ")
                            .relation(sym("theta"), Rel::Ne, Expr::int(0)),
                        formulas: f.clone(),
                    });
                }
                let title = "the rotation by theta about the unit axis k = (kx, ky, kz) (Rodrigues): R = cos(theta) I + sin(theta) [k]x + (1 - cos(theta)) k k^T; rotation vector r = theta k".into();
                (title, None, blocks)
            }
            NamedRotation::Quaternion => {
                let x = QuaternionExtraction::derive();
                let blocks = x
                    .branches
                    .iter()
                    .enumerate()
                    .map(|(i, b)| {
                        let usual = if i == 0 {
                            Note::default()
                                .words("the usual one; singular at ")
                                .equals(b.radicand.clone(), Expr::int(0))
                                .words(" (a half turn), ")
                        } else {
                            Note::default()
                        };
                        let four_squared = Expr::mul(vec![Expr::int(4), Expr::pow(Expr::Sym(b.component), 2)]);
                        Block {
                            heading: Note::default()
                                .words("quaternion from R, ")
                                .then(usual)
                                .words("used when ")
                                .math(b.radicand.clone())
                                .words(" (= ")
                                .math(four_squared)
                                .words(") is the largest of the four radicands (it is then at least 1)"),
                            formulas: b.formulas.clone(),
                        }
                    })
                    .collect();
                let title = "the rotation of the unit quaternion q = (qw, qx, qy, qz), qw^2 + qx^2 + qy^2 + qz^2 = 1 (v -> q v q*); q and -q give the same R".into();
                (title, None, blocks)
            }
        };
        Derivation { name: called.to_string(), title, definition, matrix, blocks }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sym::text;

    fn show(f: &[Formula]) -> Vec<String> {
        f.iter().map(|(n, e)| format!("{n} = {}", text(e))).collect()
    }

    #[test]
    fn fixed_xyz_is_craigs() {
        let c = AngleConvention::from_name("fixed-xyz").unwrap();
        let x = AngleExtraction::derive(c);
        assert_eq!(
            show(&x.regular),
            ["beta = atan2(-r31, sqrt(r11^2 + r21^2))", "alpha = atan2(r21, r11)", "gamma = atan2(r32, r33)"]
        );
        assert_eq!(show(&x.singular[0].formulas), ["alpha = 0", "beta = pi/2", "gamma = atan2(r12, r22)"]);
        assert_eq!(x.singular[0].entry, ((2, 0), -1));
        assert_eq!(show(&x.singular[1].formulas), ["alpha = 0", "beta = -pi/2", "gamma = atan2(-r12, r22)"]);
        assert_eq!(text(&x.singular[0].determined), "gamma - alpha");
        assert_eq!(text(&x.singular[1].determined), "gamma + alpha");
    }

    #[test]
    fn every_convention_derives() {
        for c in AngleConvention::all() {
            let x = AngleExtraction::derive(c);
            assert_eq!((x.regular.len(), x.singular.len(), x.robust.len()), (3, 2, 3), "{}", c.name());
        }
        let zyz = AngleExtraction::derive(AngleConvention::from_name("euler-zyz").unwrap());
        assert_eq!(show(&zyz.regular)[0], "beta = atan2(sqrt(r31^2 + r32^2), r33)");
    }

    #[test]
    fn quaternion_branches_are_shepperds() {
        let x = QuaternionExtraction::derive();
        assert_eq!(
            show(&x.branches[0].formulas),
            [
                "qw = sqrt(1 + r11 + r22 + r33)/2",
                "qx = (r32 - r23)/(4*qw)",
                "qy = (r13 - r31)/(4*qw)",
                "qz = (r21 - r12)/(4*qw)"
            ]
        );
        assert_eq!(text(&x.branches[1].radicand), "1 + r11 - r22 - r33");
        assert_eq!(show(&x.branches[1].formulas)[2], "qy = (r12 + r21)/(4*qx)");
    }

    #[test]
    fn half_turn_axis_identity_is_exact() {
        // with a unit axis k(u, v) Rodrigues gives 1 + r11 - r22 - r33 = (3 - tr) kx^2 exactly
        let (u, v, t) = (name("u"), name("v"), name("theta"));
        let k = [&TrigPoly::cos(u) * &TrigPoly::cos(v), &TrigPoly::sin(u) * &TrigPoly::cos(v), TrigPoly::sin(v)];
        let m = super::super::rotation::rodrigues(&k, &TrigPoly::cos(t), &TrigPoly::sin(t));
        let tr = &(&m[0][0] + &m[1][1]) + &m[2][2];
        let three_minus = &TrigPoly::int(3) - &tr;
        for i in 0..3 {
            let (j, l) = ((i + 1) % 3, (i + 2) % 3);
            let diag = &(&(&TrigPoly::one() + &m[i][i]) - &m[j][j]) - &m[l][l];
            assert_eq!(diag, &three_minus * &(&k[i] * &k[i]));
            assert_eq!(&m[i][j] + &m[j][i], &three_minus * &(&k[i] * &k[j]));
        }
        // and vee(R - R^T) = 2 sin(theta) k, tr - 1 = 2 cos(theta)
        assert_eq!(&m[2][1] - &m[1][2], (&TrigPoly::sin(t) * &k[0]).scale(&Q::from(2)));
        assert_eq!(&tr - &TrigPoly::one(), TrigPoly::cos(t).scale(&Q::from(2)));
    }
}
