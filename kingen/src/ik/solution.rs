//! A solver candidate written out as a [`Step`]: one function per pattern of the solver's table, each giving the
//! closed form, the abbreviations it uses, the branch note and what the program computes (roots clamped, guards
//! at singularities, the conditions a branch needs).

use super::derivation::{Eval, Note, Step};
use super::equation::EquationSet;
use super::solver::{Candidate, Context, Kind};
use super::source::Source;
use crate::sym::{present, Angle, Expr, Func, Name, TrigPoly, Q};

/// The unknown a step solves, with the names its formula may take.
struct Solving<'a> {
    /// The joint variable.
    name: Name,
    /// The joint number, the index of its abbreviations (`A_1`, `R_1`) and sign (`sigma1`).
    index: usize,
    ctx: &'a Context,
}

impl Solving<'_> {
    fn fresh(&self, base: &str) -> Name {
        self.ctx.fresh(base, self.index)
    }
    fn sigma(&self) -> Name {
        Name::new(&format!("sigma{}", self.index)).expect("valid name")
    }
    fn cos(&self) -> Expr {
        Expr::Cos(Angle::single(self.name))
    }
    fn sin(&self) -> Expr {
        Expr::Sin(Angle::single(self.name))
    }
    /// A formula with the root `r = sqrt(radicand)`, two branches by its sign `sigma`: the program clamps the
    /// root, and the branch needs the radicand non-negative (to within the tolerance, relative to `scale`).
    fn with_root(&self, formula: Expr, mut given: Vec<(Name, Expr)>, r: Name, radicand: Expr, scale: Expr) -> Solution {
        let mut lets = given.clone();
        given.push((r, Expr::call(Func::Sqrt, vec![radicand.clone()])));
        lets.push((r, clamped_sqrt(radicand.clone())));
        let conditions = vec![ge(radicand, Expr::neg(mul(vec![radicand_tolerance(), scale])))];
        Solution {
            formula,
            branch_note: None,
            pattern: None,
            given,
            sign: Some(self.sigma()),
            eval: Eval { lets, conditions, ..Eval::default() },
        }
    }
}

/// What a pattern's solution gives a step.
struct Solution {
    formula: Expr,
    branch_note: Option<Note>,
    pattern: Option<(Expr, Expr)>,
    given: Vec<(Name, Expr)>,
    sign: Option<Name>,
    eval: Eval,
}

impl Solution {
    /// A formula with one value and no condition, whose program binds `given` first.
    fn unique(formula: Expr, given: Vec<(Name, Expr)>, branch_note: Option<Note>) -> Solution {
        let lets = given.clone();
        Solution { formula, branch_note, pattern: None, given, sign: None, eval: Eval { lets, ..Eval::default() } }
    }
}

/// The step solving `c`'s unknown from its equations of `set`.
pub(super) fn make_step(c: &Candidate, set: &EquationSet, ctx: &Context) -> Step {
    let u = Solving { name: c.unknown.name, index: c.unknown.index, ctx };
    let eqs: Vec<_> = c.eqs.iter().map(|&i| &set.equations[i]).collect();
    let source = Source::Entries { entries: eqs.iter().map(|e| e.entry.clone()).collect(), equation: set.name.clone() };
    let mut solution = match &c.kind {
        Kind::CosSin { a, b, d } => cos_sin(a, b, d, &u),
        Kind::Pair { y, x, det } => pair(y, x, det.as_ref(), &u),
        Kind::Shared { factor, y, x, det } => shared(factor, y, x, det.as_ref(), &u),
        Kind::Sum { terms, angle, unknown, y, x } => sum(terms, angle, *unknown, y, x, &u),
        Kind::Linear { num, den } => {
            let formula = match den {
                None => present(num),
                Some(d) => Expr::div(present(num), present(d)),
            };
            Solution::unique(formula, Vec::new(), None)
        }
        Kind::Quadratic { a, b, c } => quadratic(a, b, c, &u),
    };
    if solution.eval.lets.last().is_none_or(|(n, _)| *n != u.name) {
        solution.eval.lets.push((u.name, solution.formula.clone()));
    }
    Step {
        title: Note::default().math(Expr::Sym(u.name)),
        unknown: vec![u.name],
        source,
        equations: eqs.iter().map(|e| (present(&e.lhs), present(&e.rhs))).collect(),
        pattern: solution.pattern,
        given: solution.given,
        formula: vec![(u.name, solution.formula)],
        branch_note: solution.branch_note,
        sign: solution.sign,
        eval: solution.eval,
    }
}

