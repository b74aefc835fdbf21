//! `firepath` — the command-line program. Thin: parses arguments, validates
//! them into a configuration and calls the libraries (ripgrep's shape).
//!
//! Every error ends the program with one clear line on stderr and exit code 2.

use std::process::ExitCode;

use clap::{Parser, Subcommand};

mod cmd;
mod limits;
mod signals;

/// Plan 3D flight paths for firefighting drones with multi-objective optimizers.
#[derive(Debug, Parser)]
#[command(name = "firepath", version, about, long_about = None)]
struct Cli {
    /// Raise (or lower) a resource limit, e.g. `--limit uavs=500`; repeatable. `firepath limits`
    /// lists them.
    #[arg(long = "limit", value_name = "NAME=N", global = true)]
    limits: Vec<String>,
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
    /// List the resource limits (sizes refused before any large allocation) and their values.
    Limits(limits::Args),
    /// Quality indicators (IGD, IGD+, GD, spacing, HV) of a front, as JSON.
    Metrics(cmd::metrics::Args),
    /// Plan a scenario's flight paths and write the results, mission files and figures.
    Plan(cmd::plan::Args),
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) if !e.use_stderr() => {
            // --help, --version: clap's own text on stdout.
            let _ = e.print();
            return ExitCode::SUCCESS;
        }
        Err(e) => {
            eprintln!("{}", usage_error_line(&e.render().to_string()));
            return ExitCode::from(2);
        }
    };
    // clap keeps only the occurrences after the subcommand when `--limit` is given on both
    // sides of it; every occurrence counts, in order, so they are collected from the raw
    // arguments (clap has already checked that each has a value).
    let specs = limit_specs(std::env::args_os());
    let result: anyhow::Result<()> =
        limits::Limits::from_specs(&specs).and_then(|limits| match cli.command {
            Command::Bench(args) => cmd::bench::run(args, &limits),
            Command::Dem(args) => cmd::dem::run(args, &limits),
            Command::Evaluate(args) => cmd::evaluate::run(args, &limits),
            Command::Limits(args) => limits::run(args, &limits),
            Command::Metrics(args) => cmd::metrics::run(args, &limits),
            Command::Plan(args) => cmd::plan::run(args, &limits),
        });
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {}", one_line(&e));
            ExitCode::from(2)
        }
    }
}

/// The error and its causes on one line, `outer: inner: …`, leaving out a cause whose text the
/// line already holds (a library error that prints its source would otherwise appear twice:
/// "UAV `uav1`: mopso: population size 1 …: mopso: population size 1 …").
fn one_line(e: &anyhow::Error) -> String {
    let mut line = String::new();
    for cause in e.chain() {
        let text = cause.to_string();
        if line.contains(&text) {
            continue;
        }
        if !line.is_empty() {
            line.push_str(": ");
        }
        line.push_str(&text);
    }
    line
}

/// clap's usage error (an `error:` line, tips, a usage block, a pointer to `--help`) as one
/// line, as every other firepath error: `error: unexpected argument '--sed' found (tip: a
/// similar argument exists: '--seed'; usage: firepath plan --seed <SEED> [SCENARIO]; for more
/// information, try '--help')`.
fn usage_error_line(rendered: &str) -> String {
    let mut lines = rendered.lines().map(str::trim).filter(|l| !l.is_empty());
    let first = lines
        .next()
        .unwrap_or("error: invalid command line")
        .to_string();
    if !first.starts_with("error:") {
        // A missing subcommand: clap prints the whole help text; say what is missing instead.
        let usage = rendered
            .lines()
            .find_map(|l| l.trim().strip_prefix("Usage:"))
            .unwrap_or(" firepath <COMMAND>")
            .trim();
        return format!(
            "error: a subcommand is required (usage: {usage}; for more information, try \
             '--help')"
        );
    }
    let rest: Vec<String> = lines
        .map(|l| match l.strip_prefix("Usage:") {
            Some(u) => format!("usage:{u}"),
            None => match l.strip_prefix("For more") {
                Some(m) => format!("for more{m}"),
                None => l.to_string(),
            },
        })
        .map(|l| l.trim_end_matches('.').to_string())
        .collect();
    if rest.is_empty() {
        first
    } else {
        format!("{first} ({})", rest.join("; "))
    }
}

/// The values of every `--limit V` and `--limit=V` in `args`, in order, up to a `--`.
fn limit_specs(args: impl IntoIterator<Item = std::ffi::OsString>) -> Vec<String> {
    let mut specs = Vec::new();
    let mut args = args.into_iter().map(|a| a.to_string_lossy().into_owned());
    while let Some(arg) = args.next() {
        if arg == "--" {
            break;
        } else if arg == "--limit" {
            specs.extend(args.next());
        } else if let Some(v) = arg.strip_prefix("--limit=") {
            specs.push(v.to_string());
        }
    }
    specs
}

#[cfg(test)]
mod tests {
    use super::{limit_specs, one_line};

    #[derive(Debug)]
    struct Inner;
    impl std::fmt::Display for Inner {
        fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
            f.write_str("population size 1 is too small")
        }
    }
    impl std::error::Error for Inner {}

    /// Prints its source in its own message, as some library errors do.
    #[derive(Debug)]
    struct Outer(Inner);
    impl std::fmt::Display for Outer {
        fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
            write!(f, "mopso: {}", self.0)
        }
    }
    impl std::error::Error for Outer {
        fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
            Some(&self.0)
        }
    }

    #[test]
    fn a_cause_already_in_the_line_is_not_repeated() {
        let e = anyhow::Error::new(Outer(Inner)).context("UAV `uav1`");
        assert_eq!(
            one_line(&e),
            "UAV `uav1`: mopso: population size 1 is too small"
        );
        let plain = anyhow::Error::new(Inner).context("reading x.csv");
        assert_eq!(
            one_line(&plain),
            "reading x.csv: population size 1 is too small"
        );
    }

    #[test]
    fn usage_errors_become_one_line() {
        let rendered = "error: unexpected argument '--sed' found\n\n  tip: a similar argument \
                        exists: '--seed'\n\nUsage: firepath plan --seed <SEED> [SCENARIO]\n\nFor \
                        more information, try '--help'.\n";
        assert_eq!(
            super::usage_error_line(rendered),
            "error: unexpected argument '--sed' found (tip: a similar argument exists: \
             '--seed'; usage: firepath plan --seed <SEED> [SCENARIO]; for more information, try \
             '--help')"
        );
        assert_eq!(super::usage_error_line("error: x\n"), "error: x");
    }

    #[test]
    fn every_limit_occurrence_counts_in_order() {
        let args = [
            "firepath",
            "--limit",
            "runs=5",
            "bench",
            "--limit=uavs=2",
            "--out",
            "x",
            "--limit",
            "runs=7",
            "--",
            "--limit",
            "threads=1",
        ];
        let specs = limit_specs(args.iter().map(std::ffi::OsString::from));
        assert_eq!(specs, ["runs=5", "uavs=2", "runs=7"]);
    }
}
