use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;

declare_rule! {
    /// ## What it does
    /// Reports `#extension all : require` and `#extension all : enable`.
    ///
    /// ## Why is this bad?
    /// `all` may only be used with `warn` and `disable`; the specification makes
    /// the other behaviours an error.
    ///
    /// ## Example
    /// ```glsl
    /// #version 330 core
    /// #extension all : enable
    /// void main() {}
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 330 core
    /// #extension all : warn
    /// void main() {}
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §3.3 (the `all` row of the behaviour table); GLSL 1.10 §3.3.
    pub static EXTENSION_ALL_BEHAVIOR = {
        code: "GL0115",
        name: "extension-all-behavior",
        category: Syntax,
        stages: None,
        fix: None,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    for (name, behavior, _) in super::well_formed(&context.scan.extensions) {
        if name.text == "all" && matches!(behavior.text.as_str(), "require" | "enable") {
            out.push(
                Diagnostic::new(
                    &EXTENSION_ALL_BEHAVIOR,
                    behavior.span,
                    format!("`#extension all` cannot be `{}`", behavior.text),
                )
                .label(name.span, "`all` names every extension")
                .note("`all` may only be used with `warn` or `disable`")
                .help("enable each extension by name"),
            );
        }
    }
}
