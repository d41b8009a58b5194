//! Minimum version inference: the lowest `#version` (and profile) whose rules
//! accept a shader, and the `#extension` lines it does not need. It asks the
//! checker itself, with the `#version` line rewritten and extension lines
//! blanked, so the answer comes from the same tables as every diagnostic.

use super::engine::{check_source, Input, Verdict};
use super::settings::Settings;
use crate::sema::tables::tables;
use crate::syntax::directives;
use crate::syntax::Span;

/// A version and profile, as written in a `#version` line.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Candidate {
    pub number: u16,
    pub es: bool,
    /// `core` or `compatibility` where the version has profiles.
    pub profile: Option<&'static str>,
}

impl Candidate {
    pub fn directive(&self) -> String {
        match (self.es, self.profile) {
            (true, _) if self.number >= 300 => format!("#version {} es", self.number),
            (true, _) => format!("#version {}", self.number),
            (false, Some(profile)) => format!("#version {} {profile}", self.number),
            (false, None) => format!("#version {}", self.number),
        }
    }
}

#[derive(Debug, Clone)]
pub struct NeedlessExtension {
    pub name: String,
    pub span: Span,
}

#[derive(Debug, Clone)]
pub struct VersionReport {
    /// Whether the shader is accepted as written.
    pub accepted: bool,
    /// The lowest version of the shader's family that accepts it, with its extensions.
    pub minimum: Option<Candidate>,
    /// The shader's `#extension` lines that the minimum version still needs.
    pub needed_at_minimum: Vec<String>,
    /// `#extension` lines that can go at the declared version.
    pub needless: Vec<NeedlessExtension>,
}

fn accepts(input: &Input, text: &str, settings: &Settings) -> bool {
    let probe = Input {
        bytes: text.as_bytes().to_vec(),
        ..input.clone()
    };
    check_source(&probe, settings)
        .iter()
        .all(|report| report.verdict != Verdict::Reject)
}

/// `text` with byte range `span` replaced by spaces (newlines kept).
fn blank(text: &str, span: Span) -> String {
    let mut out = text.to_owned();
    let range = span.range();
    let spaces: String = text[range.clone()]
        .chars()
        .map(|c| if c == '\n' { '\n' } else { ' ' })
        .collect();
    out.replace_range(range, &spaces);
    out
}

/// `text` with its `#version` line set to `candidate` (or one added).
fn with_version(text: &str, version_span: Option<Span>, candidate: Candidate) -> String {
    match version_span {
        Some(span) => {
            let mut out = text.to_owned();
            out.replace_range(span.range(), &candidate.directive());
            out
        }
        None => format!("{}\n{text}", candidate.directive()),
    }
}

pub fn analyse(input: &Input, settings: &Settings) -> Option<VersionReport> {
    let text = std::str::from_utf8(&input.bytes).ok()?;
    let mut settings = settings.clone();
    settings.min_version = false;
    let scan = directives::scan(0, text);
    let version = super::engine::resolve_version(&scan, &settings);
    let es = version.is_es();
    let version_span = scan.version.as_ref().map(|v| v.span);
    let accepted = accepts(input, text, &settings);

    let mut candidates = Vec::new();
    let mut rows: Vec<_> = tables().versions.iter().filter(|r| r.es == es).collect();
    rows.sort_by_key(|r| r.number);
    for row in rows {
        if row.profiles.is_empty() {
            candidates.push(Candidate {
                number: row.number,
                es,
                profile: None,
            });
        } else {
            for profile in ["core", "compatibility"] {
                if row.profiles.iter().any(|p| p == profile) {
                    candidates.push(Candidate {
                        number: row.number,
                        es,
                        profile: Some(profile),
                    });
                }
            }
        }
    }
    let minimum = candidates
        .into_iter()
        .find(|c| accepts(input, &with_version(text, version_span, *c), &settings));

    let extensions: Vec<(String, Span)> = scan
        .extensions
        .iter()
        .filter(|e| !e.masked)
        .filter_map(|e| e.name.as_ref().map(|n| (n.text.clone(), e.span)))
        .filter(|(name, _)| name != "all")
        .collect();
    let mut needed_at_minimum = Vec::new();
    if let Some(minimum) = minimum {
        let at_minimum = with_version(text, version_span, minimum);
        let rescan = directives::scan(0, &at_minimum);
        for directive in rescan.extensions.iter().filter(|e| !e.masked) {
            let Some(name) = &directive.name else {
                continue;
            };
            if !accepts(input, &blank(&at_minimum, directive.span), &settings) {
                needed_at_minimum.push(name.text.clone());
            }
        }
    }
    let mut needless = Vec::new();
    if accepted {
        for (name, span) in &extensions {
            if accepts(input, &blank(text, *span), &settings) {
                needless.push(NeedlessExtension {
                    name: name.clone(),
                    span: *span,
                });
            }
        }
    }
    Some(VersionReport {
        accepted,
        minimum,
        needed_at_minimum,
        needless,
    })
}
