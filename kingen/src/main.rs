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
    },
    /// Rust source: the module `kingen_macros::robot!` would generate, formatted, as a file.
    Rust {
        /// A built-in robot name or a path to a robot file.
        robot: String,
        /// Functions to generate, comma-separated (default: every available one): fk,fk_all,jacobian
        #[arg(long)]
        what: Option<String>,
        /// Scalar type: f64 or f32.
        #[arg(long)]
        scalar: Option<String>,
        /// Sine and cosine: fast (kingen's, copied in), std or libm.
        #[arg(long)]
        trig: Option<String>,
        /// Generate code for no_std (math through libm).
        #[arg(long)]
        no_std: bool,
        /// Values of symbolic parameters (a2=0.4318,d4=0.4318); the others become run-time `Params`.
        #[arg(long)]
        set: Option<String>,
        /// Write the module to FILE instead of printing it.
        #[arg(short, long, value_name = "FILE")]
        output: Option<String>,
    },
}

fn main() -> ExitCode {
    let args = Args::parse();
    let result = match args.command {
        Command::Robots => cli::robots(),
        Command::Fk { robot, format, frame } => cli::fk(&robot, cli_format(format), frame),
        Command::Eval { robot, q, set } => cli::eval(&robot, &q, set.as_deref()),
        Command::Rust { robot, what, scalar, trig, no_std, set, output } => cli::rust(
            &robot,
            &cli::RustArgs {
                what: what.as_deref(),
                scalar: scalar.as_deref(),
                trig: trig.as_deref(),
                no_std,
                set: set.as_deref(),
                output: output.as_deref(),
            },
        ),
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
