use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::sema::typecheck::ProblemKind;

declare_rule! {
    /// ## What it does
    /// Reports an array declared with a size that is zero or negative.
    ///
    /// ## Why is this bad?
    /// An array size must be a constant integral expression greater than zero;
    /// the specification makes anything else a compile error.
    ///
    /// ## Example
    /// ```glsl
    /// #version 330 core
    /// uniform float weights[0];
    /// out vec4 color;
    /// void main() { color = vec4(1.0); }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 330 core
    /// uniform float weights[4];
    /// out vec4 color;
    /// void main() { color = vec4(weights[0]); }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §4.1.9 "Arrays" ("the size must be ... greater than zero"); GLSL 1.10 §4.1.9.
    pub static INVALID_ARRAY_SIZE = {
        code: "GL0214",
        name: "invalid-array-size",
        category: Semantic,
        stages: None,
        fix: None,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    super::report(
        context,
        out,
        &INVALID_ARRAY_SIZE,
        ProblemKind::ArraySize,
        "size the array with a constant integer expression greater than zero",
    );
}
