//! One module per subcommand; each exposes `Args` (clap) and `run(args)`.

pub mod bench;
pub mod dem;
pub mod evaluate;
pub mod metrics;
pub mod plan;

/// Prints a loaded scenario's warnings (implausible but legal settings), one `warning:` line
/// each on stderr; the command continues.
pub fn print_warnings(scenario: &uav::scenario::Scenario) {
    for w in &scenario.warnings {
        eprintln!("warning: {w}");
    }
}
