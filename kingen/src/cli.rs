//! What each command of the `kingen` program does, as plain functions returning the text to print, so they are
//! tested without spawning a process. The binary only parses arguments.

use crate::emit::evaluation::{DynamicsValues, Evaluation};
pub use crate::emit::listing::MAX_PRESENTED_TERMS;
use crate::emit::listing::{Listing, Shown};
use crate::emit::text;
use crate::kinematics::{forward_kinematics, forward_kinematics_in, Angles};
use crate::robot::{load_with, JointKind, LoadOptions, Robot, BUILTIN};
use crate::sym::{present, Expr, Name, Program, TrigPoly};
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

thread_local! {
    /// The command line's `--tip` and `--angles-as-written`, for every robot a command loads.
    static LOAD_OPTIONS: std::cell::RefCell<LoadOptions> = std::cell::RefCell::default();
    /// The notes of the robots loaded (`1.570796325 read as pi/2`), each once, for the binary to print.
    static NOTES: std::cell::RefCell<Vec<String>> = const { std::cell::RefCell::new(Vec::new()) };
}

/// Sets how the commands run next on this thread read robot descriptions (the global `--tip LINK` and
/// `--angles-as-written` options).
pub fn set_load_options(options: LoadOptions) {
    LOAD_OPTIONS.with(|o| *o.borrow_mut() = options);
}

/// The notes of the robots loaded on this thread since the last call (what reading them decided for the user),
/// each once, for the binary to print on stderr as `note: ...`.
#[must_use]
pub fn take_notes() -> Vec<String> {
    NOTES.with(|n| std::mem::take(&mut *n.borrow_mut()))
}

pub(crate) fn robot(name: &str) -> Result<Robot, String> {
    let r = LOAD_OPTIONS.with(|o| load_with(name, &o.borrow())).map_err(|e| e.to_string())?;
    NOTES.with(|n| {
        let mut n = n.borrow_mut();
        for note in &r.notes {
            if !n.contains(note) {
                n.push(note.clone());
            }
        }
    });
    Ok(r)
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
    // only presented: the cumulative angles keep a long run of parallel joints linear in size
    let fk = forward_kinematics_in(r, Angles::Cumulative).map_err(|e| format!("{}: {e}", r.name))?;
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
    match (format, frame) {
        (Format::Rust, Some(_)) => {
            Err("--format rust: generates the tool pose `fk`; for every frame use `kingen rust ROBOT --what fk_all`"
                .into())
        }
        (Format::Rust, None) => rust(name, &RustArgs { functions: Some(&["fk"]), ..RustArgs::default() }),
        // the entries' names `n_x` .. `p_z` are LaTeX already
        _ => print_named(&entries, format, &str::to_string, None),
    }
}

