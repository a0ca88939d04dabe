//! GeoJSON maps (`.geojson`): obstacles, an optional boundary, start and goal.
//!
//! - Polygon and MultiPolygon features are obstacles, one [`Region`] per polygon
//!   (its first ring the outer boundary, the others holes).
//! - A polygon feature whose property `"rcpso"` is `"boundary"` is the boundary.
//! - Point features with `"rcpso": "start"` / `"goal"` give start and goal.
//! - Coordinates are planar: x is the first number of a position, y the second (a
//!   third, the altitude, is ignored); no projection is applied.
//!
//! A closing position equal to the first is dropped, either winding is accepted (rings
//! become counter-clockwise [`Polygon`]s); rings are not checked for simplicity here
//! (the map loader does that). Other geometry types, Points without a role, a second
//! boundary, start or goal are refused, naming the feature (from 0).

use geojson::{GeoJson, Geometry, GeometryValue, Position};
use rcpso_geometry::{Point, Polygon, PolygonError};

use crate::Region;

/// A parsed GeoJSON map.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct GeoMap {
    obstacles: Vec<Region>,
    boundary: Option<Region>,
    start: Option<Point>,
    goal: Option<Point>,
}

impl GeoMap {
    /// The obstacles, in the file's order.
    pub fn obstacles(&self) -> &[Region] {
        &self.obstacles
    }

    /// The boundary, if a feature is marked `"rcpso": "boundary"`.
    pub fn boundary(&self) -> Option<&Region> {
        self.boundary.as_ref()
    }

    /// The start, if a Point feature is marked `"rcpso": "start"`.
    pub fn start(&self) -> Option<Point> {
        self.start
    }

    /// The goal, if a Point feature is marked `"rcpso": "goal"`.
    pub fn goal(&self) -> Option<Point> {
        self.goal
    }
}

/// Why a GeoJSON map was refused.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum GeoJsonError {
    /// Not GeoJSON (the message has the JSON line and column where there is one).
    #[error("not GeoJSON: {0}")]
    Syntax(String),
    /// A feature is not what this format allows.
    #[error("feature {feature}: {problem}")]
    Feature {
        /// The feature, from 0 in the file's order (0 for a bare geometry).
        feature: usize,
        /// What is wrong.
        problem: String,
    },
    /// A ring is not a polygon.
    #[error("feature {feature}, polygon {polygon}, ring {ring}: {source}")]
    Ring {
        /// The feature.
        feature: usize,
        /// The polygon within a MultiPolygon (0 for a Polygon).
        polygon: usize,
        /// The ring (0 the outer one, then the holes).
        ring: usize,
        /// What is wrong.
        source: PolygonError,
    },
}

/// Parses a GeoJSON document: a FeatureCollection, a Feature or a bare geometry.
///
/// # Errors
/// A [`GeoJsonError`] naming the feature (and polygon and ring) and what is wrong.
///
/// # Complexity
/// O(length of the text).
pub fn parse_geojson(text: &str) -> Result<GeoMap, GeoJsonError> {
    let doc: GeoJson = text
        .parse()
        .map_err(|e: geojson::Error| GeoJsonError::Syntax(e.to_string()))?;
    let features: Vec<(Option<Geometry>, Option<String>)> = match doc {
        GeoJson::Geometry(g) => vec![(Some(g), None)],
        GeoJson::Feature(f) => vec![(f.geometry.clone(), role(&f))],
        GeoJson::FeatureCollection(c) => c
            .features
            .iter()
            .map(|f| (f.geometry.clone(), role(f)))
            .collect(),
    };
    let mut map = GeoMap::default();
    for (feature, (geometry, role)) in features.into_iter().enumerate() {
        let problem = |problem: String| GeoJsonError::Feature { feature, problem };
        let Some(geometry) = geometry else {
            return Err(problem("it has no geometry".into()));
        };
        match (geometry.value, role.as_deref()) {
            (GeometryValue::Point { coordinates }, Some(which @ ("start" | "goal"))) => {
                let p = point(&coordinates).map_err(problem)?;
                let slot = if which == "start" {
                    &mut map.start
                } else {
                    &mut map.goal
                };
                if slot.replace(p).is_some() {
                    return Err(problem(format!("a second {which}")));
                }
            }
            (GeometryValue::Point { .. }, _) => {
                return Err(problem(
                    "a Point needs the property \"rcpso\": \"start\" or \"goal\"".into(),
                ));
            }
            (GeometryValue::Polygon { coordinates }, Some("boundary")) => {
                let region = region(&coordinates, feature, 0)?;
                if map.boundary.replace(region).is_some() {
                    return Err(problem("a second boundary".into()));
                }
            }
            (
                GeometryValue::Polygon { .. } | GeometryValue::MultiPolygon { .. },
                Some(other @ ("start" | "goal")),
            ) => {
                return Err(problem(format!(
                    "a polygon cannot be the {other} (use a Point)"
                )));
            }
            (GeometryValue::MultiPolygon { .. }, Some("boundary")) => {
                return Err(problem(
                    "the boundary must be one Polygon, not a MultiPolygon".into(),
                ));
            }
            (GeometryValue::Polygon { coordinates }, _) => {
                map.obstacles.push(region(&coordinates, feature, 0)?);
            }
            (GeometryValue::MultiPolygon { coordinates }, _) => {
                for (i, polygon) in coordinates.iter().enumerate() {
                    map.obstacles.push(region(polygon, feature, i)?);
                }
            }
            (other, _) => {
                return Err(problem(format!(
                    "{} is not supported (Polygon, MultiPolygon or Point)",
                    other.type_name()
                )));
            }
        }
    }
    Ok(map)
}

