//! A size budget for derivations, so that a robot whose closed forms explode stops with a message instead of
//! exhausting the machine.
//!
//! The canonical form expands angle sums, so some derivations grow exponentially with the number of joints (a
//! 30-joint snake once took 18 GB before it was killed). Every polynomial product charges its work (the number of
//! term products) and its size to the budget of the running thread; [`within`] runs a derivation under a budget and
//! turns an overrun into [`BudgetExceeded`]. The overrun unwinds the derivation's stack without the panic hook
//! (`std::panic::resume_unwind`), so no message or backtrace is printed: it is an error value to the caller.
//! Outside [`within`] nothing is counted.

use std::cell::Cell;
use std::fmt;
use std::panic::{self, AssertUnwindSafe};

/// How large a derivation may grow.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Budget {
    /// The most terms one polynomial may have.
    pub max_terms: usize,
    /// The most term products (multiplications of two terms) all the polynomial products together may do.
    pub max_work: u64,
}

impl Budget {
    /// 50,000 terms in one polynomial and 2*10^9 term products. A 30-joint snake, whose expanded forms double
    /// with each joint, stops at the term limit in seconds and about 1 GB; the largest built-in derivation
    /// (`puma560-dyn` with every inertial parameter symbolic) peaks at 6,213 terms and 174,286 term products.
    pub const DEFAULT: Budget = Budget { max_terms: 50_000, max_work: 2_000_000_000 };

    /// The default scaled by `factor` (the command line's `--budget`).
    #[must_use]
    pub fn scaled(factor: f64) -> Budget {
        let f = if factor.is_finite() && factor > 0.0 { factor } else { 1.0 };
        Budget {
            max_terms: ((Budget::DEFAULT.max_terms as f64) * f).max(1.0) as usize,
            max_work: ((Budget::DEFAULT.max_work as f64) * f).max(1.0) as u64,
        }
    }
}

impl Default for Budget {
    fn default() -> Self {
        Budget::DEFAULT
    }
}

/// A derivation that outgrew its budget: what grew.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct BudgetExceeded {
    /// What grew past which limit, such as `a polynomial of 2000001 terms (the limit is 2000000)`.
    pub what: String,
}

impl fmt::Display for BudgetExceeded {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "the derivation outgrew its budget: {}", self.what)
    }
}
impl std::error::Error for BudgetExceeded {}

#[derive(Clone, Copy)]
struct State {
    budget: Budget,
    work: u64,
    largest: usize,
}

thread_local! {
    static STATE: Cell<Option<State>> = const { Cell::new(None) };
}

/// Runs `f` under `budget`: `Err` when it outgrew it (the work done so far is dropped). Budgets nest: an inner
/// call counts against its own budget only. A panic that is not an overrun passes through unchanged.
///
/// # Errors
/// [`BudgetExceeded`] naming what grew.
///
/// # Example
/// ```
/// use kingen::sym::{budget, TrigPoly, Name};
/// let tiny = budget::Budget { max_terms: 10, max_work: 1000 };
/// let sum = (1..=8).fold(TrigPoly::zero(), |acc, i| &acc + &TrigPoly::sym(Name::joint(i)));
/// assert!(budget::within(tiny, || &sum * &sum).is_err(), "36 terms");
/// assert!(budget::within(budget::Budget::DEFAULT, || &sum * &sum).is_ok());
/// ```
pub fn within<T>(budget: Budget, f: impl FnOnce() -> T) -> Result<T, BudgetExceeded> {
    let (result, done) = run(budget, f);
    if std::env::var_os("KINGEN_BUDGET_REPORT").is_some() {
        // for calibrating the defaults
        let (work, largest) = done.map_or((0, 0), |s| (s.work, s.largest));
        eprintln!("budget: {work} term products, largest polynomial {largest} terms");
    }
    result
}

