//! Each link's inertial parameters about its joint's reference point, and their grouping (Khalil and
//! Kleinfinger, 1986; Khalil and Dombre, "Modeling, Identification and Control of Robots", ch. 12): the part of a
//! link that a revolute joint's rotation cannot move relative to the link before it is carried over to that link.
//!
//! Link `j` turns about its axis `a` through `B_j`. Of its parameters (mass `m`, first moment `h` and inertia
//! `J` about `B_j`), the part `(m, (a.h) a, J_ee (1 - a a^T))` is invariant under that rotation, `e` being a
//! coordinate direction perpendicular to `a`. Attached to link `j-1` instead it has the same kinetic and potential
//! energy at every `q`, `qd`, so every torque is unchanged, exactly; link `j` keeps `J - J_ee (1 - a a^T)` (zero
//! along `e`) and `h - (a.h) a` (zero along `a`) and no mass. Done from the tip inwards, every mass ends up on the
//! fixed base, where it does nothing, and the Newton–Euler recursion loses the products of the removed
//! parameters: these are the zeros Khalil and Kleinfinger's customised Newton–Euler exploits.

use super::model::{Body, Model};
use super::vec3::{self, M3, V3};
use crate::robot::JointKind;
use crate::sym::{TrigPoly, Q};

/// A rigid body's inertial parameters about a reference point, in one frame.
#[derive(Clone, Debug)]
pub(crate) struct LinkInertia {
    pub mass: TrigPoly,
    /// First moment of mass about the reference point.
    pub moment: V3,
    /// Rotational inertia about the reference point.
    pub inertia: M3,
}

/// `J + m (|d|^2 1 - d d^T) + 2 (d.h) 1 - d h^T - h d^T`: the inertia about a point shifted by `-d` (the old point
/// at `d` from the new one), `h` the first moment about the old point.
pub(crate) fn shifted_inertia(j: &M3, m: &TrigPoly, d: &V3, h: &V3) -> M3 {
    let dd = vec3::dot(d, d);
    let dh = vec3::dot(d, h);
    std::array::from_fn(|r| {
        std::array::from_fn(|c| {
            let mut e = &j[r][c] - &(m * &(&d[r] * &d[c]));
            e = &e - &(&d[r] * &h[c]);
            e = &e - &(&h[r] * &d[c]);
            if r == c {
                e = &(&e + &(m * &dd)) + &dh.scale(&Q::from(2));
            }
            e
        })
    })
}

/// `R J R^T`.
pub(crate) fn rotated(r: &M3, j: &M3) -> M3 {
    let rj: M3 = std::array::from_fn(|i| {
        std::array::from_fn(|k| vec3::dot(&r[i], &[j[0][k].clone(), j[1][k].clone(), j[2][k].clone()]))
    });
    std::array::from_fn(|i| std::array::from_fn(|k| vec3::dot(&rj[i], &r[k])))
}

/// Body `i` alone, in frame `i` about its reference point `B_i`.
pub(crate) fn about_reference(body: &Body) -> LinkInertia {
    let c = vec3::sub(&body.com, &body.point);
    let moment = vec3::times(&body.mass, &c);
    let inertia = shifted_inertia(&body.inertia, &body.mass, &c, &vec3::zero());
    LinkInertia { mass: body.mass.clone(), moment, inertia }
}

/// From `B_(i-1)` to `B_i`, in frame `i-1` (`B_(-1)` the world's origin).
pub(crate) fn spans(bodies: &[Body]) -> Vec<V3> {
    (0..bodies.len())
        .map(|i| {
            let before = if i == 0 { vec3::zero() } else { bodies[i - 1].point.clone() };
            vec3::sub(&vec3::add(&vec3::mul(&bodies[i].rot, &bodies[i].point), &bodies[i].pos), &before)
        })
        .collect()
}

/// `body` carried into the frame before, about the point `span` from it: rotated by `rot`, then shifted.
fn carried(body: &LinkInertia, rot: &M3, span: &V3) -> LinkInertia {
    let h = vec3::mul(rot, &body.moment);
    let inertia = shifted_inertia(&rotated(rot, &body.inertia), &body.mass, span, &h);
    LinkInertia { mass: body.mass.clone(), moment: vec3::add(&h, &vec3::times(&body.mass, span)), inertia }
}

fn plus(a: &LinkInertia, b: &LinkInertia, sign: &Q) -> LinkInertia {
    LinkInertia {
        mass: &a.mass + &b.mass.scale(sign),
        moment: vec3::add(&a.moment, &vec3::scale(sign, &b.moment)),
        inertia: std::array::from_fn(|r| std::array::from_fn(|c| &a.inertia[r][c] + &b.inertia[r][c].scale(sign))),
    }
}

/// The part of `link` invariant under rotations about the unit axis `a` through its reference point, with the
/// coordinate direction `e` perpendicular to `a`.
fn invariant_part(link: &LinkInertia, a: &V3, e: usize) -> LinkInertia {
    let along = vec3::dot(a, &link.moment);
    let k = &link.inertia[e][e];
    let inertia = std::array::from_fn(|r| {
        std::array::from_fn(|c| {
            let outer = &a[r] * &a[c];
            let unit = if r == c { TrigPoly::one() } else { TrigPoly::zero() };
            k * &(&unit - &outer)
        })
    });
    LinkInertia { mass: link.mass.clone(), moment: vec3::times(&along, a), inertia }
}

