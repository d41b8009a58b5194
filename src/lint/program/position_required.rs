use crate::declare_rule;
use crate::lint::diagnostic::Diagnostic;
use crate::lint::program::{ProgramContext, ProgramShader};
use crate::sema::tables::tables;
use crate::syntax::{Span, Stage};

declare_rule! {
    /// ## What it does
    /// Reports a program whose last vertex-processing stage (vertex,
    /// tessellation evaluation or geometry) never writes `gl_Position`, in
    /// the versions whose specification requires a vertex shader to write it
    /// (`position_required` in `rules/versions.toml`: GLSL 1.10 to 1.30).
    /// Later versions leave the position undefined instead; that is
    /// `position-undefined`.
    ///
    /// ## Why is this bad?
    /// GLSL 1.10 to 1.30 say every execution of a well-formed vertex shader
    /// must write `gl_Position`. Mesa rejects such a program at link time;
    /// glslang accepts it.
    ///
    /// ## Example
    /// ```glsl
    /// // file: example.vert
    /// #version 120
    /// varying vec3 c;
    /// void main() { c = gl_Normal; }
    /// // file: example.frag
    /// #version 120
    /// varying vec3 c;
    /// void main() { gl_FragColor = vec4(c, 1.0); }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// // file: example.vert
    /// #version 120
    /// varying vec3 c;
    /// void main() { c = gl_Normal; gl_Position = ftransform(); }
    /// // file: example.frag
    /// #version 120
    /// varying vec3 c;
    /// void main() { gl_FragColor = vec4(c, 1.0); }
    /// ```
    ///
    /// ## References
    /// GLSL 1.10, 1.20 and 1.30 §7.1 "Vertex Shader Special Variables" ("all
    /// executions of a well-formed vertex shader executable must write a value
    /// into this variable").
    pub static POSITION_REQUIRED = {
        code: "GL0711",
        name: "position-required",
        category: Link,
        fix: None,
        program_check: check,
    }
}

declare_rule! {
    /// ## What it does
    /// Reports a program whose last vertex-processing stage never writes
    /// `gl_Position`, in versions (1.40 and later, and ES) where the position
    /// is then undefined rather than an error.
    ///
    /// ## Why is this bad?
    /// Primitive assembly, clipping and rasterization read an undefined
    /// position: nothing, or garbage, is drawn. Transform-feedback-only
    /// programs are the exception; ignore the rule for them.
    ///
    /// ## Example
    /// ```glsl
    /// // file: example.vert
    /// #version 330 core
    /// out vec3 c;
    /// void main() { c = vec3(1.0); }
    /// // file: example.frag
    /// #version 330 core
    /// in vec3 c;
    /// out vec4 color;
    /// void main() { color = vec4(c, 1.0); }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// // file: example.vert
    /// #version 330 core
    /// out vec3 c;
    /// void main() { c = vec3(1.0); gl_Position = vec4(0.0); }
    /// // file: example.frag
    /// #version 330 core
    /// in vec3 c;
    /// out vec4 color;
    /// void main() { color = vec4(c, 1.0); }
    /// ```
    ///
    /// ## References
    /// GLSL 1.40 to 4.60 §7.1 "Built-In Language Variables" (the position is
    /// undefined when the last vertex-processing stage does not write it).
    pub static POSITION_UNDEFINED = {
        code: "GL0712",
        name: "position-undefined",
        category: Correctness,
        fix: None,
        program_check: check_undefined,
    }
}

/// The last vertex-processing stage, its shaders, and whether one writes `gl_Position`.
fn last_stage<'a>(context: &ProgramContext<'a>) -> Option<(Stage, Vec<&'a ProgramShader>)> {
    let last = context
        .stages()
        .into_iter()
        .rev()
        .find(|s| matches!(s, Stage::Vertex | Stage::TessEvaluation | Stage::Geometry))?;
    let shaders: Vec<_> = context.of_stage(last).collect();
    // A stage without `main` is `main-per-stage`'s.
    let has_main = shaders
        .iter()
        .any(|s| s.definitions().iter().any(|(n, _, _)| n == "main"));
    if !has_main || shaders.iter().any(|s| s.writes.contains("gl_Position")) {
        return None;
    }
    Some((last, shaders))
}

fn main_span(shaders: &[&ProgramShader]) -> Span {
    shaders
        .iter()
        .flat_map(|s| s.definitions())
        .find(|(name, _, _)| name == "main")
        .map_or(shaders[0].start(), |(_, _, span)| span)
}

fn required(shaders: &[&ProgramShader]) -> Option<&'static crate::sema::tables::VersionRow> {
    shaders
        .iter()
        .filter_map(|s| tables().version(s.version.number, s.version.is_es()))
        .find(|row| row.position_required)
}

fn check(context: &ProgramContext<'_>, out: &mut Vec<Diagnostic>) {
    let Some((stage, shaders)) = last_stage(context) else {
        return;
    };
    // The requirement is the vertex shader's (GLSL 1.10-1.30 §7.1).
    let Some(row) = required(&shaders).filter(|_| stage == Stage::Vertex) else {
        return;
    };
    out.push(
        Diagnostic::new(
            &POSITION_REQUIRED,
            main_span(&shaders),
            format!("no shader of the {} stage writes `gl_Position`", stage.name()),
        )
        .note(row.position_spec.clone())
        .help("write `gl_Position` in `main` (for fixed-function transform: `gl_Position = ftransform();`)"),
    );
}

fn check_undefined(context: &ProgramContext<'_>, out: &mut Vec<Diagnostic>) {
    let Some((stage, shaders)) = last_stage(context) else {
        return;
    };
    if stage == Stage::Vertex && required(&shaders).is_some() {
        return;
    }
    out.push(
        Diagnostic::new(
            &POSITION_UNDEFINED,
            main_span(&shaders),
            format!(
                "no shader of the {} stage writes `gl_Position`",
                stage.name()
            ),
        )
        .note(format!(
            "the {} stage is the last before rasterization, so the position is undefined",
            stage.name()
        ))
        .help("write `gl_Position` in `main`"),
    );
}
