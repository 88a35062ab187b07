//! Reading a URDF: the serial chain from the root link to a tip link as a chain of elementary motions, each
//! moving body's inertial data (with everything rigidly attached to it merged in), the joints' names.
//!
//! The XML is read with `roxmltree`, and the URDF elements are interpreted here. Not with `urdf-rs`: it reads
//! every number through `f64` (`0.089159` would no longer be 89159/1000000) and skips numbers it cannot read
//! instead of reporting them; roxmltree keeps each attribute's text and position, so numbers are read exactly
//! ([`Q::parse_decimal`]) and every error names the line. The tests read the same files with `urdf-rs`, an
//! independent reader, and compare.
//!
//! The model built, for joints `q1 .. qn` (the moving joints from the root to the tip, in order):
//! - a joint's `<origin xyz rpy>` becomes `Tx Ty Tz Rz(yaw) Ry(pitch) Rx(roll)` (URDF's fixed-axis
//!   roll-pitch-yaw, `R = Rz(y) Ry(p) Rx(r)`), zero motions left out, each angle read by [`exact_radians`]
//!   (a decimal within 1e-8 of a multiple of pi/12 is that multiple, and a note says so);
//! - its motion about `<axis xyz>`: `Rx Ry Rz(q_i)` (`Tx Ty Tz` for a prismatic joint) for the coordinate
//!   axes, and for any other unit axis the motion about z turned onto it, `R0 Rz(q_i) R0^-1` (`0 -1 0` gives
//!   `Rz(pi) Ry(q_i) Rz(-pi)`), so the variable still enters as `q_i + constant`; body `i`'s frame is the pose
//!   right after that motion, and its inertia is expressed there;
//! - fixed joints are constant motions of the chain;
//! - every link rigidly attached to a moving body (by fixed joints, or by moving joints off the chain, which are
//!   locked at 0 with a note, as Pinocchio locks joints) is merged into it: mass sum, centre of mass, inertia
//!   by the parallel-axis theorem (see [`super::urdf_inertia`] for what stays exact);
//! - links fixed to the root (before the first moving joint) have no dynamic effect and are left out.

use super::urdf_inertia::{elementaries, Amount, ConstAngle, MassBlock, Num, Pose, Step};
use super::{exact_radians, Axis, Drive, Inertial, LoadOptions, Motion, Robot, RobotFileError};
use crate::sym::{Expr, Q};
use roxmltree::{Document, Node};
use std::collections::{BTreeMap, BTreeSet};
use std::f64::consts::PI;

/// A URDF joint's type.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Kind {
    Revolute,
    Continuous,
    Prismatic,
    Fixed,
    Floating,
    Planar,
}

impl Kind {
    fn name(self) -> &'static str {
        match self {
            Kind::Revolute => "revolute",
            Kind::Continuous => "continuous",
            Kind::Prismatic => "prismatic",
            Kind::Fixed => "fixed",
            Kind::Floating => "floating",
            Kind::Planar => "planar",
        }
    }
    fn moves(self) -> bool {
        self != Kind::Fixed
    }
}

/// A number as written: its exact value and its text (for notes).
#[derive(Clone, Debug)]
struct Written {
    value: Q,
    text: String,
}

/// An `<origin>`: translation and roll-pitch-yaw as written.
#[derive(Clone, Debug, Default)]
struct Origin {
    xyz: Option<[Written; 3]>,
    rpy: Option<[Written; 3]>,
}

/// An `<inertial>` block.
#[derive(Clone, Debug)]
struct UrdfInertial {
    origin: Origin,
    mass: Q,
    /// ixx iyy izz ixy iyz ixz.
    inertia: [Q; 6],
}

#[derive(Clone, Debug)]
struct Link {
    inertial: Option<UrdfInertial>,
}

