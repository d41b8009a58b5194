//! The codec of the result cache (`.glint-cache/`): a file's reports as JSON
//! and back. Rules are stored by code and found again in the registry; the
//! sources are stored as paths and read again by the caller (their contents
//! are part of the cache key, so they are the ones that were checked).
//! Decoding validates what it reads: rule codes that exist, spans inside the
//! file they name on character boundaries, and only the included files the
//! caller vouches for.

use serde_json::{json, Value};

use crate::lint::diagnostic::{Applicability, Edit, Fix, Label};
use crate::lint::{Diagnostic, FileReport, Severity, Verdict};
use crate::sema::version::{Profile, ShaderVersion, VersionSource};
use crate::syntax::stage::StageSource;
use crate::syntax::{SourceFile, SourceMap, Span, Stage};

fn span(span: Span) -> Value {
    json!([span.file, span.start, span.end])
}

fn read_span(value: &Value) -> Option<Span> {
    let parts = value.as_array()?;
    let number = |index: usize| u32::try_from(parts.get(index)?.as_u64()?).ok();
    Some(Span::new(
        number(0)?,
        number(1)? as usize,
        number(2)? as usize,
    ))
}

fn stage_source(source: StageSource) -> &'static str {
    match source {
        StageSource::CommandLine => "command-line",
        StageSource::Config => "config",
        StageSource::Pragma => "pragma",
        StageSource::Extension => "extension",
        StageSource::Combined => "combined",
    }
}

fn read_stage_source(word: &str) -> Option<StageSource> {
    Some(match word {
        "command-line" => StageSource::CommandLine,
        "config" => StageSource::Config,
        "pragma" => StageSource::Pragma,
        "extension" => StageSource::Extension,
        "combined" => StageSource::Combined,
        _ => return None,
    })
}

fn diagnostic(d: &Diagnostic) -> Value {
    json!({
        "code": d.rule.code,
        "severity": d.severity.name(),
        "message": d.message,
        "span": span(d.span),
        "labels": d.labels.iter().map(|l| json!({"span": span(l.span), "message": l.message})).collect::<Vec<_>>(),
        "notes": d.notes,
        "help": d.help,
        "fix": d.fix.as_ref().map(|f| json!({
            "safe": f.applicability == Applicability::Safe,
            "message": f.message,
            "edits": f.edits.iter().map(|e| json!({"span": span(e.span), "replacement": e.replacement})).collect::<Vec<_>>(),
        })),
    })
}

fn read_diagnostic(value: &Value) -> Option<Diagnostic> {
    let rule = crate::lint::registry::find(value["code"].as_str()?)?;
    let strings = |v: &Value| -> Option<Vec<String>> {
        v.as_array()?
            .iter()
            .map(|s| s.as_str().map(str::to_owned))
            .collect()
    };
    let labels = value["labels"]
        .as_array()?
        .iter()
        .map(|l| {
            Some(Label {
                span: read_span(&l["span"])?,
                message: l["message"].as_str()?.to_owned(),
            })
        })
        .collect::<Option<Vec<_>>>()?;
    let fix = match &value["fix"] {
        Value::Null => None,
        f => Some(Fix {
            applicability: if f["safe"].as_bool()? {
                Applicability::Safe
            } else {
                Applicability::Unsafe
            },
            message: f["message"].as_str()?.to_owned(),
            edits: f["edits"]
                .as_array()?
                .iter()
                .map(|e| {
                    Some(Edit {
                        span: read_span(&e["span"])?,
                        replacement: e["replacement"].as_str()?.to_owned(),
                    })
                })
                .collect::<Option<Vec<_>>>()?,
        }),
    };
    Some(Diagnostic {
        rule,
        severity: Severity::parse(value["severity"].as_str()?)?,
        message: value["message"].as_str()?.to_owned(),
        span: read_span(&value["span"])?,
        labels,
        notes: strings(&value["notes"])?,
        help: value["help"].as_str().map(str::to_owned),
        fix,
    })
}