/// The `"rcpso"` property, if it is a string.
fn role(f: &geojson::Feature) -> Option<String> {
    f.properties
        .as_ref()
        .and_then(|p| p.get("rcpso"))
        .and_then(|v| v.as_str())
        .map(str::to_string)
}

fn point(p: &Position) -> Result<Point, String> {
    match p.as_slice() {
        [x, y, ..] if x.is_finite() && y.is_finite() => Ok(Point::new(*x, *y)),
        other => Err(format!("position {other:?} needs two finite coordinates")),
    }
}

fn region(rings: &[Vec<Position>], feature: usize, polygon: usize) -> Result<Region, GeoJsonError> {
    let mut polygons = Vec::with_capacity(rings.len());
    if rings.is_empty() {
        return Err(GeoJsonError::Feature {
            feature,
            problem: format!("polygon {polygon} has no rings"),
        });
    }
    for (ring, positions) in rings.iter().enumerate() {
        let mut points = positions
            .iter()
            .map(point)
            .collect::<Result<Vec<_>, _>>()
            .map_err(|problem| GeoJsonError::Feature {
                feature,
                problem: format!("polygon {polygon}, ring {ring}: {problem}"),
            })?;
        if points.len() > 1 && points.first() == points.last() {
            points.pop();
        }
        let p = Polygon::new(points).map_err(|source| GeoJsonError::Ring {
            feature,
            polygon,
            ring,
            source,
        })?;
        polygons.push(p);
    }
    let outer = polygons.remove(0);
    Ok(Region::new(outer, polygons))
}

#[cfg(test)]
mod tests {
    use super::*;

    const ROOM: &str = r#"{"type": "FeatureCollection", "features": [
      {"type": "Feature", "properties": {"rcpso": "boundary"},
       "geometry": {"type": "Polygon", "coordinates": [[[0,0],[10,0],[10,4],[4,4],[4,10],[0,10],[0,0]]]}},
      {"type": "Feature", "properties": null,
       "geometry": {"type": "MultiPolygon", "coordinates": [[[[1,1],[2,1],[2,2],[1,2],[1,1]]], [[[6,1],[6,2],[7,2],[7,1]]]]}},
      {"type": "Feature", "properties": {"rcpso": "start"}, "geometry": {"type": "Point", "coordinates": [0.5, 9.5, 3]}},
      {"type": "Feature", "properties": {"rcpso": "goal"}, "geometry": {"type": "Point", "coordinates": [9.5, 0.5]}}
    ]}"#;

    #[test]
    fn l_room() {
        let m = parse_geojson(ROOM).unwrap();
        assert_eq!(m.boundary().unwrap().area(), 64.0);
        assert_eq!(m.obstacles().len(), 2);
        // The second obstacle is clockwise in the file; it comes back counter-clockwise.
        assert!(m.obstacles().iter().all(|o| o.area() == 1.0));
        assert_eq!(m.start(), Some(Point::new(0.5, 9.5)));
        assert_eq!(m.goal(), Some(Point::new(9.5, 0.5)));
    }

    #[test]
    fn bare_geometry_is_an_obstacle() {
        let m = parse_geojson(r#"{"type": "Polygon", "coordinates": [[[0,0],[1,0],[0,1]], [[0.1,0.1],[0.2,0.1],[0.1,0.2]]]}"#).unwrap();
        assert_eq!(m.obstacles()[0].holes().len(), 1);
    }

    #[test]
    fn refusals_name_the_feature() {
        let f = |g: &str, props: &str| {
            format!(
                r#"{{"type": "FeatureCollection", "features": [{{"type": "Feature", "properties": {props}, "geometry": {g}}}]}}"#
            )
        };
        let line = r#"{"type": "LineString", "coordinates": [[0,0],[1,1]]}"#;
        let pt = r#"{"type": "Point", "coordinates": [0,0]}"#;
        let flat = r#"{"type": "Polygon", "coordinates": [[[0,0],[1,1],[2,2],[0,0]]]}"#;
        let cases = [
            (f(line, "{}"), "feature 0: LineString is not supported"),
            (f(pt, "{}"), "needs the property"),
            (f(pt, r#"{"rcpso": 3}"#), "needs the property"),
            (
                f(flat, "{}"),
                "feature 0, polygon 0, ring 0: the vertices are collinear",
            ),
            (f("null", "{}"), "no geometry"),
            ("{\n\"type\": 1}".to_string(), "not GeoJSON"),
            ("[1, 2".to_string(), "not GeoJSON"),
        ];
        for (text, want) in cases {
            let e = parse_geojson(&text).unwrap_err().to_string();
            assert!(e.contains(want), "{text}: {e}");
        }
        let two = ROOM.replace("\"goal\"", "\"start\"");
        assert!(
            parse_geojson(&two)
                .unwrap_err()
                .to_string()
                .contains("feature 3: a second start")
        );
    }
}
