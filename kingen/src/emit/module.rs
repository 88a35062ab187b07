//! What a generated module holds: the table of functions that can be generated, each derived into a [`Kernel`]
//! (name, argument arrays, output shape, closed forms, straight-line program), and the options of the Rust
//! emitter ([`RustOptions`]).
//!
//! Adding a derivation to the generated code is one row of [`FUNCTIONS`]: a name, a summary and a function that
//! turns the shared derivations of an arm ([`Derived`]) into a [`Kernel`] (usually through [`kernel_over`] with its
//! argument arrays, e.g. `q`, `qd`, `qdd` for `inverse_dynamics`, and the output shape). The Rust emitter
//! ([`crate::emit::rust`]), the LaTeX listing ([`latex`]) and the tests only ever see kernels.

use crate::dynamics::{has_inertia, newton_euler, present_by_rates, Quantity};
use crate::kinematics::{forward_kinematics, jacobian, DeriveError, Fk, JacobianFrame, RowField, Transform};
use crate::robot::{Drive, Elementary, Inertial, Joint, Robot};
use crate::sym::{present, Expr, Name, Program, TrigPoly, Q};
use std::cell::OnceCell;
use std::fmt::Write;

/// The scalar type the generated code computes in.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(feature = "cli", derive(clap::ValueEnum))]
pub enum Scalar {
    /// `f64`.
    #[default]
    #[cfg_attr(feature = "cli", value(help = "double precision"))]
    F64,
    /// `f32`.
    #[cfg_attr(feature = "cli", value(help = "single precision"))]
    F32,
}

impl Scalar {
    /// The Rust type name.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Scalar::F64 => "f64",
            Scalar::F32 => "f32",
        }
    }
}

/// Where the generated code takes sine, cosine and arctangent from.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(feature = "cli", derive(clap::ValueEnum))]
pub enum Trig {
    /// kingen's branch-free sincos and atan2 ([`crate::fastmath`]), emitted into the module: no dependency,
    /// `no_std`.
    #[default]
    #[cfg_attr(feature = "cli", value(help = "kingen's branch-free sincos and atan2, copied into the module"))]
    Fast,
    /// `std`'s `sin_cos` and `atan2` (needs `std`).
    #[cfg_attr(feature = "cli", value(help = "std's sin_cos and atan2"))]
    Std,
    /// `libm::sincos` and `libm::atan2` (the using crate depends on `libm`).
    #[cfg_attr(feature = "cli", value(help = "libm's sincos and atan2 (the crate depends on libm)"))]
    Libm,
}

/// Options of the Rust emitter.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct RustOptions {
    /// `f64` or `f32`.
    pub scalar: Scalar,
    /// The sine and cosine backend.
    pub trig: Trig,
    /// Only `core` (and `libm` for square roots, and for arctangents unless [`Trig::Fast`]): no `std` method is
    /// called.
    pub no_std: bool,
    /// Also emit `SOURCE` (the module's formatted source) and `LATEX` (its closed forms) as string constants.
    pub source_consts: bool,
    /// Also emit, for every function `f`, `f_batch::<L>` over structure-of-arrays inputs (`q: &[[T; L]; N]`, the
    /// outer index the joint, the inner the lane) and, where every argument is an array, the slice API `f_many`:
    /// the same program on `L` configurations at once, in a lane type whose operations the compiler vectorises.
    pub batch: bool,
    /// Write `a * b + c` as the module's `mul_add(a, b, c)`: one fused multiply-add where the target has them
    /// (`target_feature = "fma"`, every aarch64) and `std` is there, else the product and the sum, which is then
    /// the same value to the bit as without this option. rustc never fuses on its own.
    pub fma: bool,
}

impl RustOptions {
    /// A message when the options contradict each other.
    #[must_use]
    pub fn conflict(&self) -> Option<String> {
        (self.no_std && self.trig == Trig::Std)
            .then(|| "`trig: std` calls std's sin_cos, which a no_std build does not have; use `fast` or `libm`".into())
    }
}

/// An argument of a generated function: a fixed-size array of named scalars.
#[derive(Clone, Debug, PartialEq)]
pub struct KernelArg {
    /// The argument's name, such as `q`.
    pub name: String,
    /// The array's dimensions (`[6]` for joint values, `[4, 4]` for a pose).
    pub shape: Vec<usize>,
    /// The symbol of each element, in row-major order (`q1 .. q6`).
    pub elements: Vec<Name>,
}

/// The longest closed form a generated function's documentation (and the LaTeX listing) shows, in characters of
/// its text; a longer one is summarised: its size and the command that prints it.
pub const SHOWN_CHARS: usize = 400;

/// The most terms an expansion made only for the documentation may reach (the dynamics' closed forms, whose
/// code is the Newton–Euler program): past it the expansion stops and the entry is summarised, so that the cost
/// follows what is shown. The expanded forms of the arms seen take 10 to 25 characters a term, so nothing this
/// large would be short enough to show.
pub const SHOWN_TERMS: usize = 120;

/// One closed form of a function, for the documentation and the LaTeX listing.
#[derive(Clone, Debug, PartialEq)]
pub struct Entry {
    /// The name in text, such as `n_x` or `J23`.
    pub name: String,
    /// The name in LaTeX, such as `n_x` or `J_{23}`.
    pub latex: String,
    /// The presented closed form, when its text has at most [`SHOWN_CHARS`] characters; `None` when it is too
    /// long to be worth reading.
    pub expr: Option<Expr>,
    /// The arithmetic operations of the presented closed form (additions, multiplications, divisions), when it
    /// was presented; `None` when its expansion passed [`SHOWN_TERMS`] terms and was abandoned.
    pub ops: Option<usize>,
}

impl Entry {
    /// The entry of a presented closed form: kept when it is short enough to show, else only its size.
    #[must_use]
    pub fn new(name: String, latex: String, expr: Expr) -> Entry {
        let ops = crate::sym::OpCount::of(&expr).arithmetic();
        let short = crate::sym::text_in_decimals(&expr).chars().count() <= SHOWN_CHARS;
        Entry { name, latex, expr: short.then_some(expr), ops: Some(ops) }
    }

    /// The entry of a closed form whose expansion was abandoned past [`SHOWN_TERMS`] terms.
    #[must_use]
    pub fn abandoned(name: String, latex: String) -> Entry {
        Entry { name, latex, expr: None, ops: None }
    }

    /// How large the closed form is, for a summary: `1,234 operations`, or `expansion stopped past 120 terms`.
    #[must_use]
    pub fn size_text(&self) -> String {
        match self.ops {
            Some(n) => format!("{} operations", thousands(n)),
            None => format!("expansion stopped past {SHOWN_TERMS} terms"),
        }
    }
}

/// `1234567 -> 1,234,567`.
fn thousands(n: usize) -> String {
    let digits = n.to_string();
    let first = match digits.len() % 3 {
        0 => 3.min(digits.len()),
        r => r,
    };
    let (head, rest) = digits.split_at(first);
    let groups = rest.as_bytes().chunks(3).map(|g| String::from_utf8_lossy(g).into_owned());
    std::iter::once(head.to_string()).chain(groups).collect::<Vec<_>>().join(",")
}

/// A function ready for an emitter.
#[derive(Clone, Debug, PartialEq)]
pub struct Kernel {
    /// The Rust name, such as `fk`.
    pub name: String,
    /// What it computes, one paragraph of Markdown (the first line of its documentation).
    pub summary: String,
    /// Its arguments, in order.
    pub args: Vec<KernelArg>,
    /// Dimensions of the returned array (`[4, 4]`, `[n, 4, 4]`, `[6, n]`).
    pub shape: Vec<usize>,
    /// The closed forms that are not constant, for documentation (those too long to read with their size only).
    pub entries: Vec<Entry>,
    /// The command that prints the closed forms in full, such as `kingen dynamics ROBOT --what mass` (named where
    /// the documentation leaves long ones out); empty for a function without entries.
    pub printed_by: String,
    /// Computes the returned array's elements in row-major order, then the flags.
    pub program: Program,
    /// How many of the program's last outputs are flags (1 or 0), returned beside the array as `[bool; flags]`
    /// (`value >= 0.5`): the validity of each IK branch. With flags the function returns `(array, flags)`.
    pub flags: usize,
}

