//! Seeded random chains of elementary motions for the tests of `kingen dh` and of every command on chains:
//! consecutive joint axes parallel, intersecting or skew by construction, revolute and prismatic joints, exact
//! geometry (rotations by multiples of pi/2) or decimal geometry (rotations by three-digit decimals).

use rand::Rng;

/// How a joint axis lies against the next one.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Gap {
    /// Same direction, somewhere else (or on the same line when the offsets come out zero).
    Parallel,
    /// Meeting in a point, at a right angle (or a decimal one).
    Intersecting,
    /// Neither.
    Skew,
}

/// What the generator may produce.
#[derive(Clone, Copy, Debug)]
pub struct ChainSpec {
    /// Number of joints.
    pub joints: usize,
    /// Rotations by multiples of pi/2 only (the axes at q = 0 are then rational constants).
    pub exact: bool,
    /// Allow zero lengths (coincident axes, links of length 0) and angles within 1e-9 of multiples of pi.
    pub degenerate: bool,
    /// Every joint prismatic.
    pub all_prismatic: bool,
}

const AXES: [char; 3] = ['x', 'y', 'z'];

fn length(rng: &mut impl Rng, spec: &ChainSpec) -> String {
    if spec.degenerate && rng.gen_bool(0.3) {
        return "0".into();
    }
    let v: i32 = rng.gen_range(5..=60) * if rng.gen_bool(0.3) { -1 } else { 1 };
    format!("{}", f64::from(v) / 100.0)
}

fn angle(rng: &mut impl Rng, spec: &ChainSpec) -> String {
    if spec.exact {
        return ["pi/2", "-pi/2", "pi"][rng.gen_range(0..3)].into();
    }
    if spec.degenerate && rng.gen_bool(0.3) {
        // within 1e-9 of a multiple of pi (the reader may read it as the multiple)
        let k = rng.gen_range(1..=2);
        return format!("{:.10}", f64::from(k) * std::f64::consts::PI + 1e-9);
    }
    let v: i32 = rng.gen_range(150..=1400) * if rng.gen_bool(0.4) { -1 } else { 1 };
    format!("{}", f64::from(v) / 1000.0)
}

/// A random chain and the gaps between its consecutive joint axes (`gaps[i]` is axes `i+1`, `i+2`).
pub fn random_chain(rng: &mut impl Rng, spec: &ChainSpec) -> (String, Vec<Gap>) {
    let mut out: Vec<String> = Vec::new();
    let mut gaps = Vec::new();
    // the base
    out.push(format!("Tz({})", length(rng, spec)));
    if rng.gen_bool(0.5) {
        out.push(format!("R{}({})", AXES[rng.gen_range(0..2)], angle(rng, spec)));
    }
    let mut ax = rng.gen_range(0..3);
    for j in 1..=spec.joints {
        let prismatic = spec.all_prismatic || rng.gen_bool(0.2);
        out.push(format!("{}{}(q{j})", if prismatic { 'T' } else { 'R' }, AXES[ax]));
        if j == spec.joints {
            break;
        }
        let gap = [Gap::Parallel, Gap::Intersecting, Gap::Skew][rng.gen_range(0..3)];
        gaps.push(gap);
        let b = (ax + rng.gen_range(1..3)) % 3; // another axis
        match gap {
            Gap::Parallel => {
                // translations only, and perhaps a turn about the axis itself
                out.push(format!("T{}({})", AXES[b], length(rng, spec)));
                if rng.gen_bool(0.5) {
                    out.push(format!("T{}({})", AXES[ax], length(rng, spec)));
                }
                if !spec.exact && rng.gen_bool(0.5) {
                    out.push(format!("R{}({})", AXES[ax], angle(rng, spec)));
                }
            }
            Gap::Intersecting => {
                // along the axis, then a turn about b: the next joint turns about b, through a point of this axis
                if rng.gen_bool(0.7) {
                    out.push(format!("T{}({})", AXES[ax], length(rng, spec)));
                }
                if !spec.exact && rng.gen_bool(0.5) {
                    out.push(format!("R{}({})", AXES[ax], angle(rng, spec)));
                }
                out.push(format!("R{}({})", AXES[b], angle(rng, spec)));
                ax = b;
            }
            Gap::Skew => {
                // off the axis along b, turned about b: the next joint about the turned axis
                out.push(format!("T{}({})", AXES[b], length(rng, spec)));
                if rng.gen_bool(0.5) {
                    out.push(format!("T{}({})", AXES[ax], length(rng, spec)));
                }
                let turn =
                    if spec.exact { ["pi/2", "-pi/2"][rng.gen_range(0..2)].to_string() } else { angle(rng, spec) };
                out.push(format!("R{}({turn})", AXES[b]));
            }
        }
    }
    // the tool
    out.push(format!("T{}({})", AXES[rng.gen_range(0..3)], length(rng, spec)));
    if rng.gen_bool(0.5) {
        out.push(format!("R{}({})", AXES[rng.gen_range(0..3)], angle(rng, spec)));
    }
    (out.join(" "), gaps)
}

/// A robot file holding `chain`.
#[must_use]
pub fn chain_file(name: &str, chain: &str) -> String {
    format!("name = \"{name}\"\nchain = \"{chain}\"\n")
}

/// The UR5 as a chain of elementary motions (Universal Robots' dimensions).
pub const UR5: &str = "Tz(0.089159) Rz(q1) Rx(pi/2) Rz(q2) Tx(-0.425) Rz(q3) Tx(-0.39225) Rz(q4) Tz(0.10915) \
                       Rx(pi/2) Rz(q5) Tz(0.09465) Rx(-pi/2) Rz(q6) Tz(0.0823)";