/// Parses `1.0,-0.5,2` into numbers.
fn numbers(list: &str, what: &str) -> Result<Vec<f64>, String> {
    list.split(',')
        .map(|s| {
            let s = s.trim();
            s.parse::<f64>().ok().filter(|v| v.is_finite()).ok_or_else(|| format!("{what}: `{s}` is not a number"))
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
    Ok(crate::emit::evaluation::json(&evaluation(name, q, set, (qd, qdd), false)?))
}

/// What `kingen eval` prints, from the closed forms or (`numeric`) from the numeric reference path.
fn evaluation(
    name: &str,
    q: &str,
    set: Option<&str>,
    (qd, qdd): (Option<&str>, Option<&str>),
    numeric: bool,
) -> Result<Evaluation, String> {
    let r = robot(name)?;
    let q = numbers(q, "--q")?;
    if q.len() != r.dof() {
        return Err(format!("--q: {} has {} joints, but {} values were given", r.name, r.dof(), q.len()));
    }
    let mut values = set.map(assignments).transpose()?.unwrap_or_default();
    values.extend(q.iter().enumerate().map(|(i, v)| (Name::joint(i + 1), *v)));
    if !numeric {
        let program = Program::build(r.joint_names(), fk_entries(&r, None)?);
        let out = program.eval(&|n| values.get(&n).copied()).map_err(no_value)?;
        let mut fk = vec![vec![0.0; 4]; 4];
        fk[3][3] = 1.0;
        for (k, v) in out.iter().enumerate() {
            fk[k % 3][k / 3] = *v;
        }
        let jacobian = eval_jacobian(&r, &values)?;
        return Ok(Evaluation { fk, jacobian, dynamics: closed_form_dynamics(&r, &values, qd, qdd)?, qdd: None });
    }
    // the numeric model reads the parameters only; the joint values are its inputs
    let num = r.numeric(&|n| values.get(&n).copied()).map_err(no_value)?;
    let t = crate::numeric::fk(&num, &q);
    let fk: Vec<Vec<f64>> = (0..4).map(|i| (0..4).map(|k| t[(i, k)]).collect()).collect();
    let j = crate::numeric::jacobian(&num, &q, JacobianFrame::Base);
    let jacobian: Vec<Vec<f64>> = (0..6).map(|i| (0..j.ncols()).map(|k| j[(i, k)]).collect()).collect();
    Ok(Evaluation { fk, jacobian, dynamics: numeric_dynamics(&r, &values, qd, qdd)?, qdd: None })
}

// Jacobian, singularities, statics, and the numeric evaluation (issue 3).

use crate::kinematics::{
    inverse_jacobian, jacobian as derive_jacobian, presented_torques, singularities as derive_singularities, Jacobian,
    JacobianFrame, WRENCH,
};

/// The Jacobian to present (printed, or evaluated through its presented form), over cumulative angles.
fn derived_jacobian(r: &Robot, frame: JacobianFrame) -> Result<Jacobian, String> {
    let fk = forward_kinematics_in(r, Angles::Cumulative).map_err(|e| format!("{}: {e}", r.name))?;
    Ok(derive_jacobian(&fk, frame))
}

fn frame_words(frame: JacobianFrame) -> &'static str {
    match frame {
        JacobianFrame::Base => "base frame",
        JacobianFrame::Tool => "tool frame",
    }
}

/// The listing format of `format`; `rust` is `why_not_rust`.
fn listing(format: Format, why_not_rust: &str) -> Result<Listing, String> {
    match format {
        Format::Text => Ok(Listing::Text),
        Format::Latex => Ok(Listing::Latex),
        Format::Json => Ok(Listing::Json),
        Format::Rust => Err(why_not_rust.to_string()),
    }
}

/// Named expressions in `format`, names through `latex_name` in LaTeX, with `ops` the program's operation count.
fn print_named(
    entries: &[(String, Expr)],
    format: Format,
    latex_name: &dyn Fn(&str) -> String,
    ops: Option<&Program>,
) -> CliResult {
    let shown: Vec<(String, Shown)> = entries.iter().map(|(n, e)| (n.clone(), Shown::Form(e.clone()))).collect();
    print_shown(&shown, format, latex_name, ops)
}

/// [`print_named`] with entries that may be too large to print.
fn print_shown(
    entries: &[(String, Shown)],
    format: Format,
    latex_name: &dyn Fn(&str) -> String,
    ops: Option<&Program>,
) -> CliResult {
    let why = "--format rust: generated code is for the base-frame Jacobian, the tool pose, the dynamics and the IK; see `kingen rust`";
    Ok(crate::emit::listing::named(entries, listing(format, why)?, latex_name, ops))
}

/// A straight-line program in `format`.
fn print_program(p: &Program, format: Format, stats: bool) -> CliResult {
    Ok(crate::emit::listing::program(p, listing(format, "--format rust: see `kingen rust`")?, stats))
}

/// `kingen jacobian ROBOT [--format ..] [--frame base|tool] [--inverse]`: the geometric Jacobian `J11 .. J6n`
/// (rows `vx vy vz wx wy wz`, the velocity of the tool origin then the angular velocity), or with `--inverse`
/// the closed-form inverse of its square part as `adj / det`.
///
/// # Errors
/// An unknown robot, a malformed file, `--format rust`, `--inverse` for a Jacobian with no small square part.
pub fn jacobian(name: &str, format: Format, frame: JacobianFrame, inverse: bool) -> CliResult {
    let r = robot(name)?;
    if inverse {
        return jacobian_inverse(&r, format, frame);
    }
    if format == Format::Rust && frame == JacobianFrame::Base {
        return rust(name, &RustArgs { functions: Some(&["jacobian"]), ..RustArgs::default() });
    }
    let j = derived_jacobian(&r, frame)?;
    let entries: Vec<(String, Expr)> = j.named_entries().into_iter().map(|(n, p)| (n, present(&p))).collect();
    print_named(&entries, format, &crate::emit::latex_entry_name, None)
}

fn jacobian_inverse(r: &Robot, format: Format, frame: JacobianFrame) -> CliResult {
    use crate::emit::jacobian_inverse as report;
    if frame != JacobianFrame::Base {
        return Err("--inverse: the inverse is derived in the base frame; drop --frame tool".into());
    }
    let fk = forward_kinematics(r).map_err(|e| format!("{}: {e}", r.name))?;
    let inv = inverse_jacobian(&fk).map_err(|e| format!("--inverse: {}: {e}", r.name))?;
    Ok(match format {
        Format::Text => report::text_report(&inv),
        Format::Latex => report::latex_report(&inv),
        Format::Json => pretty_json(&report::json_report(&inv)),
        Format::Rust => {
            return Err("--format rust: the generated kernels have no Jacobian inverse (it is singular on whole sets of configurations); `kingen rust ROBOT --what jacobian` generates the Jacobian".into())
        }
    })
}

/// `kingen singularities ROBOT [--format text|latex|json]`: the determinant, factored, and each factor that
/// involves a joint variable as a condition `factor = 0`.
///
/// # Errors
/// An unknown robot, a malformed file, `--format rust`.
pub fn singularities(name: &str, format: Format) -> CliResult {
    use crate::emit::singularity_report as report;
    let r = robot(name)?;
    let fk = forward_kinematics(&r).map_err(|e| format!("{}: {e}", r.name))?;
    let s = derive_singularities(&fk);
    let meaning = |p: &TrigPoly| crate::kinematics::meaning(&fk, p);
    Ok(match format {
        Format::Text => report::text_report(&s, &meaning, r.dof()),
        Format::Latex => report::latex_report(&s, &meaning, r.dof()),
        Format::Json => pretty_json(&report::json_report(&s, &meaning)),
        Format::Rust => {
            return Err("--format rust: not available for singularities (a condition is not a kernel)".into())
        }
    })
}

/// A JSON value printed over several lines, and a newline.
fn pretty_json(json: &serde_json::Value) -> String {
    format!("{}\n", serde_json::to_string_pretty(json).expect("strings serialise"))
}

/// `kingen statics ROBOT [--format ..] [--frame base|tool]`: the joint torques `tau = J^T F` that hold the wrench
/// `F = [fx, fy, fz, nx, ny, nz]` (force, moment) at the tool point.
///
/// # Errors
/// An unknown robot, a malformed file, a robot that uses a wrench name as a parameter, `--format rust`.
pub fn statics(name: &str, format: Format, frame: JacobianFrame) -> CliResult {
    let r = robot(name)?;
    if let Some(p) = r.parameters().into_iter().find(|p| WRENCH.contains(&p.as_str())) {
        return Err(format!(
            "{}: the parameter `{p}` has the name of a wrench component ({})",
            r.name,
            WRENCH.join(" ")
        ));
    }
    let j = derived_jacobian(&r, frame)?;
    let entries: Vec<(String, Expr)> =
        presented_torques(&j).into_iter().enumerate().map(|(i, e)| (format!("tau{}", i + 1), e)).collect();
    let body = print_named(&entries, format, &crate::emit::latex_entry_name, None)?;
    let header = format!(
        "tau = J^T F, F = [{}]: force and moment at the tool point, in the {}",
        WRENCH.join(", "),
        frame_words(frame)
    );
    Ok(match format {
        Format::Text => format!("{header}\n{body}"),
        Format::Latex => format!("% {header}\n{body}"),
        _ => body,
    })
}

/// The Jacobian (base frame) of the closed form, evaluated through its straight-line program: 6 rows of n.
fn eval_jacobian(r: &Robot, values: &BTreeMap<Name, f64>) -> Result<Vec<Vec<f64>>, String> {
    let j = derived_jacobian(r, JacobianFrame::Base)?;
    let entries: Vec<(String, Expr)> = j.named_entries().into_iter().map(|(n, p)| (n, present(&p))).collect();
    let program = Program::build(r.joint_names(), entries);
    let out = program.eval(&|n| values.get(&n).copied()).map_err(no_value)?;
    Ok(out.chunks(j.dof().max(1)).map(<[f64]>::to_vec).collect())
}

/// `kingen eval ROBOT --q .. [--set ..] --numeric`: the same quantities as [`eval`], computed by the numeric
/// reference path (nalgebra) instead of the closed forms, so that the two can be compared.
///
/// # Errors
/// A wrong number of joint values, a value that is not a number, a symbol without a value.
pub fn eval_numeric(name: &str, q: &str, set: Option<&str>, qd: Option<&str>, qdd: Option<&str>) -> CliResult {
    Ok(crate::emit::evaluation::json(&evaluation(name, q, set, (qd, qdd), true)?))
}

/// `kingen eval ROBOT --q .. --qd .. --tau ..` (with or without `--numeric`): everything [`eval`] prints and the
/// accelerations `qdd` the torques `tau` give, by the forward-dynamics program (or, `--numeric`, by the
/// articulated-body algorithm).
///
/// # Errors
/// As [`eval`]; a robot without inertial data; a wrong number of torques.
pub fn eval_forward(name: &str, q: &str, set: Option<&str>, qd: Option<&str>, tau: &str, numeric: bool) -> CliResult {
    let r = robot(name)?;
    if !crate::dynamics::has_inertia(&r) {
        return Err(format!("--tau: {} has no inertial data, so it has no dynamics to evaluate", r.name));
    }
    let mut evaluation = evaluation(name, q, set, (qd, None), numeric)?;
    let q = numbers(q, "--q")?;
    let qd = rates(qd, "--qd", &r)?;
    let tau = rates(Some(tau), "--tau", &r)?;
    let mut values = set.map(assignments).transpose()?.unwrap_or_default();
    evaluation.qdd = Some(if numeric {
        let num = r.numeric(&|n| values.get(&n).copied()).map_err(no_value)?;
        crate::numeric::forward_dynamics(&num, &q, &qd, &tau).iter().copied().collect()
    } else {
        for i in 0..r.dof() {
            values.insert(Name::joint(i + 1), q[i]);
            values.insert(crate::dynamics::qd(i + 1), qd[i]);
            values.insert(crate::dynamics::torque_input(i + 1), tau[i]);
        }
        let program = crate::dynamics::forward_dynamics_program(&r).map_err(|e| format!("{}: {e}", r.name))?;
        program.eval(&|n| values.get(&n).copied()).map_err(no_value)?
    });
    Ok(crate::emit::evaluation::json(&evaluation))
}

/// `kingen rotation NAME` (the matrix of a rotation convention, derived, and the formulas back with their
/// singular cases) and `kingen rotation --list`.
///
/// # Errors
/// No name and no `--list`, or an unknown name.
pub fn rotation(name: Option<&str>, list: bool, format: Format) -> CliResult {
    use crate::kinematics::{Derivation, NamedRotation};
    let mut out = String::new();
    let name = match (name, list) {
        (_, true) => {
            for (n, what) in NamedRotation::list() {
                let _ = writeln!(out, "{n:<12} {what}");
            }
            return Ok(out);
        }
        (Some(n), false) => n,
        (None, false) => return Err("give a rotation NAME (such as rpy or euler-zyz), or --list for the names".into()),
    };
    let named = NamedRotation::from_name(name)
        .ok_or_else(|| format!("unknown rotation `{name}`; `kingen rotation --list` shows the names"))?;
    let d = Derivation::of(named, name);
    use crate::emit::rotation_derivation as render;
    match format {
        Format::Text => Ok(render::text(&d)),
        Format::Latex => Ok(render::latex(&d)),
        Format::Json => Ok(render::json(&d)),
        Format::Rust => rotation_rust(name, &RustArgs::default()),
    }
}

/// What `kingen check` found.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct CheckOutcome {
    /// True when the two expressions are equal (exit status 0; 1 otherwise).
    pub equal: bool,
    /// `equal`, or the simplified difference.
    pub text: String,
}

