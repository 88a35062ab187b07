//! What each command of the `kingen` program does, as plain functions returning the text to print, so they are
//! tested without spawning a process. The binary only parses arguments.

use crate::emit::{latex, text};
use crate::kinematics::forward_kinematics;
use crate::robot::{load, Robot, BUILTIN};
use crate::sym::{present, Expr, Name, Program};
use std::collections::BTreeMap;
use std::fmt::Write;

/// Output formats.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// The seed notation, one line per entry.
    Text,
    /// amsmath.
    Latex,
    /// Rust source.
    Rust,
    /// JSON.
    Json,
}

/// A command failed: the message to print.
pub type CliResult = Result<String, String>;

fn robot(name: &str) -> Result<Robot, String> {
    load(name).map_err(|e| e.to_string())
}

/// `kingen robots`.
///
/// # Errors
/// Never; the signature matches the other commands.
pub fn robots() -> CliResult {
    let mut out = String::new();
    for (name, _) in BUILTIN {
        let r = crate::robot::builtin(name).expect("built-in");
        let _ = writeln!(out, "{name:<12} {} joints  {}", r.dof(), r.description);
    }
    Ok(out)
}

/// The presented entries of frame `frame` (1-based; `None` for the tool frame).
fn fk_entries(r: &Robot, frame: Option<usize>) -> Result<Vec<(String, Expr)>, String> {
    let fk = forward_kinematics(r).map_err(|e| format!("{}: {e}", r.name))?;
    let t = match frame {
        None => &fk.tool,
        Some(i) if (1..=r.dof()).contains(&i) => &fk.frames[i - 1],
        Some(i) => return Err(format!("--frame {i}: expected a frame from 1 to {}", r.dof())),
    };
    Ok(t.named_entries().into_iter().map(|(n, p)| (n, present(&p))).collect())
}

/// `kingen fk ROBOT`.
///
/// # Errors
/// An unknown robot, a malformed file, a frame out of range.
pub fn fk(name: &str, format: Format, frame: Option<usize>) -> CliResult {
    let r = robot(name)?;
    let entries = fk_entries(&r, frame)?;
    let mut out = String::new();
    match format {
        Format::Text => {
            for (n, e) in &entries {
                let _ = writeln!(out, "{n} = {}", text(e));
            }
        }
        Format::Latex => {
            out.push_str("\\begin{aligned}\n");
            for (i, (n, e)) in entries.iter().enumerate() {
                let (col, axis) = n.split_once('_').expect("entry names are col_axis");
                let end = if i + 1 < entries.len() { " \\\\" } else { "" };
                let _ = writeln!(out, "  {col}_{axis} &= {}{end}", latex(e));
            }
            out.push_str("\\end{aligned}\n");
        }
        Format::Json => {
            let map: BTreeMap<&str, String> = entries.iter().map(|(n, e)| (n.as_str(), text(e))).collect();
            let _ = writeln!(out, "{}", serde_json::to_string_pretty(&map).expect("strings serialise"));
        }
        Format::Rust => {
            return Err("--format rust: not available yet for fk; it comes with the Rust emitter".into());
        }
    }
    Ok(out)
}

/// Parses `1.0,-0.5,2` into numbers.
fn numbers(list: &str, what: &str) -> Result<Vec<f64>, String> {
    list.split(',')
        .map(|s| {
            let s = s.trim();
            s.parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| format!("{what}: `{s}` is not a number"))
        })
        .collect()
}

/// Parses `a2=0.43,d4=0.1` into values.
fn assignments(list: &str) -> Result<BTreeMap<Name, f64>, String> {
    let mut out = BTreeMap::new();
    for item in list.split(',').filter(|s| !s.trim().is_empty()) {
        let (k, v) = item.split_once('=').ok_or_else(|| format!("--set: expected NAME=VALUE, found `{item}`"))?;
        let name = Name::new(k.trim()).ok_or_else(|| format!("--set: `{}` is not a symbol name", k.trim()))?;
        let v = numbers(v, &format!("--set {}", k.trim()))?[0];
        out.insert(name, v);
    }
    Ok(out)
}

/// `kingen eval ROBOT --q .. [--set ..]`: the derived closed forms evaluated through their straight-line program.
///
/// # Errors
/// A wrong number of joint values, a value that is not a number, a symbol without a value.
pub fn eval(name: &str, q: &str, set: Option<&str>) -> CliResult {
    let r = robot(name)?;
    let q = numbers(q, "--q")?;
    if q.len() != r.dof() {
        return Err(format!("--q: {} has {} joints, but {} values were given", r.name, r.dof(), q.len()));
    }
    let mut values = set.map(assignments).transpose()?.unwrap_or_default();
    for (i, v) in q.iter().enumerate() {
        values.insert(Name::joint(i + 1), *v);
    }
    let entries = fk_entries(&r, None)?;
    let program = Program::build(r.joint_names(), entries);
    let out = program.eval(&|n| values.get(&n).copied()).map_err(|n| {
        format!("the symbol `{n}` has no value; give it with --set {n}=VALUE")
    })?;
    let mut m = vec![vec![0.0; 4]; 4];
    m[3][3] = 1.0;
    for (k, v) in out.iter().enumerate() {
        m[k % 3][k / 3] = *v;
    }
    let json = serde_json::json!({ "fk": m });
    Ok(format!("{json}\n"))
}

/// Writes `text` to `path`, or returns it to be printed when there is no path.
fn write_or_print(path: Option<&str>, text: String) -> CliResult {
    match path {
        None => Ok(text),
        Some(p) => {
            std::fs::write(p, text).map_err(|e| format!("-o {p}: cannot write the file: {e}"))?;
            Ok(String::new())
        }
    }
}

/// `kingen notes ROBOT [-o FILE.tex] [--set ..] [--q ..] [--tikz] [--no-figure]`: the lecture notes.
///
/// # Errors
/// An unknown robot, a derivation that fails, a malformed `--set` or `--q`, an unwritable output file.
pub fn notes(
    name: &str,
    output: Option<&str>,
    set: Option<&str>,
    q: Option<&str>,
    tikz: bool,
    no_figure: bool,
) -> CliResult {
    use crate::emit::notes::{Figure, NotesOptions};
    let r = robot(name)?;
    let options = NotesOptions {
        values: set.map(assignments).transpose()?.unwrap_or_default(),
        q: q.map(|q| numbers(q, "--q")).transpose()?,
        figure: match (no_figure, tikz) {
            (true, _) => Figure::None,
            (false, true) => Figure::Tikz,
            (false, false) => Figure::Picture,
        },
    };
    write_or_print(output, crate::emit::notes::notes(&r, &options)?)
}

/// `kingen draw ROBOT [--q ..] [--set ..] [--view ..] [-o arm.svg]`: a picture of the arm and its DH frames.
///
/// # Errors
/// An unknown robot, a wrong number of joint values, a malformed option, an unwritable output file.
pub fn draw(name: &str, q: Option<&str>, set: Option<&str>, view: Option<&str>, output: Option<&str>) -> CliResult {
    use crate::emit::draw::{drawing, View};
    let r = robot(name)?;
    let values = set.map(assignments).transpose()?.unwrap_or_default();
    let q = q.map(|q| numbers(q, "--q")).transpose()?;
    let view = view.map(View::parse).transpose()?.unwrap_or_else(View::isometric);
    let (picture, _) = drawing(&r, &values, q.as_deref(), &view)?;
    let tikz = output.is_some_and(|p| p.ends_with(".tex") || p.ends_with(".tikz"));
    write_or_print(output, if tikz { picture.tikz(340.0, 480.0) } else { picture.svg(640.0) })
}