/// Derives a kernel from the derivations of one arm.
pub type DeriveKernel = fn(&Derived<'_>) -> Result<Kernel, KernelFailure>;

/// A function that can be asked for: its name and how it is derived, or why it cannot be yet.
#[derive(Clone, Copy, Debug)]
pub struct FunctionInfo {
    /// The name users write (`fk`, `jacobian`) and the generated function's name.
    pub name: &'static str,
    /// One line for help texts.
    pub summary: &'static str,
    /// The derivation, or `Err(reason)` while it does not exist.
    pub derive: Result<DeriveKernel, &'static str>,
    /// A cheap check that the derivation exists for one arm (`Err(why)` otherwise), made before deriving.
    pub applies: fn(&Robot) -> Result<(), String>,
    /// Generated when no list is given; the derivatives are asked for by name (for a seven-joint arm they are
    /// larger than every other function together).
    pub by_default: bool,
}

/// Every function a generated module can hold, in the order they are emitted.
pub const FUNCTIONS: &[FunctionInfo] = &[
    FunctionInfo {
        name: "fk",
        summary: "the tool pose, a 4x4 matrix",
        derive: Ok(fk_kernel),
        applies: always,
        by_default: true,
    },
    FunctionInfo {
        name: "fk_all",
        summary: "the pose of every link frame 0T1 .. 0Tn",
        derive: Ok(fk_all_kernel),
        applies: always,
        by_default: true,
    },
    FunctionInfo {
        name: "jacobian",
        summary: "the 6 x n geometric Jacobian [v; omega] in the base frame",
        derive: Ok(jacobian_kernel),
        applies: always,
        by_default: true,
    },
    FunctionInfo {
        name: "jacobian_dot_qd",
        summary: "the 6-vector Jdot(q, qd) qd of operational-space control",
        derive: Ok(jacobian_dot_qd_kernel),
        applies: always,
        by_default: true,
    },
    FunctionInfo {
        name: "mass_matrix",
        summary: "the joint-space mass matrix M(q)",
        derive: Ok(mass_matrix_kernel),
        applies: inertial,
        by_default: true,
    },
    FunctionInfo {
        name: "gravity",
        summary: "the gravity torques G(q)",
        derive: Ok(gravity_kernel),
        applies: inertial,
        by_default: true,
    },
    FunctionInfo {
        name: "coriolis",
        summary: "the Coriolis and centrifugal torques C(q, qd) qd",
        derive: Ok(coriolis_kernel),
        applies: inertial,
        by_default: true,
    },
    FunctionInfo {
        name: "friction",
        summary: "the joints' friction torques F(qd)",
        derive: Ok(friction_kernel),
        applies: driven,
        by_default: true,
    },
    FunctionInfo {
        name: "inverse_dynamics",
        summary: "the joint torques tau(q, qd, qdd)",
        derive: Ok(inverse_dynamics_kernel),
        applies: inertial,
        by_default: true,
    },
    FunctionInfo {
        name: "forward_dynamics",
        summary: "the joint accelerations qdd(q, qd, tau)",
        derive: Ok(forward_dynamics_kernel),
        applies: invertible_mass,
        by_default: true,
    },
    FunctionInfo {
        name: "mass_matrix_inverse",
        summary: "M(q)^-1, by the unrolled L D L^T",
        derive: Ok(mass_matrix_inverse_kernel),
        applies: invertible_mass,
        by_default: true,
    },
    FunctionInfo {
        name: "forward_dynamics_derivatives",
        summary: "d qdd / d q, d qdd / d qd, d qdd / d tau, a 3 x n x n array",
        derive: Ok(forward_dynamics_derivatives_kernel),
        applies: invertible_mass,
        by_default: false,
    },
    FunctionInfo {
        name: "inverse_dynamics_derivatives",
        summary: "d tau / d q and d tau / d qd, a 2 x n x n array",
        derive: Ok(inverse_dynamics_derivatives_kernel),
        applies: inertial,
        by_default: false,
    },
    FunctionInfo {
        name: "regressor",
        summary: "the n x 10n regressor Y(q, qd, qdd) over the standard inertial parameters: tau = Y pi",
        derive: Ok(regressor_kernel),
        applies: always,
        by_default: false,
    },
    FunctionInfo {
        name: "base_regressor",
        summary: "the regressor over the base parameters (kingen identify ROBOT names them): tau = Y_b pi_b",
        derive: Ok(base_regressor_kernel),
        applies: always,
        by_default: false,
    },
    FunctionInfo {
        name: "ik",
        summary: "closed-form inverse kinematics, every branch",
        derive: Ok(ik_kernel),
        applies: solvable,
        by_default: true,
    },
];

#[allow(clippy::unnecessary_wraps)]
fn always(_: &Robot) -> Result<(), String> {
    Ok(())
}

fn inertial(robot: &Robot) -> Result<(), String> {
    if has_inertia(robot) {
        Ok(())
    } else {
        Err(format!("{} has no inertial data (mass, com, inertia), so it has no dynamics", robot.name))
    }
}

/// Motor or friction data on some joint.
fn driven(robot: &Robot) -> Result<(), String> {
    if robot.has_drives() {
        Ok(())
    } else {
        Err(format!("{} has no motor or friction data (gear_ratio, viscous_friction, coulomb_friction)", robot.name))
    }
}

/// Inertial data, and every joint moving some: else `M` is singular and there is no forward dynamics.
fn invertible_mass(robot: &Robot) -> Result<(), String> {
    inertial(robot)?;
    let carries = |i: usize| {
        robot.inertial(i).is_some_and(|d| {
            std::iter::once(&d.mass).chain(&d.com).chain(&d.inertia).any(|e| !matches!(e, Expr::Num(q) if q.is_zero()))
        })
    };
    match (0..robot.dof()).find(|&i| !(i..robot.dof()).any(carries)) {
        Some(i) => Err(format!(
            "{}: joint {} moves no mass or inertia, so M is singular and there is no forward dynamics",
            robot.name,
            i + 1
        )),
        None => Ok(()),
    }
}

fn solvable(robot: &Robot) -> Result<(), String> {
    ik_applies(robot, None)
}

/// Whether `ik` can be derived for `robot` with joint `free` (0-based) held fixed (`ik(free: q7)`), before
/// deriving: `Err(why)` otherwise.
///
/// # Errors
/// Why the arm (with that joint fixed) is outside the classes.
pub fn ik_applies(robot: &Robot, free: Option<usize>) -> Result<(), String> {
    if free.is_none() && robot.dof() == 7 {
        // which joint to hold fixed: the derivations say (each a few milliseconds)
        return crate::ik::derive(robot).map(|_| ()).map_err(|e| e.to_string());
    }
    let fk = crate::sym::budget::within(CLOSED_FORM, || forward_kinematics(robot))
        .map_err(|e| {
            format!("{}: no closed-form inverse kinematics: the arm's FK is too large to classify ({e})", robot.name)
        })?
        .map_err(|e| format!("{}: {e}", robot.name))?;
    crate::ik::classify_free(robot, &fk, free).map(|_| ()).map_err(|e| e.to_string())
}

/// The row of [`FUNCTIONS`] named `name`.
#[must_use]
pub fn function(name: &str) -> Option<&'static FunctionInfo> {
    FUNCTIONS.iter().find(|f| f.name == name)
}

/// The names of every function in [`FUNCTIONS`] that can be derived today.
#[must_use]
pub fn available_functions() -> Vec<&'static str> {
    FUNCTIONS.iter().filter(|f| f.derive.is_ok()).map(|f| f.name).collect()
}

/// The names of every function in [`FUNCTIONS`] generated by default whose derivation exists for `robot` (what is
/// generated when no list is given).
#[must_use]
pub fn available_for(robot: &Robot) -> Vec<&'static str> {
    FUNCTIONS
        .iter()
        .filter(|f| f.by_default && f.derive.is_ok() && (f.applies)(robot).is_ok())
        .map(|f| f.name)
        .collect()
}