/// `kingen check EXPR1 EXPR2`: decides exactly whether two scalar or matrix expressions are equal.
///
/// # Errors
/// An expression that does not parse, is outside the exact algebra, or whose shape differs from the other's
/// (exit status 2).
pub fn check(first: &str, second: &str) -> Result<CheckOutcome, String> {
    use crate::kinematics::rotation::check_function;
    use crate::sym::{parse_value, Value};
    let read = |s: &str, which: &str| parse_value(s, &check_function).map_err(|e| format!("{which} expression: {e}"));
    let (a, b) = (read(first, "first")?, read(second, "second")?);
    let d = a.difference(&b).map_err(|e| format!("cannot compare them: {e}"))?;
    if d.is_zero() {
        return Ok(CheckOutcome { equal: true, text: "equal\n".into() });
    }
    let shown = match &d {
        Value::Scalar(p) => text(&present(p)),
        Value::Matrix(m) => {
            let rows: Vec<String> = (0..m.rows())
                .map(|i| {
                    let row: Vec<String> = (0..m.cols()).map(|j| text(&present(m.get(i, j)))).collect();
                    format!("[{}]", row.join(", "))
                })
                .collect();
            format!("[{}]", rows.join(",\n "))
        }
    };
    let entries = |v: &Value| -> Vec<TrigPoly> {
        match v {
            Value::Scalar(p) => vec![p.clone()],
            Value::Matrix(m) => (0..m.rows())
                .flat_map(|i| (0..m.cols()).map(move |j| (i, j)))
                .map(|(i, j)| m.get(i, j).clone())
                .collect(),
        }
    };
    let (da, db) = (entries(&a), entries(&b));
    // the cosines and sines of constant angles other than the multiples of pi/4 and pi/6 are atoms the algebra
    // knows only Pythagoras of: a difference in them may be zero all the same (cos(pi/12) = cos(pi/4 - pi/6))
    let open: std::collections::BTreeSet<Name> = da
        .iter()
        .chain(&db)
        .flat_map(TrigPoly::names)
        .filter(|n| n.is_constant_angle() && n.constant_cos_square().is_none())
        .collect();
    if !open.is_empty() && numerically_equal(&da, &db) {
        let angles: Vec<&str> = open.iter().map(Name::as_str).collect();
        return Ok(CheckOutcome {
            equal: false,
            text: format!(
                "not shown equal; first - second =\n{shown}\nis not zero in the algebra, which knows of the cosines \
                 and sines of {} no more than cos^2 + sin^2 = 1;\nit is zero to rounding at {NUMERIC_POINTS} points, so \
                 the two are most likely equal\n",
                angles.join(", ")
            ),
        });
    }
    Ok(CheckOutcome { equal: false, text: format!("not equal; first - second =\n{shown}\n") })
}

