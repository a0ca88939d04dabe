//! The rules on Cargo.toml files and on ARCHITECTURE.md's `tidy:dependencies` block.

use std::collections::{BTreeMap, BTreeSet};

use anyhow::{Context, Result, anyhow};
use toml::Spanned;
use toml::de::{DeTable, DeValue};

use super::Violation;

/// The dependency tables of a manifest.
const KINDS: [&str; 3] = ["dependencies", "dev-dependencies", "build-dependencies"];

/// What tidy reads from a package's Cargo.toml.
pub(crate) struct Package {
    /// The Cargo.toml's path, relative to the workspace root.
    pub path: String,
    pub name: String,
    /// The line of `name = ...`.
    pub name_line: usize,
    /// Whether it declares a `[[bin]]` target.
    pub has_bin: bool,
    /// Every dependency: its name, its table (one of [`KINDS`]) and its line.
    pub dependencies: Vec<(String, &'static str, usize)>,
}

/// The line (1-based) of byte `offset` in `text`.
fn line_at(text: &str, offset: usize) -> usize {
    text.get(..offset)
        .map_or(1, |head| head.matches('\n').count() + 1)
}

fn get<'t, 'i>(table: &'t DeTable<'i>, key: &str) -> Option<&'t Spanned<DeValue<'i>>> {
    table
        .iter()
        .find(|(k, _)| k.get_ref().as_ref() == key)
        .map(|(_, v)| v)
}

fn get_table<'t, 'i>(table: &'t DeTable<'i>, key: &str) -> Option<&'t DeTable<'i>> {
    get(table, key).and_then(|v| v.get_ref().as_table())
}

/// Whether `table` says `workspace = true`.
fn is_workspace(table: Option<&DeTable<'_>>) -> bool {
    table
        .and_then(|t| get(t, "workspace"))
        .and_then(|w| w.get_ref().as_bool())
        == Some(true)
}

/// The package in the manifest `path` whose text is `text`, and the violations of the rules
/// that need only it: `[lints] workspace = true`, every dependency `name.workspace = true`.
pub(crate) fn read_package(path: &str, text: &str) -> Result<(Package, Vec<Violation>)> {
    let document = DeTable::parse(text).map_err(|e| anyhow!("{path}: {e}"))?;
    let root = document.get_ref();
    let package = get_table(root, "package").with_context(|| format!("{path}: no [package]"))?;
    let name = get(package, "name").with_context(|| format!("{path}: no package name"))?;
    let violation = |line, rule, what: String| Violation {
        path: path.to_string(),
        line,
        rule,
        what,
    };
    let mut violations = Vec::new();
    if !is_workspace(get_table(root, "lints")) {
        let line = get(root, "lints").map_or(1, |l| line_at(text, l.span().start));
        violations.push(violation(
            line,
            "lints",
            "no `[lints] workspace = true`".to_string(),
        ));
    }
    let mut dependencies = Vec::new();
    for kind in KINDS {
        for (key, value) in get_table(root, kind).into_iter().flatten() {
            let (dependency, line) = (key.get_ref().to_string(), line_at(text, key.span().start));
            if !is_workspace(value.get_ref().as_table()) {
                let what = format!(
                    "`{dependency}` in [{kind}] is not `{dependency}.workspace = true` \
                     (versions belong in the root's [workspace.dependencies])"
                );
                violations.push(violation(line, "workspace-dependency", what));
            }
            dependencies.push((dependency, kind, line));
        }
    }
    let package = Package {
        path: path.to_string(),
        name: name.get_ref().as_str().unwrap_or_default().to_string(),
        name_line: line_at(text, name.span().start),
        has_bin: get(root, "bin").is_some(),
        dependencies,
    };
    Ok((package, violations))
}

/// The `members` of the root manifest's `[workspace]`, as written (globs included).
pub(crate) fn workspace_members(text: &str) -> Result<Vec<String>> {
    let document = DeTable::parse(text).map_err(|e| anyhow!("Cargo.toml: {e}"))?;
    let members = get_table(document.get_ref(), "workspace")
        .and_then(|w| get(w, "members"))
        .and_then(|m| m.get_ref().as_array())
        .context("Cargo.toml: no [workspace] members")?;
    Ok(members
        .iter()
        .filter_map(|m| m.get_ref().as_str())
        .map(str::to_string)
        .collect())
}

/// The allowed dependency graph: each package's allowed workspace dependencies with the
/// line stating them, and the packages free to depend on anything.
#[derive(Debug, Default, PartialEq, Eq)]
pub(crate) struct Graph {
    pub allowed: BTreeMap<String, (usize, Vec<String>)>,
    pub free: BTreeSet<String>,
}

/// The info string of the fenced block holding the graph.
const BLOCK: &str = "tidy:dependencies";

/// The graph in `architecture`'s fenced block tagged `tidy:dependencies`: one line
/// `package: dependency dependency ...` per package, and `free: package ...`.
pub(crate) fn read_graph(path: &str, architecture: &str) -> Result<Graph, Violation> {
    let violation = |line, what: String| Violation {
        path: path.to_string(),
        line,
        rule: "dependencies",
        what,
    };
    let mut lines = architecture.lines().enumerate();
    if !lines.any(|(_, l)| l.starts_with("```") && l.contains(BLOCK)) {
        return Err(violation(1, format!("no fenced block tagged `{BLOCK}`")));
    }
    let mut graph = Graph::default();
    let block = lines.take_while(|(_, l)| !l.starts_with("```"));
    for (index, line) in block.filter(|(_, l)| !l.trim().is_empty()) {
        let Some((package, dependencies)) = line.split_once(':') else {
            return Err(violation(
                index + 1,
                format!("`{line}` is not `package: dependencies`"),
            ));
        };
        let dependencies = dependencies.split_whitespace().map(str::to_string);
        match package.trim() {
            "free" => graph.free.extend(dependencies),
            package => {
                graph
                    .allowed
                    .insert(package.to_string(), (index + 1, dependencies.collect()));
            }
        }
    }
    Ok(graph)
}

/// The violations of the dependency rules: every package is in `graph` (or free), every
/// package in `graph` exists, a package's `[dependencies]` and `[build-dependencies]` on
/// workspace packages are allowed by `graph`, its `[dev-dependencies]` too unless on
/// `rcpso-reference`, and every edge stated is one a Cargo.toml uses.
pub(crate) fn check_graph(path: &str, graph: &Graph, packages: &[Package]) -> Vec<Violation> {
    let names: BTreeSet<&str> = packages.iter().map(|p| p.name.as_str()).collect();
    let mut violations = Vec::new();
    let mut at = |path: &str, line, what: String| {
        violations.push(Violation {
            path: path.to_string(),
            line,
            rule: "dependencies",
            what,
        });
    };
    for (package, (line, _)) in &graph.allowed {
        if !names.contains(package.as_str()) {
            at(
                path,
                *line,
                format!("`{package}` is not a workspace package"),
            );
        }
    }
    for package in packages.iter().filter(|p| !graph.free.contains(&p.name)) {
        let Some((line, allowed)) = graph.allowed.get(&package.name) else {
            let what = format!("`{}` is not in {path}'s `{BLOCK}` block", package.name);
            at(&package.path, package.name_line, what);
            continue;
        };
        for (dependency, kind, dep_line) in &package.dependencies {
            let dev_reference = *kind == "dev-dependencies" && dependency == "rcpso-reference";
            if names.contains(dependency.as_str())
                && !allowed.contains(dependency)
                && !dev_reference
            {
                let what = format!(
                    "`{}` may not depend on `{dependency}` ({path}:{line})",
                    package.name
                );
                at(&package.path, *dep_line, what);
            }
        }
        for dependency in allowed {
            if !package.dependencies.iter().any(|(d, _, _)| d == dependency) {
                let what = format!(
                    "states `{}` -> `{dependency}`, but {} has no such dependency",
                    package.name, package.path
                );
                at(path, *line, what);
            }
        }
    }
    violations
}

#[cfg(test)]
mod tests {
    use super::*;

