use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::sema::typecheck::ProblemKind;

declare_rule! {
    /// ## What it does
    /// Reports a `switch` whose expression is not an `int` or `uint` scalar, a
    /// `case` value that appears twice, a second `default` label, and a last
    /// label with no statement after it (GLSL 1.30–4.30, 4.60 and GLSL ES:
    /// the `switch-final-label-statement` rows of `rules/language.toml`;
    /// GLSL 4.40 and 4.50 dropped that rule), and a `switch` where the word is
    /// only reserved (GLSL 1.10, 1.20 and ESSL 1.00; `rules/keywords.toml`).
    ///
    /// ## Why is this bad?
    /// The specification makes each of these a compile error: the selector must
    /// be an integer scalar, every label must be unique, and a label must lead
    /// to a statement.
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
    /// GLSL 4.60 §6.2 "Selection" (`switch`: integer scalar; labels unique; "it
    /// is a compile-time error to have no statement between a label and the
    /// end of the switch statement"); GLSL 1.30 §6.2; GLSL 4.40 changes (bug
    /// 11856).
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
        "switch on an `int` or `uint`, give every label its own value, and follow the last label with a statement",
    );
}
