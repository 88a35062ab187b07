//! The MATLAB/Octave emitter: [`Kernel`]s of one arm -> one function file per kernel (`puma560_fk.m`), the
//! same straight-line programs the Rust, C and NumPy emitters write, in element-wise arithmetic (`.*`, `./`) so
//! that every function also takes batches along the last dimension.
//!
//! The layout follows MATLAB's habits: a configuration is a column (`q` of size `n x 1`, a batch `n x N`), a pose
//! or a Jacobian a matrix (`4 x 4`, a batch `4 x 4 x N`), a stack of matrices runs along the third dimension
//! (`fk_all` gives `4 x 4 x n`), and `ik`'s branches are the columns of its result (`n x B`, flags `B x 1`), so
//! that `arm_fk(Q(:, k))` takes one of them. Parameters left symbolic come as a struct `p` (`p.a2`).

use super::infix::{bindings, taken_names, Infix, Prec, Syntax};
use super::module::{Kernel, KernelArg};
use crate::robot::Robot;
use crate::sym::{Func, Name};
use std::fmt::Write;

/// Options of the MATLAB emitter.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct MatlabOptions {
    /// The prefix of every function name (`arm` gives `arm_fk`); by default the robot's name as an identifier.
    pub prefix: Option<String>,
}

/// MATLAB's and Octave's keywords, and the functions the files call or define names with: a symbol that is one
/// gets a trailing `_`.
const RESERVED: &[&str] = &[
    "break",
    "case",
    "catch",
    "classdef",
    "continue",
    "do",
    "else",
    "elseif",
    "end",
    "end_try_catch",
    "end_unwind_protect",
    "endfor",
    "endfunction",
    "endif",
    "endswitch",
    "endwhile",
    "enumeration",
    "events",
    "for",
    "function",
    "global",
    "if",
    "methods",
    "otherwise",
    "parfor",
    "persistent",
    "properties",
    "return",
    "spmd",
    "switch",
    "try",
    "until",
    "unwind_protect",
    "unwind_protect_cleanup",
    "while",
    // called by the generated code, or names it gives itself
    "sin",
    "cos",
    "atan2",
    "sqrt",
    "abs",
    "max",
    "min",
    "double",
    "reshape",
    "zeros",
    "false",
    "size",
    "pi",
    "p",
    "out",
    "valid",
    "batch",
];

/// A symbol as a MATLAB name (letters, digits and underscores, starting with a letter; not a keyword).
#[must_use]
pub fn matlab_name(name: &str) -> String {
    let mut id: String = name.chars().map(|c| if c.is_ascii_alphanumeric() { c } else { '_' }).collect();
    if !id.starts_with(|c: char| c.is_ascii_alphabetic()) {
        id.insert_str(0, "robot_");
    }
    if RESERVED.contains(&id.as_str()) {
        id.push('_');
    }
    id
}

/// How MATLAB writes numbers, names and calls; products and quotients element-wise.
struct Matlab;

impl Syntax for Matlab {
    fn number(&self, v: f64) -> String {
        // `{:?}` is a literal MATLAB reads exactly (`0.4318`, `1e-7`)
        format!("{v:?}")
    }
    fn symbol(&self, name: &str) -> String {
        matlab_name(name)
    }
    fn call(&self, f: Func, args: &[String]) -> String {
        match f {
            // 1 when a >= b, else 0, element-wise: no branch
            Func::Ge => format!("double({} >= {})", args[0], args[1]),
            Func::Gt => format!("double({} > {})", args[0], args[1]),
            // MATLAB has no element-wise choice; a flag is exactly 1 or 0 (a comparison's logical array is
            // too), so the weighted sum is the arm chosen
            Func::Select => format!("({0}).*({1}) + (1 - ({0})).*({2})", args[0], args[1], args[2]),
            _ => format!("{}({})", f.name(), args.join(", ")),
        }
    }
    fn comparison(&self, f: Func, args: &[String]) -> String {
        let op = if f == Func::Ge { ">=" } else { ">" };
        format!("{} {op} {}", args[0], args[1])
    }
    fn times(&self) -> &'static str {
        ".*"
    }
    fn over(&self) -> &'static str {
        "./"
    }
}