#[derive(Clone, Debug)]
struct Joint {
    name: String,
    kind: Kind,
    origin: Origin,
    parent: String,
    child: String,
    axis: [Q; 3],
    /// The joint this one mimics.
    mimic: Option<String>,
    /// `<dynamics damping=".." friction=".."/>`: viscous and Coulomb friction on the joint side.
    drive: Option<Drive>,
    /// Where the joint element starts (for errors).
    at: usize,
}

/// The reading: file name for messages, the document for positions, options, notes gathered.
struct Reader<'a, 'input> {
    file: &'a str,
    /// The file's name without its directory, as notes show it.
    short: String,
    doc: &'a Document<'input>,
    options: &'a LoadOptions,
    notes: Vec<String>,
}

impl Reader<'_, '_> {
    fn err_at(&self, pos: Option<usize>, message: String) -> RobotFileError {
        let (line, column) = match pos {
            Some(p) => {
                let t = self.doc.text_pos_at(p);
                (Some(t.row as usize), Some(t.col as usize))
            }
            None => (None, None),
        };
        RobotFileError { file: self.file.to_string(), line, column, message }
    }

    fn err(&self, node: Node<'_, '_>, message: String) -> RobotFileError {
        self.err_at(Some(node.range().start), message)
    }

    /// A required attribute.
    fn attr<'n>(&self, node: Node<'n, '_>, name: &str, what: &str) -> Result<&'n str, RobotFileError> {
        node.attribute(name).ok_or_else(|| self.err(node, format!("{what}: expected a `{name}` attribute")))
    }

    /// The position of an attribute's value (or of its element).
    fn attr_pos(node: Node<'_, '_>, name: &str) -> usize {
        node.attribute_node(name).map_or(node.range().start, |a| a.range_value().start)
    }

    /// `N` numbers separated by spaces, read exactly.
    fn numbers<const N: usize>(
        &self,
        node: Node<'_, '_>,
        name: &str,
        what: &str,
    ) -> Result<Option<[Written; N]>, RobotFileError> {
        let Some(text) = node.attribute(name) else { return Ok(None) };
        let bad = || {
            self.err_at(
                Some(Self::attr_pos(node, name)),
                format!("{what} {name}: expected {N} numbers separated by spaces, found `{text}`"),
            )
        };
        let parts: Vec<&str> = text.split_whitespace().collect();
        if parts.len() != N {
            return Err(bad());
        }
        let mut out: Vec<Written> = Vec::with_capacity(N);
        for p in parts {
            let value = decimal(p).ok_or_else(bad)?;
            out.push(Written { value, text: p.to_string() });
        }
        out.try_into().map(Some).map_err(|_| bad())
    }

    /// One number.
    fn number(&self, node: Node<'_, '_>, name: &str, what: &str) -> Result<Q, RobotFileError> {
        let text = self.attr(node, name, what)?;
        decimal(text.trim()).ok_or_else(|| {
            self.err_at(Some(Self::attr_pos(node, name)), format!("{what} {name}: expected a number, found `{text}`"))
        })
    }

    fn origin(&self, parent: Node<'_, '_>, what: &str) -> Result<Origin, RobotFileError> {
        let Some(o) = child(parent, "origin") else { return Ok(Origin::default()) };
        let what = format!("{what} origin");
        Ok(Origin { xyz: self.numbers::<3>(o, "xyz", &what)?, rpy: self.numbers::<3>(o, "rpy", &what)? })
    }

    fn inertial(&self, link: Node<'_, '_>, name: &str) -> Result<Option<UrdfInertial>, RobotFileError> {
        let Some(node) = child(link, "inertial") else { return Ok(None) };
        let what = format!("link {name} inertial");
        let mass = child(node, "mass")
            .ok_or_else(|| self.err(node, format!("{what}: expected a <mass value=\"..\"/> element")))?;
        let mass = self.number(mass, "value", &format!("{what} mass"))?;
        let inertia = child(node, "inertia").ok_or_else(|| {
            self.err(node, format!("{what}: expected an <inertia ixx=\"..\" iyy=\"..\" .. /> element"))
        })?;
        let mut six: [Q; 6] = Default::default();
        for (slot, key) in six.iter_mut().zip(["ixx", "iyy", "izz", "ixy", "iyz", "ixz"]) {
            *slot = self.number(inertia, key, &format!("{what} inertia"))?;
        }
        Ok(Some(UrdfInertial { origin: self.origin(node, &what)?, mass, inertia: six }))
    }

