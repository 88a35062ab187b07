//! The rotation conventions of `kingen rotation NAME` as [`Kernel`]s for the Rust emitter: a convention's derived
//! matrix (`matrix`) and the extraction back from a matrix (`angles`, `quaternion`, `rotation_vector`), each one
//! straight-line program, so the generated functions have no `if`, `match`, loop or panic.
//!
//! The extraction kernels compute what the library computes, chosen without branches:
//! - angles: the robust formulas of [`AngleExtraction::angles`], branch-free already (`alpha` from the pivot's
//!   column, `gamma` from `R_f1(alpha)^T R`), so gimbal lock needs no case of its own;
//! - quaternion: every Shepperd branch of [`QuaternionExtraction::quaternion`] blended with 0/1 flags (`ge`) that
//!   pick the largest radicand as the library does (the last of equal ones), one square root, one division;
//! - rotation vector: the regular and the half-turn formulas of [`RotationVectorExtraction::rotation_vector`]
//!   blended with the flag `tr R >= 1`, each denominator guarded so that the unused side stays finite.

use super::module::{kernel_over, Entry, Kernel, KernelArg, RustOptions, Trig};
use crate::kinematics::rotation::{axis_angle_matrix, quaternion_matrix, quaternion_symbols, Rot3};
use crate::kinematics::{
    entry_name, AngleConvention, AngleExtraction, NamedRotation, QuaternionExtraction, RotationVectorExtraction,
};
use crate::sym::{Expr, Func, Name, Program};
use std::collections::HashMap;

fn name(s: &str) -> Name {
    Name::new(s).expect("a valid name")
}

/// The 3x3 matrix argument `r`, elements `r11 .. r33`.
fn matrix_arg() -> KernelArg {
    KernelArg { name: "r".into(), shape: vec![3, 3], elements: (0..9).map(|k| entry_name(k / 3, k % 3)).collect() }
}

/// The nine entries of a matrix as kernel outputs `r11 .. r33`.
fn matrix_outputs(m: &Rot3) -> Vec<(String, String, crate::sym::TrigPoly)> {
    (0..9)
        .map(|k| {
            let (i, j) = (k / 3 + 1, k % 3 + 1);
            (format!("r{i}{j}"), format!("r_{{{i}{j}}}"), m[k / 3][k % 3].clone())
        })
        .collect()
}

/// `e` with the names of `bound` replaced by their values, in symbols and inside `cos`/`sin` atoms (which become
/// calls of the value), so that a list of formulas using earlier results becomes one expression per output.
fn substitute(e: &Expr, bound: &HashMap<Name, Expr>) -> Expr {
    e.substitute(&|n| bound.get(&n).cloned())
}

/// Evaluates formulas in order into one expression each (earlier names substituted).
fn inline_formulas(formulas: &[(Name, Expr)]) -> HashMap<Name, Expr> {
    let mut bound = HashMap::new();
    for (n, e) in formulas {
        let v = substitute(e, &bound);
        bound.insert(*n, v);
    }
    bound
}

fn ge(a: Expr, b: Expr) -> Expr {
    Expr::call(Func::Ge, vec![a, b])
}

fn not(flag: Expr) -> Expr {
    Expr::sub(Expr::int(1), flag)
}

/// One 0/1 flag per value, 1 for the largest: the last of equal largest ones, as `Iterator::max_by` picks them
/// (value `k` wins when it is `>=` every earlier value and `>` every later one). The flags sum to 1.
fn argmax_flags(values: &[Expr]) -> Vec<Expr> {
    (0..values.len())
        .map(|k| {
            let mut factors = Vec::new();
            for (m, v) in values.iter().enumerate() {
                if m < k {
                    factors.push(ge(values[k].clone(), v.clone()));
                } else if m > k {
                    factors.push(not(ge(v.clone(), values[k].clone())));
                }
            }
            // the `and` of 0/1 flags as their minimum: a call, so the program binds each flag once (a product
            // would be flattened into every term that uses it)
            factors.into_iter().reduce(|a, b| Expr::call(Func::Min, vec![a, b])).unwrap_or_else(|| Expr::int(1))
        })
        .collect()
}

/// `sum_k flags[k] * values[k]`: the flagged value, exactly (the others are multiplied by 0).
fn blend(flags: &[Expr], values: Vec<Expr>) -> Expr {
    Expr::add(flags.iter().zip(values).map(|(f, v)| Expr::mul(vec![f.clone(), v])).collect())
}

