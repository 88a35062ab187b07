//! Forward kinematics of a general chain: the product of its elementary motions, one frame per joint.

use super::fk::fixed;
use super::{elementary_transform, DeriveError, Fk, JointAxis, Transform};
use crate::robot::{Elementary, JointKind, Motion, Robot};
use crate::sym::{Name, TrigPoly};

/// `base * E_1 * .. * E_m * tool` for the chain `E_1 .. E_m`. Frame `i` is the pose right after joint `i`'s
/// motion; joint `i` turns about (or slides along) its motion's axis of the frame reached just before it, so
/// `Fk.joints` gives the Jacobian of any point as for a DH table.
///
/// # Errors
/// When an amount cannot be handled, naming the motion.
///
/// # Example
/// ```
/// use kingen::kinematics::forward_kinematics;
/// use kingen::robot::parse_robot;
/// use kingen::sym::parse;
/// let r = parse_robot(r#"chain = "Rz(q1) Tx(L1) Rz(q2) Tx(L2)""#, "planar").unwrap();
/// let fk = forward_kinematics(&r).unwrap();
/// assert_eq!(fk.tool.p[0], parse("L1*c1 + L2*c12").unwrap().to_trig().unwrap());
/// assert_eq!(fk.frames.len(), 2);
/// ```
pub(super) fn chain_fk(
    robot: &Robot,
    chain: &[Elementary],
    variable: &mut dyn FnMut(usize, JointKind, &[TrigPoly; 3]) -> TrigPoly,
    bind: &mut dyn FnMut(Transform) -> Transform,
) -> Result<Fk, DeriveError> {
    let mut t: Transform = fixed(&robot.base, "base")?;
    let mut frames = Vec::new();
    let mut joints = Vec::new();
    for (k, e) in chain.iter().enumerate() {
        let what = |m: String| DeriveError::new(format!("chain motion {} `{e}`: {m}", k + 1));
        let before = t.clone();
        let axis: [TrigPoly; 3] = std::array::from_fn(|i| before.r[i][e.axis.index()].clone());
        let motion = match e.joint() {
            Some(n) => {
                let q = variable(n, e.kind(), &axis);
                let amount = e.amount.to_trig().map_err(what)?.subs(Name::joint(n), &q);
                match e.motion {
                    Motion::Rotation => Transform::rotation(e.axis, &amount).map_err(what)?,
                    Motion::Translation => Transform::translation(e.axis, &amount),
                }
            }
            None => elementary_transform(e).map_err(what)?,
        };
        t = t.then(&motion);
        if e.joint().is_some() {
            t = bind(t);
            joints.push(JointAxis { kind: e.kind(), origin: before.p.clone(), axis });
            frames.push(t.clone());
        }
    }
    let tool = t.then(&fixed(&robot.tool, "tool")?);
    Ok(Fk { frames, tool, joints })
}

#[cfg(test)]
mod tests {
    use crate::kinematics::forward_kinematics;
    use crate::robot::{builtin, parse_robot, JointKind};

    #[test]
    fn a_dh_table_written_as_a_chain_gives_the_same_fk() {
        // standard DH: A_i = Rz(theta) Tz(d) Tx(a) Rx(alpha)
        let chain = "Rz(q1) Rx(-pi/2)  Rz(q2) Tz(d2) Tx(a2)  Rz(q3) Tx(a3) Rx(pi/2)  Rz(q4) Tz(d4) Rx(-pi/2)  Rz(q5) Rx(pi/2)  Rz(q6) Tz(d6)";
        let r = parse_robot(&format!("chain = \"{chain}\""), "puma-as-chain").unwrap();
        let (a, b) = (forward_kinematics(&r).unwrap(), forward_kinematics(&builtin("puma560").unwrap()).unwrap());
        assert_eq!(a.tool, b.tool);
        assert_eq!(a.joints, b.joints);
        assert_eq!(r.dof(), 6);
    }

    #[test]
    fn prismatic_joints_slide_along_their_axis() {
        let r = parse_robot("chain = \"Tx(q1) Rz(pi/2) Tx(q2)\"", "xy").unwrap();
        let fk = forward_kinematics(&r).unwrap();
        assert_eq!(fk.joints[1].kind, JointKind::Prismatic);
        let y = crate::sym::TrigPoly::one();
        assert_eq!(fk.joints[1].axis[1], y, "after Rz(pi/2) the x axis points along y");
    }
}
