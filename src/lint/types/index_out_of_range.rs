use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::sema::typecheck::ProblemKind;

declare_rule! {
    /// ## What it does
    /// Reports a constant index outside a vector, a matrix or an array of known
    /// size: `v[4]` of a `vec4`, `m[3]` of a `mat3`, `a[-1]`.
    ///
    /// ## Why is this bad?
    /// Indexing with a constant expression outside the bounds is a compile error;
    /// only non-constant out-of-range indices are left undefined at run time.
    ///
    /// ## Example
    /// ```glsl
    /// #version 330 core
    /// out vec4 color;
    /// void main() {
    ///     vec4 v = vec4(1.0);
    ///     color = vec4(v[4]);
    /// }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 330 core
    /// out vec4 color;
    /// void main() {
    ///     vec4 v = vec4(1.0);
    ///     color = vec4(v[3]);
    /// }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §5.5 "Vector and Scalar Components and Length", §5.6 "Matrix Components",
    /// §4.1.9 "Arrays" ("indexing ... with a constant expression ... out of range is a compile-time error").
    pub static INDEX_OUT_OF_RANGE = {
        code: "GL0213",
        name: "index-out-of-range",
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
        &INDEX_OUT_OF_RANGE,
        ProblemKind::Index,
        "use an index within the bounds",
    );
}
