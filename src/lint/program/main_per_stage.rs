use crate::declare_rule;
use crate::lint::diagnostic::Diagnostic;
use crate::lint::program::{listing, ProgramContext};

declare_rule! {
    /// ## What it does
    /// Reports a stage of a program whose shaders define no `main`, or define
    /// it more than once.
    ///
    /// ## Why is this bad?
    /// Each stage of a program runs exactly one `main`. A library shader
    /// without `main` is fine, but one shader of the stage must have it, and
    /// only one.
    ///
    /// ## Example
    /// ```glsl
    /// // file: example.vert
    /// #version 330 core
    /// vec4 position() { return vec4(0.0); }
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
    /// vec4 position() { return vec4(0.0); }
    /// void main() { gl_Position = position(); }
    /// // file: example.frag
    /// #version 330 core
    /// out vec4 color;
    /// void main() { color = vec4(1.0); }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §6.1 "Function Definitions" ("one shader in a set of shaders
    /// linked together to form a single shader executable must" define `main`);
    /// GLSL 4.60 §4.2 (a function may be defined once per stage).
    pub static MAIN_PER_STAGE = {
        code: "GL0701",
        name: "main-per-stage",
        category: Link,
        fix: None,
        program_check: check,
    }
}

fn check(context: &ProgramContext<'_>, out: &mut Vec<Diagnostic>) {
    for stage in context.stages() {
        let shaders: Vec<_> = context.of_stage(stage).collect();
        let mains: Vec<_> = shaders
            .iter()
            .flat_map(|s| s.definitions())
            .filter(|(name, _, _)| name == "main")
            .collect();
        match mains.len() {
            0 => {
                let names: Vec<String> = shaders.iter().map(|s| s.shown.clone()).collect();
                out.push(
                    Diagnostic::new(
                        &MAIN_PER_STAGE,
                        shaders[0].start(),
                        format!("the {} stage has no `main`", stage.name()),
                    )
                    .note(format!("the stage's shaders: {}", listing(&names)))
                    .help("link the shader that defines `main` for this stage"),
                );
            }
            1 => {}
            n => {
                let mut diagnostic = Diagnostic::new(
                    &MAIN_PER_STAGE,
                    mains[1].2,
                    format!("the {} stage defines `main` {n} times", stage.name()),
                );
                diagnostic = diagnostic.label(mains[0].2, "`main` is also defined here");
                out.push(diagnostic.help("a stage runs one `main`: link one of these shaders"));
            }
        }
    }
}
