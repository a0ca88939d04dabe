//! The maps of `GET /api/maps`: the repository's `maps/*.toml`, embedded in the binary,
//! or the TOML files of a folder (`rcpso serve --maps DIR`).

use std::path::Path;
use std::sync::Arc;

use anyhow::Context as _;

/// The repository's TOML maps, by name (file stem).
const BUNDLED: &[(&str, &str)] = &[
    ("paper", include_str!("../../../maps/paper.toml")),
    ("concave", include_str!("../../../maps/concave.toml")),
    ("merge", include_str!("../../../maps/merge.toml")),
    ("warehouse", include_str!("../../../maps/warehouse.toml")),
    ("l-room", include_str!("../../../maps/l-room.toml")),
    ("random-200", include_str!("../../../maps/random-200.toml")),
];

/// Named map texts, in listing order.
#[derive(Clone, Debug, Default)]
pub struct MapStore {
    maps: Arc<Vec<(String, String)>>,
}

impl MapStore {
    /// The repository's maps.
    pub fn bundled() -> Self {
        MapStore {
            maps: Arc::new(
                BUNDLED
                    .iter()
                    .map(|&(n, t)| (n.to_owned(), t.to_owned()))
                    .collect(),
            ),
        }
    }

    /// The `.toml` files of `dir`, by file stem, sorted by name.
    ///
    /// # Errors
    /// When the folder or one of its TOML files cannot be read.
    pub fn from_dir(dir: &Path) -> anyhow::Result<Self> {
        let mut maps = Vec::new();
        // tidy: allow(io) the server reads its --maps folder
        let entries = std::fs::read_dir(dir)
            .with_context(|| format!("cannot read the maps folder {}", dir.display()))?;
        for entry in entries {
            let path = entry?.path();
            if path.extension().is_some_and(|e| e == "toml")
                && let Some(stem) = path.file_stem().and_then(|s| s.to_str())
            {
                // tidy: allow(io) the server reads its --maps folder
                let text = std::fs::read_to_string(&path)
                    .with_context(|| format!("cannot read map file {}", path.display()))?;
                maps.push((stem.to_owned(), text));
            }
        }
        maps.sort();
        Ok(MapStore {
            maps: Arc::new(maps),
        })
    }

    /// The maps' names, in listing order.
    pub fn names(&self) -> Vec<&str> {
        self.maps.iter().map(|(n, _)| n.as_str()).collect()
    }

    /// The text of map `name`.
    pub fn get(&self, name: &str) -> Option<&str> {
        self.maps
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, t)| t.as_str())
    }
}
