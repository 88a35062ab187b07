//! From the parsed input to what the emitter needs: a [`Robot`], the functions, the options. Every problem is
//! reported at the token it comes from and all of them are collected (`syn::Error::combine`), so that every bad
//! row and option shows in one build.

use crate::ast::{list, Field, JointRow, ParamsBlock, RawOption, RobotInput, RowBody};
use kingen::emit::module::{
    available_for, available_functions, bind, function, ik_applies, unknown_function, RustOptions, Scalar, Trig,
};
use kingen::robot::{parse_robot_with, Convention, Inertial, Joint, JointKind, LoadOptions, Robot};
use kingen::sym::{pi_name, Expr, Name, Q};
use proc_macro2::{Span, TokenStream};
use quote::ToTokens;
use std::fmt::Display;
use std::path::PathBuf;
use syn::spanned::Spanned;

/// Everything the expansion needs.
pub struct Spec {
    /// The arm, with the given parameter values bound.
    pub robot: Robot,
    /// The functions to generate.
    pub functions: Vec<&'static str>,
    /// The joint `ik` holds fixed (0-based): `ik(free: q7)`.
    pub ik_free: Option<usize>,
    /// The emitter's options.
    pub options: RustOptions,
    /// The robot file read, if any (the expansion makes the build depend on it).
    pub file: Option<PathBuf>,
    /// How large the derivation may grow (`budget: 4` is four times the default).
    pub budget: kingen::sym::budget::Budget,
}

/// What a stub needs when validation failed: enough to declare the expected items.
pub struct Stub {
    /// The number of joints, as far as it is known.
    pub dof: usize,
    /// The functions asked for that exist.
    pub functions: Vec<&'static str>,
    /// The scalar type.
    pub scalar: Scalar,
}

/// A name in `functions: [..]`, with `ik`'s optional `(free: q7)`.
struct FunctionItem((syn::Ident, Option<syn::Ident>));

impl syn::parse::Parse for FunctionItem {
    fn parse(input: syn::parse::ParseStream<'_>) -> syn::Result<Self> {
        let id: syn::Ident = input.parse()?;
        if input.is_empty() {
            return Ok(FunctionItem((id, None)));
        }
        let inner;
        syn::parenthesized!(inner in input);
        let key: syn::Ident = inner.parse()?;
        if key != "free" {
            return Err(syn::Error::new(key.span(), "expected `free: q7`"));
        }
        inner.parse::<syn::Token![:]>()?;
        let q: syn::Ident = inner.parse()?;
        Ok(FunctionItem((id, Some(q))))
    }
}

/// Every option, for the "unknown option" message.
const OPTIONS: &[&str] = &[
    "convention",
    "joints",
    "file",
    "tip",
    "params",
    "functions",
    "scalar",
    "trig",
    "no_std",
    "tool",
    "base",
    "gravity",
    "description",
    "source",
    "budget",
    "friction",
    "batch",
    "fma",
];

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

/// A row as converted, with the span to blame for derivation errors.
struct Row {
    span: Span,
    joint: Option<Joint>,
}