    const ARCHITECTURE: &str = "# A\n\n```text tidy:dependencies\nrcpso-geometry:\n\
        rcpso-graph: rcpso-geometry\nfree: rcpso-benches\n```\n\nrcpso-cli: not in the block\n";

    fn package(name: &str, manifest: &str) -> Package {
        read_package(&format!("{name}/Cargo.toml"), manifest)
            .unwrap()
            .0
    }

    fn rules_at(violations: &[Violation]) -> Vec<(&str, usize, &str)> {
        violations
            .iter()
            .map(|v| (v.path.as_str(), v.line, v.rule))
            .collect()
    }

    fn manifest(name: &str, dependencies: &str) -> String {
        format!("[package]\nname = \"{name}\"\n\n{dependencies}\n[lints]\nworkspace = true\n")
    }

    #[test]
    fn the_graph_is_read_from_its_block_only() {
        let graph = read_graph("A.md", ARCHITECTURE).unwrap();
        assert_eq!(
            graph.allowed["rcpso-graph"],
            (5, vec!["rcpso-geometry".to_string()])
        );
        assert_eq!(graph.allowed["rcpso-geometry"], (4, vec![]));
        assert_eq!(graph.allowed.len(), 2);
        assert!(graph.free.contains("rcpso-benches"));
        let missing = read_graph("A.md", "# A\n```text\nx: y\n```\n").unwrap_err();
        assert_eq!((missing.line, missing.rule), (1, "dependencies"));
        let bad = read_graph("A.md", "```text tidy:dependencies\nx y\n```\n").unwrap_err();
        assert_eq!(bad.line, 2);
    }

