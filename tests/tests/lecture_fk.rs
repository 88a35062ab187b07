//! The lecture's closed forms, typed in as text, against what kingen derives from the DH tables.
//!
//! For the PUMA 560 each derived entry must be exactly equal to the lecture's, use no more operations, and be
//! written with `c23`/`s23`. The lecture's `s_z` has a sign error: the test proves it wrong and the corrected
//! entry right.

use kingen::kinematics::forward_kinematics;
use kingen::robot::builtin;
use kingen::sym::{parse, present, Expr, OpCount, TrigPoly};
use std::collections::BTreeMap;

const LECTURE_PUMA: &[(&str, &str)] = &[
    ("n_x", "c1*(c23*(c4*c5*c6 - s4*s6) - s23*s5*c6) - s1*(s4*c5*c6 + c4*s6)"),
    ("n_y", "s1*(c23*(c4*c5*c6 - s4*s6) - s23*s5*c6) + c1*(s4*c5*c6 + c4*s6)"),
    ("n_z", "-s23*(c4*c5*c6 - s4*s6) - c23*s5*c6"),
    ("s_x", "c1*(-c23*(c4*c5*s6 + s4*c6) + s23*s5*s6) - s1*(-s4*c5*s6 + c4*c6)"),
    ("s_y", "s1*(-c23*(c4*c5*s6 + s4*c6) + s23*s5*s6) + c1*(-s4*c5*s6 + c4*c6)"),
    ("s_z", "s23*(c4*c5*s6 + s4*c6) - c23*s5*s6"),
    ("a_x", "c1*(c23*c4*s5 + s23*c5) - s1*s4*s5"),
    ("a_y", "s1*(c23*c4*s5 + s23*c5) + c1*s4*s5"),
    ("a_z", "-s23*c4*s5 + c23*c5"),
    ("p_x", "c1*(d6*(c23*c4*s5 + s23*c5) + s23*d4 + a3*c23 + a2*c2) - s1*(d6*s4*s5 + d2)"),
    ("p_y", "s1*(d6*(c23*c4*s5 + s23*c5) + s23*d4 + a3*c23 + a2*c2) + c1*(d6*s4*s5 + d2)"),
    ("p_z", "d6*(c23*c5 - s23*c4*s5) + c23*d4 - a3*s23 - a2*s2"),
];

const CORRECTED_S_Z: &str = "s23*(c4*c5*s6 + s4*c6) + c23*s5*s6";

fn derived(robot: &str) -> BTreeMap<String, (TrigPoly, Expr)> {
    let r = builtin(robot).unwrap();
    let fk = forward_kinematics(&r).unwrap();
    fk.tool
        .named_entries()
        .into_iter()
        .map(|(n, p)| {
            let e = present(&p);
            (n, (p, e))
        })
        .collect()
}

fn exact(s: &str) -> TrigPoly {
    parse(s).unwrap().to_trig().unwrap()
}

fn uses_compound_angles(e: &Expr) -> bool {
    let mut found = false;
    e.visit(&mut |x| {
        if let Expr::Cos(a) | Expr::Sin(a) = x {
            found |= a.joint_digits().as_deref() == Some("23");
        }
    });
    found
}

#[test]
fn puma560_matches_the_lecture_except_its_sign_error_in_s_z() {
    let ours = derived("puma560");
    for (name, lecture_text) in LECTURE_PUMA {
        let (canonical, presented) = &ours[*name];
        let lecture = parse(lecture_text).unwrap();
        let lecture_ops = OpCount::of(&lecture).arithmetic();
        let our_ops = OpCount::of(presented).arithmetic();
        assert!(our_ops <= lecture_ops, "{name}: {our_ops} operations, the lecture needs {lecture_ops}");
        assert!(uses_compound_angles(presented), "{name} is written with c23/s23");
        // What we print parses back to the same value.
        assert_eq!(&exact(&kingen::emit::text(presented)), canonical, "{name} round-trips through text");
        if *name == "s_z" {
            assert_ne!(&lecture.to_trig().unwrap(), canonical, "the lecture's s_z is wrong");
            assert_eq!(&exact(CORRECTED_S_Z), canonical, "the corrected s_z is right");
        } else {
            assert_eq!(&lecture.to_trig().unwrap(), canonical, "{name} equals the lecture's");
        }
    }
}

#[test]
fn planar3r_matches_the_lecture_with_c12_where_the_slide_has_c2() {
    let ours = derived("planar3r");
    assert_eq!(kingen::emit::text(&ours["p_x"].1), "L1*c1 + L2*c12 + L3*c123");
    assert_eq!(kingen::emit::text(&ours["p_y"].1), "L1*s1 + L2*s12 + L3*s123");
    assert_eq!(ours["n_x"].0, exact("c123"));
    assert_eq!(ours["s_x"].0, exact("-s123"));
    // The 0T3 slide writes L2*c2; the true entry has c12.
    assert_ne!(ours["p_x"].0, exact("L1*c1 + L2*c2 + L3*c123"));
}
