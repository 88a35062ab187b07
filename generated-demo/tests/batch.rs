//! Every batch function equals its scalar function lane by lane, to the bit, on 10,000 seeded inputs, for every
//! demo arm and every function it has (`f_batch::<L>`; the PUMA's main functions at L = 4, 8 and 16, the others
//! at L = 4); and the slice functions `f_many` equal the scalar functions on 10,003 inputs (a last block that is
//! not full). Bit-identical is what is promised: the batch functions run the scalar programs' operations in the
//! same order, lane by lane (no fused multiply-add, no reassociation). NaN results, were any produced, compare
//! equal to each other whatever their payload.

use generated_demo::{
    panda, planar3r, puma560, puma560_dyn, puma560_f32, puma560_std_trig, rrp, scara, sensor_head, stanford, ur5,
};
use generated_demo_no_std as no_std;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

const SAMPLES: usize = 10_000;

/// A value whose scalars are listed in row-major order, as bit patterns (NaN as one pattern).
trait Flat {
    fn flat(&self, out: &mut Vec<u64>);
}

impl Flat for f64 {
    fn flat(&self, out: &mut Vec<u64>) {
        out.push(if self.is_nan() { u64::MAX } else { self.to_bits() });
    }
}

impl Flat for f32 {
    fn flat(&self, out: &mut Vec<u64>) {
        out.push(if self.is_nan() { u64::MAX } else { u64::from(self.to_bits()) });
    }
}

impl Flat for bool {
    fn flat(&self, out: &mut Vec<u64>) {
        out.push(u64::from(*self));
    }
}

impl<T: Flat, const N: usize> Flat for [T; N] {
    fn flat(&self, out: &mut Vec<u64>) {
        self.iter().for_each(|x| x.flat(out));
    }
}

impl<A: Flat, B: Flat> Flat for (A, B) {
    fn flat(&self, out: &mut Vec<u64>) {
        self.0.flat(out);
        self.1.flat(out);
    }
}

fn flat(x: &impl Flat) -> Vec<u64> {
    let mut v = Vec::new();
    x.flat(&mut v);
    v
}

/// Arguments of `L` configurations as the batch functions take them: the lane the innermost index.
trait Soa<const L: usize>: Sized + Copy {
    type Out;
    fn soa(xs: &[Self; L]) -> Self::Out;
}

impl<const L: usize> Soa<L> for f64 {
    type Out = [f64; L];
    fn soa(xs: &[f64; L]) -> [f64; L] {
        *xs
    }
}

impl<const L: usize> Soa<L> for f32 {
    type Out = [f32; L];
    fn soa(xs: &[f32; L]) -> [f32; L] {
        *xs
    }
}

impl<const L: usize, const N: usize, T: Soa<L>> Soa<L> for [T; N] {
    type Out = [T::Out; N];
    fn soa(xs: &[[T; N]; L]) -> [T::Out; N] {
        std::array::from_fn(|i| T::soa(&std::array::from_fn(|l| xs[l][i])))
    }
}

impl<const L: usize, A: Soa<L>> Soa<L> for (A,) {
    type Out = (A::Out,);
    fn soa(xs: &[(A,); L]) -> (A::Out,) {
        (A::soa(&std::array::from_fn(|l| xs[l].0)),)
    }
}

impl<const L: usize, A: Soa<L>, B: Soa<L>> Soa<L> for (A, B) {
    type Out = (A::Out, B::Out);
    fn soa(xs: &[(A, B); L]) -> (A::Out, B::Out) {
        (A::soa(&std::array::from_fn(|l| xs[l].0)), B::soa(&std::array::from_fn(|l| xs[l].1)))
    }
}

impl<const L: usize, A: Soa<L>, B: Soa<L>, C: Soa<L>> Soa<L> for (A, B, C) {
    type Out = (A::Out, B::Out, C::Out);
    fn soa(xs: &[(A, B, C); L]) -> (A::Out, B::Out, C::Out) {
        (
            A::soa(&std::array::from_fn(|l| xs[l].0)),
            B::soa(&std::array::from_fn(|l| xs[l].1)),
            C::soa(&std::array::from_fn(|l| xs[l].2)),
        )
    }
}

