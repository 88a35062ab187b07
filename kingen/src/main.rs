//! The `kingen` command: parses arguments and calls the library; nothing else lives here.

use clap::{Parser, Subcommand, ValueEnum};
use kingen::cli;
use std::process::ExitCode;

#[derive(Parser)]
#[command(name = "kingen", version, about = "Closed-form robot kinematics and dynamics from a DH table")]
struct Args {
    #[command(subcommand)]
    command: Command,
}

#[derive(Clone, Copy, ValueEnum)]
enum Format {
    Text,
    Latex,
    Rust,
    Json,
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
        /// Joint rates, comma-separated (default zero; robots with inertial data).
        #[arg(long, allow_hyphen_values = true)]
        qd: Option<String>,
        /// Joint accelerations, comma-separated (default zero; robots with inertial data).
        #[arg(long, allow_hyphen_values = true)]
        qdd: Option<String>,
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
    },
}

#[derive(Clone, Copy, ValueEnum)]
enum Method {
    Lagrange,
    NewtonEuler,
}

fn main() -> ExitCode {
    let args = Args::parse();
    let result = match args.command {
        Command::Robots => cli::robots(),
        Command::Fk { robot, format, frame } => cli::fk(&robot, cli_format(format), frame),
        Command::Eval { robot, q, set, qd, qdd } => cli::eval(&robot, &q, set.as_deref(), qd.as_deref(), qdd.as_deref()),
        Command::Dynamics { robot, method, format, what, stats, symbolic_inertia } => {
            let method = match method {
                Method::Lagrange => cli::Method::Lagrange,
                Method::NewtonEuler => cli::Method::NewtonEuler,
            };
            let run = if symbolic_inertia { cli::dynamics_symbolic_inertia } else { cli::dynamics };
            run(&robot, method, cli_format(format), what.as_deref(), stats)
        }
    };
    match result {
        Ok(out) => {
            print!("{out}");
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("kingen: error: {e}");
            ExitCode::from(2)
        }
    }
}

fn cli_format(f: Format) -> cli::Format {
    match f {
        Format::Text => cli::Format::Text,
        Format::Latex => cli::Format::Latex,
        Format::Rust => cli::Format::Rust,
        Format::Json => cli::Format::Json,
    }
}
