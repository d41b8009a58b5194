use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::sema::typecheck::ProblemKind;

declare_rule! {
    /// ## What it does
    /// Reports a call that no overload accepts, even with the version's implicit
    /// conversions: a user function's overloads declared before the call, or a builtin's overloads
    /// for this version and stage (from `rules/builtins/functions.toml`, generic
    /// families bound consistently). Lists the overloads, closest first.
    /// It also reports a call that several user overloads match only through
    /// conversions: an error before GLSL 4.00, and from 4.00 (or
    /// `GL_ARB_gpu_shader5`) when none of them is the best match. From GLSL
    /// 1.20 a user function named like a builtin hides the builtin's overloads.
    ///
    /// ## Why is this bad?
    /// A call must match one declared prototype; otherwise the compiler rejects
    /// it. The classic cases: a library function called with the prototype of
    /// another version of the library, and `texture(sampler, float)`.
    ///
    /// ## Example
    /// ```glsl
    /// #version 330 core
    /// out vec4 color;
    /// float shade(vec3 normal, vec3 light) { return max(dot(normal, light), 0.0); }
    /// void main() { color = vec4(shade(vec3(0.0, 0.0, 1.0))); }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 330 core
    /// out vec4 color;
    /// float shade(vec3 normal, vec3 light) { return max(dot(normal, light), 0.0); }
    /// void main() { color = vec4(shade(vec3(0.0, 0.0, 1.0), vec3(0.0, 1.0, 0.0))); }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §6.1 "Function Definitions" (best match) and §6.1.1 "Function Calling Conventions"; GLSL
    /// 1.30 §6.1 (multiple ways to apply conversions); GLSL 4.60 §4.2.1 (hiding); GLSL 1.10 §6.1. The
    /// conversions and the ranking are the `implicit-*` and `overload-best-match` rows of `rules/language.toml`.
    pub static NO_MATCHING_OVERLOAD = {
        code: "GL0215",
        name: "no-matching-overload",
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
        &NO_MATCHING_OVERLOAD,
        ProblemKind::Overload,
        "call it with arguments of one declared overload, or declare the overload you need",
    );
}
