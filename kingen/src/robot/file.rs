//! The TOML robot file, read with every error located: file, line, column, field, what was expected.
//!
//! Numbers are taken from the file's own text, so `0.4318` is exactly 4318/10000 and never a rounded binary
//! float; expression strings (`"pi/2"`, `"a2"`, `"L1/2"`, `"-90deg"`) go through the expression parser.
//!
//! Angles (`alpha`, `theta`, a revolute joint's `offset`, a chain's rotations): `angles = "degrees"` at the top
//! makes every number in them degrees (`alpha = -90`; `Rz(q1 + 90)` is `q1 + pi/2`: joint variables, `pi` and
//! `deg`-suffixed numbers keep their own meaning); otherwise they are radians, and a decimal within 1e-8 of a
//! multiple of pi/12 (`1.5707963267948966`, as exporters write pi/2) is read as that multiple, with a note in
//! [`Robot::notes`] — unless `angles_as_written = true` (or [`LoadOptions::angles_as_written`]) keeps it.
//!
//! # Chains with masses
//!
//! A DH table carries each link's `mass`, `com` and `inertia` in its `[[joint]]` row. A robot given as a
//! `chain` carries them in `[[body]]` tables, the same three fields with the same meaning: body `i` is the link
//! joint `i` moves, described in frame `i` of the chain, the pose right after joint `i`'s motion (the fixed
//! motions after `Rz(q_i)` up to the next joint belong to body `i`, and its data is written in the frame before
//! them):
//!
//! ```toml
//! chain = "Rz(q1) Tx(0.5) Rz(q2) Tx(0.4)"
//!
//! [[body]]                              # body 1, in the frame right after Rz(q1)
//! mass = 2.0
//! com = [0.25, 0, 0]
//! inertia = [0, 0.04, 0.04, 0, 0, 0]    # [Ixx, Iyy, Izz, Ixy, Iyz, Ixz] about the COM
//!
//! [[body]]                              # body 2
//! mass = "m2"
//! com = ["lc2", 0, 0]
//! ```
//!
//! Either one `[[body]]` per joint, in joint order (an empty `[[body]]` is a massless link), or each with
//! `joint = k` (1-based) saying which joint's body it is, the bodies not given being massless. `com` and
//! `inertia` default to zero and need a `mass`. A `[[body]]` in a DH-table file, a count that does not match the
//! chain's joints, a joint number out of range or given twice, are errors at the line of the table.

use super::{
    parse_chain, read_angle, AngleReading, Convention, Drive, Elementary, Inertial, Joint, JointKind, LoadOptions,
    Motion, Robot,
};
use crate::sym::{parse, Expr, Name, Q};
use serde::Deserialize;
use std::cell::RefCell;
use std::fmt;
use std::ops::Range;
use toml::Spanned;

/// A located problem in a robot file.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RobotFileError {
    /// The file (or built-in robot) it came from.
    pub file: String,
    /// 1-based line, when known.
    pub line: Option<usize>,
    /// 1-based column, when known.
    pub column: Option<usize>,
    /// What is wrong and what was expected.
    pub message: String,
}

impl fmt::Display for RobotFileError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match (self.line, self.column) {
            (Some(l), Some(c)) => write!(f, "{}:{l}:{c}: {}", self.file, self.message),
            (Some(l), None) => write!(f, "{}:{l}: {}", self.file, self.message),
            _ => write!(f, "{}: {}", self.file, self.message),
        }
    }
}
impl std::error::Error for RobotFileError {}