/// `A c + B s = D`: `q = atan2(B D + sigma A R, A D - sigma B R)`, `R = sqrt(A^2 + B^2 - D^2)`.
fn cos_sin(a: &TrigPoly, b: &TrigPoly, d: &TrigPoly, u: &Solving<'_>) -> Solution {
    let (mut a, mut b, mut d) = (a.clone(), b.clone(), d.clone());
    // one coefficient zero, the other a number: divide it out (c = d / a reads better)
    for k in [a.as_constant(), b.as_constant()].into_iter().flatten() {
        if (a.is_zero() || b.is_zero()) && !k.is_zero() {
            let s = Q::one() / k.abs();
            (a, b, d) = (a.scale(&s), b.scale(&s), d.scale(&s));
        }
    }
    let mut given = Vec::new();
    // one coefficient zero, the other a product of parameters: divide by it (c2 = D / (2 L1 L2))
    let monomial_param = |p: &TrigPoly| p.poly().len() == 1 && p.names().iter().all(|n| u.ctx.params.contains(n));
    let (ae, be, de) = if b.is_zero() && monomial_param(&a) && a.as_constant().is_none() {
        (Expr::int(1), Expr::int(0), abbreviate(u.fresh("D"), Expr::div(present(&d), present(&a)), &mut given))
    } else if a.is_zero() && monomial_param(&b) && b.as_constant().is_none() {
        (Expr::int(0), Expr::int(1), abbreviate(u.fresh("D"), Expr::div(present(&d), present(&b)), &mut given))
    } else {
        (
            abbreviate(u.fresh("A"), present(&a), &mut given),
            abbreviate(u.fresh("B"), present(&b), &mut given),
            abbreviate(u.fresh("D"), present(&d), &mut given),
        )
    };
    let lhs = Expr::add(vec![mul(vec![ae.clone(), u.cos()]), mul(vec![be.clone(), u.sin()])]);
    let a2b2 = Expr::add(vec![sq(&ae), sq(&be)]);
    let radicand = match a2b2.clone() {
        // `1 - D^2` as a textbook writes it (the sum constructor would put the number last)
        Expr::Num(k) => Expr::Add(vec![Expr::Num(k), Expr::neg(sq(&de))]),
        sum => Expr::add(vec![sum, Expr::neg(sq(&de))]),
    };
    let (r, sigma) = (u.fresh("R"), u.sigma());
    let (re, s) = (Expr::Sym(r), Expr::Sym(sigma));
    let y = Expr::add(vec![mul(vec![be.clone(), de.clone()]), mul(vec![s.clone(), ae.clone(), re.clone()])]);
    let x = Expr::sub(mul(vec![ae.clone(), de.clone()]), mul(vec![s, be.clone(), re]));
    let note = Note::default()
        .math(Expr::Sym(sigma))
        .words(" = +1 or -1 picks one of the two roots of ")
        .equals(lhs.clone(), de.clone())
        .words("; a solution needs ")
        .at_least(radicand.clone(), Expr::int(0));
    let mut solution = u.with_root(atan2(y, x), given, r, radicand, a2b2.clone());
    solution.pattern = Some((lhs, de));
    solution.branch_note = Some(note);
    // |(x, y)|^2 = (a^2 + b^2) (d^2 + R^2) = (a^2 + b^2)^2 where R is real
    solution.eval.norm = Some(a2b2);
    solution
}

/// `s = Y / D`, `c = X / D` (Cramer): `q = atan2(D Y, D X)`, the determinant dropped where its sign is known.
fn pair(y: &TrigPoly, x: &TrigPoly, det: Option<&TrigPoly>, u: &Solving<'_>) -> Solution {
    let mut given = Vec::new();
    let (ye, xe) = cramer_arguments(y, x, det, u, &mut given);
    let note = det.map(|d| {
        Note::default()
            .words("a linear system in ")
            .math(u.cos())
            .words(", ")
            .math(u.sin())
            .words(" solved by Cramer's rule; both arguments of atan2 carry its determinant ")
            .math(present(d))
            .words(", whose sign the quadrant needs")
    });
    Solution::unique(atan2(ye, xe), given, note)
}

