use crate::declare_rule;
use crate::lint::diagnostic::Diagnostic;
use crate::lint::engine::{FileReport, Verdict};
use crate::lint::settings::Settings;
use crate::oracle::{MessageSeverity, OracleReport, OracleVerdict};
use crate::syntax::Span;

declare_rule! {
    /// ## What it does
    /// Reports a shader (or a program) on which glint and an independent
    /// compiler disagree, under `--cross-check`: glint rejects what the other
    /// accepts, or the reverse. The diagnostic quotes every tool's message.
    ///
    /// Only `glint check --cross-check ...` and `glint link --cross-check ...`
    /// run it, because it needs the other tool's verdict.
    ///
    /// ## Why is this bad?
    /// One of the two is wrong, or the specification leaves room: a driver that
    /// accepts what the specification forbids (or the reverse) makes a shader
    /// work on one machine and fail on the next. Each disagreement is a bug in
    /// glint, in the other tool, or a portability hazard worth knowing.
    ///
    /// ## Example
    /// ```glsl
    /// // file: example.vert
    /// #version 140
    /// in vec4 position;
    /// void main() { gl_Position = gl_ModelViewMatrix * position; }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// // file: example.vert
    /// #version 140
    /// uniform mat4 model_view;
    /// in vec4 position;
    /// void main() { gl_Position = model_view * position; }
    /// ```
    ///
    /// ## References
    /// `glint disagreements` and `docs/accuracy.md`; glslang (the Khronos
    /// reference compiler); GLSL 1.40 §7.5 (the matrix state was removed).
    pub static ORACLE_DISAGREEMENT = {
        code: "GL0801",
        name: "oracle-disagreement",
        category: Notice,
        stages: None,
        fix: None,
        reported_by: "the oracle layer, after the cross-checks ran (`cross_check_file`)",
    }
}

/// Whether glint and the oracle disagree on a shader's compile verdict.
pub fn file_disagrees(report: &FileReport, oracle: &OracleReport) -> bool {
    oracle.verdict.is_decided()
        && (report.verdict == Verdict::Reject) != (oracle.verdict == OracleVerdict::Reject)
}

/// Whether glint and the oracle disagree on whether a program links.
pub fn program_disagrees(report: &FileReport, oracle: &OracleReport) -> bool {
    let glint_rejects = report
        .diagnostics
        .iter()
        .any(|d| d.rule.category.is_spec_error());
    oracle.verdict.is_decided() && glint_rejects != (oracle.verdict == OracleVerdict::Reject)
}

/// The disagreement diagnostics of one shader, one per disagreeing oracle,
/// as the file's selection and severities make them.
pub fn cross_check_file(
    report: &FileReport,
    oracles: &[OracleReport],
    settings: &Settings,
) -> Vec<Diagnostic> {
    let rejected = |d: &&Diagnostic| d.rejects();
    disagreements(
        report,
        oracles,
        settings,
        ("compile", "accepts the shader", "glint accepts it"),
        |oracle| file_disagrees(report, oracle),
        rejected,
    )
}

/// The disagreement diagnostics of a linked program (`report` is its `LinkReport::report`).
pub fn cross_check_program(
    report: &FileReport,
    oracles: &[OracleReport],
    settings: &Settings,
) -> Vec<Diagnostic> {
    let spec_error = |d: &&Diagnostic| d.rule.category.is_spec_error();
    disagreements(
        report,
        oracles,
        settings,
        ("link", "links the program", "glint links it"),
        |oracle| program_disagrees(report, oracle),
        spec_error,
    )
}

fn disagreements(
    report: &FileReport,
    oracles: &[OracleReport],
    settings: &Settings,
    (what, they_accept, we_accept): (&str, &str, &str),
    disagrees: impl Fn(&OracleReport) -> bool,
    glint_error: impl Fn(&&Diagnostic) -> bool,
) -> Vec<Diagnostic> {
    let selection = settings.selection_for(&report.path);
    if !selection.enabled(&ORACLE_DISAGREEMENT) {
        return Vec::new();
    }
    let mut out = Vec::new();
    for oracle in oracles.iter().filter(|o| disagrees(o)) {
        let tool = oracle.oracle.name();
        let ours = report.diagnostics.iter().find(|d| glint_error(d));
        let mut diagnostic = match (oracle.verdict, ours) {
            (OracleVerdict::Accept, Some(ours)) => Diagnostic::new(
                &ORACLE_DISAGREEMENT,
                ours.span,
                format!("glint reports a {what} error here, {tool} {they_accept}"),
            )
            .note(format!(
                "glint: {} ({}): {}",
                ours.rule.code, ours.rule.name, ours.message
            )),
            (OracleVerdict::Accept, None) => Diagnostic::new(
                &ORACLE_DISAGREEMENT,
                Span::new(0, 0, 0),
                format!("glint reports a {what} error, {tool} {they_accept}"),
            ),
            _ => {
                // The first error glslang placed in one of our files.
                let span = oracle
                    .messages
                    .iter()
                    .filter(|m| m.severity == MessageSeverity::Error)
                    .find_map(|m| {
                        let line = m.line?;
                        let file = m.file.as_deref()?;
                        let id = if file == report.path {
                            0
                        } else {
                            report.sources.find(file)?
                        };
                        Some(line_span(report, id, line))
                    })
                    .unwrap_or(Span::new(0, 0, 0));
                Diagnostic::new(
                    &ORACLE_DISAGREEMENT,
                    span,
                    format!("{tool} reports a {what} error here, {we_accept}"),
                )
            }
        };
        for message in oracle
            .messages
            .iter()
            .filter(|m| m.severity == MessageSeverity::Error)
        {
            let position = match message.line {
                Some(line) => format!("line {line}: "),
                None => String::new(),
            };
            diagnostic = diagnostic.note(format!("{tool}: {position}{}", message.text));
        }
        diagnostic = diagnostic.help(
            "one of the tools is wrong, or the shader is not portable: see `glint disagreements`",
        );
        diagnostic.severity = selection.severity(&ORACLE_DISAGREEMENT);
        out.push(diagnostic);
    }
    out
}

/// The span of 1-based `line` of a file of the report, without its line break.
fn line_span(report: &FileReport, file: u32, line: u32) -> Span {
    let main = report.sources.get(file);
    let index = (line as usize)
        .saturating_sub(1)
        .min(main.line_count().saturating_sub(1));
    let start = main.line_start(index);
    Span::new(file, start, start + main.line_text(index).len())
}