type Cell = Spanned<toml::Value>;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct FileRobot {
    name: Option<String>,
    description: Option<String>,
    convention: Option<Spanned<String>>,
    gravity: Option<Spanned<Vec<Cell>>>,
    base: Option<Spanned<Vec<Spanned<Vec<Cell>>>>>,
    tool: Option<Spanned<Vec<Spanned<Vec<Cell>>>>>,
    chain: Option<Spanned<String>>,
    angles: Option<Spanned<String>>,
    angles_as_written: Option<bool>,
    #[serde(default)]
    joint: Vec<Spanned<FileJoint>>,
    #[serde(default)]
    body: Vec<Spanned<FileBody>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct FileJoint {
    #[serde(rename = "type")]
    kind: Spanned<String>,
    a: Option<Cell>,
    alpha: Option<Cell>,
    d: Option<Cell>,
    theta: Option<Cell>,
    offset: Option<Cell>,
    mass: Option<Cell>,
    com: Option<Spanned<Vec<Cell>>>,
    inertia: Option<Spanned<Vec<Cell>>>,
    motor_inertia: Option<Cell>,
    gear_ratio: Option<Cell>,
    viscous_friction: Option<Cell>,
    coulomb_friction: Option<Spanned<Vec<Cell>>>,
}

/// A `[[body]]` table: the inertial data of one moving body of a `chain`.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct FileBody {
    joint: Option<Cell>,
    mass: Option<Cell>,
    com: Option<Spanned<Vec<Cell>>>,
    inertia: Option<Spanned<Vec<Cell>>>,
    motor_inertia: Option<Cell>,
    gear_ratio: Option<Cell>,
    viscous_friction: Option<Cell>,
    coulomb_friction: Option<Spanned<Vec<Cell>>>,
}

/// The drive fields of a `[[joint]]` or `[[body]]` table.
struct DriveCells<'a> {
    motor_inertia: &'a Option<Cell>,
    gear_ratio: &'a Option<Cell>,
    viscous_friction: &'a Option<Cell>,
    coulomb_friction: &'a Option<Spanned<Vec<Cell>>>,
}

struct Ctx<'a> {
    file: &'a str,
    text: &'a str,
    reading: AngleReading,
    /// `(written, read as, where)` of every decimal read as a multiple of pi.
    snapped: RefCell<Vec<(String, String, String)>>,
}