/// How many points [`numerically_equal`] evaluates at.
const NUMERIC_POINTS: usize = 64;

/// Whether the two lists of expressions agree to rounding (`1e-10` relative) at [`NUMERIC_POINTS`] points spread
/// over `(-3, 3)` in every symbol, the same in every run (an additive recurrence by the golden ratio).
fn numerically_equal(a: &[TrigPoly], b: &[TrigPoly]) -> bool {
    // the variables: constant angles and pi have their own values
    let symbols: Vec<Name> = a
        .iter()
        .chain(b)
        .flat_map(TrigPoly::names)
        .filter(|n| !n.has_own_value())
        .collect::<std::collections::BTreeSet<_>>()
        .into_iter()
        .collect();
    let golden = (5f64.sqrt() - 1.0) / 2.0;
    (1..=NUMERIC_POINTS).all(|k| {
        let value = |n: Name| {
            let j = symbols.iter().position(|s| *s == n)?;
            Some(6.0 * ((k * (j + 1)) as f64 * golden + j as f64 * 0.5).fract() - 3.0)
        };
        a.iter().zip(b).all(|(x, y)| match (x.eval(&value), y.eval(&value)) {
            (Ok(x), Ok(y)) => (x - y).abs() <= 1e-10 * (1.0 + x.abs() + y.abs()),
            _ => false,
        })
    })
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

/// `kingen ik ROBOT [--format ..] [--pose ..] [--set ..] [--free ..]`: the derivation of the closed-form inverse
/// kinematics, or with `--pose` (the top 12 entries of the 4x4, row-major) every branch as JSON
/// `{"solutions": [{"q": [..], "valid": true}, ..]}` in branch order (see [`crate::ik`]). A robot outside the
/// closed-form classes gets the reason; one of six revolute joints (or seven with one held by `--free`) then the
/// general 6R method's description, and with `--pose` every solution (`"method": "general 6R"`, see
/// [`crate::numeric::General6r`]); any other the numeric damped-least-squares solutions (`"method": "numeric"`,
/// one per distinct converged seed). `--free q7` holds a seven-joint arm's joint fixed: the derivation takes it
/// as a parameter, and `--free q7=0.3` gives its value for `--pose` (each branch lists all seven joints).
///
/// # Errors
/// An unknown robot, a pose that is not 12 numbers, a parameter without a value, a robot outside the classes
/// (without `--pose`), a free joint that is not one of the arm's, or without a value for `--pose`.
pub fn ik(name: &str, format: Format, pose: Option<&str>, set: Option<&str>) -> CliResult {
    ik_free(name, format, pose, set, None)
}

/// [`ik`] with `--free`: `q7` (the derivation with the joint as a parameter) or `q7=0.3` (its value, for
/// `--pose`).
///
/// # Errors
/// As [`ik`]; a free joint that is not one of the arm's, or without a value for `--pose`.
pub fn ik_free(name: &str, format: Format, pose: Option<&str>, set: Option<&str>, free: Option<&str>) -> CliResult {
    use crate::ik::{derive_free, IkError};
    let r = robot(name)?;
    let free = free.map(|f| free_joint(f, r.dof())).transpose()?;
    if free.is_some() && r.dof() != 7 {
        return Err(format!(
            "--free holds one joint of a seven-joint arm fixed, and {} has {} joints",
            r.name,
            r.dof()
        ));
    }
    let derived = derive_free(&r, free.map(|f| f.0));
    let Some(pose) = pose else {
        if let Some(n) = derived.as_ref().err().filter(|e| general_6r_applies(&r, free.map(|f| f.0), e)) {
            return match format {
                Format::Text => Ok(format!("{n}.\n{}\n", crate::numeric::general6r::METHOD)),
                _ => Err(format!(
                    "{n}; the general 6R method has no closed form to print as {format:?}: its derivation is in \
                     text, and `--pose` gives every solution"
                )),
            };
        }
        let ik = derived.map_err(|e| match e {
            IkError::NotSolvable(n) => {
                format!("{n}. With --pose the numeric (damped least squares) solution is given instead")
            }
            e => e.to_string(),
        })?;
        return match format {
            Format::Text => Ok(crate::emit::ik_derivation::text(&ik)),
            Format::Latex => Ok(crate::emit::ik_derivation::latex(&ik)),
            Format::Rust => {
                let free = free.map(|f| format!("q{}", f.0 + 1));
                rust(name, &RustArgs { functions: Some(&["ik"]), set, free: free.as_deref(), ..RustArgs::default() })
            }
            Format::Json => {
                Err("--format json: the derivation prints as text or latex; JSON is what --pose prints".into())
            }
        };
    };
    let p = numbers(pose, "--pose")?;
    let p: [f64; 12] = p.try_into().map_err(|v: Vec<f64>| {
        format!("--pose: expected the 12 entries r11,r12,r13,px,r21,r22,r23,py,r31,r32,r33,pz, found {}", v.len())
    })?;
    let mut values = set.map(assignments).transpose()?.unwrap_or_default();
    if let Some((f, value)) = free {
        let value = value.ok_or_else(|| {
            format!("--free q{}: with --pose it needs the joint's value, `--free q{}=0.3` (radians)", f + 1, f + 1)
        })?;
        values.insert(Name::joint(f + 1), value);
    }
    use crate::emit::pose_solutions::{json, PoseSolution, PoseSolutions};
    let found = |q: Vec<f64>, valid: bool, error: Option<f64>| PoseSolution { q, valid, error };
    let answer = match derived {
        Ok(ik) => {
            let solutions = ik.solve(&p, &|n| values.get(&n).copied()).map_err(no_value)?;
            PoseSolutions {
                method: None,
                solutions: solutions.into_iter().map(|s| found(s.q, s.valid, None)).collect(),
            }
        }
        Err(why) if general_6r_applies(&r, free.map(|f| f.0), &why) => {
            let held = free.map(|(f, _)| (f, values[&Name::joint(f + 1)]));
            let solver = general_6r(&r, &values, held)?;
            let solutions = solver.solve(&pose_matrix(&p)).into_iter().map(|s| found(s.q, true, Some(s.error)));
            PoseSolutions { method: Some(("general 6R", why.to_string())), solutions: solutions.collect() }
        }
        Err(IkError::NotSolvable(why)) => {
            let num = r.numeric(&|n| values.get(&n).copied()).map_err(no_value)?;
            let solutions = crate::numeric::dls_ik_from_seeds(&num, &pose_matrix(&p), 8);
            PoseSolutions {
                method: Some(("numeric", why.to_string())),
                solutions: solutions.into_iter().map(|q| found(q, true, None)).collect(),
            }
        }
        Err(e) => return Err(e.to_string()),
    };
    Ok(json(&answer))
}

/// Whether the general 6R method takes the arm where the closed forms do not: six revolute joints outside the
/// classes, or a seven-joint arm whose other six, with joint `held` fixed, are revolute and have no closed form.
fn general_6r_applies(r: &Robot, held: Option<usize>, why: &crate::ik::IkError) -> bool {
    let kinds = r.joint_kinds();
    let revolute = |skip: Option<usize>| {
        kinds.iter().enumerate().filter(|(i, _)| Some(*i) != skip).all(|(_, k)| *k == JointKind::Revolute)
    };
    match held {
        None => matches!(why, crate::ik::IkError::NotSolvable(_)) && r.dof() == 6 && revolute(None),
        Some(f) => r.dof() == 7 && revolute(Some(f)),
    }
}

/// The 4x4 pose of `--pose`'s twelve entries (the top three rows, row-major).
fn pose_matrix(p: &[f64; 12]) -> nalgebra::Matrix4<f64> {
    let mut target = nalgebra::Matrix4::identity();
    for i in 0..3 {
        for j in 0..4 {
            target[(i, j)] = p[4 * i + j];
        }
    }
    target
}

/// The general 6R solver of `r` with parameter `values` (any geometry: a DH table in either convention or a
/// chain), with joint `held` fixed at its value for a seven-joint arm.
fn general_6r(
    r: &Robot,
    values: &BTreeMap<Name, f64>,
    held: Option<(usize, f64)>,
) -> Result<crate::numeric::General6r, String> {
    let num = r.numeric(&|n| values.get(&n).copied()).map_err(no_value)?;
    match held {
        Some((f, value)) => crate::numeric::General6r::holding(&num, f, value),
        None => crate::numeric::General6r::new(&num),
    }
    .map_err(|e| format!("{}: {e}", r.name))
}

/// `q7` or `q7=0.3` of `--free`: the joint (0-based) and its value.
fn free_joint(text: &str, dof: usize) -> Result<(usize, Option<f64>), String> {
    let (name, value) = match text.split_once('=') {
        Some((n, v)) => (n.trim(), Some(numbers(v, &format!("--free {}", n.trim()))?)),
        None => (text.trim(), None),
    };
    let joint = name
        .strip_prefix('q')
        .and_then(|k| k.parse::<usize>().ok())
        .filter(|k| (1..=dof).contains(k))
        .ok_or_else(|| format!("--free: expected a joint q1..q{dof} (optionally `=value`), found `{name}`"))?;
    let value = match value.as_deref() {
        None => None,
        Some([v]) => Some(*v),
        Some(v) => return Err(format!("--free {name}: expected one value, found {}", v.len())),
    };
    Ok((joint - 1, value))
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
            "{} has no inertial data: give `mass`, `com` and `inertia` for its links in the robot file, in the \
             [[joint]] rows of a DH table or in [[body]] tables for a chain (the built-in planar2r-dyn and puma560-dyn \
             have them)",
            r.name
        ));
    }
    Ok(r)
}

