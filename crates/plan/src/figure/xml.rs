//! Text made safe for an SVG document (XML 1.0).

/// `text` as XML 1.0 character data or attribute value: markup characters escaped, and
/// the characters XML 1.0 forbids (controls other than tab, line feed and carriage return,
/// U+FFFE and U+FFFF; legal in a TOML string) dropped.
pub(super) fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            '\t' | '\n' | '\r' | '\u{20}'..='\u{D7FF}' | '\u{E000}'..='\u{FFFD}' => out.push(c),
            '\u{10000}'..='\u{10FFFF}' => out.push(c),
            _ => {}
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn markup_is_escaped_and_forbidden_characters_dropped() {
        assert_eq!(
            escape("a\u{1}b\u{1f}<&>\"'\u{fffe}\u{ffff}\t\u{10000}é"),
            "ab&lt;&amp;&gt;&quot;&apos;\t\u{10000}é"
        );
    }
}
