//! The mass matrix by the composite-rigid-body algorithm (Walker and Orin; Featherstone's CRBA), as a
//! straight-line program of [`Recorder`] temporaries.
//!
//! From the tip inwards, the bodies `i..n` are lumped into one rigid body held in frame `i` about the point `B_i`
//! on joint `i`'s axis: its mass `m`, first moment `h = m (c - B_i)` and rotational inertia `J` about `B_i`. Moving
//! that composite with a unit rate of joint `i` needs the momentum `F_i = (J a_i, a_i x h)` (revolute) or
//! `(h x a_i, m a_i)` (prismatic), whose component along `a_i` is `M_ii`; carried inwards frame by frame, its
//! components along the earlier axes are `M_ij`. Only the upper triangle is computed; Newton–Euler's `n`
//! passes with a unit acceleration each compute every entry twice over.

use super::grouping::{rotated, shifted_inertia, LinkInertia};
use super::model::Model;
use super::recorder::Recorder;
use super::units::{in_units, spans_in};
use super::vec3::{self, M3, V3};
use crate::robot::JointKind;
use crate::sym::{TrigPoly, Q};

/// A composite body in the frame of its first joint, about that joint's reference point.
type Composite = LinkInertia;

/// The lower triangle of `M` (`out[i][j]`, `j <= i`), every entry a temporary of `rec` or an exact polynomial;
/// `links` are the bodies' parameters about their reference points (grouped or not), the lengths in units of
/// `unit` metres (`units.rs`: the momenta's forces times `unit`, their moments as they are).
pub(crate) fn mass_matrix(model: &Model, links: &[LinkInertia], rec: &mut Recorder, unit: &Q) -> Vec<Vec<TrigPoly>> {
    let bodies = &model.bodies;
    let n = bodies.len();
    let per_unit = Q::one() / unit.clone();
    // span[i]: from B_(i-1) to B_i, in frame i-1
    let span = spans_in(bodies, unit);
    let links: Vec<LinkInertia> = links.iter().map(|l| in_units(l, unit)).collect();
    let mut m = vec![vec![TrigPoly::zero(); n]; n];
    let mut outer: Option<Composite> = None;
    for i in (0..n).rev() {
        // the composite of i..n in frame i: body i plus the composite of i+1..n carried in
        let mut here = links[i].clone();
        if let Some(child) = outer.take() {
            let r = &bodies[i + 1].rot;
            let d = &span[i + 1];
            let h = rec.bind3(vec3::mul(r, &child.moment));
            let j = rotated(r, &child.inertia);
            let j = shifted_inertia(&j, &child.mass, d, &h);
            here.mass = &here.mass + &child.mass;
            here.moment = vec3::add(&here.moment, &vec3::add(&h, &vec3::times(&child.mass, d)));
            here.inertia = std::array::from_fn(|r| std::array::from_fn(|c| &here.inertia[r][c] + &j[r][c]));
        }
        let here = Composite {
            mass: rec.bind(here.mass),
            moment: rec.bind3(here.moment),
            inertia: std::array::from_fn(|r| {
                std::array::from_fn(|c| if c < r { TrigPoly::zero() } else { rec.bind(here.inertia[r][c].clone()) })
            }),
        };
        // symmetric: the lower half is the upper one
        let inertia: M3 = std::array::from_fn(|r| std::array::from_fn(|c| here.inertia[r.min(c)][r.max(c)].clone()));
        let a = &bodies[i].axis;
        let (mut torque, mut force) = match bodies[i].kind {
            JointKind::Revolute => (vec3::mul(&inertia, a), vec3::cross(a, &here.moment)),
            // a unit rate along the axis is `1 / unit` in the unit
            JointKind::Prismatic => (
                vec3::scale(&per_unit, &vec3::cross(&here.moment, a)),
                vec3::scale(&per_unit, &vec3::times(&here.mass, a)),
            ),
        };
        let along = |k: usize, torque: &V3, force: &V3| match bodies[k].kind {
            JointKind::Revolute => vec3::dot(&bodies[k].axis, torque),
            JointKind::Prismatic => vec3::dot(&bodies[k].axis, force).scale(&per_unit),
        };
        // the rotor turns with joint i alone
        m[i][i] = &along(i, &torque, &force) + &bodies[i].drive.armature;
        for k in (0..i).rev() {
            // carry the momentum from frame k+1 about B_(k+1) to frame k about B_k
            torque = rec.bind3(torque);
            force = rec.bind3(force);
            let rf = rec.bind3(vec3::mul(&bodies[k + 1].rot, &force));
            torque = vec3::add(&vec3::mul(&bodies[k + 1].rot, &torque), &vec3::cross(&span[k + 1], &rf));
            force = rf;
            m[i][k] = along(k, &torque, &force);
        }
        outer = Some(Composite { inertia, ..here });
    }
    m
}
