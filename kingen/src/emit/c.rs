//! The C emitter: [`Kernel`]s of one arm -> one header-only C99 file of `static inline` functions over fixed-size
//! arrays, the same straight-line programs the Rust emitter writes (no branch, loop or allocation).
//!
//! Every function writes its result through its last arguments: `void arm_fk(const double q[6], double
//! out[4][4])`; `ik` also fills `int valid[B]` (1 when the branch reaches the pose), as the Rust `ik` returns
//! `([[T; n]; B], [bool; B])`. Parameters left symbolic come in a `const arm_params *p` before the outputs.
//! Sines and cosines come from kingen's branch-free sincos and atan2 ported to C (`fastmath.h`, pasted in once
//! under its own include guard) or from `<math.h>`.

use super::infix::{bindings, fresh_name, taken_names, Infix, Prec, Syntax};
use super::module::{Kernel, KernelArg, Scalar, Trig};
use crate::robot::Robot;
use crate::sym::{Expr, Func, Name};
use std::collections::HashMap;
use std::fmt::Write;

/// kingen's branch-free sincos and atan2 in C99, pasted into headers built with [`Trig::Fast`].
const FASTMATH_C: &str = include_str!("fastmath.h");

/// Options of the C emitter.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct COptions {
    /// The prefix of every name (`arm` gives `arm_fk`, `arm_params`, `ARM_DOF`); by default the robot's name as a
    /// C identifier.
    pub prefix: Option<String>,
    /// `double` or `float`.
    pub scalar: Scalar,
    /// kingen's sincos and atan2 ([`Trig::Fast`]) or `<math.h>` ([`Trig::Std`]); [`Trig::Libm`] is refused.
    pub trig: Trig,
}

/// C's reserved words and the names the header's own helpers use: a prefix or parameter may not be one.
const RESERVED: &[&str] = &[
    "auto",
    "break",
    "case",
    "char",
    "const",
    "continue",
    "default",
    "do",
    "double",
    "else",
    "enum",
    "extern",
    "float",
    "for",
    "goto",
    "if",
    "inline",
    "int",
    "long",
    "register",
    "restrict",
    "return",
    "short",
    "signed",
    "sizeof",
    "static",
    "struct",
    "switch",
    "typedef",
    "union",
    "unsigned",
    "void",
    "volatile",
    "while",
    "_Bool",
    "_Complex",
    "_Imaginary",
    "out",
    "valid",
    "p",
];

/// `puma560-dyn` -> `puma560_dyn`: letters, digits and underscores, not starting with a digit, not a keyword.
#[must_use]
pub fn c_identifier(name: &str) -> String {
    let mut id: String = name.chars().map(|c| if c.is_ascii_alphanumeric() { c } else { '_' }).collect();
    if id.is_empty() || id.starts_with(|c: char| c.is_ascii_digit()) {
        id.insert_str(0, "robot_");
    }
    if RESERVED.contains(&id.as_str()) {
        id.push('_');
    }
    id
}

/// How C writes numbers, names and calls.
struct CSyntax {
    scalar: Scalar,
    trig: Trig,
}

