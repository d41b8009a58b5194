use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;

declare_rule! {
    /// ## What it does
    /// Reports a `#version` directive that comes after something other than
    /// comments and white space, or, in GLSL ES 3.00 and later, that is not on the
    /// first line.
    ///
    /// ## Why is this bad?
    /// The specification requires `#version` to come first; the compiler rejects
    /// the shader otherwise.
    ///
    /// ## Example
    /// ```glsl
    /// #define FOO 1
    /// #version 330 core
    /// void main() {}
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 330 core
    /// #define FOO 1
    /// void main() {}
    /// ```
    ///
    /// ## References
    /// GLSL 1.10–4.60 §3.3; ESSL 1.00 §3.4; ESSL 3.00 §3.4 and ESSL 3.10/3.20 §3.3 (first line).
    pub static VERSION_NOT_FIRST = {
        code: "GL0102",
        name: "version-not-first",
        category: Syntax,
        stages: None,
        fix: None,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let Some(directive) = &context.scan.version else {
        return;
    };
    let row = super::row_of(directive);
    if let Some(before) = context.scan.token_before_version {
        let spec = row.map(|r| r.placement_spec.as_str()).unwrap_or("§3.3");
        out.push(
            Diagnostic::new(
                &VERSION_NOT_FIRST,
                directive.span,
                "`#version` must come before anything else",
            )
            .label(before, "this comes before it")
            .note(format!(
                "only comments and white space may precede `#version` ({spec})"
            ))
            .help("move the `#version` line to the top of the file"),
        );
        return;
    }
    if let Some(row) = row {
        if row.placement == "first-line" && directive.line > 0 {
            out.push(
                Diagnostic::new(
                    &VERSION_NOT_FIRST,
                    directive.span,
                    format!("`#version {} es` must be on the first line", row.number),
                )
                .note(format!(
                    "in GLSL ES {}.{:02} the version directive must be the first line of the shader ({})",
                    row.number / 100,
                    row.number % 100,
                    row.placement_spec
                ))
                .help("move comments and blank lines below the `#version` line"),
            );
        }
    }
}
