use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;

declare_rule! {
    /// ## What it does
    /// With `glint check --min-version`, reports an `#extension` line that the
    /// shader does not need at its version: removing it leaves the shader
    /// accepted. An extension that the version already includes
    /// (`GL_ARB_explicit_attrib_location` under `#version 330`) is the usual case.
    ///
    /// ## Why is this bad?
    /// It is valid, but it asks the driver for something the shader does not
    /// use, and a driver without the extension then fails a `require` for nothing.
    ///
    /// ## Example
    /// ```glsl
    /// #version 330 core
    /// #extension GL_ARB_explicit_attrib_location : require
    /// layout(location = 0) out vec4 color;
    /// void main() { color = vec4(1.0); }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 330 core
    /// layout(location = 0) out vec4 color;
    /// void main() { color = vec4(1.0); }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §3.3 (`#extension`); `rules/extensions.toml`.
    pub static NEEDLESS_EXTENSION = {
        code: "GL0116",
        name: "needless-extension",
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
    for extension in &report.needless {
        out.push(
            Diagnostic::new(
                &NEEDLESS_EXTENSION,
                extension.span,
                format!("`{}` is not needed at this version", extension.name),
            )
            .note("the shader is accepted without this line")
            .help("remove the `#extension` line"),
        );
    }
}
