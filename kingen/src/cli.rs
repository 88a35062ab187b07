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

/// `kingen eval ROBOT --q .. [--qd ..] [--qdd ..] [--set ..]`: the derived closed forms evaluated through their
/// straight-line program (with inertial data: also `mass`, `coriolis`, `gravity`, `torque`).
///
/// # Errors
/// A wrong number of joint values, a value that is not a number, a symbol without a value.
pub fn eval(name: &str, q: &str, set: Option<&str>, qd: Option<&str>, qdd: Option<&str>) -> CliResult {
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
    let mut json = serde_json::json!({ "fk": m });
    add_dynamics_json(&mut json, &r, &values, qd, qdd)?;
    Ok(format!("{json}\n"))
}

/// How `kingen dynamics` derives the equations of motion.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    /// Lagrange's equations: closed forms of `M`, `C qd`, `G`, `tau`, each presented in textbook form.
    Lagrange,
    /// Recursive Newton–Euler: one straight-line program with shared temporaries.
    NewtonEuler,
}

fn dynamics_robot(name: &str) -> Result<Robot, String> {
    let r = robot(name)?;
    if !crate::dynamics::has_inertia(&r) {
        return Err(format!(
            "{} has no inertial data: give `mass`, `com` and `inertia` for its joints in the robot file (the built-in \
             planar2r-dyn and puma560-dyn have them)",
            r.name
        ));
    }
    Ok(r)
}

fn quantities(what: Option<&str>, method: Method) -> Result<Vec<crate::dynamics::Quantity>, String> {
    use crate::dynamics::Quantity;
    let Some(list) = what else {
        return Ok(match method {
            Method::Lagrange => vec![Quantity::Mass, Quantity::Coriolis, Quantity::Gravity],
            Method::NewtonEuler => vec![Quantity::Torque],
        });
    };
    let mut out = Vec::new();
    for w in list.split(',').map(str::trim).filter(|w| !w.is_empty()) {
        let q = Quantity::parse(w)
            .ok_or_else(|| format!("--what: expected mass, coriolis, gravity or torque, found `{w}`"))?;
        if !out.contains(&q) {
            out.push(q);
        }
    }
    if out.is_empty() {
        return Err("--what: expected a list such as mass,coriolis,gravity,torque".into());
    }
    out.sort();
    Ok(out)
}

fn ops_line(p: &Program) -> String {
    let c = p.op_count();
    format!("{} mul, {} add, {} neg, {} trig ({} bindings)", c.muls, c.adds, c.negs, c.trig, p.lets.len())
}

fn latex_entry(name: &str) -> String {
    crate::emit::latex_name(name)
}

/// `kingen dynamics ROBOT [--method ..] [--format ..] [--what ..] [--stats]`: the equations of motion.
///
/// # Errors
/// An unknown robot, one without inertial data, a bad `--what` list, `--format rust` (not available yet).
pub fn dynamics(name: &str, method: Method, format: Format, what: Option<&str>, stats: bool) -> CliResult {
    dynamics_of(dynamics_robot(name)?, method, format, what, stats)
}

/// `kingen dynamics ROBOT --symbolic-inertia ..`: as [`dynamics`] with every inertial parameter a symbol
/// (`m1`, `rx1 ry1 rz1`, `Ixx1 .. Ixz1`, ...), the robot's own inertial data ignored.
///
/// # Errors
/// As [`dynamics`], except that the robot needs no inertial data.
pub fn dynamics_symbolic_inertia(name: &str, method: Method, format: Format, what: Option<&str>, stats: bool) -> CliResult {
    dynamics_of(crate::dynamics::with_symbolic_inertia(&robot(name)?), method, format, what, stats)
}

