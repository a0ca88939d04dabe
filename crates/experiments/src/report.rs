//! A [`Reproduction`] as files: `REPORT.md`, CSV tables and curves, JSON records and
//! SVG figures — all built in memory as [`OutputFile`]s, for the caller to write — and
//! [`compare`], which checks freshly built files against committed ones.

use std::fmt::Write as _;

use rcpso_geometry::Point;
use rcpso_optimizer::{
    AcsConfig, Boundary, CrossoverOperator, CrossoverPartner, PsoConfig, RandomFactors,
};
use serde::Serialize;

use crate::chart::{Band, Dots, LegendAt, Line, Panel, Rgb, chart_svg};
use crate::figure::MapFigure;
use crate::record::{Curves, OPTIMUM_TOLERANCE, ScenarioRecord};
use crate::reproduce::{
    GridOptimum, PublishedRow, ReproduceConfig, ReproduceError, Reproduction, ScenarioResult,
    TABLE_I, TABLE_II, ids, published_stable,
};
use crate::study::{CorridorTrial, SizeClass, Study};

/// Lines carrying this marker (run time, machine) are left out by [`compare`].
pub const UNCHECKED: &str = "<!-- unchecked -->";

/// Facts about the run that are not results: they change from run to run and are not
/// compared.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct RunInfo {
    /// The machine (CPU, cores, OS).
    pub machine: String,
    /// Wall-clock time of the run.
    pub run_time: String,
    /// The command that produced the files.
    pub command: String,
    /// Where the map came from (a path, for the report).
    pub map_source: String,
}

/// A file to write, relative to the output folder.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct OutputFile {
    /// Its path relative to the output folder, with `/` separators.
    pub path: String,
    /// Its contents.
    pub contents: String,
    /// Whether [`compare`] checks it (text results are checked; figures are not).
    pub checked: bool,
}

/// Where the figures go, relative to the output folder.
pub const FIGURES: &str = "figures";

/// The random-corridor study's trials, relative to the output folder.
pub const STUDY_CSV: &str = "random-corridors.csv";

/// The random-corridor study's scatter (gap against links), under [`FIGURES`].
pub const STUDY_FIGURE: &str = "random-corridors.svg";

/// The heading of the random-corridor section of `REPORT.md`.
pub const STUDY_HEADING: &str = "## Beyond the paper: RCPSO on random corridors";

const RED: Rgb = (214, 40, 40);
const BLUE: Rgb = (29, 78, 216);
const GREEN: Rgb = (42, 157, 143);
const ORANGE: Rgb = (230, 126, 34);
const GREY: Rgb = (110, 110, 110);
const BLACK: Rgb = (0, 0, 0);

impl Reproduction {
    /// Every output file: `REPORT.md`, `table1.csv`, `table2.csv`, `runs.csv`,
    /// `convergence.csv`, `e_d.csv`, `records.json` and the figures under
    /// [`FIGURES`].
    ///
    /// # Errors
    /// [`ReproduceError::MissingScenario`] if a scenario of the default set is
    /// missing, [`ReproduceError::Chart`] when a figure cannot be drawn,
    /// [`ReproduceError::Json`] when the records cannot be serialized.
    pub fn files(&self, info: &RunInfo) -> Result<Vec<OutputFile>, ReproduceError> {
        let text = |path: &str, contents: String| OutputFile {
            path: path.to_string(),
            contents,
            checked: true,
        };
        let figure = |name: &str, contents: String| OutputFile {
            path: format!("{FIGURES}/{name}"),
            contents,
            checked: false,
        };
        let mut files = vec![
            text("REPORT.md", self.report_md(info)?),
            text("table1.csv", self.table1_csv()?),
            text("table2.csv", self.table2_csv()?),
            text("runs.csv", self.runs_csv()),
            text("convergence.csv", self.convergence_csv()),
            text("e_d.csv", self.e_d_csv()),
            text("records.json", self.records_json()?),
            figure("fig1-maklink.svg", self.fig1()),
            figure("fig2-network.svg", self.fig2()),
            figure("fig4-paths.svg", self.fig4()?),
            figure("fig5-inertia.svg", self.fig5()?),
            figure("fig6-weights.svg", self.fig6()?),
            figure("fig7-algorithms.svg", self.fig7()?),
            figure("fig8-e-d.svg", self.fig8()?),
        ];
        if let Some(study) = &self.study {
            files.push(text(STUDY_CSV, study_csv(study)));
            files.push(figure(
                STUDY_FIGURE,
                study_figure(study, self.paper_study())?,
            ));
        }
        Ok(files)
    }

    fn weight_results(&self) -> Result<[&ScenarioResult; 3], ReproduceError> {
        Ok([
            self.result(ids::RCPSO_W1)?,
            self.result(ids::RCPSO_W2)?,
            self.result(ids::RCPSO_W3)?,
        ])
    }

    fn algorithm_results(&self) -> Result<[&ScenarioResult; 3], ReproduceError> {
        Ok([
            self.result(ids::RCPSO_W1)?,
            self.result(ids::ACS)?,
            self.result(ids::BASIC_PSO)?,
        ])
    }

    fn exact(&self) -> f64 {
        self.setup.dijkstra_optimum.length
    }

    // ----- CSV -----

    fn table1_csv(&self) -> Result<String, ReproduceError> {
        let mut s = String::new();
        s.push_str(&stats_header("weight"));
        for (row, r) in TABLE_I.iter().zip(self.weight_results()?) {
            s.push_str(&stats_line(row.name, Some(row.length), &r.record));
        }
        Ok(s)
    }

    fn table2_csv(&self) -> Result<String, ReproduceError> {
        let mut s = String::new();
        s.push_str(&stats_header("algorithm"));
        let [rcpso, acs, basic] = self.algorithm_results()?;
        let k = self.setup.dijkstra.corridor.dimension();
        let p = csv_p(&vec![0.5; k]);
        let d = self.setup.dijkstra.length;
        let _ = writeln!(
            s,
            "Dijkstra,{},0,{d:.6},{},{d:.6},{d:.6},0.000000,{d:.6},{d:.6},,1,,,{p}",
            TABLE_II[0].length,
            csv_diff(d - TABLE_II[0].length)
        );
        s.push_str(&stats_line(
            "Basic PSO",
            Some(TABLE_II[1].length),
            &basic.record,
        ));
        s.push_str(&stats_line("ACS", Some(TABLE_II[2].length), &acs.record));
        s.push_str(&stats_line(
            "RCPSO",
            Some(TABLE_II[3].length),
            &rcpso.record,
        ));
        let global = self.result(ids::RCPSO_GLOBAL)?;
        s.push_str(&stats_line("RCPSO (global corridor)", None, &global.record));
        let exact = &self.setup.dijkstra_optimum;
        let _ = writeln!(
            s,
            "exact corridor optimum,,,{:.6},,,,,,,,,,,{}",
            exact.length,
            csv_p(&exact.p)
        );
        if let Some(g) = &self.grid_optimum {
            let _ = writeln!(
                s,
                "grid optimum ({} points per link),,,{:.6},,,,,,,,,,,{}",
                g.points,
                g.length,
                csv_p(&g.p)
            );
        }
        let _ = writeln!(
            s,
            "global optimum,,,{:.6},,,,,,,,,,,{}",
            self.setup.global_optimum.length,
            csv_p(&self.setup.global_optimum.p)
        );
        Ok(s)
    }

