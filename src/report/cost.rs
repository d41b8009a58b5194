//! `glint cost` output: a table per shader, the annotated source, JSON
//! (`glint/cost/v1`) and a self-contained HTML heat map. All of them render
//! the same [`CostReport`].

use std::collections::BTreeMap;
use std::fmt::Write as _;

use serde_json::{json, Value};

use crate::flow::cost::{Branch, Breakdown, FunctionCost, PathCost, ShaderCost, Trips};
use crate::syntax::SourceFile;

/// One shader's cost, with what the renderers need to show lines.
pub struct CostReport<'a> {
    pub path: String,
    pub stage: Option<&'static str>,
    pub source: &'a SourceFile,
    pub cost: &'a ShaderCost,
    /// For each branch (by index), the cause chain of its divergence: (line, text).
    pub causes: Vec<Vec<(u32, String)>>,
}

fn round(x: f64) -> f64 {
    (x * 10.0).round() / 10.0
}

fn breakdown(b: &Breakdown) -> Value {
    json!({"total": round(b.total()), "alu": round(b.alu), "texture": round(b.texture), "other": round(b.other)})
}

fn path_cost(c: &PathCost) -> Value {
    json!({"best": breakdown(&c.best), "worst": breakdown(&c.worst), "divergent": breakdown(&c.divergent)})
}

fn function(f: &FunctionCost, source: &SourceFile) -> Value {
    json!({
        "name": f.name,
        "line": source.line_col(f.span.start as usize).line,
        "cost": path_cost(&f.cost),
        "unknown_trips": f.unknown_trips,
    })
}

fn uniformity(b: &Branch) -> &'static str {
    match b.uniform {
        Some(true) => "uniform",
        Some(false) => "divergent",
        None => "unknown",
    }
}

fn branch(b: &Branch, source: &SourceFile, causes: &[(u32, String)]) -> Value {
    json!({
        "kind": b.kind.name(),
        "line": source.line_col(b.span.start as usize).line,
        "function": b.function,
        "uniformity": uniformity(b),
        "if_uniform": round(b.if_uniform),
        "if_divergent": round(b.if_divergent),
        "extra": round(b.extra()),
        "sides": b.sides.iter().map(|s| round(*s)).collect::<Vec<_>>(),
        "samples_texture": b.samples,
        "nested_in_divergent": b.nested_in_divergent,
        "trips": match b.trips { Some(Trips::Known(n)) => json!(n), Some(Trips::Unknown) => json!("unknown"), None => Value::Null },
        "cause": causes.iter().map(|(line, text)| json!({"line": line, "text": text})).collect::<Vec<_>>(),
    })
}

/// The lines inside an `if` or `switch` that may diverge.
fn divergent_lines(report: &CostReport<'_>) -> std::collections::BTreeSet<u32> {
    let mut lines = std::collections::BTreeSet::new();
    for b in &report.cost.branches {
        if b.uniform != Some(true) && b.kind != crate::flow::cost::BranchKind::Loop {
            let from = report.source.line_col(b.span.start as usize).line;
            let to = report.source.line_col(b.span.end as usize).line;
            lines.extend(from..=to);
        }
    }
    lines
}

/// Cost per source line (1-based), from the costs at byte offsets.
pub fn lines(report: &CostReport<'_>) -> BTreeMap<u32, f64> {
    let mut out = BTreeMap::new();
    for (offset, cost) in &report.cost.at {
        *out.entry(report.source.line_col(*offset).line)
            .or_insert(0.0) += cost;
    }
    out
}

fn file_json(report: &CostReport<'_>) -> Value {
    json!({
        "path": report.path,
        "stage": report.stage,
        "profile": report.cost.profile,
        "main": report.cost.main.as_ref().map(|m| function(m, report.source)),
        "functions": report.cost.functions.iter().map(|f| function(f, report.source)).collect::<Vec<_>>(),
        "branches": report.cost.branches.iter().enumerate().map(|(i, b)| branch(b, report.source, report.causes.get(i).map(Vec::as_slice).unwrap_or(&[]))).collect::<Vec<_>>(),
        "lines": lines(report).iter().map(|(line, cost)| json!({"line": line, "cost": round(*cost)})).collect::<Vec<_>>(),
    })
}