/// The quantities of `--what` (by default `M`, `C qd`, `G` and, for an arm with `drives`, `F`).
fn quantities(what: Option<&str>, method: Method, drives: bool) -> Result<Vec<crate::dynamics::Quantity>, String> {
    use crate::dynamics::Quantity;
    let Some(list) = what else {
        return Ok(match method {
            Method::Lagrange if drives => {
                vec![Quantity::Mass, Quantity::Coriolis, Quantity::Gravity, Quantity::Friction]
            }
            Method::Lagrange => vec![Quantity::Mass, Quantity::Coriolis, Quantity::Gravity],
            Method::NewtonEuler => vec![Quantity::Torque],
        });
    };
    let mut out = Vec::new();
    for w in list.split(',').map(str::trim).filter(|w| !w.is_empty()) {
        let q = Quantity::parse(w).ok_or_else(|| {
            format!(
                "--what: expected mass, coriolis, gravity, friction or torque (or forward or derivatives alone), found \
                 `{w}`"
            )
        })?;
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

/// `kingen dynamics ROBOT [--method ..] [--format ..] [--what ..] [--stats]`: the equations of motion.
///
/// # Errors
/// An unknown robot, one without inertial data, a bad `--what` list.
pub fn dynamics(name: &str, method: Method, format: Format, what: Option<&str>, stats: bool) -> CliResult {
    dynamics_with(name, method, format, what, stats, &DynamicsOptions::default())
}

/// What `kingen dynamics` may do beyond the defaults.
#[derive(Clone, Copy, Debug, Default)]
pub struct DynamicsOptions {
    /// Every inertial parameter a symbol (see [`dynamics_symbolic_inertia`]).
    pub symbolic_inertia: bool,
    /// Present every entry, however large (by default one of more than [`MAX_PRESENTED_TERMS`] terms is
    /// reported by its size).
    pub full: bool,
}

/// [`dynamics`] with [`DynamicsOptions`].
///
/// # Errors
/// As [`dynamics`].
pub fn dynamics_with(
    name: &str,
    method: Method,
    format: Format,
    what: Option<&str>,
    stats: bool,
    options: &DynamicsOptions,
) -> CliResult {
    if options.symbolic_inertia {
        let r = crate::dynamics::with_symbolic_inertia(&robot(name)?);
        return dynamics_of(r, method, format, what, stats, options.full);
    }
    let r = dynamics_robot(name)?;
    if format == Format::Rust {
        // the generated functions: the same Newton–Euler programs, as Rust
        let functions = dynamics_functions(&r, what)?;
        return rust(name, &RustArgs { functions: Some(&functions), ..RustArgs::default() });
    }
    dynamics_of(r, method, format, what, stats, options.full)
}

/// The generated functions of `kingen dynamics ROBOT --what ..` in a language (`--format rust`, `c`, `matlab`):
/// `mass` is `mass_matrix`, `torque` is `inverse_dynamics`; by default every one.
///
/// # Errors
/// A robot without inertial data, an unknown quantity.
pub fn dynamics_functions(r: &Robot, what: Option<&str>) -> Result<Vec<&'static str>, String> {
    if !crate::dynamics::has_inertia(r) {
        return Err(format!("{} has no inertial data (mass, com, inertia), so it has no dynamics", r.name));
    }
    use crate::dynamics::Quantity;
    let chosen = match what {
        Some(_) => quantities(what, Method::Lagrange, r.has_drives())?,
        None => {
            let mut all = Quantity::ALL.to_vec();
            if r.has_drives() {
                all.push(Quantity::Friction);
            }
            all.sort();
            all
        }
    };
    Ok(chosen.into_iter().map(Quantity::function).collect())
}

/// `kingen dynamics ROBOT --symbolic-inertia ..`: as [`dynamics`] with every inertial parameter a symbol
/// (`m1`, `rx1 ry1 rz1`, `Ixx1 .. Ixz1`, ...), the robot's own inertial data ignored.
///
/// # Errors
/// As [`dynamics`], except that the robot needs no inertial data.
pub fn dynamics_symbolic_inertia(
    name: &str,
    method: Method,
    format: Format,
    what: Option<&str>,
    stats: bool,
) -> CliResult {
    dynamics_with(name, method, format, what, stats, &DynamicsOptions { symbolic_inertia: true, full: false })
}

pub use crate::dynamics::MAX_FORWARD_CLOSED_FORM;

/// `kingen dynamics ROBOT --what forward`: `qdd = adj(M) (tau - C qd - G) / det M` in closed form (Lagrange, small
/// arms), or the straight-line program (Newton–Euler and `L D L^T`).
fn forward_of(r: &Robot, method: Method, format: Format, stats: bool) -> CliResult {
    use crate::dynamics::{closed_form_inputs, forward_dynamics_closed_form, forward_dynamics_program, lagrange};
    if method == Method::NewtonEuler {
        let p = forward_dynamics_program(r).map_err(|e| format!("{}: {e}", r.name))?;
        return print_program(&p, format, stats);
    }
    let too_many = || {
        format!(
            "--what forward: the closed form is printed for arms of up to {MAX_FORWARD_CLOSED_FORM} joints ({} has {}); \
             `--method newton-euler` prints the program, `kingen eval --tau` evaluates it",
            r.name,
            r.dof()
        )
    };
    if r.dof() > MAX_FORWARD_CLOSED_FORM {
        return Err(too_many());
    }
    let eom = lagrange(r).map_err(|e| format!("{}: {e}", r.name))?;
    let entries = forward_dynamics_closed_form(&eom).ok_or_else(too_many)?;
    let program = stats.then(|| Program::build(closed_form_inputs(r.joint_names()), entries.clone()));
    print_named(&entries, format, &crate::emit::latex_name, program.as_ref())
}

fn dynamics_of(r: Robot, method: Method, format: Format, what: Option<&str>, stats: bool, full: bool) -> CliResult {
    use crate::dynamics::{lagrange, newton_euler, present_by_rates};
    if what.map(str::trim) == Some("forward") {
        return forward_of(&r, method, format, stats);
    }
    if what.map(str::trim) == Some("derivatives") {
        // only as a program: the closed forms of the derivatives are the Lagrange forms' derivatives, and larger
        let p = crate::dynamics::inverse_dynamics_derivatives_program(&r).map_err(|e| format!("{}: {e}", r.name))?;
        return print_program(&p, format, stats);
    }
    let what = quantities(what, method, r.has_drives())?;
    if format == Format::Rust {
        return Err(
            "--format rust: with --symbolic-inertia there is no numeric arm to generate code for; use `kingen rust`"
                .into(),
        );
    }
    match method {
        Method::Lagrange => {
            let eom = lagrange(&r).map_err(|e| format!("{}: {e}", r.name))?;
            // presenting costs far more than deriving, and a form of thousands of terms is read by nobody; an
            // entry equal to one already presented (M is symmetric) is presented once
            let mut presented: std::collections::HashMap<TrigPoly, Expr> = std::collections::HashMap::new();
            let mut entries: Vec<(String, Shown)> = Vec::new();
            for quantity in &what {
                for (i, (n, p)) in eom.entries(&[*quantity]).into_iter().enumerate() {
                    let shown = match p.poly().len() {
                        terms if terms > MAX_PRESENTED_TERMS && !full => Shown::TooLarge(terms),
                        _ => {
                            let form = presented.entry(p).or_insert_with_key(present_by_rates).clone();
                            // the Coulomb friction steps with the rate's sign: written after the polynomial
                            let coulomb = eom.coulomb_in(*quantity, i).cloned();
                            Shown::Form(coulomb.map_or(form.clone(), |c| Expr::add(vec![form, c])))
                        }
                    };
                    entries.push((n, shown));
                }
            }
            let program = stats.then(|| {
                let mut inputs = r.joint_names();
                inputs.extend((1..=r.dof()).map(crate::dynamics::qd));
                inputs.extend((1..=r.dof()).map(crate::dynamics::qdd));
                let forms = entries.iter().filter_map(|(n, e)| match e {
                    Shown::Form(e) => Some((n.clone(), e.clone())),
                    Shown::TooLarge(_) => None,
                });
                Program::build(inputs, forms.collect())
            });
            print_shown(&entries, format, &crate::emit::latex_name, program.as_ref())
        }
        Method::NewtonEuler => {
            let ne = newton_euler(&r, &what).map_err(|e| format!("{}: {e}", r.name))?;
            print_program(&ne.program(), format, stats)
        }
    }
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

/// The dynamics of `kingen eval` from the closed forms (the Newton–Euler program): `M`, `C(q, qd) qd`, `G`, `F`,
/// `tau`. None for a robot without inertial data unless rates were asked for, which is then an error.
///
/// # Errors
/// Rates given for a robot without inertial data, a wrong number of rates, a symbol without a value.
pub fn closed_form_dynamics(
    r: &Robot,
    values: &BTreeMap<Name, f64>,
    qd: Option<&str>,
    qdd: Option<&str>,
) -> Result<Option<DynamicsValues>, String> {
    use crate::dynamics::{newton_euler, Quantity};
    let Some((qd, qdd)) = dynamics_rates(r, qd, qdd)? else { return Ok(None) };
    let mut values = values.clone();
    for i in 0..r.dof() {
        values.insert(crate::dynamics::qd(i + 1), qd[i]);
        values.insert(crate::dynamics::qdd(i + 1), qdd[i]);
    }
    let every = [Quantity::Mass, Quantity::Coriolis, Quantity::Gravity, Quantity::Friction, Quantity::Torque];
    let ne = newton_euler(r, &every).map_err(|e| format!("{}: {e}", r.name))?;
    let out = ne.program().eval(&|n| values.get(&n).copied()).map_err(no_value)?;
    let n = r.dof();
    let mass: Vec<Vec<f64>> = (0..n).map(|i| out[i * n..(i + 1) * n].to_vec()).collect();
    let vector = |k: usize| out[n * n + k * n..n * n + (k + 1) * n].to_vec();
    Ok(Some(DynamicsValues { mass, vectors: [vector(0), vector(1), vector(2), vector(3)] }))
}

/// The same quantities as [`closed_form_dynamics`] from the numeric reference path (RNEA and CRBA), for
/// `--numeric`.
///
/// # Errors
/// As [`closed_form_dynamics`].
pub fn numeric_dynamics(
    r: &Robot,
    values: &BTreeMap<Name, f64>,
    qd: Option<&str>,
    qdd: Option<&str>,
) -> Result<Option<DynamicsValues>, String> {
    use crate::numeric::{coriolis_torques, friction_torques, gravity_torques, mass_matrix, rnea};
    let Some((qd, qdd)) = dynamics_rates(r, qd, qdd)? else { return Ok(None) };
    let q: Vec<f64> = (1..=r.dof()).map(|i| values.get(&Name::joint(i)).copied().unwrap_or(0.0)).collect();
    let num = r.numeric(&|n| values.get(&n).copied()).map_err(no_value)?;
    let m = mass_matrix(&num, &q);
    let mass: Vec<Vec<f64>> = (0..r.dof()).map(|i| (0..r.dof()).map(|j| m[(i, j)]).collect()).collect();
    let v = |d: nalgebra::DVector<f64>| d.iter().copied().collect::<Vec<f64>>();
    let vectors = [
        v(coriolis_torques(&num, &q, &qd)),
        v(gravity_torques(&num, &q)),
        v(friction_torques(&num, &qd)),
        v(rnea(&num, &q, &qd, &qdd)),
    ];
    Ok(Some(DynamicsValues { mass, vectors }))
}

/// The options of `kingen rust`.
#[derive(Clone, Copy, Debug, Default)]
pub struct RustArgs<'a> {
    /// Functions to generate, comma-separated as the user typed them; `None` for every available one.
    pub what: Option<&'a str>,
    /// The functions by name, for a caller that holds them as names (in place of `what`).
    pub functions: Option<&'a [&'a str]>,
    /// The scalar type.
    pub scalar: crate::emit::module::Scalar,
    /// Where sine, cosine and arctangent come from.
    pub trig: crate::emit::module::Trig,
    /// Generate code for `no_std` (math through `libm`).
    pub no_std: bool,
    /// Also generate the batch variants (`fk_batch::<L>`, `fk_many`, ...).
    pub batch: bool,
    /// Write `a * b + c` as fused multiply-adds where the target has them.
    pub fma: bool,
    /// Parameter values, `a2=0.4318,d4=0.4318`; parameters left out become run-time `Params`.
    pub set: Option<&'a str>,
    /// A seven-joint arm's joint that `ik` holds at a value given at run time (`q7`), as the macro's
    /// `ik(free: q7)`.
    pub free: Option<&'a str>,
    /// Write the module to this file instead of printing it.
    pub output: Option<&'a str>,
}

