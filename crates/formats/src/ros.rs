//! ROS map_server maps: a YAML description (`.yaml` / `.yml`) and the PGM or PNG image
//! it names.
//!
//! The caller reads both files: [`image_path`] says which image the YAML names (a path
//! relative to the YAML file's directory, as map_server reads it), [`parse_ros_map`]
//! takes the YAML text and the image's bytes.
//!
//! Occupancy is computed as map_server's trinary mode does: for a pixel of value v
//! (grey, or the mean of red, green and blue; 16-bit images scaled to 8 bits),
//! p = (255 − v) / 255, or v / 255 when `negate` is set; occupied if
//! p > `occupied_thresh`, free if p < `free_thresh`, unknown otherwise. A fully
//! transparent pixel is unknown. Unknown cells are blocked. `mode: scale` gives the
//! same free and blocked cells (it differs only in the values of unknown ones);
//! `mode: raw` is refused. A non-zero yaw is refused (map_server itself ignores it in
//! most consumers; rotating the map is left to the caller).
//!
//! Cells are traced into [`Region`]s in metres in the map frame: the image's row 0 is
//! the top, i.e. the largest y; pixel (column i, row j) of an image H rows high is the
//! square [ox + i·r, ox + (i+1)·r] × [oy + (H−1−j)·r, oy + (H−j)·r] for origin
//! (ox, oy) and resolution r. No simplification is applied: the traced rings already
//! drop collinear vertices, and every vertex is a corner of a blocked cell, so the
//! regions cover exactly the blocked cells.

use rcpso_geometry::Point;
use serde::Deserialize;

use crate::Region;
use crate::grid::{Grid, GridError};

/// The fields of a map_server YAML file this crate reads.
#[derive(Clone, Debug, PartialEq, Deserialize)]
pub struct RosMapYaml {
    /// The image file, relative to the YAML file's directory.
    pub image: String,
    /// Metres per pixel.
    pub resolution: f64,
    /// The map frame position of the lower-left pixel's lower-left corner, and yaw.
    pub origin: [f64; 3],
    /// Whether white means occupied (`1`) rather than free (`0`).
    #[serde(default, deserialize_with = "flag")]
    pub negate: bool,
    /// Occupied above this probability.
    pub occupied_thresh: f64,
    /// Free below this probability.
    pub free_thresh: f64,
    /// `trinary` (the default), `scale` or `raw`.
    #[serde(default)]
    pub mode: Option<String>,
}

/// `negate` as map_server writes it (0 or 1), or as a YAML boolean.
fn flag<'de, D: serde::Deserializer<'de>>(d: D) -> Result<bool, D::Error> {
    #[derive(Deserialize)]
    #[serde(untagged)]
    enum Flag {
        Bool(bool),
        Int(i64),
    }
    match Flag::deserialize(d)? {
        Flag::Bool(b) => Ok(b),
        Flag::Int(0) => Ok(false),
        Flag::Int(1) => Ok(true),
        Flag::Int(i) => Err(serde::de::Error::custom(format!(
            "negate must be 0 or 1, not {i}"
        ))),
    }
}

/// A parsed ROS map: its cells (row 0 at the bottom, as the map frame's y grows) and
/// their blocked area in metres.
#[derive(Clone, Debug, PartialEq)]
pub struct RosMap {
    yaml: RosMapYaml,
    grid: Grid,
    regions: Vec<Region>,
}

impl RosMap {
    /// The YAML's fields.
    pub fn yaml(&self) -> &RosMapYaml {
        &self.yaml
    }

    /// The cells, `true` for blocked (occupied or unknown); grid row 0 is the image's
    /// bottom row, so cell (i, k) is [ox + i·r, ox + (i+1)·r] × [oy + k·r, oy + (k+1)·r].
    pub fn grid(&self) -> &Grid {
        &self.grid
    }

    /// The blocked cells as regions, in metres in the map frame.
    pub fn regions(&self) -> &[Region] {
        &self.regions
    }

    /// The map frame point of grid corner (i, k).
    pub fn corner(&self, i: usize, k: usize) -> Point {
        corner(&self.yaml, i, k)
    }
}

fn corner(yaml: &RosMapYaml, i: usize, k: usize) -> Point {
    Point::new(
        yaml.origin[0] + i as f64 * yaml.resolution,
        yaml.origin[1] + k as f64 * yaml.resolution,
    )
}