/// Whether `link` is unchanged by every turn about the unit axis `a` through its reference point: its first
/// moment along `a` and its inertia commuting with `[a]x` (the turns' generator), exactly.
pub(crate) fn turn_invariant(link: &LinkInertia, a: &V3) -> bool {
    let zero = TrigPoly::zero();
    let generator: M3 =
        [[zero.clone(), -&a[2], a[1].clone()], [a[2].clone(), zero.clone(), -&a[0]], [-&a[1], a[0].clone(), zero]];
    let product = |x: &M3, y: &M3| -> M3 {
        std::array::from_fn(|r| {
            std::array::from_fn(|c| vec3::dot(&x[r], &[y[0][c].clone(), y[1][c].clone(), y[2][c].clone()]))
        })
    };
    vec3::cross(a, &link.moment).iter().all(TrigPoly::is_zero)
        && product(&link.inertia, &generator) == product(&generator, &link.inertia)
}

fn is_zero(link: &LinkInertia) -> bool {
    link.mass.is_zero()
        && link.moment.iter().all(TrigPoly::is_zero)
        && link.inertia.iter().flatten().all(TrigPoly::is_zero)
}

fn is_constant(link: &LinkInertia) -> bool {
    std::iter::once(&link.mass)
        .chain(&link.moment)
        .chain(link.inertia.iter().flatten())
        .all(|p| p.as_constant().is_some())
}

/// Every link's parameters about its reference point, grouped from the tip inwards as the module explains.
///
/// A link is left as it is where the grouping does not apply exactly (a prismatic joint, an axis with no zero
/// coordinate or not of unit length) and where the carried part is not a number: with symbolic parameters the
/// grouped ones would be sums computed in every call (the PUMA with every inertial parameter a symbol costs 15%
/// more operations grouped), with numbers they cost nothing.
pub(crate) fn grouped(model: &Model) -> Vec<LinkInertia> {
    let bodies = &model.bodies;
    let span = spans(bodies);
    let mut links: Vec<LinkInertia> = bodies.iter().map(about_reference).collect();
    for j in (0..bodies.len()).rev() {
        let a = &bodies[j].axis;
        if bodies[j].kind != JointKind::Revolute || vec3::dot(a, a) != TrigPoly::one() {
            continue;
        }
        let Some(e) = (0..3).find(|&k| a[k].is_zero()) else { continue };
        let part = invariant_part(&links[j], a, e);
        if is_zero(&part) || !is_constant(&part) {
            continue;
        }
        if j == 0 {
            // the base does not move: the part does nothing there
            links[0] = plus(&links[0], &part, &-Q::one());
            continue;
        }
        let moved = carried(&part, &bodies[j].rot, &span[j]);
        if !is_constant(&moved) {
            continue;
        }
        links[j] = plus(&links[j], &part, &-Q::one());
        links[j - 1] = plus(&links[j - 1], &moved, &Q::one());
    }
    links
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::model::model;
    use crate::robot::builtin;

    /// Kinetic energy `T = m v^2 / 2 + v . (w x h) + w^T J w / 2` and the potential `-g . (m p + R h)` of every link
    /// at symbolic rates: the grouped and the plain parameters must give the same totals exactly.
    fn energies(model: &Model, links: &[LinkInertia]) -> (TrigPoly, TrigPoly) {
        let fk = &model.fk;
        let mut kinetic = TrigPoly::zero();
        let mut potential = TrigPoly::zero();
        let (mut w, mut v) = (vec3::zero(), vec3::zero());
        let span = spans(&model.bodies);
        for (i, (body, link)) in model.bodies.iter().zip(links).enumerate() {
            // the reference point's velocity and the body's rates, in frame i
            let rate = TrigPoly::sym(crate::dynamics::qd(i + 1));
            let moved = vec3::add(&v, &vec3::cross(&w, &span[i]));
            w = vec3::add(&vec3::mul_t(&body.rot, &w), &vec3::times(&rate, &body.axis));
            v = vec3::mul_t(&body.rot, &moved);
            let jw = vec3::mul(&link.inertia, &w);
            kinetic = &kinetic
                + &(&(&(&link.mass * &vec3::dot(&v, &v))
                    + &vec3::dot(&v, &vec3::cross(&w, &link.moment)).scale(&Q::from(2)))
                    + &vec3::dot(&w, &jw));
            let frame = &fk.frames[i];
            let point = vec3::add(&vec3::mul(&frame.r, &body.point), &frame.p);
            let world_h = vec3::mul(&frame.r, &link.moment);
            potential = &potential - &vec3::dot(&model.gravity, &vec3::add(&vec3::times(&link.mass, &point), &world_h));
        }
        (kinetic, potential)
    }

    #[test]
    fn grouping_keeps_the_energies_exactly_and_empties_the_masses() {
        for name in ["puma560-dyn", "planar2r-dyn"] {
            let robot = builtin(name).unwrap();
            let m = model(&robot).unwrap();
            let plain: Vec<LinkInertia> = m.bodies.iter().map(about_reference).collect();
            let grouped = grouped(&m);
            let (t0, v0) = energies(&m, &plain);
            let (t1, v1) = energies(&m, &grouped);
            assert_eq!(t0, t1, "{name}: kinetic energy");
            // the potential differs by a constant at most (the parameters left on the base)
            assert!((&v0 - &v1).as_constant().is_some(), "{name}: potential energy");
            if name == "puma560-dyn" {
                assert!(grouped.iter().all(|l| l.mass.is_zero()), "every mass carried to the base");
                assert_ne!(plain.iter().filter(|l| l.mass.is_zero()).count(), 6);
            }
        }
    }
}
