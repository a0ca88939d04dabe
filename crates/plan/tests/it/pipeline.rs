//! The pipeline fuzzed by proptest (the stable-toolchain equivalent of the cargo-fuzz
//! targets in `fuzz/`, with the same checks, [`super::invariants`]): the TOML maps of `maps/`
//! (the warehouse and the L-shaped room among them: general free space)
//! and generated maps, mutated — numbers nudged by 1e-9, scaled, negated, set to 0,
//! 1e-300 or 1e300; lines and vertices deleted, duplicated or swapped — and the result
//! run through loader, MAKLINK and every optimizer. `PROPTEST_CASES` raises the count.

use proptest::prelude::*;
use rcpso_plan::geometry::generate::{GenerateOptions, generate_toml};

use super::invariants::{Outcome, check_pipeline, check_text};

/// The seed maps: `maps/` (random-200 is left to the fuzz targets: too slow here) and
/// generated maps of a few obstacles.
fn base(index: usize) -> String {
    match index {
        0 => include_str!("../../../../maps/paper.toml").to_string(),
        1 => include_str!("../../../../maps/concave.toml").to_string(),
        2 => include_str!("../../../../maps/merge.toml").to_string(),
        3 => include_str!("../../../../maps/warehouse.toml").to_string(),
        4 => include_str!("../../../../maps/l-room.toml").to_string(),
        _ => generate_toml(&GenerateOptions {
            obstacles: 2 + index % 7,
            seed: index as u64,
            ..GenerateOptions::default()
        })
        .unwrap(),
    }
}

/// One edit of a map text; the `usize`s pick a number, line or vertex modulo the count.
#[derive(Clone, Debug)]
enum Edit {
    Number(usize, u8),
    DeleteLine(usize),
    DuplicateLine(usize),
    SwapLines(usize, usize),
    DeleteVertex(usize),
    DuplicateVertex(usize),
}

fn edit() -> impl Strategy<Value = Edit> {
    prop_oneof![
        4 => (any::<usize>(), 0..10u8).prop_map(|(i, k)| Edit::Number(i, k)),
        1 => any::<usize>().prop_map(Edit::DeleteLine),
        1 => any::<usize>().prop_map(Edit::DuplicateLine),
        1 => (any::<usize>(), any::<usize>()).prop_map(|(i, j)| Edit::SwapLines(i, j)),
        2 => any::<usize>().prop_map(Edit::DeleteVertex),
        1 => any::<usize>().prop_map(Edit::DuplicateVertex),
    ]
}

/// Byte ranges of the numbers in `text` (outside comments).
fn numbers(text: &str) -> Vec<(usize, usize)> {
    let mut found = Vec::new();
    let mut offset = 0;
    for line in text.split_inclusive('\n') {
        let code = line.split('#').next().unwrap_or("");
        let bytes = code.as_bytes();
        let mut i = 0;
        while i < bytes.len() {
            let starts = bytes[i].is_ascii_digit() || bytes[i] == b'-' || bytes[i] == b'+';
            if starts && (i == 0 || !bytes[i - 1].is_ascii_alphanumeric()) {
                let mut j = i + 1;
                while j < bytes.len() && b"0123456789.eE+-_".contains(&bytes[j]) {
                    j += 1;
                }
                if code[i..j].parse::<f64>().is_ok() {
                    found.push((offset + i, offset + j));
                }
                i = j;
            } else {
                i += 1;
            }
        }
        offset += line.len();
    }
    found
}

/// Byte ranges of the `[x, y]` vertices in `text`, with a following comma and space.
fn vertices(text: &str) -> Vec<(usize, usize)> {
    let mut found = Vec::new();
    let bytes = text.as_bytes();
    for (i, _) in text.match_indices('[') {
        let Some(close) = text[i..].find(']').map(|c| i + c + 1) else {
            continue;
        };
        let inner = &text[i + 1..close - 1];
        if inner.contains('[') || inner.split(',').count() != 2 {
            continue;
        }
        let mut end = close;
        while end < bytes.len() && (bytes[end] == b',' || bytes[end] == b' ') {
            end += 1;
        }
        found.push((i, end));
    }
    found
}

