//! What a singular condition means, where an exact test tells: a condition that is one angle function of one
//! joint (`s5 = 0`, `c3 = 0`) is named by the joint axes it makes parallel (`axes 4 and 6 parallel`, the PUMA's
//! wrist), found by setting the function to zero in the cross products of the axes, exactly.
//!
//! Setting `s_k = 0` keeps the terms without `s_k` and puts `c_k = 1` and `c_k = -1` in turn (the canonical form
//! writes `s_k^2` as `1 - c_k^2`, so a product that vanishes with `s_k` need not show it as a factor); `c_k = 0`
//! likewise with `s_k = +-1`. Conditions of several terms are not named.

use super::jacobian::cross;
use super::Fk;
use crate::robot::JointKind;
use crate::sym::{Atom, Mono, Poly, TrigPoly, Q};

/// The meaning of `factor = 0` on the arm `fk`, if the test finds one: the joint axes it makes parallel.
#[must_use]
pub fn meaning(fk: &Fk, factor: &TrigPoly) -> Option<String> {
    let (m, _) = factor.poly().terms().next().filter(|_| factor.poly().len() == 1)?;
    let [(atom, 1)] = m.pairs() else { return None };
    let (zero, other) = match *atom {
        Atom::Sin(n) => (Atom::Sin(n), Atom::Cos(n)),
        Atom::Cos(n) => (Atom::Cos(n), Atom::Sin(n)),
        Atom::Sym(_) => return None,
    };
    let vanishes = |p: &TrigPoly| [Q::one(), -Q::one()].iter().all(|sign| at(p, zero, other, sign).is_zero());
    let revolute: Vec<usize> = (0..fk.joints.len()).filter(|i| fk.joints[*i].kind == JointKind::Revolute).collect();
    // groups of axes parallel under the condition (union of the parallel pairs), kept when the condition made
    // at least one of their pairs parallel
    let mut group: Vec<usize> = (0..fk.joints.len()).collect();
    let mut new = vec![false; fk.joints.len()];
    fn root(group: &mut [usize], i: usize) -> usize {
        let mut r = i;
        while group[r] != r {
            r = group[r];
        }
        group[i] = r;
        r
    }
    for (k, &i) in revolute.iter().enumerate() {
        for &j in &revolute[k + 1..] {
            let cross = cross(&fk.joints[i].axis, &fk.joints[j].axis);
            if cross.iter().all(vanishes) {
                let (ri, rj) = (root(&mut group, i), root(&mut group, j));
                let made = !cross.iter().all(TrigPoly::is_zero);
                let merged = new[ri] || new[rj] || made;
                group[ri] = rj;
                new[rj] = merged;
            }
        }
    }
    let roots: Vec<usize> = (0..group.len()).map(|i| root(&mut group, i)).collect();
    let mut out = Vec::new();
    for (r, made) in new.iter().enumerate() {
        if roots[r] == r && *made {
            let members: Vec<String> =
                (0..roots.len()).filter(|i| roots[*i] == r).map(|i| (i + 1).to_string()).collect();
            let (last, first) = members.split_last().expect("a group has two axes");
            out.push(format!("axes {} and {last} parallel", first.join(", ")));
        }
    }
    (!out.is_empty()).then(|| out.join("; "))
}

/// `p` with `zero = 0` and `other = sign` (`other` being the cofunction of the same angle).
fn at(p: &TrigPoly, zero: Atom, other: Atom, sign: &Q) -> TrigPoly {
    let mut out = Poly::zero();
    for (m, c) in p.poly().terms() {
        if m.exponent(&zero) > 0 {
            continue;
        }
        let e = m.exponent(&other);
        let pairs: Vec<(Atom, u32)> = m.pairs().iter().filter(|(a, _)| *a != other).copied().collect();
        let scale = if e % 2 == 1 { sign.clone() } else { Q::one() };
        out.add_term(c * &scale, Mono::from_pairs(pairs));
    }
    TrigPoly::reduce(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::forward_kinematics;

    fn tp(s: &str) -> TrigPoly {
        crate::sym::parse(s).unwrap().to_trig().unwrap()
    }

    #[test]
    fn the_puma_wrist_aligns_axes_4_and_6_and_the_ur5s_axis_6_joins_its_parallel_three() {
        let fk = forward_kinematics(&crate::robot::builtin("puma560").unwrap()).unwrap();
        assert_eq!(meaning(&fk, &tp("s5")).as_deref(), Some("axes 4 and 6 parallel"));
        assert_eq!(meaning(&fk, &tp("a3*s3 - d4*c3")), None);
        let ur5 = forward_kinematics(&crate::robot::builtin("ur5").unwrap()).unwrap();
        assert_eq!(meaning(&ur5, &tp("s5")).as_deref(), Some("axes 2, 3, 4 and 6 parallel"));
        assert_eq!(meaning(&ur5, &tp("s3")), None);
    }

    #[test]
    fn the_iiwa_aligns_axes_1_and_3_and_axes_5_and_7() {
        let fk = forward_kinematics(&crate::robot::builtin("iiwa14").unwrap()).unwrap();
        assert_eq!(meaning(&fk, &tp("s2")).as_deref(), Some("axes 1 and 3 parallel"));
        assert_eq!(meaning(&fk, &tp("s6")).as_deref(), Some("axes 5 and 7 parallel"));
    }
}
