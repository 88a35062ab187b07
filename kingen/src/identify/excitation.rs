//! An exciting trajectory for identification: a finite Fourier series per joint (Swevers, Ganseman, Tükel, De
//! Schutter and Van Brussel, "Optimal robot excitation and identification", IEEE Trans. Robotics and Automation
//! 13(5), 1997),
//!
//! `q_i(t) = q0_i + sum_k (a_ik / (w k)) sin(w k t) - (b_ik / (w k)) cos(w k t)`, `w = 2 pi / period`,
//!
//! periodic, so that measurements can be averaged over periods, with rates and accelerations in closed form. The
//! coefficients are chosen to lower the condition number of the base regressor stacked over one period, by a
//! seeded random search: each step perturbs every coefficient, keeps the result when the condition number falls,
//! and narrows the step after a run of failures. Simple and reproducible, not a global optimum.

use super::least_squares::{stack, Sample};
use crate::sym::{Name, Program};
use std::f64::consts::PI;

/// The settings of the search.
#[derive(Clone, Debug)]
pub struct ExcitationOptions {
    /// Harmonics per joint.
    pub harmonics: usize,
    /// The period in seconds.
    pub period: f64,
    /// Samples over one period.
    pub samples: usize,
    /// The largest excursion `|q_i - q0_i|` in radians (or metres), kept by scaling a joint's coefficients.
    pub amplitude: f64,
    /// Steps of the search.
    pub iterations: usize,
    /// The seed of the search.
    pub seed: u64,
}

impl Default for ExcitationOptions {
    fn default() -> Self {
        ExcitationOptions { harmonics: 5, period: 10.0, samples: 100, amplitude: 1.0, iterations: 300, seed: 1 }
    }
}

/// A Fourier trajectory: `a[i][k]`, `b[i][k]` for joint `i`, harmonic `k + 1`, about `q0`.
#[derive(Clone, Debug, PartialEq)]
pub struct Trajectory {
    /// The centre of each joint's motion.
    pub q0: Vec<f64>,
    /// The sine coefficients of the rates.
    pub a: Vec<Vec<f64>>,
    /// The cosine coefficients of the rates.
    pub b: Vec<Vec<f64>>,
    /// The period in seconds.
    pub period: f64,
}

impl Trajectory {
    /// Positions, rates and accelerations at time `t`.
    #[must_use]
    pub fn at(&self, t: f64) -> Sample {
        let w = 2.0 * PI / self.period;
        let n = self.q0.len();
        let (mut q, mut qd, mut qdd) = (self.q0.clone(), vec![0.0; n], vec![0.0; n]);
        for i in 0..n {
            for (k, (a, b)) in self.a[i].iter().zip(&self.b[i]).enumerate() {
                let wk = w * (k + 1) as f64;
                let (s, c) = (wk * t).sin_cos();
                q[i] += a / wk * s - b / wk * c;
                qd[i] += a * c + b * s;
                qdd[i] += -a * wk * s + b * wk * c;
            }
        }
        Sample { q, qd, qdd, tau: vec![0.0; n] }
    }

    /// The samples over one period, evenly spaced.
    #[must_use]
    pub fn samples(&self, count: usize) -> Vec<Sample> {
        (0..count).map(|s| self.at(self.period * s as f64 / count as f64)).collect()
    }

    /// Scales each joint's coefficients so that its excursion bound `sum (|a| + |b|) / (w k)` is at most
    /// `amplitude`.
    fn clamp(&mut self, amplitude: f64) {
        let w = 2.0 * PI / self.period;
        for i in 0..self.q0.len() {
            let bound: f64 = self.a[i]
                .iter()
                .zip(&self.b[i])
                .enumerate()
                .map(|(k, (a, b))| (a.abs() + b.abs()) / (w * (k + 1) as f64))
                .sum();
            if bound > amplitude {
                let f = amplitude / bound;
                self.a[i].iter_mut().chain(self.b[i].iter_mut()).for_each(|x| *x *= f);
            }
        }
    }
}

/// The condition number of the base regressor `program` (`columns` columns) stacked over the trajectory's
/// samples; infinite when it is singular.
///
/// # Errors
/// A constant of the arm without a number.
pub fn condition_number(program: &Program, columns: usize, samples: &[Sample]) -> Result<f64, String> {
    let (w, _) = stack(program, columns, samples, &|_: Name| None)?;
    let sv = w.svd(false, false).singular_values;
    let (max, min) = (sv.max(), sv.min());
    Ok(if min > 0.0 { max / min } else { f64::INFINITY })
}

/// A small deterministic generator (SplitMix64), so the search needs no dependency and is the same everywhere.
struct SplitMix(u64);

impl SplitMix {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        // uniform in [-1, 1)
        (z >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }
}

/// The trajectory found, and the condition numbers of the first and of the final one.
///
/// # Errors
/// A constant of the arm without a number.
pub fn excite(
    program: &Program,
    columns: usize,
    dof: usize,
    options: &ExcitationOptions,
) -> Result<(Trajectory, f64, f64), String> {
    let mut rng = SplitMix(options.seed);
    let h = options.harmonics.max(1);
    let mut random = |scale: f64| (0..dof).map(|_| (0..h).map(|_| scale * rng.next()).collect()).collect();
    let mut best = Trajectory { q0: vec![0.0; dof], a: random(1.0), b: random(1.0), period: options.period.max(1e-3) };
    best.clamp(options.amplitude);
    let first = condition_number(program, columns, &best.samples(options.samples))?;
    let mut best_cond = first;
    let mut step = 0.5;
    let mut failures = 0;
    for _ in 0..options.iterations {
        let mut trial = best.clone();
        for row in trial.a.iter_mut().chain(trial.b.iter_mut()) {
            for x in row.iter_mut() {
                *x += step * rng.next();
            }
        }
        trial.clamp(options.amplitude);
        let c = condition_number(program, columns, &trial.samples(options.samples))?;
        if c < best_cond {
            (best, best_cond, failures) = (trial, c, 0);
        } else {
            failures += 1;
            if failures == 20 {
                (step, failures) = (step * 0.5, 0);
            }
        }
    }
    Ok((best, first, best_cond))
}
