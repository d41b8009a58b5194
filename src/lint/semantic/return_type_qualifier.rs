use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;

declare_rule! {
    /// ## What it does
    /// Reports a qualifier other than a precision qualifier on a function's
    /// return type, such as `const float one()`.
    ///
    /// ## Why is this bad?
    /// A return value is not a variable: it has no storage, interpolation or
    /// layout. The specification allows only a precision qualifier there and
    /// rejects the shader otherwise.
    ///
    /// ## Example
    /// ```glsl
    /// #version 330 core
    /// const float one() { return 1.0; }
    /// out vec4 color;
    /// void main() { color = vec4(one()); }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 330 core
    /// float one() { return 1.0; }
    /// out vec4 color;
    /// void main() { color = vec4(one()); }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §6.1 "Function Definitions" ("Only a precision qualifier is allowed
    /// on the return type of a function") and §4.3 ("Function return types and
    /// structure members do not use storage qualifiers"); GLSL 1.20 §4.3; ESSL 1.00
    /// §6.1 and §4.3.
    pub static RETURN_TYPE_QUALIFIER = {
        code: "GL0238",
        name: "return-type-qualifier",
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
    for &span in &placement.return_qualifiers {
        let word = context.text_at(span);
        out.push(
            Diagnostic::new(
                &RETURN_TYPE_QUALIFIER,
                span,
                format!("`{word}` on a function's return type"),
            )
            .note("only a precision qualifier is allowed on the return type of a function")
            .help(format!("remove `{word}`")),
        );
    }
}
