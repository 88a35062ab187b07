//! Writing a robot back as a robot file that [`super::parse_robot`] reads to the same robot (what `kingen dh -o`
//! writes).

use super::{Convention, JointKind, Robot};
use crate::sym::text;
use crate::sym::{Expr, Q};
use std::fmt::Write;

/// A value as TOML: a bare number when it is a decimal read back exactly, else an expression string.
fn value(e: &Expr) -> String {
    if let Expr::Num(q) = e {
        let s = format!("{}", q.to_f64());
        if Q::parse_decimal(&s).as_ref() == Some(q) {
            return s;
        }
    }
    let t = text(e);
    format!("{t:?}")
}

fn list(v: &[Expr]) -> String {
    let items: Vec<String> = v.iter().map(value).collect();
    format!("[{}]", items.join(", "))
}

fn matrix(m: &[[Expr; 4]; 4]) -> String {
    let rows: Vec<String> = m.iter().map(|r| list(r)).collect();
    format!("[\n  {},\n]", rows.join(",\n  "))
}

/// The robot file of `robot`: name, description, convention, gravity, base and tool, then its `chain` or one
/// `[[joint]]` table per DH row (with its inertial data and its drive).
///
/// # Example
/// ```
/// use kingen::robot::{builtin, parse_robot, robot_file};
/// let r = builtin("puma560").unwrap();
/// let back = parse_robot(&robot_file(&r), "puma560.toml").unwrap();
/// assert_eq!(back.joints, r.joints);
/// ```
#[must_use]
pub fn robot_file(robot: &Robot) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "name = {:?}", robot.name);
    if !robot.description.is_empty() {
        let _ = writeln!(out, "description = {:?}", robot.description);
    }
    let convention = match robot.convention {
        Convention::Standard => "standard",
        Convention::Modified => "modified",
    };
    if robot.chain.is_none() {
        let _ = writeln!(out, "convention = {convention:?}");
    }
    let _ = writeln!(out, "gravity = {}", list(&robot.gravity));
    if let Some(b) = &robot.base {
        let _ = writeln!(out, "base = {}", matrix(b));
    }
    if let Some(t) = &robot.tool {
        let _ = writeln!(out, "tool = {}", matrix(t));
    }
    if let Some(chain) = &robot.chain {
        let motions: Vec<String> = chain.iter().map(ToString::to_string).collect();
        let _ = writeln!(out, "chain = {:?}", motions.join(" "));
        return out;
    }
    for (k, j) in robot.joints.iter().enumerate() {
        out.push_str("\n[[joint]]\n");
        let kind = match j.kind {
            JointKind::Revolute => "revolute",
            JointKind::Prismatic => "prismatic",
        };
        let _ = writeln!(out, "type = {kind:?}");
        for (name, e) in [("a", &j.a), ("alpha", &j.alpha), ("d", &j.d), ("theta", &j.theta), ("offset", &j.offset)] {
            let _ = writeln!(out, "{name} = {}", value(e));
        }
        if let Some(i) = &j.inertial {
            let _ = writeln!(out, "mass = {}", value(&i.mass));
            let _ = writeln!(out, "com = {}", list(&i.com));
            let _ = writeln!(out, "inertia = {}", list(&i.inertia));
        }
        if let Some(d) = robot.drive(k) {
            let _ = writeln!(out, "motor_inertia = {}", value(&d.motor_inertia));
            let _ = writeln!(out, "gear_ratio = {}", value(&d.gear_ratio));
            let _ = writeln!(out, "viscous_friction = {}", value(&d.viscous));
            let _ = writeln!(out, "coulomb_friction = {}", list(&d.coulomb));
        }
    }
    out
}