/// Why a ROS map was refused.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum RosMapError {
    /// The YAML is malformed or misses a field.
    #[error("{file}: {message}")]
    Yaml {
        /// `map YAML`.
        file: &'static str,
        /// The YAML library's message (with line and column).
        message: String,
    },
    /// A field's value is out of range.
    #[error("map YAML: {field}: {problem}")]
    Field {
        /// The field.
        field: &'static str,
        /// What is wrong.
        problem: String,
    },
    /// The image cannot be decoded.
    #[error("image {path:?}: {source}")]
    Image {
        /// The image path the YAML names.
        path: String,
        /// The decoder's error.
        source: image::ImageError,
    },
    /// The image has no pixels (a width or a height of zero).
    #[error("image {path:?}: no pixels ({width} x {height})")]
    Empty {
        /// The image path the YAML names.
        path: String,
        /// Its width in pixels.
        width: u32,
        /// Its height in pixels.
        height: u32,
    },
    /// The traced polygons are invalid in metres (coordinates collapse).
    #[error("image {path:?}: {source}")]
    Trace {
        /// The image path the YAML names.
        path: String,
        /// What collapsed.
        source: GridError,
    },
}

/// Reads and checks the YAML text.
///
/// # Errors
/// [`RosMapError::Yaml`] or [`RosMapError::Field`].
pub fn parse_ros_yaml(yaml: &str) -> Result<RosMapYaml, RosMapError> {
    let y: RosMapYaml = serde_norway::from_str(yaml).map_err(|e| RosMapError::Yaml {
        file: "map YAML",
        message: e.to_string(),
    })?;
    let field = |field, problem: String| Err(RosMapError::Field { field, problem });
    if !(y.resolution.is_finite() && y.resolution > 0.0) {
        return field(
            "resolution",
            format!(
                "{} is not a positive number of metres per pixel",
                y.resolution
            ),
        );
    }
    if y.origin.iter().any(|v| !v.is_finite()) {
        return field("origin", format!("{:?} is not finite", y.origin));
    }
    if y.origin[2] != 0.0 {
        return field(
            "origin",
            format!(
                "yaw {} is not supported (only 0: the map's axes are the frame's)",
                y.origin[2]
            ),
        );
    }
    for (name, v) in [
        ("occupied_thresh", y.occupied_thresh),
        ("free_thresh", y.free_thresh),
    ] {
        if !(0.0..=1.0).contains(&v) {
            return field(name, format!("{v} is not in [0, 1]"));
        }
    }
    if y.free_thresh > y.occupied_thresh {
        return field(
            "free_thresh",
            format!(
                "{} is above occupied_thresh {}",
                y.free_thresh, y.occupied_thresh
            ),
        );
    }
    match y.mode.as_deref() {
        None | Some("trinary" | "scale") => {}
        Some(other) => {
            return field(
                "mode",
                format!("{other:?} is not supported (trinary or scale)"),
            );
        }
    }
    if y.image.is_empty() {
        return field("image", "is empty".into());
    }
    Ok(y)
}

/// The image path the YAML names (relative to the YAML file's directory unless
/// absolute), for the caller to read.
///
/// # Errors
/// As [`parse_ros_yaml`].
pub fn image_path(yaml: &str) -> Result<String, RosMapError> {
    parse_ros_yaml(yaml).map(|y| y.image)
}

/// The most memory the image decoder may allocate (128 MiB: an 8-bit grey image of
/// about 11,000 × 11,000 pixels); larger images are refused before decoding.
pub const MAX_IMAGE_BYTES: u64 = 128 << 20;

