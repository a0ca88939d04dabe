//! Map files of every format: read and parsed into a [`Source`] (the free space, and the
//! file's own cells where it has them), then a [`Map`] with start and goal and a
//! [`Decomposition`] as the command line chooses.
//!
//! Formats by extension (`--format` overrides): `.toml` (today's map files), `.mesh`
//! (Polyanya navigation meshes: the traversable faces are the free space and already a
//! convex decomposition), `.map`, `.yaml`/`.yml`, `.geojson` (see [`foreign_map`]).
//! Decompositions: `auto` (the mesh's own cells for a `.mesh`, MAKLINK for a
//! rectangular map, a triangulation otherwise), `maklink`, `mesh`, `cdt` (see
//! [`triangulate`]).

use std::path::{Path, PathBuf};

use anyhow::{Context as _, anyhow};
use clap::ValueEnum;
use rcpso_plan::geometry::maklink::{MaklinkError, maklink, maklink_space};
use rcpso_plan::geometry::map::{LoadedMap, MapOptions, RingMap, SpaceMap};
use rcpso_plan::geometry::{Decomposition, Map, Point, Polygon};

use crate::{Failure, bad_input};

/// A map file's format.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub(crate) enum Format {
    /// rcpso's TOML map files.
    Toml,
    /// Polyanya navigation meshes, versions 2 and 3.
    Mesh,
    /// Moving AI grid maps.
    Map,
    /// ROS map_server maps (YAML and its PGM or PNG image).
    Yaml,
    /// GeoJSON polygons.
    Geojson,
}

impl Format {
    /// The format a file's extension names.
    fn of(path: &Path) -> Result<Format, Failure> {
        let ext = path
            .extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase);
        match ext.as_deref() {
            Some("toml") => Ok(Format::Toml),
            Some("mesh") => Ok(Format::Mesh),
            Some("map") => Ok(Format::Map),
            Some("yaml" | "yml") => Ok(Format::Yaml),
            Some("geojson") => Ok(Format::Geojson),
            _ => Err(bad_input(anyhow!(
                "{}: cannot tell the map format from the file's extension (.toml, .mesh, \
                 .map, .yaml, .yml, .geojson): give --format toml|mesh|map|yaml|geojson",
                path.display()
            ))),
        }
    }
}

/// Which decomposition of the free space to plan on.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub(crate) enum DecompositionArg {
    /// The mesh's own cells for a .mesh file, MAKLINK for a rectangular map, a
    /// triangulation (cdt) otherwise.
    Auto,
    /// The paper's MAKLINK links (rectangular maps only).
    Maklink,
    /// The navigation mesh's own convex faces (.mesh files only).
    Mesh,
    /// A constrained Delaunay triangulation of the free space.
    Cdt,
}

/// The map file and its format (flattened into every command that reads a map).
#[derive(clap::Args)]
pub(crate) struct MapInput {
    /// The map file: .toml, .mesh, .map, .yaml/.yml or .geojson (see --format).
    pub(crate) map: PathBuf,
    /// The map file's format, when its extension does not say.
    #[arg(long, value_enum)]
    format: Option<Format>,
    /// The robot's radius, for .map, .yaml and .geojson maps (in map units: cells,
    /// metres, the file's units): the free space keeps this far from every wall and
    /// obstacle. A .toml file gives its own `robot_radius`; a .mesh's cells are final.
    #[arg(long, value_name = "R")]
    robot_radius: Option<f64>,
    /// Simplify the free space of a .map, .yaml or .geojson map: drop boundary
    /// vertices where that only blocks free space, moving walls towards the free side by
    /// at most TOL (map units); never makes a blocked cell free.
    #[arg(long, value_name = "TOL")]
    simplify: Option<f64>,
}