    fn joint(&self, node: Node<'_, '_>) -> Result<Joint, RobotFileError> {
        let name = self.attr(node, "name", "joint")?.to_string();
        let what = format!("joint {name}");
        let kind_text = self.attr(node, "type", &what)?;
        let kind = match kind_text {
            "revolute" => Kind::Revolute,
            "continuous" => Kind::Continuous,
            "prismatic" => Kind::Prismatic,
            "fixed" => Kind::Fixed,
            "floating" => Kind::Floating,
            "planar" => Kind::Planar,
            other => {
                return Err(self.err_at(
                    Some(Self::attr_pos(node, "type")),
                    format!(
                        "{what}: unknown joint type `{other}`; expected revolute, continuous, prismatic, fixed, \
                         floating or planar"
                    ),
                ))
            }
        };
        let link_of = |element: &str| -> Result<String, RobotFileError> {
            let n = child(node, element)
                .ok_or_else(|| self.err(node, format!("{what}: expected a <{element} link=\"..\"/> element")))?;
            Ok(self.attr(n, "link", &format!("{what} {element}"))?.to_string())
        };
        let axis = match child(node, "axis") {
            None => [Q::one(), Q::zero(), Q::zero()],
            Some(a) => match self.numbers::<3>(a, "xyz", &format!("{what} axis"))? {
                Some(v) => v.map(|w| w.value),
                None => [Q::one(), Q::zero(), Q::zero()],
            },
        };
        let mimic = match child(node, "mimic") {
            None => None,
            Some(m) => Some(self.attr(m, "joint", &format!("{what} mimic"))?.to_string()),
        };
        let drive = match child(node, "dynamics") {
            None => None,
            Some(d) => {
                let what = format!("{what} dynamics");
                let value = |key: &str| -> Result<Q, RobotFileError> {
                    if d.attribute(key).is_none() {
                        return Ok(Q::zero());
                    }
                    let x = self.number(d, key, &what)?;
                    if x.is_negative() {
                        return Err(self.err_at(
                            Some(Self::attr_pos(d, key)),
                            format!("{what} {key}: expected a value >= 0, found {x}"),
                        ));
                    }
                    Ok(x)
                };
                let (damping, friction) = (value("damping")?, value("friction")?);
                // joint side: no gearbox in between
                Some(Drive {
                    motor_inertia: Expr::int(0),
                    gear_ratio: Expr::int(1),
                    viscous: Expr::Num(damping),
                    coulomb: [Expr::Num(friction.clone()), Expr::Num(-friction)],
                })
            }
        };
        Ok(Joint {
            drive,
            origin: self.origin(node, &what)?,
            parent: link_of("parent")?,
            child: link_of("child")?,
            kind,
            axis,
            mimic,
            at: node.range().start,
            name,
        })
    }

    /// An angle of the file, exactly; a snap to a multiple of pi is noted with `what` (`joint j origin rpy`).
    fn angle(&mut self, w: &Written, what: &str) -> ConstAngle {
        let (_, snapped) = exact_radians(&w.value, &w.text, !self.options.angles_as_written);
        match snapped {
            Some(s) => {
                let twelfths = (w.value.to_f64() * 12.0 / PI).round() as i64;
                self.notes.push(format!("{}: {what} {} read as {}", self.short, s.written, s.read_as));
                ConstAngle { pi: Q::new(twelfths, 12), radians: Q::zero() }
            }
            None => ConstAngle { pi: Q::zero(), radians: w.value.clone() },
        }
    }

