//! The JSON contract, `glint/diagnostics/v1`, documented in `docs/json.md`.

use serde_json::{json, Value};

use super::{span_path, span_range, summarize};
use crate::lint::registry::RULES;
use crate::lint::rule::Rule;
use crate::lint::{Diagnostic, FileReport};
use crate::syntax::LineCol;

pub const SCHEMA: &str = "glint/diagnostics/v1";

fn position(at: LineCol) -> Value {
    json!({"line": at.line, "column": at.column})
}

fn diagnostic_json(report: &FileReport, diagnostic: &Diagnostic) -> Value {
    let range = |span| {
        let (start, end) = span_range(report, span);
        json!({"start": position(start), "end": position(end)})
    };
    let file = (diagnostic.span.file != 0).then(|| span_path(report, diagnostic.span));
    let labels: Vec<Value> = diagnostic
        .labels
        .iter()
        .map(|l| json!({"message": l.message, "range": range(l.span), "file": (l.span.file != 0).then(|| span_path(report, l.span))}))
        .collect();
    let fix = diagnostic.fix.as_ref().map(|fix| {
        json!({
            "applicability": fix.applicability,
            "message": fix.message,
            "edits": fix.edits.iter().map(|e| json!({"range": range(e.span), "replacement": e.replacement})).collect::<Vec<_>>(),
        })
    });
    json!({
        "code": diagnostic.rule.code,
        "name": diagnostic.rule.name,
        "severity": diagnostic.severity,
        "category": diagnostic.rule.category,
        "message": diagnostic.message,
        "file": file,
        "range": range(diagnostic.span),
        "labels": labels,
        "notes": diagnostic.notes,
        "help": diagnostic.help,
        "fix": fix,
        "url": diagnostic.rule.url(),
    })
}

pub fn file_json(report: &FileReport) -> Value {
    json!({
        "path": super::display_path(&report.path),
        "stage": report.stage.map(|s| s.name()),
        "version": {
            "number": report.version.number,
            "profile": report.version.profile,
            "source": report.version.source,
        },
        "verdict": report.verdict,
        "diagnostics": report.diagnostics.iter().map(|d| diagnostic_json(report, d)).collect::<Vec<_>>(),
    })
}

pub fn render_json(reports: &[FileReport]) -> String {
    let summary = summarize(reports);
    let document = json!({
        "schema": SCHEMA,
        "tool": {"name": "glint", "version": env!("CARGO_PKG_VERSION")},
        "files": reports.iter().map(file_json).collect::<Vec<_>>(),
        "summary": {"files": summary.files, "errors": summary.errors, "warnings": summary.warnings},
    });
    let mut text = serde_json::to_string_pretty(&document).expect("JSON values serialize");
    text.push('\n');
    text
}

pub fn rule_json(rule: &Rule) -> Value {
    json!({
        "code": rule.code,
        "name": rule.name,
        "category": rule.category,
        "default_severity": rule.default_severity(),
        "enabled_by_default": rule.category.enabled_by_default(),
        "rejects": rule.category.rejects(),
        "fix": rule.fix,
        "stages": rule.stages.map(|s| s.iter().map(|s| s.name()).collect::<Vec<_>>()),
        "summary": rule.summary(),
        "docs": rule.documentation(),
        "url": rule.url(),
    })
}

pub fn rules_json() -> String {
    let rules: Vec<Value> = RULES.iter().map(|r| rule_json(r)).collect();
    let mut text =
        serde_json::to_string_pretty(&json!({"schema": "glint/rules/v1", "rules": rules}))
            .expect("JSON values serialize");
    text.push('\n');
    text
}