/// Start and goal from the command line.
#[derive(clap::Args)]
pub(crate) struct Endpoints {
    /// Where the robot starts, as X,Y; needed where the map file has no start, and
    /// overrides the file's.
    #[arg(long, value_name = "X,Y", value_parser = parse_point, allow_hyphen_values = true)]
    start: Option<Point>,
    /// Where the robot must go, as X,Y; needed where the map file has no goal, and
    /// overrides the file's.
    #[arg(long, value_name = "X,Y", value_parser = parse_point, allow_hyphen_values = true)]
    goal: Option<Point>,
}

/// The decomposition choice (flattened into the commands that decompose).
#[derive(clap::Args)]
pub(crate) struct DecompositionOpt {
    /// Which convex decomposition of the free space to use.
    #[arg(long, value_enum, default_value = "auto")]
    pub(crate) decomposition: DecompositionArg,
}

/// `X,Y` as a point with finite coordinates.
fn parse_point(s: &str) -> Result<Point, String> {
    let parts: Vec<&str> = s.split(',').map(str::trim).collect();
    let [x, y] = parts[..] else {
        return Err(format!(
            "expected X,Y (two numbers and a comma), found {s:?}"
        ));
    };
    let number = |t: &str| match t.parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        _ => Err(format!("{t:?} is not a finite number (expected X,Y)")),
    };
    Ok(Point::new(number(x)?, number(y)?))
}

/// A free space given by its rings, as a mesh or a traced grid gives it.
pub(crate) struct FreeSpace {
    /// The map's name.
    pub(crate) name: Option<String>,
    /// Outer rings, free inside.
    pub(crate) boundary: Vec<Polygon>,
    /// Holes, free outside.
    pub(crate) holes: Vec<Polygon>,
    /// The obstacles as the file gives them (what a figure draws).
    pub(crate) given: Vec<Polygon>,
    /// The robot radius the rings already allow for.
    pub(crate) robot_radius: f64,
    /// The file's start, if it has one.
    pub(crate) start: Option<Point>,
    /// The file's goal, if it has one.
    pub(crate) goal: Option<Point>,
    /// The free space with its components, where the format gives one (what a
    /// triangulation needs).
    pub(crate) space: Option<rcpso_plan::geometry::FreeSpace>,
}

/// What a map file holds.
pub(crate) enum Content {
    /// A TOML map: a rectangle with obstacles, start and goal.
    Toml(Map),
    /// A free space by its rings, with the file's own convex cells where it has them
    /// (a navigation mesh's faces).
    Rings {
        /// The free space.
        free: FreeSpace,
        /// The file's own decomposition.
        cells: Option<Decomposition>,
    },
}

/// A map file, read and parsed.
pub(crate) struct Source {
    /// The file, as given (messages name it so).
    pub(crate) path: PathBuf,
    /// Its format.
    pub(crate) format: Format,
    /// What it holds.
    pub(crate) content: Content,
}

/// Reads and parses a map file (notes of the TOML loader's repairs go to stderr).
pub(crate) fn read(input: &MapInput) -> Result<Source, Failure> {
    let path = &input.map;
    let format = match input.format {
        Some(f) => f,
        None => Format::of(path)?,
    };
    if let Some(r) = input.robot_radius
        && !(r.is_finite() && r >= 0.0)
    {
        return Err(bad_input(anyhow!(
            "--robot-radius {r}: must be a finite number ≥ 0"
        )));
    }
    let bytes = std::fs::read(path)
        .with_context(|| format!("cannot read map file {}", path.display()))
        .map_err(bad_input)?;
    let content = match format {
        Format::Toml => Content::Toml(toml_map(path, &bytes)?),
        Format::Mesh => mesh(path, &bytes)?,
        Format::Map | Format::Yaml | Format::Geojson => foreign_map(
            format,
            path,
            &bytes,
            input.robot_radius.unwrap_or(0.0),
            input.simplify,
        )?,
    };
    if let Some(t) = input.simplify
        && matches!(format, Format::Toml | Format::Mesh)
    {
        return Err(bad_input(anyhow!(
            "{}: --simplify {t} applies to traced and vector maps (.map, .yaml, .geojson), not to {} maps",
            path.display(),
            format_name(format)
        )));
    }
    if let Some(r) = input.robot_radius
        && matches!(format, Format::Toml | Format::Mesh)
    {
        return Err(bad_input(anyhow!(
            "{}: --robot-radius {r} does not apply to {} maps ({})",
            path.display(),
            format_name(format),
            if format == Format::Toml {
                "the file gives its own robot_radius"
            } else {
                "a navigation mesh's cells are final"
            }
        )));
    }
    Ok(Source {
        path: path.clone(),
        format,
        content,
    })
}

