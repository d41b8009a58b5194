use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::sema::typecheck::ProblemKind;

declare_rule! {
    /// ## What it does
    /// Reports an implicit conversion, in an initializer or an assignment,
    /// that can change the value: `int` to `uint` (a negative value wraps) and
    /// `int` or `uint` to `float` (integers above 2^24 are rounded). Constants
    /// that convert exactly (`float x = 1;`) are not reported. Off by default
    /// (category `pedantic`): enable it with `--extend-select lossy-conversion`.
    ///
    /// ## Why is this bad?
    /// GLSL inserts these conversions silently (from 1.20, and `int` to `uint`
    /// from 4.00); the result differs from the source value on the inputs that
    /// matter least often, which makes the bug hard to find. It is valid GLSL.
    ///
    /// ## Example
    /// ```glsl
    /// #version 400 core
    /// uniform int offset;
    /// out vec4 color;
    /// void main() {
    ///     uint index = offset;
    ///     color = vec4(float(index));
    /// }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 400 core
    /// uniform int offset;
    /// out vec4 color;
    /// void main() {
    ///     uint index = uint(max(offset, 0));
    ///     color = vec4(float(index));
    /// }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §4.1.10 "Implicit Conversions"; GLSL 4.60 §4.1.3 (integer ranges),
    /// §4.1.4 (single-precision floats have 24 bits of mantissa).
    pub static LOSSY_CONVERSION = {
        code: "GL0304",
        name: "lossy-conversion",
        category: Pedantic,
        stages: None,
        fix: None,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    super::report(
        context,
        out,
        &LOSSY_CONVERSION,
        ProblemKind::Lossy,
        "convert explicitly with a constructor (`uint(...)`, `float(...)`) where the conversion is intended",
    );
}