/// Checks the input and builds the spec.
///
/// # Errors
/// Every problem found, combined, and what a stub needs.
pub fn validate(input: &RobotInput) -> Result<Spec, (syn::Error, Stub)> {
    let mut errs = Errors::default();
    let mut seen: Vec<String> = Vec::new();
    let mut convention: Option<(Convention, Span)> = None;
    let mut rows: Option<Vec<Row>> = None;
    let mut file: Option<syn::LitStr> = None;
    let mut tip: Option<syn::LitStr> = None;
    let mut params: Vec<Field> = Vec::new();
    let mut functions: Option<Vec<&'static str>> = None;
    let mut function_spans: Vec<(&'static str, Span)> = Vec::new();
    let mut ik_free: Option<(syn::Ident, Span)> = None;
    let mut options = RustOptions::default();
    let mut trig_span = None;
    let mut tool = None;
    let mut base = None;
    let mut gravity = None;
    let mut description = None;
    let mut inline_only: Vec<(String, Span)> = Vec::new();
    let mut budget = kingen::sym::budget::Budget::DEFAULT;
    let mut friction = true;

    for opt in &input.options {
        let key = opt.key.to_string();
        if seen.contains(&key) {
            errs.on(&opt.key, format!("`{key}` is given twice"));
            continue;
        }
        seen.push(key.clone());
        match key.as_str() {
            "convention" => {
                if let Some(id) = errs.ok(one_ident(opt, "convention")) {
                    match id.to_string().as_str() {
                        "standard" => convention = Some((Convention::Standard, id.span())),
                        "modified" => convention = Some((Convention::Modified, id.span())),
                        other => {
                            errs.on(&id, format!("unknown convention `{other}`: expected `standard` or `modified`"))
                        }
                    }
                }
                inline_only.push((key, opt.key.span()));
            }
            "joints" => {
                if let Some(items) = errs.ok(list(&opt.value, "joints")) {
                    if items.is_empty() {
                        errs.at(
                            opt.value_span(),
                            "joints: the table has no rows; add one per joint, e.g. `revolute { a: 0.4318 }`",
                        );
                    }
                    rows = Some(items.into_iter().map(|t| row(t, &mut errs)).collect());
                }
            }
            "file" => {
                file = errs.ok(syn::parse2::<syn::LitStr>(opt.value.clone()).map_err(|_| {
                    syn::Error::new_spanned(
                        &opt.value,
                        "file: expected a path in quotes, relative to the crate's Cargo.toml",
                    )
                }))
            }
            "tip" => {
                tip = errs.ok(syn::parse2::<syn::LitStr>(opt.value.clone()).map_err(|_| {
                    syn::Error::new_spanned(&opt.value, "tip: expected the URDF's tip link in quotes, e.g. \"tool0\"")
                }))
            }
            "params" => {
                if let Some(b) = errs.ok(syn::parse2::<ParamsBlock>(opt.value.clone())) {
                    params = b.fields;
                }
            }
            "functions" => {
                if let Some(items) = errs.ok(list(&opt.value, "functions")) {
                    let mut names = Vec::new();
                    for item in items {
                        let Some(FunctionItem((id, free))) = errs.ok(syn::parse2::<FunctionItem>(item.clone())
                            .map_err(|_| {
                                syn::Error::new_spanned(
                                    &item,
                                    "functions: expected a function name such as `fk`, or `ik(free: q7)`",
                                )
                            }))
                        else {
                            continue;
                        };
                        if let Some(q) = free {
                            if id != "ik" {
                                errs.on(&id, format!("`{id}(free: ..)`: only `ik` takes a free joint"));
                                continue;
                            }
                            let span = q.span();
                            ik_free = Some((q, span));
                        }
                        let name = id.to_string();
                        match function(&name) {
                            None => errs.on(&id, unknown_function(&name)),
                            Some(f) => match f.derive {
                                Err(why) => errs.on(&id, format!("`{name}`: {why}")),
                                Ok(_) if names.contains(&f.name) => {}
                                Ok(_) => {
                                    names.push(f.name);
                                    function_spans.push((f.name, id.span()));
                                }
                            },
                        }
                    }
                    functions = Some(names);
                }
            }
            "scalar" => {
                if let Some(id) = errs.ok(one_ident(opt, "scalar")) {
                    match id.to_string().as_str() {
                        "f64" => options.scalar = Scalar::F64,
                        "f32" => options.scalar = Scalar::F32,
                        other => errs.on(&id, format!("unknown scalar `{other}`: expected `f64` or `f32`")),
                    }
                }
            }
            "trig" => {
                if let Some(id) = errs.ok(one_ident(opt, "trig")) {
                    trig_span = Some(id.span());
                    match id.to_string().as_str() {
                        "fast" => options.trig = Trig::Fast,
                        "std" => options.trig = Trig::Std,
                        "libm" => options.trig = Trig::Libm,
                        other => {
                            errs.on(&id, format!("unknown trig backend `{other}`: expected `fast`, `std` or `libm`"))
                        }
                    }
                }
            }
            "no_std" => options.no_std = errs.ok(boolean(opt)).unwrap_or(false),
            "source" => options.source_consts = errs.ok(boolean(opt)).unwrap_or(false),
            // `batch: true`: also `fk_batch::<L>` over L configurations at once, and `fk_many` over slices
            "batch" => options.batch = errs.ok(boolean(opt)).unwrap_or(false),
            // `fma: true`: `a * b + c` as fused multiply-adds where the target has them
            "fma" => options.fma = errs.ok(boolean(opt)).unwrap_or(false),
            // `friction: false`: the rigid-body model, the file's motors and friction left out
            "friction" => friction = errs.ok(boolean(opt)).unwrap_or(true),
            "budget" => {
                let factor = syn::parse2::<syn::Lit>(opt.value.clone()).ok().and_then(|l| match l {
                    syn::Lit::Int(i) => i.base10_parse::<f64>().ok(),
                    syn::Lit::Float(f) => f.base10_parse::<f64>().ok(),
                    _ => None,
                });
                match factor {
                    Some(f) if f.is_finite() && f > 0.0 => budget = kingen::sym::budget::Budget::scaled(f),
                    _ => errs.at(
                        opt.value_span(),
                        "budget: expected a positive number, a multiple of the default derivation budget (e.g. `4`)",
                    ),
                }
            }
            "tool" | "base" => {
                let m = matrix(&opt.value, &key, &mut errs);
                if key == "tool" {
                    tool = m;
                } else {
                    base = m;
                }
                inline_only.push((key, opt.key.span()));
            }
            "gravity" => {
                gravity = errs
                    .ok(syn::parse2::<syn::Expr>(opt.value.clone()))
                    .and_then(|e| vector::<3>(&e, "gravity", &mut errs));
                inline_only.push((key, opt.key.span()));
            }
            "description" => {
                description = errs.ok(syn::parse2::<syn::LitStr>(opt.value.clone())).map(|s| s.value());
            }
            other => errs.on(&opt.key, format!("unknown option `{other}`: expected one of {}", OPTIONS.join(", "))),
        }
    }

    if options.conflict().is_some() {
        errs.at(
            trig_span.unwrap_or_else(|| input.ident.span()),
            "`trig: std` calls std's sin_cos, which a `no_std: true` module cannot; use `fast` or `libm`",
        );
    }

    if let (Some(t), None) = (&tip, &file) {
        errs.on(t, "tip: chooses the tip link of a URDF `file`; an inline table has no links");
    }

    // The arm: inline or from a file.
    let mut path = None;
    let robot = match (&rows, &file) {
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
        (Some(rows), None) => {
            let joints: Option<Vec<Joint>> = rows.iter().map(|r| r.joint.clone()).collect();
            joints.filter(|j| !j.is_empty()).map(|mut joints| Robot {
                // decimals of pi (`1.5707963267948966`) are read as the multiple, as in a robot file; the
                // module's documentation says so
                notes: kingen::robot::read_table_angles(&mut joints, kingen::robot::AngleReading::default()),
                name: input.ident.to_string(),
                description: description.clone().unwrap_or_default(),
                convention: convention.map_or(Convention::Standard, |c| c.0),
                joints,
                chain: None,
                gravity: gravity.clone().unwrap_or_else(|| [Expr::int(0), Expr::int(0), Expr::Num(Q::new(-981, 100))]),
                base: base.clone(),
                tool: tool.clone(),
                chain_inertial: Vec::new(),
                drives: Vec::new(),
                joint_labels: Vec::new(),
            })
        }
        (None, Some(f)) => {
            for (key, span) in &inline_only {
                errs.at(
                    *span,
                    format!(
                        "`{key}` comes from the robot file; change it there, or write the table inline with `joints`"
                    ),
                );
            }
            let dir = std::env::var_os("CARGO_MANIFEST_DIR").map(PathBuf::from).unwrap_or_default();
            let full = dir.join(f.value());
            match std::fs::read_to_string(&full) {
                Err(e) => {
                    errs.on(
                        f,
                        format!(
                            "cannot read the robot file `{}` (paths are relative to the crate's Cargo.toml): {e}",
                            f.value()
                        ),
                    );
                    None
                }
                Ok(text) => match parse_robot_with(&text, &f.value(), &load_options(f, tip.as_ref(), &mut errs)) {
                    Err(e) => {
                        // a tip that is not a link of the file is the `tip:` token's fault
                        match &tip {
                            Some(t) if e.message.starts_with(&format!("tip {}:", t.value())) => {
                                errs.on(t, format!("{}: {}", e.file, e.message));
                            }
                            _ => errs.on(f, format!("malformed robot file: {e}")),
                        }
                        None
                    }
                    Ok(mut r) => {
                        path = Some(full);
                        if let Some(d) = description.clone() {
                            r.description = d;
                        }
                        Some(r)
                    }
                },
            }
        }
    };

    // Parameter values, checked against the arm's parameters, then each row's derivability.
    let mut free_index: Option<usize> = None;
    let robot = robot.map(|r| if friction { r } else { r.rigid() });
    let robot = robot.map(|r| {
        let known = r.parameters();
        let mut values = Vec::new();
        for f in &params {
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
                Some(n) => {
                    if let Some(v) = expr(&f.value, &mut errs) {
                        values.push((*n, v));
                    }
                }
            }
        }
        let bound = bind(&r, &values);
        // a general chain (from a file) has no rows: it is derived, or not, as a whole
        if bound.chain.is_some() {
            if let Err(e) = kingen::kinematics::forward_kinematics(&bound) {
                errs.at(
                    file.as_ref().map_or(input.ident.span(), |f| f.span()),
                    format!("this chain cannot be derived: {e}"),
                );
            }
        }
        for i in (0..bound.dof()).filter(|_| bound.chain.is_none()) {
            if let Err(e) = kingen::kinematics::link_transform(&bound, i) {
                let span = match (&rows, &file) {
                    (Some(rows), _) => rows[i].span,
                    (_, Some(f)) => f.span(),
                    _ => input.ident.span(),
                };
                errs.at(span, format!("this row cannot be derived: {e}"));
            }
        }
        // the free joint of `ik(free: q7)`: one of the arm's joints
        if let Some((q, span)) = &ik_free {
            let n = bound.dof();
            match q.to_string().strip_prefix('q').and_then(|k| k.parse::<usize>().ok()).filter(|k| (1..=n).contains(k))
            {
                Some(k) => free_index = Some(k - 1),
                None => errs.at(*span, format!("`ik(free: {q})`: expected a joint of this arm, q1 .. q{n}")),
            }
        }
        // a function asked for whose derivation does not exist for this arm (`ik` without a closed form)
        if errs.0.is_none() {
            for (name, span) in &function_spans {
                let applies = match *name {
                    "ik" => Some(ik_applies(&bound, free_index)),
                    _ => function(name).map(|f| (f.applies)(&bound)),
                };
                if let Some(Err(why)) = applies {
                    errs.at(*span, format!("`{name}`: {why}"));
                }
            }
        }
        bound
    });

    let functions = match (functions, &robot) {
        (Some(f), _) => f,
        (None, Some(r)) => available_for(r),
        (None, None) => available_functions(),
    };
    match (errs.0, robot) {
        (None, Some(robot)) => Ok(Spec { robot, functions, ik_free: free_index, options, file: path, budget }),
        (e, robot) => {
            let dof = robot.map(|r| r.dof()).or(rows.as_ref().map(Vec::len)).unwrap_or(0);
            let e = e.unwrap_or_else(|| syn::Error::new(input.ident.span(), "the arm could not be read"));
            Err((e, Stub { dof, functions, scalar: options.scalar }))
        }
    }
}