    /// The steps of an origin: `Tx Ty Tz Rz(yaw) Ry(pitch) Rx(roll)`.
    fn origin_steps(&mut self, o: &Origin, what: &str) -> Vec<Step> {
        let mut out = Vec::new();
        if let Some(xyz) = &o.xyz {
            for (axis, w) in Axis::ALL.into_iter().zip(xyz) {
                out.push(Step::translation(axis, w.value.clone()));
            }
        }
        if let Some([roll, pitch, yaw]) = &o.rpy {
            let what = format!("{what} origin rpy");
            out.push(Step::rotation(Axis::Z, self.angle(yaw, &what)));
            out.push(Step::rotation(Axis::Y, self.angle(pitch, &what)));
            out.push(Step::rotation(Axis::X, self.angle(roll, &what)));
        }
        out
    }

    /// A moving joint's motion as `(turn onto the axis, the motion, the turn back)`.
    fn motion_steps(&mut self, j: &Joint, variable: usize) -> Result<(Vec<Step>, Step, Vec<Step>), RobotFileError> {
        let motion = if j.kind == Kind::Prismatic { Motion::Translation } else { Motion::Rotation };
        let joint_step = |axis| Step { motion, axis, amount: Amount::Joint(variable) };
        let nonzero: Vec<usize> = (0..3).filter(|&k| !j.axis[k].is_zero()).collect();
        if let [k] = nonzero.as_slice() {
            let axis = Axis::ALL[*k];
            if !j.axis[*k].is_negative() {
                return Ok((Vec::new(), joint_step(axis), Vec::new()));
            }
            // a half turn about another axis reverses this one
            let about = if axis == Axis::Z { Axis::X } else { Axis::Z };
            let half = ConstAngle { pi: Q::one(), radians: Q::zero() };
            let turn = Step::rotation(about, half);
            return Ok((vec![turn.clone()], joint_step(axis), vec![turn.inverse()]));
        }
        if nonzero.is_empty() {
            return Err(self.err_at(Some(j.at), format!("joint {}: the axis 0 0 0 has no direction", j.name)));
        }
        // z turned onto the unit axis (sin t cos f, sin t sin f, cos t) by Rz(f) Ry(t)
        let [x, y, z] = j.axis.clone().map(|v| v.to_f64());
        let theta = (x.hypot(y)).atan2(z);
        let phi = y.atan2(x);
        if !(theta.is_finite() && phi.is_finite()) {
            return Err(self.err_at(Some(j.at), format!("joint {}: the axis has no finite direction", j.name)));
        }
        let what = format!("joint {} axis", j.name);
        let mut turn = Vec::new();
        for (axis, value) in [(Axis::Z, phi), (Axis::Y, theta)] {
            let text = format!("{value}");
            let value = Q::parse_decimal(&text).unwrap_or_else(Q::zero);
            let angle = self.angle(&Written { value, text }, &what);
            turn.push(Step::rotation(axis, angle));
        }
        let back = turn.iter().rev().map(Step::inverse).collect();
        Ok((turn, joint_step(Axis::Z), back))
    }
}

/// The links and joints of a URDF, checked to form one tree.
struct Tree {
    links: BTreeMap<String, Link>,
    /// Link names in the file's order (for messages).
    link_order: Vec<String>,
    joints: Vec<Joint>,
    /// The joint whose child each link is.
    parent_of: BTreeMap<String, usize>,
    /// The joints whose parent each link is.
    children_of: BTreeMap<String, Vec<usize>>,
    /// The one link that is no joint's child.
    root: String,
}

