//! One module per subcommand; each exposes `Args` (clap) and `run(args)`.

pub mod bench;
pub mod dem;
pub mod evaluate;
pub mod metrics;
pub mod plan;
