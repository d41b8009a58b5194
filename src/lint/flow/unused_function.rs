use std::collections::BTreeSet;

use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::sema::resolve::node_span;
use crate::syntax::ast;

declare_rule! {
    /// ## What it does
    /// Reports a function that a shader defines but that `main` never reaches,
    /// directly or through other functions. Only shaders that define `main`
    /// are judged: a library file's functions are for other shaders of the
    /// program. Shaders that use subroutines are not judged (their functions
    /// are called through subroutine uniforms).
    ///
    /// ## Why is this bad?
    /// It is valid GLSL, but dead code: the driver compiles it for nothing,
    /// and a function that was meant to be called is not (the thesis' point
    /// that a shader should implement only the parts the scene needs).
    ///
    /// ## Example
    /// ```glsl
    /// #version 330 core
    /// out vec4 color;
    /// float fog(float depth) { return exp(-depth); }
    /// void main() { color = vec4(1.0); }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 330 core
    /// out vec4 color;
    /// void main() { color = vec4(1.0); }
    /// ```
    ///
    /// ## References
    /// Not a specification rule: a cost and clarity check.
    pub static UNUSED_FUNCTION = {
        code: "GL0305",
        name: "unused-function",
        category: Perf,
        stages: None,
        fix: None,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let Some(unit) = &context.parse.unit else {
        return;
    };
    // Recovery may have removed the calls; subroutine functions are called
    // through subroutine uniforms, which the call graph does not follow.
    if !context.parse.errors.is_empty() || context.text().contains("subroutine") {
        return;
    }
    let renames = &context.parse.renames;
    let Some(graph) = context.call_graph() else {
        return;
    };
    if !graph.contains_key("main") {
        return;
    }
    let mut reached = BTreeSet::new();
    let mut stack = vec!["main".to_owned()];
    while let Some(name) = stack.pop() {
        if !reached.insert(name.clone()) {
            continue;
        }
        for (callee, _) in graph.get(&name).into_iter().flatten() {
            stack.push(callee.clone());
        }
    }
    let mut reported = BTreeSet::new();
    for external in &unit.0 {
        let ast::ExternalDeclarationData::FunctionDefinition(definition) = &external.content else {
            continue;
        };
        let name = renames.original(&definition.prototype.name.0).to_owned();
        if reached.contains(&name) || !reported.insert(name.clone()) {
            continue;
        }
        out.push(
            Diagnostic::new(
                &UNUSED_FUNCTION,
                node_span(&definition.prototype.name),
                format!("`{name}` is never called from `main`"),
            )
            .note("the shader compiles it for nothing")
            .help("remove it, or call it where it was meant to be used"),
        );
    }
}
