//! Work budgets: an optimizer run that would do more work than
//! [`PlanSettings::max_work`] allows is refused before it starts
//! ([`PlanningError::OverBudget`]), instead of running for minutes.
//!
//! Work is counted in *units*, each about one path point computed or one grid value
//! looked at, known from the settings and the corridor's number of links before the
//! run:
//!
//! - RCPSO and basic PSO: particles × iterations × links (each particle evaluates a
//!   path through every link in every iteration);
//! - ACS: grid points (links × points per link) × (ants × iterations + points) for
//!   tabulating the grid's legs and building the tours, plus ants × iterations × links ×
//!   (12 × points + 4) for the local search when it is on (it looks at a link only
//!   when it could move, at most links + 3 × (moves + links) times a tour, and stops
//!   after 4 × links × points moves: `rcpso_optimizer::Acs::move_cap`);
//! - the exact optimum: links (the funnel is linear).
//!
//! On the 2-core development machine (release build) a unit costs 0.3–6 ns of CPU time
//! (RCPSO 6, basic PSO 2, ACS 0.3): on the 2,500-link corridor round a 5,000-vertex
//! circle, RCPSO with the paper's settings (3·10⁷ units) takes 0.2 s, ACS (7.2·10⁸
//! units, a bound its local search stays far below) 0.2–0.3 s (16 s, counted 1.3·10¹⁰,
//! when the local search looked at every link in every sweep).
//!
//! ```
//! use rcpso_plan::{Algorithm, PlanSettings, budget};
//!
//! // The paper's runs on its nine-link corridor.
//! let rcpso = PlanSettings::default();
//! assert_eq!(budget::work(&rcpso, 9), 60 * 200 * 9);
//! let acs = PlanSettings { algorithm: Algorithm::Acs, ..rcpso };
//! assert_eq!(budget::work(&acs, 9), 9 * 11 * (10 * 200 + 11) + 10 * 200 * 9 * (12 * 11 + 4));
//! assert!(budget::check(&acs, 9).is_ok());
//! // Both on 2,500 links are within the default budget; ACS with 2,000 iterations not.
//! assert!(budget::check(&acs, 2_500).is_ok());
//! assert!(budget::check(&rcpso, 2_500).is_ok());
//! let mut long = acs.clone();
//! long.acs.iterations = 2_000;
//! assert!(budget::check(&long, 2_500).is_err());
//! ```

use crate::error::PlanningError;
use crate::settings::{Algorithm, PlanSettings};

/// The default of [`PlanSettings::max_work`]: 10⁹ units, at most about 6 s of CPU time
/// in a release build on the 2-core development machine. The paper's runs need at most
/// 2.6·10⁶ (ACS on the nine-link corridor), RCPSO on a 100-link corridor 1.2·10⁶.
pub const DEFAULT_MAX_WORK: u64 = 1_000_000_000;

/// How [`work`] counts for `algorithm`, in words (for messages).
pub fn formula(algorithm: Algorithm) -> &'static str {
    match algorithm {
        Algorithm::Exact => "links",
        Algorithm::Rcpso | Algorithm::Pso => "particles × iterations × links",
        Algorithm::Acs => {
            "links × points × (ants × iterations + points) + ants × iterations × links × \
             (12 × points + 4) for the local search"
        }
    }
}

/// The work units a run of `settings`' optimizer would do on a corridor of `links`
/// links (saturating at `u64::MAX`).
///
/// # Complexity
/// O(1).
pub fn work(settings: &PlanSettings, links: usize) -> u64 {
    let l = links as u64;
    match settings.algorithm {
        Algorithm::Exact => l,
        Algorithm::Rcpso | Algorithm::Pso => (settings.pso.particles as u64)
            .saturating_mul(settings.pso.iterations as u64)
            .saturating_mul(l),
        Algorithm::Acs => {
            let acs = &settings.acs;
            let k = acs.points as u64;
            let tours = (acs.ants as u64).saturating_mul(acs.iterations as u64);
            let grid = l.saturating_mul(k);
            let search = if acs.local_search {
                tours
                    .saturating_mul(l)
                    .saturating_mul(k.saturating_mul(12).saturating_add(4))
            } else {
                0
            };
            grid.saturating_mul(tours.saturating_add(k))
                .saturating_add(search)
        }
    }
}