/// The derivations of one arm, each computed the first time a kernel asks for it.
pub struct Derived<'a> {
    /// The arm.
    pub robot: &'a Robot,
    /// The joint `ik` holds fixed (0-based), a seven-joint arm's free joint.
    pub ik_free: Option<usize>,
    fk: OnceCell<Result<Fk, DeriveError>>,
    /// Set when the closed-form FK outgrew [`CLOSED_FORM`]: the kinematic kernels go straight to the recorded
    /// product.
    fk_too_large: std::cell::Cell<bool>,
}

impl<'a> Derived<'a> {
    /// Nothing derived yet.
    #[must_use]
    pub fn new(robot: &'a Robot) -> Self {
        Derived { robot, ik_free: None, fk: OnceCell::new(), fk_too_large: std::cell::Cell::new(false) }
    }
    /// Forward kinematics.
    ///
    /// # Errors
    /// When a parameter cannot be handled.
    pub fn fk(&self) -> Result<&Fk, DeriveError> {
        self.fk.get_or_init(|| forward_kinematics(self.robot)).as_ref().map_err(Clone::clone)
    }
}

/// Why the kernels asked for could not be generated.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum KernelError {
    /// A name not in [`FUNCTIONS`].
    UnknownFunction(String),
    /// The function does not exist for this robot (or not yet at all), and why.
    NotApplicable {
        /// The function's name.
        function: String,
        /// Why not.
        why: String,
    },
    /// The derivation failed.
    Derive {
        /// The robot's name, which the message starts with.
        robot: String,
        /// What failed, and in which row where it is about one.
        error: DeriveError,
    },
    /// `ik`'s derivation failed: the arm is in no closed-form class, or a class's step failed (the message names
    /// the robot).
    Ik(String),
}

/// Why one kernel's derivation failed; [`kernels_with`] names the robot where the error does not.
#[derive(Debug)]
pub enum KernelFailure {
    /// A failed derivation.
    Derive(DeriveError),
    /// `ik`'s derivation failed (its message names the robot).
    Ik(crate::ik::IkError),
}

impl From<DeriveError> for KernelFailure {
    fn from(e: DeriveError) -> KernelFailure {
        KernelFailure::Derive(e)
    }
}

impl From<crate::ik::IkError> for KernelFailure {
    fn from(e: crate::ik::IkError) -> KernelFailure {
        match e {
            // the row's field stays known (kernels_with names the robot)
            crate::ik::IkError::Kinematics { error, .. } => KernelFailure::Derive(error),
            e => KernelFailure::Ik(e),
        }
    }
}

impl KernelError {
    /// The joint's row and field the failure is about, where there is one.
    #[must_use]
    pub fn at(&self) -> Option<&RowField> {
        match self {
            KernelError::Derive { error, .. } => error.at.as_ref(),
            _ => None,
        }
    }
}

impl std::fmt::Display for KernelError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            KernelError::UnknownFunction(name) => f.write_str(&unknown_function(name)),
            KernelError::NotApplicable { function, why } => write!(f, "`{function}`: {why}"),
            KernelError::Derive { robot, error } => write!(f, "{robot}: {error}"),
            KernelError::Ik(why) => f.write_str(why),
        }
    }
}
impl std::error::Error for KernelError {}

/// Derives the kernels named in `names` (in the order of [`FUNCTIONS`], each once).
///
/// # Errors
/// An unknown name, a function whose derivation does not exist yet, or a failed derivation.
pub fn kernels(robot: &Robot, names: &[&str]) -> Result<Vec<Kernel>, KernelError> {
    kernels_with(robot, names, None)
}

/// [`kernels`] with joint `ik_free` (0-based) of a seven-joint arm held fixed in `ik` (the macro's
/// `ik(free: q7)`): the generated `ik` takes its value as a second argument.
///
/// # Errors
/// As [`kernels`].
pub fn kernels_with(robot: &Robot, names: &[&str], ik_free: Option<usize>) -> Result<Vec<Kernel>, KernelError> {
    for n in names {
        let not_applicable = |why: String| KernelError::NotApplicable { function: (*n).to_string(), why };
        match function(n) {
            None => return Err(KernelError::UnknownFunction((*n).to_string())),
            Some(FunctionInfo { derive: Err(why), .. }) => return Err(not_applicable((*why).to_string())),
            Some(f) if f.name == "ik" => ik_applies(robot, ik_free).map_err(not_applicable)?,
            Some(f) => (f.applies)(robot).map_err(not_applicable)?,
        }
    }
    let mut derived = Derived::new(robot);
    derived.ik_free = ik_free;
    FUNCTIONS
        .iter()
        .filter(|f| names.contains(&f.name))
        .map(|f| {
            let derive = f.derive.expect("checked above");
            derive(&derived).map_err(|e| match e {
                KernelFailure::Derive(error) => KernelError::Derive { robot: robot.name.clone(), error },
                KernelFailure::Ik(why) => KernelError::Ik(why.to_string()),
            })
        })
        .collect()
}

/// The message for a function name not in [`FUNCTIONS`].
#[must_use]
pub fn unknown_function(name: &str) -> String {
    let all: Vec<&str> = FUNCTIONS.iter().map(|f| f.name).collect();
    format!("unknown function `{name}`: expected one of {}", all.join(", "))
}

impl KernelArg {
    /// A vector of one value per joint named `{prefix}1 .. {prefix}n`: `q`, and for the dynamics `qd`, `qdd`.
    #[must_use]
    pub fn joints(name: &str, prefix: &str, dof: usize) -> KernelArg {
        let elements = (1..=dof).map(|i| Name::raw(&format!("{prefix}{i}"))).collect();
        KernelArg { name: name.into(), shape: vec![dof], elements }
    }
}

/// A kernel over any argument arrays: presents each output (compaction, factoring, numbers pushed into sums),
/// keeps the non-constant ones for the documentation and builds the shared program. `outputs` are the returned
/// array's elements in row-major order, each `(name, LaTeX name, value)`.
#[must_use]
pub fn kernel_over(
    args: Vec<KernelArg>,
    name: &str,
    summary: String,
    shape: Vec<usize>,
    outputs: Vec<(String, String, TrigPoly)>,
) -> Kernel {
    kernel_with_program(args, name, summary, shape, outputs, Program::build)
}

/// [`kernel_over`] with the program built from the presented outputs by `build` (given the inputs).
fn kernel_with_program(
    args: Vec<KernelArg>,
    name: &str,
    summary: String,
    shape: Vec<usize>,
    outputs: Vec<(String, String, TrigPoly)>,
    build: impl Fn(Vec<Name>, Vec<(String, Expr)>) -> Program,
) -> Kernel {
    let presented: Vec<(String, String, Expr)> =
        outputs.into_iter().map(|(n, l, p)| (n, l, distribute_fractions(&present(&p)))).collect();
    let entries = presented
        .iter()
        .filter(|(_, _, e)| !matches!(e, Expr::Num(_)))
        .map(|(n, l, e)| Entry::new(n.clone(), l.clone(), e.clone()))
        .collect();
    let inputs = args.iter().flat_map(|a| a.elements.iter().copied()).collect();
    let program = build(inputs, presented.into_iter().map(|(n, _, e)| (n, e)).collect());
    Kernel { name: name.into(), summary, args, shape, entries, printed_by: String::new(), program, flags: 0 }
}

/// The program of consecutive 4x4 transforms (16 row-major outputs each) in which each rotation may take one
/// column as the cross product of the other two (`n = s x a`, `s = a x n`, `a = n x s`: the columns of a rotation
/// are a right-handed orthonormal frame), whichever costs the fewest operations: a column computed by its own
/// closed form can cost far more than the six products of a cross product (the PUMA's `s` column).
fn transforms_program(inputs: Vec<Name>, outputs: Vec<(String, Expr)>) -> Program {
    let cost = |p: &Program| p.op_count().operations();
    let mut chosen = outputs.clone();
    let mut best = Program::build(inputs.clone(), chosen.clone());
    for frame in 0..outputs.len() / 16 {
        let entry = |i: usize, j: usize| outputs[16 * frame + 4 * i + j].1.clone();
        for column in 0..3 {
            let (u, v) = ((column + 1) % 3, (column + 2) % 3);
            let mut trial = chosen.clone();
            for i in 0..3 {
                let (y, z) = ((i + 1) % 3, (i + 2) % 3);
                let cross =
                    Expr::sub(Expr::mul(vec![entry(y, u), entry(z, v)]), Expr::mul(vec![entry(z, u), entry(y, v)]));
                trial[16 * frame + 4 * i + column].1 = cross;
            }
            let program = Program::build(inputs.clone(), trial.clone());
            if cost(&program) < cost(&best) {
                (chosen, best) = (trial, program);
            }
        }
    }
    best
}

