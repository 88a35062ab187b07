//! Truth values in a straight-line program: which bindings the generated Rust can write as `bool`s.
//!
//! The programs compute a condition as a number, 1 or 0 (`Ge`, `Gt`), and a conjunction as a product of
//! them, so that every emitter and the evaluator read them alike. In Rust an IK branch's validity then reads
//! `let t4 = t1 >= -1e-12;` and `let valid = t4 & (t9 <= 1e-9 * (r13.abs() + 1.0));` instead of
//! `(one_if(..) * one_if(..)) >= 0.5`. `&` on `bool`s has no branch, as the product had none.

use crate::sym::{Expr, Func, Program};

/// `e` is a truth value given which bindings are (`truth`): a comparison, a product of truth values, 0 or 1.
pub(super) fn is_truth(e: &Expr, truth: &[bool]) -> bool {
    match e {
        Expr::Call(Func::Ge | Func::Gt, _) => true,
        Expr::Var(i) => truth.get(*i).copied().unwrap_or(false),
        Expr::Mul(fs) => fs.iter().all(|f| is_truth(f, truth)),
        Expr::Num(q) => q.is_zero() || q.is_one(),
        _ => false,
    }
}

/// Which bindings are truth values read only as truth values: by a flag output (the last `flags` outputs) or as
/// a factor of another such binding. Constant bindings (folded to numbers) are not.
pub(super) fn truth_bindings(prog: &Program, constant: &[bool], flags: usize) -> Vec<bool> {
    let n = prog.lets.len();
    let mut truth = vec![false; n];
    for i in 0..n {
        truth[i] = !constant[i] && !matches!(prog.lets[i], Expr::Num(_)) && is_truth(&prog.lets[i], &truth);
    }
    let first_flag = prog.outputs.len().saturating_sub(flags);
    loop {
        // a binding read as a number anywhere is a number
        let mut as_number = vec![false; n];
        for (i, l) in prog.lets.iter().enumerate() {
            mark(l, truth[i], &mut as_number);
        }
        for (k, o) in prog.outputs.iter().enumerate() {
            mark(&o.expr, k >= first_flag && is_truth(&o.expr, &truth), &mut as_number);
        }
        let mut changed = false;
        for i in 0..n {
            if truth[i] && (as_number[i] || !is_truth(&prog.lets[i], &truth)) {
                truth[i] = false;
                changed = true;
            }
        }
        if !changed {
            return truth;
        }
    }
}

/// Marks the bindings `e` reads as numbers; `as_truth` when `e` itself is read as a truth value.
fn mark(e: &Expr, as_truth: bool, as_number: &mut [bool]) {
    match e {
        Expr::Var(i) if !as_truth => as_number[*i] = true,
        Expr::Var(_) => {}
        Expr::Mul(fs) if as_truth => fs.iter().for_each(|f| mark(f, true, as_number)),
        // a choice reads its flag as a truth value and its arms as numbers
        Expr::Call(Func::Select, args) => {
            mark(&args[0], true, as_number);
            args[1..].iter().for_each(|a| mark(a, false, as_number));
        }
        _ => e.children().into_iter().for_each(|c| mark(c, false, as_number)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sym::{Name, Output};

    #[test]
    fn a_comparison_read_as_a_number_stays_a_number() {
        let (x, y) = (Expr::Sym(Name::new("x").unwrap()), Expr::Sym(Name::new("y").unwrap()));
        let ge = |a: &Expr, b: i64| Expr::Call(Func::Ge, vec![a.clone(), Expr::int(b)]);
        let prog = Program {
            inputs: Vec::new(),
            lets: vec![
                ge(&x, 0),                                // t0: a factor of t1, and added to x in t3
                Expr::Mul(vec![Expr::Var(0), ge(&y, 0)]), // t1: a flag, but t0 is a number
                ge(&y, 1),                                // t2: read only by a flag
                Expr::Add(vec![Expr::Var(0), x.clone()]), // t3: a value
                Expr::Mul(vec![Expr::Var(2), ge(&x, 1)]), // t4: a flag of truth values
            ],
            outputs: vec![
                Output { name: "value".into(), expr: Expr::Var(3) },
                Output { name: "valid0".into(), expr: Expr::Var(1) },
                Output { name: "valid1".into(), expr: Expr::Var(4) },
            ],
        };
        let truth = truth_bindings(&prog, &[false; 5], 2);
        assert_eq!(truth, [false, false, true, false, true]);
        // the same bindings read by a value output instead of a flag are numbers
        assert_eq!(truth_bindings(&prog, &[false; 5], 0), [false; 5]);
    }
}