impl Ctx<'_> {
    fn err(&self, span: Option<Range<usize>>, message: String) -> RobotFileError {
        let (line, column) = match span {
            Some(s) => {
                let before = &self.text[..s.start.min(self.text.len())];
                let line = before.matches('\n').count() + 1;
                let column = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
                (Some(line), Some(column))
            }
            None => (None, None),
        };
        RobotFileError { file: self.file.to_string(), line, column, message }
    }

    /// A constant: as [`Ctx::raw_value`], and free of joint variables (`d = "q1 + q1"` would make a fixed
    /// offset move with joint 1).
    fn value(&self, cell: &Cell, what: &str) -> Result<Expr, RobotFileError> {
        let e = self.raw_value(cell, what)?;
        let mut joint_variable = None;
        e.visit(&mut |x| {
            let names: Vec<Name> = match x {
                Expr::Sym(n) => vec![*n],
                Expr::Cos(a) | Expr::Sin(a) => a.terms().iter().map(|(n, _)| *n).collect(),
                _ => Vec::new(),
            };
            joint_variable = joint_variable.or(names.into_iter().find(|n| n.joint_index().is_some()));
        });
        match joint_variable {
            Some(q) => Err(self.err(
                Some(cell.span()),
                format!(
                    "{what}: `{q}` is a joint variable; a constant parameter cannot depend on it (use another name)"
                ),
            )),
            None => Ok(e),
        }
    }

    /// A number (exactly as written) or an expression string.
    fn raw_value(&self, cell: &Cell, what: &str) -> Result<Expr, RobotFileError> {
        let span = cell.span();
        match cell.get_ref() {
            toml::Value::Integer(_) | toml::Value::Float(_) => {
                let raw = self.text[span.clone()].replace('_', "");
                Q::parse_decimal(&raw)
                    .map(Expr::Num)
                    .ok_or_else(|| self.err(Some(span), format!("{what}: `{raw}` is not a finite number")))
            }
            toml::Value::String(s) => parse(s)
                .map_err(|e| self.err(Some(span), format!("{what}: cannot read the expression {}: {e}", excerpt(s)))),
            other => Err(self.err(
                Some(span),
                format!(
                    "{what}: expected a number or an expression string such as \"pi/2\", found {}",
                    other.type_str()
                ),
            )),
        }
    }

    /// An angle field: as [`Ctx::value`], then read as an angle by [`Ctx::angle_of`].
    fn angle(&self, cell: &Cell, what: &str) -> Result<Expr, RobotFileError> {
        let e = self.value(cell, what)?;
        let written = match cell.get_ref() {
            toml::Value::String(s) => s.clone(),
            _ => self.text[cell.span()].replace('_', ""),
        };
        Ok(self.angle_of(e, &written, what))
    }

    /// The angle `e` read by [`read_angle`], each decimal read as a multiple of pi recorded for a note.
    fn angle_of(&self, e: Expr, written: &str, what: &str) -> Expr {
        let (e, snapped) = read_angle(&e, written, self.reading);
        if let Some(snap) = snapped {
            self.snapped.borrow_mut().push((snap.written, snap.read_as, what.to_string()));
        }
        e
    }

    /// One note per decimal read as a multiple of pi, naming where it occurs.
    fn notes(&self) -> Vec<String> {
        let mut grouped: Vec<(String, String, Vec<String>)> = Vec::new();
        for (written, read_as, place) in self.snapped.borrow().iter() {
            match grouped.iter_mut().find(|(w, r, _)| w == written && r == read_as) {
                Some((_, _, places)) => places.push(place.clone()),
                None => grouped.push((written.clone(), read_as.clone(), vec![place.clone()])),
            }
        }
        grouped
            .into_iter()
            .map(|(w, r, places)| format!("{}: {w} read as {r} ({})", self.file, places.join("; ")))
            .collect()
    }

    fn vector<const N: usize>(&self, cells: &Spanned<Vec<Cell>>, what: &str) -> Result<[Expr; N], RobotFileError> {
        let v = cells.get_ref();
        if v.len() != N {
            return Err(self.err(Some(cells.span()), format!("{what}: expected {N} values, found {}", v.len())));
        }
        let mut out: [Expr; N] = std::array::from_fn(|_| Expr::int(0));
        for (i, c) in v.iter().enumerate() {
            out[i] = self.value(c, &format!("{what}[{}]", i + 1))?;
        }
        Ok(out)
    }

    /// A joint's motor and friction (Robotics Toolbox conventions, motor side; see [`Drive`]), `None` when no
    /// field is given. Numbers are checked for sense: no negative inertia or viscous friction, no zero gear
    /// ratio, Coulomb friction `[Tc+ >= 0, Tc- <= 0]`.
    fn drive(&self, cells: &DriveCells<'_>, what: &str) -> Result<Option<Drive>, RobotFileError> {
        let DriveCells { motor_inertia, gear_ratio, viscous_friction, coulomb_friction } = cells;
        if motor_inertia.is_none() && gear_ratio.is_none() && viscous_friction.is_none() && coulomb_friction.is_none() {
            return Ok(None);
        }
        let number = |c: &Option<Cell>, name: &str, default: i64, ok: &dyn Fn(&Q) -> bool, expected: &str| {
            let Some(c) = c else { return Ok(Expr::int(default)) };
            let e = self.value(c, &format!("{what}, field `{name}`"))?;
            match &e {
                Expr::Num(x) if !ok(x) => {
                    Err(self.err(Some(c.span()), format!("{what}, field `{name}`: expected {expected}, found {x}")))
                }
                _ => Ok(e),
            }
        };
        let motor_inertia =
            number(motor_inertia, "motor_inertia", 0, &|x| !x.is_negative(), "a rotor inertia >= 0 (kg m^2)")?;
        let gear_ratio = number(gear_ratio, "gear_ratio", 1, &|x| !x.is_zero(), "a non-zero gear ratio")?;
        let viscous = number(
            viscous_friction,
            "viscous_friction",
            0,
            &|x| !x.is_negative(),
            "a viscous coefficient >= 0 (N m s/rad, motor side)",
        )?;
        let coulomb = match coulomb_friction {
            None => Default::default(),
            Some(c) => {
                let [plus, minus] = self.vector::<2>(c, &format!("{what}, field `coulomb_friction` [Tc+, Tc-]"))?;
                let wrong = matches!(&plus, Expr::Num(x) if x.is_negative())
                    || matches!(&minus, Expr::Num(x) if !x.is_negative() && !x.is_zero());
                if wrong {
                    return Err(self.err(
                        Some(c.span()),
                        format!(
                            "{what}, field `coulomb_friction`: expected [Tc+, Tc-] with Tc+ >= 0 and Tc- <= 0 (the \
                             friction opposes the motion), found [{}, {}]",
                            crate::sym::text(&plus),
                            crate::sym::text(&minus)
                        ),
                    ));
                }
                [plus, minus]
            }
        };
        Ok(Some(Drive { motor_inertia, gear_ratio, viscous, coulomb }))
    }

    fn matrix(&self, m: &Spanned<Vec<Spanned<Vec<Cell>>>>, what: &str) -> Result<[[Expr; 4]; 4], RobotFileError> {
        let rows = m.get_ref();
        if rows.len() != 4 {
            return Err(
                self.err(Some(m.span()), format!("{what}: expected a 4x4 matrix (4 rows), found {} rows", rows.len()))
            );
        }
        let mut out: [[Expr; 4]; 4] = Default::default();
        for (i, r) in rows.iter().enumerate() {
            out[i] = self.vector::<4>(r, &format!("{what} row {}", i + 1))?;
        }
        Ok(out)
    }
}