fn utf8<'a>(path: &Path, bytes: &'a [u8]) -> Result<&'a str, Failure> {
    std::str::from_utf8(bytes)
        .map_err(|e| bad_input(anyhow!("{}: not UTF-8 text ({e})", path.display())))
}

fn toml_map(path: &Path, bytes: &[u8]) -> Result<Map, Failure> {
    let text = utf8(path, bytes)?;
    let LoadedMap { map, notes } =
        Map::from_toml_str(text, &path.display().to_string(), &MapOptions::default())
            .map_err(bad_input)?;
    for note in notes {
        eprintln!("rcpso: {note}");
    }
    Ok(map)
}

/// A navigation mesh: its traversable faces are the free space's cells.
fn mesh(path: &Path, bytes: &[u8]) -> Result<Content, Failure> {
    let shown = path.display();
    let mesh = rcpso_formats::parse_mesh(utf8(path, bytes)?)
        .map_err(|e| bad_input(anyhow!("{shown}: {e}")))?;
    let mut cells = Vec::new();
    for (i, p) in mesh.polygons().iter().enumerate() {
        if p.traversable() {
            let cell = Polygon::new(mesh.polygon_points(i))
                .map_err(|e| bad_input(anyhow!("{shown}: polygon {i}: {e}")))?;
            cells.push(cell);
        }
    }
    let d = Decomposition::from_cells(cells)
        .map_err(|e| bad_input(anyhow!("{shown}: {e} (cells count traversable polygons)")))?;
    let free = FreeSpace {
        name: path.file_stem().map(|s| s.to_string_lossy().into_owned()),
        boundary: d.boundary.clone(),
        holes: d.obstacles.clone(),
        given: d.obstacles.clone(),
        robot_radius: 0.0,
        start: None,
        goal: None,
        space: None,
    };
    Ok(Content::Rings {
        free,
        cells: Some(d),
    })
}

// ---------------------------------------------------------------------------------------
// Hooks for the library functions that are not wired in yet (issue 10). Fill these two
// in; nothing else in the command line needs to change.
// ---------------------------------------------------------------------------------------

