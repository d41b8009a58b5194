use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::syntax::parse::SyntaxErrorKind;

declare_rule! {
    /// ## What it does
    /// Reports an `#include` whose file cannot be found or read, from the including
    /// file's folder (for `"..."`) or any include root (`-I`, `include` in `glint.toml`).
    ///
    /// ## Why is this bad?
    /// Under `GL_GOOGLE_include_directive` and `GL_ARB_shading_language_include`
    /// an include that cannot be resolved is a compile error.
    ///
    /// ## Example
    /// ```glsl
    /// #version 330 core
    /// #extension GL_GOOGLE_include_directive : require
    /// #include "missing/lighting.glsl"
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
    /// GL_ARB_shading_language_include (§3.3 additions); GL_GOOGLE_include_directive (shaderc).
    pub static INCLUDE_NOT_FOUND = {
        code: "GL0006",
        name: "include-not-found",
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
        &INCLUDE_NOT_FOUND,
        &[SyntaxErrorKind::IncludeNotFound],
        Some("add the folder that holds it with `-I DIR` or `include = [\"DIR\"]` in `glint.toml`"),
    );
}
