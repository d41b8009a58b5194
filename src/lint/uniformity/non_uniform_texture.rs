use super::{report, Wording};
use crate::declare_rule;
use crate::flow::tables::OperationKind;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::syntax::Stage;

declare_rule! {
    /// ## What it does
    /// Reports a texture lookup with an implicit level of detail (`texture`,
    /// `textureProj`, `textureOffset`, `texture2D`, `shadow2D`... anything
    /// without `Lod`, `Grad` or `Fetch`) in a fragment shader where control
    /// flow may be non-uniform: inside a branch or loop whose condition may
    /// differ between fragments, after a `discard` or `return` that only some
    /// fragments take, or in a function called from such a place. The list of
    /// functions is `rules/uniformity.toml`.
    ///
    /// ## Why is this bad?
    /// These lookups choose the mipmap level from implicit derivatives of the
    /// coordinates, which are undefined in non-uniform control flow. On a
    /// mipmapped texture the result is undefined: blocky seams along the edge
    /// of the branch are the usual symptom.
    ///
    /// ## Example
    /// ```glsl
    /// // file: example.frag
    /// #version 330 core
    /// in vec2 uv;
    /// in float mask;
    /// uniform sampler2D albedo;
    /// out vec4 color;
    /// void main() {
    ///     color = vec4(0.0);
    ///     if (mask > 0.5) {
    ///         color = texture(albedo, uv);
    ///     }
    /// }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// // file: example.frag
    /// #version 330 core
    /// in vec2 uv;
    /// in float mask;
    /// uniform sampler2D albedo;
    /// out vec4 color;
    /// void main() {
    ///     vec4 texel = texture(albedo, uv);
    ///     color = vec4(0.0);
    ///     if (mask > 0.5) {
    ///         color = texel;
    ///     }
    /// }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §8.9 "Texture Functions" ("Some texture functions (non-Lod and non-Grad
    /// versions) may require implicit derivatives. Implicit derivatives are undefined within
    /// non-uniform control flow"); §3.8.2 "Dynamically Uniform Expressions and Uniform Control Flow".
    pub static NON_UNIFORM_TEXTURE = {
        code: "GL0603",
        name: "non-uniform-texture",
        category: Correctness,
        stages: Some(&[Stage::Fragment]),
        fix: None,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let wording = Wording {
        direct: |name| {
            format!("`{name}` samples with an implicit level of detail in non-uniform control flow")
        },
        through: |function, name| {
            format!("`{name}` is reached in non-uniform control flow through this call of `{function}`")
        },
        note: "implicit derivatives are undefined in non-uniform control flow, so the mipmap level the lookup uses is undefined",
        once_per_branch: false,
        help: "sample before the branch, or use `textureGrad` with derivatives computed before it, or `textureLod`",
    };
    report(
        context,
        &NON_UNIFORM_TEXTURE,
        OperationKind::ImplicitLod,
        &wording,
        out,
    );
}
