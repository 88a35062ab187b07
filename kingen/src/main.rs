//! The `kingen` command: parses arguments and calls the library; nothing else lives here.

use clap::{Parser, Subcommand, ValueEnum};
use kingen::cli;
use kingen::emit::module::{Scalar, Trig};
use std::process::ExitCode;

#[derive(Parser)]
#[command(name = "kingen", version, about = "Closed-form robot kinematics and dynamics from a DH table")]
struct Args {
    #[command(subcommand)]
    command: Command,
    /// How large a derivation may grow, as a multiple of the default (50,000 terms in one polynomial, 2*10^9
    /// term products); past it kingen stops with a message instead of exhausting the machine.
    #[arg(long, global = true, default_value_t = 1.0)]
    budget: f64,
    /// A URDF's tip link: the chain runs from the root link to it (default: where the moving joints end).
    #[arg(long, global = true, value_name = "LINK")]
    tip: Option<String>,
    /// Keep decimal angles as written (by default 1.5707963 is read as pi/2, and a note says so).
    #[arg(long, global = true)]
    angles_as_written: bool,
    /// Leave the joints' motors and friction out of the dynamics: the rigid-body model.
    #[arg(long, global = true)]
    rigid: bool,
}

/// What every code generator is asked: the robot, the functions, the values bound, the joint `ik` holds.
#[derive(clap::Args)]
struct Generate {
    /// A built-in robot name or a path to a robot file.
    robot: String,
    /// Functions to generate, comma-separated (default: every available one): fk,fk_all,jacobian
    #[arg(long)]
    what: Option<String>,
    /// Values of symbolic parameters (a2=0.4318,d4=0.4318); the others become run-time parameters of the
    /// generated functions.
    #[arg(long)]
    set: Option<String>,
    /// A seven-joint arm's joint that `ik` holds at a value given at run time (`ik(pose, q7)`): q7.
    #[arg(long)]
    free: Option<String>,
}

impl Generate {
    /// The arguments shared by the C, Python and MATLAB emitters.
    fn emit_args<'a>(&'a self, output: Option<&'a str>, prefix: Option<&'a str>) -> kingen::cli_emit::EmitArgs<'a> {
        kingen::cli_emit::EmitArgs {
            what: self.what.as_deref(),
            set: self.set.as_deref(),
            free: self.free.as_deref(),
            output,
            prefix,
            ..kingen::cli_emit::EmitArgs::default()
        }
    }
}

/// The Rust code's options that `kingen rust` and `kingen rotation --format rust` share.
#[derive(clap::Args)]
struct RustCode {
    /// The scalar type.
    #[arg(long, value_enum, default_value = "f64")]
    scalar: Scalar,
    /// Where sine, cosine and arctangent come from.
    #[arg(long, value_enum, default_value = "fast")]
    trig: Trig,
    /// Generate code for no_std (math through libm).
    #[arg(long)]
    no_std: bool,
}

/// Where C takes sine, cosine and arctangent from (it has no libm choice: `<math.h>` is `std`).
#[derive(Clone, Copy, ValueEnum)]
enum CTrig {
    /// kingen's branch-free sincos and atan2, copied into the header.
    Fast,
    /// <math.h>'s sin, cos and atan2.
    Std,
}

#[derive(Clone, Copy, ValueEnum)]
enum Format {
    Text,
    Latex,
    Rust,
    Json,
    /// A SymPy script of the closed forms (fk, jacobian, dynamics).
    Sympy,
    /// The generated C functions (fk, jacobian, ik, dynamics), as `kingen c`.
    C,
    /// The generated MATLAB/Octave functions (fk, jacobian, ik, dynamics), as `kingen matlab`.
    Matlab,
}

