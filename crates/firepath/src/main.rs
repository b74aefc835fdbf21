//! `firepath` — the command-line program. Thin: parses arguments, validates
//! them into a configuration and calls the libraries (ripgrep's shape).
//!
//! Every error ends the program with one clear line on stderr and exit code 2.

use std::process::ExitCode;

use clap::{Parser, Subcommand};

mod cmd;

/// Plan 3D flight paths for firefighting drones with multi-objective optimizers.
#[derive(Debug, Parser)]
#[command(name = "firepath", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Run a benchmark campaign (runs x problems x algorithms), resumable and shardable.
    Bench(cmd::bench::Args),
    /// Work with digital elevation models (`dem info FILE`).
    Dem(cmd::dem::Args),
    /// Evaluate decision vectors (one per CSV line) on a benchmark problem or a scenario.
    Evaluate(cmd::evaluate::Args),
    /// Quality indicators (IGD, IGD+, GD, spacing, HV) of a front, as JSON.
    Metrics(cmd::metrics::Args),
    /// Plan a scenario's flight paths and write the results, mission files and figures.
    Plan(cmd::plan::Args),
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            let code = if e.use_stderr() { 2 } else { 0 };
            let _ = e.print();
            return ExitCode::from(code);
        }
    };
    let result: anyhow::Result<()> = match cli.command {
        Command::Bench(args) => cmd::bench::run(args),
        Command::Dem(args) => cmd::dem::run(args),
        Command::Evaluate(args) => cmd::evaluate::run(args),
        Command::Metrics(args) => cmd::metrics::run(args),
        Command::Plan(args) => cmd::plan::run(args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::from(2)
        }
    }
}