/// A Moving AI `.map`, a ROS `.yaml` (its image read relative to the YAML) or a
/// `.geojson` file as a free space (rcpso-formats' `grid_free_space` and
/// `geo_free_space`), shrunk by `robot_radius`; triangulated when planned.
fn foreign_map(
    format: Format,
    path: &Path,
    bytes: &[u8],
    robot_radius: f64,
    simplify: Option<f64>,
) -> Result<Content, Failure> {
    use rcpso_formats::{geo_free_space, grid_free_space};
    let shown = path.display();
    let text = utf8(path, bytes)?;
    let fail = |e: &dyn std::fmt::Display| bad_input(anyhow!("{shown}: {e}"));
    let outers = |regions: &[rcpso_formats::Region]| -> Vec<Polygon> {
        regions.iter().map(|r| r.outer().clone()).collect()
    };
    let (space, given, start, goal) = match format {
        Format::Map => {
            let map = rcpso_formats::parse_map(text).map_err(|e| fail(&e))?;
            let space = grid_free_space(
                map.grid(),
                |x, y| Point::new(x as f64, y as f64),
                robot_radius,
            )
            .map_err(|e| fail(&e))?;
            (space, outers(map.regions()), None, None)
        }
        Format::Yaml => {
            let image = rcpso_formats::image_path(text).map_err(|e| fail(&e))?;
            let image_file = path.parent().unwrap_or(Path::new(".")).join(&image);
            let image_bytes = std::fs::read(&image_file)
                .with_context(|| {
                    format!(
                        "{shown}: cannot read its image {} ({})",
                        image,
                        image_file.display()
                    )
                })
                .map_err(bad_input)?;
            let map = rcpso_formats::parse_ros_map(text, &image_bytes).map_err(|e| fail(&e))?;
            let space = grid_free_space(map.grid(), |i, k| map.corner(i, k), robot_radius)
                .map_err(|e| fail(&e))?;
            (space, outers(map.regions()), None, None)
        }
        _ => {
            let map = rcpso_formats::parse_geojson(text).map_err(|e| fail(&e))?;
            let space = geo_free_space(&map, robot_radius).map_err(|e| fail(&e))?;
            (space, outers(map.obstacles()), map.start(), map.goal())
        }
    };
    let space = match simplify {
        Some(t) => space.simplified(t),
        None => space,
    };
    let (mut boundary, mut holes) = (Vec::new(), Vec::new());
    for c in space.components() {
        boundary.push(c.outer().clone());
        holes.extend(c.holes().iter().cloned());
    }
    Ok(Content::Rings {
        free: FreeSpace {
            name: path.file_stem().map(|s| s.to_string_lossy().into_owned()),
            boundary,
            holes,
            given,
            robot_radius,
            start,
            goal,
            space: Some(space),
        },
        cells: None,
    })
}

/// A triangulation (`--decomposition cdt`) of a source's free space: the convex cells
/// of its constrained Delaunay triangulation. A navigation mesh has only its own cells.
fn triangulate(source: &Source) -> Result<Decomposition, Failure> {
    let shown = source.path.display();
    let space = match &source.content {
        Content::Toml(map) => map.free_space(),
        Content::Rings { free, .. } => free.space.clone(),
    }
    .ok_or_else(|| {
        bad_input(anyhow!(
            "{shown}: --decomposition cdt needs a free space with its components; this file gives cells: use --decomposition mesh"
        ))
    })?;
    Decomposition::triangulate(&space).map_err(|e| {
        Failure::Internal(
            anyhow::Error::new(e).context(format!("{shown}: cannot triangulate the free space")),
        )
    })
}

// ---------------------------------------------------------------------------------------

impl Source {
    /// The map with start and goal: the command line's where given, else the file's.
    /// Where neither gives one, `required` refuses (naming the flags); otherwise a point
    /// inside the first cell stands for both (said on stderr), for the commands that
    /// look at the map only.
    pub(crate) fn map(&self, ends: &Endpoints, required: bool) -> Result<Map, Failure> {
        let shown = self.path.display().to_string();
        match &self.content {
            Content::Toml(map) => {
                if ends.start.is_none() && ends.goal.is_none() {
                    return Ok(map.clone());
                }
                let start = ends.start.unwrap_or(map.start());
                let goal = ends.goal.unwrap_or(map.goal());
                map.with_endpoints(start, goal).map_err(bad_input)
            }
            Content::Rings { free, cells } => {
                let start = ends.start.or(free.start);
                let goal = ends.goal.or(free.goal);
                let (start, goal) = match (start, goal) {
                    (Some(s), Some(g)) => (s, g),
                    _ if !required => {
                        let p = match cells {
                            Some(d) => first_cell_point(d),
                            None => first_cell_point(&triangulate(self)?),
                        }
                        .unwrap_or(Point::origin());
                        eprintln!(
                            "rcpso: {shown} has no start or goal: using ({}, {}) for both (give --start X,Y --goal X,Y)",
                            p.x, p.y
                        );
                        (start.unwrap_or(p), goal.unwrap_or(p))
                    }
                    _ => {
                        let missing: Vec<&str> = [("--start X,Y", start), ("--goal X,Y", goal)]
                            .into_iter()
                            .filter(|(_, p)| p.is_none())
                            .map(|(flag, _)| flag)
                            .collect();
                        return Err(bad_input(anyhow!(
                            "{shown}: the {} file has no {}: give {}",
                            format_name(self.format),
                            if missing.len() == 2 {
                                "start or goal"
                            } else if start.is_none() {
                                "start"
                            } else {
                                "goal"
                            },
                            missing.join(" ")
                        )));
                    }
                };
                let rings = RingMap {
                    name: free.name.clone(),
                    start,
                    goal,
                    robot_radius: free.robot_radius,
                    boundary: free.boundary.clone(),
                    holes: free.holes.clone(),
                    given: free.given.clone(),
                };
                match &free.space {
                    Some(space) => Map::from_space(
                        SpaceMap {
                            name: rings.name,
                            start,
                            goal,
                            robot_radius: rings.robot_radius,
                            space: space.clone(),
                            given: rings.given,
                        },
                        &shown,
                    ),
                    None => Map::from_rings(rings, &shown),
                }
                .map_err(bad_input)
            }
        }
    }

