//! Map figures as SVG text: bounds, obstacles, free links with numbers, midpoints, network
//! edges, paths, start and goal — the paper's Figs. 1, 2 and 4.
//!
//! The SVG is built in memory; writing it to a file is the caller's business.

use std::fmt::Write as _;

use rcpso_geometry::{Decomposition, Point};

/// How a path is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stroke {
    /// A solid line.
    Solid,
    /// A dashed line.
    Dashed,
}

/// A path to draw over the map.
#[derive(Clone, Debug)]
struct PathLayer {
    points: Vec<Point>,
    color: &'static str,
    stroke: Stroke,
    label: String,
}

/// A figure of a decomposed map.
#[derive(Clone, Debug)]
pub struct MapFigure<'a> {
    decomposition: &'a Decomposition,
    start: Point,
    goal: Point,
    title: Option<String>,
    link_numbers: bool,
    midpoints: bool,
    network: Vec<(Point, Point)>,
    paths: Vec<PathLayer>,
    width_px: f64,
}

impl<'a> MapFigure<'a> {
    /// A figure of `decomposition` with `start` and `goal`: links numbered from 1 and
    /// midpoints marked, as in the paper's Fig. 1.
    pub fn new(decomposition: &'a Decomposition, start: Point, goal: Point) -> Self {
        MapFigure {
            decomposition,
            start,
            goal,
            title: None,
            link_numbers: true,
            midpoints: true,
            network: Vec::new(),
            paths: Vec::new(),
            width_px: 720.0,
        }
    }

    /// A title over the figure.
    pub fn title(mut self, title: impl Into<String>) -> Self {
        self.title = Some(title.into());
        self
    }

    /// Whether to number the links (from 1, in decomposition order).
    pub fn link_numbers(mut self, on: bool) -> Self {
        self.link_numbers = on;
        self
    }

    /// Whether to mark link midpoints.
    pub fn midpoints(mut self, on: bool) -> Self {
        self.midpoints = on;
        self
    }

    /// Edges of the network graph to draw (the paper's Fig. 2).
    pub fn network(mut self, edges: Vec<(Point, Point)>) -> Self {
        self.network = edges;
        self
    }

    /// A path over the map, with a legend label.
    pub fn path(
        mut self,
        points: Vec<Point>,
        color: &'static str,
        stroke: Stroke,
        label: impl Into<String>,
    ) -> Self {
        self.paths.push(PathLayer {
            points,
            color,
            stroke,
            label: label.into(),
        });
        self
    }

    /// The Dijkstra path through link midpoints, dashed blue (the paper's Fig. 4).
    pub fn dijkstra_path(self, points: Vec<Point>, length: f64) -> Self {
        self.path(
            points,
            "#1d4ed8",
            Stroke::Dashed,
            format!("Dijkstra through midpoints: {length:.4}"),
        )
    }

    /// An optimizer's path, solid red, with its legend label.
    pub fn optimized_path(self, points: Vec<Point>, label: impl Into<String>) -> Self {
        self.path(points, "#d62828", Stroke::Solid, label)
    }

    /// The global optimum, solid green.
    pub fn global_path(self, points: Vec<Point>, length: f64) -> Self {
        self.path(
            points,
            "#2a9d8f",
            Stroke::Solid,
            format!("global optimum: {length:.4}"),
        )
    }

