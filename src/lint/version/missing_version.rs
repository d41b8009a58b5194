use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::{Applicability, Diagnostic, Edit, Fix};
use crate::sema::version::VersionSource;
use crate::syntax::Span;

declare_rule! {
    /// ## What it does
    /// Tells that a shader has no `#version` directive, and which version it is
    /// therefore compiled as: GLSL 1.10 on desktop, ES 1.00 under
    /// `--default-version 100es`, or what `default-version` in `glint.toml` says.
    ///
    /// ## Why is this bad?
    /// It is valid, but a shader without `#version` gets the oldest language, and a
    /// reader (or another tool with another default) may assume a different one.
    ///
    /// ## Example
    /// ```glsl
    /// void main() { gl_FragColor = vec4(1.0); }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 110
    /// void main() { gl_FragColor = vec4(1.0); }
    /// ```
    ///
    /// ## References
    /// GLSL 1.10 §3.3 and GLSL 4.60 §3.3 (no `#version` means 1.10); ESSL 1.00 §3.4 (means 1.00).
    pub static MISSING_VERSION = {
        code: "GL0101",
        name: "missing-version",
        category: Notice,
        stages: None,
        fix: Always,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    if context.scan.version.is_some() {
        return;
    }
    let version = context.version;
    let spelled = if version.is_es() {
        format!("{} es", version.number)
    } else {
        version.number.to_string()
    };
    let from = match version.source {
        VersionSource::Config => "the configured default",
        _ => "the specification's default",
    };
    let spec = context
        .version_row()
        .map(|r| r.spec.as_str())
        .unwrap_or("§3.3");
    let shown = if version.number == 100 || version.number == 300 && version.is_es() {
        spelled.clone()
    } else {
        version.number.to_string()
    };
    out.push(
        Diagnostic::new(
            &MISSING_VERSION,
            Span::new(0, 0, 0),
            format!("no `#version` directive: compiled as GLSL {spelled}"),
        )
        .note(format!("{from} ({spec})"))
        .help(format!(
            "start the shader with `#version {shown}` to make this explicit"
        ))
        .fix(Fix {
            applicability: Applicability::Safe,
            message: format!("insert `#version {shown}`"),
            edits: vec![Edit {
                span: Span::new(0, 0, 0),
                replacement: format!("#version {shown}\n"),
            }],
        }),
    );
}