/// `batch` on blocks of `L` inputs from `gen` equals `scalar` on each, bit for bit, `SAMPLES` inputs in all.
fn check<const L: usize, A: Soa<L>, O: Flat, B: Flat>(
    what: &str,
    seed: u64,
    mut gen: impl FnMut(&mut ChaCha8Rng) -> A,
    scalar: impl Fn(&A) -> O,
    batch: impl Fn(&A::Out) -> B,
) {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    for _ in 0..SAMPLES.div_ceil(L) {
        let inputs: [A; L] = std::array::from_fn(|_| gen(&mut rng));
        let got = flat(&batch(&A::soa(&inputs)));
        for (l, a) in inputs.iter().enumerate() {
            let want = flat(&scalar(a));
            assert_eq!(got.len(), want.len() * L, "{what}: shapes");
            for (k, w) in want.iter().enumerate() {
                assert_eq!(
                    got[k * L + l],
                    *w,
                    "{what}::<{L}>: element {k} of lane {l} differs from the scalar function"
                );
            }
        }
    }
}

fn angles<const N: usize>(rng: &mut ChaCha8Rng) -> [f64; N] {
    std::array::from_fn(|_| rng.gen_range(-std::f64::consts::PI..std::f64::consts::PI))
}

fn rates<const N: usize>(rng: &mut ChaCha8Rng) -> [f64; N] {
    std::array::from_fn(|_| rng.gen_range(-2.0..2.0))
}

/// Joint values of an arm whose joint `prismatic` (0-based) slides: that one in [-0.5, 0.5].
fn joints<const N: usize>(rng: &mut ChaCha8Rng, prismatic: Option<usize>) -> [f64; N] {
    let mut q = angles::<N>(rng);
    if let Some(i) = prismatic {
        q[i] = rng.gen_range(-0.5..0.5);
    }
    q
}

fn f32s<const N: usize>(q: [f64; N]) -> [f32; N] {
    q.map(|x| x as f32)
}

/// A function of the joint values alone (fk, fk_all, jacobian, mass_matrix, gravity, ...) at `L` lanes; `$p` the
/// `Params` where the arm takes them.
macro_rules! one {
    ($m:ident, $l:literal, $seed:expr, $prismatic:expr, $f:ident, $fb:ident $(, $p:expr)?) => {{
        const N: usize = $m::DOF;
        check::<$l, _, _, _>(
            concat!(stringify!($m), "::", stringify!($f)),
            $seed,
            |rng: &mut ChaCha8Rng| (joints::<N>(rng, $prismatic),),
            |(q,)| $m::$f(q $(, $p)?),
            |(q,)| $m::$fb(q $(, $p)?),
        );
    }};
}

/// `ik_batch` against `ik` on the poses of random configurations (and a pose's last row as given).
macro_rules! ik {
    ($m:ident, $l:literal, $seed:expr, $prismatic:expr $(, $p:expr)?) => {{
        const N: usize = $m::DOF;
        check::<$l, _, _, _>(
            concat!(stringify!($m), "::ik"),
            $seed,
            |rng: &mut ChaCha8Rng| ($m::fk(&joints::<N>(rng, $prismatic) $(, $p)?),),
            |(pose,)| $m::ik(pose $(, $p)?),
            |(pose,)| $m::ik_batch(pose $(, $p)?),
        );
    }};
}

/// The functions of `q` and `qd`: `jacobian_dot_qd`, `coriolis`.
macro_rules! two {
    ($m:ident, $l:literal, $seed:expr, $f:ident, $fb:ident $(, $p:expr)?) => {{
        const N: usize = $m::DOF;
        check::<$l, _, _, _>(
            concat!(stringify!($m), "::", stringify!($f)),
            $seed,
            |rng: &mut ChaCha8Rng| (angles::<N>(rng), rates::<N>(rng)),
            |(q, qd)| $m::$f(q, qd $(, $p)?),
            |(q, qd)| $m::$fb(q, qd $(, $p)?),
        );
    }};
}