impl Syntax for CSyntax {
    fn number(&self, v: f64) -> String {
        // `{:?}` always has a `.` or an exponent, so the literal is a floating constant
        match self.scalar {
            Scalar::F64 => format!("{v:?}"),
            Scalar::F32 => format!("{v:?}f"),
        }
    }
    fn symbol(&self, name: &str) -> String {
        name.to_string()
    }
    fn call(&self, f: Func, args: &[String]) -> String {
        let f32 = self.scalar == Scalar::F32;
        let libm = |name: &str| format!("{name}{}({})", if f32 { "f" } else { "" }, args.join(", "));
        match f {
            Func::Sin | Func::Cos if self.trig == Trig::Fast => {
                let field = if f == Func::Sin { 's' } else { 'c' };
                format!("kingen_sincos_{}({}).{field}", self.scalar.name(), args[0])
            }
            Func::Sin => libm("sin"),
            Func::Cos => libm("cos"),
            Func::Atan2 if self.trig == Trig::Fast => {
                format!("kingen_atan2_{}({})", self.scalar.name(), args.join(", "))
            }
            Func::Atan2 => libm("atan2"),
            Func::Sqrt => libm("sqrt"),
            Func::Abs => libm("fabs"),
            Func::Max => libm("fmax"),
            Func::Min => libm("fmin"),
            // the comparison's value, 1 or 0, as a number: no branch
            Func::Ge => format!("(({})({} >= {}))", c_type(self.scalar), args[0], args[1]),
            Func::Gt => format!("(({})({} > {}))", c_type(self.scalar), args[0], args[1]),
            // a flag is 1 or 0, so it is a condition itself
            Func::Select => format!("({} ? {} : {})", args[0], args[1], args[2]),
        }
    }
    fn comparison(&self, f: Func, args: &[String]) -> String {
        let op = if f == Func::Ge { ">=" } else { ">" };
        format!("({} {op} {})", args[0], args[1])
    }
}

fn c_type(s: Scalar) -> &'static str {
    match s {
        Scalar::F64 => "double",
        Scalar::F32 => "float",
    }
}

/// `[4][4]`.
fn dims(shape: &[usize]) -> String {
    shape.iter().map(|n| format!("[{n}]")).collect()
}

/// The C element `name[i][j]..` of flat (row-major) index `k` of an array of `shape`.
fn element(name: &str, shape: &[usize], k: usize) -> String {
    let mut index = Vec::with_capacity(shape.len());
    let mut rest = k;
    for (d, _) in shape.iter().enumerate() {
        let stride: usize = shape[d + 1..].iter().product();
        index.push(rest / stride.max(1));
        rest %= stride.max(1);
    }
    format!("{name}{}", index.iter().map(|i| format!("[{i}]")).collect::<String>())
}

/// A block comment's text: `*/` cannot end it early.
fn comment(text: &str, indent: &str) -> String {
    let mut out = format!("{indent}/*\n");
    for line in text.replace("*/", "* /").lines() {
        let _ = writeln!(out, "{indent} *{}{line}", if line.is_empty() { "" } else { " " });
    }
    let _ = writeln!(out, "{indent} */");
    out
}

