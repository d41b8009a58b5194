use super::{report, Wording};
use crate::declare_rule;
use crate::flow::tables::OperationKind;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::syntax::Stage;

declare_rule! {
    /// ## What it does
    /// Points out `EmitVertex`, `EndPrimitive` and their stream forms in a
    /// geometry shader where control flow may be non-uniform: inside a branch
    /// or loop whose condition may differ between primitives, or after a
    /// `return` only some take.
    ///
    /// ## Why is this bad?
    /// It is not wrong: the specification allows it. But invocations that run
    /// together then emit different numbers of vertices and primitives, so
    /// they diverge, and the output of the group waits for the longest one.
    /// Worth knowing where a geometry shader's cost is data-dependent.
    ///
    /// ## Example
    /// ```glsl
    /// // file: example.geom
    /// #version 330 core
    /// layout(triangles) in;
    /// layout(triangle_strip, max_vertices = 3) out;
    /// in float keep[];
    /// void main() {
    ///     if (keep[0] > 0.5) {
    ///         for (int i = 0; i < 3; i++) {
    ///             gl_Position = gl_in[i].gl_Position;
    ///             EmitVertex();
    ///         }
    ///     }
    /// }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// // file: example.geom
    /// #version 330 core
    /// layout(triangles) in;
    /// layout(triangle_strip, max_vertices = 3) out;
    /// in float keep[];
    /// void main() {
    ///     float scale = keep[0] > 0.5 ? 1.0 : 0.0;
    ///     for (int i = 0; i < 3; i++) {
    ///         gl_Position = gl_in[i].gl_Position * scale;
    ///         EmitVertex();
    ///     }
    /// }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §8.13 "Geometry Shader Functions"; §3.8.2 "Dynamically Uniform Expressions and
    /// Uniform Control Flow".
    pub static DIVERGENT_EMIT = {
        code: "GL0604",
        name: "divergent-emit",
        category: Notice,
        stages: Some(&[Stage::Geometry]),
        fix: None,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let wording = Wording {
        direct: |name| format!("`{name}()` is called in non-uniform control flow"),
        through: |function, name| {
            format!("`{name}()` is reached in non-uniform control flow through this call of `{function}`")
        },
        note: "invocations that run together emit different numbers of vertices here, so they diverge and the group waits for the longest",
        once_per_branch: true,
        help: "nothing to fix if the output depends on the data; a uniform vertex count keeps invocations converged",
    };
    report(context, &DIVERGENT_EMIT, OperationKind::Emit, &wording, out);
}