pub fn render_json(reports: &[CostReport<'_>]) -> String {
    let mut text = serde_json::to_string_pretty(&json!({
        "schema": "glint/cost/v1",
        "files": reports.iter().map(file_json).collect::<Vec<_>>(),
    }))
    .expect("JSON values serialize");
    text.push('\n');
    text
}

fn cells(c: &PathCost) -> String {
    format!(
        "{:>8.1} {:>8.1} {:>9.1} {:>8.1} {:>8.1} {:>8.1}",
        c.best.total(),
        c.worst.total(),
        c.divergent.total(),
        c.divergent.alu,
        c.divergent.texture,
        c.divergent.other
    )
}

/// The table: the shader's three numbers, its functions (with `functions`),
/// and every branch and loop.
pub fn render_text(reports: &[CostReport<'_>], functions: bool) -> String {
    let mut out = String::new();
    for report in reports {
        let _ = writeln!(
            out,
            "{} ({}, {} profile)",
            report.path,
            report.stage.unwrap_or("unknown stage"),
            report.cost.profile
        );
        let _ = writeln!(
            out,
            "  {:<24} {:>8} {:>8} {:>9} {:>8} {:>8} {:>8}",
            "", "best", "worst", "divergent", "alu", "texture", "other"
        );
        let rows: Vec<&FunctionCost> = if functions {
            report.cost.functions.iter().collect()
        } else {
            report.cost.main.iter().collect()
        };
        for f in rows {
            let marker = if f.unknown_trips {
                " (× unknown trips)"
            } else {
                ""
            };
            let _ = writeln!(out, "  {:<24} {}{marker}", f.name, cells(&f.cost));
        }
        if report.cost.main.is_none() {
            let _ = writeln!(out, "  no `main`: a library shader");
        }
        if !report.cost.branches.is_empty() {
            let _ = writeln!(out, "  branches and loops:");
        }
        for (i, b) in report.cost.branches.iter().enumerate() {
            let line = report.source.line_col(b.span.start as usize).line;
            let trips = match b.trips {
                Some(Trips::Known(n)) => format!(", {n} trips"),
                Some(Trips::Unknown) => ", × unknown trips".into(),
                None => String::new(),
            };
            let _ = writeln!(
                out,
                "    line {line:<4} {:<6} in {:<12} {:<9} uniform {:>7.1}  divergent {:>7.1}  extra {:>+7.1}{trips}{}",
                b.kind.name(),
                b.function,
                uniformity(b),
                b.if_uniform,
                b.if_divergent,
                b.extra(),
                if b.nested_in_divergent { ", nested in a divergent branch" } else { "" },
            );
            if let Some(causes) = report.causes.get(i) {
                for (line, text) in causes {
                    let _ = writeln!(out, "      because line {line}: {text}");
                }
            }
        }
        out.push('\n');
    }
    out
}

/// The source with a cost column per line; lines in divergent branches marked `!`.
pub fn render_annotated(reports: &[CostReport<'_>]) -> String {
    let mut out = String::new();
    for report in reports {
        let per_line = lines(report);
        let divergent = divergent_lines(report);
        let _ = writeln!(out, "{} ({} profile)", report.path, report.cost.profile);
        for (index, text) in report.source.text.lines().enumerate() {
            let line = index as u32 + 1;
            let cost = per_line
                .get(&line)
                .map_or(String::new(), |c| format!("{c:.1}"));
            let mark = if divergent.contains(&line) { '!' } else { ' ' };
            let _ = writeln!(out, "{cost:>8} {mark} {line:>4} | {text}");
        }
        out.push('\n');
    }
    out
}

fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// A self-contained page: each shader's source as a per-line heat map, each
/// branch's uniform and divergent cost, and its cause chain on hover.
pub fn render_html(reports: &[CostReport<'_>]) -> String {
    let mut out = String::from(
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>glint cost</title>\n<style>\nbody{font-family:sans-serif;margin:1em}\ntable.src{border-collapse:collapse;font-family:monospace;font-size:13px}\ntable.src td{padding:0 .5em;white-space:pre}\ntd.cost{text-align:right;color:#444}\ntr.divergent td.code{border-left:3px solid #c00}\ntable.branches td,table.branches th{padding:2px 8px;text-align:right}\n.tip{display:none;position:absolute;background:#ffd;border:1px solid #999;padding:4px;white-space:pre}\ntr:hover .tip{display:block}\n</style></head><body>\n<h1>glint cost</h1>\n",
    );
    for (n, report) in reports.iter().enumerate() {
        let per_line = lines(report);
        let hottest = per_line.values().copied().fold(0.0_f64, f64::max).max(1.0);
        let main = report.cost.main.as_ref();
        let _ = writeln!(
            out,
            "<section class=\"shader\" id=\"shader-{n}\" data-path=\"{}\"><h2>{}</h2>",
            escape(&report.path),
            escape(&report.path)
        );
        if let Some(main) = main {
            let _ = writeln!(
                out,
                "<p>profile {}: best <span class=\"best\">{:.1}</span>, worst <span class=\"worst\">{:.1}</span>, divergent <span class=\"divergent\">{:.1}</span></p>",
                escape(&report.cost.profile),
                main.cost.best.total(),
                main.cost.worst.total(),
                main.cost.divergent.total()
            );
        }
        out.push_str("<table class=\"branches\"><tr><th>line</th><th>kind</th><th>function</th><th>uniformity</th><th>if uniform</th><th>if divergent</th><th>extra</th></tr>\n");
        for (i, b) in report.cost.branches.iter().enumerate() {
            let line = report.source.line_col(b.span.start as usize).line;
            let cause: Vec<String> = report
                .causes
                .get(i)
                .into_iter()
                .flatten()
                .map(|(l, t)| format!("line {l}: {}", escape(t)))
                .collect();
            let _ = writeln!(
                out,
                "<tr class=\"branch\" data-line=\"{line}\"><td>{line}</td><td>{}</td><td>{}</td><td>{}</td><td class=\"if-uniform\">{:.1}</td><td class=\"if-divergent\">{:.1}</td><td class=\"extra\">{:.1}<span class=\"tip\">{}</span></td></tr>",
                b.kind.name(),
                escape(&b.function),
                uniformity(b),
                b.if_uniform,
                b.if_divergent,
                b.extra(),
                if cause.is_empty() { "no cause recorded".to_owned() } else { cause.join("\n") }
            );
        }
        out.push_str("</table>\n<table class=\"src\">\n");
        let divergent = divergent_lines(report);
        for (index, text) in report.source.text.lines().enumerate() {
            let line = index as u32 + 1;
            let cost = per_line.get(&line).copied();
            let heat = cost.map_or(0.0, |c| c / hottest);
            let class = if divergent.contains(&line) {
                " class=\"divergent\""
            } else {
                ""
            };
            let _ = writeln!(
                out,
                "<tr{class} data-line=\"{line}\"><td class=\"cost\">{}</td><td class=\"line\">{line}</td><td class=\"code\" style=\"background:rgba(255,80,0,{heat:.2})\">{}</td></tr>",
                cost.map_or(String::new(), |c| format!("{c:.1}")),
                escape(text)
            );
        }
        out.push_str("</table></section>\n");
    }
    out.push_str("</body></html>\n");
    out
}