/// The functions of `q`, `qd` and a third: `inverse_dynamics(q, qd, qdd)`, `forward_dynamics(q, qd, tau)`, ...
macro_rules! three {
    ($m:ident, $l:literal, $seed:expr, $f:ident, $fb:ident) => {{
        const N: usize = $m::DOF;
        check::<$l, _, _, _>(
            concat!(stringify!($m), "::", stringify!($f)),
            $seed,
            |rng: &mut ChaCha8Rng| (angles::<N>(rng), rates::<N>(rng), rates::<N>(rng)),
            |(q, qd, x)| $m::$f(q, qd, x),
            |(q, qd, x)| $m::$fb(q, qd, x),
        );
    }};
}

#[test]
fn puma560_batch_equals_scalar_at_4_8_16_lanes() {
    one!(puma560, 4, 1, None, fk, fk_batch);
    one!(puma560, 4, 11, None, fk_all, fk_all_batch);
    one!(puma560, 4, 12, None, jacobian, jacobian_batch);
    one!(puma560, 8, 2, None, fk, fk_batch);
    one!(puma560, 8, 21, None, jacobian, jacobian_batch);
    one!(puma560, 16, 3, None, fk, fk_batch);
    one!(puma560, 16, 31, None, jacobian, jacobian_batch);
    two!(puma560, 4, 4, jacobian_dot_qd, jacobian_dot_qd_batch);
    ik!(puma560, 4, 5, None);
    ik!(puma560, 8, 6, None);
    ik!(puma560, 16, 7, None);
}

/// Runs `f` on a thread with a main thread's 8 MiB of stack. This test profile does not optimise (the
/// workspace's `Cargo.toml` says why), and unoptimised, every temporary of a big kernel has its own stack slot:
/// the PUMA's dynamics batch kernels need more than a test thread's 2 MiB.
fn with_main_thread_stack(f: impl FnOnce() + Send) {
    std::thread::scope(|s| {
        let worker = std::thread::Builder::new().stack_size(8 << 20).spawn_scoped(s, f);
        if let Err(panic) = worker.expect("a thread").join() {
            std::panic::resume_unwind(panic);
        }
    });
}

#[test]
fn puma560_dynamics_batch_equals_scalar() {
    with_main_thread_stack(puma560_dynamics);
}

fn puma560_dynamics() {
    one!(puma560_dyn, 4, 11, None, fk, fk_batch);
    one!(puma560_dyn, 4, 111, None, fk_all, fk_all_batch);
    one!(puma560_dyn, 4, 112, None, jacobian, jacobian_batch);
    one!(puma560_dyn, 4, 113, None, mass_matrix, mass_matrix_batch);
    one!(puma560_dyn, 4, 114, None, mass_matrix_inverse, mass_matrix_inverse_batch);
    one!(puma560_dyn, 4, 115, None, gravity, gravity_batch);
    two!(puma560_dyn, 4, 12, jacobian_dot_qd, jacobian_dot_qd_batch);
    two!(puma560_dyn, 4, 13, coriolis, coriolis_batch);
    check::<4, _, _, _>(
        "puma560_dyn::friction",
        14,
        |rng: &mut ChaCha8Rng| (rates::<6>(rng),),
        |(qd,)| puma560_dyn::friction(qd),
        |(qd,)| puma560_dyn::friction_batch(qd),
    );
    three!(puma560_dyn, 4, 15, inverse_dynamics, inverse_dynamics_batch);
    three!(puma560_dyn, 8, 16, inverse_dynamics, inverse_dynamics_batch);
    three!(puma560_dyn, 16, 17, inverse_dynamics, inverse_dynamics_batch);
    three!(puma560_dyn, 4, 18, forward_dynamics, forward_dynamics_batch);
    three!(puma560_dyn, 4, 19, inverse_dynamics_derivatives, inverse_dynamics_derivatives_batch);
    three!(puma560_dyn, 4, 20, forward_dynamics_derivatives, forward_dynamics_derivatives_batch);
    ik!(puma560_dyn, 4, 21, None);
}