    fn runs_csv(&self) -> String {
        let mut s = String::from(
            "scenario,seed,length,iterations_to_optimum,iterations_to_final,evaluations,p\n",
        );
        for r in &self.results {
            for run in &r.record.runs {
                let _ = writeln!(
                    s,
                    "{},{},{:.6},{},{},{},{}",
                    r.scenario.id,
                    run.seed,
                    run.length,
                    run.iterations_to_optimum
                        .map_or(String::new(), |i| i.to_string()),
                    run.iterations_to_final,
                    run.evaluations,
                    run.p
                        .iter()
                        .map(|p| format!("{p:.6}"))
                        .collect::<Vec<_>>()
                        .join(" ")
                );
            }
        }
        s
    }

    fn convergence_csv(&self) -> String {
        let mut s = String::from(
            "scenario,iteration,best_median,best_q25,best_q75,best_min,best_max,best_run\n",
        );
        for r in &self.results {
            let c = &r.curves;
            for i in 0..c.len() {
                let _ = writeln!(
                    s,
                    "{},{},{:.6},{:.6},{:.6},{:.6},{:.6},{:.6}",
                    r.scenario.id,
                    i + 1,
                    c.best_median[i],
                    c.best_q25[i],
                    c.best_q75[i],
                    c.best_min[i],
                    c.best_max[i],
                    c.best_run.get(i).copied().unwrap_or(f64::NAN)
                );
            }
        }
        s
    }

    fn e_d_csv(&self) -> String {
        let mut s = String::from("scenario,iteration,E_median,D_median,E_best_run,D_best_run\n");
        for r in &self.results {
            let c = &r.curves;
            for i in 0..c.len() {
                let _ = writeln!(
                    s,
                    "{},{},{:.6},{:.6},{:.6},{:.6}",
                    r.scenario.id,
                    i + 1,
                    c.e_median[i],
                    c.d_median[i],
                    c.e_best_run.get(i).copied().unwrap_or(f64::NAN),
                    c.d_best_run.get(i).copied().unwrap_or(f64::NAN)
                );
            }
        }
        s
    }