/// A file's reports (several for a combined-stage file) as JSON.
pub fn encode(reports: &[FileReport]) -> String {
    let value: Vec<Value> = reports
        .iter()
        .map(|r| {
            json!({
                "stage": r.stage.map(|s| s.name()),
                "stage_source": r.stage_source.map(stage_source),
                "version": [r.version.number, r.version.profile.name(), match r.version.source {
                    VersionSource::Directive => "directive",
                    VersionSource::Default => "default",
                    VersionSource::Config => "config",
                }],
                "reject": r.verdict == Verdict::Reject,
                "diagnostics": r.diagnostics.iter().map(diagnostic).collect::<Vec<_>>(),
                "sources": r.sources.files().iter().skip(1).map(|f| f.path.display().to_string()).collect::<Vec<_>>(),
                "stage_macro": r.stage_macro,
            })
        })
        .collect();
    serde_json::to_string(&value).unwrap_or_default()
}

/// The reports back; `main` is the checked file, and `read_include` gives
/// the bytes of an included file the entry names (`None` for a file the
/// entry may not name). `None` when the entry is unreadable, names a rule or
/// file that does not exist or is not allowed, or has a span outside its file.
pub fn decode(
    text: &str,
    path: &std::path::Path,
    main: &[u8],
    read_include: &dyn Fn(&std::path::Path) -> Option<Vec<u8>>,
) -> Option<Vec<FileReport>> {
    let value: Value = serde_json::from_str(text).ok()?;
    let reports = value
        .as_array()?
        .iter()
        .map(|r| {
            let mut sources = SourceMap::new(SourceFile::from_bytes(path, main));
            // The other files are read only when a diagnostic may point into them.
            let shown = !r["diagnostics"].as_array()?.is_empty();
            for include in r["sources"].as_array()? {
                let include = std::path::PathBuf::from(include.as_str()?);
                let bytes = if shown {
                    read_include(&include)?
                } else {
                    Vec::new()
                };
                sources.add(SourceFile::from_bytes(include, &bytes));
            }
            let version = r["version"].as_array()?;
            Some(FileReport {
                path: path.to_path_buf(),
                stage: match r["stage"].as_str() {
                    Some(name) => Some(Stage::parse(name)?),
                    None => None,
                },
                stage_source: match r["stage_source"].as_str() {
                    Some(word) => Some(read_stage_source(word)?),
                    None => None,
                },
                version: ShaderVersion {
                    number: version.first()?.as_u64()? as u16,
                    profile: Profile::parse(version.get(1)?.as_str()?)?,
                    source: match version.get(2)?.as_str()? {
                        "directive" => VersionSource::Directive,
                        "config" => VersionSource::Config,
                        _ => VersionSource::Default,
                    },
                },
                verdict: if r["reject"].as_bool()? {
                    Verdict::Reject
                } else {
                    Verdict::Accept
                },
                diagnostics: r["diagnostics"]
                    .as_array()?
                    .iter()
                    .map(read_diagnostic)
                    .collect::<Option<Vec<_>>>()?,
                sources,
                stage_macro: r["stage_macro"].as_str().map(str::to_owned),
            })
        })
        .collect::<Option<Vec<FileReport>>>()?;
    reports.iter().all(spans_fit).then_some(reports)
}

/// Every span of the report lies inside the file it names, on character
/// boundaries (the renderers slice the text with them).
fn spans_fit(report: &FileReport) -> bool {
    let fits = |span: Span| {
        let files = report.sources.files();
        let Some(file) = files.get(span.file as usize) else {
            return false;
        };
        let (start, end) = (span.start as usize, span.end as usize);
        start <= end
            && end <= file.text.len()
            && file.text.is_char_boundary(start)
            && file.text.is_char_boundary(end)
    };
    report.diagnostics.iter().all(|d| {
        fits(d.span)
            && d.labels.iter().all(|l| fits(l.span))
            && d.fix
                .as_ref()
                .is_none_or(|f| f.edits.iter().all(|e| fits(e.span)))
    })
}
