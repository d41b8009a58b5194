use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;

declare_rule! {
    /// ## What it does
    /// Reports an `#extension` directive that comes after the first
    /// non-preprocessor token of the shader (a declaration or a function).
    ///
    /// ## Why is this bad?
    /// Unless an extension says otherwise, its directive must occur before any
    /// non-preprocessor token. glslang and Mesa only warn on desktop GLSL, but the
    /// specification says "must", and stricter drivers reject the shader.
    ///
    /// ## Example
    /// ```glsl
    /// #version 330 core
    /// out vec4 color;
    /// #extension GL_ARB_separate_shader_objects : enable
    /// void main() { color = vec4(1.0); }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 330 core
    /// #extension GL_ARB_separate_shader_objects : enable
    /// out vec4 color;
    /// void main() { color = vec4(1.0); }
    /// ```
    ///
    /// ## References
    /// GLSL 1.10–4.60 §3.3 ("the extension directives must occur before any non-preprocessor tokens"); ESSL 1.00 §3.4.
    pub static MISPLACED_EXTENSION = {
        code: "GL0113",
        name: "misplaced-extension",
        category: Syntax,
        stages: None,
        fix: None,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let Some(first_code) = context.scan.first_code_token else {
        return;
    };
    for directive in context
        .scan
        .extensions
        .iter()
        .filter(|d| d.after_code && !d.masked)
    {
        out.push(
            Diagnostic::new(
                &MISPLACED_EXTENSION,
                directive.span,
                "`#extension` after the first declaration",
            )
            .label(first_code, "the first non-preprocessor token")
            .note("extension directives must occur before any non-preprocessor tokens")
            .help("move the `#extension` line up, right after `#version`"),
        );
    }
}
