//! Programs: several shaders (any number per stage) checked together. Each
//! shader is checked alone first; those that compiled and have a stage go
//! into a [`ProgramContext`], and the program rules (`lint::program`) run on
//! it. The result is one [`FileReport`] per program whose source map holds
//! every shader's main file, so that the renderers show diagnostics that point
//! into several files.

pub mod interface;

use std::path::PathBuf;

use crate::lint::program::{self, HostInterface, ProgramContext, ProgramShader, Unlinkable};
use crate::lint::{check_source, FileReport, Input, Settings, Severity, Verdict};
use crate::syntax::{SourceFile, SourceMap};

/// A program to link: its name (for reports), its shaders and what the host provides.
#[derive(Debug, Clone)]
pub struct Program {
    pub name: String,
    pub inputs: Vec<Input>,
    pub host: Option<HostInterface>,
}

#[derive(Debug)]
pub struct LinkReport {
    pub name: String,
    pub files: Vec<PathBuf>,
    /// The program's diagnostics; `sources` holds the main file of every shader.
    pub report: FileReport,
    /// Each shader checked alone (empty when the report came from the cache).
    pub checks: Vec<FileReport>,
}

impl LinkReport {
    pub fn errors(&self) -> usize {
        self.count(Severity::Error)
    }

    pub fn warnings(&self) -> usize {
        self.count(Severity::Warning)
    }

    fn count(&self, severity: Severity) -> usize {
        self.report
            .diagnostics
            .iter()
            .filter(|d| d.severity == severity)
            .count()
    }
}

/// A name for a program given by its files: the files' common base name, or
/// the first file's.
pub fn default_name(inputs: &[Input]) -> String {
    let stems: Vec<String> = inputs
        .iter()
        .filter_map(|i| i.path.file_stem())
        .map(|s| s.to_string_lossy().into_owned())
        .collect();
    match stems.first() {
        Some(first) if stems.iter().all(|s| s == first) => first.clone(),
        Some(_) => stems.join("+"),
        None => "program".into(),
    }
}

/// Links the given shaders as one program.
pub fn link(inputs: &[Input], settings: &Settings) -> LinkReport {
    link_program(
        &Program {
            name: default_name(inputs),
            inputs: inputs.to_vec(),
            host: None,
        },
        settings,
    )
}

pub fn link_program(program: &Program, settings: &Settings) -> LinkReport {
    let mut sources: Option<SourceMap> = None;
    let mut shaders = Vec::new();
    let mut unlinkable = Vec::new();
    let mut first_version = None;
    let mut verdict = Verdict::Accept;
    let mut checks = Vec::new();
    for input in &program.inputs {
        let shown = crate::syntax::parse::shown_path(&input.path);
        let main = SourceFile::from_bytes(&input.path, &input.bytes);
        let file = match &mut sources {
            None => {
                sources = Some(SourceMap::new(main));
                0
            }
            Some(map) => map.add(main),
        };
        let checked = check_source(input, settings);
        let Some(first) = checked.first() else {
            continue;
        };
        first_version.get_or_insert(first.version);
        let (rejected, stage, version) =
            (first.verdict == Verdict::Reject, first.stage, first.version);
        checks.extend(checked);
        if rejected {
            verdict = Verdict::Reject;
            unlinkable.push(Unlinkable {
                shown,
                file,
                does_not_compile: true,
            });
            continue;
        }
        let Some(stage) = stage else {
            unlinkable.push(Unlinkable {
                shown,
                file,
                does_not_compile: false,
            });
            continue;
        };
        let Some((parsed, resolution)) = crate::lint::engine::analysis(input, settings) else {
            continue;
        };
        let Some(unit) = parsed.unit else {
            continue;
        };
        shaders.push(ProgramShader::new(
            input.path.clone(),
            shown,
            stage,
            version,
            file,
            unit,
            parsed.renames,
            resolution,
            &parsed.precise_redeclarations,
        ));
    }
    let sources = sources.unwrap_or_else(|| SourceMap::new(SourceFile::from_bytes("", b"")));
    let context = ProgramContext {
        name: &program.name,
        shaders: &shaders,
        unlinkable: &unlinkable,
        sources: &sources,
        settings,
        host: program.host.as_ref(),
    };
    let mut diagnostics = program::run(&context);
    for diagnostic in &mut diagnostics {
        diagnostic
            .notes
            .insert(0, format!("in the program `{}`", program.name));
    }
    let files: Vec<PathBuf> = program.inputs.iter().map(|i| i.path.clone()).collect();
    LinkReport {
        name: program.name.clone(),
        report: FileReport {
            path: files.first().cloned().unwrap_or_default(),
            stage: None,
            stage_source: None,
            version: first_version.unwrap_or(crate::sema::version::ShaderVersion {
                number: settings.default_version.0,
                profile: settings.default_version.1,
                source: crate::sema::version::VersionSource::Default,
            }),
            verdict,
            diagnostics,
            sources,
            stage_macro: None,
        },
        checks,
        files,
    }
}

/// The report as plain text (the human renderer without colour) and a summary line.
pub fn render(report: &LinkReport) -> String {
    let mut buffer = codespan_reporting::term::termcolor::Buffer::no_color();
    let _ = crate::report::render_human(std::slice::from_ref(&report.report), &mut buffer);
    let mut out = String::from_utf8_lossy(buffer.as_slice()).into_owned();
    out.push_str(&summary(report));
    out
}

pub fn summary(report: &LinkReport) -> String {
    let names: Vec<String> = report
        .files
        .iter()
        .map(|f| crate::syntax::parse::shown_path(f))
        .collect();
    let plural = |n: usize| if n == 1 { "" } else { "s" };
    format!(
        "linked `{}` ({}): {} error{}, {} warning{}\n",
        report.name,
        names.join(" + "),
        report.errors(),
        plural(report.errors()),
        report.warnings(),
        plural(report.warnings()),
    )
}