fn dynamics_of(r: Robot, method: Method, format: Format, what: Option<&str>, stats: bool) -> CliResult {
    use crate::dynamics::{lagrange, newton_euler, present_by_rates};
    use crate::emit::{Notation, Printer};
    let what = quantities(what, method)?;
    if format == Format::Rust {
        return Err("--format rust: not available yet for dynamics; it comes with the Rust emitter".into());
    }
    let mut out = String::new();
    match method {
        Method::Lagrange => {
            let eom = lagrange(&r).map_err(|e| format!("{}: {e}", r.name))?;
            let entries: Vec<(String, Expr)> =
                eom.entries(&what).into_iter().map(|(n, p)| (n, present_by_rates(&p))).collect();
            let program = stats.then(|| {
                let mut inputs = r.joint_names();
                inputs.extend((1..=r.dof()).map(crate::dynamics::qd));
                inputs.extend((1..=r.dof()).map(crate::dynamics::qdd));
                Program::build(inputs, entries.clone())
            });
            match format {
                Format::Text => {
                    for (n, e) in &entries {
                        let _ = writeln!(out, "{n} = {}", text(e));
                    }
                    if let Some(p) = &program {
                        let _ = writeln!(out, "# ops: {}", ops_line(p));
                    }
                }
                Format::Latex => {
                    out.push_str("\\begin{aligned}\n");
                    for (i, (n, e)) in entries.iter().enumerate() {
                        let end = if i + 1 < entries.len() { " \\\\" } else { "" };
                        let _ = writeln!(out, "  {} &= {}{end}", latex_entry(n), latex(e));
                    }
                    out.push_str("\\end{aligned}\n");
                    if let Some(p) = &program {
                        let _ = writeln!(out, "% ops: {}", ops_line(p));
                    }
                }
                Format::Json => {
                    let mut map = serde_json::Map::new();
                    for (n, e) in &entries {
                        map.insert(n.clone(), serde_json::Value::String(text(e)));
                    }
                    if let Some(p) = &program {
                        map.insert("ops".into(), ops_json(p));
                    }
                    let _ = writeln!(out, "{}", serde_json::to_string_pretty(&map).expect("strings serialise"));
                }
                Format::Rust => unreachable!("rejected above"),
            }
        }
        Method::NewtonEuler => {
            let ne = newton_euler(&r, &what).map_err(|e| format!("{}: {e}", r.name))?;
            let p = ne.program();
            match format {
                Format::Text => {
                    for (i, l) in p.lets.iter().enumerate() {
                        let _ = writeln!(out, "t{i} = {}", text(l));
                    }
                    for o in &p.outputs {
                        let _ = writeln!(out, "{} = {}", o.name, text(&o.expr));
                    }
                    if stats {
                        let _ = writeln!(out, "# ops: {}", ops_line(&p));
                    }
                }
                Format::Latex => {
                    let var = |i: usize| format!("t_{{{i}}}");
                    let printer = Printer { notation: Notation::Latex, var_name: &var };
                    let rows: Vec<(String, String)> = p
                        .lets
                        .iter()
                        .enumerate()
                        .map(|(i, l)| (var(i), printer.print(l)))
                        .chain(p.outputs.iter().map(|o| (latex_entry(&o.name), printer.print(&o.expr))))
                        .collect();
                    out.push_str("\\begin{aligned}\n");
                    for (i, (n, e)) in rows.iter().enumerate() {
                        let end = if i + 1 < rows.len() { " \\\\" } else { "" };
                        let _ = writeln!(out, "  {n} &= {e}{end}");
                    }
                    out.push_str("\\end{aligned}\n");
                    if stats {
                        let _ = writeln!(out, "% ops: {}", ops_line(&p));
                    }
                }
                Format::Json => {
                    let mut outputs = serde_json::Map::new();
                    for o in &p.outputs {
                        outputs.insert(o.name.clone(), serde_json::Value::String(text(&o.expr)));
                    }
                    let mut map = serde_json::Map::new();
                    map.insert("inputs".into(), p.inputs.iter().map(|n| n.to_string()).collect());
                    map.insert("lets".into(), p.lets.iter().map(text).collect());
                    map.insert("outputs".into(), serde_json::Value::Object(outputs));
                    if stats {
                        map.insert("ops".into(), ops_json(&p));
                    }
                    let _ = writeln!(out, "{}", serde_json::to_string_pretty(&map).expect("strings serialise"));
                }
                Format::Rust => unreachable!("rejected above"),
            }
        }
    }
    Ok(out)
}

fn ops_json(p: &Program) -> serde_json::Value {
    let c = p.op_count();
    serde_json::json!({ "mul": c.muls, "add": c.adds, "neg": c.negs, "trig": c.trig, "bindings": p.lets.len() })
}

/// The joint rates or accelerations of `--qd` / `--qdd`: zeros when not given.
fn rates(list: Option<&str>, what: &str, r: &Robot) -> Result<Vec<f64>, String> {
    let Some(list) = list else { return Ok(vec![0.0; r.dof()]) };
    let v = numbers(list, what)?;
    if v.len() != r.dof() {
        return Err(format!("{what}: {} has {} joints, but {} values were given", r.name, r.dof(), v.len()));
    }
    Ok(v)
}

