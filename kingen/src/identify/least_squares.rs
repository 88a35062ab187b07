//! Estimating the base parameters from measured torques: the base regressor `Y_b` evaluated at every sample and
//! stacked, then `pi_b = argmin |W pi_b - tau|` by the singular value decomposition (nalgebra), which also gives
//! the condition number of `W`, the usual measure of how well the samples excite the parameters.

use crate::sym::{Name, Program};
use nalgebra::{DMatrix, DVector};

/// One measured sample: joint positions, rates, accelerations and torques.
#[derive(Clone, Debug, PartialEq)]
pub struct Sample {
    /// `q1 .. qn`.
    pub q: Vec<f64>,
    /// `qd1 .. qdn`.
    pub qd: Vec<f64>,
    /// `qdd1 .. qddn`.
    pub qdd: Vec<f64>,
    /// `tau1 .. taun`.
    pub tau: Vec<f64>,
}

/// Reads samples from CSV text whose header names the columns `q1..qn,qd1..qdn,qdd1..qddn,tau1..taun` (in any
/// order, each once).
///
/// # Errors
/// A missing or repeated column, a row of the wrong length, a value that is not a number; the message names
/// the line.
pub fn parse_samples(csv: &str, dof: usize) -> Result<Vec<Sample>, String> {
    let mut lines = csv.lines().enumerate().filter(|(_, l)| !l.trim().is_empty());
    let (_, header) =
        lines.next().ok_or("the data file is empty: expected a header q1..qn,qd1..qdn,qdd1..qddn,tau1..taun")?;
    let header: Vec<&str> = header.split(',').map(str::trim).collect();
    let column = |name: String| -> Result<usize, String> {
        let mut at = header.iter().enumerate().filter(|(_, h)| **h == name).map(|(i, _)| i);
        match (at.next(), at.next()) {
            (Some(i), None) => Ok(i),
            (None, _) => Err(format!(
                "line 1: no column `{name}` (expected q1..q{dof},qd1..qd{dof},qdd1..qdd{dof},tau1..tau{dof})"
            )),
            _ => Err(format!("line 1: column `{name}` appears twice")),
        }
    };
    let mut index = [vec![], vec![], vec![], vec![]];
    for (g, prefix) in ["q", "qd", "qdd", "tau"].iter().enumerate() {
        for i in 1..=dof {
            index[g].push(column(format!("{prefix}{i}"))?);
        }
    }
    let mut out = Vec::new();
    for (line, text) in lines {
        let fields: Vec<&str> = text.split(',').map(str::trim).collect();
        if fields.len() != header.len() {
            return Err(format!("line {}: {} values for {} columns", line + 1, fields.len(), header.len()));
        }
        let value = |k: usize| -> Result<f64, String> {
            fields[k]
                .parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| format!("line {}: `{}` (column {}) is not a number", line + 1, fields[k], header[k]))
        };
        let group = |g: usize| index[g].iter().map(|k| value(*k)).collect::<Result<Vec<f64>, String>>();
        out.push(Sample { q: group(0)?, qd: group(1)?, qdd: group(2)?, tau: group(3)? });
    }
    Ok(out)
}

/// A least-squares estimate.
#[derive(Clone, Debug)]
pub struct Estimate {
    /// The estimated parameters, in the order of the regressor's columns.
    pub values: Vec<f64>,
    /// The largest singular value of the stacked regressor over the smallest.
    pub condition_number: f64,
    /// `|W pi - tau|`, and the same over `|tau|`.
    pub residual: f64,
    /// `|W pi - tau| / |tau|`.
    pub relative_residual: f64,
    /// For a weighted estimate ([`weighted_least_squares`]), each joint's residual standard deviation from the
    /// first, unweighted pass (its rows were divided by it); empty otherwise.
    pub joint_deviations: Vec<f64>,
}

/// The rows of the stacked regressor of `program` (outputs row by row over `columns` columns, inputs `q qd qdd`
/// plus the arm's constants in `constants`) at every sample, and the stacked torques.
///
/// # Errors
/// A symbol of the program without a value.
pub fn stack(
    program: &Program,
    columns: usize,
    samples: &[Sample],
    constants: &dyn Fn(Name) -> Option<f64>,
) -> Result<(DMatrix<f64>, DVector<f64>), String> {
    let n = samples.first().map_or(0, |s| s.q.len());
    let mut w = DMatrix::zeros(samples.len() * n, columns);
    let mut t = DVector::zeros(samples.len() * n);
    for (s, sample) in samples.iter().enumerate() {
        let value = |name: Name| {
            let text = name.as_str();
            let index =
                |prefix: &str| text.strip_prefix(prefix).and_then(|d| d.parse::<usize>().ok()).filter(|i| *i >= 1);
            if let Some(i) = index("qdd") {
                return sample.qdd.get(i - 1).copied();
            }
            if let Some(i) = index("qd") {
                return sample.qd.get(i - 1).copied();
            }
            if let Some(i) = name.joint_index() {
                return sample.q.get(i - 1).copied();
            }
            constants(name)
        };
        let y = program.eval(&value).map_err(|m| format!("`{m}` has no value (give the arm's constants numbers)"))?;
        for i in 0..n {
            for j in 0..columns {
                w[(s * n + i, j)] = y[i * columns + j];
            }
            t[s * n + i] = sample.tau[i];
        }
    }
    Ok((w, t))
}

