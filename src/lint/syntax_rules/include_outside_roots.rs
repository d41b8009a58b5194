use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::syntax::parse::SyntaxErrorKind;

declare_rule! {
    /// ## What it does
    /// Refuses an `#include` that leaves every include root: `../../etc/passwd`,
    /// or an absolute path that is not under a root.
    ///
    /// ## Why is this bad?
    /// A shader should only read files of its project; glint does not follow it
    /// elsewhere unless `allow-include-outside-roots = true` is set in `glint.toml`.
    /// The include is not processed, so the shader cannot be compiled as written.
    ///
    /// ## Example
    /// ```glsl
    /// #version 330 core
    /// #extension GL_GOOGLE_include_directive : require
    /// #include "../../../../../../etc/hostname"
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
    /// GL_ARB_shading_language_include; glint's include roots (README, "Configuration").
    pub static INCLUDE_OUTSIDE_ROOTS = {
        code: "GL0007",
        name: "include-outside-roots",
        category: Syntax,
        stages: None,
        fix: None,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    super::report_syntax_errors(
        context,
        out,
        &INCLUDE_OUTSIDE_ROOTS,
        &[SyntaxErrorKind::IncludeOutsideRoots],
        Some("add the folder as an include root, or set `allow-include-outside-roots = true` in `glint.toml`"),
    );
}