/// The dynamics keys of `kingen eval` from the closed forms (the Newton–Euler program): `"mass"` (n x n),
/// `"coriolis"` (`C(q, qd) qd`), `"gravity"`, `"torque"`, added to `json`. Nothing is added for a robot without
/// inertial data unless rates were asked for, which is then an error.
///
/// # Errors
/// Rates given for a robot without inertial data, a wrong number of rates, a symbol without a value.
pub fn add_dynamics_json(
    json: &mut serde_json::Value,
    r: &Robot,
    values: &BTreeMap<Name, f64>,
    qd: Option<&str>,
    qdd: Option<&str>,
) -> Result<(), String> {
    use crate::dynamics::{newton_euler, Quantity};
    if !crate::dynamics::has_inertia(r) {
        if qd.is_some() || qdd.is_some() {
            return Err(format!("--qd/--qdd: {} has no inertial data, so it has no dynamics to evaluate", r.name));
        }
        return Ok(());
    }
    let (qd, qdd) = (rates(qd, "--qd", r)?, rates(qdd, "--qdd", r)?);
    let mut values = values.clone();
    for i in 0..r.dof() {
        values.insert(crate::dynamics::qd(i + 1), qd[i]);
        values.insert(crate::dynamics::qdd(i + 1), qdd[i]);
    }
    let ne = newton_euler(r, &Quantity::ALL).map_err(|e| format!("{}: {e}", r.name))?;
    let out = ne
        .program()
        .eval(&|n| values.get(&n).copied())
        .map_err(|n| format!("the symbol `{n}` has no value; give it with --set {n}=VALUE"))?;
    let n = r.dof();
    let mass: Vec<Vec<f64>> = (0..n).map(|i| out[i * n..(i + 1) * n].to_vec()).collect();
    let vector = |k: usize| out[n * n + k * n..n * n + (k + 1) * n].to_vec();
    if let Some(map) = json.as_object_mut() {
        map.insert("mass".into(), serde_json::json!(mass));
        map.insert("coriolis".into(), serde_json::json!(vector(0)));
        map.insert("gravity".into(), serde_json::json!(vector(1)));
        map.insert("torque".into(), serde_json::json!(vector(2)));
    }
    Ok(())
}

/// The same keys as [`add_dynamics_json`] from the numeric reference path (RNEA and CRBA), for `--numeric`.
///
/// # Errors
/// As [`add_dynamics_json`].
pub fn add_dynamics_json_numeric(
    json: &mut serde_json::Value,
    r: &Robot,
    values: &BTreeMap<Name, f64>,
    qd: Option<&str>,
    qdd: Option<&str>,
) -> Result<(), String> {
    use crate::numeric::{coriolis_torques, gravity_torques, mass_matrix, rnea};
    if !crate::dynamics::has_inertia(r) {
        if qd.is_some() || qdd.is_some() {
            return Err(format!("--qd/--qdd: {} has no inertial data, so it has no dynamics to evaluate", r.name));
        }
        return Ok(());
    }
    let (qd, qdd) = (rates(qd, "--qd", r)?, rates(qdd, "--qdd", r)?);
    let q: Vec<f64> = (1..=r.dof()).map(|i| values.get(&Name::joint(i)).copied().unwrap_or(0.0)).collect();
    let num = r
        .numeric(&|n| values.get(&n).copied())
        .map_err(|n| format!("the symbol `{n}` has no value; give it with --set {n}=VALUE"))?;
    let m = mass_matrix(&num, &q);
    let mass: Vec<Vec<f64>> = (0..r.dof()).map(|i| (0..r.dof()).map(|j| m[(i, j)]).collect()).collect();
    let v = |d: nalgebra::DVector<f64>| d.iter().copied().collect::<Vec<f64>>();
    if let Some(map) = json.as_object_mut() {
        map.insert("mass".into(), serde_json::json!(mass));
        map.insert("coriolis".into(), serde_json::json!(v(coriolis_torques(&num, &q, &qd))));
        map.insert("gravity".into(), serde_json::json!(v(gravity_torques(&num, &q))));
        map.insert("torque".into(), serde_json::json!(v(rnea(&num, &q, &qd, &qdd))));
    }
    Ok(())
}