/// The singular values below this fraction of the largest count as zero, both for the rank and the solution.
pub const RANK_TOLERANCE: f64 = 1e-10;

/// Solves `W pi = tau` in the least-squares sense.
///
/// # Errors
/// No samples, or a stacked regressor that does not determine every parameter (rank below its columns: the
/// samples do not excite them all).
pub fn least_squares(w: &DMatrix<f64>, tau: &DVector<f64>) -> Result<Estimate, String> {
    if w.nrows() < w.ncols() {
        return Err(format!("{} equations for {} base parameters: give more samples", w.nrows(), w.ncols()));
    }
    let svd = w.clone().svd(true, true);
    let max = svd.singular_values.max();
    let min = svd.singular_values.min();
    // a NaN singular value counts as rank-deficient too
    if min.partial_cmp(&(max * RANK_TOLERANCE)) != Some(std::cmp::Ordering::Greater) {
        return Err(format!(
            "the samples do not determine every base parameter (condition number {:.3e}): use a richer motion",
            max / min
        ));
    }
    let values = svd.solve(tau, max * RANK_TOLERANCE).map_err(|e| e.to_string())?;
    let residual = (w * &values - tau).norm();
    let scale = tau.norm();
    Ok(Estimate {
        values: values.iter().copied().collect(),
        condition_number: max / min,
        residual,
        relative_residual: if scale > 0.0 { residual / scale } else { residual },
        joint_deviations: Vec::new(),
    })
}

/// Weighted least squares as Gautier's identification does it: an ordinary pass, then each joint's rows (row
/// `s n + i` is joint `i` of sample `s`) divided by that joint's residual standard deviation and solved again,
/// so that a noisy joint counts less. The condition number is the weighted problem's; the residual is that of
/// the unweighted equations at the weighted estimate. A deviation is floored at `1e-12` of the largest, so
/// noise-free data stays solvable.
///
/// # Errors
/// As [`least_squares`].
pub fn weighted_least_squares(w: &DMatrix<f64>, tau: &DVector<f64>, joints: usize) -> Result<Estimate, String> {
    let first = least_squares(w, tau)?;
    let r = w * DVector::from_column_slice(&first.values) - tau;
    let samples = (r.len() / joints.max(1)).max(1);
    let mut sigma: Vec<f64> = (0..joints)
        .map(|i| ((0..samples).map(|s| r[s * joints + i].powi(2)).sum::<f64>() / samples as f64).sqrt())
        .collect();
    let floor = sigma.iter().fold(0.0f64, |m, x| m.max(*x)) * 1e-12;
    for x in &mut sigma {
        *x = x.max(floor).max(f64::MIN_POSITIVE);
    }
    let mut ww = w.clone();
    let mut tw = tau.clone();
    for row in 0..w.nrows() {
        let k = 1.0 / sigma[row % joints];
        ww.row_mut(row).scale_mut(k);
        tw[row] *= k;
    }
    let weighted = least_squares(&ww, &tw)?;
    let residual = (w * DVector::from_column_slice(&weighted.values) - tau).norm();
    let scale = tau.norm();
    Ok(Estimate {
        values: weighted.values,
        condition_number: weighted.condition_number,
        residual,
        relative_residual: if scale > 0.0 { residual / scale } else { residual },
        joint_deviations: sigma,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn samples_are_read_by_their_header_and_bad_lines_are_named() {
        let csv = "tau1,q1,qd1,qdd1\n1.5, 0.1, 0.2, 0.3\n";
        let s = parse_samples(csv, 1).unwrap();
        assert_eq!(s, vec![Sample { q: vec![0.1], qd: vec![0.2], qdd: vec![0.3], tau: vec![1.5] }]);
        assert!(parse_samples("q1,qd1,qdd1\n", 1).unwrap_err().contains("no column `tau1`"));
        assert!(parse_samples("q1,qd1,qdd1,tau1\n1,2,x,4\n", 1).unwrap_err().contains("line 2"));
        assert!(parse_samples("q1,qd1,qdd1,tau1\n1,2,3\n", 1).unwrap_err().contains("line 2: 3 values"));
    }
}
