use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;

declare_rule! {
    /// ## What it does
    /// Reports `#extension NAME : enable` (or `warn`, `disable`) where NAME is no
    /// extension glint knows of.
    ///
    /// ## Why is this bad?
    /// The specification has the compiler warn and go on when an extension that is
    /// not `require`d is unsupported; the shader then runs without it, which is
    /// rarely what the author meant. The name is often a typo.
    ///
    /// ## Example
    /// ```glsl
    /// #version 330 core
    /// #extension GL_ARB_explicit_atrib_location : enable
    /// void main() {}
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 330 core
    /// #extension GL_ARB_explicit_attrib_location : enable
    /// void main() {}
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §3.3 (the behaviours of `#extension`); the OpenGL extension registry.
    pub static UNKNOWN_EXTENSION = {
        code: "GL0111",
        name: "unknown-extension",
        category: Portability,
        stages: None,
        fix: None,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    for (name, behavior, _) in super::well_formed(&context.scan.extensions) {
        if behavior.text == "require" || !super::is_unknown(&name.text) {
            continue;
        }
        let diagnostic = Diagnostic::new(
            &UNKNOWN_EXTENSION,
            name.span,
            format!("unknown extension `{}`", name.text),
        )
        .note(format!(
            "with `{}`, a compiler that does not support it warns and compiles the shader without it",
            behavior.text
        ));
        out.push(super::with_suggestion(diagnostic, &name.text));
    }
}
