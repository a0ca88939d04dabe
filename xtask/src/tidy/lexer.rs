//! Just enough of a Rust lexer for the source rules: comments and literals blanked, then
//! `#[cfg(test)]` items removed. Both keep every newline, so line numbers stay those of the
//! original text.

/// `text` with every comment (`//`, `///`, `//!`, nested `/* */`) and every string, raw
/// string, byte string and char literal replaced by spaces; newlines are kept.
pub(crate) fn blank_comments_and_literals(text: &str) -> String {
    let chars: Vec<char> = text.chars().collect();
    let mut out = String::with_capacity(text.len());
    let mut i = 0;
    while i < chars.len() {
        match comment_end(&chars, i).or_else(|| literal_end(&chars, i)) {
            Some(end) => {
                out.extend(chars[i..end].iter().map(|&c| hide(c)));
                i = end;
            }
            None => {
                out.push(chars[i]);
                i += 1;
            }
        }
    }
    out
}

/// `code` (already blanked) with every item under `#[cfg(test)]` replaced by spaces: from
/// the attribute to the `}` closing the item's body or to its `;`. Everything, if the file
/// starts with `#![cfg(test)]`.
pub(crate) fn remove_test_items(code: &str) -> String {
    const ATTRIBUTE: &str = "#[cfg(test)]";
    if code.contains("#![cfg(test)]") {
        return code.chars().map(hide).collect();
    }
    let bytes = code.as_bytes();
    let mut ranges = Vec::new();
    let mut from = 0;
    while let Some(found) = code[from..].find(ATTRIBUTE) {
        let start = from + found;
        let mut end = code.len();
        let mut depth = 0usize;
        for (k, &b) in bytes.iter().enumerate().skip(start + ATTRIBUTE.len()) {
            match b {
                b'(' | b'[' | b'{' => depth += 1,
                b')' | b']' => depth = depth.saturating_sub(1),
                b'}' => {
                    depth = depth.saturating_sub(1);
                    if depth == 0 {
                        end = k + 1;
                        break;
                    }
                }
                b';' if depth == 0 => {
                    end = k + 1;
                    break;
                }
                _ => {}
            }
        }
        ranges.push(start..end);
        from = end;
    }
    blank(code, &ranges)
}

/// `code` with the characters in `ranges` (byte ranges) hidden.
fn blank(code: &str, ranges: &[std::ops::Range<usize>]) -> String {
    let hidden = |at: usize| ranges.iter().any(|r| r.contains(&at));
    code.char_indices()
        .map(|(at, c)| if hidden(at) { hide(c) } else { c })
        .collect()
}

/// A space for `c`, but a newline stays one (so lines keep their numbers).
fn hide(c: char) -> char {
    if c == '\n' { c } else { ' ' }
}

fn is_ident(c: char) -> bool {
    c.is_alphanumeric() || c == '_'
}

/// The end (exclusive) of the comment starting at `i`, if one does.
fn comment_end(chars: &[char], i: usize) -> Option<usize> {
    let at = |k: usize| chars.get(k).copied();
    match (at(i), at(i + 1)) {
        (Some('/'), Some('/')) => Some(
            (i..chars.len())
                .find(|&k| chars[k] == '\n')
                .unwrap_or(chars.len()),
        ),
        (Some('/'), Some('*')) => {
            let (mut depth, mut k) = (0usize, i);
            while k < chars.len() {
                match (chars[k], at(k + 1)) {
                    ('/', Some('*')) => (depth, k) = (depth + 1, k + 2),
                    ('*', Some('/')) => {
                        (depth, k) = (depth - 1, k + 2);
                        if depth == 0 {
                            return Some(k);
                        }
                    }
                    _ => k += 1,
                }
            }
            Some(chars.len())
        }
        _ => None,
    }
}

