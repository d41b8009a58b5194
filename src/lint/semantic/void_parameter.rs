use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;

declare_rule! {
    /// ## What it does
    /// Reports a `void` parameter that is not the whole parameter list: `void`
    /// beside other parameters, a named `void` parameter, or an array of
    /// `void`; and a variable declared `void`.
    ///
    /// ## Why is this bad?
    /// `(void)` is only a way to write an empty list; `void` is not a type a
    /// value can have. The specification allows `void` in no other
    /// declaration and rejects the shader.
    ///
    /// ## Example
    /// ```glsl
    /// #version 330 core
    /// float blend(float a, void);
    /// out vec4 color;
    /// void main() { color = vec4(1.0); }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 330 core
    /// float blend(float a);
    /// out vec4 color;
    /// void main() { color = vec4(1.0); }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §4.1 "Basic Types" ("The keyword void cannot be used in any other
    /// declarations (except for empty formal or actual parameter lists)") and §6.1;
    /// GLSL 1.10 §4.1; ESSL 1.00 §4.1; ESSL 3.00 §4.1.
    pub static VOID_PARAMETER = {
        code: "GL0237",
        name: "void-parameter",
        category: Semantic,
        stages: None,
        fix: None,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let Some(placement) = context.placement() else {
        return;
    };
    for &span in &placement.void_variables {
        out.push(
            Diagnostic::new(&VOID_PARAMETER, span, "a variable of type `void`")
                .note("`void` is the return type of functions that return nothing; no value has it")
                .help("give the variable a type, or remove it"),
        );
    }
    for &span in &placement.void_parameters {
        out.push(
            Diagnostic::new(&VOID_PARAMETER, span, "`void` as a parameter")
                .note("`void` may only stand alone, as `(void)`, for an empty parameter list")
                .help("remove the `void` parameter"),
        );
    }
}
