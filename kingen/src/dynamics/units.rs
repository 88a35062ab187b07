//! The unit of length a recursion computes in. Newton–Euler and the composite-rigid-body algorithm may take a
//! length `L` other than the metre: accelerations in `L/s^2`, forces times `L`, moments (and so torques and the
//! mass matrix's revolute entries) as they are. The parameters then enter as `m L^2`, `h L` and `J`, a lever
//! `p x f` is `(p / L) x f'`, and a length equal to `L` multiplies by nothing. The arithmetic is exact, so the
//! closed forms are the same in every unit; only the programs' numbers differ.

use super::grouping::{spans, LinkInertia};
use super::model::{Body, Model};
use super::vec3::{self, V3};
use crate::sym::Q;

/// A link's parameters for a recursion in the length unit `unit` (accelerations in `unit/s^2`, forces times
/// `unit`, moments as they are): `m unit^2`, `h unit`, `J`. Then `F' = m' a' + U h' = unit F`, `N = J w' + w x J
/// w + h' x a'`, and a lever `p x f` is `(p / unit) x f'`.
pub(super) fn in_units(link: &LinkInertia, unit: &Q) -> LinkInertia {
    LinkInertia {
        mass: link.mass.scale(&(unit.clone() * unit.clone())),
        moment: vec3::scale(unit, &link.moment),
        inertia: link.inertia.clone(),
    }
}

/// The lengths the recursion may take as its unit: of those the links' spans repeat most (the PUMA's `a2 =
/// d4`), the first met and the longest (a long link is in more of the levers: the UR5's `a2 = 0.425 m` saves 8
/// operations of its mass matrix and inverse dynamics where its `d1 = 0.089 m` saves none), so that the
/// multiplications by it disappear from the levers and the accelerations; none when no span has a numeric
/// length. Which is cheaper is for the program to tell.
pub(super) fn length_units(model: &Model) -> Vec<Q> {
    let mut seen: Vec<(Q, usize)> = Vec::new();
    for c in spans(&model.bodies).iter().flatten() {
        let Some(x) = c.as_constant().map(|x| x.abs()) else { continue };
        if x.is_zero() {
            continue;
        }
        match seen.iter_mut().find(|(y, _)| *y == x) {
            Some((_, k)) => *k += 1,
            None => seen.push((x, 1)),
        }
    }
    let most = seen.iter().map(|(_, k)| *k).max().unwrap_or(0);
    let frequent: Vec<Q> = seen.into_iter().filter(|(_, k)| *k == most).map(|(x, _)| x).collect();
    let mut units: Vec<Q> = frequent.first().into_iter().chain(frequent.iter().max()).cloned().collect();
    units.dedup();
    units.retain(|x| !x.is_one());
    units
}

/// [`spans`] in units of `unit`.
pub(super) fn spans_in(bodies: &[Body], unit: &Q) -> Vec<V3> {
    let per_unit = Q::one() / unit.clone();
    spans(bodies).iter().map(|s| vec3::scale(&per_unit, s)).collect()
}
