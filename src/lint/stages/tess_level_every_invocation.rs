use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::sema::effects::{closure, main_body, touches};
use crate::sema::qualifiers::Storage;
use crate::sema::resolve::node_span;
use crate::syntax::Stage;

declare_rule! {
    /// ## What it does
    /// Reports, in a tessellation control shader, a write to a per-patch
    /// output (`gl_TessLevelOuter`, `gl_TessLevelInner`, or a `patch out`
    /// variable) at the top level of `main`, outside any condition: every
    /// invocation of the patch writes the same per-patch value. Reported once
    /// per shader, at the first such write.
    ///
    /// ## Why is this bad?
    /// The levels are shared by the patch; one invocation suffices. Writing
    /// them from all N invocations is harmless when the values agree, but
    /// costs N times the work, and when they differ the result is whichever
    /// write lands last.
    ///
    /// ## Example
    /// ```glsl
    /// // file: example.tesc
    /// #version 400 core
    /// layout(vertices = 3) out;
    /// uniform float level;
    /// void main() {
    ///     gl_out[gl_InvocationID].gl_Position = gl_in[gl_InvocationID].gl_Position;
    ///     gl_TessLevelOuter[0] = level;
    /// }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// // file: example.tesc
    /// #version 400 core
    /// layout(vertices = 3) out;
    /// uniform float level;
    /// void main() {
    ///     gl_out[gl_InvocationID].gl_Position = gl_in[gl_InvocationID].gl_Position;
    ///     if (gl_InvocationID == 0) {
    ///         gl_TessLevelOuter[0] = level;
    ///     }
    /// }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §7.1.3 "Tessellation Control Shader Special Variables" (the
    /// tessellation levels are per-patch outputs, shared by the invocations of
    /// a patch).
    pub static TESS_LEVEL_EVERY_INVOCATION = {
        code: "GL0512",
        name: "tess-level-every-invocation",
        category: Notice,
        stages: Some(&[Stage::TessControl]),
        fix: None,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let Some(unit) = &context.parse.unit else {
        return;
    };
    let renames = &context.parse.renames;
    let Some(main) = main_body(unit, renames) else {
        return;
    };
    let functions = closure(unit, renames);
    // The per-patch outputs: the levels and the user's `patch out` variables.
    let mut shared: Vec<String> = vec!["gl_TessLevelOuter".into(), "gl_TessLevelInner".into()];
    if let Some(resolution) = context.resolution {
        shared.extend(
            resolution
                .patch
                .iter()
                .filter(|i| {
                    resolution
                        .storage
                        .get(i)
                        .is_some_and(|s| *s == Storage::Out)
                })
                .map(|i| resolution.symbols[*i].name.clone()),
        );
    }
    for statement in &main.statement.statement_list {
        let plain = matches!(
            statement.content,
            crate::syntax::ast::StatementData::Expression(_)
        );
        let level = shared
            .iter()
            .find(|l| touches(statement, renames, &functions, l));
        if let (true, Some(level)) = (plain, level) {
            out.push(
                Diagnostic::new(
                    &TESS_LEVEL_EVERY_INVOCATION,
                    node_span(statement),
                    format!("every invocation of the patch writes the per-patch `{level}`"),
                )
                .note("per-patch outputs are shared by the patch: one invocation's write suffices")
                .help("write per-patch outputs under `if (gl_InvocationID == 0)`"),
            );
            return;
        }
    }
}