impl Tree {
    /// The `<link>` and `<joint>` children of `<robot>` (a `<transmission>` has `<joint>` elements of its own),
    /// checked: names unique, every joint's links defined, one parent per link, one root, nothing unreachable.
    fn read(reader: &Reader<'_, '_>, robot: Node<'_, '_>) -> Result<Tree, RobotFileError> {
        let mut links: BTreeMap<String, Link> = BTreeMap::new();
        let mut link_order: Vec<String> = Vec::new();
        let mut joints: Vec<Joint> = Vec::new();
        for node in robot.children().filter(Node::is_element) {
            match node.tag_name().name() {
                "link" => {
                    let name = reader.attr(node, "name", "link")?.to_string();
                    let link = Link { inertial: reader.inertial(node, &name)? };
                    if links.insert(name.clone(), link).is_some() {
                        return Err(reader.err(node, format!("link {name} is defined twice")));
                    }
                    link_order.push(name);
                }
                "joint" => {
                    let j = reader.joint(node)?;
                    if joints.iter().any(|k| k.name == j.name) {
                        return Err(reader.err(node, format!("joint {} is defined twice", j.name)));
                    }
                    joints.push(j);
                }
                _ => {}
            }
        }
        if links.is_empty() {
            return Err(reader.err(robot, "the robot has no <link>: a URDF describes links joined by joints".into()));
        }
        let mut parent_of: BTreeMap<String, usize> = BTreeMap::new();
        let mut children_of: BTreeMap<String, Vec<usize>> = BTreeMap::new();
        for (k, j) in joints.iter().enumerate() {
            for (end, link) in [("parent", &j.parent), ("child", &j.child)] {
                if !links.contains_key(link) {
                    return Err(
                        reader.err_at(Some(j.at), format!("joint {}: its {end} link {link} is not defined", j.name))
                    );
                }
            }
            if let Some(&other) = parent_of.get(&j.child) {
                return Err(reader.err_at(
                    Some(j.at),
                    format!(
                        "link {} has two parent joints, {} and {}: a URDF is a tree (closed loops are not supported)",
                        j.child, joints[other].name, j.name
                    ),
                ));
            }
            parent_of.insert(j.child.clone(), k);
            children_of.entry(j.parent.clone()).or_default().push(k);
        }
        let roots: Vec<&str> = link_order.iter().map(String::as_str).filter(|l| !parent_of.contains_key(*l)).collect();
        let root = match roots.as_slice() {
            [r] => (*r).to_string(),
            [] => {
                return Err(reader.err(
                    robot,
                    "no root link: every link is the child of a joint, so the joints form a loop (not supported)"
                        .into(),
                ))
            }
            many => {
                return Err(reader.err(
                    robot,
                    format!(
                        "the links do not form one tree: several root links ({}); join them by joints",
                        many.join(", ")
                    ),
                ))
            }
        };
        let tree = Tree { links, link_order, joints, parent_of, children_of, root };
        let mut reached: BTreeSet<&str> = BTreeSet::new();
        let mut stack = vec![tree.root.as_str()];
        while let Some(l) = stack.pop() {
            if reached.insert(l) {
                stack.extend(tree.below(l).map(|k| tree.joints[k].child.as_str()));
            }
        }
        if reached.len() != tree.links.len() {
            let lost: Vec<&str> = tree.link_order.iter().map(String::as_str).filter(|l| !reached.contains(l)).collect();
            return Err(reader.err(
                robot,
                format!(
                    "links {} are joined in a loop, not to the root link {} (loops are not supported)",
                    lost.join(", "),
                    tree.root
                ),
            ));
        }
        Ok(tree)
    }

