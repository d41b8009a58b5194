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

/// A linked program as the renderers see it: its name, its files and its
/// diagnostics (a report whose source map holds every shader's main file).
pub struct ProgramView<'a> {
    pub name: &'a str,
    pub report: &'a FileReport,
    pub files: Vec<String>,
}

pub fn program_json(program: &ProgramView<'_>) -> Value {
    let diagnostics: Vec<Value> = program
        .report
        .diagnostics
        .iter()
        .map(|d| {
            let mut value = diagnostic_json(program.report, d);
            value["file"] = json!(span_path(program.report, d.span));
            value
        })
        .collect();
    let errors = program
        .report
        .diagnostics
        .iter()
        .filter(|d| d.severity == crate::lint::Severity::Error)
        .count();
    json!({
        "name": program.name,
        "files": program.files,
        "links": errors == 0,
        "diagnostics": diagnostics,
    })
}

/// What a scene run adds: its permutation count and the files no program uses.
pub struct SceneSummary {
    pub permutations: usize,
    pub distinct: usize,
    pub unused: Vec<String>,
}

pub fn render_json(reports: &[FileReport]) -> String {
    render_json_with_programs(reports, &[], None)
}

/// The JSON document; `programs` is present when programs were linked.
pub fn render_json_with_programs<R: std::borrow::Borrow<FileReport>>(
    reports: &[R],
    programs: &[ProgramView<'_>],
    scene: Option<&SceneSummary>,
) -> String {
    let summary = summarize(reports);
    let mut document = json!({
        "schema": SCHEMA,
        "tool": {"name": "glint", "version": env!("CARGO_PKG_VERSION")},
        "files": reports.iter().map(|r| file_json(r.borrow())).collect::<Vec<_>>(),
        "summary": {"files": summary.files, "errors": summary.errors, "warnings": summary.warnings},
    });
    if !programs.is_empty() {
        document["programs"] = json!(programs.iter().map(program_json).collect::<Vec<_>>());
        document["summary"]["programs"] = json!(programs.len());
        document["summary"]["link_errors"] = json!(programs
            .iter()
            .flat_map(|p| &p.report.diagnostics)
            .filter(|d| d.severity == crate::lint::Severity::Error)
            .count());
    }
    if let Some(scene) = scene {
        document["scene"] = json!({
            "permutations": scene.permutations,
            "distinct": scene.distinct,
            "unused_files": scene.unused,
        });
    }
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

/// `docs/rules.md`: every rule's record as Markdown. Generated; never edit by hand.
pub fn rules_markdown() -> String {
    let mut out = String::from(
        "<!-- Generated by `glint rules --format markdown`; tests/rules.rs checks it is current. -->\n# Rules\n\n| code | name | category | default | summary |\n|---|---|---|---|---|\n",
    );
    for rule in RULES {
        out.push_str(&format!(
            "| {} | [{}](#{}) | {} | {} | {} |\n",
            rule.code,
            rule.name,
            rule.name,
            rule.category.name(),
            rule.default_severity().name(),
            rule.summary()
        ));
    }
    for rule in RULES {
        out.push_str(&format!(
            "\n<a id=\"{}\"></a>\n## {} ({})\n\ncategory: {} · default severity: {} · the shader is {}\n\n",
            rule.name,
            rule.name,
            rule.code,
            rule.category.name(),
            rule.default_severity().name(),
            if rule.category.rejects() { "invalid" } else { "still valid" }
        ));
        out.push_str(&rule.documentation().replace("\n## ", "\n### "));
        out.push('\n');
    }
    out
}