    fn records_json(&self) -> Result<String, ReproduceError> {
        #[derive(Serialize)]
        struct Records<'a> {
            map: Option<&'a str>,
            config: &'a ReproduceConfig,
            seeds: Vec<u64>,
            optimum_tolerance: f64,
            dijkstra: &'a rcpso_graph::NetworkPath,
            dijkstra_corridor_optimum: &'a rcpso_graph::CorridorOptimum,
            grid_optimum: &'a Option<GridOptimum>,
            global: &'a rcpso_graph::GlobalPath,
            scenarios: Vec<&'a ScenarioRecord>,
            random_corridors: Option<&'a Study>,
        }
        let records = Records {
            map: self.setup.map.name(),
            config: &self.config,
            seeds: self.config.seeds(),
            optimum_tolerance: OPTIMUM_TOLERANCE,
            dijkstra: &self.setup.dijkstra,
            dijkstra_corridor_optimum: &self.setup.dijkstra_optimum,
            grid_optimum: &self.grid_optimum,
            global: &self.setup.global,
            scenarios: self.results.iter().map(|r| &r.record).collect(),
            random_corridors: self.study.as_ref(),
        };
        let mut s = serde_json::to_string_pretty(&records)?;
        s.push('\n');
        Ok(s)
    }

    // ----- figures -----

    fn fig1(&self) -> String {
        let d = &self.setup.decomposition;
        MapFigure::new(d, self.setup.map.start(), self.setup.map.goal())
            .title(format!(
                "Fig. 1: map with MAKLINK graph ({} free links; 1–{} pinned, the paper's)",
                d.links.len(),
                self.setup.map.pinned_links().len()
            ))
            .to_svg()
    }

    fn fig2(&self) -> String {
        let d = &self.setup.decomposition;
        MapFigure::new(d, self.setup.map.start(), self.setup.map.goal())
            .title(format!(
                "Fig. 2: network graph ({} edges between link midpoints, S and T)",
                self.setup.network_edges.len()
            ))
            .link_numbers(false)
            .network(self.setup.network_edges.clone())
            .to_svg()
    }

    fn fig4(&self) -> Result<String, ReproduceError> {
        let s = &self.setup;
        let best = &self.result(ids::RCPSO_W1)?.record.best;
        let points = s
            .dijkstra
            .corridor
            .points_at(&best.p)
            .map_err(crate::ExperimentError::from)?;
        Ok(
            MapFigure::new(&s.decomposition, s.map.start(), s.map.goal())
                .title("Fig. 4: Dijkstra path, RCPSO path and the global optimum")
                .midpoints(false)
                .dijkstra_path(s.dijkstra.points.clone(), s.dijkstra.length)
                .optimized_path(
                    points,
                    format!(
                        "RCPSO ω1, best of {} seeds (seed {}): {:.4}",
                        self.config.runs, best.seed, best.length
                    ),
                )
                .global_path(s.global.points.clone(), s.global.length)
                .to_svg(),
        )
    }

    fn fig5(&self) -> Result<String, ReproduceError> {
        let n = self.config.rcpso.iterations;
        let names = [
            format!("ω1 = {} (constant)", self.config.w1),
            format!(
                "ω2: linear, Eq. 10 ({} → {})",
                self.config.w_min, self.config.w_max
            ),
            format!(
                "ω3: exponential, Eq. 11 ({} … {})",
                self.config.w_min, self.config.w_max
            ),
        ];
        let lines = self
            .config
            .weights()
            .iter()
            .zip(names)
            .zip([RED, BLUE, GREEN])
            .map(|((w, name), color)| {
                Line::solid(
                    name,
                    color,
                    (1..=n).map(|t| (t as f64, w.weight(t, n))).collect(),
                )
            })
            .collect();
        let panel = Panel {
            title: String::new(),
            x_label: "iteration t".into(),
            y_label: "inertia weight ω".into(),
            x_range: (0.0, n as f64),
            y_range: (0.0, 1.0),
            bands: vec![],
            lines,
            dots: vec![],
            legend: LegendAt::UpperRight,
        };
        Ok(chart_svg(
            "Fig. 5: the three inertia weight schedules",
            &[panel],
            (1, 1),
            (760, 440),
        )?)
    }

    fn fig6(&self) -> Result<String, ReproduceError> {
        let opt = self.exact();
        let results = self.weight_results()?;
        let top = y_top(&results, opt);
        let panels: Vec<Panel> = results
            .iter()
            .zip(TABLE_I)
            .zip(["(a)", "(b)", "(c)"])
            .map(|((r, row), tag)| {
                let mut p = convergence_panel(
                    &format!("{tag} {}", r.scenario.label),
                    &[(*r, RED)],
                    self.config.runs,
                    (opt - 1.0, top),
                );
                p.lines.push(Line::dashed(
                    format!("paper: {:.3}", row.length),
                    GREY,
                    flat(row.length, r.curves.len()),
                ));
                p.lines.push(Line::dashed(
                    format!("exact optimum: {opt:.4}"),
                    BLACK,
                    flat(opt, r.curves.len()),
                ));
                p
            })
            .collect();
        Ok(chart_svg(
            &format!(
                "Fig. 6: convergence of RCPSO under three weights (median, 25–75 % and min–max over {} seeds)",
                self.config.runs
            ),
            &panels,
            (1, 3),
            (1500, 480),
        )?)
    }

    fn fig7(&self) -> Result<String, ReproduceError> {
        let opt = self.exact();
        let [rcpso, acs, basic] = self.algorithm_results()?;
        let all = [rcpso, acs, basic];
        let top = y_top(&all, opt).max(TABLE_II[1].length + 10.0);
        let mut p = convergence_panel(
            "",
            &[(rcpso, RED), (acs, BLUE), (basic, ORANGE)],
            self.config.runs,
            (opt - 1.0, top),
        );
        p.bands.retain(|b| b.opacity > 0.15);
        p.lines.retain(|l| !l.dashed);
        p.lines.push(Line::dashed(
            format!("exact optimum: {opt:.4}"),
            BLACK,
            flat(opt, rcpso.curves.len()),
        ));
        Ok(chart_svg(
            &format!(
                "Fig. 7: RCPSO vs ACS vs basic PSO (median and 25–75 % over {} seeds)",
                self.config.runs
            ),
            &[p],
            (1, 1),
            (900, 540),
        )?)
    }

    fn fig8(&self) -> Result<String, ReproduceError> {
        let opt = self.exact();
        let [rcpso, acs, basic] = self.algorithm_results()?;
        let [w1, w2, w3] = self.weight_results()?;
        let algos = [(rcpso, RED), (acs, BLUE), (basic, ORANGE)];
        let weights = [(w1, RED), (w2, BLUE), (w3, GREEN)];
        let e_panel = |title: &str, set: &[(&ScenarioResult, Rgb)]| {
            let top = set
                .iter()
                .filter_map(|(r, _)| r.curves.e_median.first().copied())
                .fold(opt + 1.0, f64::max);
            curve_panel(
                title,
                "E (Eq. 6)",
                set,
                |c| &c.e_median,
                (opt - 1.0, top + 2.0),
            )
        };
        let d_panel = |title: &str, set: &[(&ScenarioResult, Rgb)]| {
            let top = set
                .iter()
                .flat_map(|(r, _)| r.curves.d_median.iter().copied())
                .fold(1.0, f64::max);
            curve_panel(title, "D (Eq. 7)", set, |c| &c.d_median, (0.0, top * 1.05))
        };
        let panels = [
            e_panel("(a) mean value E, algorithms", &algos),
            d_panel("(b) standard deviation D, algorithms", &algos),
            e_panel("(c) mean value E, RCPSO weights", &weights),
            d_panel("(d) standard deviation D, RCPSO weights", &weights),
        ];
        Ok(chart_svg(
            &format!(
                "Fig. 8: E and D of the best length so far (median over {} seeds)",
                self.config.runs
            ),
            &panels,
            (2, 2),
            (1200, 900),
        )?)
    }

    // ----- REPORT.md -----

    fn report_md(&self, info: &RunInfo) -> Result<String, ReproduceError> {
        let mut s = String::new();
        let n = self.config.runs;
        let exact = self.exact();
        let s0 = &self.setup;
        let [w1, w2, w3] = self.weight_results()?;
        let [rcpso, acs, basic] = self.algorithm_results()?;
        let global_rcpso = self.result(ids::RCPSO_GLOBAL)?;
        let tol = format!("{} %", OPTIMUM_TOLERANCE * 100.0);

        let _ = writeln!(
            s,
            "# Reproduction: \"Robot Path Planning Based on Random Coding Particle Swarm Optimization\"\n"
        );
        let _ = writeln!(
            s,
            "Written by `cargo xtask reproduce`; do not edit by hand. `cargo xtask reproduce --check` \
             recomputes everything and compares it with these files (every number to its printed \
             precision; the figures and the two lines on machine and run time are not compared).\n"
        );
        let _ = writeln!(s, "- Command: `{}` {UNCHECKED}", info.command);
        let _ = writeln!(s, "- Machine: {} {UNCHECKED}", info.machine);
        let _ = writeln!(s, "- Run time: {} {UNCHECKED}", info.run_time);
        let _ = writeln!(
            s,
            "- Seeds: {} per configuration, seeds 0..{} (`ChaCha8Rng::seed_from_u64(seed)`), the same seeds for every configuration.\n",
            n,
            n - 1
        );

        // Summary.
        let _ = writeln!(s, "## Summary\n");
        let _ = writeln!(
            s,
            "- Dijkstra on the network graph: **{:.3}** through the midpoints of {} links (paper: {:.3}, difference {}).",
            s0.dijkstra.length,
            s0.dijkstra.links.len(),
            TABLE_II[0].length,
            signed(s0.dijkstra.length - TABLE_II[0].length, 3)
        );
        let _ = writeln!(
            s,
            "- Exact optimum of that corridor (funnel algorithm): **{exact:.4}**. The paper's RCPSO result, {:.3}, is {:.4} above it{}.",
            TABLE_I[0].length,
            TABLE_I[0].length - exact,
            if TABLE_I[0].length > crate::record::threshold(exact) {
                format!(" (more than {tol}: the paper's run did not reach the optimum)")
            } else {
                String::new()
            }
        );
        for (row, r) in TABLE_I.iter().zip([w1, w2, w3]) {
            let st = &r.record.statistics;
            let _ = writeln!(
                s,
                "- {}: best of {n} **{:.3}** (paper {:.3}, difference {}), median {:.4}; {}/{} runs within {tol} of the exact optimum.",
                r.scenario.label,
                r.record.best.length,
                row.length,
                signed(r.record.best.length - row.length, 3),
                st.median,
                st.at_optimum,
                st.runs
            );
        }
        for (row, r) in [(&TABLE_II[1], basic), (&TABLE_II[2], acs)] {
            let st = &r.record.statistics;
            let _ = writeln!(
                s,
                "- {}: best of {n} **{:.3}**, median {:.3}, worst {:.3} (paper {:.3}: best {}, median {}).",
                r.scenario.label,
                r.record.best.length,
                st.median,
                st.max,
                row.length,
                signed(r.record.best.length - row.length, 3),
                signed(st.median - row.length, 3)
            );
        }
        let speeds: Vec<(&str, Option<f64>)> = TABLE_I
            .iter()
            .zip([w1, w2, w3])
            .map(|(row, r)| (row.name, r.record.statistics.median_iterations_to_optimum))
            .collect();
        let fastest = speeds
            .iter()
            .filter_map(|&(name, it)| it.map(|i| (name, i)))
            .min_by(|a, b| a.1.total_cmp(&b.1));
        let _ = writeln!(
            s,
            "- Convergence (median iteration at which the best length gets within {tol} of the optimum): {}. The paper sees ω1 stable around iteration {}, ω2 around {} and ω3 around {}, ω1 the fastest; {}.",
            speeds
                .iter()
                .map(|(name, it)| format!(
                    "{name} {}",
                    it.map_or("never".to_string(), |i| format!("{i}"))
                ))
                .collect::<Vec<_>>()
                .join(", "),
            published_stable::RCPSO_W1,
            published_stable::RCPSO_W2,
            published_stable::RCPSO_W3,
            match fastest {
                Some((name, _)) if name == TABLE_I[0].name =>
                    "here too ω1 is the fastest".to_string(),
                Some((name, i)) => {
                    let slowest = speeds.iter().filter_map(|&(_, it)| it).fold(i, f64::max);
                    format!(
                        "here {name} is the fastest, and the slowest takes {} iterations more",
                        slowest - i
                    )
                }
                None => "here no weight reaches the optimum".to_string(),
            }
        );
        let _ = writeln!(
            s,
            "- Flat from (median iteration within {tol} of the run's own final length): ACS {} (the paper's, from [18]: about {}), basic PSO {} (paper: about {}), where {}/{} basic PSO runs are at the optimum.",
            acs.record.statistics.median_iterations_to_final,
            published_stable::ACS,
            basic.record.statistics.median_iterations_to_final,
            published_stable::BASIC_PSO,
            basic.record.statistics.at_optimum,
            basic.record.statistics.runs
        );
        if let Some(g) = &self.grid_optimum {
            let on_grid = acs
                .record
                .runs
                .iter()
                .filter(|r| r.length <= g.length * (1.0 + 1e-12))
                .count();
            let _ = writeln!(
                s,
                "- ACS searches the grid of {} values per link, whose best path is {:.4} (dynamic programming, exact on the grid), {:.4} above the exact optimum; {on_grid}/{} ACS runs end on it.",
                g.points,
                g.length,
                g.length - exact,
                acs.record.statistics.runs
            );
        }
        let other_corridor = s0.global.links != s0.dijkstra.links;
        let _ = writeln!(
            s,
            "- Global optimum in the free space: **{:.4}**, {:.4} below the corridor optimum{}. RCPSO in the global path's corridor: best {:.4}, {}/{} runs within {tol}.\n",
            s0.global.length,
            exact - s0.global.length,
            if other_corridor {
                ": it crosses other links than the Dijkstra path, so no optimizer confined to the paper's corridor can find it"
            } else {
                ""
            },
            global_rcpso.record.best.length,
            global_rcpso.record.statistics.at_optimum,
            global_rcpso.record.statistics.runs
        );
        let _ = writeln!(s, "![Fig. 4](figures/fig4-paths.svg)\n");

        // Table I.
        let _ = writeln!(s, "## Table I\n");
        let _ = writeln!(
            s,
            "RCPSO under the three inertia weights, as the paper prints it (length and p to 3 decimals): \
             the paper's row, then our best run of {n} (the shortest; the lowest seed among equals).\n"
        );
        p_table_header(&mut s, "Weight", s0.dijkstra.corridor.dimension());
        for (row, r) in TABLE_I.iter().zip([w1, w2, w3]) {
            p_table_rows(&mut s, row.name, row, &r.record);
        }
        let _ = writeln!(
            s,
            "\nOver all {n} seeds (lengths in m; the yardstick is the exact corridor optimum {exact:.4}):\n"
        );
        stats_table(
            &mut s,
            "Weight",
            &[
                (
                    TABLE_I[0].name,
                    Some(TABLE_I[0].length),
                    w1,
                    Some(published_stable::RCPSO_W1),
                ),
                (
                    TABLE_I[1].name,
                    Some(TABLE_I[1].length),
                    w2,
                    Some(published_stable::RCPSO_W2),
                ),
                (
                    TABLE_I[2].name,
                    Some(TABLE_I[2].length),
                    w3,
                    Some(published_stable::RCPSO_W3),
                ),
            ],
        );
        let _ = writeln!(s, "\n![Fig. 6](figures/fig6-weights.svg)\n");

        // Table II.
        let _ = writeln!(s, "## Table II\n");
        let _ = writeln!(
            s,
            "The algorithms as the paper prints them, with our best run of {n} under each paper row:\n"
        );
        p_table_header(&mut s, "Algorithm", s0.dijkstra.corridor.dimension());
        let k = s0.dijkstra.corridor.dimension();
        let _ = writeln!(
            s,
            "| Dijkstra | paper | {:.3} | | {} |",
            TABLE_II[0].length,
            p_cells(&TABLE_II[0].p)
        );
        let _ = writeln!(
            s,
            "| | ours (midpoints) | {:.3} | {} | {} |",
            s0.dijkstra.length,
            signed(s0.dijkstra.length - TABLE_II[0].length, 3),
            p_cells(&vec![0.5; k])
        );
        p_table_rows(&mut s, TABLE_II[1].name, &TABLE_II[1], &basic.record);
        p_table_rows(&mut s, TABLE_II[2].name, &TABLE_II[2], &acs.record);
        p_table_rows(&mut s, TABLE_II[3].name, &TABLE_II[3], &rcpso.record);
        let _ = writeln!(s, "\nOver all {n} seeds:\n");
        stats_table(
            &mut s,
            "Algorithm",
            &[
                (
                    "Basic PSO",
                    Some(TABLE_II[1].length),
                    basic,
                    Some(published_stable::BASIC_PSO),
                ),
                (
                    "ACS",
                    Some(TABLE_II[2].length),
                    acs,
                    Some(published_stable::ACS),
                ),
                (
                    "RCPSO",
                    Some(TABLE_II[3].length),
                    rcpso,
                    Some(published_stable::RCPSO_W1),
                ),
                ("RCPSO, global corridor", None, global_rcpso, None),
            ],
        );
        let _ = writeln!(s, "\nRows the paper lacks:\n");
        let _ = writeln!(
            s,
            "| Path | Length (m) | vs paper's RCPSO ({:.3}) | p |",
            TABLE_II[3].length
        );
        let _ = writeln!(s, "|---|---|---|---|");
        let _ = writeln!(
            s,
            "| exact optimum of the Dijkstra corridor | {exact:.4} | {} | {} |",
            signed(exact - TABLE_II[3].length, 4),
            p_list(&s0.dijkstra_optimum.p, 5)
        );
        if let Some(g) = &self.grid_optimum {
            let _ = writeln!(
                s,
                "| best path on ACS's grid ({} values per link, dynamic programming) | {:.4} | {} | {} |",
                g.points,
                g.length,
                signed(g.length - TABLE_II[3].length, 4),
                p_list(&g.p, 1)
            );
        }
        let _ = writeln!(
            s,
            "| global optimum (another corridor, {} links) | {:.4} | {} | {} |",
            s0.global.corridor.dimension(),
            s0.global.length,
            signed(s0.global.length - TABLE_II[3].length, 4),
            p_list(&s0.global_optimum.p, 5)
        );
        let _ = writeln!(
            s,
            "| RCPSO ω1 in the global corridor, best of {n} | {:.4} | {} | {} |",
            global_rcpso.record.best.length,
            signed(global_rcpso.record.best.length - TABLE_II[3].length, 4),
            p_list(&global_rcpso.record.best.p, 5)
        );
        let _ = writeln!(s, "\n![Fig. 7](figures/fig7-algorithms.svg)\n");

        // The published p vectors in our corridor.
        let _ = writeln!(s, "## The published p vectors in our corridor\n");
        let _ = writeln!(
            s,
            "Each printed p vector evaluated in our nine-link corridor. The differences from the \
             printed lengths come from p being printed to 3 decimals, except for ACS:\n"
        );
        let _ = writeln!(
            s,
            "| Row | Printed length | Length at the printed p | Difference |"
        );
        let _ = writeln!(s, "|---|---|---|---|");
        let rows = TABLE_I
            .iter()
            .map(|r| (format!("Table I {}", r.name), r))
            .chain(TABLE_II.iter().map(|r| (format!("Table II {}", r.name), r)));
        for (name, row) in rows {
            if let Some(l) = self.length_at(&row.p) {
                let _ = writeln!(
                    s,
                    "| {name} | {:.3} | {l:.4} | {} |",
                    row.length,
                    signed(l - row.length, 4)
                );
            }
        }
        let mut flipped = TABLE_II[2].p;
        flipped[6] = 1.0 - flipped[6];
        if let Some(l) = self.length_at(&flipped) {
            let _ = writeln!(
                s,
                "| Table II ACS, link 7 read the other way (p7 = 1 − 0 = 1) | {:.3} | {l:.4} | {} |",
                TABLE_II[2].length,
                signed(l - TABLE_II[2].length, 4)
            );
        }
        let _ = writeln!(
            s,
            "\n**The ACS row.** The paper copies its ACS result from its reference [18], which orients \
             link 7 the other way round (from (210, 170) to (234, 190)). Printed as is, p7 = 0 puts the \
             path at (234, 190) and gives 476.26 here; read in [18]'s orientation it is p7 = 1 in ours, \
             and the vector is the path the table means. Our ACS row uses our orientation, so its p7 \
             is {:.3} where the paper prints 0.\n",
            acs.record.best.p.get(6).copied().unwrap_or(f64::NAN)
        );
        self.study_md(&mut s);
        self.settings_md(&mut s, info);
        self.figures_md(&mut s);
        Ok(s)
    }

    /// Whether the study ran RCPSO with the paper's settings (those of Table I's ω1).
    fn paper_study(&self) -> bool {
        self.study.as_ref().is_some_and(|study| {
            study.options.rcpso
                == PsoConfig {
                    inertia: rcpso_optimizer::Inertia::Constant { w: self.config.w1 },
                    ..self.config.rcpso
                }
        })
    }

    fn study_md(&self, s: &mut String) {
        let Some(study) = &self.study else {
            return;
        };
        let o = &study.options;
        let r = &o.rcpso;
        let tol = format!("{} %", study.tolerance * 100.0);
        let _ = writeln!(s, "{STUDY_HEADING}\n");
        let paper = self.paper_study();
        let _ = writeln!(
            s,
            "How far do the paper's settings carry beyond its nine links? {} random maps (the map \
             generator's, `rcpso generate`, seeds 0..{}: {} to {} obstacles, rising evenly on a log \
             scale; square bounds of side max(360, 36·√n) for n obstacles; a quarter of the \
             obstacles concave), each decomposed by MAKLINK. The Dijkstra path of a map's network \
             graph gives a corridor of 1 to {} links on {} maps ({} skipped: a corridor with no \
             link or more than {} links). In each corridor, one RCPSO run with {} ({} particles, \
             {} iterations, c1 = {}, c2 = {}, {}, the crossover below; the map's seed as the RCPSO \
             seed) against the corridor's exact optimum (funnel algorithm). The gap is (RCPSO − \
             exact) / exact; *within* means a gap of at most {tol}, ten times the tolerance of the \
             tables above. Every trial is in `{STUDY_CSV}`.\n",
            o.maps,
            o.maps.saturating_sub(1),
            study.obstacles(0),
            study.obstacles(o.maps.saturating_sub(1)),
            o.max_links,
            study.trials.len(),
            study.skipped(),
            o.max_links,
            if paper {
                "the paper's settings, as for Table I's ω1"
            } else {
                "settings other than the paper's"
            },
            r.particles,
            r.iterations,
            r.c1,
            r.c2,
            inertia_text(&r.inertia),
        );
        let _ = writeln!(
            s,
            "| Links | Trials | Within {tol} of the exact optimum | Median gap | Largest gap |"
        );
        let _ = writeln!(s, "|---|---|---|---|---|");
        let row = |s: &mut String, name: String, c: &SizeClass| {
            let within = (c.within * c.trials as f64).round() as usize;
            let _ = writeln!(
                s,
                "| {name} | {} | {within}/{} ({:.0} %) | {} | {} |",
                c.trials,
                c.trials,
                c.within * 100.0,
                gap_percent(c.median_gap),
                gap_percent(c.max_gap)
            );
        };
        for c in &study.classes {
            row(s, format!("{}–{}", c.min_links, c.max_links), c);
        }
        if let Some(all) = &study.overall {
            row(s, format!("all (1–{})", all.max_links), all);
        }
        let _ = writeln!(s);
        let _ = writeln!(s, "{}\n", study_reading(study, &tol, paper));
        let _ = writeln!(s, "![Random corridors]({FIGURES}/{STUDY_FIGURE})\n");
    }

    fn settings_md(&self, s: &mut String, info: &RunInfo) {
        let c = &self.config;
        let s0 = &self.setup;
        let b = &s0.map.bounds();
        let _ = writeln!(s, "## Settings and assumptions\n");
        let _ = writeln!(
            s,
            "- **Map**: `{}` ({}): the paper's six grown obstacles, S = ({}, {}), T = ({}, {}). \
             **Bounds [{}, {}] × [{}, {}]**: the paper prints none; this fits its figure, and every \
             number here is the same for any bounds from 350 to 400.",
            info.map_source,
            s0.map.name().unwrap_or("unnamed"),
            s0.map.start().x,
            s0.map.start().y,
            s0.map.goal().x,
            s0.map.goal().y,
            b.min.x,
            b.max.x,
            b.min.y,
            b.max.y
        );
        let pinned: Vec<String> = s0
            .map
            .pinned_links()
            .iter()
            .enumerate()
            .map(|(i, l)| format!("{}: {} → {}", i + 1, pt(l.from), pt(l.to)))
            .collect();
        let _ = writeln!(
            s,
            "- **The {} pinned links** (the paper lists no links; these are the links of its Dijkstra \
             path, in path order, oriented as its p vectors are, p = 0 at the first point): {}. The \
             rest of the MAKLINK graph is completed shortest-link-first, {} links in all.",
            pinned.len(),
            pinned.join("; "),
            s0.decomposition.links.len()
        );
        let _ = writeln!(
            s,
            "- **Swarms** (the paper's): {} particles, {} iterations, c1 = {}, c2 = {}; ω1 = {} \
             (constant); p in [0, 1] on every link; velocity limit: {}.",
            c.rcpso.particles,
            c.rcpso.iterations,
            c.rcpso.c1,
            c.rcpso.c2,
            c.w1,
            c.rcpso
                .velocity_limit
                .map_or("none".to_string(), |v| format!("{v} of the range"))
        );
        let _ = writeln!(
            s,
            "- **r1 and r2** (Eq. 1; the paper: \"two random number between 0 and 1\"): {}.",
            factors_text(c.rcpso.random_factors)
        );
        let _ = writeln!(
            s,
            "- **ω_min = {}, ω_max = {}** for ω2 and ω3 (our assumption: the paper gives none). ω2 is \
             Eq. 10 exactly as printed, so it *grows* from ω_min to ω_max; ω3 is Eq. 11, falling from \
             ω_max towards ω_min (ω_max/ω_min)^(1/11). t runs from 1 to iter_max (Fig. 5).",
            c.w_min, c.w_max
        );
        let _ = writeln!(
            s,
            "- **RCPSO's crossover** (our choice: the paper names only \"the crossover operator of genetic algorithm\"): {}.",
            crossover_text(&c.rcpso)
        );
        let _ = writeln!(
            s,
            "- **Bounds handling**: RCPSO {}; basic PSO {} (no crossover).",
            boundary_text(c.rcpso.boundary),
            boundary_text(c.basic.boundary)
        );
        let _ = writeln!(
            s,
            "- **ACS** (the paper copies its ACS row from [18] and gives no parameters; ours): {}.",
            acs_text(&c.acs)
        );
        let _ = writeln!(
            s,
            "- **E and D** (Eq. 6, 7): after iteration t, the mean and population standard deviation \
             of L_1..L_t, L_i the best length so far at iteration i. `e_d.csv` holds their median over \
             seeds and the best run's; Fig. 8 plots the median over seeds."
        );
        let _ = writeln!(
            s,
            "- **At the optimum** means within {} % of the corridor's exact optimum; *iterations to \
             get there* is the first iteration whose best length is within that, as a median over \
             the seeds that got there; *flat from* is the first iteration within {} % of the run's own final length, \
             median over seeds (the paper's \"stable solution around the n-th iteration\").",
            OPTIMUM_TOLERANCE * 100.0,
            OPTIMUM_TOLERANCE * 100.0
        );
        let _ = writeln!(
            s,
            "- Everything else (initial velocities, the 16-bit random factors, the \
             tested alternatives and why these choices) is documented in the `rcpso-optimizer` \
             crate docs; the complete settings of every configuration are in `records.json`.\n"
        );
    }

    fn figures_md(&self, s: &mut String) {
        let _ = writeln!(s, "## Figures and files\n");
        for (name, what) in [
            ("fig1-maklink.svg", "Fig. 1: map and MAKLINK links"),
            ("fig2-network.svg", "Fig. 2: network graph"),
            (
                "fig4-paths.svg",
                "Fig. 4: Dijkstra path, RCPSO path, global optimum",
            ),
            ("fig5-inertia.svg", "Fig. 5: the three inertia schedules"),
            (
                "fig6-weights.svg",
                "Fig. 6: convergence under the three weights",
            ),
            ("fig7-algorithms.svg", "Fig. 7: RCPSO vs ACS vs basic PSO"),
            ("fig8-e-d.svg", "Fig. 8: E and D"),
        ] {
            let _ = writeln!(s, "- [{what}]({FIGURES}/{name})");
        }
        if self.study.is_some() {
            let _ = writeln!(
                s,
                "- [Beyond the paper: RCPSO's gap on random corridors]({FIGURES}/{STUDY_FIGURE})"
            );
        }
        let _ = writeln!(s);
        let _ = writeln!(s, "![Fig. 8](figures/fig8-e-d.svg)\n");
        let _ = writeln!(
            s,
            "Data: `table1.csv`, `table2.csv` (the tables), `runs.csv` (every run), \
             `convergence.csv` (best length so far per iteration: median, quartiles, min, max over \
             seeds, and the best run), `e_d.csv` (E and D per iteration), `records.json` (all \
             settings and records){}.",
            if self.study.is_some() {
                format!(
                    ", `{STUDY_CSV}` (the random-corridor study: seed, obstacles, links, RCPSO's \
                     length, the exact optimum, the relative gap)"
                )
            } else {
                String::new()
            }
        );
    }
}

