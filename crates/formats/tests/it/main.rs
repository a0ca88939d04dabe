//! Integration tests of rcpso-formats (one test binary for the crate): real files from
//! `shared/data/real/`, the example maps in `maps/`, property tests of the tracer and
//! mutated inputs for every parser.
#![allow(clippy::print_stderr)]

mod examples;
mod load;
mod mutated;
mod real;
mod trace;

use std::path::PathBuf;

/// The directory of real maps: `$RCPSO_REAL_DATA`, else `shared/data/real` beside the
/// clone (`../../../shared` from this crate: CI and `/work/main`), else one level
/// further up (a worktree in `/work/wt/NAME`). `None` (and a message) when absent.
pub fn real_dir() -> Option<PathBuf> {
    let manifest = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let candidates = std::env::var_os("RCPSO_REAL_DATA")
        .map(PathBuf::from)
        .into_iter()
        .chain([
            manifest.join("../../../shared/data/real"),
            manifest.join("../../../../shared/data/real"),
        ]);
    for dir in candidates {
        if dir.join("arena.map").is_file() {
            return Some(dir);
        }
    }
    eprintln!(
        "skipped: no shared/data/real beside the clone (set RCPSO_REAL_DATA to its directory)"
    );
    None
}

/// A file of the repository's `maps/` directory.
pub fn example(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../maps")
        .join(name)
}
