//! Property tests of the algebra: every transformation keeps the value.
//!
//! Random expressions in symbols and trig functions of angle sums are evaluated at random points before and
//! after the canonical form, compaction and factoring, and common-subexpression elimination; derivatives agree
//! with central finite differences; printing then parsing gives back the same canonical form exactly.

use kingen::emit::text;
use kingen::sym::{parse, present, Angle, Expr, Name, Program};
use proptest::prelude::*;

const ANGLES: [&str; 3] = ["q1", "q2", "q3"];
const SYMBOLS: [&str; 5] = ["q1", "q2", "a", "b", "d4"];

fn leaf() -> impl Strategy<Value = Expr> {
    prop_oneof![
        (-3i64..4).prop_map(Expr::int),
        (0..SYMBOLS.len()).prop_map(|i| Expr::sym(SYMBOLS[i])),
        (prop::collection::vec((0..ANGLES.len(), -2i64..3), 1..3), any::<bool>()).prop_map(|(terms, cos)| {
            let a = Angle::from_terms(terms.into_iter().map(|(i, k)| (Name::new(ANGLES[i]).unwrap(), k)).collect());
            let a = if a.terms().is_empty() { Angle::single(Name::joint(1)) } else { a };
            if cos {
                Expr::Cos(a)
            } else {
                Expr::Sin(a)
            }
        }),
    ]
}

fn expr() -> impl Strategy<Value = Expr> {
    leaf().prop_recursive(4, 24, 3, |inner| {
        prop_oneof![
            prop::collection::vec(inner.clone(), 2..4).prop_map(Expr::add),
            prop::collection::vec(inner.clone(), 2..3).prop_map(Expr::mul),
            inner.clone().prop_map(Expr::neg),
            (inner, 2i32..3).prop_map(|(b, e)| Expr::pow(b, e)),
        ]
    })
}

fn point() -> impl Strategy<Value = Vec<f64>> {
    prop::collection::vec(-2.0f64..2.0, SYMBOLS.len() + ANGLES.len())
}

fn values(p: &[f64]) -> impl Fn(Name) -> Option<f64> + '_ {
    move |n: Name| {
        let all = ["q1", "q2", "a", "b", "d4", "q3"];
        all.iter().position(|s| *s == n.as_str()).map(|i| p[i])
    }
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * (1.0 + a.abs().max(b.abs()))
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 300, ..ProptestConfig::default() })]

    #[test]
    fn every_pass_keeps_the_value(e in expr(), p in point()) {
        let v = values(&p);
        let direct = e.eval(&v, &[]).unwrap();
        let canonical = e.to_trig().unwrap();
        prop_assert!(close(direct, canonical.eval(&v).unwrap()), "canonical form");
        let presented = present(&canonical);
        prop_assert!(close(direct, presented.eval(&v, &[]).unwrap()), "compaction + factoring: {}", text(&presented));
        let program = Program::build(vec![], vec![("y".into(), presented.clone()), ("z".into(), Expr::mul(vec![presented.clone(), Expr::int(2)]))]);
        let out = program.eval(&v).unwrap();
        prop_assert!(close(direct, out[0]) && close(2.0 * direct, out[1]), "straight-line program");
        // printing in the text notation and parsing back gives the same canonical form, exactly
        prop_assert_eq!(parse(&text(&presented)).unwrap().to_trig().unwrap(), canonical);
    }

    #[test]
    fn derivatives_agree_with_finite_differences(e in expr(), p in point(), which in 0..SYMBOLS.len()) {
        let name = Name::new(SYMBOLS[which]).unwrap();
        let d = e.to_trig().unwrap().diff(name);
        let h = 1e-5;
        let shifted = |delta: f64| {
            let mut q = p.clone();
            q[which] += delta;
            let y = e.eval(&values(&q), &[]).unwrap();
            y
        };
        let fd = (shifted(h) - shifted(-h)) / (2.0 * h);
        let exact = d.eval(&values(&p)).unwrap();
        prop_assert!((fd - exact).abs() <= 1e-5 * (1.0 + exact.abs()), "d/d{}: {} vs {}", name, exact, fd);
    }
}
