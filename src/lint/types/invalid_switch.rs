use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::sema::typecheck::ProblemKind;

declare_rule! {
    /// ## What it does
    /// Reports a `switch` whose expression is not an `int` or `uint` scalar, a
    /// `case` value that appears twice, and a second `default` label.
    ///
    /// ## Why is this bad?
    /// The specification makes each of these a compile error: the selector must
    /// be an integer scalar, and every label must be unique.
    ///
    /// ## Example
    /// ```glsl
    /// #version 330 core
    /// uniform int mode;
    /// out vec4 color;
    /// void main() {
    ///     switch (mode) {
    ///     case 0: color = vec4(0.0); break;
    ///     case 0: color = vec4(1.0); break;
    ///     }
    /// }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 330 core
    /// uniform int mode;
    /// out vec4 color;
    /// void main() {
    ///     switch (mode) {
    ///     case 0: color = vec4(0.0); break;
    ///     case 1: color = vec4(1.0); break;
    ///     }
    /// }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §6.2 "Selection" (`switch`: integer scalar; labels unique); GLSL 1.30 §6.2.
    pub static INVALID_SWITCH = {
        code: "GL0218",
        name: "invalid-switch",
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
        &INVALID_SWITCH,
        ProblemKind::Switch,
        "switch on an `int` or `uint`, and give every label its own value",
    );
}