impl Default for Expr {
    fn default() -> Expr {
        Expr::int(0)
    }
}

/// Reads a robot from the text of a robot file; `file` names it in messages.
///
/// # Errors
/// A [`RobotFileError`] naming the line, the field and what was expected.
pub fn parse_robot(text: &str, file: &str) -> Result<Robot, RobotFileError> {
    parse_robot_with(text, file, &LoadOptions::default())
}

/// The `angles` key: radians (the default) or degrees.
fn angle_reading(
    raw: &FileRobot,
    ctx_err: &dyn Fn(Range<usize>, String) -> RobotFileError,
    options: &LoadOptions,
) -> Result<AngleReading, RobotFileError> {
    let degrees = match &raw.angles {
        None => false,
        Some(a) => match a.get_ref().as_str() {
            "radians" => false,
            "degrees" => true,
            other => {
                return Err(ctx_err(
                    a.span(),
                    format!("angles: expected \"radians\" or \"degrees\", found \"{other}\""),
                ))
            }
        },
    };
    Ok(AngleReading { degrees, snap: !(options.angles_as_written || raw.angles_as_written == Some(true)) })
}

/// [`parse_robot`] with [`LoadOptions`]; a file whose name ends in `.urdf` (or whose text starts with an XML
/// `<robot>` element) is read as a URDF.
///
/// # Errors
/// A [`RobotFileError`] naming the line, the field and what was expected.
pub fn parse_robot_with(text: &str, file: &str, options: &LoadOptions) -> Result<Robot, RobotFileError> {
    let robot = if file.to_ascii_lowercase().ends_with(".urdf") || text.trim_start().starts_with('<') {
        super::parse_urdf(text, file, options)?
    } else {
        parse_toml(text, file, options)?
    };
    Ok(if options.rigid { robot.rigid() } else { robot })
}

