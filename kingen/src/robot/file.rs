//! The TOML robot file, read with every error located: file, line, column, field, what was expected.
//!
//! Numbers are taken from the file's own text, so `0.4318` is exactly 4318/10000 and never a rounded binary
//! float; expression strings (`"pi/2"`, `"a2"`, `"L1/2"`) go through the expression parser.

use super::{parse_chain, Convention, Inertial, Joint, JointKind, LoadOptions, Robot};
use crate::sym::{parse, Expr, Q};
use serde::Deserialize;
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
    #[serde(default)]
    joint: Vec<Spanned<FileJoint>>,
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
}

struct Ctx<'a> {
    file: &'a str,
    text: &'a str,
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

    /// A number (exactly as written) or an expression string.
    fn value(&self, cell: &Cell, what: &str) -> Result<Expr, RobotFileError> {
        let span = cell.span();
        match cell.get_ref() {
            toml::Value::Integer(_) | toml::Value::Float(_) => {
                let raw = self.text[span.clone()].replace('_', "");
                Q::parse_decimal(&raw)
                    .map(Expr::Num)
                    .ok_or_else(|| self.err(Some(span), format!("{what}: `{raw}` is not a finite number")))
            }
            toml::Value::String(s) => {
                parse(s).map_err(|e| self.err(Some(span), format!("{what}: cannot read the expression \"{s}\": {e}")))
            }
            other => Err(self.err(
                Some(span),
                format!(
                    "{what}: expected a number or an expression string such as \"pi/2\", found {}",
                    other.type_str()
                ),
            )),
        }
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

/// [`parse_robot`] with [`LoadOptions`]; a file whose name ends in `.urdf` (or whose text starts with an XML
/// `<robot>` element) is read as a URDF.
///
/// # Errors
/// A [`RobotFileError`] naming the line, the field and what was expected.
pub fn parse_robot_with(text: &str, file: &str, options: &LoadOptions) -> Result<Robot, RobotFileError> {
    if file.to_ascii_lowercase().ends_with(".urdf") || text.trim_start().starts_with('<') {
        return super::parse_urdf(text, file, options);
    }
    let ctx = Ctx { file, text };
    let raw: FileRobot = toml::from_str(text).map_err(|e| {
        let msg = e.message().trim().lines().map(str::trim).collect::<Vec<_>>().join("; ");
        ctx.err(e.span(), msg)
    })?;
    let convention = match &raw.convention {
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
    };
    let chain = match &raw.chain {
        None => None,
        Some(c) if !raw.joint.is_empty() => {
            return Err(ctx.err(Some(c.span()), "give either `chain` or [[joint]] rows, not both".into()))
        }
        Some(c) => Some(parse_chain(c.get_ref()).map_err(|e| {
            // point into the string when the file spells it verbatim (no escapes), else at its start
            let s = c.span();
            let verbatim = text.get(s.start + 1..s.end.saturating_sub(1)) == Some(c.get_ref().as_str());
            let at = if verbatim { s.start + 1 + e.offset } else { s.start };
            ctx.err(Some(at..at), format!("chain: {}", e.message))
        })?),
    };
    if raw.joint.is_empty() && chain.is_none() {
        return Err(ctx.err(
            None,
            "no joints: add one [[joint]] table per DH row, or a `chain = \"Rz(q1) Tz(0.3) ..\"` of elementary motions"
                .into(),
        ));
    }
    let mut joints = Vec::with_capacity(raw.joint.len());
    for (i, sj) in raw.joint.iter().enumerate() {
        let n = i + 1;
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
                return Err(ctx.err(
                    Some(sj.span()),
                    format!("joint {n}: `com` or `inertia` given without `mass`; add `mass = ...`"),
                ))
            }
        };
        joints.push(Joint {
            kind,
            a: field(&j.a, "a")?,
            alpha: field(&j.alpha, "alpha")?,
            d: field(&j.d, "d")?,
            theta: field(&j.theta, "theta")?,
            offset: field(&j.offset, "offset")?,
            inertial,
        });
    }
    let gravity = match &raw.gravity {
        Some(g) => ctx.vector::<3>(g, "gravity")?,
        None => [Expr::int(0), Expr::int(0), Expr::Num(Q::new(-981, 100))],
    };
    let base = raw.base.as_ref().map(|m| ctx.matrix(m, "base")).transpose()?;
    let tool = raw.tool.as_ref().map(|m| ctx.matrix(m, "tool")).transpose()?;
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
        chain_inertial: Vec::new(),
        joint_labels: Vec::new(),
        notes: Vec::new(),
    })
}