/// `F s = Y / D`, `F c = X / D` with `F` a product of later unknowns: `q = atan2(sigma Y, sigma X)`, `sigma` the
/// sign of `F`, and `q = 0` (or `pi`) where `F = 0` leaves it undetermined.
fn shared(factor: &TrigPoly, y: &TrigPoly, x: &TrigPoly, det: Option<&TrigPoly>, u: &Solving<'_>) -> Solution {
    let mut given = Vec::new();
    let (ye, xe) = cramer_arguments(y, x, det, u, &mut given);
    let mut lets = given.clone();
    let sigma = u.sigma();
    let s = Expr::Sym(sigma);
    let formula = atan2(mul(vec![s.clone(), ye.clone()]), mul(vec![s.clone(), xe.clone()]));
    let guard = ge(singular_tolerance(), Expr::add(vec![sq(&ye), sq(&xe)]));
    // the guard inside the sign, so that the two signs' arguments are exact negatives: the program takes
    // the second angle from the first (plus or minus pi) instead of another atan2
    lets.push((u.name, atan2(mul(vec![s.clone(), ye]), mul(vec![s, Expr::add(vec![xe, guard])]))));
    let f = present(factor);
    let note = Note::default()
        .words("both equations carry the factor ")
        .math(f.clone())
        .words(" of later unknowns: ")
        .math(Expr::Sym(sigma))
        .words(" = +1 or -1 is the sign of ")
        .math(f.clone())
        .words("; where ")
        .equals(f, Expr::int(0))
        .words(" the angle is undetermined and the program sets ")
        .equals(Expr::Sym(u.name), Expr::int(0))
        .words(" for the sign +1 and ")
        .math(Expr::Sym(crate::sym::pi_name()))
        .words(" for -1 (the later joints take the whole rotation)");
    Solution {
        formula,
        branch_note: Some(note),
        pattern: None,
        given,
        sign: Some(sigma),
        eval: Eval { lets, ..Eval::default() },
    }
}

/// `cos(unknown q + K) = X`, `sin(unknown q + K) = Y` for a sum `K` of solved joints: the sum at once,
/// `q = atan2(Y, X) - K` (or `K - atan2(Y, X)`).
fn sum(terms: &[(Name, i64)], angle: &TrigPoly, unknown: i64, y: &TrigPoly, x: &TrigPoly, u: &Solving<'_>) -> Solution {
    let mut given = Vec::new();
    let ye = abbreviate(u.fresh("Y"), present(y), &mut given);
    let xe = abbreviate(u.fresh("X"), present(x), &mut given);
    let mut lets = given.clone();
    // the binding is the angle `unknown q + K`; the program subtracts K and takes the unknown's sign
    // (`Eval::sum`)
    lets.push((u.name, atan2(ye.clone(), xe.clone())));
    let a = if unknown < 0 { Expr::neg(atan2(ye, xe)) } else { atan2(ye, xe) };
    let k_terms = terms.iter().map(|(n, k)| mul(vec![Expr::int(-k * unknown), Expr::Sym(*n)]));
    let formula = if unknown < 0 {
        // K - atan2: the joints first, as a textbook writes `q4 = q1 + q2 - atan2(..)`
        Expr::add(k_terms.chain(std::iter::once(a)).collect())
    } else {
        Expr::add(std::iter::once(a).chain(k_terms).collect())
    };
    let whole = present(&(&TrigPoly::sym(u.name).scale(&Q::from(unknown)) + angle));
    let note = Note::default()
        .words("the two entries are the cosine and sine of ")
        .math(whole)
        .words(", so the sum comes at once; the program brings ")
        .math(Expr::Sym(u.name))
        .words(" back into the range of atan2 by whole turns");
    let sum = Some((Angle::from_terms(terms.to_vec()), unknown));
    Solution {
        formula,
        branch_note: Some(note),
        pattern: None,
        given,
        sign: None,
        eval: Eval { lets, sum, ..Eval::default() },
    }
}

