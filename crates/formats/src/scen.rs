//! Moving AI / Polyanya scenario files (`.scen`): `version 1`, then one query a line.
//!
//! A query line has nine fields separated by tabs (or, on a line without tabs, by
//! spaces): bucket, map name, map width, map height, start x, start y, goal x, goal y,
//! optimal length. Coordinates are read as numbers: cell indices on grid maps (a
//! planner takes the cell centre, x + 0.5), mesh coordinates on navigation meshes.

/// One query of a scenario file.
#[derive(Clone, Debug, PartialEq)]
pub struct Query {
    /// The bucket (queries of similar length share one).
    pub bucket: u64,
    /// The map file named by the line.
    pub map: String,
    /// The map's width as the line gives it.
    pub width: u64,
    /// The map's height as the line gives it.
    pub height: u64,
    /// Start (x, y), as written.
    pub start: [f64; 2],
    /// Goal (x, y), as written.
    pub goal: [f64; 2],
    /// The optimal length the file gives.
    pub optimal: f64,
    /// The query's line in the file (from 1).
    pub line: usize,
}

/// Why a scenario file was refused; lines count from 1.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ScenError {
    /// The first line is not `version 1` (or `version 1.0`).
    #[error("line 1: expected `version 1`, found {found:?}")]
    Version {
        /// What is there (truncated).
        found: String,
    },
    /// A query line does not have nine fields.
    #[error(
        "line {line}: {found} fields, a query has 9 (bucket, map, width, height, start x, start y, goal x, goal y, optimal length)"
    )]
    FieldCount {
        /// The line.
        line: usize,
        /// How many fields it has.
        found: usize,
    },
    /// A field is not a number of the right kind.
    #[error("line {line}: the {field} {found:?} is not {expected}")]
    Field {
        /// The line.
        line: usize,
        /// Which field.
        field: &'static str,
        /// What it says (truncated).
        found: String,
        /// What it should be.
        expected: &'static str,
    },
}

/// Parses a scenario file's text; blank lines are skipped.
///
/// # Errors
/// A [`ScenError`] naming the line and the field.
///
/// # Complexity
/// O(length of the text).
pub fn parse_scen(text: &str) -> Result<Vec<Query>, ScenError> {
    let mut lines = text.lines().enumerate().map(|(i, l)| (i + 1, l.trim_end()));
    let first = lines.next().map_or("", |(_, l)| l);
    let mut words = first.split_whitespace();
    let version_ok = words.next() == Some("version")
        && matches!(words.next(), Some("1" | "1.0"))
        && words.next().is_none();
    if !version_ok {
        return Err(ScenError::Version {
            found: first.chars().take(40).collect(),
        });
    }
    let mut queries = Vec::new();
    for (line, l) in lines {
        if l.trim().is_empty() {
            continue;
        }
        let fields: Vec<&str> = if l.contains('\t') {
            l.split('\t').map(str::trim).collect()
        } else {
            l.split_whitespace().collect()
        };
        let [bucket, map, width, height, sx, sy, gx, gy, optimal] = fields[..] else {
            return Err(ScenError::FieldCount {
                line,
                found: fields.len(),
            });
        };
        let integer = |field: &'static str, s: &str| {
            s.parse::<u64>().map_err(|_| ScenError::Field {
                line,
                field,
                found: s.chars().take(40).collect(),
                expected: "a non-negative integer",
            })
        };
        let number = |field: &'static str, s: &str| match s.parse::<f64>() {
            Ok(v) if v.is_finite() => Ok(v),
            _ => Err(ScenError::Field {
                line,
                field,
                found: s.chars().take(40).collect(),
                expected: "a finite number",
            }),
        };
        let optimal_length = number("optimal length", optimal)?;
        if optimal_length < 0.0 {
            return Err(ScenError::Field {
                line,
                field: "optimal length",
                found: optimal.chars().take(40).collect(),
                expected: "non-negative",
            });
        }
        queries.push(Query {
            bucket: integer("bucket", bucket)?,
            map: map.to_string(),
            width: integer("width", width)?,
            height: integer("height", height)?,
            start: [number("start x", sx)?, number("start y", sy)?],
            goal: [number("goal x", gx)?, number("goal y", gy)?],
            optimal: optimal_length,
            line,
        });
    }
    Ok(queries)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tabs_spaces_and_decimals() {
        let q = parse_scen(
            "version 1\n0\tmaps/a.map\t49\t49\t1\t11\t1\t12\t1\n\n3 m.mesh 10 10 -7.5 2 3 4.25 3.41421\n",
        )
        .unwrap();
        assert_eq!(q.len(), 2);
        assert_eq!(q[0].map, "maps/a.map");
        assert_eq!(
            (q[0].start, q[0].goal, q[0].optimal),
            ([1.0, 11.0], [1.0, 12.0], 1.0)
        );
        assert_eq!((q[1].bucket, q[1].line, q[1].start), (3, 4, [-7.5, 2.0]));
    }

    #[test]
    fn refusals_name_the_line_and_field() {
        let cases = [
            ("", "line 1: expected `version 1`"),
            ("version 2\n", "line 1"),
            ("version 1\n0 a 1 1 0 0 0\n", "line 2: 7 fields"),
            (
                "version 1\n\n0 a 1 1 0 0 x 0 1\n",
                "line 3: the goal x \"x\"",
            ),
            ("version 1\n0 a 1 1 0 0 0 0 -1\n", "optimal length"),
            ("version 1\n0 a 1 1 0 NaN 0 0 1\n", "start y"),
            ("version 1\n-1 a 1 1 0 0 0 0 1\n", "bucket"),
        ];
        for (text, want) in cases {
            let e = parse_scen(text).unwrap_err().to_string();
            assert!(e.contains(want), "{text:?}: {e}");
        }
    }
}
