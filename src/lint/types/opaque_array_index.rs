use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::sema::typecheck::ProblemKind;

declare_rule! {
    /// ## What it does
    /// Reports an array of samplers or images indexed by an expression that
    /// is not a constant expression, where the version allows only constant
    /// indices: GLSL 1.30 to 3.30 and GLSL ES 3.00 and 3.10, without a
    /// gpu_shader5 or bindless texture extension (the `dynamic-opaque-indexing`
    /// rows of `rules/language.toml`). A label points at the part of the index that
    /// is not constant.
    ///
    /// ## Why is this bad?
    /// From GLSL 1.30 to 3.30 a sampler array is a set of separately bound units,
    /// chosen when the shader is compiled; a run-time choice among them is a
    /// compile error. From GLSL 4.00 the index may vary, but must still be
    /// dynamically uniform.
    ///
    /// ## Example
    /// ```glsl
    /// #version 330 core
    /// uniform sampler2D layers[4];
    /// uniform int layer;
    /// in vec2 uv;
    /// out vec4 color;
    /// void main() {
    ///     color = texture(layers[layer], uv);
    /// }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 330 core
    /// uniform sampler2DArray layers;
    /// uniform int layer;
    /// in vec2 uv;
    /// out vec4 color;
    /// void main() {
    ///     color = texture(layers, vec3(uv, float(layer)));
    /// }
    /// ```
    ///
    /// ## References
    /// GLSL 3.30 §4.1.7 "Samplers" ("can only be indexed with integral constant
    /// expressions"); GLSL 4.00 §4.1.7 ("dynamically uniform integral
    /// expressions"); ESSL 3.00 §4.1.7.1; ESSL 3.20 §4.1.7.1;
    /// ARB_gpu_shader5.txt.
    pub static OPAQUE_ARRAY_INDEX = {
        code: "GL0252",
        name: "opaque-array-index",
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
        &OPAQUE_ARRAY_INDEX,
        ProblemKind::OpaqueIndex,
        "index with a constant, use a texture array (`sampler2DArray`) and a layer coordinate, or target GLSL 4.00",
    );
}