/// [`parse_robot_with`] of a kingen robot file (TOML).
fn parse_toml(text: &str, file: &str, options: &LoadOptions) -> Result<Robot, RobotFileError> {
    let mut ctx = Ctx { file, text, reading: AngleReading::default(), snapped: RefCell::new(Vec::new()) };
    let raw: FileRobot = toml::from_str(text).map_err(|e| {
        let msg = e.message().trim().lines().map(str::trim).collect::<Vec<_>>().join("; ");
        ctx.err(e.span(), msg)
    })?;
    ctx.reading = angle_reading(&raw, &|span, m| ctx.err(Some(span), m), options)?;
    let convention = file_convention(&ctx, &raw)?;
    let chain = file_chain(&ctx, &raw)?;
    if raw.joint.is_empty() && chain.is_none() {
        return Err(ctx.err(
            None,
            "no joints: add one [[joint]] table per DH row, or a `chain = \"Rz(q1) Tz(0.3) ..\"` of elementary motions"
                .into(),
        ));
    }
    let mut joints = Vec::with_capacity(raw.joint.len());
    let mut drives = Vec::with_capacity(raw.joint.len());
    for (i, sj) in raw.joint.iter().enumerate() {
        let (joint, drive) = file_joint(&ctx, i + 1, sj)?;
        joints.push(joint);
        drives.push(drive);
    }
    let gravity = match &raw.gravity {
        Some(g) => ctx.vector::<3>(g, "gravity")?,
        None => [Expr::int(0), Expr::int(0), Expr::Num(Q::new(-981, 100))],
    };
    let base = raw.base.as_ref().map(|m| ctx.matrix(m, "base")).transpose()?;
    let tool = raw.tool.as_ref().map(|m| ctx.matrix(m, "tool")).transpose()?;
    let (chain_inertial, chain_drives) = chain_bodies(&ctx, &raw, chain.as_deref())?;
    if chain.is_some() {
        drives = chain_drives;
    }
    if drives.iter().all(Option::is_none) {
        drives.clear();
    }
    let name = raw.name.unwrap_or_else(|| {
        std::path::Path::new(file).file_stem().map_or("robot".into(), |s| s.to_string_lossy().into_owned())
    });
    Ok(Robot {
        name,
        description: raw.description.unwrap_or_default(),
        convention,
        joints,
        chain,
        gravity,
        base,
        tool,
        chain_inertial,
        drives,
        joint_labels: Vec::new(),
        notes: ctx.notes(),
    })
}

/// The file's `convention`, standard when absent.
fn file_convention(ctx: &Ctx<'_>, raw: &FileRobot) -> Result<Convention, RobotFileError> {
    Ok(match &raw.convention {
        None => Convention::Standard,
        Some(c) => match c.get_ref().as_str() {
            "standard" => Convention::Standard,
            "modified" => Convention::Modified,
            other => {
                return Err(ctx.err(
                    Some(c.span()),
                    format!("convention: expected \"standard\" or \"modified\", found \"{other}\""),
                ))
            }
        },
    })
}

/// The file's `chain` of elementary motions, its rotation angles read like the DH angles.
fn file_chain(ctx: &Ctx<'_>, raw: &FileRobot) -> Result<Option<Vec<Elementary>>, RobotFileError> {
    let chain = match &raw.chain {
        None => return Ok(None),
        Some(c) if !raw.joint.is_empty() => {
            return Err(ctx.err(Some(c.span()), "give either `chain` or [[joint]] rows, not both".into()))
        }
        Some(c) => parse_chain(c.get_ref()).map_err(|e| {
            // point into the string when the file spells it verbatim (no escapes), else at its start
            let s = c.span();
            let verbatim = ctx.text.get(s.start + 1..s.end.saturating_sub(1)) == Some(c.get_ref().as_str());
            let at = if verbatim { s.start + 1 + e.offset } else { s.start };
            ctx.err(Some(at..at), format!("chain: {}", e.message))
        })?,
    };
    Ok(Some(
        chain
            .into_iter()
            .enumerate()
            .map(|(k, m)| match m.motion {
                Motion::Rotation => {
                    let written = crate::sym::text(&m.amount);
                    let amount = ctx.angle_of(m.amount.clone(), &written, &format!("chain motion {} `{m}`", k + 1));
                    Elementary { amount, ..m }
                }
                Motion::Translation => m,
            })
            .collect(),
    ))
}

