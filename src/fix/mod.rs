//! Applying the fixes that diagnostics carry: `glint fix`.
//!
//! A file is checked, the fixes of its diagnostics are applied (safe ones, or
//! unsafe ones too when asked), and the result is checked again until no fix
//! is left or nothing changes. A file that does not parse is never fixed. The
//! edits touch only their spans: every other byte stays as it was. Writing is
//! the caller's (`cli`), through [`write_atomically`], which keeps every
//! link and refuses read-only files (`write.rs`).

pub mod write;

pub use write::{write_atomically, WriteError, WriteOptions};

use crate::lint::diagnostic::{Applicability, Edit};
use crate::lint::{check_source, Category, Input, Settings};

/// At most this many check-and-fix rounds per file.
const MAX_ROUNDS: usize = 10;

#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Outcome {
    /// The file does not parse (or is not valid UTF-8); it was not touched.
    Refused { reason: String },
    /// Nothing to fix.
    Unchanged,
    /// The fixed text, and what was fixed (`code: message`, in order).
    Fixed { text: String, applied: Vec<String> },
}

/// Applies non-overlapping `edits` (byte spans of `text`) and returns the new
/// text; an edit that overlaps an earlier one is left for the next round.
pub fn apply(text: &str, edits: &[Edit]) -> String {
    let mut sorted: Vec<&Edit> = edits.iter().collect();
    sorted.sort_by_key(|e| (e.span.start, e.span.end));
    let mut out = String::with_capacity(text.len());
    let mut position = 0usize;
    for edit in sorted {
        let (start, end) = (edit.span.start as usize, edit.span.end as usize);
        if start < position
            || end > text.len()
            || !text.is_char_boundary(start)
            || !text.is_char_boundary(end)
        {
            continue;
        }
        out.push_str(&text[position..start]);
        out.push_str(&edit.replacement);
        position = end;
    }
    out.push_str(&text[position..]);
    out
}

/// Fixes one file's text. `input.bytes` is the file as read.
pub fn fix(input: &Input, settings: &Settings, include_unsafe: bool) -> Outcome {
    let Ok(original) = std::str::from_utf8(&input.bytes) else {
        return Outcome::Refused {
            reason: "it is not valid UTF-8".into(),
        };
    };
    let mut text = original.to_owned();
    let mut applied = Vec::new();
    for round in 0..MAX_ROUNDS {
        let current = Input {
            bytes: text.clone().into_bytes(),
            ..input.clone()
        };
        let reports = check_source(&current, settings);
        let syntax = reports
            .iter()
            .flat_map(|r| &r.diagnostics)
            .filter(|d| d.rule.category == Category::Syntax && d.rejects())
            .count();
        if syntax > 0 {
            if round == 0 {
                return Outcome::Refused {
                    reason: format!(
                        "it does not parse ({syntax} syntax error{}); fix those first",
                        if syntax == 1 { "" } else { "s" }
                    ),
                };
            }
            // A fix broke the parse: keep the last text that parsed.
            break;
        }
        let mut edits: Vec<Edit> = Vec::new();
        let mut messages = Vec::new();
        for diagnostic in reports.iter().flat_map(|r| &r.diagnostics) {
            let Some(fix) = &diagnostic.fix else { continue };
            if fix.applicability == Applicability::Unsafe && !include_unsafe {
                continue;
            }
            // Only edits of this file (not of files it includes).
            if fix.edits.iter().any(|e| e.span.file != 0) {
                continue;
            }
            let overlaps = fix.edits.iter().any(|e| {
                edits.iter().any(|o| {
                    e.span.start < o.span.end && o.span.start < e.span.end || e.span == o.span
                })
            });
            if overlaps {
                continue;
            }
            edits.extend(fix.edits.iter().cloned());
            messages.push(format!("{}: {}", diagnostic.rule.code, fix.message));
        }
        if edits.is_empty() {
            break;
        }
        let next = apply(&text, &edits);
        if next == text {
            break;
        }
        text = next;
        applied.extend(messages);
    }
    if text == original {
        Outcome::Unchanged
    } else {
        Outcome::Fixed { text, applied }
    }
}

/// A unified diff of `before` and `after`, with `path` in the headers.
pub fn unified_diff(path: &str, before: &str, after: &str) -> String {
    similar::TextDiff::from_lines(before, after)
        .unified_diff()
        .context_radius(3)
        .header(&format!("a/{path}"), &format!("b/{path}"))
        .to_string()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::syntax::Span;

    #[test]
    fn edits_apply_in_order_and_overlaps_wait() {
        let text = "abc def ghi";
        let edits = vec![
            Edit {
                span: Span::new(0, 8, 11),
                replacement: "GHI".into(),
            },
            Edit {
                span: Span::new(0, 0, 3),
                replacement: "A".into(),
            },
            Edit {
                span: Span::new(0, 1, 5),
                replacement: "x".into(),
            },
        ];
        assert_eq!(apply(text, &edits), "A def GHI");
    }

    #[test]
    fn diff_names_the_file() {
        let diff = unified_diff("s.frag", "a\nb\n", "a\nc\n");
        assert!(diff.contains("--- a/s.frag") && diff.contains("-b") && diff.contains("+c"));
    }
}