// ----- helpers -----

/// A relative gap as a percentage with 3 decimals ("0.009 %").
fn gap_percent(gap: f64) -> String {
    format!("{} %", unsigned_zero(format!("{:.3}", gap * 100.0)))
}

/// `within` of `c` as a count, "w/n".
fn within_count(c: &SizeClass) -> String {
    format!(
        "{}/{}",
        (c.within * c.trials as f64).round() as usize,
        c.trials
    )
}

/// The reading of the study: what its numbers say, in one paragraph.
fn study_reading(study: &Study, tol: &str, paper: bool) -> String {
    let (Some(first), Some(last)) = (study.classes.first(), study.classes.last()) else {
        return "**Reading.** No map gave a corridor: there is nothing to read.".into();
    };
    let settings = if paper {
        "the paper's settings"
    } else {
        "these settings"
    };
    let span = |c: &SizeClass| format!("{}–{} links", c.min_links, c.max_links);
    let mut s = format!(
        "**Reading.** With {settings}, {} corridors of {} end within {tol} of the exact \
         optimum (median gap {}).",
        within_count(first).replacen('/', " of the ", 1),
        span(first),
        gap_percent(first.median_gap)
    );
    let rest: Vec<String> = study.classes[1..]
        .iter()
        .map(|c| {
            format!(
                "{} at {} (median gap {})",
                within_count(c),
                span(c),
                gap_percent(c.median_gap)
            )
        })
        .collect();
    if !rest.is_empty() {
        let trend = if last.within < first.within && last.median_gap > first.median_gap {
            "RCPSO degrades quickly as the dimension grows"
        } else {
            "RCPSO does not degrade with the dimension here"
        };
        let _ = write!(s, " {trend}: {}.", rest.join(", "));
    }
    let within: Vec<&CorridorTrial> = study
        .trials
        .iter()
        .filter(|t| t.gap() <= study.tolerance)
        .collect();
    match within.iter().map(|t| t.links).max() {
        Some(most) => {
            let beyond_ten = study.trials.iter().filter(|t| t.links > 10).count();
            let within_beyond_ten = within.iter().filter(|t| t.links > 10).count();
            let _ = write!(
                s,
                " The largest corridor solved within {tol} has {most} links; of the {beyond_ten} \
                 corridors of more than 10 links, {within_beyond_ten} end within {tol}."
            );
        }
        None => {
            let _ = write!(s, " No corridor is solved within {tol}.");
        }
    }
    let excess: Vec<f64> = study
        .trials
        .iter()
        .filter(|t| (last.min_links..=last.max_links).contains(&t.links))
        .map(|t| t.rcpso - t.exact)
        .collect();
    if let Some(m) = crate::record::median(&excess) {
        let _ = write!(
            s,
            " On the corridors of {}, RCPSO's paths are a median {m:.1} m longer than the optimum.",
            span(last)
        );
    }
    let _ = write!(
        s,
        " The swarm's size and its iterations are fixed whatever the dimension: enough for the \
         paper's nine-link corridor (Table I), they are not for tens of links, so the accuracy \
         the paper reports does not carry over to larger maps with its settings (larger swarms \
         or more iterations are not tried here). One run per map and {} to {} maps per class: \
         the shares are coarse.",
        study.classes.iter().map(|c| c.trials).min().unwrap_or(0),
        study.classes.iter().map(|c| c.trials).max().unwrap_or(0)
    );
    s
}