fn text_block(formulas: &[(Name, Expr)]) -> String {
    let lines: Vec<String> = formulas.iter().map(|(n, e)| format!("{n} = {}\n", crate::emit::text(e))).collect();
    format!("```text\n{}```\n", lines.concat())
}

/// `matrix(angles)` and `angles(r)` of a fixed/Euler convention; the angles in product order
/// `[alpha, beta, gamma]`, `R = R_f1(alpha) R_f2(beta) R_f3(gamma)`.
fn angle_kernels(c: AngleConvention) -> Vec<Kernel> {
    let names = crate::kinematics::rotation::product_names();
    let product = c.product_text();
    let arg = KernelArg { name: "angles".into(), shape: vec![3], elements: names.to_vec() };
    let applied: Vec<String> = c.angle_names().iter().map(ToString::to_string).collect();
    let summary = format!(
        "The rotation matrix of {} for `angles = [alpha, beta, gamma]`: `R = {product}` (the rotations are applied \
         in the order {}), row-major.",
        c.name(),
        applied.join(", ")
    );
    let matrix = kernel_over(vec![arg], "matrix", summary, vec![3, 3], matrix_outputs(&c.matrix()));

    let x = AngleExtraction::derive(c);
    let bound = inline_formulas(&x.robust);
    let outputs = names.iter().map(|n| (n.to_string(), bound[n].clone())).collect();
    let program = Program::build(matrix_arg().elements, outputs);
    let lock: Vec<String> =
        x.singular.iter().map(|s| format!("`{} = {}`", entry_name(s.entry.0 .0, s.entry.0 .1), s.entry.1)).collect();
    let summary = format!(
        "The angles `[alpha, beta, gamma]` of the rotation matrix `r` (row-major) for `R = {product}`, as \
         `AngleExtraction::angles` computes them: `beta` and `alpha` by the textbook formulas, `gamma` from \
         `{}(alpha)^T R`, so that `matrix(angles(r))` is `r` to rounding for every rotation. At gimbal lock ({}) \
         `alpha` comes from the vanishing column (exact zeros give `atan2(±0, ±0)`: 0, or ±pi by the signs of the \
         zeros, as in the library) and `gamma` takes the rest: no case is selected, no branch is needed. `beta` is in `{}`.\n\n{}",
        product.split('(').next().unwrap_or("R"),
        lock.join(", "),
        if c.is_proper() { "[0, pi]" } else { "[-pi/2, pi/2]" },
        text_block(&x.robust)
    );
    let angles = Kernel {
        name: "angles".into(),
        summary,
        args: vec![matrix_arg()],
        shape: vec![3],
        entries: Vec::new(),
        printed_by: String::new(),
        program,
        flags: 0,
    };
    vec![matrix, angles]
}

