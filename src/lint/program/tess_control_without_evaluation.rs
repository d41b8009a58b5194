use crate::declare_rule;
use crate::lint::diagnostic::Diagnostic;
use crate::lint::program::ProgramContext;
use crate::syntax::Stage;

declare_rule! {
    /// ## What it does
    /// Reports a program with a tessellation control stage but no
    /// tessellation evaluation stage.
    ///
    /// ## Why is this bad?
    /// Without an evaluation shader no tessellation happens: the control
    /// shader runs for nothing (and OpenGL ES rejects such a program). An
    /// evaluation shader alone is fine; the patch then uses the default levels.
    ///
    /// ## Example
    /// ```glsl
    /// // file: example.vert
    /// #version 400 core
    /// void main() { gl_Position = vec4(0.0); }
    /// // file: example.tesc
    /// #version 400 core
    /// layout(vertices = 3) out;
    /// void main() {
    ///     gl_out[gl_InvocationID].gl_Position = gl_in[gl_InvocationID].gl_Position;
    ///     gl_TessLevelOuter[0] = 1.0;
    /// }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// // file: example.vert
    /// #version 400 core
    /// void main() { gl_Position = vec4(0.0); }
    /// // file: example.tesc
    /// #version 400 core
    /// layout(vertices = 3) out;
    /// void main() {
    ///     gl_out[gl_InvocationID].gl_Position = gl_in[gl_InvocationID].gl_Position;
    ///     gl_TessLevelOuter[0] = 1.0;
    /// }
    /// // file: example.tese
    /// #version 400 core
    /// layout(triangles) in;
    /// void main() { gl_Position = gl_in[0].gl_Position; }
    /// ```
    ///
    /// ## References
    /// OpenGL 4.6 core profile §11.2 "Tessellation" (tessellation happens only
    /// when the program has a tessellation evaluation shader).
    pub static TESS_CONTROL_WITHOUT_EVALUATION = {
        code: "GL0710",
        name: "tess-control-without-evaluation",
        category: Suspicious,
        fix: None,
        program_check: check,
    }
}

fn check(context: &ProgramContext<'_>, out: &mut Vec<Diagnostic>) {
    let stages = context.stages();
    if !stages.contains(&Stage::TessControl) || stages.contains(&Stage::TessEvaluation) {
        return;
    }
    if let Some(shader) = context.of_stage(Stage::TessControl).next() {
        out.push(
            Diagnostic::new(
                &TESS_CONTROL_WITHOUT_EVALUATION,
                shader.start(),
                "the program has a tessellation control stage but no tessellation evaluation stage",
            )
            .note("without an evaluation shader nothing is tessellated")
            .help("link a tessellation evaluation shader, or remove the control shader"),
        );
    }
}
