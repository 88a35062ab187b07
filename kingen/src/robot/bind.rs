//! Binding a robot's symbolic parameters to numbers: the bridge from the symbolic model to the numeric path.

use super::{Inertial, Robot};
use crate::numeric::{NumDrive, NumElementary, NumJoint, NumRobot};
use crate::sym::{Expr, Name};
use nalgebra::{Matrix3, Matrix4, Vector3};
use std::collections::BTreeSet;

impl Robot {
    /// Every parameter symbol of the table, the fixed transforms, gravity and the inertial data (the joint
    /// variables `q1..qn` and `pi` excluded), in natural order.
    #[must_use]
    pub fn parameters(&self) -> Vec<Name> {
        let mut names = BTreeSet::new();
        let mut add = |e: &Expr| {
            e.visit(&mut |x| match x {
                Expr::Sym(n) => {
                    names.insert(*n);
                }
                Expr::Cos(a) | Expr::Sin(a) => names.extend(a.terms().iter().map(|(n, _)| *n)),
                _ => {}
            });
        };
        for j in &self.joints {
            for e in [&j.a, &j.alpha, &j.d, &j.theta, &j.offset] {
                add(e);
            }
        }
        for i in (0..self.dof()).filter_map(|i| self.inertial(i)) {
            add(&i.mass);
            i.com.iter().chain(&i.inertia).for_each(&mut add);
        }
        for d in (0..self.dof()).filter_map(|i| self.drive(i)) {
            [&d.motor_inertia, &d.gear_ratio, &d.viscous].into_iter().chain(&d.coulomb).for_each(&mut add);
        }
        for e in self.chain.iter().flatten() {
            add(&e.amount);
        }
        self.gravity.iter().for_each(&mut add);
        for m in [&self.base, &self.tool].into_iter().flatten() {
            m.iter().flatten().for_each(&mut add);
        }
        let joints: BTreeSet<Name> = self.joint_names().into_iter().collect();
        let mut out: Vec<Name> = names.into_iter().filter(|n| !joints.contains(n) && !n.has_own_value()).collect();
        out.sort_by(Name::natural_cmp);
        out
    }

    /// The numeric robot with every parameter given a value by `values`; missing inertial data is zero.
    /// A robot given as a `chain` gets a numeric chain ([`NumRobot::from_chain`]): each joint motion's
    /// `q_i + constant` becomes the joint and the constant (whatever `values` says of `q_i`), and its
    /// [`Robot::chain_inertial`] the bodies' mass, centre of mass and inertia (in the frame right after the
    /// joint's motion).
    ///
    /// # Errors
    /// The first symbol without a value.
    ///
    /// # Example
    /// ```
    /// use approx::assert_relative_eq;
    /// use kingen::robot::parse_robot;
    /// let r = parse_robot(r#"chain = "Rz(q1) Tx(L1) Rz(q2 + pi/2) Tx(L2)""#, "planar").unwrap();
    /// let num = r.numeric(&|n| match n.as_str() { "L1" => Some(1.0), "L2" => Some(0.5), _ => None }).unwrap();
    /// assert_eq!((num.dof(), num.joints[1].offset), (2, std::f64::consts::FRAC_PI_2));
    /// let p = kingen::numeric::fk(&num, &[0.0, 0.0]).fixed_view::<3, 1>(0, 3).into_owned();
    /// assert_relative_eq!(p, nalgebra::Vector3::new(1.0, 0.5, 0.0), epsilon = 1e-15);
    /// assert_eq!(r.numeric(&|_| None).unwrap_err().as_str(), "L1");
    /// ```
    pub fn numeric(&self, values: &dyn Fn(Name) -> Option<f64>) -> Result<NumRobot, Name> {
        let ev = |e: &Expr| e.eval(values, &[]);
        let matrix = |m: &Option<[[Expr; 4]; 4]>| -> Result<Matrix4<f64>, Name> {
            let Some(m) = m else { return Ok(Matrix4::identity()) };
            let mut out = Matrix4::zeros();
            for i in 0..4 {
                for k in 0..4 {
                    out[(i, k)] = ev(&m[i][k])?;
                }
            }
            Ok(out)
        };
        let gravity = || -> Result<Vector3<f64>, Name> {
            let g: Vec<f64> = self.gravity.iter().map(ev).collect::<Result<_, _>>()?;
            Ok(Vector3::new(g[0], g[1], g[2]))
        };
        let body = |i: Option<&Inertial>| -> Result<(f64, Vector3<f64>, Matrix3<f64>), Name> {
            let Some(i) = i else { return Ok((0.0, Vector3::zeros(), Matrix3::zeros())) };
            let c: Vec<f64> = i.com.iter().map(ev).collect::<Result<_, _>>()?;
            let t: Vec<f64> = i.inertia.iter().map(ev).collect::<Result<_, _>>()?;
            // [Ixx, Iyy, Izz, Ixy, Iyz, Ixz]
            let inertia = Matrix3::new(t[0], t[3], t[5], t[3], t[1], t[4], t[5], t[4], t[2]);
            Ok((ev(&i.mass)?, Vector3::new(c[0], c[1], c[2]), inertia))
        };
        // the joint-side motor inertia and friction (see [`super::Drive`])
        let drive = |i: usize| -> Result<NumDrive, Name> {
            let Some(d) = self.drive(i) else { return Ok(NumDrive::default()) };
            let [plus, minus] = d.joint_coulomb();
            Ok(NumDrive {
                armature: ev(&d.reflected_inertia())?,
                viscous: ev(&d.joint_viscous())?,
                coulomb: [ev(&plus)?, ev(&minus)?],
            })
        };
        if let Some(chain) = &self.chain {
            let motions = chain
                .iter()
                .map(|e| {
                    let joint = e.joint();
                    // the chain's rules make a joint's amount `q_i + constant`: the constant is its value at q_i = 0
                    let q = joint.map(Name::joint);
                    let amount = e.amount.eval(&|n| if Some(n) == q { Some(0.0) } else { values(n) }, &[])?;
                    Ok(NumElementary { motion: e.motion, axis: e.axis, joint: joint.map(|i| i - 1), amount })
                })
                .collect::<Result<Vec<_>, Name>>()?;
            let (gravity, base, tool) = (gravity()?, matrix(&self.base)?, matrix(&self.tool)?);
            let mut robot = NumRobot::from_chain(motions, gravity, base, tool);
            for (k, joint) in robot.joints.iter_mut().enumerate() {
                (joint.mass, joint.com, joint.inertia) = body(self.inertial(k))?;
                joint.drive = drive(k)?;
            }
            return Ok(robot);
        }
        let mut joints = Vec::with_capacity(self.dof());
        for (k, j) in self.joints.iter().enumerate() {
            let (mass, com, inertia) = body(j.inertial.as_ref())?;
            joints.push(NumJoint {
                kind: j.kind,
                a: ev(&j.a)?,
                alpha: ev(&j.alpha)?,
                d: ev(&j.d)?,
                theta: ev(&j.theta)?,
                offset: ev(&j.offset)?,
                mass,
                com,
                inertia,
                drive: drive(k)?,
            });
        }
        Ok(NumRobot {
            convention: self.convention,
            joints,
            chain: None,
            gravity: gravity()?,
            base: matrix(&self.base)?,
            tool: matrix(&self.tool)?,
        })
    }
}