/// An inertia schedule in words.
fn inertia_text(inertia: &rcpso_optimizer::Inertia) -> String {
    match *inertia {
        rcpso_optimizer::Inertia::Constant { w } => format!("ω = {w} (constant)"),
        rcpso_optimizer::Inertia::Linear { w_min, w_max } => {
            format!("linear ω (Eq. 10, {w_min} → {w_max})")
        }
        rcpso_optimizer::Inertia::Exponential { w_min, w_max } => {
            format!("exponential ω (Eq. 11, {w_min} … {w_max})")
        }
    }
}

/// The study's scatter: each trial's gap (in %) against its corridor's links, within
/// the tolerance or above it, with the tolerance as a dashed line.
fn study_figure(study: &Study, paper: bool) -> Result<String, crate::chart::ChartError> {
    let point = |t: &&CorridorTrial| (t.links as f64, t.gap().max(0.0) * 100.0);
    let (within, above): (Vec<&CorridorTrial>, Vec<&CorridorTrial>) = study
        .trials
        .iter()
        .partition(|t| t.gap() <= study.tolerance);
    let top = study
        .trials
        .iter()
        .map(|t| t.gap() * 100.0)
        .fold(study.tolerance * 200.0, f64::max)
        * 1.08;
    let x_top = study.options.max_links.max(1) as f64 + 1.0;
    let tol = format!("{} %", study.tolerance * 100.0);
    let panel = Panel {
        title: String::new(),
        x_label: "links in the Dijkstra corridor (dimension)".into(),
        y_label: "gap to the exact optimum (%)".into(),
        x_range: (0.0, x_top),
        y_range: (0.0, top),
        bands: vec![],
        lines: vec![Line::dashed(
            format!("{tol} of the exact optimum"),
            BLACK,
            vec![
                (0.0, study.tolerance * 100.0),
                (x_top, study.tolerance * 100.0),
            ],
        )],
        dots: vec![
            Dots {
                label: format!("within {tol} ({})", within.len()),
                color: GREEN,
                points: within.iter().map(point).collect(),
                radius: 4,
            },
            Dots {
                label: format!("more than {tol} above ({})", above.len()),
                color: RED,
                points: above.iter().map(point).collect(),
                radius: 4,
            },
        ],
        legend: LegendAt::UpperLeft,
    };
    chart_svg(
        &format!(
            "Beyond the paper: RCPSO ({}) on the Dijkstra corridors of {} random maps",
            if paper {
                "the paper's settings"
            } else {
                "other settings"
            },
            study.options.maps
        ),
        &[panel],
        (1, 1),
        (900, 540),
    )
}

