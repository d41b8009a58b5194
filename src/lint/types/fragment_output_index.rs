use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::sema::typecheck::ProblemKind;

declare_rule! {
    /// ## What it does
    /// Reports a fragment shader output declared as an array and indexed by
    /// an expression that is not a constant expression, in GLSL ES (the
    /// `dynamic-fragment-output-index` row of `rules/language.toml`: desktop
    /// GLSL sets no such rule). A label points at the part of the index that
    /// is not constant.
    ///
    /// ## Why is this bad?
    /// Each element of a fragment output array goes to its own draw buffer,
    /// chosen when the shader is compiled. GLSL ES allows only constant
    /// integral indices into these arrays, so a run-time choice is a compile
    /// error there.
    ///
    /// ## Example
    /// ```glsl
    /// // file: example.frag
    /// #version 300 es
    /// precision mediump float;
    /// layout(location = 0) out vec4 colours[2];
    /// uniform int target;
    /// void main() {
    ///     colours[target] = vec4(1.0);
    ///     colours[1 - target] = vec4(0.0);
    /// }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// // file: example.frag
    /// #version 300 es
    /// precision mediump float;
    /// layout(location = 0) out vec4 colours[2];
    /// uniform int target;
    /// void main() {
    ///     colours[0] = target == 0 ? vec4(1.0) : vec4(0.0);
    ///     colours[1] = target == 1 ? vec4(1.0) : vec4(0.0);
    /// }
    /// ```
    ///
    /// ## References
    /// ESSL 3.00 §4.3.6, ESSL 3.10 §4.3.6 and ESSL 3.20 §4.3.6 "Output
    /// Variables" ("Fragment shader outputs declared as arrays may only be
    /// indexed by a constant integral expression").
    pub static FRAGMENT_OUTPUT_INDEX = {
        code: "GL0255",
        name: "fragment-output-index",
        category: Semantic,
        stages: Some(&[crate::syntax::Stage::Fragment]),
        fix: None,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    super::report(
        context,
        out,
        &FRAGMENT_OUTPUT_INDEX,
        ProblemKind::OutputIndex,
        "index the output with constants, selecting each element's value instead",
    );
}
