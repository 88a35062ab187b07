//! `kingen identify ROBOT`: the base parameters and how the standard ones fold into them, as text, LaTeX or
//! JSON.

use super::closed_forms::{print_regressor, RegressorColumns};
use super::{
    excite, identified_robot, identify, least_squares, parse_samples, stack, weighted_least_squares, BaseParameters,
    Estimate, ExcitationOptions, Identification, Sample,
};
use crate::cli::{CliResult, Format};
use crate::emit::base_parameters::{latex_combination, latex_parameter, text_combination};
use std::fmt::Write;

/// A measured value in LaTeX: `1.234568 \times 10^{-3}`.
fn latex_number(v: f64) -> String {
    let s = format!("{v:.6e}");
    match s.split_once('e') {
        Some((m, "0")) => m.to_string(),
        Some((m, e)) => format!("{m} \\times 10^{{{e}}}"),
        None => s,
    }
}

fn names(base: &BaseParameters, columns: &[usize]) -> Vec<String> {
    columns.iter().map(|k| base.parameters[*k].as_str().to_string()).collect()
}

/// Rows as an amsmath `align*` block.
fn align_star(rows: impl Iterator<Item = String>) -> String {
    format!("\\begin{{align*}}\n{}\n\\end{{align*}}\n", rows.collect::<Vec<_>>().join(" \\\\\n"))
}

/// Each base parameter's name and combination, with its estimated value where there is one, for JSON.
fn base_list(base: &BaseParameters, values: Option<&[f64]>) -> Vec<serde_json::Value> {
    (0..base.base.len())
        .map(|i| {
            let mut item = serde_json::json!({ "name": base.base[i].name, "combination": text_combination(base, i) });
            if let Some(v) = values {
                item["value"] = serde_json::json!(v[i]);
            }
            item
        })
        .collect()
}

/// The base parameters of an identification, printed.
///
/// # Errors
/// For the Rust format, which this command does not print.
pub fn print_base_parameters(robot: &str, id: &Identification, format: Format) -> CliResult {
    let base = &id.base;
    let mut out = String::new();
    match format {
        Format::Text => {
            let _ = writeln!(
                out,
                "{robot}: {} standard parameters, {} base parameters",
                base.parameters.len(),
                base.base.len()
            );
            for (i, b) in base.base.iter().enumerate() {
                let _ = writeln!(out, "{} = {}", b.name, text_combination(base, i));
            }
            if !base.unidentifiable.is_empty() {
                let _ = writeln!(out, "no effect on the torques: {}", names(base, &base.unidentifiable).join(" "));
            }
        }
        Format::Latex => {
            let rows = (0..base.base.len())
                .map(|i| format!("{} &= {}", latex_parameter(&base.base[i].name), latex_combination(base, i)));
            out.push_str(&align_star(rows));
        }
        Format::Json => {
            let list = base_list(base, None);
            let json = serde_json::json!({
                "robot": robot,
                "standard_parameters": names(base, &(0..base.parameters.len()).collect::<Vec<_>>()),
                "base_parameters": list,
                "unidentifiable": names(base, &base.unidentifiable),
            });
            let _ = writeln!(out, "{}", serde_json::to_string_pretty(&json).expect("strings serialise"));
        }
        Format::Rust => {
            return Err("kingen identify prints text, latex or json; `kingen rust ROBOT --what \
                        regressor,base_regressor` generates the kernels"
                .into())
        }
    }
    Ok(out)
}

/// What `kingen identify` was asked for.
#[derive(Clone, Copy, Debug)]
pub struct IdentifyOptions<'a> {
    /// The output format.
    pub format: Format,
    /// `--data`: a CSV of measured samples to estimate from.
    pub data: Option<&'a str>,
    /// `-o`: where to write the identified robot.
    pub output: Option<&'a str>,
    /// `--excite`: propose a trajectory instead.
    pub excite: bool,
    /// `--regressor`: print the regressor's closed forms instead.
    pub regressor: Option<RegressorColumns>,
    /// `--weighted`: weighted least squares ([`weighted_least_squares`]).
    pub weighted: bool,
}

/// `kingen identify ROBOT [--format ..] [--data samples.csv [-o identified.toml]] [--excite] [--regressor]`: with
/// `--regressor`, the regressor's closed forms ([`print_regressor`]); with `-o`, also
/// writes the robot file whose dynamics is the identified model ([`identified_robot`]); `--excite` proposes a
/// trajectory instead ([`super::excite`]).
///
/// # Errors
/// An unknown robot, a kinematic parameter that is not a polynomial, the Rust format, a bad data file.
pub fn identify_command(name: &str, opts: &IdentifyOptions<'_>) -> CliResult {
    let robot = crate::cli::robot(name)?;
    let id = identify(&robot)?;
    let (format, data, output) = (opts.format, opts.data, opts.output);
    if let Some(which) = opts.regressor {
        if opts.excite || data.is_some() || output.is_some() {
            return Err("--regressor prints the regressor's closed forms; it takes no --excite, --data or -o".into());
        }
        return print_regressor(&robot.name, &id, which, format);
    }
    if opts.excite {
        if data.is_some() || output.is_some() {
            return Err("--excite proposes a trajectory to measure; it takes no --data or -o".into());
        }
        return print_excitation(&robot.name, &id, robot.dof(), &ExcitationOptions::default(), format);
    }
    if opts.weighted && data.is_none() {
        return Err("--weighted weighs the measurements: give them with --data FILE".into());
    }
    match (data, output) {
        (None, None) => print_base_parameters(&robot.name, &id, format),
        (None, Some(_)) => Err("-o writes the identified robot: give the measurements with --data FILE".into()),
        (Some(path), output) => {
            let csv = std::fs::read_to_string(path).map_err(|e| format!("{path}: {e}"))?;
            let samples = parse_samples(&csv, robot.dof()).map_err(|e| format!("{path}: {e}"))?;
            let (printed, estimate) = print_estimate(&robot.name, &id, &samples, format, opts.weighted)?;
            if let Some(file) = output {
                let identified = identified_robot(&robot, &id.base, &estimate.values)?;
                std::fs::write(file, crate::robot::robot_file(&identified)).map_err(|e| format!("{file}: {e}"))?;
            }
            Ok(printed)
        }
    }
}

