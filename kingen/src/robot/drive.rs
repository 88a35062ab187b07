//! A joint's drive: the motor's rotor inertia and gear ratio, and the viscous and Coulomb friction, in the
//! Robotics Toolbox's conventions (Corke, *Robotics, Vision and Control*; the toolbox's `Link` class).
//!
//! As there, every value is on the **motor side** of the gearbox, and the joint sees
//! - the reflected rotor inertia `G^2 Jm` added to `M`'s diagonal,
//! - the friction torque `|G| (B |G| qd + Tc)`, with `Tc = Tc+` when `qd > 0`, `Tc-` when `qd < 0` and 0 at rest
//!   (`Tc-` is negative for friction that opposes the motion),
//!
//! so that `tau = M(q) qdd + C(q, qd) qd + G(q) + G^2 Jm qdd + F(qd)` is the toolbox's `rne` with its motor
//! and friction terms. A URDF's `<dynamics damping friction>` is joint-side, read as `G = 1`, `Jm = 0`.

use crate::sym::Expr;

/// The drive of one joint; every field an exact expression (a number, or a symbol given a value later).
#[derive(Clone, Debug, PartialEq)]
pub struct Drive {
    /// The motor's rotor inertia `Jm` (motor side).
    pub motor_inertia: Expr,
    /// The gear ratio `G` (motor turns per joint turn; its sign only orients the motor and is not used).
    pub gear_ratio: Expr,
    /// The viscous friction coefficient `B` (motor side).
    pub viscous: Expr,
    /// The Coulomb friction `[Tc+, Tc-]` (motor side) for positive and negative joint rates.
    pub coulomb: [Expr; 2],
}

impl Drive {
    /// No motor and no friction: what a joint without drive data has.
    #[must_use]
    pub fn none() -> Drive {
        Drive {
            motor_inertia: Expr::int(0),
            gear_ratio: Expr::int(1),
            viscous: Expr::int(0),
            coulomb: Default::default(),
        }
    }

    /// `|G|`: exact for a number, `abs(G)` for an expression.
    #[must_use]
    pub fn gear_magnitude(&self) -> Expr {
        match &self.gear_ratio {
            Expr::Num(g) => Expr::Num(g.abs()),
            g => Expr::call(crate::sym::Func::Abs, vec![g.clone()]),
        }
    }

    /// The reflected rotor inertia `G^2 Jm` on the joint.
    #[must_use]
    pub fn reflected_inertia(&self) -> Expr {
        Expr::mul(vec![self.gear_ratio.clone(), self.gear_ratio.clone(), self.motor_inertia.clone()])
    }

    /// The joint-side viscous coefficient `G^2 B`.
    #[must_use]
    pub fn joint_viscous(&self) -> Expr {
        Expr::mul(vec![self.gear_ratio.clone(), self.gear_ratio.clone(), self.viscous.clone()])
    }

    /// The joint-side Coulomb torques `[|G| Tc+, |G| Tc-]`.
    #[must_use]
    pub fn joint_coulomb(&self) -> [Expr; 2] {
        let g = self.gear_magnitude();
        self.coulomb.clone().map(|c| Expr::mul(vec![g.clone(), c]))
    }

    /// True when the drive adds nothing (every inertia and friction value the number 0).
    #[must_use]
    pub fn is_none(&self) -> bool {
        let zero = |e: &Expr| matches!(e, Expr::Num(q) if q.is_zero());
        zero(&self.motor_inertia) && zero(&self.viscous) && self.coulomb.iter().all(zero)
    }
}
