//! The operation counts of the PUMA 560's generated programs (issue 23's targets: `fk` <= 70, `jacobian` <= 60,
//! `inverse_dynamics` <= 330, mul + add + neg, trig apart; the rigid arm's held at what it reached), and the
//! programs' values against the numeric path on 10,000 random configurations:
//! the cheaper programs (shared pairs of factors, regrouped constants, signs taken out, a rotation column as a
//! cross product) compute the same thing.

use kingen::emit::module::kernels;
use kingen::numeric::{fk, fk_all, jacobian, JacobianFrame};
use kingen::robot::builtin;
use kingen::sym::Name;
use rand::{Rng, SeedableRng};

/// The cost of each named program as `kingen rust puma560-dyn --what ...` states it in the doc comments:
/// mul + add + neg.
fn costs(names: &[&str], extra: &[&str]) -> Vec<usize> {
    let what = names.join(",");
    let mut args = vec!["rust", "puma560-dyn", "--what", &what];
    args.extend(extra);
    let (code, out, err) = kingen_tests::run_kingen(&args);
    assert_eq!(code, Some(0), "{err}");
    out.lines()
        .filter_map(|l| l.trim().strip_prefix("/// Cost: "))
        .map(|l| {
            let count = |what: &str| {
                l.split(", ").find_map(|part| part.strip_suffix(what)?.trim().parse::<usize>().ok()).unwrap_or(0)
            };
            count(" mul")
                + count(" add")
                + count(" neg")
                + count(" neg; straight-line code.")
                + count(" add; straight-line code.")
        })
        .collect()
}

#[test]
fn the_puma_programs_meet_their_operation_targets() {
    let [fk, jacobian, id] = costs(&["fk", "jacobian", "inverse_dynamics"], &[])[..] else { panic!("three kernels") };
    assert!(fk <= 70, "fk costs {fk} operations");
    assert!(jacobian <= 60, "jacobian costs {jacobian} operations");
    // with the drives (the rotors' inertia and the viscous and Coulomb friction): 447 before the grouping, 379
    // after it, 366 with the wrist flange written in its frame at q6 = 0, 341 with the Coulomb torque chosen
    // (`select`), the negations folded and the turned pairs' squares summed, 329 with the recursion in units of
    // the PUMA's repeated length (a2 = d4) and the temporaries written out where their terms cancel
    assert!(id <= 330, "inverse_dynamics costs {id} operations");
    // the rigid arm: 403 about the centres of mass, 335 in Khalil and Kleinfinger's form, 322 with the flange, 315
    // with the negations and the turned pairs, 304 now; this holds what was gained
    let [rigid] = costs(&["inverse_dynamics"], &["--rigid"])[..] else { panic!("one kernel") };
    assert!(rigid <= 304, "the rigid arm's inverse_dynamics costs {rigid} operations");
}

#[test]
fn the_inverse_dynamics_program_agrees_with_the_numeric_newton_euler() {
    let rigid = kingen::robot::LoadOptions { rigid: true, ..Default::default() };
    for (robot, seed) in
        [(builtin("puma560-dyn").unwrap(), 330), (kingen::robot::load_with("puma560-dyn", &rigid).unwrap(), 331)]
    {
        agrees_with_the_rnea(&robot, seed);
    }
}

fn agrees_with_the_rnea(robot: &kingen::robot::Robot, seed: u64) {
    let num = robot.numeric(&|_| None).unwrap();
    let ks = kernels(robot, &["inverse_dynamics"]).unwrap();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    for _ in 0..10_000 {
        let mut draw = || -> Vec<f64> { (0..6).map(|_| rng.gen_range(-3.1..3.1)).collect() };
        let (q, qd, qdd) = (draw(), draw(), draw());
        let value = |n: Name| {
            let s = n.as_str();
            let (v, i) = if let Some(i) = s.strip_prefix("qdd") {
                (&qdd, i)
            } else if let Some(i) = s.strip_prefix("qd") {
                (&qd, i)
            } else {
                (&q, s.strip_prefix('q')?)
            };
            i.parse::<usize>().ok().map(|i| v[i - 1])
        };
        let want = kingen::numeric::rnea(&num, &q, &qd, &qdd);
        let got = ks[0].program.eval(&value).unwrap();
        for i in 0..6 {
            let scale = 1.0 + want[i].abs();
            assert!((got[i] - want[i]).abs() < 1e-11 * scale, "tau{} at q {q:?} qd {qd:?} qdd {qdd:?}", i + 1);
        }
    }
}

#[test]
fn the_cheaper_programs_agree_with_the_numeric_path() {
    let robot = builtin("puma560-dyn").unwrap();
    let num = robot.numeric(&|_| None).unwrap();
    let ks = kernels(&robot, &["fk", "fk_all", "jacobian"]).unwrap();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(23);
    for _ in 0..10_000 {
        let q: Vec<f64> = (0..6).map(|_| rng.gen_range(-3.1..3.1)).collect();
        let value = |n: Name| n.as_str().strip_prefix('q').and_then(|i| i.parse::<usize>().ok()).map(|i| q[i - 1]);
        let t = fk(&num, &q);
        let fk = ks[0].program.eval(&value).unwrap();
        for i in 0..4 {
            for j in 0..4 {
                assert!((fk[4 * i + j] - t[(i, j)]).abs() < 1e-12, "fk[{i}][{j}] at {q:?}");
            }
        }
        let frames = fk_all(&num, &q);
        let all = ks[1].program.eval(&value).unwrap();
        for (k, f) in frames.iter().enumerate() {
            for i in 0..4 {
                for j in 0..4 {
                    assert!((all[16 * k + 4 * i + j] - f[(i, j)]).abs() < 1e-12, "frame {k} [{i}][{j}] at {q:?}");
                }
            }
        }
        let jn = jacobian(&num, &q, JacobianFrame::Base);
        let j = ks[2].program.eval(&value).unwrap();
        for r in 0..6 {
            for c in 0..6 {
                assert!((j[6 * r + c] - jn[(r, c)]).abs() < 1e-12, "J[{r}][{c}] at {q:?}");
            }
        }
    }
}