#[derive(Subcommand)]
enum Command {
    /// List the built-in robots.
    Robots,
    /// Forward kinematics: the closed form of 0Tn (or of frame I).
    Fk {
        /// A built-in robot name or a path to a robot file.
        robot: String,
        #[arg(long, value_enum, default_value = "text")]
        format: Format,
        /// Print frame 0T_I instead of the tool frame (1-based).
        #[arg(long)]
        frame: Option<usize>,
    },
    /// Evaluate the derived closed forms at a configuration; prints JSON.
    Eval {
        /// A built-in robot name or a path to a robot file.
        robot: String,
        /// Joint values, comma-separated.
        #[arg(long, allow_hyphen_values = true)]
        q: String,
        /// Values of symbolic parameters: a2=0.43,d4=0.43
        #[arg(long)]
        set: Option<String>,
        /// Compute everything by the numeric reference path (nalgebra) instead of the closed forms.
        #[arg(long)]
        numeric: bool,
        /// Joint rates, comma-separated (default zero; robots with inertial data).
        #[arg(long, allow_hyphen_values = true)]
        qd: Option<String>,
        /// Joint accelerations, comma-separated (default zero; robots with inertial data).
        #[arg(long, allow_hyphen_values = true)]
        qdd: Option<String>,
        /// Joint torques, comma-separated: adds the accelerations `qdd` they give (forward dynamics).
        #[arg(long, allow_hyphen_values = true, conflicts_with = "qdd")]
        tau: Option<String>,
    },
    /// The geometric Jacobian J11 .. J6n (rows vx vy vz wx wy wz), or the inverse of its square part.
    Jacobian {
        /// A built-in robot name or a path to a robot file.
        robot: String,
        #[arg(long, value_enum, default_value = "text")]
        format: Format,
        /// The frame the Jacobian is expressed in.
        #[arg(long, value_enum, default_value = "base")]
        frame: JacobianFrame,
        /// Print the closed-form inverse (adj / det) of the square part instead.
        #[arg(long)]
        inverse: bool,
    },
    /// The Jacobian's determinant, factored, and the singular configurations.
    Singularities {
        /// A built-in robot name or a path to a robot file.
        robot: String,
        #[arg(long, value_enum, default_value = "text")]
        format: Format,
    },
    /// Static forces: the joint torques tau = J^T F that hold a wrench F at the tool.
    Statics {
        /// A built-in robot name or a path to a robot file.
        robot: String,
        #[arg(long, value_enum, default_value = "text")]
        format: Format,
        /// The frame the wrench is given in.
        #[arg(long, value_enum, default_value = "base")]
        frame: JacobianFrame,
    },
    /// A rotation convention: its matrix, derived, and the formulas back with their singular cases.
    Rotation {
        /// rpy, fixed-xyz .. euler-zyz, axis-angle, quaternion, rx ry rz (see --list).
        name: Option<String>,
        /// List the names.
        #[arg(long)]
        list: bool,
        #[arg(long, value_enum, default_value = "text")]
        format: Format,
        // with --format rust: the code's scalar type, trig and no_std
        #[command(flatten)]
        code: RustCode,
        /// With --format rust: write the module to FILE instead of printing it.
        #[arg(short, long, value_name = "FILE")]
        output: Option<String>,
    },
    /// Decide whether two expressions (scalars or matrices [[..],[..]]) are equal: exit 0 equal, 1 not, 2 bad input.
    Check {
        /// The first expression, e.g. "fixed_xyz(g, b, a)". Matrices: [[..],[..]], Rx Ry Rz Tx Ty Tz Trans,
        /// fixed_xyz .. euler_zyz (angles in the order applied), rpy, rodrigues, quat, inv, transpose, ^T.
        #[arg(allow_hyphen_values = true)]
        first: String,
        /// The second expression, e.g. "euler_zyx(a, b, g)".
        #[arg(allow_hyphen_values = true)]
        second: String,
    },
    /// Lecture notes: a standalone LaTeX document deriving the kinematics step by step, with a picture.
    Notes {
        /// A built-in robot name or a path to a robot file.
        robot: String,
        /// Write the document to this file instead of printing it.
        #[arg(short, long)]
        output: Option<String>,
        /// Values of symbolic lengths for the picture (unset ones are drawn as 1): a2=0.43,d4=0.43
        #[arg(long)]
        set: Option<String>,
        /// The configuration drawn, comma-separated (default: all zero, prismatic joints 1).
        #[arg(long, allow_hyphen_values = true)]
        q: Option<String>,
        /// Draw the picture with TikZ (needs the pgf package) instead of pdfTeX's \pdfliteral.
        #[arg(long)]
        tikz: bool,
        /// Leave the picture out.
        #[arg(long)]
        no_figure: bool,
    },
    /// Draw the arm at a configuration with its DH frames: SVG, or TikZ when the output file ends in .tex.
    Draw {
        /// A built-in robot name or a path to a robot file.
        robot: String,
        /// Joint values, comma-separated (default: all zero, prismatic joints 1).
        #[arg(long, allow_hyphen_values = true)]
        q: Option<String>,
        /// Values of symbolic lengths (unset ones are drawn as 1): a2=0.43,d4=0.43
        #[arg(long)]
        set: Option<String>,
        /// iso (default), front, side, top, or AZIMUTH,ELEVATION in degrees.
        #[arg(long, allow_hyphen_values = true)]
        view: Option<String>,
        /// Write the picture to this file (.svg, or .tex for TikZ) instead of printing the SVG.
        #[arg(short, long)]
        output: Option<String>,
    },
    /// Inverse kinematics: the closed-form derivation, or with --pose every branch as JSON.
    Ik {
        /// A built-in robot name or a path to a robot file.
        robot: String,
        #[arg(long, value_enum, default_value = "text")]
        format: Format,
        /// The pose: the top 12 entries of the 4x4, row-major (r11,r12,r13,px,r21,...,pz).
        #[arg(long, allow_hyphen_values = true)]
        pose: Option<String>,
        /// Values of symbolic parameters: a2=0.43,d4=0.43
        #[arg(long)]
        set: Option<String>,
        /// A seven-joint arm's joint to hold fixed: `q7` (the derivation with it as a parameter) or `q7=0.3`
        /// (its value, for --pose).
        #[arg(long, allow_hyphen_values = true)]
        free: Option<String>,
    },
    /// Equations of motion tau = M(q) qdd + C(q, qd) qd + G(q), by Lagrange or Newton-Euler.
    Dynamics {
        /// A built-in robot name or a path to a robot file (with inertial data).
        robot: String,
        /// lagrange: closed forms in textbook form; newton-euler: one straight-line program.
        #[arg(long, value_enum, default_value = "lagrange")]
        method: Method,
        #[arg(long, value_enum, default_value = "text")]
        format: Format,
        /// Which terms, comma-separated: mass,coriolis,gravity,torque (default: mass,coriolis,gravity for
        /// lagrange, torque for newton-euler).
        #[arg(long)]
        what: Option<String>,
        /// Print the operation count of the program (mul, add, trig).
        #[arg(long)]
        stats: bool,
        /// Make every inertial parameter a symbol (m1, rx1 ry1 rz1, Ixx1 Iyy1 Izz1 Ixy1 Iyz1 Ixz1, ...).
        #[arg(long)]
        symbolic_inertia: bool,
        /// Print every closed form, however large (by default one of more than 400 terms is reported by its size).
        #[arg(long)]
        full: bool,
    },
    /// Rust source: the module `kingen_macros::robot!` would generate, formatted, as a file.
    Rust {
        #[command(flatten)]
        generate: Generate,
        #[command(flatten)]
        code: RustCode,
        /// Also generate batch variants over L configurations at once (fk_batch::<L>, fk_many, ...).
        #[arg(long)]
        batch: bool,
        /// Write a * b + c as mul_add(a, b, c): fused where the target has FMA (e.g. -C target-cpu=native) and
        /// std is there, the same value to the bit as without it elsewhere.
        #[arg(long)]
        fma: bool,
        /// Write the module to FILE instead of printing it.
        #[arg(short, long, value_name = "FILE")]
        output: Option<String>,
    },
    /// C source: the generated functions as a header-only C99 file of `static inline` functions.
    C {
        #[command(flatten)]
        generate: Generate,
        /// The prefix of every name (default: the robot's name).
        #[arg(long)]
        prefix: Option<String>,
        /// Compute in float instead of double.
        #[arg(long)]
        float: bool,
        /// Where sine, cosine and arctangent come from.
        #[arg(long, value_enum, default_value = "fast")]
        trig: CTrig,
        /// Write the header to FILE instead of printing it.
        #[arg(short, long, value_name = "FILE")]
        output: Option<String>,
    },
    /// Python source: the generated functions over NumPy arrays, batched over leading axes.
    Python {
        #[command(flatten)]
        generate: Generate,
        /// Write the module to FILE instead of printing it.
        #[arg(short, long, value_name = "FILE")]
        output: Option<String>,
    },
    /// MATLAB/Octave source: one function file per generated function, element-wise so that it takes batches.
    Matlab {
        #[command(flatten)]
        generate: Generate,
        /// The prefix of every function name (default: the robot's name): PREFIX_fk.m, ...
        #[arg(long)]
        prefix: Option<String>,
        /// Write the function files into DIR (created if missing) instead of printing them.
        #[arg(short, long, value_name = "DIR")]
        output: Option<String>,
    },
    /// The DH table found from the joint axes (of a chain, or of a table in the other convention), with the
    /// base and tool transforms that complete it; checked to give the same forward kinematics.
    Dh {
        /// A built-in robot name or a path to a robot file.
        robot: String,
        /// The DH convention of the table found.
        #[arg(long, value_enum, default_value = "standard")]
        convention: DhConvention,
        /// Also write the table as a robot file.
        #[arg(short, long, value_name = "FILE")]
        output: Option<String>,
        #[arg(long, value_enum, default_value = "text")]
        format: Format,
    },
    /// The base inertial parameters (the combinations the torques determine), or their least-squares estimate
    /// from measured torques.
    Identify {
        /// A built-in robot name or a path to a robot file.
        robot: String,
        #[arg(long, value_enum, default_value = "text")]
        format: Format,
        /// A CSV of samples, header q1..qn,qd1..qdn,qdd1..qddn,tau1..taun: estimate the base parameters.
        #[arg(long, value_name = "FILE")]
        data: Option<String>,
        /// With --data: also write a robot file whose dynamics is the identified model.
        #[arg(short, long, value_name = "FILE")]
        output: Option<String>,
        /// Propose a Fourier-series trajectory that lowers the condition number of the stacked base regressor.
        #[arg(long)]
        excite: bool,
        /// Print the regressor's closed forms instead: `base` (Y_b, the default) or `full` (Y over every parameter).
        #[arg(long, value_enum, num_args = 0..=1, default_missing_value = "base", value_name = "WHICH")]
        regressor: Option<RegressorWhich>,
        /// With --data: weighted least squares, each joint's rows divided by its residual deviation (Gautier).
        #[arg(long)]
        weighted: bool,
    },
}

