//! Small display helpers shared by the messages of [`MapError`](super::MapError) and
//! [`Note`](super::Note).

use std::fmt;

use crate::Point;

/// Writes `[x, y]`.
pub(super) struct Xy(pub(super) Point);

impl fmt::Display for Xy {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "[{}, {}]", self.0.x, self.0.y)
    }
}

/// Writes a list of indices, eliding the middle of a long one.
pub(super) struct List<'a>(pub(super) &'a [usize]);

impl fmt::Display for List<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        const SHOWN: usize = 8;
        let v = self.0;
        for (k, i) in v.iter().take(SHOWN).enumerate() {
            if k > 0 {
                f.write_str(", ")?;
            }
            write!(f, "{i}")?;
        }
        if v.len() > SHOWN {
            write!(f, " and {} more", v.len() - SHOWN)?;
        }
        Ok(())
    }
}

/// Writes `obstacle 3` or `obstacle 3 (merged from obstacles 3, 5)`.
pub(super) struct Sources<'a>(pub(super) &'a [usize]);

impl fmt::Display for Sources<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.0 {
            [] => f.write_str("an obstacle"),
            [one] => write!(f, "obstacle {one}"),
            many => write!(
                f,
                "obstacle {} (merged from obstacles {})",
                many[0],
                List(many)
            ),
        }
    }
}

pub(super) fn place(file: &str, line: Option<usize>) -> String {
    match line {
        Some(l) => format!("{file}:{l}"),
        None => file.to_string(),
    }
}