/// One row per trial: seed, obstacles, links, RCPSO's length, the exact optimum and the
/// relative gap between them.
fn study_csv(study: &Study) -> String {
    let mut s = String::from("seed,obstacles,links,rcpso,exact,gap\n");
    for t in &study.trials {
        let _ = writeln!(
            s,
            "{},{},{},{:.6},{:.6},{}",
            t.seed,
            t.obstacles,
            t.links,
            t.rcpso,
            t.exact,
            unsigned_zero(format!("{:.8}", t.gap()))
        );
    }
    s
}

/// `text` (a number) without the sign of a negative zero ("-0.000" → "0.000").
fn unsigned_zero(text: String) -> String {
    match text.strip_prefix('-') {
        Some(rest) if rest.chars().all(|c| c == '0' || c == '.') => rest.to_string(),
        _ => text,
    }
}

fn stats_header(first: &str) -> String {
    let mut s = format!(
        "{first},paper_length,best_seed,best_length,best_minus_paper,median,mean,std,min,max,\
         at_optimum,runs,median_iterations_to_optimum,median_iterations_to_final,p\n"
    );
    s = s.replace(",p\n", ",p_best\n");
    s
}

fn stats_line(name: &str, paper: Option<f64>, r: &ScenarioRecord) -> String {
    let st = &r.statistics;
    format!(
        "{name},{},{},{:.6},{},{:.6},{:.6},{:.6},{:.6},{:.6},{},{},{},{},{}\n",
        paper.map_or(String::new(), |p| format!("{p}")),
        r.best.seed,
        r.best.length,
        paper.map_or(String::new(), |p| csv_diff(r.best.length - p)),
        st.median,
        st.mean,
        st.std,
        st.min,
        st.max,
        st.at_optimum,
        st.runs,
        st.median_iterations_to_optimum
            .map_or(String::new(), |i| format!("{i}")),
        st.median_iterations_to_final,
        csv_p(&r.best.p)
    )
}