fn one_ident(opt: &RawOption, what: &str) -> syn::Result<syn::Ident> {
    syn::parse2::<syn::Ident>(opt.value.clone())
        .map_err(|_| syn::Error::new(opt.value_span(), format!("{what}: expected a name such as `{}`", example(what))))
}

fn example(what: &str) -> &'static str {
    match what {
        "convention" => "standard",
        "scalar" => "f64",
        _ => "fast",
    }
}

fn boolean(opt: &RawOption) -> syn::Result<bool> {
    syn::parse2::<syn::LitBool>(opt.value.clone())
        .map(|b| b.value)
        .map_err(|_| syn::Error::new(opt.value_span(), format!("{}: expected `true` or `false`", opt.key)))
}

/// One DH row.
fn row(tokens: TokenStream, errs: &mut Errors) -> Row {
    let span = tokens.span();
    let Some(r) = errs.ok(syn::parse2::<JointRow>(tokens)) else {
        return Row { span, joint: None };
    };
    let kind = match r.kind.to_string().as_str() {
        "revolute" => Some(JointKind::Revolute),
        "prismatic" => Some(JointKind::Prismatic),
        other => {
            errs.on(&r.kind, format!("unknown joint type `{other}`: expected `revolute` or `prismatic`"));
            None
        }
    };
    let zero = Expr::int(0);
    let mut cells: [Option<Expr>; 5] = Default::default(); // a, alpha, d, theta, offset
    let mut inertial: (Option<Expr>, Option<[Expr; 3]>, Option<[Expr; 6]>) = (None, None, None);
    let mut ok = true;
    match &r.body {
        RowBody::Columns { span, cells: given } => {
            if given.len() != 4 {
                errs.at(*span, format!("expected 4 columns (a, alpha, d, theta), found {}", given.len()));
                ok = false;
            } else {
                let values: Vec<Option<Expr>> = given.iter().map(|e| expr(e, errs)).collect();
                ok &= values.iter().all(Option::is_some);
                // The joint's own column holds its offset.
                let (a, alpha, d, theta) = (values[0].clone(), values[1].clone(), values[2].clone(), values[3].clone());
                cells = match kind {
                    Some(JointKind::Prismatic) => [a, alpha, Some(zero.clone()), theta, d],
                    _ => [a, alpha, d, Some(zero.clone()), theta],
                };
            }
        }
        RowBody::Fields { fields, span: braces } => {
            let mut seen: Vec<String> = Vec::new();
            for f in fields {
                let name = f.name.to_string();
                if seen.contains(&name) {
                    errs.on(&f.name, format!("`{name}` is given twice"));
                    ok = false;
                    continue;
                }
                seen.push(name.clone());
                match name.as_str() {
                    "com" => inertial.1 = vector::<3>(&f.value, "com", errs),
                    "inertia" => inertial.2 = vector::<6>(&f.value, "inertia [Ixx, Iyy, Izz, Ixy, Iyz, Ixz]", errs),
                    "theta" if kind == Some(JointKind::Revolute) => {
                        errs.on(
                            &f.name,
                            "`theta` of a revolute joint is its variable; give a constant `offset` instead",
                        );
                        ok = false;
                    }
                    "d" if kind == Some(JointKind::Prismatic) => {
                        errs.on(&f.name, "`d` of a prismatic joint is its variable; give a constant `offset` instead");
                        ok = false;
                    }
                    _ => match FIELDS.iter().position(|n| *n == name) {
                        Some(i) => {
                            let v = expr(&f.value, errs);
                            ok &= v.is_some();
                            if i < 5 {
                                cells[i] = v;
                            } else {
                                inertial.0 = v;
                            }
                        }
                        None => {
                            errs.on(&f.name, format!("unknown field `{name}`: expected one of {}", FIELDS.join(", ")));
                            ok = false;
                        }
                    },
                }
            }
            if inertial.0.is_none() && (inertial.1.is_some() || inertial.2.is_some()) {
                errs.at(*braces, "`com` or `inertia` given without `mass`; add `mass: ...`");
                ok = false;
            }
        }
    }
    let joint = match (kind, ok) {
        (Some(kind), true) => {
            let [a, alpha, d, theta, offset] = cells.map(|c| c.unwrap_or_else(|| zero.clone()));
            let inertial = inertial.0.map(|mass| Inertial {
                mass,
                com: inertial.1.unwrap_or_default(),
                inertia: inertial.2.unwrap_or_default(),
            });
            Some(Joint { kind, a, alpha, d, theta, offset, inertial })
        }
        _ => None,
    };
    Row { span, joint }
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
    let bad = |errs: &mut Errors| {
        errs.on(e, "expected a number, a name or an arithmetic expression of them, such as `-pi/2` or `a2 + 0.1`");
        None
    };
    match e {
        syn::Expr::Lit(l) => {
            let digits = match &l.lit {
                syn::Lit::Int(i) if matches!(i.suffix(), "" | "f64" | "f32") => i.base10_digits().to_string(),
                syn::Lit::Float(f) if matches!(f.suffix(), "" | "f64" | "f32") => f.base10_digits().to_string(),
                _ => return bad(errs),
            };
            match Q::parse_decimal(&digits) {
                Some(q) => Some(Expr::Num(q)),
                None => bad(errs),
            }
        }
        syn::Expr::Path(p) if p.qself.is_none() => {
            let Some(id) = p.path.get_ident() else { return bad(errs) };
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
        syn::Expr::Unary(u) if matches!(u.op, syn::UnOp::Neg(_)) => expr(&u.expr, errs).map(Expr::neg),
        syn::Expr::Paren(p) => expr(&p.expr, errs),
        syn::Expr::Group(g) => expr(&g.expr, errs),
        syn::Expr::Binary(b) => {
            let (l, r) = (expr(&b.left, errs), expr(&b.right, errs));
            let (l, r) = (l?, r?);
            match b.op {
                syn::BinOp::Add(_) => Some(Expr::add(vec![l, r])),
                syn::BinOp::Sub(_) => Some(Expr::sub(l, r)),
                syn::BinOp::Mul(_) => Some(Expr::mul(vec![l, r])),
                syn::BinOp::Div(_) => Some(Expr::div(l, r)),
                _ => bad(errs),
            }
        }
        _ => bad(errs),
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
