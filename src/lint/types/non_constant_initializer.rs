use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::sema::typecheck::ProblemKind;

declare_rule! {
    /// ## What it does
    /// Reports a `const` variable whose initializer is not a constant
    /// expression, and, in GLSL ES, a global variable whose initializer is not
    /// one.
    ///
    /// A constant expression is made of literals, `const` variables with
    /// constant initializers, builtin constants, constructors and builtin
    /// function calls on these; uniforms, inputs, ordinary variables, function
    /// parameters (even `const` ones) and calls to the shader's own functions
    /// are not. From GLSL 4.20, a *local* `const` may be initialised with any
    /// expression (it is then read-only, not constant), as may a desktop global
    /// without storage qualifier; `rules/language.toml` holds these facts.
    ///
    /// ## Why is this bad?
    /// The specification makes a non-constant initializer in these places a
    /// compile error.
    ///
    /// ## Example
    /// ```glsl
    /// #version 330 core
    /// uniform float scale;
    /// const float half_scale = scale * 0.5;
    /// out vec4 color;
    /// void main() { color = vec4(half_scale); }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 330 core
    /// uniform float scale;
    /// out vec4 color;
    /// void main() {
    ///     float half_scale = scale * 0.5;
    ///     color = vec4(half_scale);
    /// }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §4.3.2 "Constant Qualifier" and §4.3.3 "Constant Expressions";
    /// GLSL 1.20 §4.3.2; ESSL 1.00 §4.3 and ESSL 3.20 §4.3 (global initializers);
    /// EXT_shader_non_constant_global_initializers.
    pub static NON_CONSTANT_INITIALIZER = {
        code: "GL0220",
        name: "non-constant-initializer",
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
        &NON_CONSTANT_INITIALIZER,
        ProblemKind::NotConstant,
        "initialise it from constants only, or drop `const` and compute the value in the function that uses it",
    );
}