impl RustArgs<'_> {
    /// The emitter's options from `--scalar`, `--trig`, `--no-std`, `--batch`, `--fma`.
    fn options(&self) -> crate::emit::module::RustOptions {
        let (scalar, trig, no_std, batch, fma) = (self.scalar, self.trig, self.no_std, self.batch, self.fma);
        crate::emit::module::RustOptions { scalar, trig, no_std, source_consts: false, batch, fma }
    }

    /// The generated file, printed, or written to `-o FILE` (then a line saying so).
    fn deliver(&self, file: String) -> CliResult {
        match self.output {
            None => Ok(file),
            Some(path) => {
                std::fs::write(path, &file).map_err(|e| format!("-o {path}: {e}"))?;
                Ok(format!("wrote {path} ({} lines)\n", file.lines().count()))
            }
        }
    }
}

/// `kingen rust ROBOT`: the module `kingen_macros::robot!` would generate, as a formatted file.
///
/// # Errors
/// An unknown robot or function, a function not derivable yet, a bad option or `--set` value, an unwritable file.
pub fn rust(name: &str, args: &RustArgs<'_>) -> CliResult {
    let r = crate::cli_emit::bound_robot(name, args.set)?;
    let ks = crate::cli_emit::chosen_kernels(&r, args.what, args.functions, args.free)?;
    let file = crate::emit::rust::module_file(&r, &ks, &args.options())?;
    args.deliver(file)
}