/// The header file: include guard, `PREFIX_DOF`, `prefix_params` when parameters are left symbolic, the helpers
/// and one function per kernel.
///
/// # Errors
/// `--trig libm`, a prefix or parameter that is not a C name, or a program the emitter cannot write.
pub fn header(robot: &Robot, kernels: &[Kernel], opts: &COptions) -> Result<String, String> {
    if opts.trig == Trig::Libm {
        return Err("--trig libm: the C header takes sine and cosine from kingen's fast functions or <math.h> \
                    (`fast` or `std`)"
            .into());
    }
    let prefix = match &opts.prefix {
        Some(p) if c_identifier(p) != *p => {
            return Err(format!("--prefix {p}: not a C identifier (try `{}`)", c_identifier(p)))
        }
        Some(p) => p.clone(),
        None => c_identifier(&robot.name),
    };
    let params = robot.parameters();
    for p in &params {
        if RESERVED.contains(&p.as_str()) {
            return Err(format!("the parameter `{p}` is a reserved name in C; give it a value with --set {p}=VALUE"));
        }
    }
    let guard = format!("{}_H", prefix.to_uppercase());
    let t = c_type(opts.scalar);
    let mut out = String::from("/* @generated by kingen */\n");
    let names: Vec<&str> = kernels.iter().map(|k| k.name.as_str()).collect();
    let mut about = format!("Kernels for `{}`, generated by kingen: C99, header-only.", robot.name);
    if !robot.description.is_empty() {
        let _ = write!(about, "\n\n{}", robot.description);
    }
    let trig = match opts.trig {
        Trig::Fast => "kingen's branch-free sincos and atan2 (below; within 2 ulp of libm)",
        _ => "<math.h>",
    };
    let _ = write!(
        about,
        "\n\n{} joints; scalar `{t}`; sine, cosine and arctangent through {trig}.\nFunctions: {}.\n\
         Each body is straight-line code: no branches, loops or allocation. Results are written through the \
         last arguments.",
        robot.dof(),
        names.iter().map(|n| format!("{prefix}_{n}")).collect::<Vec<_>>().join(", ")
    );
    if !params.is_empty() {
        let list: Vec<&str> = params.iter().map(Name::as_str).collect();
        let _ = write!(
            about,
            "\nThe parameters {} were left symbolic: every function takes them as a `const {prefix}_params *`.",
            list.join(", ")
        );
    }
    out.push_str(&comment(&about, ""));
    let _ = writeln!(out, "#ifndef {guard}\n#define {guard}\n\n#include <math.h>\n");
    if opts.trig == Trig::Fast {
        out.push_str(FASTMATH_C);
        out.push('\n');
    }
    let _ = writeln!(out, "/* The number of joints. */\n#define {}_DOF {}\n", prefix.to_uppercase(), robot.dof());
    if !params.is_empty() {
        let _ = writeln!(out, "/* The parameters of the arm that were left symbolic, given at run time. */");
        let _ = writeln!(out, "typedef struct {{");
        for p in &params {
            let _ = writeln!(out, "    {t} {p};");
        }
        let _ = writeln!(out, "}} {prefix}_params;\n");
    }
    let syntax = CSyntax { scalar: opts.scalar, trig: opts.trig };
    for k in kernels {
        out.push_str(&function(k, &prefix, &syntax, &params)?);
        out.push('\n');
    }
    let _ = writeln!(out, "#endif /* {guard} */");
    Ok(out)
}

/// The C declaration of an input argument.
fn input_decl(arg: &KernelArg, t: &str) -> String {
    if arg.shape.is_empty() {
        format!("{t} {}", arg.name)
    } else {
        format!("const {t} {}{}", arg.name, dims(&arg.shape))
    }
}

