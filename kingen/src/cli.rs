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

/// `kingen ik ROBOT [--format ..] [--pose ..] [--set ..]`: the derivation of the closed-form inverse kinematics,
/// or with `--pose` (the top 12 entries of the 4x4, row-major) every branch as JSON
/// `{"solutions": [{"q": [..], "valid": true}, ..]}` in branch order (see [`crate::ik`]). A robot outside the
/// closed-form classes gets the reason, and with `--pose` the numeric damped-least-squares solutions instead
/// (`"method": "numeric"`, one per distinct converged seed).
///
/// # Errors
/// An unknown robot, a pose that is not 12 numbers, a parameter without a value, a robot outside the classes
/// (without `--pose`).
pub fn ik(name: &str, format: Format, pose: Option<&str>, set: Option<&str>) -> CliResult {
    use crate::ik::{derive, IkError};
    let r = robot(name)?;
    let derived = derive(&r);
    let Some(pose) = pose else {
        let ik = derived.map_err(|e| match e {
            IkError::NotSolvable(n) => format!("{n}. With --pose the numeric (damped least squares) solution is given instead"),
            IkError::Derive(m) => m,
        })?;
        return match format {
            Format::Text => Ok(ik.to_text()),
            Format::Latex => Ok(ik.to_latex()),
            Format::Rust => Err("--format rust: not available yet for ik; it comes with the Rust emitter".into()),
            Format::Json => Err("--format json: the derivation prints as text or latex; JSON is what --pose prints".into()),
        };
    };
    let p = numbers(pose, "--pose")?;
    let p: [f64; 12] = p.try_into().map_err(|v: Vec<f64>| {
        format!("--pose: expected the 12 entries r11,r12,r13,px,r21,r22,r23,py,r31,r32,r33,pz, found {}", v.len())
    })?;
    let values = set.map(assignments).transpose()?.unwrap_or_default();
    let missing = |n: Name| format!("the symbol `{n}` has no value; give it with --set {n}=VALUE");
    match derived {
        Ok(ik) => {
            let solutions = ik.solve(&p, &|n| values.get(&n).copied()).map_err(missing)?;
            let list: Vec<serde_json::Value> =
                solutions.iter().map(|s| serde_json::json!({ "q": s.q, "valid": s.valid })).collect();
            Ok(format!("{}\n", serde_json::json!({ "solutions": list })))
        }
        Err(IkError::NotSolvable(why)) => {
            let num = r.numeric(&|n| values.get(&n).copied()).map_err(missing)?;
            let mut target = nalgebra::Matrix4::identity();
            for i in 0..3 {
                for j in 0..4 {
                    target[(i, j)] = p[4 * i + j];
                }
            }
            let mut found: Vec<Vec<f64>> = Vec::new();
            let mut list = Vec::new();
            for seed in 0..8u32 {
                // seeds spread over the joint space, deterministic
                let q0: Vec<f64> = (0..r.dof()).map(|j| ((seed as f64 + 1.0) * (0.9 + 0.61 * j as f64)).sin() * 2.5).collect();
                let out = crate::numeric::dls_ik(&num, &target, &q0, &crate::numeric::DlsOptions::default());
                if !out.converged {
                    continue;
                }
                let wrapped: Vec<f64> = out.q.iter().map(|q| (q + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU) - std::f64::consts::PI).collect();
                if found.iter().all(|f| f.iter().zip(&wrapped).any(|(a, b)| (a - b).abs() > 1e-6)) {
                    found.push(wrapped);
                    list.push(serde_json::json!({ "q": out.q, "valid": true }));
                }
            }
            Ok(format!("{}\n", serde_json::json!({ "method": "numeric", "note": why.to_string(), "solutions": list })))
        }
        Err(IkError::Derive(m)) => Err(m),
    }
}