#[test]
fn the_other_arms_batch_equals_scalar() {
    one!(puma560_std_trig, 4, 31, None, fk, fk_batch);
    one!(puma560_std_trig, 4, 311, None, jacobian, jacobian_batch);
    ik!(puma560_std_trig, 4, 32, None);
    one!(ur5, 4, 33, None, fk, fk_batch);
    one!(ur5, 4, 331, None, fk_all, fk_all_batch);
    one!(ur5, 4, 332, None, jacobian, jacobian_batch);
    ik!(ur5, 4, 34, None);
    one!(stanford, 4, 35, Some(2), fk, fk_batch);
    one!(stanford, 4, 351, Some(2), fk_all, fk_all_batch);
    one!(stanford, 4, 352, Some(2), jacobian, jacobian_batch);
    two!(stanford, 4, 36, jacobian_dot_qd, jacobian_dot_qd_batch);
    ik!(stanford, 4, 37, Some(2));
    one!(planar3r, 4, 38, None, fk, fk_batch);
    one!(planar3r, 4, 381, None, fk_all, fk_all_batch);
    one!(planar3r, 4, 382, None, jacobian, jacobian_batch);
    one!(planar3r, 4, 383, None, mass_matrix, mass_matrix_batch);
    one!(planar3r, 4, 384, None, gravity, gravity_batch);
    two!(planar3r, 4, 39, jacobian_dot_qd, jacobian_dot_qd_batch);
    two!(planar3r, 4, 40, coriolis, coriolis_batch);
    three!(planar3r, 4, 41, inverse_dynamics, inverse_dynamics_batch);
    ik!(planar3r, 4, 42, None);
    one!(scara, 4, 43, Some(2), fk, fk_batch);
    one!(scara, 4, 431, Some(2), fk_all, fk_all_batch);
    one!(scara, 4, 432, Some(2), jacobian, jacobian_batch);
    two!(scara, 4, 44, jacobian_dot_qd, jacobian_dot_qd_batch);
    ik!(scara, 4, 45, Some(2));
    let p = rrp::Params { L1: 0.5, L2: 0.4, L3: 0.25 };
    one!(rrp, 4, 46, Some(2), fk, fk_batch, &p);
    one!(rrp, 4, 461, Some(2), fk_all, fk_all_batch, &p);
    one!(rrp, 4, 462, Some(2), jacobian, jacobian_batch, &p);
    two!(rrp, 4, 47, jacobian_dot_qd, jacobian_dot_qd_batch, &p);
    ik!(rrp, 4, 48, Some(2), &p);
    let p = sensor_head::Params { a1: 0.1, l: 0.3, c: 0.05 };
    one!(sensor_head, 4, 49, None, fk, fk_batch, &p);
    one!(sensor_head, 4, 491, None, fk_all, fk_all_batch, &p);
    one!(sensor_head, 4, 492, None, jacobian, jacobian_batch, &p);
    // panda: `ik` holds q7 at the value given, one per lane
    check::<4, _, _, _>(
        "panda::fk",
        50,
        |rng: &mut ChaCha8Rng| (angles::<7>(rng),),
        |(q,)| panda::fk(q),
        |(q,)| panda::fk_batch(q),
    );
    check::<4, _, _, _>(
        "panda::ik",
        51,
        |rng: &mut ChaCha8Rng| {
            let q = angles::<7>(rng);
            (panda::fk(&q), q[6])
        },
        |(pose, q7)| panda::ik(pose, *q7),
        |(pose, q7)| panda::ik_batch(pose, *q7),
    );
}