fn csv_diff(x: f64) -> String {
    let s = format!("{x:.6}");
    if s.trim_start_matches('-')
        .chars()
        .all(|c| c == '0' || c == '.')
    {
        "0.000000".into()
    } else {
        s
    }
}

fn csv_p(p: &[f64]) -> String {
    p.iter()
        .map(|p| format!("{p:.6}"))
        .collect::<Vec<_>>()
        .join(" ")
}

/// `x` with a sign and `digits` decimals, and no "−0.000".
fn signed(x: f64, digits: usize) -> String {
    let s = format!("{x:+.digits$}");
    if s[1..].chars().all(|c| c == '0' || c == '.') {
        format!("±{}", &s[1..])
    } else {
        s.replacen('-', "−", 1)
    }
}

fn pt(p: Point) -> String {
    format!("({}, {})", p.x, p.y)
}

fn p_cells(p: &[f64]) -> String {
    p.iter()
        .map(|p| format!("{p:.3}"))
        .collect::<Vec<_>>()
        .join(" | ")
}

fn p_list(p: &[f64], digits: usize) -> String {
    p.iter()
        .map(|p| format!("{p:.digits$}"))
        .collect::<Vec<_>>()
        .join(", ")
}

fn p_table_header(s: &mut String, first: &str, k: usize) {
    let ph: Vec<String> = (1..=k).map(|i| format!("ph_{i}")).collect();
    let _ = writeln!(
        s,
        "| {first} | Source | Length (m) | Difference | {} |",
        ph.join(" | ")
    );
    let _ = writeln!(s, "|---|---|---|---|{}", "---|".repeat(k));
}

fn p_table_rows(s: &mut String, name: &str, row: &PublishedRow, r: &ScenarioRecord) {
    let _ = writeln!(
        s,
        "| {name} | paper | {:.3} | | {} |",
        row.length,
        p_cells(&row.p)
    );
    let _ = writeln!(
        s,
        "| | ours (seed {}) | {:.3} | {} | {} |",
        r.best.seed,
        r.best.length,
        signed(r.best.length - row.length, 3),
        p_cells(&r.best.p)
    );
}

type StatsRow<'a> = (&'a str, Option<f64>, &'a ScenarioResult, Option<f64>);

fn stats_table(s: &mut String, first: &str, rows: &[StatsRow<'_>]) {
    let _ = writeln!(
        s,
        "| {first} | Paper | Best | Best − paper | Median | Median − paper | Mean | Std | Min | Max | At the optimum | Iterations to get there | Flat from | Paper: stable from |"
    );
    let _ = writeln!(
        s,
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"
    );
    for &(name, paper, r, stable) in rows {
        let st = &r.record.statistics;
        let paper_cell = paper.map_or("—".to_string(), |p| format!("{p:.3}"));
        let diff = |x: f64| paper.map_or("—".to_string(), |p| signed(x - p, 4));
        let _ = writeln!(
            s,
            "| {name} | {paper_cell} | {:.4} | {} | {:.4} | {} | {:.4} | {:.4} | {:.4} | {:.4} | {}/{} ({:.0} %) | {} | {} | {} |",
            r.record.best.length,
            diff(r.record.best.length),
            st.median,
            diff(st.median),
            st.mean,
            st.std,
            st.min,
            st.max,
            st.at_optimum,
            st.runs,
            st.share_at_optimum * 100.0,
            st.median_iterations_to_optimum
                .map_or("never".to_string(), |i| format!("{i}")),
            st.median_iterations_to_final,
            stable.map_or("—".to_string(), |i| format!("~{i}"))
        );
    }
}

fn crossover_text(c: &PsoConfig) -> String {
    let Some(x) = c.crossover else {
        return "none".into();
    };
    let op = match x.operator {
        CrossoverOperator::Blend { alpha } => format!(
            "BLX-α with α = {alpha} (Eshelman & Schaffer 1993; a child coordinate beyond a bound is put on the bound)"
        ),
        CrossoverOperator::Arithmetic => "whole arithmetic crossover".into(),
        CrossoverOperator::Uniform => "uniform crossover".into(),
    };
    let partner = match x.partner {
        CrossoverPartner::GlobalBest => "the global best",
        CrossoverPartner::RandomPersonalBest => "a random other personal best",
    };
    format!(
        "{op}, crossing every personal best with {partner} each iteration; the child replaces the personal best only if strictly shorter"
    )
}

fn factors_text(factors: RandomFactors) -> &'static str {
    match factors {
        RandomFactors::PerParticle => {
            "one pair per particle and iteration, shared by all its coordinates (Eq. 1 as \
             printed: r1 and r2 carry no coordinate index), each from 16 random bits"
        }
        RandomFactors::PerCoordinate => {
            "a pair per particle and coordinate (Kennedy and Eberhart's reading), each from 16 \
             random bits"
        }
    }
}

fn boundary_text(b: Boundary) -> &'static str {
    match b {
        Boundary::Resample => {
            "re-samples a coordinate that leaves [0, 1] uniformly inside it (Eq. 9 with the lower bound added), velocity kept"
        }
        Boundary::Clamp => "clamps a coordinate that leaves [0, 1] to the bound, velocity kept",
    }
}

fn acs_text(a: &AcsConfig) -> String {
    format!(
        "Dorigo & Gambardella's Ant Colony System on the grid of {} values of p per link; {} ants, {} iterations, \
         global decay α = {}, heuristic exponent β = {} (η = 1 / leg length), local decay ρ = {}, q0 = {}, τ0 = {}; \
         pheromone on the {}; local search that moves one coordinate one grid step while that helps: {}",
        a.points,
        a.ants,
        a.iterations,
        a.alpha,
        a.beta,
        a.rho,
        a.q0,
        a.tau0
            .map_or("1 / ((links + 1) · L_greedy)".to_string(), |t| t
                .to_string()),
        match a.pheromone {
            rcpso_optimizer::Pheromone::Points => "points",
            rcpso_optimizer::Pheromone::Legs => "legs (pairs of consecutive points)",
        },
        if a.local_search { "on" } else { "off" }
    )
}