/// The message for a symbol without a value.
fn no_value(n: Name) -> String {
    format!("the symbol `{n}` has no value; give it with --set {n}=VALUE")
}

/// Joint rates and accelerations, `(qd, qdd)`.
type Rates = (Vec<f64>, Vec<f64>);

/// `--qd`/`--qdd` of `kingen eval` for an arm with inertial data (zero when not given); `None` for an arm
/// without, where asking for rates is an error.
fn dynamics_rates(r: &Robot, qd: Option<&str>, qdd: Option<&str>) -> Result<Option<Rates>, String> {
    if !crate::dynamics::has_inertia(r) {
        if qd.is_some() || qdd.is_some() {
            return Err(format!("--qd/--qdd: {} has no inertial data, so it has no dynamics to evaluate", r.name));
        }
        return Ok(None);
    }
    Ok(Some((rates(qd, "--qd", r)?, rates(qdd, "--qdd", r)?)))
}

/// `kingen rotation NAME --format rust`: the generated module of a rotation convention (`matrix` and `angles`,
/// `quaternion` or `rotation_vector`), with the options of `kingen rust` (`what` and `set` are not used).
///
/// # Errors
/// An unknown name, a rotation without a generated form, a bad option, an unwritable file.
pub fn rotation_rust(name: &str, args: &RustArgs<'_>) -> CliResult {
    let named = crate::kinematics::NamedRotation::from_name(name)
        .ok_or_else(|| format!("unknown rotation `{name}`; `kingen rotation --list` shows the names"))?;
    let file =
        crate::emit::rotation::rotation_file(named, name, &args.options()).map_err(|e| format!("{name}: {e}"))?;
    args.deliver(file)
}