/// Row `n` of the file's [[joint]] tables: the DH row with its inertial data, and its drive.
fn file_joint(ctx: &Ctx<'_>, n: usize, sj: &Spanned<FileJoint>) -> Result<(Joint, Option<Drive>), RobotFileError> {
    let j = sj.get_ref();
    let kind = match j.kind.get_ref().as_str() {
        "revolute" => JointKind::Revolute,
        "prismatic" => JointKind::Prismatic,
        other => {
            return Err(ctx.err(
                Some(j.kind.span()),
                format!("joint {n}, field `type`: expected \"revolute\" or \"prismatic\", found \"{other}\""),
            ))
        }
    };
    let field = |c: &Option<Cell>, name: &str| -> Result<Expr, RobotFileError> {
        c.as_ref().map_or(Ok(Expr::int(0)), |c| ctx.value(c, &format!("joint {n}, field `{name}`")))
    };
    let angle = |c: &Option<Cell>, name: &str| -> Result<Expr, RobotFileError> {
        c.as_ref().map_or(Ok(Expr::int(0)), |c| ctx.angle(c, &format!("joint {n}, field `{name}`")))
    };
    let inertial = match (&j.mass, &j.com, &j.inertia) {
        (None, None, None) => None,
        (Some(m), com, inertia) => Some(Inertial {
            mass: ctx.value(m, &format!("joint {n}, field `mass`"))?,
            com: match com {
                Some(c) => ctx.vector::<3>(c, &format!("joint {n}, field `com`"))?,
                None => Default::default(),
            },
            inertia: match inertia {
                Some(c) => ctx.vector::<6>(c, &format!("joint {n}, field `inertia`"))?,
                None => Default::default(),
            },
        }),
        (None, _, _) => {
            return Err(ctx
                .err(Some(sj.span()), format!("joint {n}: `com` or `inertia` given without `mass`; add `mass = ...`")))
        }
    };
    let cells = DriveCells {
        motor_inertia: &j.motor_inertia,
        gear_ratio: &j.gear_ratio,
        viscous_friction: &j.viscous_friction,
        coulomb_friction: &j.coulomb_friction,
    };
    let drive = ctx.drive(&cells, &format!("joint {n}"))?;
    let joint = Joint {
        kind,
        a: field(&j.a, "a")?,
        alpha: angle(&j.alpha, "alpha")?,
        d: field(&j.d, "d")?,
        theta: angle(&j.theta, "theta")?,
        offset: if kind == JointKind::Revolute { angle(&j.offset, "offset")? } else { field(&j.offset, "offset")? },
        inertial,
    };
    Ok((joint, drive))
}

/// What a chain's `[[body]]` tables give: per joint, the inertial data and the drive.
type Bodies = (Vec<Option<Inertial>>, Vec<Option<Drive>>);

/// The `[[body]]` tables of a chain robot, one entry per joint (empty when there are none).
fn chain_bodies(ctx: &Ctx<'_>, raw: &FileRobot, chain: Option<&[super::Elementary]>) -> Result<Bodies, RobotFileError> {
    let Some(first) = raw.body.first() else { return Ok((Vec::new(), Vec::new())) };
    let Some(chain) = chain else {
        return Err(ctx.err(
            Some(first.span()),
            "[[body]] tables go with a `chain`; for a DH table give `mass`, `com` and `inertia` in its [[joint]] rows"
                .into(),
        ));
    };
    let dof = chain.iter().filter(|e| e.joint().is_some()).count();
    let numbered = raw.body.iter().filter(|b| b.get_ref().joint.is_some()).count();
    let mut out: Vec<Option<Inertial>> = vec![None; dof];
    let mut drives: Vec<Option<Drive>> = vec![None; dof];
    let mut given = vec![false; dof];
    if numbered == 0 {
        if raw.body.len() != dof {
            let at = raw.body.get(dof).or(raw.body.last()).unwrap_or(first);
            return Err(ctx.err(
                Some(at.span()),
                format!(
                    "{} [[body]] table{} for a chain of {dof} joints: give one per joint in joint order, or say which \
                     joint each is with `joint = k`",
                    raw.body.len(),
                    if raw.body.len() == 1 { "" } else { "s" }
                ),
            ));
        }
        for (i, b) in raw.body.iter().enumerate() {
            (out[i], drives[i]) = body_data(ctx, b, &format!("body {}", i + 1))?;
        }
        return Ok((out, drives));
    }
    if let Some(b) = raw.body.iter().find(|b| b.get_ref().joint.is_none()) {
        return Err(ctx.err(
            Some(b.span()),
            "this [[body]] has no `joint = k` while others have: give it in every [[body]] or in none".into(),
        ));
    }
    for b in &raw.body {
        let Some(k) = &b.get_ref().joint else { continue };
        let index = match k.get_ref() {
            toml::Value::Integer(n) => usize::try_from(*n).ok().filter(|n| (1..=dof).contains(n)),
            _ => None,
        };
        let Some(n) = index else {
            let found = ctx.text.get(k.span()).unwrap_or("?");
            return Err(ctx.err(Some(k.span()), format!("body `joint = {found}`: expected a joint number, 1 to {dof}")));
        };
        if std::mem::replace(&mut given[n - 1], true) {
            return Err(ctx.err(Some(k.span()), format!("body `joint = {n}`: joint {n} has a [[body]] already")));
        }
        // an empty numbered body is massless, like a body not given
        (out[n - 1], drives[n - 1]) = body_data(ctx, b, &format!("body of joint {n}"))?;
    }
    Ok((out, drives))
}

