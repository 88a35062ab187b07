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
            if frame.is_some() {
                return Err("--format rust: generates the tool pose `fk`; for every frame use `kingen rust ROBOT --what fk_all`".into());
            }
            return rust(name, &RustArgs { what: Some("fk"), ..RustArgs::default() });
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

/// The options of `kingen rust`.
#[derive(Clone, Copy, Debug, Default)]
pub struct RustArgs<'a> {
    /// Functions to generate, comma-separated; `None` for every available one.
    pub what: Option<&'a str>,
    /// `f64` (default) or `f32`.
    pub scalar: Option<&'a str>,
    /// `fast` (default), `std` or `libm`.
    pub trig: Option<&'a str>,
    /// Generate code for `no_std` (math through `libm`).
    pub no_std: bool,
    /// Parameter values, `a2=0.4318,d4=0.4318`; parameters left out become run-time `Params`.
    pub set: Option<&'a str>,
    /// Write the module to this file instead of printing it.
    pub output: Option<&'a str>,
}

/// `kingen rust ROBOT`: the module `kingen_macros::robot!` would generate, as a formatted file.
///
/// # Errors
/// An unknown robot or function, a function not derivable yet, a bad option or `--set` value, an unwritable file.
pub fn rust(name: &str, args: &RustArgs<'_>) -> CliResult {
    use crate::emit::module::{available_functions, bind, kernels, RustOptions, Scalar, Trig};
    let r = robot(name)?;
    let scalar = match args.scalar.unwrap_or("f64") {
        "f64" => Scalar::F64,
        "f32" => Scalar::F32,
        other => return Err(format!("--scalar: expected f64 or f32, found `{other}`")),
    };
    let trig = match args.trig.unwrap_or("fast") {
        "fast" => Trig::Fast,
        "std" => Trig::Std,
        "libm" => Trig::Libm,
        other => return Err(format!("--trig: expected fast, std or libm, found `{other}`")),
    };
    let params = r.parameters();
    let mut values = Vec::new();
    for item in args.set.unwrap_or("").split(',').filter(|s| !s.trim().is_empty()) {
        let (k, v) = item.split_once('=').ok_or_else(|| format!("--set: expected NAME=VALUE, found `{item}`"))?;
        let k = k.trim();
        let n = params.iter().copied().find(|p| p.as_str() == k).ok_or_else(|| {
            let known: Vec<&str> = params.iter().map(Name::as_str).collect();
            format!("--set {k}: {} has no parameter `{k}`; its parameters are {}", r.name, known.join(", "))
        })?;
        let e = crate::sym::parse(v.trim()).map_err(|e| format!("--set {k}: {e}"))?;
        values.push((n, e));
    }
    let r = bind(&r, &values);
    let all = available_functions();
    let names: Vec<&str> = match args.what {
        None => all,
        Some(list) => list.split(',').map(str::trim).filter(|s| !s.is_empty()).collect(),
    };
    let ks = kernels(&r, &names).map_err(|e| format!("--what: {e}"))?;
    let opts = RustOptions { scalar, trig, no_std: args.no_std, source_consts: false };
    let file = crate::emit::rust::module_file(&r, &ks, &opts)?;
    match args.output {
        None => Ok(file),
        Some(path) => {
            std::fs::write(path, &file).map_err(|e| format!("-o {path}: {e}"))?;
            Ok(format!("wrote {path} ({} lines)\n", file.lines().count()))
        }
    }
}
