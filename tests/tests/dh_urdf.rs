//! `kingen dh` on real URDFs: the table found reproduces the URDF's forward kinematics (the algebra's equality
//! where the geometry is exact), in both conventions, and the UR5's is Universal Robots' published table up to
//! the usual sign choices.

use kingen::kinematics::{dh_fit, forward_kinematics};
use kingen::robot::{load_with, Convention, LoadOptions, Robot};
use kingen_tests::run_kingen;

fn urdf(name: &str, tip: &str) -> Robot {
    let path = format!("{}/data/{name}", env!("CARGO_MANIFEST_DIR"));
    load_with(&path, &LoadOptions { tip: Some(tip.into()), ..LoadOptions::default() }).unwrap()
}

#[test]
fn the_dh_tables_of_the_urdfs_reproduce_their_forward_kinematics() {
    for (file, tip) in [("ur5.urdf", "tool0"), ("panda.urdf", "panda_link8")] {
        let robot = urdf(file, tip);
        for convention in [Convention::Standard, Convention::Modified] {
            let fit = dh_fit(&robot, convention).unwrap_or_else(|e| panic!("{file}: {e}"));
            assert_eq!(fit.robot.dof(), robot.dof());
            assert!(fit.robot.chain.is_none() && fit.robot.joints.len() == robot.dof(), "{file}: a DH table");
            if fit.exact {
                assert_eq!(
                    forward_kinematics(&fit.robot).unwrap().tool,
                    forward_kinematics(&robot).unwrap().tool,
                    "{file} {convention:?}"
                );
            } else {
                assert!(fit.max_error < 1e-12, "{file} {convention:?}: {}", fit.max_error);
            }
        }
    }
}

#[test]
fn the_ur5_urdf_gives_the_published_table() {
    // Universal Robots, "DH parameters for calculations of kinematics and dynamics": |a|, |d| per joint
    let published = [(0.0, 0.089159), (0.425, 0.0), (0.39225, 0.0), (0.0, 0.10915), (0.0, 0.09465), (0.0, 0.0823)];
    let fit = dh_fit(&urdf("ur5.urdf", "tool0"), Convention::Standard).unwrap();
    assert!(fit.exact);
    for (j, (a, d)) in fit.robot.joints.iter().zip(published) {
        let (fa, fd) = (j.a.eval(&|_| None, &[]).unwrap(), j.d.eval(&|_| None, &[]).unwrap());
        assert!((fa.abs() - a).abs() < 1e-15 && (fd.abs() - d).abs() < 1e-15, "{j:?}");
    }
    let (code, out, err) =
        run_kingen(&["dh", &format!("{}/data/ur5.urdf", env!("CARGO_MANIFEST_DIR")), "--tip", "tool0"]);
    assert_eq!(code, Some(0), "{err}");
    assert!(out.contains("0.39225") && out.contains("checked equal exactly"), "{out}");
}