/// The MATLAB size of a kernel's result (or argument) of `shape` for one sample: vectors are columns, matrices
/// as they are, a stack `[k, a, b]` is `a x b x k`; `ik`'s `[B, n]` (with flags) is `n x B`, a column per branch.
#[must_use]
pub fn matlab_dims(shape: &[usize], branches: bool) -> Vec<usize> {
    match (shape, branches) {
        ([n], _) => vec![*n, 1],
        ([b, n], true) => vec![*n, *b],
        ([a, b], false) => vec![*a, *b],
        ([k, a, b], _) => vec![*a, *b, *k],
        _ => shape.to_vec(),
    }
}

/// The 1-based MATLAB linear index (column-major, in [`matlab_dims`]) of row-major element `k` of `shape`.
#[must_use]
pub fn matlab_index(shape: &[usize], branches: bool, k: usize) -> usize {
    1 + match (shape, branches) {
        // a column, and n x B: the row-major order of [B, n] is the column-major order of n x B
        ([_], _) | ([_, _], true) => k,
        ([a, b], false) => (k / b) + a * (k % b),
        ([_, a, b], _) => {
            let (s, i, j) = (k / (a * b), (k / b) % a, k % b);
            i + a * j + a * b * s
        }
        _ => k,
    }
}

/// `[4, 4]`.
fn size_list(dims: &[usize]) -> String {
    dims.iter().map(ToString::to_string).collect::<Vec<_>>().join(", ")
}

/// Comment lines, `% text`, wrapped at 110 characters (continuations indented as the line they continue).
fn comment(text: &str) -> String {
    let mut out = String::new();
    for line in text.lines() {
        if line.is_empty() {
            out.push_str("%\n");
            continue;
        }
        let indent = &line[..line.len() - line.trim_start().len()];
        let mut current = String::new();
        for word in line.split_whitespace() {
            if !current.is_empty() && current.len() + 1 + word.len() > 110 {
                let _ = writeln!(out, "% {current}");
                current = format!("{indent}  ");
            } else if !current.is_empty() && !current.ends_with(' ') {
                current.push(' ');
            } else if current.is_empty() {
                current.push_str(indent);
            }
            current.push_str(word);
        }
        let _ = writeln!(out, "% {current}");
    }
    out
}

/// One function file per kernel: `(file name, contents)`, such as `("puma560_fk.m", "% @generated ..")`.
///
/// # Errors
/// A prefix that is not a MATLAB name, or a program the emitter cannot write (a constant that is not finite).
pub fn files(robot: &Robot, kernels: &[Kernel], opts: &MatlabOptions) -> Result<Vec<(String, String)>, String> {
    let prefix = match &opts.prefix {
        Some(p) if matlab_name(p) != *p => {
            return Err(format!("--prefix {p}: not a MATLAB name (try `{}`)", matlab_name(p)))
        }
        Some(p) => p.clone(),
        None => matlab_name(&robot.name),
    };
    let params = robot.parameters();
    kernels
        .iter()
        .map(|k| {
            let name = format!("{prefix}_{}", k.name);
            Ok((format!("{name}.m"), function(robot, k, &name, &params)?))
        })
        .collect()
}

/// The files of [`files`] as one text: each preceded by a `%% FILE.m` line (what `kingen matlab` prints without
/// `-o`).
#[must_use]
pub fn listing(files: &[(String, String)]) -> String {
    let mut out = String::new();
    for (i, (name, text)) in files.iter().enumerate() {
        if i > 0 {
            out.push('\n');
        }
        let _ = writeln!(out, "%% {name}");
        out.push_str(text);
    }
    out
}

