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
use super::{exact_radians, Axis, Inertial, LoadOptions, Motion, Robot, RobotFileError};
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
            let value = Q::parse_decimal(p).ok_or_else(bad)?;
            out.push(Written { value, text: p.to_string() });
        }
        out.try_into().map(Some).map_err(|_| bad())
    }

    /// One number.
    fn number(&self, node: Node<'_, '_>, name: &str, what: &str) -> Result<Q, RobotFileError> {
        let text = self.attr(node, name, what)?;
        Q::parse_decimal(text.trim()).ok_or_else(|| {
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
        Ok(Joint {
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
///     <origin xyz="0 0 0.3" rpy="0 1.5707963 0"/> <axis xyz="0 1 0"/>
///   </joint>
/// </robot>"#;
/// let r = parse_urdf(urdf, "arm.urdf", &LoadOptions::default()).unwrap();
/// let chain: Vec<String> = r.chain.unwrap().iter().map(|e| e.to_string()).collect();
/// assert_eq!(chain.join(" "), "Tz(0.3) Ry(pi/2) Ry(q1)");
/// assert_eq!(r.joint_labels, ["shoulder"]);
/// assert_eq!(r.notes[0], "arm.urdf: joint shoulder origin rpy 1.5707963 read as pi/2");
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

    // links and joints, direct children of <robot> (a <transmission> has <joint> elements of its own)
    let mut links: BTreeMap<String, Link> = BTreeMap::new();
    let mut link_order: Vec<String> = Vec::new();
    let mut joints: Vec<Joint> = Vec::new();
    for node in root.children().filter(Node::is_element) {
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
        return Err(reader.err(root, "the robot has no <link>: a URDF describes links joined by joints".into()));
    }

    // the tree: each link has at most one parent joint, one root, everything reachable from it
    let mut parent_of: BTreeMap<&str, usize> = BTreeMap::new();
    let mut children_of: BTreeMap<&str, Vec<usize>> = BTreeMap::new();
    for (k, j) in joints.iter().enumerate() {
        for (end, link) in [("parent", &j.parent), ("child", &j.child)] {
            if !links.contains_key(link) {
                return Err(
                    reader.err_at(Some(j.at), format!("joint {}: its {end} link {link} is not defined", j.name))
                );
            }
        }
        if let Some(&other) = parent_of.get(j.child.as_str()) {
            return Err(reader.err_at(
                Some(j.at),
                format!(
                    "link {} has two parent joints, {} and {}: a URDF is a tree (closed loops are not supported)",
                    j.child, joints[other].name, j.name
                ),
            ));
        }
        parent_of.insert(&j.child, k);
        children_of.entry(&j.parent).or_default().push(k);
    }
    let roots: Vec<&str> = link_order.iter().map(String::as_str).filter(|l| !parent_of.contains_key(l)).collect();
    let root_link = match roots.as_slice() {
        [r] => *r,
        [] => {
            return Err(reader.err(
                root,
                "no root link: every link is the child of a joint, so the joints form a loop (not supported)".into(),
            ))
        }
        many => {
            return Err(reader.err(
                root,
                format!(
                    "the links do not form one tree: several root links ({}); join them by joints",
                    many.join(", ")
                ),
            ))
        }
    };
    let mut reached: BTreeSet<&str> = BTreeSet::new();
    let mut stack = vec![root_link];
    while let Some(l) = stack.pop() {
        if reached.insert(l) {
            stack.extend(children_of.get(l).into_iter().flatten().map(|&k| joints[k].child.as_str()));
        }
    }
    if reached.len() != links.len() {
        let lost: Vec<&str> = link_order.iter().map(String::as_str).filter(|l| !reached.contains(l)).collect();
        return Err(reader.err(
            root,
            format!(
                "links {} are joined in a loop, not to the root link {root_link} (loops are not supported)",
                lost.join(", ")
            ),
        ));
    }

    // the tip, and the chain from the root to it
    let subtree_moves = |link: &str| -> bool {
        let mut stack = vec![link];
        while let Some(l) = stack.pop() {
            for &k in children_of.get(l).into_iter().flatten() {
                if joints[k].kind.moves() {
                    return true;
                }
                stack.push(&joints[k].child);
            }
        }
        false
    };
    let tip: String =
        match &options.tip {
            Some(t) if links.contains_key(t) => t.clone(),
            Some(t) => {
                return Err(reader
                    .err(root, format!("tip {t}: there is no link {t} (the links are {})", link_order.join(", "))))
            }
            None => {
                let candidates: Vec<&str> = joints
                    .iter()
                    .filter(|j| j.kind.moves() && !subtree_moves(&j.child))
                    .map(|j| j.child.as_str())
                    .collect();
                match candidates.as_slice() {
                    [one] => {
                        reader.notes.push(format!(
                        "{}: the chain runs from {root_link} to {one}, the end of the moving joints (choose another \
                         tip link with --tip)",
                        reader.short
                    ));
                        (*one).to_string()
                    }
                    [] => {
                        return Err(reader
                            .err(root, "no moving joint: every joint is fixed, so there is nothing to derive".into()))
                    }
                    many => {
                        return Err(reader.err(
                            root,
                            format!(
                                "the moving joints end in several links ({}): choose the tip with --tip LINK (in the \
                             macro, `tip: \"LINK\"`)",
                                many.join(", ")
                            ),
                        ))
                    }
                }
            }
        };
    let mut path: Vec<usize> = Vec::new();
    let mut at = tip.as_str();
    while let Some(&k) = parent_of.get(at) {
        path.push(k);
        at = &joints[k].parent;
    }
    path.reverse();
    let on_chain: BTreeSet<usize> = path.iter().copied().collect();
    let moving: Vec<usize> = path.iter().copied().filter(|&k| joints[k].kind.moves()).collect();
    if moving.is_empty() {
        return Err(reader.err(
            root,
            format!(
                "no moving joint between the root link {root_link} and the tip {tip}: choose another tip with --tip"
            ),
        ));
    }
    for &k in &moving {
        let j = &joints[k];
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

    // the chain's steps; each moving joint's turn back after its motion maps its body frame to its child link
    let mut steps: Vec<Step> = Vec::new();
    let mut body_to_link: Vec<Pose> = Vec::new();
    for &k in &path {
        let j = joints[k].clone();
        steps.extend(reader.origin_steps(&j.origin, &format!("joint {}", j.name)));
        if j.kind.moves() {
            let (turn, motion, back) = reader.motion_steps(&j, body_to_link.len() + 1)?;
            steps.extend(turn);
            steps.push(motion);
            body_to_link.push(Pose::identity().then_steps(&back));
            steps.extend(back);
        }
    }

    // each moving body: its child link and everything rigidly attached to it, up to the next moving chain joint
    let has_mass_below = |link: &str| -> bool {
        let mut stack = vec![link];
        while let Some(l) = stack.pop() {
            if links[l].inertial.is_some() {
                return true;
            }
            stack.extend(children_of.get(l).into_iter().flatten().map(|&k| joints[k].child.as_str()));
        }
        false
    };
    let mut chain_inertial: Vec<Option<Inertial>> = Vec::new();
    for (b, &k) in moving.iter().enumerate() {
        let label = &joints[k].name;
        let mut blocks: Vec<MassBlock> = Vec::new();
        let mut stack: Vec<(String, Pose)> = vec![(joints[k].child.clone(), body_to_link[b].clone())];
        while let Some((link, pose)) = stack.pop() {
            if let Some(inertial) = links[&link].inertial.clone() {
                let what = format!("link {link} inertial");
                let frame = pose.then_steps(&reader.origin_steps(&inertial.origin, &what));
                let [xx, yy, zz, xy, yz, xz] = inertial.inertia.map(Num::Exact);
                let block = MassBlock {
                    mass: Num::Exact(inertial.mass),
                    com: std::array::from_fn(|_| Num::zero()),
                    inertia: [[xx, xy.clone(), xz.clone()], [xy, yy, yz.clone()], [xz, yz, zz]],
                };
                blocks.push(block.moved(&frame));
            }
            for &c in children_of.get(link.as_str()).into_iter().flatten() {
                let j = joints[c].clone();
                if on_chain.contains(&c) && j.kind.moves() {
                    continue; // the next body
                }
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
                if !has_mass_below(&j.child) {
                    continue;
                }
                let at = pose.then_steps(&reader.origin_steps(&j.origin, &format!("joint {}", j.name)));
                stack.push((j.child.clone(), at));
            }
        }
        let merged = MassBlock::merge(&blocks)
            .map(|m| m.to_inertial())
            .transpose()
            .map_err(|why| reader.err(root, format!("the body of joint {label}: {why}")))?;
        chain_inertial.push(merged);
    }

    let mut notes = std::mem::take(&mut reader.notes);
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
        joint_labels: moving.iter().map(|&k| joints[k].name.clone()).collect(),
        notes,
    })
}