/// The 16 entries of a 4x4 transform, row-major, named `n_x .. p_z` (and `r4c1 .. r4c4` for the last row).
fn matrix_outputs(t: &Transform, prefix: &str, latex_prefix: &str) -> Vec<(String, String, TrigPoly)> {
    let cols = ["n", "s", "a", "p"];
    let axes = ["x", "y", "z"];
    let mut out = Vec::with_capacity(16);
    for i in 0..4 {
        for (j, col) in cols.iter().enumerate() {
            let (n, l) = match axes.get(i) {
                Some(axis) => (format!("{prefix}{col}_{axis}"), format!("{latex_prefix}{col}_{axis}")),
                None => (format!("{prefix}r4c{}", j + 1), format!("{latex_prefix}r_{{4{}}}", j + 1)),
            };
            out.push((n, l, t.entry(i, j)));
        }
    }
    out
}

/// What a kinematic kernel returns, from an FK: its summary, shape, outputs `(name, LaTeX name, value)`, the
/// command that prints them, and whether they are 4x4 transforms (whose rotations may take a column as a cross
/// product, [`transforms_program`]).
struct KinematicOutputs {
    summary: String,
    shape: Vec<usize>,
    outputs: Vec<(String, String, TrigPoly)>,
    printed_by: String,
    transforms: bool,
}

fn fk_outputs(robot: &Robot, fk: &Fk) -> KinematicOutputs {
    let n = robot.dof();
    KinematicOutputs {
        summary: format!(
            "Forward kinematics: the tool pose `0T{n}` as a row-major 4x4 matrix `[[n s a p]; [0 0 0 1]]` (base and \
             tool transforms included)."
        ),
        shape: vec![4, 4],
        outputs: matrix_outputs(&fk.tool, "", ""),
        printed_by: format!("kingen fk {}", robot_argument(robot)),
        transforms: true,
    }
}

fn fk_all_outputs(robot: &Robot, fk: &Fk) -> KinematicOutputs {
    let n = robot.dof();
    let mut outputs = Vec::with_capacity(16 * n);
    for (k, t) in fk.frames.iter().enumerate() {
        outputs.extend(matrix_outputs(t, &format!("T{}.", k + 1), &format!("{{}}^{{0}}T_{{{}}}: ", k + 1)));
    }
    KinematicOutputs {
        summary: format!(
            "Every link frame: element `k` is `0T(k+1)`, the pose of frame `k + 1` (`0T1 .. 0T{n}`, base transform \
             included, tool not), each a row-major 4x4 matrix."
        ),
        shape: vec![n, 4, 4],
        outputs,
        printed_by: format!("kingen fk {} --frame K", robot_argument(robot)),
        transforms: true,
    }
}

fn jacobian_outputs(robot: &Robot, fk: &Fk) -> KinematicOutputs {
    let n = robot.dof();
    let columns = jacobian(fk, JacobianFrame::Base).columns;
    let sep = if n > 9 { "," } else { "" };
    let mut outputs = Vec::with_capacity(6 * n);
    for row in 0..6 {
        for (col, c) in columns.iter().enumerate() {
            let (r, k) = (row + 1, col + 1);
            outputs.push((format!("J{r}{sep}{k}"), format!("J_{{{r}{sep}{k}}}"), c[row].clone()));
        }
    }
    KinematicOutputs {
        summary: format!(
            "The geometric Jacobian, 6 x {n}: rows `[v; omega]`, the linear velocity of the tool origin and the \
             angular velocity, in the base frame; column `i` is `[z x (p - o); z]` for a revolute joint, `[z; 0]` \
             for a prismatic one."
        ),
        shape: vec![6, n],
        outputs,
        printed_by: format!("kingen jacobian {}", robot_argument(robot)),
        transforms: false,
    }
}

fn fk_kernel(d: &Derived<'_>) -> Result<Kernel, KernelFailure> {
    kinematic_kernel(d, "fk", fk_outputs)
}

fn fk_all_kernel(d: &Derived<'_>) -> Result<Kernel, KernelFailure> {
    kinematic_kernel(d, "fk_all", fk_all_outputs)
}

fn jacobian_kernel(d: &Derived<'_>) -> Result<Kernel, KernelFailure> {
    kinematic_kernel(d, "jacobian", jacobian_outputs)
}

/// The closed forms a kinematic kernel is presented and compiled from are derived under this budget (the largest
/// built-in FK has 25 terms in one polynomial, a random 9-joint chain's Jacobian 1,018 and 89,825 term products;
/// a 24-joint snake's FK about 75,000 terms). Reaching the limit costs about 20 ms.
const CLOSED_FORM: crate::sym::budget::Budget = crate::sym::budget::Budget { max_terms: 5_000, max_work: 2_000_000 };

/// What a recorded kernel's documentation adds to its summary.
const RECORDED: &str = " Generated from the product of the link transforms, each frame's entries computed in turn: \
                        the closed forms are too large to expand.";

/// The FK with every frame's entries bound to temporaries as it is composed, and the recorder holding them.
fn recorded_fk(robot: &Robot) -> Result<(crate::dynamics::Recorder, Fk), DeriveError> {
    let mut recorder = crate::dynamics::Recorder::default();
    let fk = crate::kinematics::forward_kinematics_bound(robot, &mut |t| Transform {
        r: t.r.map(|row| recorder.bind3(row)),
        p: recorder.bind3(t.p),
    })?;
    Ok((recorder, fk))
}

/// A kinematic kernel from the closed forms when they stay within [`CLOSED_FORM`]; else from the recorded
/// product of the link transforms ([`crate::kinematics::forward_kinematics_bound`]: each frame's entries bound to
/// temporaries as it is composed), whose cost grows linearly with the joints. Both compute the same exact
/// values; the recorded kernel's documentation has no closed forms.
fn kinematic_kernel(
    d: &Derived<'_>,
    name: &str,
    of: fn(&Robot, &Fk) -> KinematicOutputs,
) -> Result<Kernel, KernelFailure> {
    let args = || vec![KernelArg::joints("q", "q", d.robot.dof())];
    let closed = |fk: &Fk| {
        let o = of(d.robot, fk);
        let build = if o.transforms { transforms_program } else { Program::build };
        let k = kernel_with_program(args(), name, o.summary, o.shape, o.outputs, build);
        Kernel { printed_by: o.printed_by, ..k }
    };
    closed_or_recorded(d, closed, |_, fk| {
        let o = of(d.robot, fk);
        let outputs = o.outputs.into_iter().map(|(n, _, p)| (n, p)).collect();
        (name.to_string(), format!("{}{RECORDED}", o.summary), args(), o.shape, outputs)
    })
}

/// What a recorded kernel is: its name, summary, arguments, shape and outputs in terms of the recorder's
/// temporaries.
type RecordedOutputs = (String, String, Vec<KernelArg>, Vec<usize>, Vec<(String, TrigPoly)>);

