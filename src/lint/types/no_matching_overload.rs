use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::sema::typecheck::ProblemKind;

declare_rule! {
    /// ## What it does
    /// Reports a call that no overload accepts, even with the version's implicit
    /// conversions: a user function's declared overloads, or a builtin's overloads
    /// for this version and stage (from `rules/builtins/functions.toml`, generic
    /// families bound consistently). Lists the overloads, closest first.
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
    /// GLSL 4.60 §6.1 "Function Definitions" and §6.1.1 "Function Calling Conventions"; GLSL 1.10 §6.1.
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
