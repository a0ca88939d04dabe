//! End-to-end tests of the `rcpso` binary (one test binary for the crate).

use std::path::PathBuf;
use std::process::{Command, Output};

fn rcpso(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_rcpso"))
        .args(args)
        .current_dir(workspace())
        .output()
        .expect("the binary runs")
}

fn workspace() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn temp_map(name: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("rcpso-cli-tests-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

#[test]
fn check_paper_map() {
    let o = rcpso(&["check", "maps/paper.toml"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = stdout(&o);
    assert!(
        out.contains("6 (0 merged from several), 23 vertices"),
        "{out}"
    );
    assert!(out.contains("pinned links: 9"), "{out}");
}

#[test]
fn maklink_json_has_the_documented_shape() {
    let o = rcpso(&["maklink", "maps/paper.toml", "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let links = v["links"].as_array().unwrap();
    assert_eq!(links.len(), 25);
    assert_eq!(links[0]["from"], serde_json::json!([40.0, 288.0]));
    assert_eq!(links[0]["to"], serde_json::json!([238.0, 311.0]));
    assert_eq!(links[0]["kind"], "pinned");
    let kinds: Vec<&str> = links.iter().map(|l| l["kind"].as_str().unwrap()).collect();
    assert!(kinds.contains(&"wall") && kinds.contains(&"obstacle"));
    assert_eq!(v["obstacles"].as_array().unwrap().len(), 6);
    assert!(v["cells"].as_array().unwrap().len() > 10);
    assert_eq!(v["cells"][0][0].as_array().unwrap().len(), 2);
}

#[test]
fn maklink_svg_draws_every_link() {
    let svg = std::env::temp_dir().join(format!("rcpso-cli-{}.svg", std::process::id()));
    let o = rcpso(&["maklink", "maps/paper.toml", "--svg", svg.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(text.starts_with("<svg"));
    assert_eq!(text.matches("<line").count(), 25, "one line per link");
    assert_eq!(
        text.matches("<polygon").count(),
        7,
        "bounds and six obstacles"
    );
}

#[test]
fn bad_input_exits_2_with_the_place() {
    let path = temp_map(
        "bad.toml",
        "start = [1, 1]\ngoal = [9, 9]\n[bounds]\nmin = [0, 0]\nmax = [10, 10]\n\
         [[obstacle]]\nvertices = [[2, 2], [4, 2], [3, 2]]\n",
    );
    let o = rcpso(&["check", path.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    let err = stderr(&o);
    assert!(err.contains("bad.toml"), "{err}");
    assert!(err.contains("obstacle 0"), "{err}");
    assert!(!err.contains("panicked"), "{err}");
}

#[test]
fn missing_file_exits_2() {
    let o = rcpso(&["maklink", "no/such/map.toml"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("no/such/map.toml"));
}

#[test]
fn garbage_never_panics() {
    let inputs = [
        "",
        "start = ",
        "start = [1, 2, 3]\n",
        "start = [nan, 1]\ngoal = [1, 1]\n[bounds]\nmin = [0, 0]\nmax = [1, 1]\n",
        "start = [1, 1]\ngoal = [2, 2]\n[bounds]\nmin = [5, 5]\nmax = [0, 0]\n",
        "start = [1, 1]\ngoal = [9, 9]\n[bounds]\nmin = [0, 0]\nmax = [10, 10]\n\
         [[pinned_link]]\nfrom = [3, 3]\nto = [4, 4]\n",
        "\u{0}\u{1}\u{2}",
    ];
    for (i, text) in inputs.iter().enumerate() {
        let path = temp_map(&format!("garbage-{i}.toml"), text);
        for cmd in ["check", "maklink"] {
            let o = rcpso(&[cmd, path.to_str().unwrap()]);
            assert_eq!(
                o.status.code(),
                Some(2),
                "{cmd} on {text:?}: {}",
                stderr(&o)
            );
        }
    }
}

#[test]
fn generate_is_deterministic_and_valid() {
    let a = rcpso(&["generate", "--obstacles", "30", "--seed", "5"]);
    let b = rcpso(&["generate", "--obstacles", "30", "--seed", "5"]);
    let c = rcpso(&["generate", "--obstacles", "30", "--seed", "6"]);
    assert!(a.status.success(), "{}", stderr(&a));
    assert_eq!(a.stdout, b.stdout);
    assert_ne!(a.stdout, c.stdout);
    let path = temp_map("generated.toml", &stdout(&a));
    let o = rcpso(&["maklink", path.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
}

#[test]
fn bad_arguments_exit_2() {
    let o = rcpso(&["generate", "--obstacles", "many", "--seed", "1"]);
    assert_eq!(o.status.code(), Some(2));
    let o = rcpso(&[
        "generate",
        "--obstacles",
        "3",
        "--seed",
        "1",
        "--concave-share",
        "2",
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
}

#[test]
fn plan_json_reproduces_the_paper_numbers() {
    let o = rcpso(&[
        "plan",
        "maps/paper.toml",
        "--optimizer",
        "exact",
        "--json",
        "--global",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["map"], "paper");
    assert_eq!(v["corridor"], "dijkstra");
    assert_eq!(v["optimizer"], "exact");
    let dijkstra = v["dijkstra"]["length"].as_f64().unwrap();
    assert!((dijkstra - 507.6919).abs() < 1e-3, "{dijkstra}");
    assert_eq!(v["dijkstra"]["links"].as_array().unwrap().len(), 9);
    let exact = v["result"]["length"].as_f64().unwrap();
    assert!((exact - 439.0011).abs() < 5e-4, "{exact}");
    let points = v["result"]["points"].as_array().unwrap();
    assert_eq!(points[0], serde_json::json!([15.0, 335.0]));
    assert_eq!(points[points.len() - 1], serde_json::json!([315.0, 35.0]));
    assert_eq!(v["result"]["p"].as_array().unwrap().len(), 9);
    let global = v["global"]["length"].as_f64().unwrap();
    assert!((global - 437.7698).abs() < 5e-4, "{global}");
}

#[test]
fn plan_with_each_optimizer_reports_convergence_and_statistics() {
    for optimizer in ["rcpso", "pso", "acs"] {
        let o = rcpso(&[
            "plan",
            "maps/paper.toml",
            "--optimizer",
            optimizer,
            "--seed",
            "3",
            "--iterations",
            "40",
            "--json",
        ]);
        assert!(o.status.success(), "{optimizer}: {}", stderr(&o));
        let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        assert_eq!(
            v["convergence"].as_array().unwrap().len(),
            40,
            "{optimizer}"
        );
        assert_eq!(v["statistics"]["E"].as_array().unwrap().len(), 40);
        assert_eq!(v["statistics"]["D"].as_array().unwrap().len(), 40);
        assert!(v["result"]["evaluations"].as_u64().unwrap() > 0);
        let length = v["result"]["length"].as_f64().unwrap();
        let optimum = v["corridor_optimum"].as_f64().unwrap();
        assert!(
            length >= optimum - 1e-9 && length < 507.7,
            "{optimizer}: {length}"
        );
    }
}

#[test]
fn plan_random_factors_per_coordinate_differ_and_reach_439_0011() {
    let length = |factors: &str| {
        let o = rcpso(&[
            "plan",
            "maps/paper.toml",
            "--random-factors",
            factors,
            "--seed",
            "2",
            "--json",
        ]);
        assert!(o.status.success(), "{factors}: {}", stderr(&o));
        let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        // The record says which reading ran, with the rest of the swarm's settings.
        assert_eq!(v["pso"]["random_factors"], factors.replace('-', "_"));
        assert_eq!(v["pso"]["particles"], 60);
        assert!(v.get("acs").is_none());
        (
            v["result"]["length"].as_f64().unwrap(),
            v["convergence"].clone(),
        )
    };
    let (coordinate, coordinate_curve) = length("per-coordinate");
    let (particle, particle_curve) = length("per-particle");
    assert!((coordinate - 439.0011).abs() < 1e-3, "{coordinate}");
    assert!((particle - 439.0011).abs() < 1e-3, "{particle}");
    assert_ne!(coordinate_curve, particle_curve);
    let o = rcpso(&["plan", "maps/paper.toml", "--random-factors", "per-link"]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
}

#[test]
fn plan_is_deterministic_for_a_seed() {
    let run = || {
        let o = rcpso(&["plan", "maps/paper.toml", "--seed", "11", "--json"]);
        let mut v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        v["result"]["elapsed_ms"] = serde_json::Value::Null;
        v
    };
    assert_eq!(run(), run());
}

#[test]
fn plan_global_corridor_reaches_the_global_optimum() {
    let o = rcpso(&[
        "plan",
        "maps/paper.toml",
        "--corridor",
        "global",
        "--optimizer",
        "exact",
        "--json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let length = v["result"]["length"].as_f64().unwrap();
    assert!((length - 437.7698).abs() < 5e-4, "{length}");
}

#[test]
fn plan_unreachable_goal_exits_2() {
    // A goal boxed in by a ring of four obstacles that touch: they merge and the hole is
    // filled, so the goal is inside an obstacle; a goal in a pocket that the walls close
    // is the other way to be unreachable.
    let path = temp_map(
        "unreachable.toml",
        "start = [1, 1]\ngoal = [5, 5]\n[bounds]\nmin = [0, 0]\nmax = [10, 10]\n\
         [[obstacle]]\nvertices = [[3, 3], [7, 3], [7, 4], [3, 4]]\n\
         [[obstacle]]\nvertices = [[3, 6], [7, 6], [7, 7], [3, 7]]\n\
         [[obstacle]]\nvertices = [[3, 4], [4, 4], [4, 6], [3, 6]]\n\
         [[obstacle]]\nvertices = [[6, 4], [7, 4], [7, 6], [6, 6]]\n",
    );
    let o = rcpso(&["plan", path.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    let err = stderr(&o);
    assert!(
        err.contains("no collision-free path from start to goal"),
        "{err}"
    );
    assert!(err.contains("unreachable.toml"), "{err}");
    assert!(!err.contains("panicked"));
}

#[test]
fn plan_bad_settings_exit_2() {
    let o = rcpso(&["plan", "maps/paper.toml", "--particles", "0"]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    let o = rcpso(&[
        "plan",
        "maps/paper.toml",
        "--inertia",
        "exponential",
        "--w-min",
        "0",
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
}

#[test]
fn plan_without_obstacles_is_the_straight_segment() {
    let path = temp_map(
        "empty.toml",
        "start = [1, 1]\ngoal = [9, 5]\n[bounds]\nmin = [0, 0]\nmax = [10, 10]\n",
    );
    for optimizer in ["rcpso", "pso", "acs", "exact"] {
        let o = rcpso(&[
            "plan",
            path.to_str().unwrap(),
            "--optimizer",
            optimizer,
            "--json",
        ]);
        assert!(o.status.success(), "{optimizer}: {}", stderr(&o));
        let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        let length = v["result"]["length"].as_f64().unwrap();
        assert!(
            (length - 80f64.sqrt()).abs() < 1e-12,
            "{optimizer}: {length}"
        );
        assert_eq!(v["result"]["points"].as_array().unwrap().len(), 2);
    }
}
