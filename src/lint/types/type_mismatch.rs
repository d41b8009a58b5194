use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::sema::typecheck::ProblemKind;

declare_rule! {
    /// ## What it does
    /// Reports a value of the wrong type where the types are all known: an
    /// initializer or assignment that does not convert, a `return` of the wrong
    /// type (or a missing or extra return value), a condition that is not a `bool`.
    ///
    /// Implicit conversions follow the version: none in GLSL ES and 1.10, `int`
    /// to `float` from 1.20, `uint` to `float` from 1.30, to `uint` and `double`
    /// from 4.00.
    ///
    /// ## Why is this bad?
    /// The specification makes each of these a compile error. Desktop drivers are
    /// often lenient (`float x = 1;` under `#version 100`), so the error appears
    /// on the next driver.
    ///
    /// ## Example
    /// ```glsl
    /// #version 330 core
    /// out vec4 color;
    /// void main() {
    ///     vec3 tint = vec4(1.0);
    ///     color = vec4(tint, 1.0);
    /// }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 330 core
    /// out vec4 color;
    /// void main() {
    ///     vec3 tint = vec3(1.0);
    ///     color = vec4(tint, 1.0);
    /// }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §4.1.10 "Implicit Conversions", §5.8 "Assignments", §6.1 (`return`), §6.2 (conditions);
    /// ESSL 3.00 §4.1.10.
    pub static TYPE_MISMATCH = {
        code: "GL0210",
        name: "type-mismatch",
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
        &TYPE_MISMATCH,
        ProblemKind::Mismatch,
        "convert explicitly with a constructor, or change the declaration's type",
    );
}