/// Refuses a run of `settings`' optimizer on a corridor of `links` links whose
/// [`work`] is over [`PlanSettings::max_work`].
///
/// # Errors
/// [`PlanningError::OverBudget`], with the work, the budget and the formula.
pub fn check(settings: &PlanSettings, links: usize) -> Result<(), PlanningError> {
    let work = work(settings, links);
    if work > settings.max_work {
        return Err(PlanningError::OverBudget {
            algorithm: settings.algorithm,
            links,
            work,
            budget: settings.max_work,
        });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use rcpso_geometry::Point;
    use rcpso_graph::Corridor;

    use super::*;
    use crate::optimize;

    /// A corridor of `n` vertical links of length 180 side by side, as the Dijkstra
    /// corridor round a tiny circle in the middle of the paper's bounds.
    fn long_corridor(n: usize) -> Corridor {
        let links = (0..n)
            .map(|i| {
                let x = 10.0 + 300.0 * i as f64 / n as f64;
                (Point::new(x, 0.0), Point::new(x, 180.0))
            })
            .collect();
        Corridor::new(Point::new(5.0, 90.0), Point::new(315.0, 90.0), links)
    }

    fn acs() -> PlanSettings {
        PlanSettings {
            algorithm: Algorithm::Acs,
            ..PlanSettings::default()
        }
    }

    #[test]
    fn acs_with_2000_iterations_on_2500_links_is_refused_before_it_runs() {
        let corridor = long_corridor(2_500);
        let mut settings = acs();
        settings.acs.iterations = 2_000;
        let err = optimize(&corridor, &settings).unwrap_err();
        let expected = 2_500 * 11 * (20_000 + 11) + 20_000 * 2_500 * (12 * 11 + 4);
        match err {
            PlanningError::OverBudget {
                algorithm,
                links,
                work,
                budget,
            } => {
                assert_eq!(
                    (algorithm, links, work, budget),
                    (Algorithm::Acs, 2_500, expected, DEFAULT_MAX_WORK)
                );
            }
            e => panic!("{e}"),
        }
        let message = optimize(&corridor, &settings).unwrap_err().to_string();
        assert!(message.contains(&expected.to_string()), "{message}");
        assert!(message.contains("1000000000"), "{message}");
        assert!(message.contains("max_work"), "{message}");
    }

    #[test]
    fn a_budget_at_the_work_runs_and_one_below_refuses() {
        let corridor = long_corridor(2_500);
        let mut settings = acs();
        settings.acs.iterations = 1;
        let need = work(&settings, 2_500);
        settings.max_work = need - 1;
        assert!(matches!(
            optimize(&corridor, &settings),
            Err(PlanningError::OverBudget { work, .. }) if work == need
        ));
        settings.max_work = need;
        let (result, _, _) = optimize(&corridor, &settings).unwrap();
        assert_eq!(result.p.len(), 2_500);
        // The local search's tries (those of the plain sweeps, which it counts) stay
        // within the plain sweeps' bound, a try per link and sweep, a sweep per move.
        let cap = rcpso_optimizer::Acs::move_cap(2_500, 11) as u64;
        assert!(result.evaluations <= 10 * 2 * 2_500 * (cap + 2_500 + 1) + 10 + 1);
    }

    #[test]
    fn every_algorithm_counts_and_saturates() {
        let mut s = PlanSettings::default();
        assert_eq!(work(&s, 0), 0);
        assert_eq!(work(&s, 25), 60 * 200 * 25);
        s.algorithm = Algorithm::Pso;
        assert_eq!(work(&s, 25), 60 * 200 * 25);
        s.algorithm = Algorithm::Exact;
        assert_eq!(work(&s, 25), 25);
        s.algorithm = Algorithm::Acs;
        s.acs.local_search = false;
        assert_eq!(work(&s, 25), 25 * 11 * (2_000 + 11));
        s.acs.ants = usize::MAX;
        assert_eq!(work(&s, 25), u64::MAX);
        assert!(check(&s, 25).is_err());
        s.max_work = u64::MAX;
        assert!(check(&s, 25).is_ok());
        for a in [
            Algorithm::Exact,
            Algorithm::Rcpso,
            Algorithm::Pso,
            Algorithm::Acs,
        ] {
            assert!(!formula(a).is_empty());
        }
    }
}