    /// The joints whose parent is `link`.
    fn below<'t>(&'t self, link: &str) -> impl Iterator<Item = usize> + 't {
        self.children_of.get(link).into_iter().flatten().copied()
    }

    /// Whether any joint below `link` moves.
    fn moves_below(&self, link: &str) -> bool {
        let mut stack = vec![link];
        while let Some(l) = stack.pop() {
            for k in self.below(l) {
                if self.joints[k].kind.moves() {
                    return true;
                }
                stack.push(&self.joints[k].child);
            }
        }
        false
    }

    /// Whether `link` or a link below it has an `<inertial>`.
    fn mass_below(&self, link: &str) -> bool {
        let mut stack = vec![link];
        while let Some(l) = stack.pop() {
            if self.links.get(l).is_some_and(|x| x.inertial.is_some()) {
                return true;
            }
            stack.extend(self.below(l).map(|k| self.joints[k].child.as_str()));
        }
        false
    }

    /// The tip link: the option's, or the single link where the moving joints end (noted).
    fn tip(&self, reader: &mut Reader<'_, '_>, robot: Node<'_, '_>) -> Result<String, RobotFileError> {
        match &reader.options.tip {
            Some(t) if self.links.contains_key(t) => Ok(t.clone()),
            Some(t) => Err(reader
                .err(robot, format!("tip {t}: there is no link {t} (the links are {})", self.link_order.join(", ")))),
            None => {
                let ends: Vec<&str> = self
                    .joints
                    .iter()
                    .filter(|j| j.kind.moves() && !self.moves_below(&j.child))
                    .map(|j| j.child.as_str())
                    .collect();
                match ends.as_slice() {
                    [one] => {
                        reader.notes.push(format!(
                            "{}: the chain runs from {} to {one}, the end of the moving joints (choose another tip \
                             link with --tip)",
                            reader.short, self.root
                        ));
                        Ok((*one).to_string())
                    }
                    [] => Err(reader
                        .err(robot, "no moving joint: every joint is fixed, so there is nothing to derive".into())),
                    many => Err(reader.err(
                        robot,
                        format!(
                            "the moving joints end in several links ({}): choose the tip with --tip LINK (in the \
                             macro, `tip: \"LINK\"`)",
                            many.join(", ")
                        ),
                    )),
                }
            }
        }
    }

    /// The joints from the root to `tip`, checked: at least one moves, none that moves is floating, planar or
    /// a mimic.
    fn chain(&self, reader: &Reader<'_, '_>, robot: Node<'_, '_>, tip: &str) -> Result<Vec<usize>, RobotFileError> {
        let mut path: Vec<usize> = Vec::new();
        let mut at = tip;
        while let Some(&k) = self.parent_of.get(at) {
            path.push(k);
            at = &self.joints[k].parent;
        }
        path.reverse();
        if !path.iter().any(|&k| self.joints[k].kind.moves()) {
            return Err(reader.err(
                robot,
                format!(
                    "no moving joint between the root link {} and the tip {tip}: choose another tip with --tip",
                    self.root
                ),
            ));
        }
        for j in path.iter().map(|&k| &self.joints[k]).filter(|j| j.kind.moves()) {
            if matches!(j.kind, Kind::Floating | Kind::Planar) {
                return Err(reader.err_at(
                    Some(j.at),
                    format!(
                        "joint {} is {}: a serial chain is made of revolute, continuous, prismatic and fixed joints \
                         (choose a tip before it with --tip)",
                        j.name,
                        j.kind.name()
                    ),
                ));
            }
            if let Some(m) = &j.mimic {
                return Err(reader.err_at(
                    Some(j.at),
                    format!(
                        "joint {} mimics joint {m}: a mimic joint on the chain has no variable of its own (not \
                         supported; choose a tip before it with --tip)",
                        j.name
                    ),
                ));
            }
        }
        Ok(path)
    }

    /// The inertial data of the body moved by chain joint `k`, in its frame (`to_link` maps it to the joint's
    /// child link): that link and every link below it up to the next moving joint of `chain`, merged. Moving
    /// joints off the chain on the way are taken at 0 (noted); branches without mass are not walked.
    fn body(
        &self,
        reader: &mut Reader<'_, '_>,
        robot: Node<'_, '_>,
        k: usize,
        to_link: Pose,
        chain: &[usize],
        tip: &str,
    ) -> Result<Option<Inertial>, RobotFileError> {
        let label = &self.joints[k].name;
        let mut blocks: Vec<MassBlock> = Vec::new();
        let mut stack: Vec<(&str, Pose)> = vec![(&self.joints[k].child, to_link)];
        while let Some((link, pose)) = stack.pop() {
            if let Some(inertial) = self.links.get(link).and_then(|l| l.inertial.as_ref()) {
                let frame = pose.then_steps(&reader.origin_steps(&inertial.origin, &format!("link {link} inertial")));
                let [xx, yy, zz, xy, yz, xz] = inertial.inertia.clone().map(Num::Exact);
                let block = MassBlock {
                    mass: Num::Exact(inertial.mass.clone()),
                    com: std::array::from_fn(|_| Num::zero()),
                    inertia: [[xx, xy.clone(), xz.clone()], [xy, yy, yz.clone()], [xz, yz, zz]],
                };
                blocks.push(block.moved(&frame));
            }
            for c in self.below(link) {
                let j = &self.joints[c];
                if !j.kind.moves() || !chain.contains(&c) {
                    if j.kind.moves() {
                        reader.notes.push(format!(
                            "{}: joint {} ({}, off the chain to {tip}) locked at 0; link {} is merged into the body \
                             of joint {label}",
                            reader.short,
                            j.name,
                            j.kind.name(),
                            j.child
                        ));
                    }
                    if self.mass_below(&j.child) {
                        let at = pose.then_steps(&reader.origin_steps(&j.origin, &format!("joint {}", j.name)));
                        stack.push((&j.child, at));
                    }
                }
            }
        }
        MassBlock::merge(&blocks)
            .map(|m| m.to_inertial())
            .transpose()
            .map_err(|why| reader.err(robot, format!("the body of joint {label}: {why}")))
    }
}

