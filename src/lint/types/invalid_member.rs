use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::sema::typecheck::ProblemKind;

declare_rule! {
    /// ## What it does
    /// Reports a swizzle that selects components a vector does not have (`.z` of a
    /// `vec2`), mixes component sets (`.xg`), or has more than four components,
    /// a swizzle of a scalar (`f.xx`) where the version has none (before GLSL
    /// 4.20 without `GL_ARB_shading_language_420pack`, and in every ESSL
    /// version), and a member a struct or block does not declare.
    ///
    /// ## Why is this bad?
    /// The specification makes each of these a compile error.
    ///
    /// ## Example
    /// ```glsl
    /// #version 330 core
    /// in vec2 uv;
    /// out vec4 color;
    /// void main() { color = vec4(uv.xyz, 1.0); }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 330 core
    /// in vec2 uv;
    /// out vec4 color;
    /// void main() { color = vec4(uv.xy, 0.0, 1.0); }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §5.5 "Vector and Scalar Components and Length" and §5.7 "Structure and Array Operations";
    /// GLSL 4.20 §1.2.1 ("Allow swizzle operations on scalars"); ESSL 3.20 §5.5.
    pub static INVALID_MEMBER = {
        code: "GL0212",
        name: "invalid-member",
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
        &INVALID_MEMBER,
        ProblemKind::Member,
        "select components the value has, from one set: `xyzw`, `rgba` or `stpq`",
    );
}
