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
}

fn main() -> ExitCode {
    let args = Args::parse();
    let result = match args.command {
        Command::Robots => cli::robots(),
        Command::Fk { robot, format, frame } => cli::fk(&robot, cli_format(format), frame),
        Command::Eval { robot, q, set } => cli::eval(&robot, &q, set.as_deref()),
        Command::Notes { robot, output, set, q, tikz, no_figure } => {
            cli::notes(&robot, output.as_deref(), set.as_deref(), q.as_deref(), tikz, no_figure)
        }
        Command::Draw { robot, q, set, view, output } => {
            cli::draw(&robot, q.as_deref(), set.as_deref(), view.as_deref(), output.as_deref())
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
