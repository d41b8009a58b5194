use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::syntax::parse::SyntaxErrorKind;

declare_rule! {
    /// ## What it does
    /// Reports a preprocessor error: an `#error` directive that is reached, a
    /// malformed `#define`, `#if` or `#line`, an `#endif` without `#if`, an
    /// `#if` (`#ifdef`, `#ifndef`) that the file never closes with `#endif`.
    ///
    /// ## Why is this bad?
    /// The specification makes these compile errors; `#error` exists to stop compilation.
    ///
    /// ## Example
    /// ```glsl
    /// #version 330 core
    /// #if 1
    /// #error this configuration is not supported
    /// #endif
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
    /// GLSL 4.60 §3.3 "Preprocessor"; GLSL 1.10 §3.3.
    pub static PREPROCESSOR_ERROR = {
        code: "GL0005",
        name: "preprocessor-error",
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
        &PREPROCESSOR_ERROR,
        &[SyntaxErrorKind::Preprocessor],
        None,
    );
    for &span in &context.scan.unterminated_conditionals {
        out.push(
            Diagnostic::new(&PREPROCESSOR_ERROR, span, "this conditional has no matching `#endif`")
                .note("every `#if`, `#ifdef` and `#ifndef` must be closed by an `#endif` in the same file")
                .help("add `#endif` where the conditional section ends"),
        );
    }
}
