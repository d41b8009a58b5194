use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;

declare_rule! {
    /// ## What it does
    /// Reports a function prototype declared inside a function body, from
    /// GLSL 1.20 and in GLSL ES (GLSL 1.10 allows it; the
    /// `local-function-declarations` row of `rules/language.toml`).
    ///
    /// ## Why is this bad?
    /// Functions are declared at global scope only: the specification says
    /// prototypes "cannot occur inside of functions", and a compiler rejects
    /// them (some accept them, so the shader breaks on other drivers).
    ///
    /// ## Example
    /// ```glsl
    /// #version 120
    /// void main() {
    ///     float shade(float x);
    ///     gl_Position = vec4(shade(0.5));
    /// }
    /// float shade(float x) { return x * 0.5; }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 120
    /// float shade(float x);
    /// void main() {
    ///     gl_Position = vec4(shade(0.5));
    /// }
    /// float shade(float x) { return x * 0.5; }
    /// ```
    ///
    /// ## References
    /// GLSL 1.20 §4.1.10 "Scoping" ("Function declarations (prototypes) cannot occur
    /// inside of functions; they must be at global scope"); GLSL 4.60 §4.2.1
    /// ("otherwise a compile-time error results"); ESSL 1.00 §4.2.2; ESSL 3.00 §4.2.1.
    pub static LOCAL_FUNCTION_DECLARATION = {
        code: "GL0235",
        name: "local-function-declaration",
        category: Semantic,
        stages: None,
        fix: None,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let target = crate::lint::names::target(context, &context.enabled_extensions);
    if crate::sema::builtins::builtins().feature("local-function-declarations", &target) {
        return;
    }
    let Some(placement) = context.placement() else {
        return;
    };
    for &span in &placement.local_prototypes {
        let name = context.text_at(span);
        out.push(
            Diagnostic::new(
                &LOCAL_FUNCTION_DECLARATION,
                span,
                format!("the function `{name}` is declared inside a function body"),
            )
            .note("function prototypes must be at global scope")
            .help(format!(
                "move the prototype of `{name}` before the function that calls it"
            )),
        );
    }
}