#[derive(Clone, Copy, ValueEnum)]
enum RegressorWhich {
    Base,
    Full,
}

#[derive(Clone, Copy, ValueEnum)]
enum DhConvention {
    Standard,
    Modified,
}

#[derive(Clone, Copy, ValueEnum)]
enum Method {
    Lagrange,
    NewtonEuler,
}

#[derive(Clone, Copy, ValueEnum)]
enum JacobianFrame {
    Base,
    Tool,
}

fn main() -> ExitCode {
    let args = Args::parse();
    cli::set_load_options(kingen::robot::LoadOptions {
        tip: args.tip,
        angles_as_written: args.angles_as_written,
        rigid: args.rigid,
    });
    let budget = kingen::sym::budget::Budget::scaled(args.budget);
    let result = match kingen::sym::budget::within(budget, || run(args.command)) {
        Ok(r) => r,
        Err(e) => Err(format!(
            "{e}. The closed forms of this robot are too large to derive this way; try fewer symbolic parameters \
             (--set), `kingen dynamics --method newton-euler`, the generated kernels (`kingen rust ROBOT --what \
             fk,fk_all,jacobian` needs no closed form), the numeric path (`kingen eval --numeric`, `kingen ik \
             --pose`), or a larger budget (--budget 4: four times the default)"
        )),
    };
    for note in cli::take_notes() {
        eprintln!("note: {note}");
    }
    match result {
        Ok((out, code)) => {
            // a reader that stops early (`kingen fk puma560 | head -1`) is not an error of ours
            use std::io::Write;
            match std::io::stdout().lock().write_all(out.as_bytes()) {
                Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => {
                    eprintln!("kingen: error: writing the output: {e}");
                    ExitCode::from(2)
                }
                _ => ExitCode::from(code),
            }
        }
        Err(e) => {
            eprintln!("kingen: error: {e}");
            ExitCode::from(2)
        }
    }
}