/// The end (exclusive) of the string, raw string or char literal (with its `b`, `c`, `r`,
/// `br`, `cr` prefix) starting at `i`, if one does. A lifetime or label (`'a`) is none.
fn literal_end(chars: &[char], i: usize) -> Option<usize> {
    let at = |k: usize| chars.get(k).copied();
    if i > 0 && is_ident(chars[i - 1]) {
        return None; // inside an identifier or a number
    }
    let mut j = i;
    if matches!(at(j), Some('b' | 'c')) {
        j += 1;
    }
    if at(j) == Some('r') {
        let hashes = chars[j + 1..].iter().take_while(|&&c| c == '#').count();
        let open = j + 1 + hashes;
        if at(open) != Some('"') {
            return None; // `r#ident` or an identifier
        }
        let closes = |k: usize| chars[k] == '"' && (1..=hashes).all(|h| at(k + h) == Some('#'));
        return Some(
            (open + 1..chars.len())
                .find(|&k| closes(k))
                .map_or(chars.len(), |k| k + 1 + hashes),
        );
    }
    match at(j) {
        Some('"') => {
            let mut k = j + 1;
            while k < chars.len() {
                match chars[k] {
                    '\\' => k += 2,
                    '"' => return Some(k + 1),
                    _ => k += 1,
                }
            }
            Some(chars.len())
        }
        Some('\'') if at(j + 1) == Some('\\') => {
            // '\n', '\'', '\\', '\u{..}': the closing quote comes after the escaped char.
            (j + 3..chars.len())
                .find(|&k| chars[k] == '\'')
                .map(|k| k + 1)
        }
        Some('\'') if at(j + 2) == Some('\'') => Some(j + 3),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn code(text: &str) -> String {
        remove_test_items(&blank_comments_and_literals(text))
    }

    #[test]
    fn comments_and_literals_are_blanked_lines_kept() {
        let text = "a // println!\n/* x /* nested */ println! */ b\n/// doc\n//! inner\nc";
        let out = blank_comments_and_literals(text);
        assert_eq!(out.lines().count(), text.lines().count());
        assert!(!out.contains("println"), "{out}");
        assert_eq!(out.split_whitespace().collect::<Vec<_>>(), ["a", "b", "c"]);
        let multi = "/* one\ntwo */ x";
        assert_eq!(blank_comments_and_literals(multi), "      \n       x");
    }

    #[test]
    fn strings_of_every_kind_are_blanked() {
        let text = r####"a("println!"); b(r##"std::fs "# inside"##); c(b"x\"println!"); d(br##"x"##);
e('"'); f('\''); g('\\'); h(b'"'); i("\\"); j(c"x"); k('\u{1F600}'); l("\"")"####;
        let out = blank_comments_and_literals(text);
        for word in ["println", "std", "inside", "x"] {
            assert!(!out.contains(word), "{word} left in {out}");
        }
        let kept: String = out.chars().filter(|c| !c.is_whitespace()).collect();
        assert_eq!(kept, "a();b();c();d();e();f();g();h();i();j();k();l()");
    }

    #[test]
    fn lifetimes_identifiers_and_quotes_in_comments_are_not_literals() {
        let text = "fn f<'a>(x: &'a str) -> &'a str { 'outer: loop { break 'outer; } }";
        assert_eq!(blank_comments_and_literals(text), text);
        let text = "let br = r#type; let b = 'c'; // it's\nx";
        let expected = format!(
            "let br = r#type; let b = {}; {}\nx",
            " ".repeat(3),
            " ".repeat(7)
        );
        assert_eq!(blank_comments_and_literals(text), expected);
    }

    #[test]
    fn test_items_are_removed_to_their_closing_brace() {
        let text =
            "fn a() {}\n#[cfg(test)]\nmod tests {\n    fn b() { let s = \"}\"; }\n}\nfn c() {}\n";
        let out = code(text);
        assert_eq!(out.lines().count(), 6);
        assert_eq!(out.lines().nth(5), Some("fn c() {}"));
        assert!(!out.contains("fn b") && !out.contains("cfg"), "{out}");
    }

    #[test]
    fn test_items_end_at_a_semicolon_or_their_body() {
        let text = "#[cfg(test)]\nmod tests;\nfn a() {}\n#[cfg(test)]\n#[allow(x)]\nfn t() -> [u8; 2] { [0; 2] }\nfn b() {}";
        let out = code(text);
        let left: Vec<&str> = out
            .lines()
            .map(str::trim)
            .filter(|l| !l.is_empty())
            .collect();
        assert_eq!(left, ["fn a() {}", "fn b() {}"]);
        let test_file = "#![cfg(test)]\nfn a() { x.unwrap(); }";
        assert!(code(test_file).trim().is_empty());
    }
}