/// `matrix(q)` and `quaternion(r)`.
fn quaternion_kernels() -> Vec<Kernel> {
    let q = quaternion_symbols();
    let elements = ["qw", "qx", "qy", "qz"].map(name);
    let summary = "The rotation matrix of the unit quaternion `q = [qw, qx, qy, qz]` (`v -> q v q*`), row-major; \
                   `q` must have unit length (it is not normalised)."
        .to_string();
    let arg = KernelArg { name: "q".into(), shape: vec![4], elements: elements.to_vec() };
    let matrix = kernel_over(vec![arg], "matrix", summary, vec![3, 3], matrix_outputs(&quaternion_matrix(&q)));

    let x = QuaternionExtraction::derive();
    let radicands: Vec<Expr> = x.branches.iter().map(|b| b.radicand.clone()).collect();
    let flags = argmax_flags(&radicands);
    // the chosen component: sqrt(largest radicand)/2 >= 1/2, so 1/(4 s) needs no guard
    let s = Expr::div(Expr::call(Func::Sqrt, vec![blend(&flags, radicands)]), Expr::int(2));
    let inv = Expr::div(Expr::int(1), Expr::mul(vec![Expr::int(4), s.clone()]));
    let numerator = |k: usize, m: Name| -> Expr {
        let (_, e) = x.branches[k].formulas.iter().find(|(n, _)| *n == m).expect("every branch gives every component");
        match e {
            Expr::Div(num, _) => (**num).clone(),
            other => panic!("a branch's other component is a quotient, found {}", crate::emit::text(other)),
        }
    };
    let outputs = elements
        .iter()
        .enumerate()
        .map(|(m, &c)| {
            let mut terms = vec![Expr::mul(vec![flags[m].clone(), s.clone()])];
            let others: Vec<Expr> =
                (0..4).filter(|k| *k != m).map(|k| Expr::mul(vec![flags[k].clone(), numerator(k, c)])).collect();
            terms.push(Expr::mul(vec![Expr::add(others), inv.clone()]));
            (c.to_string(), Expr::add(terms))
        })
        .collect();
    let program = Program::build(matrix_arg().elements, outputs);
    let branches: Vec<String> = x
        .branches
        .iter()
        .map(|b| format!("when {} is the largest:\n{}", crate::emit::text(&b.radicand), text_block(&b.formulas)))
        .collect();
    let summary = format!(
        "The unit quaternion `[qw, qx, qy, qz]` of the rotation matrix `r` (row-major), as \
         `QuaternionExtraction::quaternion` computes it: Shepperd's branch of the largest radicand (the last of \
         equal ones), whose component comes out positive (`q` or `-q`, the same rotation). The four branches are \
         blended with 0/1 flags (`ge`), so there is no branch; the chosen radicand is at least 1, so the one \
         square root and the one division are always safe.\n\n{}",
        branches.join("\n")
    );
    let quaternion = Kernel {
        name: "quaternion".into(),
        summary,
        args: vec![matrix_arg()],
        shape: vec![4],
        entries: Vec::new(),
        printed_by: String::new(),
        program,
        flags: 0,
    };
    vec![matrix, quaternion]
}

/// `matrix(v)` and `rotation_vector(r)` for the rotation vector `v = theta k`.
fn rotation_vector_kernels() -> Vec<Kernel> {
    let v = ["rx", "ry", "rz"].map(name);
    vec![rotation_vector_matrix(v), rotation_vector_of_matrix(v)]
}

/// `matrix(v)`: Rodrigues' formula on `theta = |v|`, `k = v / theta`.
fn rotation_vector_matrix(v: [Name; 3]) -> Kernel {
    let sq = |e: Expr| Expr::pow(e, 2);
    let sqrt = |e: Expr| Expr::call(Func::Sqrt, vec![e]);
    // theta = |v|, k = v / theta; at v = 0 the axis is 0 (the denominator 1) and R = I
    let theta2 = Expr::add(v.iter().map(|n| sq(Expr::Sym(*n))).collect());
    let zero = ge(Expr::int(0), theta2.clone());
    let theta = sqrt(theta2);
    let guarded = Expr::add(vec![theta.clone(), zero]);
    let mut bound: HashMap<Name, Expr> =
        ["kx", "ky", "kz"].iter().zip(&v).map(|(k, r)| (name(k), Expr::div(Expr::Sym(*r), guarded.clone()))).collect();
    bound.insert(name("theta"), theta);
    let m = axis_angle_matrix();
    let presented: Vec<(String, Expr)> = matrix_outputs(&m)
        .into_iter()
        .map(|(n, _, p)| (n, substitute(&super::module::distribute_fractions(&crate::sym::present(&p)), &bound)))
        .collect();
    let entries = matrix_outputs(&m).into_iter().map(|(n, l, p)| Entry::new(n, l, crate::sym::present(&p))).collect();
    let summary = "The rotation matrix of the rotation vector `v = theta k = [rx, ry, rz]` (Rodrigues: \
                   `R = cos(theta) I + sin(theta) [k]x + (1 - cos(theta)) k k^T` with `theta = |v|`, `k = v/theta`; \
                   `k = 0` at `v = 0`, where `R = I`), row-major."
        .to_string();
    Kernel {
        name: "matrix".into(),
        summary,
        args: vec![KernelArg { name: "v".into(), shape: vec![3], elements: v.to_vec() }],
        shape: vec![3, 3],
        entries,
        printed_by: String::new(),
        program: Program::build(v.to_vec(), presented),
        flags: 0,
    }
}