/// Runs one command: what to print and the exit status (0, or 1 for `kingen check` of unequal expressions).
fn run(command: Command) -> Result<(String, u8), String> {
    let result = match command {
        Command::Robots => cli::robots(),
        Command::Fk { robot, format, frame } => fk(&robot, format, frame),
        Command::Eval { robot, q, set, numeric, qd, qdd, tau } => {
            eval(&robot, &q, set.as_deref(), numeric, [qd.as_deref(), qdd.as_deref(), tau.as_deref()])
        }
        Command::Dynamics { robot, method, format, what, stats, symbolic_inertia, full } => {
            dynamics(&robot, method, format, what.as_deref(), stats, cli::DynamicsOptions { symbolic_inertia, full })
        }
        Command::Jacobian { robot, format, frame, inverse } => jacobian(&robot, format, jacobian_frame(frame), inverse),
        Command::Singularities { robot, format } => cli::singularities(&robot, cli_format(format)?),
        Command::Statics { robot, format, frame } => cli::statics(&robot, cli_format(format)?, jacobian_frame(frame)),
        Command::Rotation {
            name: Some(name),
            list: false,
            format: Format::Rust,
            code: RustCode { scalar, trig, no_std },
            output,
        } => cli::rotation_rust(
            &name,
            &cli::RustArgs { scalar, trig, no_std, output: output.as_deref(), ..cli::RustArgs::default() },
        ),
        Command::Rotation { name, list, format, .. } => cli::rotation(name.as_deref(), list, cli_format(format)?),
        Command::Check { first, second } => {
            return cli::check(&first, &second)
                .map(|outcome| (outcome.text, if outcome.equal { 0 } else { 1 }))
                .map_err(|e| e.to_string())
        }
        Command::Ik { robot, format, pose, set, free } => {
            ik(&robot, format, pose.as_deref(), set.as_deref(), free.as_deref())
        }
        Command::Rust { generate, code: RustCode { scalar, trig, no_std }, batch, fma, output } => cli::rust(
            &generate.robot,
            &cli::RustArgs {
                what: generate.what.as_deref(),
                functions: None,
                scalar,
                trig,
                no_std,
                batch,
                fma,
                set: generate.set.as_deref(),
                free: generate.free.as_deref(),
                output: output.as_deref(),
            },
        ),
        Command::C { generate, prefix, float, trig, output } => kingen::cli_emit::c(
            &generate.robot,
            &kingen::cli_emit::EmitArgs {
                float,
                trig: match trig {
                    CTrig::Fast => Trig::Fast,
                    CTrig::Std => Trig::Std,
                },
                ..generate.emit_args(output.as_deref(), prefix.as_deref())
            },
        ),
        Command::Matlab { generate, prefix, output } => {
            kingen::cli_emit::matlab(&generate.robot, &generate.emit_args(output.as_deref(), prefix.as_deref()))
        }
        Command::Python { generate, output } => {
            kingen::cli_emit::python(&generate.robot, &generate.emit_args(output.as_deref(), None))
        }
        Command::Notes { robot, output, set, q, tikz, no_figure } => {
            cli::notes(&robot, output.as_deref(), set.as_deref(), q.as_deref(), tikz, no_figure)
        }
        Command::Draw { robot, q, set, view, output } => {
            cli::draw(&robot, q.as_deref(), set.as_deref(), view.as_deref(), output.as_deref())
        }
        Command::Dh { robot, convention, output, format } => {
            let convention = match convention {
                DhConvention::Standard => kingen::robot::Convention::Standard,
                DhConvention::Modified => kingen::robot::Convention::Modified,
            };
            cli::dh(&robot, convention, output.as_deref(), cli_format(format)?)
        }
        Command::Identify { robot, format, data, output, excite, regressor, weighted } => {
            let regressor = regressor.map(|r| match r {
                RegressorWhich::Base => kingen::identify::RegressorColumns::Base,
                RegressorWhich::Full => kingen::identify::RegressorColumns::Full,
            });
            let opts = kingen::identify::IdentifyOptions {
                format: cli_format(format)?,
                data: data.as_deref(),
                output: output.as_deref(),
                excite,
                regressor,
                weighted,
            };
            kingen::identify::identify_command(&robot, &opts)
        }
    };
    result.map(|out| (out, 0)).map_err(|e| e.to_string())
}

