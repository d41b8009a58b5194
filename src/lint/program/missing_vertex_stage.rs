use crate::declare_rule;
use crate::lint::diagnostic::Diagnostic;
use crate::lint::program::ProgramContext;
use crate::syntax::Stage;

declare_rule! {
    /// ## What it does
    /// Reports a program with a tessellation or geometry stage but no vertex
    /// stage.
    ///
    /// ## Why is this bad?
    /// A program that is not separable must have a vertex shader when it has
    /// any later vertex-processing stage; linking it is an error. (Separable
    /// programs, linked one stage at a time, are not judged by this rule:
    /// check their stages alone, or ignore the rule for them.)
    ///
    /// ## Example
    /// ```glsl
    /// // file: example.geom
    /// #version 330 core
    /// layout(points) in;
    /// layout(points, max_vertices = 1) out;
    /// void main() { gl_Position = gl_in[0].gl_Position; EmitVertex(); }
    /// // file: example.frag
    /// #version 330 core
    /// out vec4 color;
    /// void main() { color = vec4(1.0); }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// // file: example.vert
    /// #version 330 core
    /// void main() { gl_Position = vec4(0.0); }
    /// // file: example.geom
    /// #version 330 core
    /// layout(points) in;
    /// layout(points, max_vertices = 1) out;
    /// void main() { gl_Position = gl_in[0].gl_Position; EmitVertex(); }
    /// // file: example.frag
    /// #version 330 core
    /// out vec4 color;
    /// void main() { color = vec4(1.0); }
    /// ```
    ///
    /// ## References
    /// OpenGL 4.6 core profile §7.3 "Program Objects" (linking fails when the
    /// program is not separable and has a tessellation or geometry shader but
    /// no vertex shader).
    pub static MISSING_VERTEX_STAGE = {
        code: "GL0709",
        name: "missing-vertex-stage",
        category: Link,
        fix: None,
        program_check: check,
    }
}

fn check(context: &ProgramContext<'_>, out: &mut Vec<Diagnostic>) {
    let stages = context.stages();
    if stages.contains(&Stage::Vertex) {
        return;
    }
    let Some(later) = stages.iter().find(|s| {
        matches!(
            s,
            Stage::TessControl | Stage::TessEvaluation | Stage::Geometry
        )
    }) else {
        return;
    };
    let Some(shader) = context.of_stage(*later).next() else {
        return;
    };
    out.push(
        Diagnostic::new(
            &MISSING_VERTEX_STAGE,
            shader.start(),
            format!(
                "the program has a {} stage but no vertex stage",
                later.name()
            ),
        )
        .help("link a vertex shader into the program"),
    );
}
