//! The exit-status contract's last two rows: runs over the work budget are refused
//! (exit 2) before they start, and output that cannot be written exits 3.

use std::fs::{File, OpenOptions};
use std::process::{Command, Stdio};

use crate::{rcpso, stderr, stdout, temp_map, workspace};

/// The reliability issue's adversarial map: a 5,000-vertex circle of radius 10⁻³ whose
/// Dijkstra corridor has 2,500 wall links of length ~180 (ACS used to take 20 s on it;
/// 0.2–0.3 s now, within the default budget).
const CORRIDOR_MAP: &str = "crates/cli/tests/it/fixtures/acs-2500-link-corridor.toml";

/// ACS's work on 2,500 links with 10 ants and 11 points per link, local search on.
fn acs_work(iterations: u64) -> u64 {
    let (links, ants, points) = (2_500u64, 10u64, 11u64);
    links * points * (ants * iterations + points) + ants * iterations * links * (12 * points + 4)
}

#[test]
fn acs_with_2000_iterations_on_a_2500_link_corridor_is_refused_with_the_number_and_the_flag() {
    let o = rcpso(&[
        "plan",
        CORRIDOR_MAP,
        "--optimizer",
        "acs",
        "--iterations",
        "2000",
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(o.stdout.is_empty());
    let err = stderr(&o);
    let work = acs_work(2_000);
    assert_eq!(work, 7_350_302_500);
    for needle in [
        "ACS on a corridor of 2500 links".to_string(),
        format!("would do {work} units of work"),
        "over the budget of 1000000000".to_string(),
        format!("raise the budget with --max-work {work}"),
    ] {
        assert!(err.contains(&needle), "{needle:?} not in {err}");
    }
}

#[test]
fn a_budget_at_the_work_runs_and_one_below_is_refused() {
    let work = acs_work(1);
    let run = |budget: u64| {
        rcpso(&[
            "plan",
            CORRIDOR_MAP,
            "--optimizer",
            "acs",
            "--iterations",
            "1",
            "--max-work",
            &budget.to_string(),
            "--json",
        ])
    };
    let o = run(work - 1);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(
        stderr(&o).contains(&format!("would do {work} units")),
        "{}",
        stderr(&o)
    );
    let o = run(work);
    assert!(o.status.success(), "{}", stderr(&o));
    let json: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(json["result"]["p"].as_array().unwrap().len(), 2_500);
    // The swarm on the same corridor is well within the default budget.
    let o = rcpso(&["plan", CORRIDOR_MAP, "--iterations", "20"]);
    assert!(o.status.success(), "{}", stderr(&o));
}

/// The global search stops past the same budget, in its own units, and says how to go
/// on; a budget that suffices plans. `rcpso scen` names the query's line.
#[test]
fn a_global_search_over_the_budget_stops_with_exit_2_and_the_flag() {
    let run = |budget: &str| {
        rcpso(&[
            "plan",
            "maps/paper.toml",
            "--corridor",
            "global",
            "--optimizer",
            "exact",
            "--max-work",
            budget,
        ])
    };
    let o = run("10");
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(o.stdout.is_empty());
    let err = stderr(&o);
    for needle in [
        "maps/paper.toml: the global search stopped after ",
        "units of work (cell vertices looked at) without reaching the goal",
        "over the budget of 10 (max_work)",
        "raise the budget with --max-work (e.g. --max-work 100)",
    ] {
        assert!(err.contains(needle), "{needle:?} not in {err}");
    }
    let o = run("100000");
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stdout(&o).contains("437.7698"), "{}", stdout(&o));
    let scen = temp_map(
        "budget.scen",
        "version 1\n0\tl\t4\t4\t3.5\t0.5\t0.5\t3.5\t5.5355339\n",
    );
    let scen = scen.to_string_lossy().into_owned();
    let o = rcpso(&["scen", "maps/l-corridor.mesh", &scen, "--max-work", "2"]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    let err = stderr(&o);
    assert!(
        err.contains(&format!("{scen}:2: the global search stopped")),
        "{err}"
    );
    let o = rcpso(&["scen", "maps/l-corridor.mesh", &scen]);
    assert!(o.status.success(), "{}", stderr(&o));
}

/// Linux's always-full device: every write fails with "no space left on device".
#[cfg(target_os = "linux")]
fn dev_full() -> File {
    OpenOptions::new()
        .write(true)
        .open("/dev/full")
        .expect("/dev/full opens")
}

#[cfg(target_os = "linux")]
#[test]
fn a_full_disk_on_stdout_exits_3() {
    for args in [
        &["plan", "maps/paper.toml"][..],
        &["plan", "maps/paper.toml", "--json"],
        &["maklink", "maps/paper.toml"],
        &["check", "maps/paper.toml"],
        &["generate", "--obstacles", "5", "--seed", "1"],
    ] {
        let o = Command::new(env!("CARGO_BIN_EXE_rcpso"))
            .args(args)
            .current_dir(workspace())
            .stdout(dev_full())
            .output()
            .unwrap();
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(3), "{args:?}: {err}");
        assert!(err.contains("cannot write to stdout"), "{args:?}: {err}");
        assert!(!err.contains("internal error"), "{args:?}: {err}");
    }
}

#[test]
fn an_svg_that_cannot_be_written_exits_3() {
    let missing = std::env::temp_dir().join("rcpso-no-such-directory/out.svg");
    let mut targets = vec![missing.display().to_string()];
    if cfg!(target_os = "linux") {
        targets.push("/dev/full".to_string());
    }
    for svg in &targets {
        for cmd in ["plan", "maklink"] {
            let o = rcpso(&[cmd, "maps/paper.toml", "--svg", svg]);
            let err = stderr(&o);
            assert_eq!(o.status.code(), Some(3), "{cmd} --svg {svg}: {err}");
            assert!(err.contains(&format!("cannot write {svg}")), "{err}");
        }
    }
}

#[test]
fn a_closed_stdout_pipe_is_success() {
    // More than a pipe buffer of TOML, into a pipe whose reader is gone.
    let mut child = Command::new(env!("CARGO_BIN_EXE_rcpso"))
        .args(["generate", "--obstacles", "3000", "--seed", "1"])
        .current_dir(workspace())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take());
    let o = child.wait_with_output().unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
}
