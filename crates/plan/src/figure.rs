//! Map figures as SVG text: bounds with a scale in map units, obstacles (grown, and as
//! given if known), free links with numbers placed apart, midpoints, network edges,
//! paths, start and goal — the paper's Figs. 1, 2 and 4.
//!
//! The SVG is built in memory; writing it to a file is the caller's business. Every text
//! in it (title, legend labels: a map's name may hold any character) is escaped, so it
//! is well-formed XML 1.0.

mod axes;
mod labels;
mod xml;

use std::fmt::Write as _;

use rcpso_geometry::{Bounds, Decomposition, Map, Point};

use crate::record::PlanRecord;

use axes::Ticks;
use labels::{LabelBox, Px, Scene};
use xml::escape;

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
    outlines: Vec<Vec<Point>>,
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
            outlines: Vec::new(),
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

    /// The figure of `map` with its `decomposition`: start and goal, and, when the robot
    /// has a radius, the obstacles as given drawn with the grown ones (see
    /// [`MapFigure::outlines`]).
    pub fn of_map(map: &Map, decomposition: &'a Decomposition) -> Self {
        let figure = MapFigure::new(decomposition, map.start(), map.goal());
        if map.robot_radius() > 0.0 {
            let outlines = map
                .obstacles_as_given()
                .iter()
                .map(|p| p.vertices().to_vec())
                .collect();
            figure.outlines(outlines)
        } else {
            figure
        }
    }

    /// The paper's Fig. 4 of a planning run (what `rcpso plan --svg` draws): the map, its
    /// links, the Dijkstra path dashed, the optimizer's path solid and, if the record has
    /// it, the global optimum; titled with the map's name, the optimizer and the corridor.
    pub fn of_plan(map: &Map, decomposition: &'a Decomposition, record: &PlanRecord) -> Self {
        let name = map.name().unwrap_or("map");
        let r = record;
        let figure = MapFigure::of_map(map, decomposition)
            .title(format!(
                "{name}: {} in the {} corridor",
                r.optimizer.label(),
                r.corridor.label()
            ))
            .midpoints(false)
            .dijkstra_path(r.dijkstra.points.clone(), r.dijkstra.length)
            .optimized_path(
                r.result.points.clone(),
                format!("{}: {:.4}", r.optimizer.label(), r.result.length),
            );
        match &r.global {
            Some(g) => figure.global_path(g.points.clone(), g.length),
            None => figure,
        }
    }

    /// The obstacles as given, before growing by the robot's radius: drawn as thin dashed
    /// outlines over the grown obstacles (which the decomposition holds), so that the
    /// clearance shows.
    pub fn outlines(mut self, outlines: Vec<Vec<Point>>) -> Self {
        self.outlines = outlines;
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
        // Above the map: the title (if any), then one legend line per path, then the
        // margin. Legend line `k` is centred `LEGEND_FIRST + LEGEND_STEP * k` below the
        // title band, so the last one stays a margin away from the map however many
        // paths there are. Left of the map: the vertical scale's numbers.
        let header = if self.title.is_some() {
            TITLE_BAND
        } else {
            0.0
        };
        let legend = header + LEGEND_STEP * self.paths.len() as f64;
        let scale = self.width_px / w.max(f64::MIN_POSITIVE);
        let x_ticks = Ticks::new(b.min.x, b.max.x, (self.width_px / TICK_SPACING) as usize);
        let y_ticks = Ticks::new(b.min.y, b.max.y, (h * scale / TICK_SPACING) as usize);
        let widest = y_ticks
            .values
            .iter()
            .map(|&v| y_ticks.label(v).chars().count())
            .max()
            .unwrap_or(0);
        let frame = Frame {
            bounds: b,
            left: MARGIN.max(TICK_LENGTH + 4.0 + TICK_CHAR_WIDTH * widest as f64 + 4.0),
            top: MARGIN + legend,
            scale,
        };
        let width = frame.left + self.width_px + MARGIN;
        let height = frame.top + h * scale + MARGIN;
        let margin = frame.left;
        let xy = |p: Point| frame.xy(p);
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
        self.write_axes(&mut s, &frame, &x_ticks, &y_ticks);
        for o in &self.decomposition.obstacles {
            let pts: Vec<String> = o.vertices().iter().map(|&p| xy(p)).collect();
            let _ = writeln!(
                s,
                r##"<polygon points="{}" fill="#9aa4b1" stroke="#333" stroke-width="1"/>"##,
                pts.join(" ")
            );
        }
        for o in &self.outlines {
            let pts: Vec<String> = o.iter().map(|&p| xy(p)).collect();
            let _ = writeln!(
                s,
                r##"<polygon class="outline" points="{}" fill="none" stroke="#111" stroke-width="0.8" stroke-dasharray="3,2"/>"##,
                pts.join(" ")
            );
        }
        for (a, c) in &self.network {
            let _ = writeln!(
                s,
                r##"<line x1="{:.2}" y1="{:.2}" x2="{:.2}" y2="{:.2}" stroke="#2a9d8f" stroke-width="0.8"/>"##,
                frame.x(*a),
                frame.y(*a),
                frame.x(*c),
                frame.y(*c)
            );
        }
        for l in &self.decomposition.links {
            let _ = writeln!(
                s,
                r##"<line x1="{:.2}" y1="{:.2}" x2="{:.2}" y2="{:.2}" stroke="#6c757d" stroke-width="1"/>"##,
                frame.x(l.from),
                frame.y(l.from),
                frame.x(l.to),
                frame.y(l.to)
            );
            let m = l.midpoint();
            if self.midpoints {
                let _ = writeln!(
                    s,
                    r##"<circle cx="{:.2}" cy="{:.2}" r="2.2" fill="#555"/>"##,
                    frame.x(m),
                    frame.y(m)
                );
            }
        }
        if self.link_numbers {
            for (i, label) in self.link_labels(&frame).iter().enumerate() {
                let (cx, cy) = label.centre();
                let _ = writeln!(
                    s,
                    r##"<text class="link" x="{cx:.2}" y="{:.2}" text-anchor="middle" fill="#333">{}</text>"##,
                    cy + labels::BASELINE_BELOW_CENTRE,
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
            let color = escape(path.color);
            let _ = writeln!(
                s,
                r#"<polyline points="{}" fill="none" stroke="{color}" stroke-width="2"{dash}/>"#,
                pts.join(" "),
            );
            let ly = header + LEGEND_FIRST + LEGEND_STEP * k as f64;
            let _ = writeln!(
                s,
                r#"<line class="legend" x1="{margin}" y1="{ly:.1}" x2="{:.1}" y2="{ly:.1}" stroke="{color}" stroke-width="2"{dash}/><text x="{:.1}" y="{:.1}">{}</text>"#,
                margin + 30.0,
                margin + 36.0,
                ly + 4.0,
                escape(&path.label)
            );
        }
        for (p, name) in [(self.start, "S"), (self.goal, "T")] {
            let _ = writeln!(
                s,
                r##"<circle cx="{:.2}" cy="{:.2}" r="4" fill="#e63946"/><text x="{:.2}" y="{:.2}" font-size="13" font-weight="bold">{name}</text>"##,
                frame.x(p),
                frame.y(p),
                frame.x(p) + 6.0,
                frame.y(p) - 6.0
            );
        }
        s.push_str("</svg>\n");
        s
    }

    /// Ticks and numbers along the bottom and left walls, in map units.
    fn write_axes(&self, s: &mut String, frame: &Frame, x_ticks: &Ticks, y_ticks: &Ticks) {
        let b = frame.bounds;
        let (bottom, left) = (frame.y(b.min), frame.x(b.min));
        let mut marks = String::new();
        let mut numbers = String::new();
        for &v in &x_ticks.values {
            let x = frame.x(Point::new(v, b.min.y));
            let _ = write!(marks, "M{x:.2},{bottom:.2}v{TICK_LENGTH}");
            let _ = write!(
                numbers,
                r#"<text x="{x:.2}" y="{:.2}" text-anchor="middle">{}</text>"#,
                bottom + TICK_LENGTH + 11.0,
                escape(&x_ticks.label(v))
            );
        }
        for &v in &y_ticks.values {
            let y = frame.y(Point::new(b.min.x, v));
            let _ = write!(marks, "M{left:.2},{y:.2}h-{TICK_LENGTH}");
            let _ = write!(
                numbers,
                r#"<text x="{:.2}" y="{:.2}" text-anchor="end">{}</text>"#,
                left - TICK_LENGTH - 3.0,
                y + 3.5,
                escape(&y_ticks.label(v))
            );
        }
        let _ = writeln!(
            s,
            r##"<g class="axes" font-size="10" fill="#333"><path d="{marks}" stroke="black" stroke-width="1"/>{numbers}</g>"##
        );
    }

    /// The box of each link's number, placed apart (see [`labels`]).
    fn link_labels(&self, frame: &Frame) -> Vec<LabelBox> {
        let px = |p: Point| (frame.x(p), frame.y(p));
        let links: Vec<(Px, Px)> = self
            .decomposition
            .links
            .iter()
            .map(|l| (px(l.from), px(l.to)))
            .collect();
        let texts: Vec<String> = (1..=links.len()).map(|i| i.to_string()).collect();
        let areas: Vec<Vec<Px>> = self
            .decomposition
            .obstacles
            .iter()
            .map(|o| o.vertices().iter().map(|&p| px(p)).collect())
            .collect();
        let mut lines = links.clone();
        for ring in &areas {
            lines.extend(
                ring.iter()
                    .zip(ring.iter().cycle().skip(1))
                    .map(|(&a, &c)| (a, c)),
            );
        }
        lines.extend(self.network.iter().map(|&(a, c)| (px(a), px(c))));
        for path in &self.paths {
            lines.extend(path.points.windows(2).map(|w| (px(w[0]), px(w[1]))));
        }
        // The start and goal markers with their letters.
        let reserved: Vec<LabelBox> = [self.start, self.goal]
            .iter()
            .map(|&p| {
                let (x, y) = px(p);
                LabelBox {
                    x0: x - 5.0,
                    y0: y - 19.0,
                    x1: x + 16.0,
                    y1: y + 5.0,
                }
            })
            .collect();
        let b = frame.bounds;
        let (x0, y1) = px(b.min);
        let (x1, y0) = px(b.max);
        let scene = Scene {
            frame: LabelBox { x0, y0, x1, y1 },
            lines: &lines,
            areas: &areas,
            reserved: &reserved,
        };
        labels::place(&links, &texts, &scene)
    }
}

/// Where the map lies on the figure: map units to pixels (y up to y down).
struct Frame {
    bounds: Bounds,
    left: f64,
    top: f64,
    scale: f64,
}

impl Frame {
    fn x(&self, p: Point) -> f64 {
        self.left + (p.x - self.bounds.min.x) * self.scale
    }

    fn y(&self, p: Point) -> f64 {
        self.top + (self.bounds.max.y - p.y) * self.scale
    }

    fn xy(&self, p: Point) -> String {
        format!("{:.2},{:.2}", self.x(p), self.y(p))
    }
}

/// Margin round the map (more on the left when the scale's numbers need it).
const MARGIN: f64 = 30.0;
/// Height of the title band at the top of a map figure (title baseline at 20 px).
const TITLE_BAND: f64 = 24.0;
/// Offset of the first legend line's centre below the title band.
const LEGEND_FIRST: f64 = 12.0;
/// Vertical distance between legend lines.
const LEGEND_STEP: f64 = 18.0;
/// Least distance between ticks of the scale, in pixels.
const TICK_SPACING: f64 = 60.0;
/// Length of a tick, outwards from the wall.
const TICK_LENGTH: f64 = 4.0;
/// Width of a character of the scale's numbers (10 px sans-serif).
const TICK_CHAR_WIDTH: f64 = 6.0;

#[cfg(test)]
mod tests;
