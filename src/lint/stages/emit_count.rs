use super::default_layouts;
use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::sema::emits::{emit_bound, primitive_vertices};
use crate::syntax::Stage;

declare_rule! {
    /// ## What it does
    /// Reports a geometry shader that can emit more vertices in one invocation
    /// than its `max_vertices` declares. The count is static: `EmitVertex()`
    /// calls, loops with literal bounds (or `gl_VerticesIn`/the input
    /// primitive's size) multiplied, the larger side of each branch, and the
    /// calls into the shader's own functions.
    ///
    /// ## Why is this bad?
    /// Vertices beyond `max_vertices` are undefined: most drivers drop them,
    /// so edges or triangles go missing. The specification does not make it a
    /// compile error, so this is a warning.
    ///
    /// ## Example
    /// ```glsl
    /// // file: example.geom
    /// #version 150
    /// layout(triangles) in;
    /// layout(line_strip, max_vertices = 3) out;
    /// void main() {
    ///     for (int i = 0; i < 4; ++i) {
    ///         gl_Position = gl_in[i % 3].gl_Position;
    ///         EmitVertex();
    ///     }
    /// }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// // file: example.geom
    /// #version 150
    /// layout(triangles) in;
    /// layout(line_strip, max_vertices = 4) out;
    /// void main() {
    ///     for (int i = 0; i < 4; ++i) {
    ///         gl_Position = gl_in[i % 3].gl_Position;
    ///         EmitVertex();
    ///     }
    /// }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §4.4.2 "Output Layout Qualifiers", Geometry Outputs (`max_vertices`: "the maximum number of
    /// vertices the shader will ever emit in a single invocation"); §8.13.
    pub static TOO_MANY_VERTICES = {
        code: "GL0503",
        name: "too-many-vertices",
        category: Correctness,
        stages: Some(&[Stage::Geometry]),
        fix: None,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let Some(unit) = &context.parse.unit else {
        return;
    };
    let layouts = default_layouts(unit);
    let Some(max) = layouts.iter().find(|l| l.id == "max_vertices") else {
        return;
    };
    let Some(limit) = max.value else { return };
    let vertices_in = layouts
        .iter()
        .filter(|l| l.storage == "in")
        .find_map(|l| primitive_vertices(&l.id));
    let Some(bound) = emit_bound(unit, &context.parse.renames, vertices_in) else {
        return;
    };
    if i64::from(bound) > limit {
        out.push(
            Diagnostic::new(&TOO_MANY_VERTICES, max.span, format!("the shader can emit {bound} vertices, more than `max_vertices = {limit}`"))
                .note("counted statically: loops with constant bounds multiplied, the larger side of each branch, calls followed")
                .help(format!("declare `max_vertices = {bound}`, or emit fewer vertices")),
        );
    }
}
