use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::sema::typecheck::ProblemKind;

declare_rule! {
    /// ## What it does
    /// Reports a write (`=`, a compound assignment, `++`, `--`) to something that
    /// cannot be written: a `const`, a `uniform`, a stage input or `attribute`, a
    /// builtin input such as `gl_FragCoord`, a `const` parameter, a swizzle
    /// that names a component twice (`v.xx = ...`), or what is no variable at
    /// all: a literal, an operator's or a call's result. Passing any of these
    /// to an `out` or `inout` parameter counts as a write.
    ///
    /// ## Why is this bad?
    /// These are not l-values; the specification makes writing them a compile error.
    ///
    /// ## Example
    /// ```glsl
    /// #version 330 core
    /// uniform float exposure;
    /// out vec4 color;
    /// void main() {
    ///     exposure = 2.0;
    ///     color = vec4(exposure);
    /// }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 330 core
    /// uniform float exposure;
    /// out vec4 color;
    /// void main() {
    ///     float scaled = exposure * 2.0;
    ///     color = vec4(scaled);
    /// }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §5.8 "Assignments" (l-values), §4.3.2 (`const`), §4.3.5 (uniforms are read-only),
    /// §5.5 (no repeated components in an l-value swizzle).
    pub static READ_ONLY_ASSIGNMENT = {
        code: "GL0217",
        name: "read-only-assignment",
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
        &READ_ONLY_ASSIGNMENT,
        ProblemKind::ReadOnly,
        "copy the value into a local variable and change that",
    );
}
