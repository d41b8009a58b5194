use super::{report, Wording};
use crate::declare_rule;
use crate::flow::tables::OperationKind;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::syntax::Stage;

declare_rule! {
    /// ## What it does
    /// Reports a derivative (`dFdx`, `dFdy`, `fwidth` and their `Fine` and
    /// `Coarse` forms) in a fragment shader where control flow may be
    /// non-uniform: inside a branch or loop whose condition may differ between
    /// fragments, after a `discard` or `return` that only some fragments take,
    /// or in a function called from such a place.
    ///
    /// ## Why is this bad?
    /// Derivatives are computed from neighbouring fragments. When some of them
    /// do not execute the call, the specification leaves the result undefined;
    /// drivers return garbage or zero, which shows as seams and flicker.
    ///
    /// ## Example
    /// ```glsl
    /// // file: example.frag
    /// #version 330 core
    /// in float height;
    /// out vec4 color;
    /// void main() {
    ///     color = vec4(0.0);
    ///     if (height > 0.5) {
    ///         color = vec4(fwidth(height));
    ///     }
    /// }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// // file: example.frag
    /// #version 330 core
    /// in float height;
    /// out vec4 color;
    /// void main() {
    ///     float width = fwidth(height);
    ///     color = vec4(0.0);
    ///     if (height > 0.5) {
    ///         color = vec4(width);
    ///     }
    /// }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §8.14.1 "Derivative Functions" ("Derivatives are undefined within
    /// non-uniform control flow"); §3.8.2 "Dynamically Uniform Expressions and Uniform Control Flow".
    pub static NON_UNIFORM_DERIVATIVE = {
        code: "GL0602",
        name: "non-uniform-derivative",
        category: Correctness,
        stages: Some(&[Stage::Fragment]),
        fix: None,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let wording = Wording {
        direct: |name| format!("`{name}` is called in non-uniform control flow"),
        through: |function, name| {
            format!("`{name}` is reached in non-uniform control flow through this call of `{function}`")
        },
        note: "derivatives are undefined in non-uniform control flow: the neighbouring fragments they are computed from may not execute the call",
        once_per_branch: false,
        help: "compute the derivative before the branch, and use the result inside it",
    };
    report(
        context,
        &NON_UNIFORM_DERIVATIVE,
        OperationKind::Derivative,
        &wording,
        out,
    );
}