/// A horizontal line over iterations `1..=n`.
fn flat(y: f64, n: usize) -> Vec<(f64, f64)> {
    vec![(1.0, y), (n.max(1) as f64, y)]
}

fn series(v: &[f64]) -> Vec<(f64, f64)> {
    v.iter()
        .enumerate()
        .map(|(i, &y)| ((i + 1) as f64, y))
        .collect()
}

/// A y range top that shows the median from the first iteration on.
fn y_top(results: &[&ScenarioResult], opt: f64) -> f64 {
    results
        .iter()
        .filter_map(|r| r.curves.best_median.first().copied())
        .fold(opt + 5.0, f64::max)
        .min(opt + 80.0)
        .ceil()
        + 2.0
}

fn convergence_panel(
    title: &str,
    set: &[(&ScenarioResult, Rgb)],
    runs: u64,
    y_range: (f64, f64),
) -> Panel {
    let n = set.iter().map(|(r, _)| r.curves.len()).max().unwrap_or(1);
    let mut bands = Vec::new();
    let mut lines = Vec::new();
    for &(r, color) in set {
        let c = &r.curves;
        bands.push(Band {
            color,
            opacity: 0.08,
            points: (0..c.len())
                .map(|i| ((i + 1) as f64, c.best_min[i], c.best_max[i]))
                .collect(),
        });
        bands.push(Band {
            color,
            opacity: 0.25,
            points: (0..c.len())
                .map(|i| ((i + 1) as f64, c.best_q25[i], c.best_q75[i]))
                .collect(),
        });
        let name = if set.len() == 1 {
            format!("median of {runs}")
        } else {
            r.scenario.label.clone()
        };
        lines.push(Line::solid(name, color, series(&c.best_median)));
        lines.push(Line::dashed(
            format!("best run (seed {})", r.record.best.seed),
            color,
            series(&c.best_run),
        ));
    }
    Panel {
        title: title.to_string(),
        x_label: "iteration".into(),
        y_label: "best length so far (m)".into(),
        x_range: (1.0, n.max(2) as f64),
        y_range,
        bands,
        lines,
        dots: vec![],
        legend: LegendAt::UpperRight,
    }
}

fn curve_panel(
    title: &str,
    y_label: &str,
    set: &[(&ScenarioResult, Rgb)],
    pick: impl Fn(&Curves) -> &Vec<f64>,
    y_range: (f64, f64),
) -> Panel {
    let n = set.iter().map(|(r, _)| r.curves.len()).max().unwrap_or(1);
    Panel {
        title: title.to_string(),
        x_label: "iteration".into(),
        y_label: y_label.into(),
        x_range: (1.0, n.max(2) as f64),
        y_range,
        bands: vec![],
        lines: set
            .iter()
            .map(|&(r, color)| {
                Line::solid(r.scenario.label.clone(), color, series(pick(&r.curves)))
            })
            .collect(),
        dots: vec![],
        legend: LegendAt::UpperRight,
    }
}

/// A difference between a committed file and a fresh one.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Difference {
    /// The file, relative to the output folder.
    pub file: String,
    /// The 1-based line number (in the fresh file, or in the committed one where the
    /// fresh file has no such line); `None`: the whole file is missing.
    pub line: Option<usize>,
    /// The committed line (`None`: missing).
    pub committed: Option<String>,
    /// The fresh line (`None`: missing).
    pub fresh: Option<String>,
}

impl std::fmt::Display for Difference {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let Some(l) = self.line else {
            return write!(
                f,
                "{}: not committed (run `cargo xtask reproduce`)",
                self.file
            );
        };
        writeln!(f, "{}:{l}:", self.file)?;
        let none = "(no line)";
        writeln!(
            f,
            "  committed: {}",
            self.committed.as_deref().unwrap_or(none)
        )?;
        write!(f, "  now:       {}", self.fresh.as_deref().unwrap_or(none))?;
        if let (Some(a), Some(b)) = (&self.committed, &self.fresh) {
            let split = |t: &str| -> Vec<String> {
                t.split([',', '|', ' '])
                    .filter(|w| !w.is_empty())
                    .map(str::to_string)
                    .collect()
            };
            let (a, b) = (split(a), split(b));
            if a.len() == b.len() {
                let changed: Vec<String> = a
                    .iter()
                    .zip(&b)
                    .filter(|(x, y)| x != y)
                    .take(6)
                    .map(|(x, y)| format!("{x} → {y}"))
                    .collect();
                write!(f, "\n  changed:   {}", changed.join(", "))?;
            }
        }
        Ok(())
    }
}

/// Compares the checked files of `fresh` with the committed ones that `committed`
/// returns by relative path (`None`: not there). Lines carrying [`UNCHECKED`] are left
/// out on both sides, the rest compared line by line, so every number is compared to
/// the precision it is printed with. Empty when everything matches.
pub fn compare(
    fresh: &[OutputFile],
    committed: &dyn Fn(&str) -> Option<String>,
) -> Vec<Difference> {
    let mut out = Vec::new();
    let keep = |text: &str| -> Vec<(usize, String)> {
        text.lines()
            .enumerate()
            .filter(|(_, l)| !l.contains(UNCHECKED))
            .map(|(i, l)| (i + 1, l.trim_end_matches('\r').to_string()))
            .collect()
    };
    for file in fresh.iter().filter(|f| f.checked) {
        let Some(old) = committed(&file.path) else {
            out.push(Difference {
                file: file.path.clone(),
                line: None,
                committed: None,
                fresh: None,
            });
            continue;
        };
        let (old, new) = (keep(&old), keep(&file.contents));
        for i in 0..old.len().max(new.len()) {
            let (a, b) = (old.get(i), new.get(i));
            if a.map(|x| &x.1) != b.map(|x| &x.1) {
                out.push(Difference {
                    file: file.path.clone(),
                    line: b.or(a).map(|x| x.0),
                    committed: a.map(|x| x.1.clone()),
                    fresh: b.map(|x| x.1.clone()),
                });
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn signed_numbers() {
        assert_eq!(signed(0.2481, 3), "+0.248");
        assert_eq!(signed(-0.2481, 3), "−0.248");
        assert_eq!(signed(-0.00001, 3), "±0.000");
        assert_eq!(csv_diff(-0.0000001), "0.000000");
        assert_eq!(csv_diff(-1.5), "-1.500000");
    }

    #[test]
    fn compare_skips_unchecked_lines_and_unchecked_files() {
        let fresh = vec![
            OutputFile {
                path: "a.md".into(),
                contents: format!("x 1.000\nRun time: 3 s {UNCHECKED}\ny 2\n"),
                checked: true,
            },
            OutputFile {
                path: "f.svg".into(),
                contents: "<svg/>".into(),
                checked: false,
            },
            OutputFile {
                path: "b.csv".into(),
                contents: "1\n".into(),
                checked: true,
            },
        ];
        let same = |p: &str| match p {
            "a.md" => Some(format!("x 1.000\nRun time: 9 s {UNCHECKED}\ny 2\n")),
            _ => None,
        };
        let d = compare(&fresh, &same);
        assert_eq!(d.len(), 1);
        assert_eq!(d[0].file, "b.csv");
        assert!(d[0].to_string().contains("not committed"));
        let other = |p: &str| match p {
            "a.md" => Some("x 1.001\ny 2\nz\n".to_string()),
            _ => Some("1\n".to_string()),
        };
        let d = compare(&fresh, &other);
        assert_eq!(d.len(), 2);
        assert_eq!(d[0].line, Some(1));
        assert_eq!(d[1].fresh, None);
        assert_eq!(d[1].line, Some(3));
        let shown = d[0].to_string();
        assert!(shown.contains("committed: x 1.001"));
        assert!(shown.contains("changed:   1.001 → 1.000"));
    }
}
