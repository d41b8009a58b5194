use super::{default_layouts, defines_main};
use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::syntax::{Span, Stage};

declare_rule! {
    /// ## What it does
    /// Reports a stage whose standalone layout declarations are missing or
    /// disagree:
    /// - a tessellation control shader without `layout(vertices = N) out;`;
    /// - a tessellation evaluation shader without a primitive mode
    ///   (`layout(triangles) in;`, `quads`, `isolines`);
    /// - a GLSL 1.50+ geometry shader without an input primitive, an output
    ///   primitive or `max_vertices`;
    /// - a compute shader without `layout(local_size_x = ...) in;`.
    ///
    /// These are link errors (another shader of the stage may declare them),
    /// so they are reported only for a shader that defines `main`, and they do
    /// not change the shader's compile verdict. Declarations that disagree
    /// within one shader are `conflicting-stage-layout`.
    /// EXT/ARB_geometry_shader4 shaders, whose primitives the application
    /// sets, are not judged.
    ///
    /// ## Why is this bad?
    /// Without these, the stage has no patch size, primitive or workgroup
    /// size, and the program does not link.
    ///
    /// ## Example
    /// ```glsl
    /// // file: example.geom
    /// #version 150
    /// layout(triangles) in;
    /// layout(triangle_strip) out;
    /// void main() {
    ///     gl_Position = gl_in[0].gl_Position;
    ///     EmitVertex();
    /// }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// // file: example.geom
    /// #version 150
    /// layout(triangles) in;
    /// layout(triangle_strip, max_vertices = 1) out;
    /// void main() {
    ///     gl_Position = gl_in[0].gl_Position;
    ///     EmitVertex();
    /// }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §4.4.1 "Input Layout Qualifiers" (Tessellation Evaluation Inputs,
    /// Geometry Shader Inputs, Compute Shader Inputs) and §4.4.2 "Output Layout
    /// Qualifiers" (Tessellation Control Outputs, Geometry Outputs): "at least one ...
    /// must declare".
    pub static MISSING_STAGE_LAYOUT = {
        code: "GL0501",
        name: "missing-stage-layout",
        category: Link,
        stages: Some(&[Stage::TessControl, Stage::TessEvaluation, Stage::Geometry, Stage::Compute]),
        fix: None,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let (Some(unit), Some(stage)) = (&context.parse.unit, context.stage) else {
        return;
    };
    if stage == Stage::Geometry
        && context
            .enabled_extensions
            .iter()
            .any(|e| e.ends_with("_geometry_shader4"))
    {
        return;
    }
    let layouts = default_layouts(unit);
    let at = context
        .scan
        .version
        .as_ref()
        .map_or(Span::new(0, 0, 0), |v| v.span);
    let needs = super::needs(stage);
    let complete = defines_main(unit, &context.parse.renames);
    for (storage, words, what, example, _) in needs {
        let found: Vec<_> = layouts
            .iter()
            .filter(|l| l.storage == *storage && words.contains(&l.id.as_str()))
            .collect();
        if found.is_empty() && complete {
            {
                out.push(
                    Diagnostic::new(
                        &MISSING_STAGE_LAYOUT,
                        at,
                        format!("this {} shader declares no {what}", stage.name()),
                    )
                    .note("the program does not link unless a shader of this stage declares it")
                    .help(format!("add `{example}`")),
                );
            }
        }
    }
}
