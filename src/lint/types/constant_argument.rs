use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::sema::typecheck::ProblemKind;

declare_rule! {
    /// ## What it does
    /// Reports an argument of a builtin function that the specification
    /// requires to be a constant expression and that is not one, or whose
    /// value is outside the stated range: the `offset` of `textureOffset`,
    /// `texelFetchOffset`, `textureLodOffset`, `textureGradOffset` and their
    /// projective forms, and the cluster size of the `subgroupClustered*`
    /// operations (at least 1 and a power of two). The functions and
    /// arguments are listed in `rules/builtins/constant_arguments.toml`.
    ///
    /// ## Why is this bad?
    /// The compiler needs these values to encode the instruction; the
    /// specification makes a non-constant one a compile error.
    ///
    /// ## Example
    /// ```glsl
    /// #version 330 core
    /// uniform sampler2D tex;
    /// uniform ivec2 shift;
    /// in vec2 uv;
    /// out vec4 color;
    /// void main() { color = textureOffset(tex, uv, shift); }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 330 core
    /// uniform sampler2D tex;
    /// uniform vec2 shift;
    /// in vec2 uv;
    /// out vec4 color;
    /// void main() { color = texture(tex, uv + shift / vec2(textureSize(tex, 0))); }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §8.9.2 "Texel Lookup Functions" ("The offset value must be a constant
    /// expression"); GLSL 1.30 §8.7; ESSL 3.00 §8.8; GL_KHR_shader_subgroup (clustered operations).
    pub static CONSTANT_ARGUMENT = {
        code: "GL0224",
        name: "constant-argument",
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
        &CONSTANT_ARGUMENT,
        ProblemKind::ConstantArgument,
        "pass a literal or a `const` variable with a constant initializer",
    );
}