fn nudge(x: f64, kind: u8) -> f64 {
    match kind {
        0 => x + 1e-9,
        1 => x - 1e-9,
        2 => x * 10.0,
        3 => -x,
        4 => 0.0,
        5 => 1e-300,
        6 => 1e300,
        7 => f64::from_bits(x.to_bits() + 1),
        8 => x + 1.0,
        _ => x * 1e-9,
    }
}

fn apply(text: &str, edit: &Edit) -> String {
    let mut lines: Vec<&str> = text.split_inclusive('\n').collect();
    let n = lines.len().max(1);
    let splice = |ranges: Vec<(usize, usize)>, i: usize, with: &dyn Fn(&str) -> String| {
        if ranges.is_empty() {
            return text.to_string();
        }
        let (a, b) = ranges[i % ranges.len()];
        format!("{}{}{}", &text[..a], with(&text[a..b]), &text[b..])
    };
    match *edit {
        Edit::Number(i, kind) => splice(numbers(text), i, &|s| {
            let x: f64 = s.replace('_', "").parse().unwrap();
            format!("{:?}", nudge(x, kind))
        }),
        Edit::DeleteVertex(i) => splice(vertices(text), i, &|_| String::new()),
        Edit::DuplicateVertex(i) => splice(vertices(text), i, &|s| {
            let v = s.trim_end_matches([',', ' ']);
            format!("{v}, {s}")
        }),
        Edit::DeleteLine(i) => {
            if !lines.is_empty() {
                lines.remove(i % n);
            }
            lines.concat()
        }
        Edit::DuplicateLine(i) => {
            if !lines.is_empty() {
                lines.insert(i % n, lines[i % n]);
            }
            lines.concat()
        }
        Edit::SwapLines(i, j) => {
            if !lines.is_empty() {
                lines.swap(i % n, j % n);
            }
            lines.concat()
        }
    }
}

fn mutated(index: usize, edits: &[Edit]) -> String {
    edits.iter().fold(base(index), |text, e| apply(&text, e))
}

#[test]
fn the_seed_maps_plan_soundly() {
    for index in 0..12 {
        let text = base(index);
        assert!(
            matches!(check_pipeline(&text), Ok(Outcome::Planned(_))),
            "map {index}: {:?}\n{text}",
            check_pipeline(&text)
        );
    }
}

#[test]
fn the_mutations_edit_what_they_say() {
    let text = "a = [1.5, -2]\nb = 3 # 4\n";
    assert_eq!(numbers(text).len(), 3);
    assert_eq!(
        apply(text, &Edit::Number(1, 3)),
        "a = [1.5, 2.0]\nb = 3 # 4\n"
    );
    assert_eq!(apply(text, &Edit::DeleteLine(1)), "a = [1.5, -2]\n");
    let map = "v = [[1, 2], [3, 4]]\n";
    assert_eq!(apply(map, &Edit::DeleteVertex(0)), "v = [[3, 4]]\n");
    assert_eq!(
        apply(map, &Edit::DuplicateVertex(1)),
        "v = [[1, 2], [3, 4], [3, 4]]\n"
    );
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: std::env::var("PROPTEST_CASES").ok().and_then(|c| c.parse().ok()).unwrap_or(512),
        ..ProptestConfig::default()
    })]

    #[test]
    fn mutated_maps_plan_soundly_or_are_refused(
        index in 0..16usize,
        edits in prop::collection::vec(edit(), 1..4),
    ) {
        let text = mutated(index, &edits);
        if let Err(e) = check_text(&text) {
            prop_assert!(false, "parser: {e}\n{text}");
        }
        if let Err(e) = check_pipeline(&text) {
            prop_assert!(false, "pipeline: {e}\n{text}");
        }
    }
}

#[test]
fn a_good_share_of_the_mutated_maps_still_plans() {
    // Otherwise the property would test little but the loader's refusals.
    use proptest::strategy::ValueTree;
    use proptest::test_runner::TestRunner;
    let mut runner = TestRunner::deterministic();
    let cases = (0..16usize, prop::collection::vec(edit(), 1..4));
    let planned = (0..300)
        .filter(|_| {
            let (index, edits) = cases.new_tree(&mut runner).unwrap().current();
            matches!(
                check_pipeline(&mutated(index, &edits)),
                Ok(Outcome::Planned(_))
            )
        })
        .count();
    assert!(planned >= 60, "{planned} of 300 planned");
}
