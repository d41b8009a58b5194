use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;

declare_rule! {
    /// ## What it does
    /// Reports a read of a local variable that was declared without a value
    /// and that no assignment reaches on at least one path: never assigned
    /// before the read, or assigned only inside an `if`, a loop body or some
    /// `case`s. The diagnostic points at the declaration and, when the
    /// variable is assigned on some paths only, at the statement after which
    /// it may still have no value.
    ///
    /// A write to an element or a component counts as a write of the whole
    /// variable, and loops are assumed to run zero times (`do`-`while` once),
    /// as a compiler must assume.
    ///
    /// ## Why is this bad?
    /// The value of an uninitialised variable is undefined (GLSL 4.60 §4.3:
    /// local variables "will not be initialized"); drivers return zero,
    /// garbage or the previous invocation's value, so the shader works on one
    /// GPU and not on the next. The specification does not make it an error,
    /// so this is a warning.
    ///
    /// ## Example
    /// ```glsl
    /// #version 330 core
    /// in float light;
    /// out vec4 color;
    /// void main() {
    ///     float shade;
    ///     if (light > 0.5) {
    ///         shade = 1.0;
    ///     }
    ///     color = vec4(shade);
    /// }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 330 core
    /// in float light;
    /// out vec4 color;
    /// void main() {
    ///     float shade = 0.0;
    ///     if (light > 0.5) {
    ///         shade = 1.0;
    ///     }
    ///     color = vec4(shade);
    /// }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §4.3 "Storage Qualifiers" (uninitialised locals are undefined); ESSL 3.20 §4.3.
    pub static UNINITIALIZED_VARIABLE = {
        code: "GL0301",
        name: "uninitialized-variable",
        category: Correctness,
        stages: None,
        fix: None,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    for read in &context.flow().uninitialised {
        let name = &read.name;
        let mut diagnostic = match read.partly_at {
            Some(_) => Diagnostic::new(
                &UNINITIALIZED_VARIABLE,
                read.span,
                format!("`{name}` may be used before it is assigned"),
            ),
            None => Diagnostic::new(
                &UNINITIALIZED_VARIABLE,
                read.span,
                format!("`{name}` is used before it is assigned"),
            ),
        }
        .label(
            read.declared,
            format!("`{name}` is declared here without a value"),
        );
        if let Some(at) = read.partly_at {
            diagnostic = diagnostic.label(
                at,
                format!("after this, `{name}` is assigned on some paths only"),
            );
        }
        out.push(
            diagnostic
                .note("an uninitialised local has an undefined value; drivers differ in what it holds")
                .help(format!("initialise `{name}` where it is declared, or assign it on every path before this read")),
        );
    }
}