/// `kingen fk`: the closed form in one of the formats, or the generated function in another language.
fn fk(robot: &str, format: Format, frame: Option<usize>) -> cli::CliResult {
    match format {
        Format::Sympy => kingen::cli_emit::fk_sympy(robot, frame),
        Format::C | Format::Matlab => kingen::cli_emit::fk_in(robot, frame, language(format)),
        _ => cli::fk(robot, cli_format(format)?, frame),
    }
}

/// `kingen jacobian`, like [`fk`]; the inverse has no SymPy form.
fn jacobian(robot: &str, format: Format, frame: kingen::numeric::JacobianFrame, inverse: bool) -> cli::CliResult {
    match format {
        Format::Sympy if !inverse => kingen::cli_emit::jacobian_sympy(robot, frame),
        Format::C | Format::Matlab => kingen::cli_emit::jacobian_in(robot, frame, inverse, language(format)),
        _ => cli::jacobian(robot, cli_format(format)?, frame, inverse),
    }
}

/// `kingen ik`: the derivation, every branch at a `--pose`, or the generated function in another language.
fn ik(robot: &str, format: Format, pose: Option<&str>, set: Option<&str>, free: Option<&str>) -> cli::CliResult {
    match format {
        Format::C | Format::Matlab => kingen::cli_emit::ik_in(robot, pose, set, free, language(format)),
        _ => cli::ik_free(robot, cli_format(format)?, pose, set, free),
    }
}

