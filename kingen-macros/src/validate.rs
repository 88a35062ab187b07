//! From the parsed input to what the emitter needs: a [`Robot`], the functions, the options. Every problem is
//! reported at the token it comes from and all of them are collected (`syn::Error::combine`), so that every bad
//! row and option shows in one build.

use crate::ast::{list, Field, JointRow, ParamsBlock, RawOption, RobotInput, RowBody};
use crate::row_spans::RowSpans;
use kingen::emit::module::{
    available_for, available_functions, bind, function, ik_applies, unknown_function, RustOptions, Scalar, Trig,
};
use kingen::robot::{parse_robot_with, Convention, Inertial, Joint, JointKind, LoadOptions, Robot};
use kingen::sym::budget::Budget;
use kingen::sym::{pi_name, Expr, Name, Q};
use proc_macro2::{Span, TokenStream};
use quote::ToTokens;
use std::fmt::Display;
use std::path::PathBuf;

/// Everything the expansion needs.
pub struct Spec {
    /// The arm, with the given parameter values bound.
    pub robot: Robot,
    /// The functions to generate.
    pub functions: Vec<&'static str>,
    /// Where each function of `functions: [..]` is named; empty without the option (every function that applies).
    pub function_spans: Vec<(&'static str, Span)>,
    /// The rows of an inline table, to blame for a derivation error about one of them (empty for a robot file).
    pub rows: Vec<RowSpans>,
    /// The joint `ik` holds fixed (0-based): `ik(free: q7)`.
    pub ik_free: Option<usize>,
    /// The emitter's options.
    pub options: RustOptions,
    /// The robot file read, if any (the expansion makes the build depend on it).
    pub file: Option<PathBuf>,
    /// How large the derivation may grow (`budget: 4` is four times the default).
    pub budget: Budget,
}

impl Spec {
    /// The stub to expand to when the derivation fails.
    pub fn stub(&self) -> Stub {
        Stub {
            dof: self.robot.dof(),
            functions: self.functions.clone(),
            params: self.robot.parameters(),
            ik_free: self.ik_free.is_some(),
            options: self.options,
        }
    }
}

/// What a stub needs when validation or the derivation failed: enough to declare the expected items.
pub struct Stub {
    /// The number of joints, as far as it is known.
    pub dof: usize,
    /// The functions asked for that exist.
    pub functions: Vec<&'static str>,
    /// The parameters left symbolic, as far as they are known: the functions then take `p: &Params`.
    pub params: Vec<Name>,
    /// Whether `ik` takes the value of a free joint (`ik(free: q7)`).
    pub ik_free: bool,
    /// The emitter's options (the scalar type, the batch variants).
    pub options: RustOptions,
}

/// A name in `functions: [..]`, with `ik`'s optional `(free: q7)`.
struct FunctionItem {
    name: syn::Ident,
    free: Option<syn::Ident>,
}

impl syn::parse::Parse for FunctionItem {
    fn parse(input: syn::parse::ParseStream<'_>) -> syn::Result<Self> {
        let name: syn::Ident = input.parse()?;
        if input.is_empty() {
            return Ok(FunctionItem { name, free: None });
        }
        let inner;
        syn::parenthesized!(inner in input);
        let key: syn::Ident = inner.parse()?;
        if key != "free" {
            return Err(syn::Error::new(key.span(), "expected `free: q7`"));
        }
        inner.parse::<syn::Token![:]>()?;
        Ok(FunctionItem { name, free: Some(inner.parse()?) })
    }
}

/// Reads one option's value into the state.
type Handler = fn(&mut State, &RawOption, &mut Errors);

/// Every option and what reads it, in the order the "unknown option" message lists them.
const HANDLERS: &[(&str, Handler)] = &[
    ("convention", convention),
    ("joints", joints),
    ("file", |st, opt, errs| {
        st.file = string(opt, "file: expected a path in quotes, relative to the crate's Cargo.toml", errs);
    }),
    ("tip", |st, opt, errs| {
        st.tip = string(opt, "tip: expected the URDF's tip link in quotes, e.g. \"tool0\"", errs);
    }),
    ("params", |st, opt, errs| {
        if let Some(b) = errs.ok(syn::parse2::<ParamsBlock>(opt.value.clone())) {
            st.params = b.fields;
        }
    }),
    ("functions", functions),
    ("scalar", |st, opt, errs| {
        if let Some((s, _)) = choice(opt, "scalar", &[("f64", Scalar::F64), ("f32", Scalar::F32)], errs) {
            st.options.scalar = s;
        }
    }),
    ("trig", trig),
    ("no_std", |st, opt, errs| st.options.no_std = boolean(opt, errs).unwrap_or(false)),
    ("tool", |st, opt, errs| st.tool = matrix(&opt.value, "tool", errs)),
    ("base", |st, opt, errs| st.base = matrix(&opt.value, "base", errs)),
    ("gravity", |st, opt, errs| {
        st.gravity =
            errs.ok(syn::parse2::<syn::Expr>(opt.value.clone())).and_then(|e| vector::<3>(&e, "gravity", errs));
    }),
    ("description", |st, opt, errs| {
        st.description = errs.ok(syn::parse2::<syn::LitStr>(opt.value.clone())).map(|s| s.value());
    }),
    ("source", |st, opt, errs| st.options.source_consts = boolean(opt, errs).unwrap_or(false)),
    ("budget", budget),
    // `friction: false`: the rigid-body model, the file's motors and friction left out
    ("friction", |st, opt, errs| st.rigid = !boolean(opt, errs).unwrap_or(true)),
    // `batch: true`: also `fk_batch::<L>` over L configurations at once, and `fk_many` over slices
    ("batch", |st, opt, errs| st.options.batch = boolean(opt, errs).unwrap_or(false)),
    // `fma: true`: `a * b + c` as fused multiply-adds where the target has them
    ("fma", |st, opt, errs| st.options.fma = boolean(opt, errs).unwrap_or(false)),
];

/// The options that describe the arm, which a robot file does instead.
const INLINE_ONLY: &[&str] = &["convention", "tool", "base", "gravity"];

const FIELDS: &[&str] = &["a", "alpha", "d", "theta", "offset", "mass", "com", "inertia"];

/// Collected errors.
#[derive(Default)]
struct Errors(Option<syn::Error>);

impl Errors {
    fn push(&mut self, e: syn::Error) {
        match &mut self.0 {
            Some(all) => all.combine(e),
            None => self.0 = Some(e),
        }
    }
    fn at(&mut self, span: Span, msg: impl Display) {
        self.push(syn::Error::new(span, msg));
    }
    fn on<T: ToTokens>(&mut self, tokens: T, msg: impl Display) {
        self.push(syn::Error::new_spanned(tokens, msg));
    }
    fn ok<T>(&mut self, r: syn::Result<T>) -> Option<T> {
        r.map_err(|e| self.push(e)).ok()
    }
}

/// What the options say, as read so far.
#[derive(Default)]
struct State {
    convention: Option<Convention>,
    rows: Option<Vec<Row>>,
    file: Option<syn::LitStr>,
    tip: Option<syn::LitStr>,
    params: Vec<Field>,
    /// `functions: [..]`, each function once, with where it is named.
    functions: Option<Vec<(&'static str, Span)>>,
    /// The `q7` of `ik(free: q7)`.
    ik_free: Option<syn::Ident>,
    options: RustOptions,
    /// The backend named by `trig:`, to blame for a conflict with `no_std`.
    trig_span: Option<Span>,
    tool: Option<[[Expr; 4]; 4]>,
    base: Option<[[Expr; 4]; 4]>,
    gravity: Option<[Expr; 3]>,
    description: Option<String>,
    /// The [`INLINE_ONLY`] options given, with the key's span.
    inline_only: Vec<(String, Span)>,
    budget: Budget,
    /// `friction: false`.
    rigid: bool,
}

/// A row as converted, with the tokens to blame for derivation errors.
struct Row {
    spans: RowSpans,
    joint: Option<Joint>,
}

/// Checks the input and builds the spec.
///
/// # Errors
/// Every problem found, combined, and what a stub needs.
pub fn validate(input: &RobotInput) -> Result<Spec, (syn::Error, Stub)> {
    let mut errs = Errors::default();
    let st = read_options(&input.options, &mut errs);
    check_combinations(&st, input, &mut errs);
    let (robot, path) = arm(&st, input, &mut errs).unzip();
    let robot = robot.map(|r| if st.rigid { r.rigid() } else { r });
    let robot = robot.map(|r| bind_params(&r, &st.params, &mut errs));
    let mut free = None;
    if let Some(bound) = &robot {
        check_derivable(bound, &st, input, &mut errs);
        free = st.ik_free.as_ref().and_then(|q| free_joint(q, bound.dof(), &mut errs));
        if errs.0.is_none() {
            check_applies(bound, st.functions.as_deref().unwrap_or_default(), free, &mut errs);
        }
    }
    let functions = match (&st.functions, &robot) {
        (Some(f), _) => f.iter().map(|(name, _)| *name).collect(),
        (None, Some(r)) => available_for(r),
        (None, None) => available_functions(),
    };
    match (errs.0, robot) {
        (None, Some(robot)) => Ok(Spec {
            robot,
            functions,
            function_spans: st.functions.unwrap_or_default(),
            rows: st.rows.into_iter().flatten().map(|r| r.spans).collect(),
            ik_free: free,
            options: st.options,
            file: path.flatten(),
            budget: st.budget,
        }),
        (e, robot) => {
            let dof = robot.as_ref().map(Robot::dof).or(st.rows.as_ref().map(Vec::len)).unwrap_or(0);
            let params = robot.as_ref().map(Robot::parameters).unwrap_or_default();
            let e = e.unwrap_or_else(|| syn::Error::new(input.ident.span(), "the arm could not be read"));
            Err((e, Stub { dof, functions, params, ik_free: st.ik_free.is_some(), options: st.options }))
        }
    }
}

/// Each option read by its handler; an option given twice, or unknown, is an error at its key.
fn read_options(options: &[RawOption], errs: &mut Errors) -> State {
    let mut st = State::default();
    let mut seen: Vec<String> = Vec::new();
    for opt in options {
        let key = opt.key.to_string();
        if seen.contains(&key) {
            errs.on(&opt.key, format!("`{key}` is given twice"));
            continue;
        }
        seen.push(key.clone());
        match HANDLERS.iter().find(|(name, _)| *name == key) {
            Some((_, handle)) => handle(&mut st, opt, errs),
            None => {
                let names: Vec<&str> = HANDLERS.iter().map(|(name, _)| *name).collect();
                errs.on(&opt.key, format!("unknown option `{key}`: expected one of {}", names.join(", ")));
            }
        }
        if INLINE_ONLY.contains(&key.as_str()) {
            st.inline_only.push((key, opt.key.span()));
        }
    }
    st
}

fn convention(st: &mut State, opt: &RawOption, errs: &mut Errors) {
    let choices = [("standard", Convention::Standard), ("modified", Convention::Modified)];
    st.convention = choice(opt, "convention", &choices, errs).map(|(c, _)| c);
}

fn trig(st: &mut State, opt: &RawOption, errs: &mut Errors) {
    let choices = [("fast", Trig::Fast), ("std", Trig::Std), ("libm", Trig::Libm)];
    if let Some((t, span)) = choice(opt, "trig backend", &choices, errs) {
        st.options.trig = t;
        st.trig_span = Some(span);
    }
}

fn joints(st: &mut State, opt: &RawOption, errs: &mut Errors) {
    let Some(items) = errs.ok(list(&opt.value, "joints")) else { return };
    if items.is_empty() {
        errs.at(opt.value_span(), "joints: the table has no rows; add one per joint, e.g. `revolute { a: 0.4318 }`");
    }
    st.rows = Some(items.into_iter().map(|t| row(t, errs)).collect());
}

fn functions(st: &mut State, opt: &RawOption, errs: &mut Errors) {
    let Some(items) = errs.ok(list(&opt.value, "functions")) else { return };
    let mut named: Vec<(&'static str, Span)> = Vec::new();
    for item in items {
        match function_item(&item, &mut st.ik_free, errs) {
            Some((name, _)) if named.iter().any(|(n, _)| *n == name) => {}
            Some(f) => named.push(f),
            None => {}
        }
    }
    st.functions = Some(named);
}

/// One name of `functions: [..]` and its span, when it names a function that can be derived; `ik(free: q7)`
/// sets `ik_free`.
fn function_item(
    item: &TokenStream,
    ik_free: &mut Option<syn::Ident>,
    errs: &mut Errors,
) -> Option<(&'static str, Span)> {
    let FunctionItem { name: id, free } = errs.ok(syn::parse2::<FunctionItem>(item.clone()).map_err(|_| {
        syn::Error::new_spanned(item, "functions: expected a function name such as `fk`, or `ik(free: q7)`")
    }))?;
    if let Some(q) = free {
        if id != "ik" {
            errs.on(&id, format!("`{id}(free: ..)`: only `ik` takes a free joint"));
            return None;
        }
        *ik_free = Some(q);
    }
    let name = id.to_string();
    let Some(f) = function(&name) else {
        errs.on(&id, unknown_function(&name));
        return None;
    };
    match f.derive {
        Err(why) => {
            errs.on(&id, format!("`{name}`: {why}"));
            None
        }
        Ok(_) => Some((f.name, id.span())),
    }
}

fn budget(st: &mut State, opt: &RawOption, errs: &mut Errors) {
    let factor = syn::parse2::<syn::Lit>(opt.value.clone()).ok().and_then(|l| match l {
        syn::Lit::Int(i) => i.base10_parse::<f64>().ok(),
        syn::Lit::Float(f) => f.base10_parse::<f64>().ok(),
        _ => None,
    });
    match factor {
        Some(f) if f.is_finite() && f > 0.0 => st.budget = Budget::scaled(f),
        _ => errs.at(
            opt.value_span(),
            "budget: expected a positive number, a multiple of the default derivation budget (e.g. `4`)",
        ),
    }
}

/// A value that is one of a few names (`scalar: f64`), and the name's span; the first choice is the example.
fn choice<T: Copy>(opt: &RawOption, noun: &str, choices: &[(&str, T)], errs: &mut Errors) -> Option<(T, Span)> {
    let Ok(id) = syn::parse2::<syn::Ident>(opt.value.clone()) else {
        errs.at(opt.value_span(), format!("{}: expected a name such as `{}`", opt.key, choices[0].0));
        return None;
    };
    named(&id, noun, choices, errs).map(|v| (v, id.span()))
}

/// The choice `id` names; an unknown name is an error at it that lists the choices.
fn named<T: Copy>(id: &syn::Ident, noun: &str, choices: &[(&str, T)], errs: &mut Errors) -> Option<T> {
    let name = id.to_string();
    let found = choices.iter().find(|(n, _)| *n == name).map(|(_, v)| *v);
    if found.is_none() {
        let quoted: Vec<String> = choices.iter().map(|(n, _)| format!("`{n}`")).collect();
        let (last, rest) = quoted.split_last().expect("choices are given");
        let expected = if rest.is_empty() { last.clone() } else { format!("{} or {last}", rest.join(", ")) };
        errs.on(id, format!("unknown {noun} `{name}`: expected {expected}"));
    }
    found
}

/// A quoted string, `msg` the error otherwise.
fn string(opt: &RawOption, msg: &str, errs: &mut Errors) -> Option<syn::LitStr> {
    errs.ok(syn::parse2::<syn::LitStr>(opt.value.clone()).map_err(|_| syn::Error::new_spanned(&opt.value, msg)))
}

fn boolean(opt: &RawOption, errs: &mut Errors) -> Option<bool> {
    let b = syn::parse2::<syn::LitBool>(opt.value.clone())
        .map(|b| b.value)
        .map_err(|_| syn::Error::new(opt.value_span(), format!("{}: expected `true` or `false`", opt.key)));
    errs.ok(b)
}

/// Options that contradict each other.
fn check_combinations(st: &State, input: &RobotInput, errs: &mut Errors) {
    if st.options.conflict().is_some() {
        errs.at(
            st.trig_span.unwrap_or_else(|| input.ident.span()),
            "`trig: std` calls std's sin_cos, which a `no_std: true` module cannot; use `fast` or `libm`",
        );
    }
    if let (Some(t), None) = (&st.tip, &st.file) {
        errs.on(t, "tip: chooses the tip link of a URDF `file`; an inline table has no links");
    }
}

/// The arm, inline or from a file (with the file's path).
fn arm(st: &State, input: &RobotInput, errs: &mut Errors) -> Option<(Robot, Option<PathBuf>)> {
    match (&st.rows, &st.file) {
        (Some(_), Some(f)) => {
            errs.on(f, "give either an inline table (`joints`) or a robot file (`file`), not both");
            None
        }
        (None, None) => {
            errs.on(
                &input.ident,
                "expected the arm: `joints: [...]` (an inline DH table) or `file: \"...\"` (a robot file)",
            );
            None
        }
        (Some(rows), None) => inline_robot(rows, st, input).map(|r| (r, None)),
        (None, Some(f)) => {
            for (key, span) in &st.inline_only {
                errs.at(
                    *span,
                    format!(
                        "`{key}` comes from the robot file; change it there, or write the table inline with `joints`"
                    ),
                );
            }
            robot_file(f, st, errs).map(|(r, path)| (r, Some(path)))
        }
    }
}

/// The arm of an inline table, when every row is right.
fn inline_robot(rows: &[Row], st: &State, input: &RobotInput) -> Option<Robot> {
    let joints: Option<Vec<Joint>> = rows.iter().map(|r| r.joint.clone()).collect();
    joints.filter(|j| !j.is_empty()).map(|mut joints| Robot {
        // decimals of pi (`1.5707963267948966`) are read as the multiple, as in a robot file; the module's
        // documentation says so
        notes: kingen::robot::read_table_angles(&mut joints, kingen::robot::AngleReading::default()),
        name: input.ident.to_string(),
        description: st.description.clone().unwrap_or_default(),
        convention: st.convention.unwrap_or(Convention::Standard),
        joints,
        chain: None,
        gravity: st.gravity.clone().unwrap_or_else(|| [Expr::int(0), Expr::int(0), Expr::Num(Q::new(-981, 100))]),
        base: st.base.clone(),
        tool: st.tool.clone(),
        chain_inertial: Vec::new(),
        drives: Vec::new(),
        joint_labels: Vec::new(),
    })
}

/// The arm of a robot file and the file's full path; `description:` overrides the file's.
fn robot_file(f: &syn::LitStr, st: &State, errs: &mut Errors) -> Option<(Robot, PathBuf)> {
    let dir = std::env::var_os("CARGO_MANIFEST_DIR").map(PathBuf::from).unwrap_or_default();
    let full = dir.join(f.value());
    let text = match std::fs::read_to_string(&full) {
        Ok(text) => text,
        Err(e) => {
            let msg = format!(
                "cannot read the robot file `{}` (paths are relative to the crate's Cargo.toml): {e}",
                f.value()
            );
            errs.on(f, msg);
            return None;
        }
    };
    match parse_robot_with(&text, &f.value(), &load_options(f, st.tip.as_ref(), errs)) {
        Err(e) => {
            // a tip that is not a link of the file is the `tip:` token's fault
            match &st.tip {
                Some(t) if e.message.starts_with(&format!("tip {}:", t.value())) => {
                    errs.on(t, format!("{}: {}", e.file, e.message));
                }
                _ => errs.on(f, format!("malformed robot file: {e}")),
            }
            None
        }
        Ok(mut r) => {
            if let Some(d) = &st.description {
                r.description.clone_from(d);
            }
            Some((r, full))
        }
    }
}

/// The arm with the values of `params` bound; a name that is not a parameter of the arm is an error at it.
fn bind_params(robot: &Robot, params: &[Field], errs: &mut Errors) -> Robot {
    let known = robot.parameters();
    let mut values = Vec::new();
    for f in params {
        let name = f.name.to_string();
        match known.iter().find(|n| n.as_str() == name) {
            None => {
                let list: Vec<&str> = known.iter().map(Name::as_str).collect();
                let hint = if list.is_empty() {
                    "it has none".to_string()
                } else {
                    format!("its parameters are {}", list.join(", "))
                };
                errs.on(&f.name, format!("`{name}` is not a parameter of this arm; {hint}"));
            }
            Some(n) => values.extend(expr(&f.value, errs).map(|v| (*n, v))),
        }
    }
    bind(robot, &values)
}

/// Whether the arm's geometry can be derived: a table row by row (each error at its row), a general chain as a
/// whole.
fn check_derivable(bound: &Robot, st: &State, input: &RobotInput, errs: &mut Errors) {
    // a general chain (from a file) has no rows: it is derived, or not, as a whole
    if bound.chain.is_some() {
        if let Err(e) = kingen::kinematics::forward_kinematics(bound) {
            errs.at(
                st.file.as_ref().map_or(input.ident.span(), |f| f.span()),
                format!("this chain cannot be derived: {e}"),
            );
        }
        return;
    }
    for i in 0..bound.dof() {
        if let Err(e) = kingen::kinematics::link_transform(bound, i) {
            let msg = format!("this row cannot be derived: {e}");
            match (&st.rows, &st.file) {
                (Some(rows), _) => errs.on(rows[i].spans.tokens_of(e.at.as_ref().map_or("", |a| &a.field)), msg),
                (_, Some(f)) => errs.on(f, msg),
                _ => errs.at(input.ident.span(), msg),
            }
        }
    }
}

/// The free joint of `ik(free: q7)` (0-based): one of the arm's `n` joints.
fn free_joint(q: &syn::Ident, n: usize, errs: &mut Errors) -> Option<usize> {
    let k = q.to_string().strip_prefix('q').and_then(|k| k.parse::<usize>().ok()).filter(|k| (1..=n).contains(k));
    if k.is_none() {
        errs.at(q.span(), format!("`ik(free: {q})`: expected a joint of this arm, q1 .. q{n}"));
    }
    k.map(|k| k - 1)
}

/// A function asked for whose derivation does not exist for this arm (`ik` without a closed form), at its name.
fn check_applies(bound: &Robot, functions: &[(&'static str, Span)], free: Option<usize>, errs: &mut Errors) {
    for (name, span) in functions {
        let applies = match *name {
            "ik" => Some(ik_applies(bound, free)),
            _ => function(name).map(|f| (f.applies)(bound)),
        };
        if let Some(Err(why)) = applies {
            errs.at(*span, format!("`{name}`: {why}"));
        }
    }
}

/// A row's cells as given: `a, alpha, d, theta, offset` (zero where `None`) and the inertial data.
#[derive(Default)]
struct Cells {
    dh: [Option<Expr>; 5],
    mass: Option<Expr>,
    com: Option<[Expr; 3]>,
    inertia: Option<[Expr; 6]>,
}

/// One DH row.
fn row(tokens: TokenStream, errs: &mut Errors) -> Row {
    match errs.ok(syn::parse2::<JointRow>(tokens.clone())) {
        Some(r) => Row { joint: joint(&r, errs), spans: RowSpans::of(tokens, &r) },
        None => Row { joint: None, spans: RowSpans::whole(tokens) },
    }
}

/// The joint a row describes; `None` when something in it is wrong (every problem reported).
fn joint(r: &JointRow, errs: &mut Errors) -> Option<Joint> {
    let kinds = [("revolute", JointKind::Revolute), ("prismatic", JointKind::Prismatic)];
    let kind = named(&r.kind, "joint type", &kinds, errs);
    let cells = match &r.body {
        RowBody::Columns { span, cells } => columns(*span, cells, kind, errs),
        RowBody::Fields { span, fields } => named_fields(*span, fields, kind, errs),
    };
    let (kind, cells) = (kind?, cells?);
    let zero = Expr::int(0);
    let [a, alpha, d, theta, offset] = cells.dh.map(|c| c.unwrap_or_else(|| zero.clone()));
    let inertial = cells.mass.map(|mass| Inertial {
        mass,
        com: cells.com.unwrap_or_default(),
        inertia: cells.inertia.unwrap_or_default(),
    });
    Some(Joint { kind, a, alpha, d, theta, offset, inertial })
}

/// `revolute(a, alpha, d, theta)`: the joint's own column holds its offset.
fn columns(span: Span, given: &[syn::Expr], kind: Option<JointKind>, errs: &mut Errors) -> Option<Cells> {
    let Ok([a, alpha, d, theta]) = <&[syn::Expr; 4]>::try_from(given) else {
        errs.at(span, format!("expected 4 columns (a, alpha, d, theta), found {}", given.len()));
        return None;
    };
    let [a, alpha, d, theta] = [a, alpha, d, theta].map(|e| expr(e, errs));
    let ok = [&a, &alpha, &d, &theta].iter().all(|c| c.is_some());
    let zero = Some(Expr::int(0));
    let dh = match kind {
        Some(JointKind::Prismatic) => [a, alpha, zero, theta, d],
        _ => [a, alpha, d, zero, theta],
    };
    ok.then(|| Cells { dh, ..Cells::default() })
}

/// `revolute { a: .., mass: .. }`: each field once, `com` and `inertia` only beside a `mass`.
fn named_fields(braces: Span, fields: &[Field], kind: Option<JointKind>, errs: &mut Errors) -> Option<Cells> {
    let mut cells = Cells::default();
    let mut ok = true;
    let mut seen: Vec<String> = Vec::new();
    for f in fields {
        let name = f.name.to_string();
        if seen.contains(&name) {
            errs.on(&f.name, format!("`{name}` is given twice"));
            ok = false;
            continue;
        }
        ok &= field(&mut cells, f, &name, kind, errs);
        seen.push(name);
    }
    if cells.mass.is_none() && (cells.com.is_some() || cells.inertia.is_some()) {
        errs.at(braces, "`com` or `inertia` given without `mass`; add `mass: ...`");
        ok = false;
    }
    ok.then_some(cells)
}

/// Reads field `name` into `cells`; false when it is not a field of this joint or its value is not a cell.
fn field(cells: &mut Cells, f: &Field, name: &str, kind: Option<JointKind>, errs: &mut Errors) -> bool {
    match name {
        // a wrong vector is reported but leaves the row's joint standing
        "com" => cells.com = vector::<3>(&f.value, "com", errs),
        "inertia" => cells.inertia = vector::<6>(&f.value, "inertia [Ixx, Iyy, Izz, Ixy, Iyz, Ixz]", errs),
        "theta" if kind == Some(JointKind::Revolute) => {
            errs.on(&f.name, "`theta` of a revolute joint is its variable; give a constant `offset` instead");
            return false;
        }
        "d" if kind == Some(JointKind::Prismatic) => {
            errs.on(&f.name, "`d` of a prismatic joint is its variable; give a constant `offset` instead");
            return false;
        }
        _ => {
            let Some(i) = FIELDS.iter().position(|n| *n == name) else {
                errs.on(&f.name, format!("unknown field `{name}`: expected one of {}", FIELDS.join(", ")));
                return false;
            };
            let v = expr(&f.value, errs);
            let ok = v.is_some();
            if i < 5 {
                cells.dh[i] = v;
            } else {
                cells.mass = v;
            }
            return ok;
        }
    }
    true
}

/// `[x, y, z]` of `N` expressions.
fn vector<const N: usize>(e: &syn::Expr, what: &str, errs: &mut Errors) -> Option<[Expr; N]> {
    let syn::Expr::Array(a) = e else {
        errs.on(e, format!("{what}: expected {N} values in brackets"));
        return None;
    };
    if a.elems.len() != N {
        errs.on(e, format!("{what}: expected {N} values, found {}", a.elems.len()));
        return None;
    }
    let v: Option<Vec<Expr>> = a.elems.iter().map(|x| expr(x, errs)).collect();
    v.and_then(|v| v.try_into().ok())
}

fn matrix(tokens: &TokenStream, what: &str, errs: &mut Errors) -> Option<[[Expr; 4]; 4]> {
    let e = errs.ok(syn::parse2::<syn::Expr>(tokens.clone()))?;
    let syn::Expr::Array(rows) = &e else {
        errs.on(&e, format!("{what}: expected a 4x4 matrix, `[[..], [..], [..], [..]]`"));
        return None;
    };
    if rows.elems.len() != 4 {
        errs.on(&e, format!("{what}: expected 4 rows, found {}", rows.elems.len()));
        return None;
    }
    let m: Option<Vec<[Expr; 4]>> = rows.elems.iter().map(|r| vector::<4>(r, &format!("{what} row"), errs)).collect();
    m.and_then(|m| m.try_into().ok())
}

/// A cell: numbers (exact, as written), names, `pi`, `+ - * /` and parentheses.
fn expr(e: &syn::Expr, errs: &mut Errors) -> Option<Expr> {
    let value = match e {
        syn::Expr::Lit(l) => number(&l.lit),
        syn::Expr::Path(p) if p.qself.is_none() => match p.path.get_ident() {
            Some(id) => return symbol(id, errs),
            None => None,
        },
        syn::Expr::Unary(u) if matches!(u.op, syn::UnOp::Neg(_)) => return expr(&u.expr, errs).map(Expr::neg),
        syn::Expr::Paren(p) => return expr(&p.expr, errs),
        syn::Expr::Group(g) => return expr(&g.expr, errs),
        syn::Expr::Binary(b) => {
            let (l, r) = (expr(&b.left, errs), expr(&b.right, errs));
            let (l, r) = (l?, r?);
            match b.op {
                syn::BinOp::Add(_) => Some(Expr::add(vec![l, r])),
                syn::BinOp::Sub(_) => Some(Expr::sub(l, r)),
                syn::BinOp::Mul(_) => Some(Expr::mul(vec![l, r])),
                syn::BinOp::Div(_) => Some(Expr::div(l, r)),
                _ => None,
            }
        }
        _ => None,
    };
    if value.is_none() {
        errs.on(e, "expected a number, a name or an arithmetic expression of them, such as `-pi/2` or `a2 + 0.1`");
    }
    value
}

/// A number literal, exactly as written (`f64` and `f32` suffixes allowed).
fn number(lit: &syn::Lit) -> Option<Expr> {
    let digits = match lit {
        syn::Lit::Int(i) if matches!(i.suffix(), "" | "f64" | "f32") => i.base10_digits(),
        syn::Lit::Float(f) if matches!(f.suffix(), "" | "f64" | "f32") => f.base10_digits(),
        _ => return None,
    };
    Q::parse_decimal(digits).map(Expr::Num)
}

/// `pi`, or a parameter's name (a joint variable is not a constant).
fn symbol(id: &syn::Ident, errs: &mut Errors) -> Option<Expr> {
    let s = id.to_string();
    if s == "pi" || s == "PI" {
        return Some(Expr::Sym(pi_name()));
    }
    match Name::new(&s) {
        Some(n) if n.joint_index().is_none() => Some(Expr::Sym(n)),
        Some(_) => {
            errs.on(id, format!("`{s}` is a joint variable; a cell is a constant or a parameter"));
            None
        }
        None => {
            errs.on(id, format!("`{s}` is too long for a parameter name"));
            None
        }
    }
}

/// How the robot file is read: the URDF tip link of `tip:` (a `tip:` beside a file that is not a URDF is
/// reported at it).
fn load_options(file: &syn::LitStr, tip: Option<&syn::LitStr>, errs: &mut Errors) -> LoadOptions {
    if let Some(t) = tip {
        if !file.value().to_ascii_lowercase().ends_with(".urdf") {
            errs.on(t, "tip: chooses the tip link of a URDF file; this robot file is not a `.urdf`");
        }
    }
    LoadOptions { tip: tip.map(syn::LitStr::value), ..LoadOptions::default() }
}