#[test]
fn f32_and_no_std_batch_equal_scalar() {
    let gen = |rng: &mut ChaCha8Rng| (f32s(angles::<6>(rng)),);
    check::<8, _, _, _>("puma560_f32::fk", 61, gen, |(q,)| puma560_f32::fk(q), |(q,)| puma560_f32::fk_batch(q));
    check::<8, _, _, _>(
        "puma560_f32::jacobian",
        62,
        gen,
        |(q,)| puma560_f32::jacobian(q),
        |(q,)| puma560_f32::jacobian_batch(q),
    );
    check::<8, _, _, _>(
        "puma560_f32::fk_all",
        63,
        gen,
        |(q,)| puma560_f32::fk_all(q),
        |(q,)| puma560_f32::fk_all_batch(q),
    );
    check::<8, _, _, _>(
        "puma560_f32::ik",
        64,
        |rng: &mut ChaCha8Rng| (puma560_f32::fk(&f32s(angles::<6>(rng))),),
        |(pose,)| puma560_f32::ik(pose),
        |(pose,)| puma560_f32::ik_batch(pose),
    );
    check::<4, _, _, _>(
        "no_std::puma560::fk",
        65,
        |rng: &mut ChaCha8Rng| (angles::<6>(rng),),
        |(q,)| no_std::puma560::fk(q),
        |(q,)| no_std::puma560::fk_batch(q),
    );
    check::<4, _, _, _>(
        "no_std::puma560::ik",
        66,
        |rng: &mut ChaCha8Rng| (no_std::puma560::fk(&angles::<6>(rng)),),
        |(pose,)| no_std::puma560::ik(pose),
        |(pose,)| no_std::puma560::ik_batch(pose),
    );
    check::<8, _, _, _>(
        "no_std::puma560_libm_f32::fk",
        67,
        gen,
        |(q,)| no_std::puma560_libm_f32::fk(q),
        |(q,)| no_std::puma560_libm_f32::fk_batch(q),
    );
}

/// `f_many` equals `f` on every configuration, the last block of 10,003 not full.
#[test]
fn slices_equal_scalar() {
    const COUNT: usize = SAMPLES + 3;
    let mut rng = ChaCha8Rng::seed_from_u64(71);
    let qs: Vec<[f64; 6]> = (0..COUNT).map(|_| angles::<6>(&mut rng)).collect();
    let qds: Vec<[f64; 6]> = (0..COUNT).map(|_| rates::<6>(&mut rng)).collect();
    let qdds: Vec<[f64; 6]> = (0..COUNT).map(|_| rates::<6>(&mut rng)).collect();
    let mut poses = vec![[[0.0; 4]; 4]; COUNT];
    puma560::fk_many(&qs, &mut poses);
    for (q, t) in qs.iter().zip(&poses) {
        assert_eq!(flat(t), flat(&puma560::fk(q)), "fk_many at {q:?}");
    }
    let mut jacobians = vec![[[0.0; 6]; 6]; COUNT];
    puma560::jacobian_many(&qs, &mut jacobians);
    for (q, j) in qs.iter().zip(&jacobians) {
        assert_eq!(flat(j), flat(&puma560::jacobian(q)), "jacobian_many at {q:?}");
    }
    let mut sols = vec![([[0.0; 6]; 8], [false; 8]); COUNT];
    puma560::ik_many(&poses, &mut sols);
    for (t, s) in poses.iter().zip(&sols) {
        assert_eq!(flat(s), flat(&puma560::ik(t)), "ik_many at {t:?}");
    }
    let mut taus = vec![[0.0; 6]; COUNT];
    puma560_dyn::inverse_dynamics_many(&qs, &qds, &qdds, &mut taus);
    for (((q, qd), qdd), tau) in qs.iter().zip(&qds).zip(&qdds).zip(&taus) {
        assert_eq!(flat(tau), flat(&puma560_dyn::inverse_dynamics(q, qd, qdd)), "inverse_dynamics_many at {q:?}");
    }
    let p = rrp::Params { L1: 0.5, L2: 0.4, L3: 0.25 };
    let short: Vec<[f64; 3]> = qs[..5].iter().map(|q| [q[0], q[1], q[2] / 6.0]).collect();
    let mut out = vec![[[0.0; 4]; 4]; 5];
    rrp::fk_many(&short, &p, &mut out);
    for (q, t) in short.iter().zip(&out) {
        assert_eq!(flat(t), flat(&rrp::fk(q, &p)), "rrp::fk_many at {q:?}");
    }
    rrp::fk_many(&[], &p, &mut []);
}

#[test]
#[should_panic(expected = "the same length")]
fn slices_of_different_lengths_are_refused() {
    let mut out = vec![[[0.0; 4]; 4]; 2];
    puma560::fk_many(&[[0.0; 6]; 3], &mut out);
}