/// `closed` on the closed-form FK when it (and what `closed` derives from it) stays within [`CLOSED_FORM`];
/// else the straight-line program of `recorded`'s outputs over the recorded FK ([`recorded_fk`]). A closed-form
/// FK past the budget is remembered, so the next kernel goes straight to the recorded one.
fn closed_or_recorded(
    d: &Derived<'_>,
    closed: impl FnOnce(&Fk) -> Kernel,
    recorded: impl FnOnce(&mut crate::dynamics::Recorder, &Fk) -> RecordedOutputs,
) -> Result<Kernel, KernelFailure> {
    if !d.fk_too_large.get() {
        match crate::sym::budget::within(CLOSED_FORM, || d.fk().map(closed)) {
            Ok(kernel) => return kernel.map_err(Into::into),
            Err(_) => d.fk_too_large.set(d.fk.get().is_none()),
        }
    }
    let (mut recorder, fk) = recorded_fk(d.robot)?;
    let (name, summary, args, shape, outputs) = recorded(&mut recorder, &fk);
    let program = recorder.program(args.iter().flat_map(|a| a.elements.clone()).collect(), &outputs);
    Ok(program_kernel(&name, summary, args, shape, program))
}

/// The argument arrays `q`, `qd`, `qdd` (the first `count`).
fn rate_args(dof: usize, count: usize) -> Vec<KernelArg> {
    [("q", "q"), ("qd", "qd"), ("qdd", "qdd")]
        .iter()
        .take(count)
        .map(|(name, prefix)| KernelArg::joints(name, prefix, dof))
        .collect()
}

/// How the command line names this arm: a built-in robot by its name, anything else (a robot file, a URDF, a
/// macro's table) as `ROBOT`.
fn robot_argument(robot: &Robot) -> String {
    match crate::robot::builtin(&robot.name) {
        Some(b) if b == *robot => robot.name.clone(),
        _ => "ROBOT".into(),
    }
}

/// A kernel from the Newton–Euler program of one quantity: the program is the recursive algorithm with its shared
/// temporaries, or, where every entry's closed form is short enough to present and the presented forms cost fewer
/// operations (the PUMA's `M`: 116 mul + 92 add against 195 + 91), the program of those forms; both are exact and
/// equal. The documentation shows the expanded closed forms that are short enough to read, and only those are
/// expanded and presented (see [`SHOWN_TERMS`]).
fn dynamics_kernel(
    d: &Derived<'_>,
    quantity: Quantity,
    name: &str,
    summary: String,
    args: Vec<KernelArg>,
) -> Result<Kernel, KernelFailure> {
    let robot = d.robot;
    inertial(robot).map_err(DeriveError::new)?;
    let n = robot.dof();
    let ne = newton_euler(robot, &[quantity])?;
    // The program takes the joint values it uses; the kernel's inputs are the full argument arrays.
    let inputs: Vec<Name> = args.iter().flat_map(|a| a.elements.iter().copied()).collect();
    let mut program = ne.program();
    program.inputs.clone_from(&inputs);
    // every output's closed form, presented, the Coulomb friction after it (`None` past the shown size)
    let forms: Vec<(String, Option<Expr>)> = ne
        .expand_within(SHOWN_TERMS)
        .into_iter()
        .enumerate()
        .map(|(k, (name, p))| {
            let form = p.map(|p| {
                let form = distribute_fractions(&present_by_rates(&p));
                // the Coulomb friction, a step in the rate's sign, written after the polynomial
                ne.coulomb_of(k).map_or(form.clone(), |c| Expr::add(vec![form, c.clone()]))
            });
            (name, form)
        })
        .collect();
    if let Some(all) = forms.iter().map(|(n, f)| f.clone().map(|f| (n.clone(), f))).collect::<Option<Vec<_>>>() {
        let presented = Program::build(inputs, all);
        let cost = |p: &Program| {
            let c = p.op_count();
            (c.trig, c.arithmetic() + c.negs + c.other)
        };
        if cost(&presented) < cost(&program) {
            program = presented;
        }
    }
    let entries = forms
        .into_iter()
        .enumerate()
        .filter(|(k, (_, f))| ne.coulomb_of(*k).is_some() || f.as_ref().is_none_or(|f| !matches!(f, Expr::Num(_))))
        .map(|(k, (name, f))| {
            let latex = crate::dynamics::Entry::nth(quantity, k, n).latex(n);
            match f {
                Some(f) => Entry::new(name, latex, f),
                None => Entry::abandoned(name, latex),
            }
        })
        .collect();
    let shape = if quantity == Quantity::Mass { vec![n, n] } else { vec![n] };
    let printed_by = format!("kingen dynamics {} --what {}", robot_argument(robot), quantity.word());
    Ok(Kernel { name: name.into(), summary, args, shape, entries, printed_by, program, flags: 0 })
}

fn mass_matrix_kernel(d: &Derived<'_>) -> Result<Kernel, KernelFailure> {
    let n = d.robot.dof();
    let summary = format!(
        "The joint-space mass matrix `M(q)`, {n} x {n}, symmetric: `tau = M(q) qdd + C(q, qd) qd + G(q)`; column `j` \
         is the Newton–Euler torque of `qdd = e_j` at rest without gravity."
    );
    dynamics_kernel(d, Quantity::Mass, "mass_matrix", summary, rate_args(d.robot.dof(), 1))
}

fn friction_kernel(d: &Derived<'_>) -> Result<Kernel, KernelFailure> {
    let summary =
        "The drives' friction torques `F(qd)`: viscous `G^2 B qd` plus Coulomb `|G| Tc+` when `qd > 0`, `|G| \
                   Tc-` when `qd < 0` (the Robotics Toolbox's conventions), branch-free."
            .to_string();
    dynamics_kernel(d, Quantity::Friction, "friction", summary, vec![KernelArg::joints("qd", "qd", d.robot.dof())])
}

fn gravity_kernel(d: &Derived<'_>) -> Result<Kernel, KernelFailure> {
    let summary = "The gravity torques `G(q)`: the joint torques that hold the arm at rest.".to_string();
    dynamics_kernel(d, Quantity::Gravity, "gravity", summary, rate_args(d.robot.dof(), 1))
}

fn coriolis_kernel(d: &Derived<'_>) -> Result<Kernel, KernelFailure> {
    let summary = "The Coriolis and centrifugal torques, the vector `C(q, qd) qd` (Newton–Euler with `qdd = 0` and no \
                   gravity)."
        .to_string();
    dynamics_kernel(d, Quantity::Coriolis, "coriolis", summary, rate_args(d.robot.dof(), 2))
}

fn inverse_dynamics_kernel(d: &Derived<'_>) -> Result<Kernel, KernelFailure> {
    let summary = "Inverse dynamics: the joint torques `tau = M(q) qdd + C(q, qd) qd + G(q)`, by the recursive \
                   Newton–Euler algorithm unrolled into straight-line code."
        .to_string();
    dynamics_kernel(d, Quantity::Torque, "inverse_dynamics", summary, rate_args(d.robot.dof(), 3))
}

/// `Jdot qd = d/dt (J qd)` at constant `qd`: `sum_k d(J qd)/dq_k qd_k`, exactly, from the Jacobian's closed form.
fn jacobian_dot_qd_kernel(d: &Derived<'_>) -> Result<Kernel, KernelFailure> {
    let n = d.robot.dof();
    let rates: Vec<TrigPoly> = (1..=n).map(|i| TrigPoly::sym(crate::dynamics::qd(i))).collect();
    let names = ["vx", "vy", "vz", "wx", "wy", "wz"];
    // the twist J qd, row by row
    let velocity = |fk: &Fk| -> Vec<TrigPoly> {
        let columns = jacobian(fk, JacobianFrame::Base).columns;
        (0..6)
            .map(|row| columns.iter().zip(&rates).fold(TrigPoly::zero(), |acc, (c, r)| &acc + &(&c[row] * r)))
            .collect()
    };
    let summary = "The velocity product `Jdot(q, qd) qd` of the geometric Jacobian (base frame, tool origin): the \
                   acceleration of the tool `[a; alpha] = J qdd + Jdot qd` at `qdd = 0`, what operational-space and \
                   task-space controllers subtract."
        .to_string();
    let closed = |fk: &Fk| {
        let outputs = velocity(fk)
            .iter()
            .zip(names)
            .map(|(v, name)| {
                let dot = (1..=n).fold(TrigPoly::zero(), |acc, k| &acc + &(&v.diff(Name::joint(k)) * &rates[k - 1]));
                (format!("Jdot_qd_{name}"), format!("(\\dot J \\dot q)_{{{name}}}"), dot)
            })
            .collect();
        kernel_over(rate_args(n, 2), "jacobian_dot_qd", summary.clone(), vec![6], outputs)
    };
    closed_or_recorded(d, closed, |recorder, fk| {
        let along: Vec<(Name, TrigPoly)> = (1..=n).map(|k| (Name::joint(k), rates[k - 1].clone())).collect();
        let dots = recorder.time_derivatives(&velocity(fk), &along);
        let outputs = names.iter().zip(dots).map(|(name, p)| (format!("Jdot_qd_{name}"), p)).collect();
        ("jacobian_dot_qd".into(), format!("{summary}{RECORDED}"), rate_args(n, 2), vec![6], outputs)
    })
}

