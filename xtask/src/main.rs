//! Project automation, in the style of rust-analyzer's xtask: `cargo xtask <command>`.
//!
//! `reproduce` arrives with the experiments issue.
use clap::Parser;

/// rcpso project tasks.
#[derive(Parser)]
#[command(name = "xtask", about = "rcpso project tasks (reproduce arrives with the experiments issue)")]
struct Args {
    /// The task to run.
    task: Option<String>,
}

fn main() -> anyhow::Result<()> {
    let args = Args::parse();
    match args.task.as_deref() {
        None => Ok(()),
        Some(other) => anyhow::bail!("unknown task {other:?}"),
    }
}
