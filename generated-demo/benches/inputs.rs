//! Seeded inputs and the numeric reference robots shared by the groups.

use kingen::numeric::NumRobot;
use kingen::robot::{builtin, JointKind};
use kingen::sym::Name;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// How many configurations each benchmark cycles through (a power of two).
pub const COUNT: usize = 256;

/// The numeric robot of a built-in arm with the demo's values.
pub fn numeric(name: &str) -> NumRobot {
    let values: &[(&str, f64)] = match name {
        "puma560" => &[("a2", 0.4318), ("a3", 0.0203), ("d2", 0.15005), ("d4", 0.4318), ("d6", 0.05625)],
        "stanford" => &[("d2", 0.154), ("d6", 0.263)],
        "planar3r" => &[("L1", 0.5), ("L2", 0.4), ("L3", 0.25)],
        "scara" => &[("a1", 0.35), ("a2", 0.3), ("d1", 0.4), ("d4", 0.1)],
        "rrp" => &[("L1", 0.5), ("L2", 0.4), ("L3", 0.25)],
        "puma560-dyn" | "ur5" | "panda" => &[],
        other => panic!("no values for {other}"),
    };
    builtin(name).unwrap().numeric(&|n: Name| values.iter().find(|(k, _)| *k == n.as_str()).map(|(_, v)| *v)).unwrap()
}

/// `COUNT` seeded configurations.
pub fn configurations<const N: usize>(robot: &NumRobot, seed: u64) -> Vec<[f64; N]> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    (0..COUNT)
        .map(|_| {
            std::array::from_fn(|i| match robot.joints[i].kind {
                JointKind::Revolute => rng.gen_range(-3.1..3.1),
                JointKind::Prismatic => rng.gen_range(-0.5..0.5),
            })
        })
        .collect()
}
