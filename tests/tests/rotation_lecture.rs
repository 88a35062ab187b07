//! The lecture's rotation results, typed in from the notes, against what kingen derives: exact equality in the
//! canonical algebra.

use kingen::cli::{rotation, Format};
use kingen::kinematics::{AngleConvention, NamedRotation, Rot3};
use kingen::sym::{parse, parse_value, TrigPoly, Value};

/// The lecture's expanded fixed X-Y-Z matrix, `R_XYZ(gamma, beta, alpha) = R_Z(alpha) R_Y(beta) R_X(gamma)`.
const LECTURE_RPY: [[&str; 3]; 3] = [
    [
        "cos(alpha)*cos(beta)",
        "cos(alpha)*sin(beta)*sin(gamma) - sin(alpha)*cos(gamma)",
        "cos(alpha)*sin(beta)*cos(gamma) + sin(alpha)*sin(gamma)",
    ],
    [
        "sin(alpha)*cos(beta)",
        "sin(alpha)*sin(beta)*sin(gamma) + cos(alpha)*cos(gamma)",
        "sin(alpha)*sin(beta)*cos(gamma) - cos(alpha)*sin(gamma)",
    ],
    ["-sin(beta)", "cos(beta)*sin(gamma)", "cos(beta)*cos(gamma)"],
];

fn poly(s: &str) -> TrigPoly {
    parse(s).unwrap_or_else(|e| panic!("{s}: {e}")).to_trig().unwrap()
}

fn lecture() -> Rot3 {
    LECTURE_RPY.map(|row| row.map(poly))
}

/// The `rij = ...` lines of `kingen rotation` text output, read back.
fn printed_matrix(out: &str) -> Rot3 {
    let mut m: Rot3 = Default::default();
    let mut seen = 0;
    for line in out.lines() {
        if let Some((lhs, rhs)) = line.split_once(" = ") {
            let b = lhs.as_bytes();
            if b.len() == 3 && b[0] == b'r' && b[1].is_ascii_digit() && b[2].is_ascii_digit() {
                m[usize::from(b[1] - b'1')][usize::from(b[2] - b'1')] = poly(rhs);
                seen += 1;
            }
        }
    }
    assert_eq!(seen, 9, "nine entries printed:\n{out}");
    m
}

#[test]
fn kingen_rotation_rpy_prints_the_lectures_matrix() {
    let out = rotation(Some("rpy"), false, Format::Text).unwrap();
    assert_eq!(printed_matrix(&out), lecture());
    assert!(out.contains("R = Rz(alpha)*Ry(beta)*Rx(gamma)"), "{out}");
    let derived = AngleConvention::from_name("fixed-xyz").unwrap().matrix();
    assert_eq!(derived, lecture());
}

#[test]
fn a_wrong_entry_is_noticed() {
    let mut wrong = lecture();
    wrong[0][1] = poly("cos(alpha)*sin(beta)*sin(gamma) + sin(alpha)*cos(gamma)");
    assert_ne!(NamedRotation::from_name("rpy").unwrap().matrix(), wrong);
}

#[test]
fn the_lectures_elementary_transforms_and_their_product() {
    let f = kingen::kinematics::rotation::check_function;
    let v = |s: &str| parse_value(s, &f).unwrap_or_else(|e| panic!("{s}: {e}"));
    // Rotx, Roty, Rotz and Trans as the notes print them (4x4)
    let lecture_rotx = "[[1,0,0,0],[0,cos(theta),-sin(theta),0],[0,sin(theta),cos(theta),0],[0,0,0,1]]";
    let lecture_roty = "[[cos(phi),0,sin(phi),0],[0,1,0,0],[-sin(phi),0,cos(phi),0],[0,0,0,1]]";
    let lecture_rotz = "[[cos(psi),-sin(psi),0,0],[sin(psi),cos(psi),0,0],[0,0,1,0],[0,0,0,1]]";
    let lecture_trans = "[[1,0,0,u],[0,1,0,v],[0,0,1,w],[0,0,0,1]]";
    for (a, b) in [
        ("Rotx(theta)", lecture_rotx),
        ("Roty(phi)", lecture_roty),
        ("Rotz(psi)", lecture_rotz),
        ("Trans(u, v, w)", lecture_trans),
    ] {
        assert!(v(a).difference(&v(b)).unwrap().is_zero(), "{a}");
    }
    assert!(v("Trans(u, v, w)").difference(&v("Tx(u) Ty(v) Tz(w)")).unwrap().is_zero());
    // the inverse [R^T, -R^T p; 0 1], and the composition rule of the notes
    let t = "Trans(u, v, w) Rz(psi) Ry(phi)";
    assert!(v(&format!("inv({t})")).difference(&v("Ry(-phi) Rz(-psi) Trans(-u, -v, -w)")).unwrap().is_zero());
    assert!(v(&format!("{t} inv({t})")).difference(&v("[[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]")).unwrap().is_zero());
    let Value::Matrix(ab) = v("Trans(a1, a2, a3) Rz(x) Trans(b1, b2, b3) Ry(y)") else { panic!() };
    // A_C T = [A_B R B_C R, A_P_B + A_B R B_P_C]: p = (a1, a2, a3) + Rz(x) (b1, b2, b3)
    assert_eq!(*ab.get(0, 3), poly("a1 + cos(x)*b1 - sin(x)*b2"));
    assert_eq!(*ab.get(1, 3), poly("a2 + sin(x)*b1 + cos(x)*b2"));
}
