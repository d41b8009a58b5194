use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;

declare_rule! {
    /// ## What it does
    /// Reports a name declared twice in the same scope (a variable, parameter or
    /// struct), a variable and a function of the same name, and a function
    /// defined twice with the same parameter types.
    ///
    /// ## Why is this bad?
    /// Only functions overload; any other name may be declared once per scope,
    /// and a function may have one body per signature. The specification makes
    /// both compile errors. A function's parameters share the scope of its body's
    /// outermost block, so a local cannot reuse a parameter's name there.
    ///
    /// ## Example
    /// ```glsl
    /// #version 330 core
    /// out vec4 color;
    /// void main() {
    ///     float weight = 1.0;
    ///     float weight = 2.0;
    ///     color = vec4(weight);
    /// }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 330 core
    /// out vec4 color;
    /// void main() {
    ///     float weight = 1.0;
    ///     weight = 2.0;
    ///     color = vec4(weight);
    /// }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §4.2.2 "Scoping" and §6.1 "Function Definitions"; GLSL 1.10 §4.2.
    pub static REDEFINITION = {
        code: "GL0203",
        name: "redefinition",
        category: Semantic,
        stages: None,
        fix: None,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let Some(resolution) = context.resolution else {
        return;
    };
    let target = crate::lint::names::target(context, &context.enabled_extensions);
    let shared = crate::sema::builtins::builtins().feature("shared-function-namespace", &target);
    for redefinition in &resolution.redefinitions {
        // GLSL 1.10 gives functions a name space of their own.
        if redefinition.function_and_variable && !shared {
            continue;
        }
        let name = &redefinition.name;
        let diagnostic = if redefinition.function_body {
            Diagnostic::new(&REDEFINITION, redefinition.span, format!("`{name}` is defined twice with the same parameter types"))
                .label(redefinition.previous, "the first definition")
                .note("a function may have one body per signature; overloads must differ in their parameter types")
                .help("remove one definition, or rename one of them")
        } else {
            Diagnostic::new(
                &REDEFINITION,
                redefinition.span,
                format!("`{name}` is already declared in this scope"),
            )
            .label(redefinition.previous, "the first declaration")
            .note("a name may be declared once per scope (only functions overload)")
            .help(format!(
                "rename one of them, or assign to the existing `{name}`"
            ))
        };
        out.push(diagnostic);
    }
}
