use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::sema::typecheck::ProblemKind;

declare_rule! {
    /// ## What it does
    /// Reports an operator applied to operand types it has no form for: vectors of
    /// different sizes, a matrix and a vector whose sizes do not match, a relational
    /// operator on vectors, a logical operator on non-`bool`s, a bitwise operator on
    /// floats, mixed types GLSL ES will not convert, or `==`/`!=` on opaque
    /// values (samplers, images, atomic counters) or structures and arrays that
    /// hold them (GLSL 4.60 §4.1.7: opaque variables are not operands).
    ///
    /// ## Why is this bad?
    /// The specification defines each operator for certain operand types only;
    /// anything else is a compile error.
    ///
    /// ## Example
    /// ```glsl
    /// #version 330 core
    /// out vec4 color;
    /// void main() {
    ///     vec3 a = vec3(1.0);
    ///     vec2 b = vec2(2.0);
    ///     color = vec4(a + b, 1.0);
    /// }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 330 core
    /// out vec4 color;
    /// void main() {
    ///     vec3 a = vec3(1.0);
    ///     vec2 b = vec2(2.0);
    ///     color = vec4(a + vec3(b, 0.0), 1.0);
    /// }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §5.9 "Expressions" and §5.10 "Vector and Matrix Operations"; GLSL 1.10 §5.9.
    pub static INVALID_OPERANDS = {
        code: "GL0211",
        name: "invalid-operands",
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
        &INVALID_OPERANDS,
        ProblemKind::Operands,
        "convert one operand so that the types match (a constructor, or a swizzle)",
    );
}
