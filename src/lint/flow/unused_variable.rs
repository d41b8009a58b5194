use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::sema::resolve::SymbolKind;

declare_rule! {
    /// ## What it does
    /// Reports a local variable or a function parameter that is never named
    /// after its declaration. Off by default (category `pedantic`): enable it
    /// with `--extend-select unused-variable`.
    ///
    /// Parameters of a prototype without a body, and names starting with `_`,
    /// are not reported.
    ///
    /// ## Why is this bad?
    /// An unused local is often a leftover of an edit, or a sign that the
    /// wrong variable is used in its place. It is valid GLSL.
    ///
    /// ## Example
    /// ```glsl
    /// #version 330 core
    /// in vec3 normal;
    /// out vec4 color;
    /// void main() {
    ///     vec3 n = normalize(normal);
    ///     color = vec4(normal, 1.0);
    /// }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 330 core
    /// in vec3 normal;
    /// out vec4 color;
    /// void main() {
    ///     vec3 n = normalize(normal);
    ///     color = vec4(n, 1.0);
    /// }
    /// ```
    ///
    /// ## References
    /// Not a specification rule; a style check.
    pub static UNUSED_VARIABLE = {
        code: "GL0303",
        name: "unused-variable",
        category: Pedantic,
        stages: None,
        fix: None,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let Some(resolution) = context.resolution else {
        return;
    };
    let used: std::collections::HashSet<usize> = resolution.uses.values().copied().collect();
    for (index, symbol) in resolution.symbols.iter().enumerate() {
        let local = symbol.kind == SymbolKind::Variable && symbol.depth > 0;
        let parameter =
            symbol.kind == SymbolKind::Parameter && resolution.defined_parameters.contains(&index);
        if !(local || parameter) || used.contains(&index) || symbol.name.starts_with('_') {
            continue;
        }
        let what = if parameter { "parameter" } else { "variable" };
        out.push(
            Diagnostic::new(
                &UNUSED_VARIABLE,
                symbol.span,
                format!("the {what} `{}` is never used", symbol.name),
            )
            .help(if parameter {
                "remove it, or leave it unnamed if the signature must stay"
            } else {
                "remove it, or use it where it was meant to be used"
            }),
        );
    }
}
