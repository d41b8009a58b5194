use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;

declare_rule! {
    /// ## What it does
    /// Reports a function with a non-`void` return type that some path leaves
    /// without a `return` statement: an `if` whose `else` does not return, a
    /// loop that can end, a `switch` without `default`, or no `return` at all.
    ///
    /// ## Why is this bad?
    /// The value the caller receives on such a path is undefined. Most GLSL
    /// compilers accept the function (the specification does not make it an
    /// error), and the shader then renders differently on different drivers.
    ///
    /// ## Example
    /// ```glsl
    /// #version 330 core
    /// in float x;
    /// out vec4 color;
    /// float sign_of(float v) {
    ///     if (v > 0.0) {
    ///         return 1.0;
    ///     } else if (v < 0.0) {
    ///         return -1.0;
    ///     }
    /// }
    /// void main() { color = vec4(sign_of(x)); }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 330 core
    /// in float x;
    /// out vec4 color;
    /// float sign_of(float v) {
    ///     if (v > 0.0) {
    ///         return 1.0;
    ///     } else if (v < 0.0) {
    ///         return -1.0;
    ///     }
    ///     return 0.0;
    /// }
    /// void main() { color = vec4(sign_of(x)); }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §6.4 "Jumps" (`return` with an expression in a function that returns a value).
    pub static MISSING_RETURN = {
        code: "GL0302",
        name: "missing-return",
        category: Correctness,
        stages: None,
        fix: None,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    for missing in &context.flow().missing_returns {
        let name = &missing.function;
        let mut diagnostic = Diagnostic::new(
            &MISSING_RETURN,
            missing.name_span,
            format!("`{name}` can reach its end without returning a value"),
        );
        if let Some(last) = missing.last {
            diagnostic = diagnostic.label(
                last,
                "control can leave this statement and fall off the end",
            );
        }
        out.push(
            diagnostic
                .note("the caller then receives an undefined value")
                .help("end the function with a `return`, or return on every branch"),
        );
    }
}
