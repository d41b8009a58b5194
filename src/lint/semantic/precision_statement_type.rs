use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;

declare_rule! {
    /// ## What it does
    /// Reports a `precision` statement for a type other than `int`, `float`
    /// or an opaque type (samplers, images, `atomic_uint`), such as
    /// `precision highp vec4;`.
    ///
    /// ## Why is this bad?
    /// A default precision is set per basic type: `float` covers every float
    /// vector and matrix. The specification allows no other type in the
    /// statement and rejects the shader.
    ///
    /// ## Example
    /// ```glsl
    /// #version 300 es
    /// precision highp vec4;
    /// out highp vec4 color;
    /// void main() { color = vec4(1.0); }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 300 es
    /// precision highp float;
    /// out vec4 color;
    /// void main() { color = vec4(1.0); }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §4.7.4 "Default Precision Qualifiers" ("The type field can be either
    /// int or float or any of the opaque types"); GLSL 1.30 §4.5.3; ESSL 1.00 §4.5.3;
    /// ESSL 3.00 §4.5.4.
    pub static PRECISION_STATEMENT_TYPE = {
        code: "GL0239",
        name: "precision-statement-type",
        category: Semantic,
        stages: None,
        fix: None,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let Some(placement) = context.placement() else {
        return;
    };
    for &span in &placement.precision_types {
        let ty = context.text_at(span);
        out.push(
            Diagnostic::new(
                &PRECISION_STATEMENT_TYPE,
                span,
                format!("a `precision` statement for `{ty}`"),
            )
            .note("a default precision is set for `int`, `float` and the opaque types only")
            .help("name the basic type: `float` sets the default for every float vector and matrix, `int` for the integer ones"),
        );
    }
}
