//! Rendering: human (codespan-reporting), short, JSON, SARIF and GitHub
//! annotations. The only layer that serializes.

mod human;
mod json;
mod sarif;

use crate::lint::{Diagnostic, FileReport};
use crate::syntax::{LineCol, Span};

pub use human::render_human;
pub use json::{
    render_disagreements_json, render_json, render_json_with_oracles, render_json_with_programs,
    rules_json, rules_markdown, CrossCheckView, Disagreement, ProgramView, SceneSummary,
};
pub use sarif::render_sarif;
pub mod cache;
pub mod cost;
pub mod stress;

/// The path of the file a span points into, as the user would open it.
pub fn span_path(report: &FileReport, span: Span) -> String {
    if span.file == 0 {
        display_path(&report.path)
    } else {
        display_path(&report.sources.get(span.file).path)
    }
}

/// A path for display: an absolute path under the working directory is shown relative to it.
pub fn display_path(path: &std::path::Path) -> String {
    if path.is_absolute() {
        if let Some(cwd) = crate::syntax::parse::working_directory().last() {
            if let Ok(relative) = path.strip_prefix(cwd) {
                return relative.display().to_string();
            }
        }
    }
    path.display().to_string()
}

fn is_control(c: char) -> bool {
    c.is_control() && c != '\n' && c != '\t'
}

/// Text for a terminal: control characters (an escape sequence in a file
/// name or a message would drive the terminal) written as `\u{..}`.
pub fn escape_controls(text: &str) -> String {
    if !text.chars().any(is_control) {
        return text.to_owned();
    }
    text.chars()
        .map(|c| {
            if is_control(c) || c == '\n' {
                c.escape_unicode().to_string()
            } else {
                c.to_string()
            }
        })
        .collect()
}

/// Source text for a terminal: each control character (but line breaks and
/// tabs) replaced by as many `?` as it has bytes, so that every span still
/// points at the same bytes.
pub fn neutralize_controls(text: &str) -> String {
    if !text.chars().any(|c| is_control(c) && c != '\r') {
        return text.to_owned();
    }
    text.chars()
        .map(|c| {
            if is_control(c) && c != '\r' {
                "?".repeat(c.len_utf8())
            } else {
                c.to_string()
            }
        })
        .collect()
}

/// 1-based start and end of a span, columns counting characters.
pub fn span_range(report: &FileReport, span: Span) -> (LineCol, LineCol) {
    let file = report.sources.get(span.file);
    (
        file.line_col(span.start as usize),
        file.line_col(span.end as usize),
    )
}

/// `path:line:col: severity[CODE]: message`, one line per diagnostic.
pub fn render_short<R: std::borrow::Borrow<FileReport>>(reports: &[R]) -> String {
    let mut out = String::new();
    for report in reports.iter().map(|r| r.borrow()) {
        for diagnostic in &report.diagnostics {
            let (start, _) = span_range(report, diagnostic.span);
            out.push_str(&format!(
                "{}:{}:{}: {}[{}]: {}\n",
                escape_controls(&span_path(report, diagnostic.span)),
                start.line,
                start.column,
                diagnostic.severity.name(),
                diagnostic.rule.code,
                escape_controls(&diagnostic.message)
            ));
        }
    }
    out
}

fn github_escape_data(text: &str) -> String {
    text.replace('%', "%25")
        .replace('\r', "%0D")
        .replace('\n', "%0A")
}

fn github_escape_property(text: &str) -> String {
    github_escape_data(text)
        .replace(':', "%3A")
        .replace(',', "%2C")
}

/// GitHub Actions workflow commands: `::error file=…,line=…,col=…,title=CODE::message`.
pub fn render_github<R: std::borrow::Borrow<FileReport>>(reports: &[R]) -> String {
    let mut out = String::new();
    for report in reports.iter().map(|r| r.borrow()) {
        for diagnostic in &report.diagnostics {
            let (start, end) = span_range(report, diagnostic.span);
            let command = match diagnostic.severity {
                crate::lint::Severity::Error => "error",
                crate::lint::Severity::Warning => "warning",
                _ => "notice",
            };
            out.push_str(&format!(
                "::{command} file={},line={},col={},endLine={},endColumn={},title={}::{}\n",
                github_escape_property(&span_path(report, diagnostic.span)),
                start.line,
                start.column,
                end.line,
                end.column,
                github_escape_property(&format!(
                    "{} ({})",
                    diagnostic.rule.code, diagnostic.rule.name
                )),
                github_escape_data(&full_message(diagnostic)),
            ));
        }
    }
    out
}

/// The message with its notes and help, for formats that have one text field.
fn full_message(diagnostic: &Diagnostic) -> String {
    let mut text = diagnostic.message.clone();
    for note in &diagnostic.notes {
        text.push_str(&format!("\nnote: {note}"));
    }
    if let Some(help) = &diagnostic.help {
        text.push_str(&format!("\nhelp: {help}"));
    }
    text
}

/// Counts for the summary line and the exit code.
#[derive(Debug, Default, Clone, Copy, PartialEq, Eq)]
pub struct Summary {
    pub files: usize,
    pub errors: usize,
    pub warnings: usize,
    /// Infos and hints.
    pub infos: usize,
}

pub fn summarize<R: std::borrow::Borrow<FileReport>>(reports: &[R]) -> Summary {
    let mut summary = Summary {
        files: reports.len(),
        ..Summary::default()
    };
    for diagnostic in reports.iter().flat_map(|r| &r.borrow().diagnostics) {
        match diagnostic.severity {
            crate::lint::Severity::Error => summary.errors += 1,
            crate::lint::Severity::Warning => summary.warnings += 1,
            _ => summary.infos += 1,
        }
    }
    summary
}