/// The base parameters estimated by least squares from `samples`, printed, and the estimate.
///
/// # Errors
/// Too few or too poor samples, an arm constant without a number, the Rust format.
pub fn print_estimate(
    robot: &str,
    id: &Identification,
    samples: &[Sample],
    format: Format,
    weighted: bool,
) -> Result<(String, Estimate), String> {
    let base = &id.base;
    let program = id.regressor.program(Some(&base.columns()));
    let (w, tau) = stack(&program, base.base.len(), samples, &|_| None)?;
    let joints = samples.first().map_or(1, |s| s.q.len());
    let e = if weighted { weighted_least_squares(&w, &tau, joints)? } else { least_squares(&w, &tau)? };
    let mut out = String::new();
    match format {
        Format::Text => {
            let _ = writeln!(
                out,
                "{robot}: {} base parameters from {} samples ({} equations)",
                base.base.len(),
                samples.len(),
                w.nrows()
            );
            let _ = writeln!(out, "condition number: {:.6e}", e.condition_number);
            let _ = writeln!(out, "residual: {:.6e} (relative {:.6e})", e.residual, e.relative_residual);
            if !e.joint_deviations.is_empty() {
                let d: Vec<String> = e.joint_deviations.iter().map(|x| format!("{x:.3e}")).collect();
                let _ = writeln!(out, "weighted: each joint's rows divided by its residual deviation {}", d.join(" "));
            }
            for (b, v) in base.base.iter().zip(&e.values) {
                let _ = writeln!(out, "{} = {v:.9e}", b.name);
            }
        }
        Format::Latex => {
            let rows = base
                .base
                .iter()
                .zip(&e.values)
                .map(|(b, v)| format!("{} &= {}", latex_parameter(&b.name), latex_number(*v)));
            out.push_str(&align_star(rows));
        }
        Format::Json => {
            let list = base_list(base, Some(&e.values));
            let json = serde_json::json!({
                "robot": robot,
                "samples": samples.len(),
                "condition_number": e.condition_number,
                "residual": e.residual,
                "relative_residual": e.relative_residual,
                "joint_deviations": e.joint_deviations,
                "base_parameters": list,
            });
            let _ = writeln!(out, "{}", serde_json::to_string_pretty(&json).expect("strings serialise"));
        }
        Format::Rust => return Err("kingen identify --data prints text, latex or json".into()),
    }
    Ok((out, e))
}

/// `kingen identify ROBOT --excite` (with the default [`ExcitationOptions`]): a Fourier trajectory that lowers the condition number of the stacked base
/// regressor, printed.
///
/// # Errors
/// An arm constant without a number, the Rust and LaTeX formats.
pub fn print_excitation(
    robot: &str,
    id: &Identification,
    dof: usize,
    options: &ExcitationOptions,
    format: Format,
) -> CliResult {
    let program = id.regressor.program(Some(&id.base.columns()));
    let (t, first, cond) = excite(&program, id.base.base.len(), dof, options)?;
    let mut out = String::new();
    match format {
        Format::Text => {
            let _ = writeln!(
                out,
                "{robot}: a Fourier trajectory of {} harmonics, period {} s, {} samples a period",
                options.harmonics, t.period, options.samples
            );
            let _ =
                writeln!(out, "condition number of the stacked base regressor: {cond:.6e} (first guess {first:.6e})");
            let _ = writeln!(
                out,
                "q_i(t) = q0_i + sum_k (a_ik/(w k)) sin(w k t) - (b_ik/(w k)) cos(w k t), w = 2 pi / {}",
                t.period
            );
            let list = |v: &[f64]| v.iter().map(|x| format!("{x:.6}")).collect::<Vec<_>>().join(", ");
            for i in 0..dof {
                let _ = writeln!(
                    out,
                    "q0_{} = {:.6}, a{} = [{}], b{} = [{}]",
                    i + 1,
                    t.q0[i],
                    i + 1,
                    list(&t.a[i]),
                    i + 1,
                    list(&t.b[i])
                );
            }
        }
        Format::Json => {
            let json = serde_json::json!({
                "robot": robot,
                "period": t.period,
                "harmonics": options.harmonics,
                "samples": options.samples,
                "condition_number": cond,
                "first_condition_number": first,
                "q0": t.q0,
                "a": t.a,
                "b": t.b,
            });
            let _ = writeln!(out, "{}", serde_json::to_string_pretty(&json).expect("numbers serialise"));
        }
        Format::Latex | Format::Rust => return Err("kingen identify --excite prints text or json".into()),
    }
    Ok(out)
}