/// A kernel's summary for MATLAB's help: its first paragraph, without what describes the Rust layout (row-major
/// arrays, 0-based elements, `[[q1 .. qn]; B]`); the help's own lines give the MATLAB sizes.
fn summary(text: &str) -> String {
    let mut s = text.split("\n\n").next().unwrap_or("").replace('`', "").replace("row-major ", "");
    s = s.replace("element k is 0T(k+1), the pose of frame k + 1", "out(:, :, k) is 0Tk, the pose of frame k");
    s = s.replace("Branch b takes", "Branch b (column b + 1) takes");
    if let Some(at) = s.find("; returns ") {
        // to the end of the sentence: a `. ` before a capital (`[[q1 .. qn]` has one before a letter)
        let rest = &s[at..];
        let end = rest
            .match_indices(". ")
            .find(|(i, _)| rest[i + 2..].starts_with(|c: char| c.is_ascii_uppercase()))
            .map_or(s.len(), |(i, _)| at + i);
        s.replace_range(at..end, "");
    }
    s
}

/// The help text of one argument: its MATLAB size.
fn describe_arg(arg: &KernelArg) -> String {
    let name = matlab_name(&arg.name);
    if arg.shape.is_empty() {
        return format!("{name}: a scalar (or a 1 x N row)");
    }
    let dims = matlab_dims(&arg.shape, false);
    let one = dims.iter().map(ToString::to_string).collect::<Vec<_>>().join(" x ");
    let batch =
        if dims.last() == Some(&1) && dims.len() == 2 { format!("{} x N", dims[0]) } else { format!("{one} x N") };
    format!("{name}: {one} (a batch: {batch})")
}