/// The inertial data and the drive of one `[[body]]`.
fn body_data(
    ctx: &Ctx<'_>,
    body: &Spanned<FileBody>,
    what: &str,
) -> Result<(Option<Inertial>, Option<Drive>), RobotFileError> {
    let b = body.get_ref();
    let cells = DriveCells {
        motor_inertia: &b.motor_inertia,
        gear_ratio: &b.gear_ratio,
        viscous_friction: &b.viscous_friction,
        coulomb_friction: &b.coulomb_friction,
    };
    Ok((body_inertial(ctx, body, what)?, ctx.drive(&cells, what)?))
}

/// The inertial data of one `[[body]]`; `None` for an empty one (a massless link).
fn body_inertial(ctx: &Ctx<'_>, body: &Spanned<FileBody>, what: &str) -> Result<Option<Inertial>, RobotFileError> {
    let b = body.get_ref();
    let Some(mass) = &b.mass else {
        if b.com.is_some() || b.inertia.is_some() {
            return Err(ctx
                .err(Some(body.span()), format!("{what}: `com` or `inertia` given without `mass`; add `mass = ...`")));
        }
        return Ok(None);
    };
    Ok(Some(Inertial {
        mass: ctx.value(mass, &format!("{what}, field `mass`"))?,
        com: match &b.com {
            Some(c) => ctx.vector::<3>(c, &format!("{what}, field `com`"))?,
            None => Default::default(),
        },
        inertia: match &b.inertia {
            Some(c) => ctx.vector::<6>(c, &format!("{what}, field `inertia`"))?,
            None => Default::default(),
        },
    }))
}

/// `"text"`, or for a long text its start and its length: a message quotes what it is about, not 200 kB of it.
pub(crate) fn excerpt(text: &str) -> String {
    const SHOWN: usize = 60;
    if text.chars().count() <= SHOWN {
        return format!("\"{text}\"");
    }
    let head: String = text.chars().take(SHOWN).collect();
    format!("\"{head}...\" ({} characters)", text.chars().count())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn constants_may_not_use_joint_variables() {
        let e = parse_robot("[[joint]]\ntype = \"revolute\"\nd = \"q1 + q1\"\n", "qq.toml").unwrap_err();
        assert_eq!((e.line, e.column), (Some(3), Some(5)));
        assert!(e.message.contains("`q1` is a joint variable"), "{e}");
        let e = parse_robot("[[joint]]\ntype = \"revolute\"\nalpha = \"cos(q2)\"\n", "qq.toml").unwrap_err();
        assert!(e.message.contains("`q2`"), "{e}");
    }

    #[test]
    fn deep_nesting_is_an_error_not_a_crash() {
        let deep = format!("{}a{}", "(".repeat(20_000), ")".repeat(20_000));
        let e = parse_robot(&format!("[[joint]]\ntype = \"revolute\"\na = \"{deep}\"\n"), "deep.toml").unwrap_err();
        assert!(e.message.contains("deeper than"), "{e}");
    }
}