    #[test]
    fn a_conforming_graph_has_no_violations() {
        let graph = read_graph("A.md", ARCHITECTURE).unwrap();
        let packages = [
            package(
                "geometry",
                &manifest("rcpso-geometry", "[dependencies]\nserde.workspace = true\n"),
            ),
            package(
                "graph",
                &manifest(
                    "rcpso-graph",
                    "[dependencies]\nrcpso-geometry.workspace = true\n",
                ),
            ),
            package(
                "benches",
                &manifest(
                    "rcpso-benches",
                    "[dependencies]\nrcpso-graph.workspace = true\n",
                ),
            ),
        ];
        assert_eq!(rules_at(&check_graph("A.md", &graph, &packages)), []);
    }

    #[test]
    fn a_forbidden_an_unlisted_and_a_stale_dependency_are_reported() {
        let graph = read_graph("A.md", ARCHITECTURE).unwrap();
        let geometry = "[dependencies]\nserde.workspace = true\nrcpso-graph.workspace = true\n\n\
                        [dev-dependencies]\nrcpso-reference.workspace = true\n";
        let packages = [
            package("geometry", &manifest("rcpso-geometry", geometry)),
            package(
                "graph",
                &manifest(
                    "rcpso-graph",
                    "[dev-dependencies]\nrcpso-cli.workspace = true\n",
                ),
            ),
            package(
                "cli",
                &manifest(
                    "rcpso-cli",
                    "[dependencies]\nrcpso-graph.workspace = true\n",
                ),
            ),
            package("reference", &manifest("rcpso-reference", "")),
        ];
        let violations = check_graph("A.md", &graph, &packages);
        let expected = [
            ("geometry/Cargo.toml", 6, "dependencies"), // rcpso-geometry -> rcpso-graph
            ("graph/Cargo.toml", 5, "dependencies"),    // dev-dependency on rcpso-cli
            ("A.md", 5, "dependencies"),                // rcpso-graph -> rcpso-geometry unused
            ("cli/Cargo.toml", 2, "dependencies"),      // rcpso-cli not in the block
            ("reference/Cargo.toml", 2, "dependencies"),
        ];
        assert_eq!(rules_at(&violations), expected, "{violations:#?}");
        assert!(
            violations[0]
                .what
                .contains("`rcpso-geometry` may not depend on `rcpso-graph`")
        );
        assert!(
            violations[2]
                .what
                .contains("`rcpso-graph` -> `rcpso-geometry`")
        );
    }

    #[test]
    fn versions_outside_the_workspace_and_missing_lints_are_reported() {
        let text = "[package]\nname = \"p\"\n\n[dependencies]\nserde = \"1\"\nrand.workspace = true\n\
                    toml = { version = \"0.9\" }\n\n[dev-dependencies.approx]\nversion = \"0.5\"\n";
        let (package, violations) = read_package("p/Cargo.toml", text).unwrap();
        let expected = [
            ("p/Cargo.toml", 1, "lints"),
            ("p/Cargo.toml", 5, "workspace-dependency"),
            ("p/Cargo.toml", 7, "workspace-dependency"),
            ("p/Cargo.toml", 9, "workspace-dependency"),
        ];
        assert_eq!(rules_at(&violations), expected, "{violations:#?}");
        assert_eq!(
            (package.name.as_str(), package.name_line, package.has_bin),
            ("p", 2, false)
        );
        let text = "[package]\nname = \"p\"\n[lints]\nworkspace = false\n[[bin]]\nname = \"q\"\n";
        let (package, violations) = read_package("p/Cargo.toml", text).unwrap();
        assert_eq!(rules_at(&violations), [("p/Cargo.toml", 3, "lints")]);
        assert!(package.has_bin);
    }

    #[test]
    fn workspace_members_are_read_as_written() {
        let text = "[workspace]\nmembers = [\"crates/*\", \"xtask\"]\n";
        assert_eq!(workspace_members(text).unwrap(), ["crates/*", "xtask"]);
    }
}
