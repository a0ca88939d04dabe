//! One module per subcommand.

pub(crate) mod check;
pub(crate) mod generate;
pub(crate) mod maklink;
pub(crate) mod plan;

use std::path::Path;

use anyhow::Context as _;
use rcpso_plan::geometry::map::{LoadedMap, MapOptions};
use rcpso_plan::geometry::{Decomposition, Map};

use crate::{Failure, bad_input};

/// Reads, parses and validates a map file; prints its repair notes on stderr.
pub(crate) fn load_map(path: &Path) -> Result<Map, Failure> {
    let text = std::fs::read_to_string(path)
        .with_context(|| format!("cannot read map file {}", path.display()))
        .map_err(bad_input)?;
    let LoadedMap { map, notes } =
        Map::from_toml_str(&text, &path.display().to_string(), &MapOptions::default())
            .map_err(bad_input)?;
    for note in notes {
        eprintln!("rcpso: {note}");
    }
    Ok(map)
}

/// The MAKLINK decomposition. An invalid pinned link is the map's fault; a vertex the
/// rule cannot resolve is ours.
pub(crate) fn decompose(map: &Map, path: &Path) -> Result<Decomposition, Failure> {
    use rcpso_plan::geometry::maklink::MaklinkError;
    rcpso_plan::geometry::maklink::maklink(map).map_err(|e| {
        let input_fault = matches!(e, MaklinkError::Pinned(_));
        let e = anyhow::Error::new(e).context(format!(
            "{}: cannot decompose the free space",
            path.display()
        ));
        if input_fault {
            bad_input(e)
        } else {
            Failure::Internal(e)
        }
    })
}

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

/// Writes `text` to `path`, and says on stderr what was written (`what`). A file that
/// cannot be written is an output failure (exit 3).
pub(crate) fn write_file(path: &Path, text: &str, what: &str) -> Result<(), Failure> {
    std::fs::write(path, text)
        .with_context(|| format!("cannot write {}", path.display()))
        .map_err(Failure::Output)?;
    eprintln!("rcpso: wrote {} ({what})", path.display());
    Ok(())
}