/// `rotation_vector(r)`: the regular formulas and the half-turn ones, blended by flags.
fn rotation_vector_of_matrix(v: [Name; 3]) -> Kernel {
    let sq = |e: Expr| Expr::pow(e, 2);
    let x = RotationVectorExtraction::new();
    let r = |i: usize, j: usize| Expr::Sym(entry_name(i, j));
    let trace = Expr::add((0..3).map(|i| r(i, i)).collect());
    let regular_flag = ge(trace.clone(), Expr::int(1));
    let vee = [Expr::sub(r(2, 1), r(1, 2)), Expr::sub(r(0, 2), r(2, 0)), Expr::sub(r(1, 0), r(0, 1))];
    let vee2 = Expr::add(vee.iter().cloned().map(sq).collect());
    let k_names = ["kx", "ky", "kz"].map(name);
    // regular (tr R >= 1): the library's formulas, 2 sin(theta) guarded where the library returns 0 (vee = 0,
    // where every numerator is 0)
    let identity_flag = Expr::mul(vec![regular_flag.clone(), ge(Expr::int(0), vee2)]);
    let mut formulas = Vec::new();
    for (n, e) in &x.regular {
        let e = match e {
            Expr::Div(num, den) if k_names.contains(n) => {
                Expr::div((**num).clone(), Expr::add(vec![(**den).clone(), identity_flag.clone()]))
            }
            other => other.clone(),
        };
        formulas.push((*n, e));
    }
    let regular = inline_formulas(&formulas);
    // near a half turn (tr R < 1): the branch of the largest diagonal entry, blended; on the regular side the
    // denominators get + 1 so that the unused values stay finite
    let diagonal: Vec<Expr> = (0..3).map(|i| r(i, i)).collect();
    let g = argmax_flags(&diagonal);
    let three_minus_trace = Expr::add(vec![Expr::sub(Expr::int(3), trace.clone()), regular_flag.clone()]);
    let diag: Vec<Expr> = x
        .near_half_turn
        .iter()
        .map(|f| match &f[0].1 {
            Expr::Call(Func::Sqrt, a) => match &a[0] {
                Expr::Div(d, _) => (**d).clone(),
                other => panic!("the half-turn axis is sqrt(d/(3 - tr)), found {}", crate::emit::text(other)),
            },
            other => panic!("the half-turn axis is a square root, found {}", crate::emit::text(other)),
        })
        .collect();
    let big = Expr::call(
        Func::Sqrt,
        vec![Expr::call(Func::Max, vec![Expr::int(0), Expr::div(blend(&g, diag), three_minus_trace.clone())])],
    );
    let inv =
        Expr::div(Expr::int(1), Expr::add(vec![Expr::mul(vec![three_minus_trace, big.clone()]), regular_flag.clone()]));
    let k: Vec<Expr> = (0..3)
        .map(|m| {
            let pairs: Vec<Expr> = (0..3)
                .filter(|i| *i != m)
                .map(|i| Expr::mul(vec![g[i].clone(), Expr::add(vec![r(i, m), r(m, i)])]))
                .collect();
            Expr::add(vec![Expr::mul(vec![g[m].clone(), big.clone()]), Expr::mul(vec![Expr::add(pairs), inv.clone()])])
        })
        .collect();
    let dot = Expr::add((0..3).map(|i| Expr::mul(vec![k[i].clone(), vee[i].clone()])).collect());
    let theta_half = Expr::call(Func::Atan2, vec![dot, Expr::sub(trace, Expr::int(1))]);
    let outputs = v
        .iter()
        .enumerate()
        .map(|(i, n)| {
            let half = Expr::mul(vec![theta_half.clone(), k[i].clone()]);
            let value = Expr::add(vec![
                Expr::mul(vec![regular_flag.clone(), regular[n].clone()]),
                Expr::mul(vec![not(regular_flag.clone()), half]),
            ]);
            (n.to_string(), value)
        })
        .collect();
    let mut cases = vec![format!("when r11 + r22 + r33 >= 1 (0 when r = I):\n{}", text_block(&x.regular))];
    for (i, f) in x.near_half_turn.iter().enumerate() {
        let d = i + 1;
        cases.push(format!("else, when r{d}{d} is the largest diagonal entry:\n{}", text_block(f)));
    }
    let summary = format!(
        "The rotation vector `[rx, ry, rz] = theta k` (`theta` in `[0, pi]`) of the rotation matrix `r` \
         (row-major), as `RotationVectorExtraction::rotation_vector` computes it: the regular formulas while \
         `tr R >= 1`, else the half-turn formulas of the largest diagonal entry (the last of equal ones). Both \
         sides are computed and blended with 0/1 flags (`ge`), each denominator guarded so that the side not used \
         stays finite: no branch.\n\n{}",
        cases.join("\n")
    );
    Kernel {
        name: "rotation_vector".into(),
        summary,
        args: vec![matrix_arg()],
        shape: vec![3],
        entries: Vec::new(),
        printed_by: String::new(),
        program: Program::build(matrix_arg().elements, outputs),
        flags: 0,
    }
}