/// Parses a ROS map from its YAML text and the bytes of the image it names (PGM or
/// PNG, told apart by content).
///
/// # Errors
/// A [`RosMapError`]: YAML problems with line and column, field values, image decoding.
///
/// # Complexity
/// O(pixels).
pub fn parse_ros_map(yaml: &str, image_bytes: &[u8]) -> Result<RosMap, RosMapError> {
    let yaml = parse_ros_yaml(yaml)?;
    let image_error = |source| RosMapError::Image {
        path: yaml.image.clone(),
        source,
    };
    let mut reader = image::ImageReader::new(std::io::Cursor::new(image_bytes))
        .with_guessed_format()
        .map_err(|e| image_error(image::ImageError::IoError(e)))?;
    let mut limits = image::Limits::default();
    limits.max_alloc = Some(MAX_IMAGE_BYTES);
    reader.limits(limits);
    let decoded = reader.decode().map_err(image_error)?;
    if decoded.width() == 0 || decoded.height() == 0 {
        return Err(RosMapError::Empty {
            path: yaml.image.clone(),
            width: decoded.width(),
            height: decoded.height(),
        });
    }
    let rgba = decoded.to_rgba8();
    let (w, h) = (rgba.width() as usize, rgba.height() as usize);
    let mut blocked = vec![true; w * h];
    for (i, j, px) in rgba.enumerate_pixels() {
        let [r, g, b, a] = px.0;
        let v = (f64::from(r) + f64::from(g) + f64::from(b)) / 3.0;
        let p = if yaml.negate {
            v / 255.0
        } else {
            (255.0 - v) / 255.0
        };
        let free = a != 0 && p < yaml.free_thresh;
        // Image row j is grid row h - 1 - j (row 0 of the image is the top).
        blocked[(h - 1 - j as usize) * w + i as usize] = !free;
    }
    let grid = Grid::new(w, h, blocked).map_err(|source| RosMapError::Trace {
        path: yaml.image.clone(),
        source,
    })?;
    let regions = grid
        .trace_with(|i, k| corner(&yaml, i, k))
        .map_err(|source| RosMapError::Trace {
            path: yaml.image.clone(),
            source,
        })?;
    Ok(RosMap {
        yaml,
        grid,
        regions,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    const YAML: &str = "image: tiny.pgm\nresolution: 0.5\norigin: [1.0, 2.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";

    /// A 3 × 2 plain PGM: top row white, grey, black; bottom row all white.
    const PGM: &[u8] = b"P2\n3 2\n255\n255 128 0\n255 255 255\n";

    #[test]
    fn occupancy_and_frame() {
        let m = parse_ros_map(YAML, PGM).unwrap();
        let g = m.grid();
        assert_eq!((g.width(), g.height()), (3, 2));
        // Image row 0 (top) is grid row 1: free, unknown (blocked), occupied.
        assert_eq!(
            (g.is_blocked(0, 1), g.is_blocked(1, 1), g.is_blocked(2, 1)),
            (false, true, true)
        );
        assert!(!g.is_blocked(0, 0) && !g.is_blocked(2, 0));
        assert_eq!(m.regions().len(), 1);
        let outer = m.regions()[0].outer().vertices();
        assert_eq!(
            outer,
            &[
                Point::new(1.5, 2.5),
                Point::new(2.5, 2.5),
                Point::new(2.5, 3.0),
                Point::new(1.5, 3.0)
            ]
        );
        assert_eq!(image_path(YAML).unwrap(), "tiny.pgm");
    }

    #[test]
    fn negate_inverts() {
        let m = parse_ros_map(&YAML.replace("negate: 0", "negate: 1"), PGM).unwrap();
        // Now black is free, white occupied, grey unknown.
        assert_eq!(m.grid().cells().iter().filter(|&&b| b).count(), 5);
    }

    #[test]
    fn refusals() {
        let cases = [
            (
                YAML.replace("resolution: 0.5", "resolution: 0"),
                "resolution",
            ),
            (YAML.replace("0.0]", "0.3]"), "yaw 0.3"),
            (
                YAML.replace("free_thresh: 0.196", "free_thresh: 0.9"),
                "above occupied_thresh",
            ),
            (
                YAML.replace("negate: 0", "negate: 2"),
                "negate must be 0 or 1",
            ),
            (
                YAML.replace("image: tiny.pgm\n", ""),
                "missing field `image`",
            ),
            (format!("{YAML}mode: raw\n"), "mode"),
            ("image: [\n".to_string(), "map YAML"),
        ];
        for (yaml, want) in cases {
            let e = parse_ros_map(&yaml, PGM).unwrap_err().to_string();
            assert!(e.contains(want), "{yaml:?}: {e}");
        }
        let e = parse_ros_map(YAML, b"P2\n3 2\n255\n1 2\n")
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("image \"tiny.pgm\""), "{e}");
    }

    /// Guards the fuzzer's out-of-memory find (`P14004000000 0`: a PBM of 4004000000 × 0
    /// pixels): refused as empty, without allocating for its width.
    #[test]
    fn image_without_rows_is_refused() {
        let e = parse_ros_map(YAML, b"P14004000000 0")
            .unwrap_err()
            .to_string();
        assert!(e.contains("no pixels (4004000000 x 0)"), "{e}");
    }
}
