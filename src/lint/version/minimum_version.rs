use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;

declare_rule! {
    /// ## What it does
    /// With `glint check --min-version`, tells the lowest `#version` (and
    /// profile) that accepts the shader: an info when the declared version is
    /// higher than needed, and, when the declared version rejects the shader
    /// but a later one accepts it, which. The answer comes from re-checking the
    /// shader at every version of its family with the same rules.
    ///
    /// `glint version FILES` prints the same report, with the extensions the
    /// minimum version still needs.
    ///
    /// ## Why is this bad?
    /// It is not: a higher `#version` than needed is valid. It is worth knowing
    /// because each version narrows the drivers that can run the shader.
    ///
    /// ## Example
    /// ```glsl
    /// #version 430 core
    /// out vec4 color;
    /// void main() { color = vec4(1.0); }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 130
    /// out vec4 color;
    /// void main() { color = vec4(1.0); }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §3.3 "Preprocessor" (`#version`); the version tables of `rules/`.
    pub static MINIMUM_VERSION = {
        code: "GL0106",
        name: "minimum-version",
        category: Notice,
        stages: None,
        fix: None,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    if !context.settings.min_version || context.stage.is_none() {
        return;
    }
    let Some(report) = context.minimum_report() else {
        return;
    };
    let span = context
        .scan
        .version
        .as_ref()
        .map_or(crate::syntax::Span::new(0, 0, 0), |v| v.span);
    let declared = context.version.number;
    match (report.accepted, report.minimum) {
        (true, Some(minimum)) if minimum.number < declared => {
            let mut diagnostic = Diagnostic::new(
                &MINIMUM_VERSION,
                span,
                format!("`{}` would accept this shader", minimum.directive()),
            )
            .note(format!("it is written for `#version {declared}`; a lower version runs on more drivers"));
            if !report.needed_at_minimum.is_empty() {
                diagnostic = diagnostic.note(format!(
                    "at that version it still needs {}",
                    report.needed_at_minimum.iter().map(|e| format!("`{e}`")).collect::<Vec<_>>().join(", ")
                ));
            }
            out.push(diagnostic);
        }
        (false, Some(minimum)) => out.push(
            Diagnostic::new(
                &MINIMUM_VERSION,
                span,
                format!("the shader needs `{}`", minimum.directive()),
            )
            .note(format!("`#version {declared}` rejects it; the errors above say what needs the later version")),
        ),
        _ => {}
    }
}