/// The arguments `q`, `qd` and the torques `tau` of the forward dynamics.
fn forward_args(dof: usize) -> Vec<KernelArg> {
    let mut args = rate_args(dof, 2);
    args.push(KernelArg::joints("tau", "tau", dof));
    args
}

/// A kernel that is a straight-line program alone (too large to document by closed forms): its inputs are the
/// argument arrays.
fn program_kernel(
    name: &str,
    summary: String,
    args: Vec<KernelArg>,
    shape: Vec<usize>,
    mut program: Program,
) -> Kernel {
    program.inputs = args.iter().flat_map(|a| a.elements.iter().copied()).collect();
    Kernel {
        name: name.into(),
        summary,
        args,
        shape,
        entries: Vec::new(),
        printed_by: String::new(),
        program,
        flags: 0,
    }
}

/// The derivatives of a [`Program::with_derivatives`] program as the array `[part][i][j]` (`d out_i / d x_(part n + j)`):
/// it has the `n` values, then for each value its derivatives by the `parts * n` variables.
fn derivative_array(mut program: Program, n: usize, parts: usize) -> Program {
    let outputs = (0..parts)
        .flat_map(|part| (0..n).flat_map(move |i| (0..n).map(move |j| n + i * parts * n + part * n + j)))
        .map(|k| program.outputs[k].clone())
        .collect();
    program.outputs = outputs;
    program.drop_unused();
    program
}

fn forward_dynamics_kernel(d: &Derived<'_>) -> Result<Kernel, KernelFailure> {
    let robot = d.robot;
    invertible_mass(robot).map_err(DeriveError::new)?;
    let n = robot.dof();
    let program = crate::dynamics::forward_dynamics_program(robot)?;
    let summary = "Forward dynamics: the joint accelerations `qdd = M(q)^-1 (tau - C(q, qd) qd - G(q))`, by the \
                   composite-rigid-body `M`, the Newton–Euler `C qd + G` and an unrolled `L D L^T` solve (no square \
                   root; every pivot is an effective inertia, positive for a physical arm)."
        .to_string();
    Ok(program_kernel("forward_dynamics", summary, forward_args(n), vec![n], program))
}

fn mass_matrix_inverse_kernel(d: &Derived<'_>) -> Result<Kernel, KernelFailure> {
    let robot = d.robot;
    invertible_mass(robot).map_err(DeriveError::new)?;
    let n = robot.dof();
    let program = crate::dynamics::mass_matrix_inverse_program(robot)?;
    let summary = format!(
        "The inverse of the joint-space mass matrix, `M(q)^-1`, {n} x {n}, symmetric: the unrolled `L D L^T` of \
         `forward_dynamics` solved for each column of the identity (no general solver at run time)."
    );
    Ok(program_kernel("mass_matrix_inverse", summary, rate_args(n, 1), vec![n, n], program))
}

fn forward_dynamics_derivatives_kernel(d: &Derived<'_>) -> Result<Kernel, KernelFailure> {
    let robot = d.robot;
    invertible_mass(robot).map_err(DeriveError::new)?;
    let n = robot.dof();
    let program = derivative_array(crate::dynamics::forward_dynamics_derivatives_program(robot)?, n, 3);
    let summary = "The derivatives of the forward dynamics: `[0][i][j] = d qdd_i / d q_j`, `[1][i][j] = d qdd_i / d \
                   qd_j`, `[2][i][j] = d qdd_i / d tau_j` (that is `M^-1`), by forward mode over the \
                   forward-dynamics program: exact, for linearising a simulation step."
        .to_string();
    Ok(program_kernel("forward_dynamics_derivatives", summary, forward_args(n), vec![3, n, n], program))
}

fn regressor_kernel(d: &Derived<'_>) -> Result<Kernel, KernelFailure> {
    let n = d.robot.dof();
    let regressor = crate::dynamics::regressor(d.robot)?;
    let columns = regressor.parameters().len();
    let summary = format!(
        "The regressor `Y(q, qd, qdd)`, {n} x {columns}: `tau = Y pi` with `pi` the standard inertial parameters \
         `XX XY XZ YY YZ ZZ MX MY MZ M` of each body in turn (inertia about the body frame's origin, first moment, \
         mass), by one standard-parameter Newton–Euler pass per column."
    );
    Ok(program_kernel("regressor", summary, rate_args(n, 3), vec![n, columns], regressor.program(None)))
}

fn base_regressor_kernel(d: &Derived<'_>) -> Result<Kernel, KernelFailure> {
    let n = d.robot.dof();
    let id = crate::identify::identify(d.robot).map_err(DeriveError::new)?;
    let columns = id.base.columns();
    let names: Vec<&str> = id.base.base.iter().map(|b| b.name.as_str()).collect();
    let summary = format!(
        "The base regressor `Y_b(q, qd, qdd)`, {n} x {}: `tau = Y_b pi_b` over the base parameters, column by \
         column {} (`kingen identify {}` prints what each combines).",
        columns.len(),
        names.join(", "),
        robot_argument(d.robot)
    );
    let program = id.regressor.program(Some(&columns));
    Ok(program_kernel("base_regressor", summary, rate_args(n, 3), vec![n, columns.len()], program))
}

fn inverse_dynamics_derivatives_kernel(d: &Derived<'_>) -> Result<Kernel, KernelFailure> {
    let robot = d.robot;
    inertial(robot).map_err(DeriveError::new)?;
    let n = robot.dof();
    let program = derivative_array(crate::dynamics::inverse_dynamics_derivatives_program(robot)?, n, 2);
    let summary = "The derivatives of the inverse dynamics: `[0][i][j] = d tau_i / d q_j`, `[1][i][j] = d tau_i / \
                   d qd_j` (`d tau / d qdd` is the mass matrix), by forward mode over the Newton–Euler program: exact, \
                   for linearising a model-predictive controller."
        .to_string();
    Ok(program_kernel("inverse_dynamics_derivatives", summary, rate_args(n, 3), vec![2, n, n], program))
}

/// Closed-form IK: the pose as a 4x4 matrix (its last row unused), every branch's joint values, then one validity
/// flag per branch.
fn ik_kernel(d: &Derived<'_>) -> Result<Kernel, KernelFailure> {
    let robot = d.robot;
    ik_applies(robot, d.ik_free).map_err(DeriveError::new)?;
    let ik = crate::ik::derive_free(robot, d.ik_free)?;
    let pose = crate::ik::pose_names();
    // pose_names is r11..r33 then px py pz; the argument is the row-major 4x4 matrix.
    let mut elements = Vec::with_capacity(16);
    for i in 0..4 {
        for j in 0..4 {
            elements.push(match (i, j) {
                (3, _) => Name::raw(&format!("r4{}", j + 1)),
                (_, 3) => pose[9 + i],
                _ => pose[3 * i + j],
            });
        }
    }
    let mut program = ik.program.clone();
    let (valid, values): (Vec<_>, Vec<_>) = program.outputs.into_iter().partition(|o| o.name.starts_with("valid"));
    program.outputs = values.into_iter().chain(valid).collect();
    program.inputs = elements.clone();
    let mut args = vec![KernelArg { name: "pose".into(), shape: vec![4, 4], elements }];
    let free = match ik.free {
        Some(q) => {
            program.inputs.push(q);
            args.push(KernelArg { name: q.to_string(), shape: Vec::new(), elements: vec![q] });
            format!(
                " The free joint `{q}` is held at the value given (the second argument) and copied to its place \
                 in every branch."
            )
        }
        None => String::new(),
    };
    let (b, n) = (ik.branches, ik.dof);
    let signs: Vec<String> = ik.signs.iter().map(|s| format!("`{s}`")).collect();
    let summary = format!(
        "Closed-form inverse kinematics ({}): every branch at the pose `pose` (a row-major 4x4 matrix whose last \
         row is not read); returns the joint values of the {b} branches, `[[q1 .. q{n}]; {b}]`, and whether each \
         reaches the pose. Branch `b` takes the binary digits of `b` as the signs {} (digit 0 is `+1`), the first \
         the most significant. Unreachable poses give `false` and finite values.{free}\n\n```text\n{}```",
        ik.class_note,
        signs.join(", "),
        super::ik_derivation::text(&ik)
    );
    Ok(Kernel {
        name: "ik".into(),
        summary,
        args,
        shape: vec![b, n],
        entries: Vec::new(),
        printed_by: String::new(),
        program,
        flags: b,
    })
}