fn function(robot: &Robot, k: &Kernel, name: &str, params: &[Name]) -> Result<String, String> {
    let prog = &k.program;
    let branches = k.flags > 0;
    let used = prog.symbols();
    let mut taken = taken_names(k, params, &matlab_name, RESERVED);
    taken.insert(name.to_string());
    let b = bindings(&prog.lets, &mut taken);
    let printer = Infix { syntax: &Matlab, bindings: &b };

    let mut args: Vec<String> = k.args.iter().map(|a| matlab_name(&a.name)).collect();
    if !params.is_empty() {
        args.push("p".into());
    }
    let outs = if branches { "[out, valid]" } else { "out" };
    let mut text = format!("% @generated by kingen\nfunction {outs} = {name}({})\n", args.join(", "));

    let dims = matlab_dims(&k.shape, branches);
    let summary = summary(&k.summary);
    let mut help = format!("{} {summary}\n\nArm `{}`, {} joints.", name.to_uppercase(), robot.name, robot.dof());
    help = help.replace('`', "");
    for arg in &k.args {
        let _ = write!(help, "\n  {}", describe_arg(arg));
    }
    if !params.is_empty() {
        let list: Vec<String> = params.iter().map(|n| format!("p.{}", matlab_name(n.as_str()))).collect();
        let _ = write!(help, "\n  p: a struct of the parameters left symbolic: {}", list.join(", "));
    }
    let one = dims.iter().map(ToString::to_string).collect::<Vec<_>>().join(" x ");
    let _ = write!(help, "\nReturns out: {one} (a batch of N inputs: {one} x N)");
    if branches {
        let _ = write!(
            help,
            ", one column per branch;\n  valid: {} x 1 logical (a batch: {} x N), whether each branch reaches the pose",
            k.flags, k.flags
        );
    }
    let c = prog.op_count();
    let _ = write!(help, ".\nStraight-line code: {c}.");
    text.push_str(&comment(&help));

    // the arguments as columns of samples: one element per row
    let mut body = String::new();
    let mut batches = Vec::new();
    for arg in &k.args {
        let a = matlab_name(&arg.name);
        let count: usize = arg.shape.iter().product();
        let _ = writeln!(body, "{a} = reshape({a}, {count}, []);");
        batches.push(format!("size({a}, 2)"));
    }
    let _ = writeln!(body, "batch = max([{}]);", batches.join(", "));
    for arg in &k.args {
        let a = matlab_name(&arg.name);
        for (i, n) in arg.elements.iter().enumerate().filter(|(_, n)| used.contains(*n)) {
            let at = if arg.shape.is_empty() { 1 } else { matlab_index(&arg.shape, false, i) };
            let _ = writeln!(body, "{} = {a}({at}, :);", matlab_name(n.as_str()));
        }
    }
    for n in params.iter().filter(|n| used.contains(*n)) {
        let m = matlab_name(n.as_str());
        let _ = writeln!(body, "{m} = p.{m};");
    }
    for (i, l) in prog.lets.iter().enumerate() {
        if b.consts[i].is_some() || b.inline[i].is_some() {
            continue;
        }
        let n = b.names[i].clone().ok_or_else(|| format!("binding t{i} has no name"))?;
        let _ = writeln!(body, "{n} = {};", printer.at(l, Prec::Sum)?);
    }
    let values = prog.outputs.len() - k.flags.min(prog.outputs.len());
    let _ = writeln!(body, "out = zeros({values}, batch);");
    if branches {
        let _ = writeln!(body, "valid = false({}, batch);", k.flags);
    }
    for (i, o) in prog.outputs.iter().enumerate() {
        let e = printer.at(&o.expr, Prec::Sum)?;
        if i < values {
            let _ = writeln!(body, "out({}, :) = {e};", matlab_index(&k.shape, branches, i));
        } else {
            // flags are 1 or 0 in the program: compared with 0.5
            let _ = writeln!(body, "valid({}, :) = ({e}) >= 0.5;", i - values + 1);
        }
    }
    // one sample keeps its own size (4 x 4); a batch adds a last dimension
    let _ = writeln!(body, "out = reshape(out, [{}, batch]);", size_list(&dims));
    for line in body.lines() {
        let _ = writeln!(text, "  {line}");
    }
    text.push_str("end\n");
    Ok(text)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::emit::module::kernels;
    use crate::robot::builtin;

    #[test]
    fn layouts_are_matlabs() {
        assert_eq!(matlab_dims(&[6], false), [6, 1]);
        assert_eq!(matlab_dims(&[8, 6], true), [6, 8]);
        assert_eq!(matlab_dims(&[6, 4, 4], false), [4, 4, 6]);
        // row-major (0, 1) of a 4 x 4 is MATLAB's (1, 2): linear index 5
        assert_eq!(matlab_index(&[4, 4], false, 1), 5);
        assert_eq!(matlab_index(&[6, 3], false, 3), 2);
        // the second matrix of a stack [2, 4, 4], element (1, 0): 1 + 16 + 1
        assert_eq!(matlab_index(&[2, 4, 4], false, 16 + 4), 18);
        assert_eq!(matlab_name("end"), "end_");
        assert_eq!(matlab_name("6dof"), "robot_6dof");
    }

    #[test]
    fn one_function_file_per_kernel_in_element_wise_arithmetic() {
        let r = builtin("planar2r").unwrap();
        let ks = kernels(&r, &["fk", "ik"]).unwrap();
        let fs = files(&r, &ks, &MatlabOptions::default()).unwrap();
        assert_eq!(fs.iter().map(|f| f.0.as_str()).collect::<Vec<_>>(), ["planar2r_fk.m", "planar2r_ik.m"]);
        let fk = &fs[0].1;
        assert!(fk.starts_with("% @generated by kingen\nfunction out = planar2r_fk(q, p)\n"), "{fk}");
        assert!(fk.contains("  q1 = q(1, :);") && fk.contains("  L1 = p.L1;") && fk.ends_with("end\n"), "{fk}");
        assert!(fk.contains(".*") && !fk.contains(" * "), "{fk}");
        let ik = &fs[1].1;
        assert!(ik.contains("function [out, valid] = planar2r_ik(pose, p)"), "{ik}");
        // the help speaks of MATLAB's layout, not Rust's, in comment lines of at most 112 characters
        assert!(!ik.contains("row-major") && !ik.contains("[[q1") && ik.contains("(column b + 1)"), "{ik}");
        assert!(ik.lines().filter(|l| l.starts_with('%')).all(|l| l.len() <= 112), "{ik}");
        assert!(files(&r, &ks, &MatlabOptions { prefix: Some("a-b".into()) }).unwrap_err().contains("a_b"));
    }
}