    /// The decomposition `choice` asks for (start and goal play no part).
    pub(crate) fn decomposition(&self, choice: DecompositionArg) -> Result<Decomposition, Failure> {
        let shown = self.path.display();
        match (choice, &self.content) {
            (
                DecompositionArg::Auto | DecompositionArg::Mesh,
                Content::Rings { cells: Some(d), .. },
            ) => Ok(d.clone()),
            (DecompositionArg::Mesh, _) => Err(bad_input(anyhow!(
                "{shown}: --decomposition mesh needs a navigation mesh (.mesh); this {} map has no cells of its own",
                format_name(self.format)
            ))),
            (DecompositionArg::Auto, Content::Toml(map)) if !map.is_rectangular() => {
                triangulate(self)
            }
            (DecompositionArg::Auto | DecompositionArg::Maklink, Content::Toml(map)) => {
                decompose_maklink(map, &self.path)
            }
            (DecompositionArg::Maklink, Content::Rings { free, .. }) => match &free.space {
                Some(space) => maklink_space(space).map_err(|e| {
                    Failure::Internal(
                        anyhow::Error::new(e)
                            .context(format!("{shown}: cannot decompose the free space")),
                    )
                }),
                None => Err(bad_input(
                    anyhow::Error::new(MaklinkError::NotRectangular)
                        .context(format!("{shown}: cannot use --decomposition maklink")),
                )),
            },
            (DecompositionArg::Auto | DecompositionArg::Cdt, _) => triangulate(self),
        }
    }

    /// Whether start and goal are grid cells (a Moving AI `.map`: a query's point is
    /// the cell's centre).
    pub(crate) fn is_grid(&self) -> bool {
        self.format == Format::Map
    }
}

fn format_name(format: Format) -> &'static str {
    match format {
        Format::Toml => ".toml",
        Format::Mesh => ".mesh",
        Format::Map => ".map",
        Format::Yaml => ".yaml",
        Format::Geojson => ".geojson",
    }
}

/// The centroid of the first cell's corners (inside it: cells are convex).
fn first_cell_point(d: &Decomposition) -> Option<Point> {
    let vs = d.cells.first()?.polygon.vertices();
    let n = vs.len() as f64;
    let (x, y) = vs.iter().fold((0.0, 0.0), |(x, y), p| (x + p.x, y + p.y));
    Some(Point::new(x / n, y / n))
}

/// The MAKLINK decomposition. An invalid pinned link or a map MAKLINK cannot take is the
/// input's fault; a vertex the rule cannot resolve is ours.
fn decompose_maklink(map: &Map, path: &Path) -> Result<Decomposition, Failure> {
    maklink(map).map_err(|e| {
        let input_fault = matches!(e, MaklinkError::Pinned(_) | MaklinkError::NotRectangular);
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