/// Pushes fractional factors into the sums they multiply, `1/20000*(8636*c2 + 406*c23) -> 0.4318*c2 + 0.0203*c23`
/// (exact): factoring pulls the content of a sum out, which with decimal geometry gives a tiny common fraction
/// in front of large integers; this gives back the arm's own numbers.
#[must_use]
pub fn distribute_fractions(e: &Expr) -> Expr {
    let map = |x: &Expr| distribute_fractions(x);
    match e {
        Expr::Mul(fs) => {
            let fs: Vec<Expr> = fs.iter().map(map).collect();
            match fs.first() {
                Some(Expr::Num(c))
                    if !c.is_integer() && fs[1..].iter().any(|f| matches!(f, Expr::Add(_)) && has_integer(f)) =>
                {
                    scale(&Expr::mul(fs[1..].to_vec()), c)
                }
                _ => Expr::mul(fs),
            }
        }
        Expr::Add(xs) => Expr::add(xs.iter().map(map).collect()),
        Expr::Call(g, xs) => Expr::Call(*g, xs.iter().map(map).collect()),
        Expr::Neg(x) => Expr::neg(map(x)),
        Expr::Pow(x, k) => Expr::pow(map(x), *k),
        Expr::Div(a, b) => Expr::div(map(a), map(b)),
        leaf => leaf.clone(),
    }
}

/// True when an integer coefficient other than 1 occurs in `e` (what a pulled-out fraction leaves behind).
fn has_integer(e: &Expr) -> bool {
    let mut found = false;
    e.visit(&mut |x| found |= matches!(x, Expr::Num(q) if q.is_integer() && !q.is_one()));
    found
}

/// `c * e`, with `c` multiplied into a leading number or pushed into the first sum of a product.
fn scale(e: &Expr, c: &Q) -> Expr {
    match e {
        Expr::Num(k) => Expr::Num(k.clone() * c.clone()),
        Expr::Add(ts) => Expr::add(ts.iter().map(|t| scale(t, c)).collect()),
        Expr::Neg(x) => Expr::neg(scale(x, c)),
        Expr::Mul(fs) => {
            let mut fs = fs.clone();
            if let Some(Expr::Num(k)) = fs.first() {
                let k = k.clone() * c.clone();
                fs[0] = Expr::Num(k);
                return distribute_fractions(&Expr::mul(fs));
            }
            match fs.iter().position(|f| matches!(f, Expr::Add(_))) {
                Some(i) => {
                    fs[i] = scale(&fs[i], c);
                    Expr::mul(fs)
                }
                None => Expr::mul([vec![Expr::Num(c.clone())], fs].concat()),
            }
        }
        other => Expr::mul(vec![Expr::Num(c.clone()), other.clone()]),
    }
}

/// The closed forms of every kernel as LaTeX: one `aligned` block per function, for lecture notes.
#[must_use]
pub fn latex(robot: &Robot, kernels: &[Kernel]) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "% {}: closed forms generated by kingen", robot.name);
    for k in kernels {
        let c = k.program.op_count();
        let _ = writeln!(out, "% {}: {c}", k.name);
        let shown: Vec<(&Entry, &Expr)> = k.entries.iter().filter_map(|e| Some((e, e.expr.as_ref()?))).collect();
        out.push_str("\\begin{aligned}\n");
        for (i, (e, expr)) in shown.iter().enumerate() {
            let end = if i + 1 < shown.len() { " \\\\" } else { "" };
            let _ = writeln!(out, "  {} &= {}{end}", e.latex, crate::sym::latex_in_decimals(expr));
        }
        out.push_str("\\end{aligned}\n");
        for e in k.entries.iter().filter(|e| e.expr.is_none()) {
            let _ = if k.printed_by.is_empty() {
                writeln!(out, "% {}: too long to show ({})", e.name, e.size_text())
            } else {
                writeln!(
                    out,
                    "% {}: too long to show ({}); `{} --format latex` prints it",
                    e.name,
                    e.size_text(),
                    k.printed_by
                )
            };
        }
    }
    out
}