/// `a u^2 + b u + c = 0` (a slide): `u = (-b + sigma sqrt(b^2 - 4 a c)) / (2 a)`, or `u = sigma sqrt(D)`.
fn quadratic(a: &TrigPoly, b: &TrigPoly, c: &TrigPoly, u: &Solving<'_>) -> Solution {
    let mut given = Vec::new();
    let s = Expr::Sym(u.sigma());
    let q = Expr::Sym(u.name);
    let r = u.fresh("R");
    let (pattern, radicand, formula, scale) = if b.is_zero() && a.as_constant().is_some() {
        let k = a.as_constant().expect("number");
        let rad = (-c.clone()).scale(&(Q::one() / k));
        let re = abbreviate(u.fresh("D"), present(&rad), &mut given);
        ((Expr::pow(q, 2), re.clone()), re.clone(), mul(vec![s, Expr::Sym(r)]), Expr::call(Func::Abs, vec![re]))
    } else {
        let ae = abbreviate(u.fresh("A"), present(a), &mut given);
        let be = abbreviate(u.fresh("B"), present(b), &mut given);
        let ce = abbreviate(u.fresh("C"), present(c), &mut given);
        let lhs = Expr::add(vec![mul(vec![ae.clone(), Expr::pow(q.clone(), 2)]), mul(vec![be.clone(), q]), ce.clone()]);
        let four_ac = mul(vec![Expr::int(4), ae.clone(), ce]);
        let rad = Expr::sub(sq(&be), four_ac.clone());
        let formula =
            Expr::div(Expr::add(vec![Expr::neg(be.clone()), mul(vec![s, Expr::Sym(r)])]), mul(vec![Expr::int(2), ae]));
        ((lhs, Expr::int(0)), rad, formula, Expr::add(vec![sq(&be), Expr::call(Func::Abs, vec![four_ac])]))
    };
    let note = Note::default()
        .math(Expr::Sym(u.sigma()))
        .words(" = +1 or -1 picks one of the two roots; a solution needs ")
        .at_least(radicand.clone(), Expr::int(0));
    let mut solution = u.with_root(formula, given, r, radicand, scale);
    solution.pattern = Some(pattern);
    solution.branch_note = Some(note);
    solution
}

/// Tolerance of a radicand, relative to the size of its terms: roundoff at the workspace boundary is not a miss.
fn radicand_tolerance() -> Expr {
    Expr::Num(Q::new(1, 1_000_000_000_000))
}

/// Below this `|(x, y)|^2` the angle of a shared-factor pair is undetermined and set to 0.
fn singular_tolerance() -> Expr {
    Expr::Num(Q::new(1, 1_000_000_000_000).pow(2))
}

fn sq(e: &Expr) -> Expr {
    match e {
        Expr::Num(q) => Expr::Num(q.clone() * q.clone()),
        Expr::Neg(x) => sq(x),
        e => Expr::pow(e.clone(), 2),
    }
}

fn mul(fs: Vec<Expr>) -> Expr {
    Expr::mul(fs)
}

fn trivial(e: &Expr) -> bool {
    match e {
        Expr::Num(_) | Expr::Sym(_) | Expr::Cos(_) | Expr::Sin(_) => true,
        Expr::Neg(x) => trivial(x),
        Expr::Mul(fs) => fs.len() <= 3 && fs.iter().all(trivial),
        _ => false,
    }
}

/// The abbreviation `name` for `e`, unless `e` is short enough to write in place.
fn abbreviate(name: Name, e: Expr, given: &mut Vec<(Name, Expr)>) -> Expr {
    if trivial(&e) {
        e
    } else {
        given.push((name, e));
        Expr::Sym(name)
    }
}

/// The arguments of `atan2` for a Cramer solution: the numerators `Y_j`, `X_j` (named unless trivial), each
/// times the determinant `D_j` when its sign is not known.
fn cramer_arguments(
    y: &TrigPoly,
    x: &TrigPoly,
    det: Option<&TrigPoly>,
    u: &Solving<'_>,
    given: &mut Vec<(Name, Expr)>,
) -> (Expr, Expr) {
    let ye = abbreviate(u.fresh("Y"), present(y), given);
    let xe = abbreviate(u.fresh("X"), present(x), given);
    match det {
        None => (ye, xe),
        Some(d) => {
            let de = abbreviate(u.fresh("D"), present(d), given);
            (mul(vec![de.clone(), ye]), mul(vec![de, xe]))
        }
    }
}

fn ge(a: Expr, b: Expr) -> Expr {
    Expr::call(Func::Ge, vec![a, b])
}

fn clamped_sqrt(x: Expr) -> Expr {
    Expr::call(Func::Sqrt, vec![Expr::call(Func::Max, vec![Expr::int(0), x])])
}

fn atan2(y: Expr, x: Expr) -> Expr {
    Expr::call(Func::Atan2, vec![y, x])
}