/// A decimal read exactly; `None` for text that is not one, or whose exponent is beyond any physical quantity
/// (`1e999999999` would otherwise be a billion-digit integer).
fn decimal(text: &str) -> Option<Q> {
    if let Some((_, exponent)) = text.split_once(['e', 'E']) {
        if exponent.parse::<i32>().map_or(true, |e| e.abs() > 400) {
            return None;
        }
    }
    Q::parse_decimal(text)
}

/// The first child element named `name`.
fn child<'a, 'input>(node: Node<'a, 'input>, name: &str) -> Option<Node<'a, 'input>> {
    node.children().find(|c| c.is_element() && c.tag_name().name() == name)
}

/// Reads a robot from the text of a URDF file; `file` names it in messages, `options.tip` chooses the tip link.
///
/// # Errors
/// A [`RobotFileError`] naming the file, the line, the joint or link and what was expected: the text is not
/// XML or not a `<robot>`, a joint names a link that does not exist, the links do not form a tree (a link with
/// two parents, a loop, several roots), `--tip` names no link, the tip is ambiguous (the candidates are listed),
/// there is no moving joint up to the tip, or a floating, planar or mimic joint is on the chain. A link without
/// `<inertial>` is not an error: its body has no inertial data, and only dynamics will ask for it.
///
/// # Example
/// ```
/// use kingen::robot::{parse_urdf, LoadOptions};
/// let urdf = r#"<robot name="arm">
///   <link name="base"/> <link name="upper"/>
///   <joint name="shoulder" type="revolute">
///     <parent link="base"/> <child link="upper"/>
///     <origin xyz="0 0 0.3" rpy="0 1.57079632679 0"/> <axis xyz="0 1 0"/>
///   </joint>
/// </robot>"#;
/// let r = parse_urdf(urdf, "arm.urdf", &LoadOptions::default()).unwrap();
/// let chain: Vec<String> = r.chain.unwrap().iter().map(|e| e.to_string()).collect();
/// assert_eq!(chain.join(" "), "Tz(0.3) Ry(pi/2) Ry(q1)");
/// assert_eq!(r.joint_labels, ["shoulder"]);
/// assert_eq!(r.notes[0], "arm.urdf: joints q1 = shoulder");
/// assert_eq!(r.notes.last().unwrap(), "arm.urdf: joint shoulder origin rpy 1.57079632679 read as pi/2");
/// ```
pub fn parse_urdf(text: &str, file: &str, options: &LoadOptions) -> Result<Robot, RobotFileError> {
    let not_urdf = |line: Option<usize>, column: Option<usize>, why: String| RobotFileError {
        file: file.to_string(),
        line,
        column,
        message: format!("not a URDF file: {why}"),
    };
    let parse_options = roxmltree::ParsingOptions { allow_dtd: true, ..roxmltree::ParsingOptions::default() };
    let doc = Document::parse_with_options(text, parse_options).map_err(|e| {
        let p = e.pos();
        not_urdf(Some(p.row as usize), Some(p.col as usize), format!("the XML does not parse: {e}"))
    })?;
    let root = doc.root_element();
    if root.tag_name().name() != "robot" {
        let p = doc.text_pos_at(root.range().start);
        return Err(not_urdf(
            Some(p.row as usize),
            Some(p.col as usize),
            format!("expected a <robot> element at the top, found <{}>", root.tag_name().name()),
        ));
    }
    let short = std::path::Path::new(file).file_name().map_or(file.to_string(), |s| s.to_string_lossy().into_owned());
    let mut reader = Reader { file, short, doc: &doc, options, notes: Vec::new() };

    let tree = Tree::read(&reader, root)?;
    let tip = tree.tip(&mut reader, root)?;
    let path = tree.chain(&reader, root, &tip)?;
    let moving: Vec<usize> = path.iter().copied().filter(|&k| tree.joints[k].kind.moves()).collect();

    // the chain's steps; each moving joint's turn back after its motion maps its body frame to its child link
    let mut steps: Vec<Step> = Vec::new();
    let mut body_to_link: Vec<Pose> = Vec::new();
    for &k in &path {
        let j = &tree.joints[k];
        steps.extend(reader.origin_steps(&j.origin, &format!("joint {}", j.name)));
        if j.kind.moves() {
            let (turn, motion, back) = reader.motion_steps(j, body_to_link.len() + 1)?;
            steps.extend(turn);
            steps.push(motion);
            body_to_link.push(Pose::identity().then_steps(&back));
            steps.extend(back);
        }
    }
    let mut drives: Vec<Option<Drive>> = moving.iter().map(|&k| tree.joints[k].drive.clone()).collect();
    if drives.iter().all(|d| d.as_ref().is_none_or(Drive::is_none)) {
        drives.clear();
    }
    let mut chain_inertial: Vec<Option<Inertial>> = Vec::new();
    for (k, to_link) in moving.iter().zip(body_to_link) {
        chain_inertial.push(tree.body(&mut reader, root, *k, to_link, &path, &tip)?);
    }
    let root_link = &tree.root;
    let joints = &tree.joints;

    let labels: Vec<String> = moving.iter().map(|&k| joints[k].name.clone()).collect();
    let numbering: Vec<String> = labels.iter().enumerate().map(|(i, l)| format!("q{} = {l}", i + 1)).collect();
    let mut notes = vec![format!("{}: joints {}", reader.short, numbering.join(", "))];
    notes.append(&mut reader.notes);
    let mut seen = BTreeSet::new();
    notes.retain(|n| seen.insert(n.clone()));
    let name = root.attribute("name").map_or_else(
        || std::path::Path::new(file).file_stem().map_or("robot".into(), |s| s.to_string_lossy().into_owned()),
        str::to_string,
    );
    Ok(Robot {
        description: format!("{name} from the URDF {}, the chain from {root_link} to {tip}", reader.short),
        name,
        convention: super::Convention::Standard,
        joints: Vec::new(),
        chain: Some(elementaries(&steps)),
        gravity: [Expr::int(0), Expr::int(0), Expr::Num(Q::new(-981, 100))],
        base: None,
        tool: None,
        chain_inertial,
        drives,
        joint_labels: labels,
        notes,
    })
}