/// The robot with the parameters in `values` replaced by their values (numbers or expressions), everywhere:
/// the table, the fixed transforms, gravity and the inertial data. The parameters left are those
/// [`Robot::parameters`] still lists; generated code takes them at run time.
#[must_use]
pub fn bind(robot: &Robot, values: &[(Name, Expr)]) -> Robot {
    let f = |n: Name| values.iter().find(|(m, _)| *m == n).map(|(_, v)| v.clone());
    let s = |e: &Expr| e.substitute(&f);
    let inertial = |i: &Inertial| Inertial {
        mass: s(&i.mass),
        com: std::array::from_fn(|k| s(&i.com[k])),
        inertia: std::array::from_fn(|k| s(&i.inertia[k])),
    };
    let joint = |j: &Joint| Joint {
        kind: j.kind,
        a: s(&j.a),
        alpha: s(&j.alpha),
        d: s(&j.d),
        theta: s(&j.theta),
        offset: s(&j.offset),
        inertial: j.inertial.as_ref().map(inertial),
    };
    let matrix =
        |m: &Option<[[Expr; 4]; 4]>| m.as_ref().map(|m| std::array::from_fn(|i| std::array::from_fn(|k| s(&m[i][k]))));
    Robot {
        name: robot.name.clone(),
        description: robot.description.clone(),
        convention: robot.convention,
        joints: robot.joints.iter().map(joint).collect(),
        chain: robot
            .chain
            .as_ref()
            .map(|c| c.iter().map(|e| Elementary { amount: s(&e.amount), ..e.clone() }).collect()),
        gravity: std::array::from_fn(|k| s(&robot.gravity[k])),
        base: matrix(&robot.base),
        tool: matrix(&robot.tool),
        chain_inertial: robot.chain_inertial.iter().map(|b| b.as_ref().map(inertial)).collect(),
        drives: robot
            .drives
            .iter()
            .map(|d| {
                d.as_ref().map(|d| Drive {
                    motor_inertia: s(&d.motor_inertia),
                    gear_ratio: s(&d.gear_ratio),
                    viscous: s(&d.viscous),
                    coulomb: [s(&d.coulomb[0]), s(&d.coulomb[1])],
                })
            })
            .collect(),
        joint_labels: robot.joint_labels.clone(),
        notes: robot.notes.clone(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::robot::builtin;

    #[test]
    fn a_failed_derivation_names_the_row_and_field_it_is_about() {
        let arm = |rows: &str| crate::robot::parse_robot(&format!("name = \"arm\"\n{rows}"), "arm.toml").unwrap();
        let twist =
            arm("[[joint]]\ntype = \"revolute\"\na = \"0.5\"\n[[joint]]\ntype = \"revolute\"\nalpha = \"1/l\"\n");
        let e = kernels(&twist, &["fk"]).unwrap_err();
        assert_eq!(e.at(), Some(&RowField { joint: 2, field: "alpha".into() }), "{e}");
        assert!(e.to_string().starts_with("arm: joint 2, alpha: "), "{e}");
        // ik's forward kinematics fails there too, and says where
        let e = crate::ik::derive(&twist).unwrap_err();
        assert!(
            matches!(&e, crate::ik::IkError::Kinematics { error, .. } if error.at.as_ref().is_some_and(|a| a.joint == 2)),
            "{e}"
        );
        let com = arm("[[joint]]\ntype = \"revolute\"\nmass = \"1\"\ncom = [\"0\", \"1/m\", \"0\"]\n");
        let e = kernels(&com, &["mass_matrix"]).unwrap_err();
        assert_eq!(e.at(), Some(&RowField { joint: 1, field: "com[2]".into() }), "{e}");
        // ik's own errors name the robot once: a spherical wrist after three skew axes
        let rows = [("0.15", "0.4", "0.3"), ("0.45", "1.2", "0"), ("0.25", "-0.6", "0.05"), ("0", "-pi/2", "0.35")];
        let mut table: String = rows
            .iter()
            .map(|(a, alpha, d)| {
                format!("[[joint]]\ntype = \"revolute\"\na = \"{a}\"\nalpha = \"{alpha}\"\nd = \"{d}\"\n")
            })
            .collect();
        table.push_str("[[joint]]\ntype = \"revolute\"\nalpha = \"pi/2\"\n[[joint]]\ntype = \"revolute\"\n");
        let e = kernels(&arm(&table), &["ik"]).unwrap_err();
        assert!(e.to_string().starts_with("arm: the wrist centre"), "{e}");
    }

    #[test]
    fn fractions_are_pushed_into_sums_exactly() {
        let p = |s: &str| crate::sym::parse(s).unwrap();
        let num = |a, b| Expr::Num(Q::new(a, b));
        let e = Expr::add(vec![
            Expr::mul(vec![num(1, 20000), p("c1"), p("8636*c2 + 406*c23")]),
            Expr::neg(Expr::mul(vec![num(3, 2), p("a + b")])),
            Expr::mul(vec![num(1, 2), p("2*a + b")]),
        ]);
        let d = distribute_fractions(&e);
        assert_eq!(d.to_trig().unwrap(), e.to_trig().unwrap());
        assert_eq!(crate::sym::text_in_decimals(&d), "c1*(0.4318*c2 + 0.0203*c23) - 1.5*(a + b) + a + 0.5*b");
    }

    #[test]
    fn binding_leaves_only_the_unbound_parameters() {
        let r = builtin("puma560").unwrap();
        let bound = bind(&r, &[(Name::new("a2").unwrap(), Expr::Num(Q::new(2159, 5000)))]);
        let left: Vec<String> = bound.parameters().iter().map(ToString::to_string).collect();
        assert_eq!(left, ["a3", "d2", "d4", "d6"]);
    }

    #[test]
    fn the_table_names_every_function_once_and_says_why_one_does_not_apply() {
        let mut names: Vec<&str> = FUNCTIONS.iter().map(|f| f.name).collect();
        names.sort_unstable();
        names.dedup();
        assert_eq!(names.len(), FUNCTIONS.len());
        let r = builtin("planar2r").unwrap();
        assert!(kernels(&r, &["mass_matrix"]).unwrap_err().to_string().contains("no inertial data"));
        assert_eq!(kernels(&r, &["ik"]).unwrap()[0].flags, 2);
        assert_eq!(available_for(&r), ["fk", "fk_all", "jacobian", "jacobian_dot_qd", "ik"]);
        assert!(kernels(&r, &["fkk"]).unwrap_err().to_string().contains("unknown function `fkk`"));
    }

    #[test]
    fn the_documentation_shows_exactly_the_short_closed_forms_and_sizes_the_others() {
        let r = builtin("puma560-dyn").unwrap();
        let ks = kernels(&r, &["mass_matrix", "coriolis", "inverse_dynamics"]).unwrap();
        let quantities = [Quantity::Mass, Quantity::Coriolis, Quantity::Torque];
        let (mut shown, mut hidden) = (0, 0);
        for (k, q) in ks.iter().zip(quantities) {
            let ne = newton_euler(&r, &[q]).unwrap();
            let full: Vec<_> =
                ne.expand().into_iter().enumerate().filter(|(_, (_, p))| p.as_constant().is_none()).collect();
            assert_eq!(k.entries.len(), full.len(), "{}", k.name);
            for (e, (at, (name, p))) in k.entries.iter().zip(&full) {
                assert_eq!(&e.name, name);
                let presented = distribute_fractions(&present_by_rates(p));
                // the drives' Coulomb friction is written after the polynomial
                let presented = ne.coulomb_of(*at).map_or(presented.clone(), |c| Expr::add(vec![presented, c.clone()]));
                let long = crate::sym::text_in_decimals(&presented).chars().count() > SHOWN_CHARS;
                match &e.expr {
                    Some(x) => {
                        assert!(!long, "{name} is longer than {SHOWN_CHARS} characters and shown");
                        assert_eq!(x, &presented, "{name}");
                        shown += 1;
                    }
                    None => {
                        assert!(long, "{name} is short and left out ({})", e.size_text());
                        hidden += 1;
                    }
                }
                if e.ops.is_some() {
                    assert_eq!(e.ops, Some(crate::sym::OpCount::of(&presented).arithmetic()), "{name}");
                }
            }
        }
        // M11 (725 characters), C1 .. C5 and tau1 .. tau5 are summarised; the rest of M, C6, tau6 shown
        assert_eq!((shown, hidden), (29 + 1 + 1, 1 + 5 + 5));
        assert_eq!(ks[0].printed_by, "kingen dynamics puma560-dyn --what mass");
        let listing = latex(&r, &ks[..1]);
        assert!(listing.contains("  M_{22} &= "), "{listing}");
        let m11 = format!(
            "% M11: too long to show ({}); `kingen dynamics puma560-dyn --what mass --format latex`",
            ks[0].entries[0].size_text()
        );
        assert!(listing.contains(&m11) && !listing.contains("M_{11} &="), "{listing}");
        assert_eq!(thousands(1_234_567), "1,234,567");
        assert_eq!(thousands(999), "999");
    }

    #[test]
    fn the_puma_mass_matrix_kernel_is_lagranges_m_exactly_in_at_most_250_operations() {
        let r = builtin("puma560-dyn").unwrap();
        let k = &kernels(&r, &["mass_matrix"]).unwrap()[0];
        let c = k.program.op_count();
        assert!(c.muls + c.adds <= 250, "{} mul + {} add", c.muls, c.adds);
        let eom = crate::dynamics::lagrange(&r).unwrap();
        let mut inlined: Vec<Expr> = Vec::new();
        for l in &k.program.lets {
            let e = l.map_vars(&|i| inlined[i].clone());
            inlined.push(e);
        }
        for (at, o) in k.program.outputs.iter().enumerate() {
            let e = o.expr.map_vars(&|i| inlined[i].clone());
            assert_eq!(e.to_trig().unwrap(), eom.mass[at / 6][at % 6], "{}", o.name);
        }
    }

    #[test]
    fn kernels_evaluate_to_the_numeric_path() {
        let r = builtin("rrp").unwrap();
        let ks = kernels(&r, &["jacobian", "fk"]).unwrap();
        assert_eq!(ks.iter().map(|k| k.name.as_str()).collect::<Vec<_>>(), ["fk", "jacobian"]);
        let values = |n: Name| match n.as_str() {
            "L1" => Some(0.7),
            "L2" => Some(0.4),
            "L3" => Some(0.2),
            "q1" => Some(0.3),
            "q2" => Some(-1.2),
            "q3" => Some(0.25),
            _ => None,
        };
        let num = r.numeric(&values).unwrap();
        let q = [0.3, -1.2, 0.25];
        let t = crate::numeric::fk(&num, &q);
        let fk = ks[0].program.eval(&values).unwrap();
        for (k, v) in fk.iter().enumerate() {
            assert!((v - t[(k / 4, k % 4)]).abs() < 1e-12, "fk[{k}]");
        }
        let j = crate::numeric::jacobian(&num, &q, crate::numeric::JacobianFrame::Base);
        let jac = ks[1].program.eval(&values).unwrap();
        for (k, v) in jac.iter().enumerate() {
            assert!((v - j[(k / 3, k % 3)]).abs() < 1e-12, "J[{k}]");
        }
    }
}
