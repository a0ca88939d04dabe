//! One module per subcommand.

pub(crate) mod check;
pub(crate) mod generate;
pub(crate) mod maklink;
pub(crate) mod plan;
pub(crate) mod scen;
pub(crate) mod serve;

use std::path::Path;

use anyhow::Context as _;

use crate::{Failure, bad_input};

/// Refuses an `output` file that is one of the `inputs` (after following links and
/// `..`): `--svg maps/paper.toml` would destroy the map. An output that does not exist yet
/// is fine.
pub(crate) fn refuse_overwriting_inputs(output: &Path, inputs: &[&Path]) -> Result<(), Failure> {
    let Ok(out) = std::fs::canonicalize(output) else {
        return Ok(());
    };
    match inputs
        .iter()
        .find(|input| std::fs::canonicalize(input).is_ok_and(|i| i == out))
    {
        Some(input) => Err(bad_input(anyhow::anyhow!(
            "refusing to write {} over the input file {}: choose another output file",
            output.display(),
            input.display()
        ))),
        None => Ok(()),
    }
}

/// A global search over its budget, in words: where (the map, or a scenario's line), what stopped, and the flag to
/// change it (ten times the budget, as a next step: how much more a search needs is not
/// known until it ends).
pub(crate) fn search_budget(
    at: &dyn std::fmt::Display,
    e: &dyn std::fmt::Display,
    budget: u64,
) -> anyhow::Error {
    anyhow::anyhow!(
        "{at}: {e}; to search further, raise the budget with --max-work (e.g. --max-work {})",
        budget.saturating_mul(10)
    )
}

/// Writes `text` to `path`, and says on stderr what was written (`what`). A file that
/// cannot be written is an output failure (exit 3).
pub(crate) fn write_file(path: &Path, text: &str, what: &str) -> Result<(), Failure> {
    std::fs::write(path, text)
        .with_context(|| format!("cannot write {}", path.display()))
        .map_err(Failure::Output)?;
    eprintln!("rcpso: wrote {} ({what})", path.display());
    Ok(())
}
