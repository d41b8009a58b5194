use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::syntax::parse::SyntaxErrorKind;

declare_rule! {
    /// ## What it does
    /// Reports an `#include` that leads back to a file already being included,
    /// with no include guard to stop the recursion.
    ///
    /// ## Why is this bad?
    /// Preprocessing such a file never ends; compilers stop with an error
    /// (nesting too deep).
    ///
    /// ## Example
    /// ```glsl
    /// #version 330 core
    /// #extension GL_GOOGLE_include_directive : require
    /// // this file is saved as example.frag: it includes itself
    /// #include "example.frag"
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
    /// GL_ARB_shading_language_include; GL_GOOGLE_include_directive (shaderc).
    pub static INCLUDE_CYCLE = {
        code: "GL0008",
        name: "include-cycle",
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
        &INCLUDE_CYCLE,
        &[SyntaxErrorKind::IncludeCycle],
        Some("add an include guard (`#ifndef NAME` / `#define NAME` ... `#endif`) to the files of the cycle"),
    );
}