/// The kernels of a named rotation.
///
/// # Errors
/// For the elementary rotations `rx ry rz`, which have no generated form.
pub fn rotation_kernels(named: NamedRotation) -> Result<Vec<Kernel>, String> {
    match named {
        NamedRotation::Angles(c) => Ok(angle_kernels(c)),
        NamedRotation::Quaternion => Ok(quaternion_kernels()),
        NamedRotation::AxisAngle => Ok(rotation_vector_kernels()),
        NamedRotation::Elementary(_) => Err("--format rust covers the fixed/Euler angles (rpy, euler-zyz, ..), \
                                             quaternion and axis-angle; the elementary rotations rx, ry, rz have \
                                             no generated form"
            .into()),
    }
}

/// The module documentation of a rotation's generated file.
#[must_use]
pub fn module_doc(named: NamedRotation, called: &str, kernels: &[Kernel], opts: &RustOptions) -> String {
    let title = match named {
        NamedRotation::Angles(c) => format!("{}; `R = {}`", c.description(), c.product_text()),
        NamedRotation::Quaternion => "the rotation of a unit quaternion `q = [qw, qx, qy, qz]`".into(),
        NamedRotation::AxisAngle => "the rotation vector `v = theta k` (axis-angle, Rodrigues)".into(),
        NamedRotation::Elementary(a) => format!("the elementary rotation about {}", a.letter()),
    };
    let trig = match opts.trig {
        Trig::Fast => "kingen's branch-free sincos and atan2 (copied in; within 2 ulp of std)",
        Trig::Std => "std's `sin_cos` and `atan2`",
        Trig::Libm => "`libm::sincos` and `libm::atan2`",
    };
    let list: Vec<String> = kernels.iter().map(|k| format!("[`{}`]", k.name)).collect();
    format!(
        "Rotation `{called}`, generated by kingen (`kingen rotation {called} --format rust`): {title}.\n\nScalar \
         `{}`; sine, cosine and arctangent through {trig}{}.\n\nFunctions: {}. Each body is straight-line code: no \
         branches, loops, allocation or panics.",
        opts.scalar.name(),
        if opts.no_std { "; `no_std`" } else { "" },
        list.join(", ")
    )
}

/// The generated module of a named rotation, formatted, as `kingen rotation NAME --format rust` prints it.
///
/// # Errors
/// A rotation without a generated form, contradicting options.
pub fn rotation_file(named: NamedRotation, called: &str, opts: &RustOptions) -> Result<String, String> {
    let kernels = rotation_kernels(named)?;
    super::rust::standalone_file(&module_doc(named, called, &kernels, opts), &kernels, opts)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sym::parse;

    fn eval(e: &Expr) -> f64 {
        e.eval(&|_| None, &[]).unwrap()
    }

    #[test]
    fn argmax_flags_pick_the_last_largest_as_max_by_does() {
        for values in [[1.0, 3.0, 2.0, 0.5], [2.0, 2.0, 1.0, 2.0], [4.0, 0.0, 0.0, 0.0], [1.0, 1.0, 1.0, 1.0]] {
            let exprs: Vec<Expr> = values.iter().map(|v| Expr::Num(crate::sym::Q::from_f64(*v).unwrap())).collect();
            let flags: Vec<f64> = argmax_flags(&exprs).iter().map(eval).collect();
            let best = (0..4).max_by(|a, b| values[*a].total_cmp(&values[*b])).unwrap();
            let expected: Vec<f64> = (0..4).map(|k| f64::from(u8::from(k == best))).collect();
            assert_eq!(flags, expected, "{values:?}");
        }
    }

    #[test]
    fn substitution_reaches_into_trig_atoms() {
        let bound: HashMap<Name, Expr> = [(name("alpha"), parse("atan2(r21, r11)").unwrap())].into();
        let e = substitute(&parse("r13*sin(alpha) - alpha").unwrap(), &bound);
        assert_eq!(crate::emit::text(&e), "r13*sin(atan2(r21, r11)) - atan2(r21, r11)");
    }
}
