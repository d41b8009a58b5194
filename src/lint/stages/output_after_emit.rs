use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::sema::effects::{closure, effects, main_body, touches};
use crate::sema::qualifiers::Storage;
use crate::sema::resolve::node_span;
use crate::syntax::Stage;

declare_rule! {
    /// ## What it does
    /// Reports, in a geometry shader, a statement of `main` after the last
    /// `EmitVertex()` (or `EmitStreamVertex()`) that writes an output
    /// variable, when no later statement emits again.
    ///
    /// ## Why is this bad?
    /// Outputs are sent only by the emit calls; after the last one, a written
    /// output goes nowhere (and emitting makes every output undefined
    /// anyway). It usually means the write and the emit are in the wrong order.
    ///
    /// ## Example
    /// ```glsl
    /// // file: example.geom
    /// #version 150
    /// layout(points) in;
    /// layout(points, max_vertices = 1) out;
    /// out vec3 color;
    /// void main() {
    ///     gl_Position = gl_in[0].gl_Position;
    ///     EmitVertex();
    ///     color = vec3(1.0);
    /// }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// // file: example.geom
    /// #version 150
    /// layout(points) in;
    /// layout(points, max_vertices = 1) out;
    /// out vec3 color;
    /// void main() {
    ///     gl_Position = gl_in[0].gl_Position;
    ///     color = vec3(1.0);
    ///     EmitVertex();
    /// }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §8.12 "Geometry Shader Functions" ("On return from this call,
    /// the values of all output variables are undefined").
    pub static OUTPUT_AFTER_EMIT = {
        code: "GL0511",
        name: "output-after-emit",
        category: Correctness,
        stages: Some(&[Stage::Geometry]),
        fix: None,
        check: check,
    }
}

const EMITS: [&str; 2] = ["EmitVertex", "EmitStreamVertex"];

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let (Some(unit), Some(resolution)) = (&context.parse.unit, context.resolution) else {
        return;
    };
    let renames = &context.parse.renames;
    let Some(main) = main_body(unit, renames) else {
        return;
    };
    let functions = closure(unit, renames);
    let statements = &main.statement.statement_list;
    let emits = |s: &crate::syntax::ast::Statement| {
        EMITS.iter().any(|e| touches(s, renames, &functions, e))
    };
    let Some(last) = statements.iter().rposition(emits) else {
        return;
    };
    let outputs: std::collections::BTreeSet<String> = resolution
        .symbols
        .iter()
        .enumerate()
        .filter(|(i, s)| {
            s.depth == 0
                && resolution
                    .storage
                    .get(i)
                    .is_some_and(|st| *st == Storage::Out)
        })
        .map(|(_, s)| s.name.clone())
        .chain(
            [
                "gl_Position",
                "gl_PointSize",
                "gl_ClipDistance",
                "gl_Layer",
                "gl_ViewportIndex",
                "gl_PrimitiveID",
            ]
            .map(String::from),
        )
        .collect();
    let emit_span = node_span(&statements[last]);
    for statement in &statements[last + 1..] {
        let found = effects(statement, renames);
        let mut written: Vec<&String> = found
            .assigns
            .iter()
            .filter(|n| outputs.contains(*n))
            .collect();
        let mut closed: Vec<String> = Vec::new();
        for call in &found.calls {
            if let Some(assigns) = functions.assigns_of(call) {
                closed.extend(assigns.into_iter().filter(|n| outputs.contains(n)));
            }
        }
        written.extend(closed.iter());
        if let Some(name) = written.first() {
            out.push(
                Diagnostic::new(
                    &OUTPUT_AFTER_EMIT,
                    node_span(statement),
                    format!("the output `{name}` is written after the last `EmitVertex()`"),
                )
                .label(emit_span, "the last vertex is emitted here")
                .note("no vertex is emitted after this write, so the value is lost")
                .help("write the output before the `EmitVertex()` that should carry it"),
            );
        }
    }
}