/// `kingen dynamics`: the equations of motion, or the generated functions in another language (whose inertias
/// are numbers).
fn dynamics(
    robot: &str,
    method: Method,
    format: Format,
    what: Option<&str>,
    stats: bool,
    options: cli::DynamicsOptions,
) -> cli::CliResult {
    match format {
        Format::Sympy => kingen::cli_emit::dynamics_sympy(robot, what),
        Format::C | Format::Matlab if !options.symbolic_inertia => {
            kingen::cli_emit::dynamics_in(robot, what, language(format))
        }
        _ => {
            let method = match method {
                Method::Lagrange => cli::Method::Lagrange,
                Method::NewtonEuler => cli::Method::NewtonEuler,
            };
            cli::dynamics_with(robot, method, cli_format(format)?, what, stats, &options)
        }
    }
}

/// `kingen eval`: the closed forms at a configuration (`rates` are `--qd`, `--qdd`, `--tau`), the numeric path
/// with `--numeric`, the forward dynamics with `--tau`.
fn eval(robot: &str, q: &str, set: Option<&str>, numeric: bool, rates: [Option<&str>; 3]) -> cli::CliResult {
    let [qd, qdd, tau] = rates;
    match (tau, numeric) {
        (Some(tau), _) => cli::eval_forward(robot, q, set, qd, tau, numeric),
        (None, false) => cli::eval(robot, q, set, qd, qdd),
        (None, true) => cli::eval_numeric(robot, q, set, qd, qdd),
    }
}

fn cli_format(f: Format) -> Result<cli::Format, String> {
    Ok(match f {
        Format::Text => cli::Format::Text,
        Format::Latex => cli::Format::Latex,
        Format::Rust => cli::Format::Rust,
        Format::Json => cli::Format::Json,
        Format::Sympy => {
            return Err("--format sympy: available on `kingen fk`, `kingen jacobian` and `kingen dynamics`".into())
        }
        Format::C | Format::Matlab => {
            return Err("--format c and --format matlab: available on `kingen fk`, `kingen jacobian`, `kingen ik` \
                        and `kingen dynamics` (without --symbolic-inertia); `kingen c` and `kingen matlab` \
                        take every option"
                .into())
        }
    })
}

fn language(f: Format) -> kingen::cli_emit::Language {
    match f {
        Format::Matlab => kingen::cli_emit::Language::Matlab,
        _ => kingen::cli_emit::Language::C,
    }
}

fn jacobian_frame(f: JacobianFrame) -> kingen::numeric::JacobianFrame {
    match f {
        JacobianFrame::Base => kingen::numeric::JacobianFrame::Base,
        JacobianFrame::Tool => kingen::numeric::JacobianFrame::Tool,
    }
}
