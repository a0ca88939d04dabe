//! The rules on Rust source text: no printing, I/O, unwrap or panics outside tests, and the
//! `// tidy: allow(<rule>) <reason>` marker that lets one line through.

use super::Violation;
use super::lexer::{blank_comments_and_literals, remove_test_items};

/// A rule on non-test source: its name (the one an allow marker names), whether it binds
/// binaries too or only library crates, and the tokens it forbids.
struct Rule {
    name: &'static str,
    everywhere: bool,
    tokens: &'static [&'static str],
    why: &'static str,
}

const RULES: &[Rule] = &[
    Rule {
        name: "unwrap",
        everywhere: true,
        tokens: &[".unwrap()", ".expect("],
        why: "outside tests (use `?` or a typed error)",
    },
    Rule {
        name: "print",
        everywhere: false,
        tokens: &["println!", "print!", "eprintln!", "eprint!", "dbg!"],
        why: "in a library crate (return the text; binaries print)",
    },
    Rule {
        name: "io",
        everywhere: false,
        tokens: &[
            "std::fs",
            "File::",
            "std::io::stdin",
            "std::io::stdout",
            "std::io::stderr",
            "std::env::var",
            "std::env::args",
            "std::process::",
        ],
        why: "in a library crate (file and process I/O belong to binaries)",
    },
    Rule {
        name: "panic",
        everywhere: false,
        tokens: &["panic!", "unreachable!", "todo!", "unimplemented!"],
        why: "in a library crate (return a typed error)",
    },
];

/// The violations of the source rules in the file `path` whose text is `text`, and the
/// lines let through by an allow marker (with its reason as `what`): every rule for a
/// library crate, only those binding everywhere otherwise.
/// Comments, literals and `#[cfg(test)]` items are not looked at.
pub(crate) fn check_source(
    path: &str,
    text: &str,
    library: bool,
) -> (Vec<Violation>, Vec<Violation>) {
    let code = remove_test_items(&blank_comments_and_literals(text));
    let raw: Vec<&str> = text.lines().collect();
    let (mut findings, mut allowances) = (Vec::new(), Vec::new());
    for (index, line) in code.lines().enumerate() {
        for rule in RULES.iter().filter(|r| library || r.everywhere) {
            for token in rule.tokens.iter().filter(|t| contains_token(line, t)) {
                let above = index.checked_sub(1).and_then(|i| raw.get(i));
                let reason = above.and_then(|l| allow_reason(l, rule.name));
                let violation = Violation {
                    path: path.to_string(),
                    line: index + 1,
                    rule: rule.name,
                    what: reason.map_or_else(|| format!("`{token}` {}", rule.why), str::to_string),
                };
                match reason {
                    Some(_) => allowances.push(violation),
                    None => findings.push(violation),
                }
            }
        }
    }
    (findings, allowances)
}

/// Whether `token` occurs in `line` not as the tail of a longer identifier (`print!` is not
/// in `eprint!`, `File::` not in `MapFile::`).
fn contains_token(line: &str, token: &str) -> bool {
    line.match_indices(token).any(|(at, _)| {
        !token.starts_with(|c: char| c.is_alphanumeric())
            || !line[..at].ends_with(|c: char| c.is_alphanumeric() || c == '_')
    })
}

/// The reason of a `// tidy: allow(<rule>) <reason>` marker, if `line` is one for `rule`
/// with a reason that is not empty.
fn allow_reason<'a>(line: &'a str, rule: &str) -> Option<&'a str> {
    let rest = line.trim_start().strip_prefix("// tidy: allow(")?;
    let reason = rest.strip_prefix(rule)?.strip_prefix(')')?.trim();
    (!reason.is_empty()).then_some(reason)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rules_at(text: &str, library: bool) -> Vec<(usize, &'static str)> {
        let (findings, _) = check_source("f.rs", text, library);
        findings.iter().map(|f| (f.line, f.rule)).collect()
    }

    #[test]
    fn printing_io_and_panics_are_found_in_libraries_only() {
        let text = "fn f() {\n    println!(\"x\");\n    let t = std::fs::read(p);\n    \
                    eprint!(\"e\");\n    let a = std::env::args();\n    todo!()\n}\n";
        let expected = [
            (2, "print"),
            (3, "io"),
            (4, "print"),
            (5, "io"),
            (6, "panic"),
        ];
        assert_eq!(rules_at(text, true), expected);
        assert_eq!(rules_at(text, false), []);
        let (findings, _) = check_source("f.rs", text, true);
        assert_eq!(
            findings[0].what,
            "`println!` in a library crate (return the text; binaries print)"
        );
    }

    #[test]
    fn unwrap_and_expect_are_found_everywhere_unwrap_or_is_fine() {
        let text = "let a = x.unwrap();\nlet b = y.unwrap_or(0).max(z.unwrap_or_default());\n\
                    let c = w\n    .expect(\"w\");\nlet d = v.unwrap_or_else(|| 1);\n";
        assert_eq!(rules_at(text, false), [(1, "unwrap"), (4, "unwrap")]);
        assert_eq!(rules_at(text, true), [(1, "unwrap"), (4, "unwrap")]);
    }

    #[test]
    fn tokens_in_strings_comments_tests_and_longer_names_are_not_findings() {
        let text = "/// x.unwrap() in a doc\nfn f() -> &str { \"println!(std::fs)\" } // panic!\n\
                    fn g() { MapFile::new(); my_dbg!(x); }\n\
                    #[cfg(test)]\nmod tests {\n    fn t() { x.unwrap(); println!(); }\n}\n\
                    fn h() { y.unwrap(); }\n";
        assert_eq!(rules_at(text, true), [(8, "unwrap")]);
    }

    #[test]
    fn an_allow_marker_with_a_reason_lets_the_next_line_through() {
        let text = "// tidy: allow(unwrap) the regex is a literal\nlet a = x.unwrap();\n\
                    // tidy: allow(unwrap)\nlet b = x.unwrap();\n\
                    // tidy: allow(print) wrong rule\nlet c = x.unwrap();\n\
                    let d = x.unwrap(); // tidy: allow(unwrap) not above\n";
        let (findings, allowances) = check_source("f.rs", text, false);
        let lines: Vec<usize> = findings.iter().map(|f| f.line).collect();
        assert_eq!(lines, [4, 6, 7]);
        let expected = Violation {
            path: "f.rs".to_string(),
            line: 2,
            rule: "unwrap",
            what: "the regex is a literal".to_string(),
        };
        assert_eq!(allowances, [expected]);
    }
}
