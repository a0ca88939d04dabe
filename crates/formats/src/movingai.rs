//! Moving AI grid maps (`.map`): `type octile`, `height H`, `width W`, `map`, then H
//! rows of W characters.
//!
//! `.`, `G` and `S` are passable; `@`, `O`, `T`, `W` and every other character is
//! blocked. Cell (x, y), x the column and y the row counted from the top as the file
//! lists them, is the unit square [x, x+1] × [y, y+1]: no axis is flipped, so the
//! file's first row is the row of smallest y.

use crate::Region;
use crate::grid::{Grid, GridError};

/// A parsed `.map` file: its cells and their blocked area as regions.
#[derive(Clone, Debug, PartialEq)]
pub struct GridMap {
    grid: Grid,
    terrain: Vec<char>,
    regions: Vec<Region>,
}

impl GridMap {
    /// The cells (`true` for blocked).
    pub fn grid(&self) -> &Grid {
        &self.grid
    }

    /// The character the file gives cell (x, y), if it is in the grid.
    pub fn terrain(&self, x: usize, y: usize) -> Option<char> {
        if x < self.grid.width() && y < self.grid.height() {
            self.terrain.get(y * self.grid.width() + x).copied()
        } else {
            None
        }
    }

    /// The blocked cells traced into regions, in cell units (see [`Grid`]).
    pub fn regions(&self) -> &[Region] {
        &self.regions
    }
}

/// Whether a Moving AI terrain character is passable.
pub fn is_passable(c: char) -> bool {
    matches!(c, '.' | 'G' | 'S')
}

/// Why a `.map` file was refused; lines count from 1.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum GridMapError {
    /// A header line is missing or is not what the format asks for.
    #[error("line {line}: expected {expected}, found {found:?}")]
    Header {
        /// The line.
        line: usize,
        /// What the format wants there.
        expected: &'static str,
        /// What is there (truncated).
        found: String,
    },
    /// A grid row has the wrong length.
    #[error("line {line} (row {row}): {found} cells, the header says width {width}")]
    RowLength {
        /// The line.
        line: usize,
        /// The row, from 0 at the top.
        row: usize,
        /// Its length in characters.
        found: usize,
        /// The header's width.
        width: usize,
    },
    /// The file ends before the last row.
    #[error("the file ends after {found} rows, the header says height {height}")]
    MissingRows {
        /// Rows given.
        found: usize,
        /// The header's height.
        height: usize,
    },
    /// Something other than blank lines follows the last row.
    #[error("line {line}: text after the {height} rows the header announces")]
    ExtraRows {
        /// The line.
        line: usize,
        /// The header's height.
        height: usize,
    },
    /// The traced polygons are invalid (cannot happen in cell units).
    #[error(transparent)]
    Grid(#[from] GridError),
}

fn truncated(s: &str) -> String {
    s.chars().take(40).collect()
}