/// One kernel as a `static inline void` function.
fn function(k: &Kernel, prefix: &str, syntax: &CSyntax, params: &[Name]) -> Result<String, String> {
    let prog = &k.program;
    let t = c_type(syntax.scalar);
    let used = prog.symbols();
    let mut taken = taken_names(k, params, &str::to_string, &["out", "valid", "p"]);
    let b = bindings(&prog.lets, &mut taken);
    let printer = Infix { syntax, bindings: &b };

    let mut signature: Vec<String> = k.args.iter().map(|a| input_decl(a, t)).collect();
    if !params.is_empty() {
        signature.push(format!("const {prefix}_params *p"));
    }
    signature.push(format!("{t} out{}", dims(&k.shape)));
    if k.flags > 0 {
        signature.push(format!("int valid[{}]", k.flags));
    }
    let mut body = String::new();
    // an argument the program does not read is still part of the signature: no unused-parameter warning
    for arg in &k.args {
        let _ = writeln!(body, "    (void){};", arg.name);
    }
    if !params.is_empty() {
        let _ = writeln!(body, "    (void)p;");
    }
    for arg in &k.args {
        if arg.shape.is_empty() {
            continue;
        }
        for (i, n) in arg.elements.iter().enumerate() {
            if used.contains(n) {
                let _ = writeln!(body, "    const {t} {n} = {};", element(&arg.name, &arg.shape, i));
            }
        }
    }
    for n in params.iter().filter(|n| used.contains(*n)) {
        let _ = writeln!(body, "    const {t} {n} = p->{n};");
    }
    // sin/cos bindings of one argument share one sincos call (with the fast functions)
    let mut pairs: HashMap<&Expr, [Option<usize>; 2]> = HashMap::new();
    for (i, l) in prog.lets.iter().enumerate() {
        if let (Expr::Call(f @ (Func::Sin | Func::Cos), args), None) = (l, b.consts[i]) {
            pairs.entry(&args[0]).or_default()[usize::from(*f == Func::Cos)] = Some(i);
        }
    }
    for (i, l) in prog.lets.iter().enumerate() {
        if b.consts[i].is_some() || b.inline[i].is_some() {
            continue;
        }
        let name = b.names[i].clone().ok_or_else(|| format!("binding t{i} has no name"))?;
        if let (Expr::Call(Func::Sin | Func::Cos, args), Trig::Fast) = (l, syntax.trig) {
            let [s, c] = pairs[&args[0]];
            if [s, c].into_iter().flatten().min() != Some(i) {
                continue; // written with its partner
            }
            let x = printer.at(&args[0], Prec::Sum)?;
            let pair = fresh_name(format!("sc_{name}"), &mut taken);
            let _ = writeln!(
                body,
                "    const kingen_sincos{} {pair} = kingen_sincos_{}({x});",
                &syntax.scalar.name()[1..],
                syntax.scalar.name()
            );
            for (j, field) in [(s, 's'), (c, 'c')] {
                if let Some(n) = j.and_then(|j| b.names[j].clone()) {
                    let _ = writeln!(body, "    const {t} {n} = {pair}.{field};");
                }
            }
            continue;
        }
        let _ = writeln!(body, "    const {t} {name} = {};", printer.at(l, Prec::Sum)?);
    }
    let values = prog.outputs.len() - k.flags.min(prog.outputs.len());
    for (i, o) in prog.outputs.iter().enumerate() {
        let e = printer.at(&o.expr, Prec::Sum)?;
        if i < values {
            let _ = writeln!(body, "    {} = {e};", element("out", &k.shape, i));
        } else {
            // flags are 1 or 0 in the program: compared with 0.5, no branch
            let _ = writeln!(body, "    valid[{}] = ({e}) >= 0.5;", i - values);
        }
    }
    let summary = k.summary.split("\n\n").next().unwrap_or("").replace('`', "");
    let c = prog.op_count();
    let doc = format!("{summary}\nCost: {c}; straight-line code.");
    Ok(format!("{}static inline void {prefix}_{}({}) {{\n{body}}}\n", comment(&doc, ""), k.name, signature.join(", ")))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::emit::module::kernels;
    use crate::robot::builtin;

    #[test]
    fn names_become_c_identifiers() {
        assert_eq!(c_identifier("puma560-dyn"), "puma560_dyn");
        assert_eq!(c_identifier("6dof"), "robot_6dof");
        assert_eq!(c_identifier("double"), "double_");
    }

    #[test]
    fn the_header_has_a_guard_the_signatures_and_straight_line_bodies() {
        let r = builtin("planar2r").unwrap();
        let ks = kernels(&r, &["fk", "ik"]).unwrap();
        let h = header(&r, &ks, &COptions::default()).unwrap();
        assert!(h.contains("#ifndef PLANAR2R_H") && h.ends_with("#endif /* PLANAR2R_H */\n"), "{h}");
        assert!(
            h.contains("static inline void planar2r_fk(const double q[2], const planar2r_params *p, double out[4][4])"),
            "{h}"
        );
        assert!(h.contains("int valid[2]"), "{h}");
        let bodies = &h[h.find("planar2r_fk(").unwrap()..];
        for banned in ["if (", "for (", "while", "malloc", "?"] {
            assert!(!bodies.contains(banned), "`{banned}` in {bodies}");
        }
        let std =
            header(&r, &ks, &COptions { trig: Trig::Std, scalar: Scalar::F32, prefix: Some("arm".into()) }).unwrap();
        assert!(
            std.contains("sinf(q1)") && !std.contains("kingen_sincos_f64(double") && std.contains("float out[4][4]"),
            "{std}"
        );
        assert!(header(&r, &ks, &COptions { prefix: Some("a-b".into()), ..COptions::default() })
            .unwrap_err()
            .contains("a_b"));
    }
}