/// Runs `f`, a part of the running derivation that may fail alone (a section of the notes): under the running
/// budget's term limit and the work it has left, its work then counted to the running budget. A part whose
/// polynomials outgrow the term limit is `Err` and the derivation goes on; a part that uses up the work left
/// stops the whole derivation, as before. Outside [`within`], `f` runs unbudgeted.
///
/// # Errors
/// [`BudgetExceeded`] naming what grew.
pub fn part<T>(f: impl FnOnce() -> T) -> Result<T, BudgetExceeded> {
    let Some(running) = STATE.with(Cell::get) else { return Ok(f()) };
    let left =
        Budget { max_terms: running.budget.max_terms, max_work: running.budget.max_work.saturating_sub(running.work) };
    let (result, done) = run(left, f);
    charge(done.map_or(0, |s| s.work), 0);
    result
}

/// `f` under `budget`, and the state it ended with.
fn run<T>(budget: Budget, f: impl FnOnce() -> T) -> (Result<T, BudgetExceeded>, Option<State>) {
    let outer = STATE.with(|s| s.replace(Some(State { budget, work: 0, largest: 0 })));
    let result = panic::catch_unwind(AssertUnwindSafe(f));
    let done = STATE.with(|s| s.replace(outer));
    let result = match result {
        Ok(v) => Ok(v),
        Err(payload) => match payload.downcast::<BudgetExceeded>() {
            Ok(e) => Err(*e),
            Err(other) => panic::resume_unwind(other),
        },
    };
    (result, done)
}

/// Charges `work` term products and a result of `size` terms to the running budget; past it, unwinds to
/// [`within`].
pub(crate) fn charge(work: u64, size: usize) {
    let over = STATE.with(|s| {
        let mut st = s.get()?;
        st.work = st.work.saturating_add(work);
        st.largest = st.largest.max(size);
        s.set(Some(st));
        if size > st.budget.max_terms {
            Some(format!("a polynomial of {size} terms (the limit is {})", st.budget.max_terms))
        } else if st.work > st.budget.max_work {
            Some(format!("{} term products (the limit is {})", st.work, st.budget.max_work))
        } else {
            None
        }
    });
    if let Some(what) = over {
        // the state stays set: `within` restores the outer one
        panic::resume_unwind(Box::new(BudgetExceeded { what }));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sym::{Name, TrigPoly};

    #[test]
    fn a_part_fails_alone_on_size_and_counts_its_work() {
        let sum = (1..=8).fold(TrigPoly::zero(), |acc, i| &acc + &TrigPoly::sym(Name::joint(i)));
        let outer = Budget { max_terms: 10, max_work: 1_000 };
        let (inner, rest) = within(outer, || (part(|| &sum * &sum), part(|| &sum + &sum).is_ok())).unwrap();
        assert!(inner.unwrap_err().what.contains("36 terms") && rest, "the part fails, the rest goes on");
        // work is shared: parts that together do more than the budget stop the whole
        let tight = Budget { max_terms: 1_000, max_work: 100 };
        let small = (1..=6).fold(TrigPoly::zero(), |acc, i| &acc + &TrigPoly::sym(Name::joint(i)));
        let five_parts = || {
            for _ in 0..5 {
                assert!(part(|| &small * &small).is_ok(), "each part alone is within the term limit");
            }
        };
        assert!(within(tight, five_parts).is_err(), "together they do more work than the budget");
        assert!(part(|| &sum * &sum).is_ok(), "unbudgeted outside `within`");
    }

    #[test]
    fn an_overrun_is_an_error_and_the_budget_is_restored() {
        let sum = (1..=8).fold(TrigPoly::zero(), |acc, i| &acc + &TrigPoly::sym(Name::joint(i)));
        let tiny = Budget { max_terms: 10, max_work: 10_000 };
        let e = within(tiny, || &sum * &sum).unwrap_err();
        assert!(e.what.contains("36 terms"), "{e}");
        let work = Budget { max_terms: 1000, max_work: 100 };
        assert!(within(work, || &(&sum * &sum) * &sum).unwrap_err().what.contains("term products"));
        // nothing is counted outside, and an inner budget does not leak into the outer one
        let _ = &sum * &sum;
        let nested = within(Budget::DEFAULT, || within(tiny, || &sum * &sum).is_err());
        assert_eq!(nested, Ok(true));
    }

    #[test]
    fn other_panics_pass_through() {
        let r = std::panic::catch_unwind(|| within(Budget::DEFAULT, || panic!("a bug")));
        assert!(r.is_err());
    }
}
