use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;

declare_rule! {
    /// ## What it does
    /// Reports a second `#version` directive.
    ///
    /// ## Why is this bad?
    /// `#version` must come before anything else, so a second one always follows
    /// something; compilers reject it.
    ///
    /// ## Example
    /// ```glsl
    /// #version 330 core
    /// #version 330 core
    /// void main() {}
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 330 core
    /// void main() {}
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §3.3; GLSL 1.10 §3.3.
    pub static REPEATED_VERSION = {
        code: "GL0105",
        name: "repeated-version",
        category: Syntax,
        stages: None,
        fix: None,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let Some(first) = &context.scan.version else {
        return;
    };
    for repeated in &context.scan.repeated_versions {
        out.push(
            Diagnostic::new(
                &REPEATED_VERSION,
                *repeated,
                "`#version` appears more than once",
            )
            .label(first.span, "the first `#version` is here")
            .help("keep only the first `#version` line"),
        );
    }
}
