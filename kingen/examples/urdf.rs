//! A URDF read into a DH table: the UR5 of `tests/data/ur5.urdf` (or the file given as the first argument), its
//! DH rows and its forward kinematics at one configuration, checked against the numeric path
//! (`cargo run -p kingen --example urdf [-- FILE.urdf]`).

use kingen::robot::{parse_urdf, LoadOptions};

fn main() {
    let path = std::env::args()
        .nth(1)
        .unwrap_or_else(|| concat!(env!("CARGO_MANIFEST_DIR"), "/../tests/data/ur5.urdf").to_string());
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let robot = parse_urdf(&text, &path, &LoadOptions::default()).unwrap_or_else(|e| panic!("{e}"));
    println!("{}: {} joints", robot.name, robot.dof());
    for note in &robot.notes {
        println!("note: {note}");
    }
    println!("{}", kingen::robot::robot_file(&robot));

    // the closed form of the tool pose at a configuration equals the numeric chain product
    let fk = kingen::kinematics::forward_kinematics(&robot).expect("the derivation");
    let q: Vec<f64> = (0..robot.dof()).map(|i| 0.3 * i as f64 - 0.5).collect();
    let value = |n: kingen::sym::Name| n.joint_index().map(|k| q[k - 1]);
    let num = robot.numeric(&|_| None).expect("a URDF has numbers only");
    let want = kingen::numeric::fk(&num, &q);
    for i in 0..3 {
        for j in 0..4 {
            let got = fk.tool.entry(i, j).eval(&value).expect("joint values only");
            assert!((got - want[(i, j)]).abs() < 1e-9, "T[{i}][{j}]: {got} vs {}", want[(i, j)]);
        }
    }
    println!("0T{} at q = {q:?}: equal to the numeric path", robot.dof());
}
