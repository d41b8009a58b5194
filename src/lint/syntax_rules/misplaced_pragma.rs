use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;

declare_rule! {
    /// ## What it does
    /// Reports `#pragma optimize(...)` or `#pragma debug(...)` inside a function
    /// body.
    ///
    /// ## Why is this bad?
    /// The specification says these pragmas "can only be used outside function
    /// definitions". Compilers differ: some reject the shader, others ignore
    /// the pragma, so the shader is not portable either way.
    ///
    /// ## Example
    /// ```glsl
    /// #version 120
    /// void main() {
    /// #pragma optimize(off)
    ///     gl_Position = gl_Vertex;
    /// }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 120
    /// #pragma optimize(off)
    /// void main() {
    ///     gl_Position = gl_Vertex;
    /// }
    /// ```
    ///
    /// ## References
    /// GLSL 1.10 §3.3 and GLSL 1.20 §3.3 "Preprocessor" ("It can only be used
    /// outside function definitions"); GLSL 4.60 §3.3; ESSL 1.00 §3.4; ESSL 3.00 §3.4.
    pub static MISPLACED_PRAGMA = {
        code: "GL0009",
        name: "misplaced-pragma",
        category: Syntax,
        stages: None,
        fix: None,
        check: check,
    }
}

/// The pragmas the specification allows only outside function definitions.
const OUTSIDE_FUNCTIONS: [&str; 2] = ["optimize", "debug"];

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let Some(placement) = context.placement() else {
        return;
    };
    for pragma in &context.scan.pragmas {
        if !OUTSIDE_FUNCTIONS.contains(&pragma.text.as_str()) {
            continue;
        }
        let inside = placement.bodies.iter().any(|body| {
            body.file == pragma.span.file
                && body.start <= pragma.span.start
                && pragma.span.end <= body.end
        });
        if inside {
            out.push(
                Diagnostic::new(
                    &MISPLACED_PRAGMA,
                    pragma.span,
                    format!("`#pragma {}` inside a function body", pragma.text),
                )
                .note(format!(
                    "`#pragma {}` can only be used outside function definitions",
                    pragma.text
                ))
                .help("move the pragma before the function"),
            );
        }
    }
}
