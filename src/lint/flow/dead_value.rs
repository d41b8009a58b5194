use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;

declare_rule! {
    /// ## What it does
    /// Reports a local variable whose value never reaches anything the shader
    /// does: no output, global, `return`, condition, index or call depends on
    /// it, directly or through other locals. When the dead value reads
    /// built-in state (`gl_LightSource`, `gl_FrontMaterial`...), the note
    /// names it. A local that is never named after its declaration is
    /// `unused-variable`'s.
    ///
    /// ## Why is this bad?
    /// The shader computes it for nothing: every invocation pays for the
    /// arithmetic and the state it reads (a compiler may remove it, but the
    /// application still provides the state). It is often a forgotten term of
    /// the result.
    ///
    /// ## Example
    /// ```glsl
    /// #version 120
    /// void main() {
    ///     vec4 ambient = gl_LightSource[0].ambient * gl_FrontMaterial.ambient;
    ///     vec4 lit = ambient * 0.5;
    ///     gl_FragColor = gl_Color;
    /// }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 120
    /// void main() {
    ///     vec4 ambient = gl_LightSource[0].ambient * gl_FrontMaterial.ambient;
    ///     gl_FragColor = gl_Color + ambient * 0.5;
    /// }
    /// ```
    ///
    /// ## References
    /// The seed thesis, ch. 3 (a shader should implement only the fixed-function
    /// parts it needs); GLSL 4.60 §4.3 (locals have no effect beyond the
    /// values computed from them).
    pub static DEAD_VALUE = {
        code: "GL0306",
        name: "dead-value",
        category: Perf,
        stages: None,
        fix: None,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let Some(dead) = context.dead() else {
        return;
    };
    for value in &dead.values {
        let mut diagnostic = Diagnostic::new(
            &DEAD_VALUE,
            value.span,
            format!("the value of `{}` is never used", value.name),
        )
        .note("no output, global, return value, condition or call depends on it");
        if !value.builtins.is_empty() {
            let names: Vec<String> = value.builtins.iter().map(|b| format!("`{b}`")).collect();
            diagnostic = diagnostic.note(format!(
                "it reads {}, which the application provides for nothing",
                names.join(", ")
            ));
        }
        out.push(diagnostic.help(format!(
            "use `{}` where it was meant to go, or remove it and the code that computes it",
            value.name
        )));
    }
}
