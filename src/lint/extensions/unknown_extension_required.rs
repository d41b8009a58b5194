use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;

declare_rule! {
    /// ## What it does
    /// Reports `#extension NAME : require` where NAME is no extension glint knows of.
    ///
    /// ## Why is this bad?
    /// The specification makes a `require`d extension that is not supported a
    /// compile error; an extension that does not exist is supported nowhere.
    ///
    /// ## Example
    /// ```glsl
    /// #version 330 core
    /// #extension GL_FOO_bar : require
    /// void main() {}
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 330 core
    /// void main() {}
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §3.3 (`require`: "give an error on the #extension if the extension is not supported").
    pub static UNKNOWN_EXTENSION_REQUIRED = {
        code: "GL0112",
        name: "unknown-extension-required",
        category: Syntax,
        stages: None,
        fix: None,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    for (name, behavior, _) in super::well_formed(&context.scan.extensions) {
        if behavior.text != "require" || !super::is_unknown(&name.text) {
            continue;
        }
        let diagnostic = Diagnostic::new(
            &UNKNOWN_EXTENSION_REQUIRED,
            name.span,
            format!("unknown extension `{}` is required", name.text),
        )
        .label(
            behavior.span,
            "`require` makes an unsupported extension a compile error",
        )
        .note("no GLSL extension of this name exists in the registry glint knows");
        out.push(super::with_suggestion(diagnostic, &name.text));
    }
}
