//! Syntax that extensions add and glsl-lang does not parse, given glint's own
//! support through byte-preserving rewrites of the text handed to the parser
//! (as `keywords` does for version-dependent keywords):
//!
//! literal strings (GL_EXT_debug_printf, "Changes to Chapter 3", §3.1, and
//! its §8.X: the first argument of `debugPrintfEXT` "must be a literal
//! string"): that string, outside comments and directives (`#include
//! "a.glsl"`), becomes `0` and spaces of the same byte length, so every later
//! span is unchanged; the argument it was is not judged (the extension's
//! builtins are not catalogued). A string anywhere else still fails to parse.
//!
//! Not given yet: GL_EXT_buffer_reference's reference types. glsl-lang reads
//! a block's name as an identifier only, so the name cannot also be a type
//! for the uses after the block.

/// Replaces with `0` and spaces, byte for byte, each literal string outside
/// comments and directives that is the first argument of a call of
/// `function` (`debugPrintfEXT`), the one place a string may stand. Any other
/// string, or one not closed on its line, is left to the parser, which
/// rejects it.
pub fn blank_string_literals(text: &mut String, function: &str) {
    let mut ranges = Vec::new();
    for_code(text, |bytes, i| {
        if bytes[i] != b'"' || !follows_call_of(&bytes[..i], function) {
            return i + 1;
        }
        let mut j = i + 1;
        while j < bytes.len() && bytes[j] != b'"' && bytes[j] != b'\n' {
            j += if bytes[j] == b'\\' { 2 } else { 1 };
        }
        if j < bytes.len() && bytes[j] == b'"' && valid_escapes(&bytes[i + 1..j]) {
            ranges.push(i..j + 1);
            j + 1
        } else {
            j
        }
    });
    if ranges.is_empty() {
        return;
    }
    let mut bytes = std::mem::take(text).into_bytes();
    for range in ranges {
        let start = range.start;
        for (k, byte) in bytes[range].iter_mut().enumerate() {
            *byte = if k == 0 { b'0' } else { b' ' };
        }
        debug_assert_eq!(bytes[start], b'0');
    }
    // Only whole strings (from `"` to `"`, multi-byte characters included)
    // were replaced by ASCII, so the text is still UTF-8.
    *text = String::from_utf8(bytes).unwrap_or_default();
}

/// Whether every backslash of a string's contents starts one of the escape
/// sequences of GL_EXT_debug_printf §3.1: `\'`, `\"`, `\?`, `\\`, `\a`,
/// `\b`, `\f`, `\n`, `\r`, `\t`, `\v`, `\x` with at least one hex digit,
/// or one to three octal digits.
fn valid_escapes(contents: &[u8]) -> bool {
    let mut k = 0;
    while k < contents.len() {
        if contents[k] != b'\\' {
            k += 1;
            continue;
        }
        let Some(&next) = contents.get(k + 1) else {
            return false;
        };
        match next {
            b'\'' | b'"' | b'?' | b'\\' | b'a' | b'b' | b'f' | b'n' | b'r' | b't' | b'v' => {}
            b'x' if contents.get(k + 2).is_some_and(u8::is_ascii_hexdigit) => {}
            b'0'..=b'7' => {}
            _ => return false,
        }
        k += 2;
    }
    true
}

/// Whether `before` ends with `function (`, spaces allowed.
fn follows_call_of(before: &[u8], function: &str) -> bool {
    let trimmed = before.trim_ascii_end();
    let Some(rest) = trimmed.strip_suffix(b"(") else {
        return false;
    };
    let rest = rest.trim_ascii_end();
    rest.ends_with(function.as_bytes())
        && !rest[..rest.len() - function.len()]
            .last()
            .is_some_and(|c| c.is_ascii_alphanumeric() || *c == b'_')
}

/// Calls `visit(bytes, i)` at each byte of code (outside comments and
/// preprocessor lines); `visit` returns the next position to look at.
fn for_code(text: &str, mut visit: impl FnMut(&[u8], usize) -> usize) {
    let bytes = text.as_bytes();
    let mut i = 0;
    let mut line_start = true;
    while i < bytes.len() {
        let c = bytes[i];
        if c == b'\n' {
            line_start = true;
            i += 1;
            continue;
        }
        if c == b' ' || c == b'\t' || c == b'\r' {
            i += 1;
            continue;
        }
        if line_start && c == b'#' {
            // A directive, with its continuation lines.
            while i < bytes.len() && bytes[i] != b'\n' {
                if bytes[i] == b'\\' && bytes.get(i + 1) == Some(&b'\n') {
                    i += 1;
                }
                i += 1;
            }
            continue;
        }
        line_start = false;
        if c == b'/' && bytes.get(i + 1) == Some(&b'/') {
            while i < bytes.len() && bytes[i] != b'\n' {
                i += 1;
            }
            continue;
        }
        if c == b'/' && bytes.get(i + 1) == Some(&b'*') {
            i += 2;
            while i < bytes.len() && !(bytes[i] == b'*' && bytes.get(i + 1) == Some(&b'/')) {
                i += 1;
            }
            i = (i + 2).min(bytes.len());
            continue;
        }
        if !c.is_ascii() {
            i += 1;
            continue;
        }
        i = visit(bytes, i).max(i + 1);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn strings_become_zero_and_spaces() {
        let mut text =
            "#include \"a.h\"\n// \"no\"\nvoid main() { debugPrintfEXT(\"x=%d é\\\"\", 1); }\n"
                .to_owned();
        let before = text.len();
        blank_string_literals(&mut text, "debugPrintfEXT");
        assert_eq!(text.len(), before);
        assert!(text.starts_with("#include \"a.h\"\n// \"no\"\n"));
        // `"x=%d é\""` is 11 bytes: `0` and ten spaces.
        assert!(text.contains(&format!("debugPrintfEXT(0{}, 1)", " ".repeat(10))));
    }

    #[test]
    fn invalid_escapes_stay() {
        for source in ["debugPrintfEXT(\"\\xZ\");", "debugPrintfEXT(\"\\8\");"] {
            let mut text = source.to_owned();
            blank_string_literals(&mut text, "debugPrintfEXT");
            assert_eq!(text, source);
        }
        let mut text = "debugPrintfEXT(\"\\x41\\101\\t\");".to_owned();
        blank_string_literals(&mut text, "debugPrintfEXT");
        assert!(text.starts_with("debugPrintfEXT(0"));
    }

    #[test]
    fn other_strings_stay() {
        let source =
            "void f() { x = \"a\" + \"b\"; myDebugPrintfEXT(\"c\"); debugPrintfEXT(1, \"d\"); }";
        let mut text = source.to_owned();
        blank_string_literals(&mut text, "debugPrintfEXT");
        assert_eq!(text, source);
    }
}
