//! SARIF 2.1.0, with the rules described from the registry.

use serde_json::{json, Value};

use super::{span_path, span_range};
use crate::lint::registry::RULES;
use crate::lint::{FileReport, Severity};

fn level(severity: Severity) -> &'static str {
    match severity {
        Severity::Error => "error",
        Severity::Warning => "warning",
        Severity::Info | Severity::Hint => "note",
    }
}

fn uri(path: &str) -> String {
    path.trim_start_matches("./")
        .replace('\\', "/")
        .replace(' ', "%20")
}

pub fn render_sarif<R: std::borrow::Borrow<FileReport>>(reports: &[R]) -> String {
    let rules: Vec<Value> = RULES
        .iter()
        .map(|rule| {
            json!({
                "id": rule.code,
                "name": rule.name,
                "shortDescription": {"text": rule.summary()},
                "fullDescription": {"text": rule.section("Why is this bad?").unwrap_or_default()},
                "help": {"text": rule.summary(), "markdown": rule.documentation()},
                "helpUri": rule.url(),
                "defaultConfiguration": {"level": level(rule.default_severity()), "enabled": rule.category.enabled_by_default()},
                "properties": {"category": rule.category.name(), "tags": [rule.category.name()]},
            })
        })
        .collect();
    let mut results = Vec::new();
    for report in reports.iter().map(|r| r.borrow()) {
        for diagnostic in &report.diagnostics {
            let (start, end) = span_range(report, diagnostic.span);
            let rule_index = RULES
                .iter()
                .position(|r| r.code == diagnostic.rule.code)
                .unwrap_or(0);
            let mut text = diagnostic.message.clone();
            for note in &diagnostic.notes {
                text.push_str(&format!("\nnote: {note}"));
            }
            if let Some(help) = &diagnostic.help {
                text.push_str(&format!("\nhelp: {help}"));
            }
            results.push(json!({
                "ruleId": diagnostic.rule.code,
                "ruleIndex": rule_index,
                "level": level(diagnostic.severity),
                "message": {"text": text},
                "locations": [{
                    "physicalLocation": {
                        "artifactLocation": {"uri": uri(&span_path(report, diagnostic.span))},
                        "region": {
                            "startLine": start.line,
                            "startColumn": start.column,
                            "endLine": end.line,
                            "endColumn": end.column,
                        }
                    }
                }],
            }));
        }
    }
    let document = json!({
        "$schema": "https://json.schemastore.org/sarif-2.1.0.json",
        "version": "2.1.0",
        "runs": [{
            "tool": {"driver": {
                "name": "glint",
                "version": env!("CARGO_PKG_VERSION"),
                "informationUri": "https://glint.dev",
                "rules": rules,
            }},
            "columnKind": "unicodeCodePoints",
            "results": results,
        }],
    });
    let mut text = serde_json::to_string_pretty(&document).expect("JSON values serialize");
    text.push('\n');
    text
}