/// Parses a `.map` file's text.
///
/// The header is `type octile`, then `height H` and `width W` (in either order), then
/// `map`; carriage returns before line ends are ignored, and so are blank lines after
/// the rows.
///
/// # Errors
/// A [`GridMapError`] naming the line and what is wrong.
///
/// # Complexity
/// O(length of the text).
pub fn parse_map(text: &str) -> Result<GridMap, GridMapError> {
    let mut lines = text
        .lines()
        .map(|l| l.strip_suffix('\r').unwrap_or(l))
        .enumerate()
        .map(|(i, l)| (i + 1, l));
    let mut next = |expected: &'static str| {
        lines.next().ok_or(GridMapError::Header {
            line: 0,
            expected,
            found: "the end of the file".into(),
        })
    };
    let (line, l) = next("`type octile`")?;
    let mut words = l.split_whitespace();
    if words.next() != Some("type") || words.next() != Some("octile") || words.next().is_some() {
        return Err(GridMapError::Header {
            line,
            expected: "`type octile`",
            found: truncated(l),
        });
    }
    let (mut height, mut width) = (None, None);
    for _ in 0..2 {
        let (line, l) = next("`height H` and `width W`")?;
        let mut words = l.split_whitespace();
        let value = match (words.next(), words.next(), words.next()) {
            (Some(key), Some(v), None) => v.parse::<usize>().ok().map(|v| (key, v)),
            _ => None,
        };
        match value {
            Some(("height", v)) if height.is_none() => height = Some(v),
            Some(("width", v)) if width.is_none() => width = Some(v),
            _ => {
                return Err(GridMapError::Header {
                    line,
                    expected: "`height H` and `width W` (non-negative integers, once each)",
                    found: truncated(l),
                });
            }
        }
    }
    let (Some(height), Some(width)) = (height, width) else {
        return Err(GridMapError::Header {
            line: 3,
            expected: "`height H` and `width W`",
            found: String::new(),
        });
    };
    let (line, l) = next("`map`")?;
    if l.trim() != "map" {
        return Err(GridMapError::Header {
            line,
            expected: "`map`",
            found: truncated(l),
        });
    }
    let mut terrain = Vec::new();
    let mut blocked = Vec::new();
    let mut rows = 0;
    for (line, l) in lines {
        if rows == height {
            if l.trim().is_empty() {
                continue;
            }
            return Err(GridMapError::ExtraRows { line, height });
        }
        let found = l.chars().count();
        if found != width {
            return Err(GridMapError::RowLength {
                line,
                row: rows,
                found,
                width,
            });
        }
        terrain.extend(l.chars());
        blocked.extend(l.chars().map(|c| !is_passable(c)));
        rows += 1;
    }
    if rows < height {
        return Err(GridMapError::MissingRows {
            found: rows,
            height,
        });
    }
    let grid = Grid::new(width, height, blocked)?;
    let regions = grid.trace()?;
    Ok(GridMap {
        grid,
        terrain,
        regions,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn small_map() {
        let m = parse_map("type octile\nheight 2\nwidth 3\nmap\n.@G\nTT.\n").unwrap();
        assert_eq!((m.grid().width(), m.grid().height()), (3, 2));
        assert!(m.grid().is_blocked(1, 0) && !m.grid().is_blocked(2, 0));
        assert_eq!(m.terrain(0, 1), Some('T'));
        assert_eq!(m.terrain(3, 0), None);
        // (1, 0) and (0, 1), (1, 1) touch along the edge x ∈ [1, 2], y = 1: one region.
        assert_eq!(m.regions().len(), 1);
        assert_eq!(m.regions()[0].area(), 3.0);
    }

    #[test]
    fn width_and_height_in_either_order_and_crlf() {
        let m = parse_map("type octile\r\nwidth 1\r\nheight 1\r\nmap\r\n@\r\n\r\n").unwrap();
        assert_eq!(m.regions().len(), 1);
    }

    #[test]
    fn refusals_name_the_line() {
        let cases = [
            ("", "end of the file"),
            ("type hex\n", "line 1"),
            ("type octile\nheight x\n", "line 2"),
            ("type octile\nheight 1\nheight 1\n", "line 3"),
            ("type octile\nheight 1\nwidth 2\nmop\n", "line 4"),
            (
                "type octile\nheight 2\nwidth 2\nmap\n..\n.\n",
                "line 6 (row 1): 1 cells",
            ),
            ("type octile\nheight 2\nwidth 2\nmap\n..\n", "after 1 rows"),
            (
                "type octile\nheight 1\nwidth 2\nmap\n..\n@@\n",
                "line 6: text after",
            ),
        ];
        for (text, want) in cases {
            let e = parse_map(text).unwrap_err().to_string();
            assert!(e.contains(want), "{text:?}: {e}");
        }
    }

    #[test]
    fn huge_header_does_not_allocate() {
        let e = parse_map("type octile\nheight 99999999999\nwidth 99999999999\nmap\n");
        assert!(matches!(
            e,
            Err(GridMapError::RowLength { .. } | GridMapError::MissingRows { .. })
        ));
    }
}
