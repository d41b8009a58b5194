//! `// glint-disable-next-line CODE`, `// glint-disable CODE` … `// glint-enable CODE`,
//! `// glint-disable-file CODE`. A suppression that hides nothing is itself reported
//! (`unused-suppression`), unless that rule is turned off.

use super::diagnostic::Diagnostic;
use super::meta::unused_suppression::UNUSED_SUPPRESSION;
use super::registry::RULES;
use super::settings::{selector_matches, Selection};
use crate::syntax::directives::{DirectiveScan, SuppressionComment, SuppressionKind};
use crate::syntax::SourceMap;

struct Region<'a> {
    comment: &'a SuppressionComment,
    /// 0-based lines covered, inclusive.
    lines: std::ops::RangeInclusive<usize>,
    used: bool,
}

fn covers(comment: &SuppressionComment, diagnostic: &Diagnostic) -> bool {
    comment.codes.is_empty()
        || comment.codes.iter().any(|c| {
            c.text == diagnostic.rule.code
                || c.text == diagnostic.rule.name
                || selector_matches(&c.text, diagnostic.rule)
        })
}

/// Whether a suppression comment of `text` (a shader's main file) covers a
/// diagnostic at `offset` of that file: for program diagnostics, which the
/// file's own check never sees.
pub fn suppresses(text: &str, offset: usize, diagnostic: &Diagnostic) -> bool {
    FileSuppressions::new(text).suppresses(offset, diagnostic)
}

/// The suppression comments of one file, scanned once, for judging many
/// diagnostics (a program's diagnostics point into a few files).
pub struct FileSuppressions {
    scan: crate::syntax::directives::DirectiveScan,
    source: Option<crate::syntax::SourceFile>,
}

impl FileSuppressions {
    pub fn new(text: &str) -> FileSuppressions {
        let scan = crate::syntax::directives::scan(0, text);
        let source = (!scan.suppressions.is_empty())
            .then(|| crate::syntax::SourceFile::from_bytes("", text.as_bytes()));
        FileSuppressions { scan, source }
    }

    pub fn suppresses(&self, offset: usize, diagnostic: &Diagnostic) -> bool {
        let Some(source) = &self.source else {
            return false;
        };
        let scan = &self.scan;
        let line = source.line_of(offset);
        let last_line = source.line_count().saturating_sub(1);
        scan.suppressions.iter().any(|comment| {
            let covered = match comment.kind {
                SuppressionKind::NextLine => source.line_of(comment.span.end as usize) + 1 == line,
                SuppressionKind::File => true,
                SuppressionKind::Disable => {
                    let end = scan
                        .suppressions
                        .iter()
                        .filter(|other| {
                            other.kind == SuppressionKind::Enable && other.line > comment.line
                        })
                        .map(|other| other.line)
                        .min()
                        .unwrap_or(last_line);
                    (comment.line..=end).contains(&line)
                }
                SuppressionKind::Enable => false,
            };
            covered && covers(comment, diagnostic)
        })
    }
}

pub fn apply(
    diagnostics: Vec<Diagnostic>,
    scan: &DirectiveScan,
    sources: &SourceMap,
    selection: &Selection,
) -> Vec<Diagnostic> {
    let main = sources.main();
    let last_line = main.line_count().saturating_sub(1);
    let mut regions: Vec<Region> = Vec::new();
    for comment in &scan.suppressions {
        let lines = match comment.kind {
            SuppressionKind::NextLine => {
                let next = main.line_of(comment.span.end as usize) + 1;
                next..=next
            }
            SuppressionKind::File => 0..=last_line,
            SuppressionKind::Disable => {
                let end = scan
                    .suppressions
                    .iter()
                    .filter(|other| {
                        other.kind == SuppressionKind::Enable
                            && other.line > comment.line
                            && (other.codes.is_empty()
                                || other
                                    .codes
                                    .iter()
                                    .any(|c| comment.codes.iter().any(|d| d.text == c.text)))
                    })
                    .map(|other| other.line)
                    .min()
                    .unwrap_or(last_line);
                comment.line..=end
            }
            SuppressionKind::Enable => continue,
        };
        regions.push(Region {
            comment,
            lines,
            used: false,
        });
    }
    let mut kept = Vec::with_capacity(diagnostics.len());
    for diagnostic in diagnostics {
        let line = sources
            .get(diagnostic.span.file)
            .line_of(diagnostic.span.start as usize);
        let in_main = diagnostic.span.file == 0;
        let mut suppressed = false;
        for region in &mut regions {
            if in_main && region.lines.contains(&line) && covers(region.comment, &diagnostic) {
                region.used = true;
                suppressed = true;
            }
        }
        if !suppressed {
            kept.push(diagnostic);
        }
    }
    if selection.enabled(&UNUSED_SUPPRESSION) {
        // A comment that names only program rules is judged when the program
        // is linked, not by the file's own check.
        let for_programs = |comment: &SuppressionComment| {
            !comment.codes.is_empty()
                && comment.codes.iter().all(|c| {
                    RULES
                        .iter()
                        .any(|r| r.check.is_program() && (c.text == r.code || c.text == r.name))
                })
        };
        for region in regions
            .iter()
            .filter(|r| !r.used && !for_programs(r.comment))
        {
            let unknown: Vec<&str> = region
                .comment
                .codes
                .iter()
                .filter(|c| {
                    !RULES
                        .iter()
                        .any(|r| selector_matches(&c.text, r) || c.text == r.code)
                })
                .map(|c| c.text.as_str())
                .collect();
            let mut diagnostic = Diagnostic::new(
                &UNUSED_SUPPRESSION,
                region.comment.span,
                "this suppression comment suppresses nothing",
            )
            .help("remove the comment, or name the rule that fires on the line it covers");
            if !unknown.is_empty() {
                diagnostic = diagnostic.note(format!(
                    "no rule is named {}",
                    unknown
                        .iter()
                        .map(|u| format!("`{u}`"))
                        .collect::<Vec<_>>()
                        .join(", ")
                ));
            }
            diagnostic.severity = selection.severity(&UNUSED_SUPPRESSION);
            kept.push(diagnostic);
        }
    }
    kept
}