    /// The figure as an SVG document.
    pub fn to_svg(&self) -> String {
        let b = self.decomposition.bounds;
        let (w, h) = b.size();
        let margin = 30.0;
        // Above the map: the title (if any), then one legend line per path, then the
        // margin. Legend line `k` is centred `LEGEND_FIRST + LEGEND_STEP * k` below the
        // title band, so the last one stays a margin away from the map however many
        // paths there are.
        let header = if self.title.is_some() {
            TITLE_BAND
        } else {
            0.0
        };
        let legend = header + LEGEND_STEP * self.paths.len() as f64;
        let scale = self.width_px / w.max(f64::MIN_POSITIVE);
        let width = self.width_px + 2.0 * margin;
        let height = h * scale + 2.0 * margin + legend;
        let top = margin + legend;
        let x = |p: Point| margin + (p.x - b.min.x) * scale;
        let y = |p: Point| top + (b.max.y - p.y) * scale;
        let xy = |p: Point| format!("{:.2},{:.2}", x(p), y(p));
        let mut s = String::new();
        let _ = writeln!(
            s,
            r#"<svg xmlns="http://www.w3.org/2000/svg" width="{width:.0}" height="{height:.0}" viewBox="0 0 {width:.2} {height:.2}" font-family="sans-serif" font-size="11">"#
        );
        let _ = writeln!(s, r#"<rect width="100%" height="100%" fill="white"/>"#);
        if let Some(t) = &self.title {
            let _ = writeln!(
                s,
                r#"<text x="{margin}" y="20" font-size="15">{}</text>"#,
                escape(t)
            );
        }
        let corners = b.corners().map(xy).join(" ");
        let _ = writeln!(
            s,
            r#"<polygon points="{corners}" fill="none" stroke="black" stroke-width="1.5"/>"#
        );
        for o in &self.decomposition.obstacles {
            let pts: Vec<String> = o.vertices().iter().map(|&p| xy(p)).collect();
            let _ = writeln!(
                s,
                r##"<polygon points="{}" fill="#9aa4b1" stroke="#333" stroke-width="1"/>"##,
                pts.join(" ")
            );
        }
        for (a, c) in &self.network {
            let _ = writeln!(
                s,
                r##"<line x1="{:.2}" y1="{:.2}" x2="{:.2}" y2="{:.2}" stroke="#2a9d8f" stroke-width="0.8"/>"##,
                x(*a),
                y(*a),
                x(*c),
                y(*c)
            );
        }
        for (i, l) in self.decomposition.links.iter().enumerate() {
            let _ = writeln!(
                s,
                r##"<line x1="{:.2}" y1="{:.2}" x2="{:.2}" y2="{:.2}" stroke="#6c757d" stroke-width="1"/>"##,
                x(l.from),
                y(l.from),
                x(l.to),
                y(l.to)
            );
            let m = l.midpoint();
            if self.midpoints {
                let _ = writeln!(
                    s,
                    r##"<circle cx="{:.2}" cy="{:.2}" r="2.2" fill="#555"/>"##,
                    x(m),
                    y(m)
                );
            }
            if self.link_numbers {
                let _ = writeln!(
                    s,
                    r##"<text x="{:.2}" y="{:.2}" fill="#333">{}</text>"##,
                    x(m) + 3.0,
                    y(m) - 3.0,
                    i + 1
                );
            }
        }
        for (k, path) in self.paths.iter().enumerate() {
            let pts: Vec<String> = path.points.iter().map(|&p| xy(p)).collect();
            let dash = match path.stroke {
                Stroke::Solid => "",
                Stroke::Dashed => r#" stroke-dasharray="6,4""#,
            };
            let _ = writeln!(
                s,
                r#"<polyline points="{}" fill="none" stroke="{}" stroke-width="2"{dash}/>"#,
                pts.join(" "),
                path.color
            );
            let ly = header + LEGEND_FIRST + LEGEND_STEP * k as f64;
            let _ = writeln!(
                s,
                r#"<line x1="{margin}" y1="{ly:.1}" x2="{:.1}" y2="{ly:.1}" stroke="{}" stroke-width="2"{dash}/><text x="{:.1}" y="{:.1}">{}</text>"#,
                margin + 30.0,
                path.color,
                margin + 36.0,
                ly + 4.0,
                escape(&path.label)
            );
        }
        for (p, name) in [(self.start, "S"), (self.goal, "T")] {
            let _ = writeln!(
                s,
                r##"<circle cx="{:.2}" cy="{:.2}" r="4" fill="#e63946"/><text x="{:.2}" y="{:.2}" font-size="13" font-weight="bold">{name}</text>"##,
                x(p),
                y(p),
                x(p) + 6.0,
                y(p) - 6.0
            );
        }
        s.push_str("</svg>\n");
        s
    }
}

/// Height of the title band at the top of a map figure (title baseline at 20 px).
const TITLE_BAND: f64 = 24.0;
/// Offset of the first legend line's centre below the title band.
const LEGEND_FIRST: f64 = 12.0;
/// Vertical distance between legend lines.
const LEGEND_STEP: f64 = 18.0;

fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

#[cfg(test)]
mod tests {
    use super::*;
    use rcpso_geometry::generate::{GenerateOptions, generate};
    use rcpso_geometry::map::MapOptions;
    use rcpso_geometry::{Map, maklink};

    /// The value of attribute `name` in the SVG element starting at `element`.
    fn attribute(element: &str, name: &str) -> f64 {
        let key = format!(" {name}=\"");
        let from = element.find(&key).unwrap() + key.len();
        let to = from + element[from..].find('"').unwrap();
        element[from..to].parse().unwrap()
    }

    #[test]
    fn legend_fits_between_title_and_map_for_any_number_of_paths() {
        let spec = generate(&GenerateOptions {
            obstacles: 4,
            ..GenerateOptions::default()
        })
        .unwrap();
        let map = Map::from_spec(&spec, "generated", &MapOptions::default())
            .unwrap()
            .map;
        let d = maklink::maklink(&map).unwrap();
        for titled in [false, true] {
            for n in 0..=8 {
                let mut f = MapFigure::new(&d, map.start(), map.goal());
                if titled {
                    f = f.title("A title");
                }
                for k in 0..n {
                    f = f.path(
                        vec![map.start(), map.goal()],
                        "#d62828",
                        Stroke::Solid,
                        format!("path {k}"),
                    );
                }
                let svg = f.to_svg();
                // The map's border is the first polygon; its top edge is its smallest y.
                let key = "<polygon points=\"";
                let border = &svg[svg.find(key).unwrap() + key.len()..];
                let border = &border[..border.find('"').unwrap()];
                let map_top = border
                    .split(' ')
                    .map(|xy| xy.split(',').nth(1).unwrap().parse::<f64>().unwrap())
                    .fold(f64::INFINITY, f64::min);
                // Legend labels: the text elements right after a legend stroke.
                let baselines: Vec<f64> = svg
                    .lines()
                    .filter(|l| l.starts_with("<line x1=\"30\" "))
                    .map(|l| attribute(&l[l.find("<text").unwrap()..], "y"))
                    .collect();
                assert_eq!(baselines.len(), n, "titled {titled}, {n} paths");
                let title_bottom = if titled { 24.0 } else { 0.0 };
                let (ascent, descent) = (11.0, 4.0);
                let mut above = title_bottom;
                for &b in &baselines {
                    assert!(b - ascent >= above, "titled {titled}, {n} paths: {b}");
                    above = b + descent;
                }
                // A clear gap between the last legend line and the map's border.
                assert!(
                    map_top - above >= 20.0,
                    "titled {titled}, {n} paths: legend ends at {above}, map at {map_top}"
                );
                let height = attribute(&svg, "height");
                assert!(height > map_top, "the map is inside the figure");
            }
        }
    }
}