/// `kingen dh ROBOT [--convention standard|modified] [-o arm.toml] [--format text|latex|json]`: the DH table
/// found from the robot's joint axes (see [`crate::kinematics::dh_fit`]) with its base and tool transforms, as
/// a table; with `-o` also written as a robot file that reads back to the same forward kinematics.
///
/// # Errors
/// An unknown robot, a robot whose table cannot be found (symbolic and not DH-shaped, degenerate decimal
/// geometry), `--format rust`, an unwritable output file.
pub fn dh(name: &str, convention: crate::robot::Convention, output: Option<&str>, format: Format) -> CliResult {
    use crate::emit::dh_table;
    let r = robot(name)?;
    let fit = crate::kinematics::dh_fit(&r, convention).map_err(|e| e.to_string())?;
    let mut out = match format {
        Format::Text => dh_table::text_table(&r.name, &fit, convention),
        Format::Latex => dh_table::latex_table(&r.name, &fit, convention),
        Format::Json => pretty_json(&dh_table::json_table(&r.name, &fit, convention)),
        Format::Rust => {
            return Err(
                "--format rust: a DH table is printed as text, latex or json; `-o FILE` writes it as a robot file"
                    .into(),
            )
        }
    };
    if let Some(path) = output {
        std::fs::write(path, crate::robot::robot_file(&fit.robot))
            .map_err(|e| format!("-o {path}: cannot write the file: {e}"))?;
        if format == Format::Text {
            let _ = writeln!(out, "wrote {path}");
        }
    }
    Ok(out)
}
