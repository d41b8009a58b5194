use crate::declare_rule;
use crate::lint::diagnostic::Diagnostic;
use crate::lint::program::ProgramContext;

declare_rule! {
    /// ## What it does
    /// Reports an input (a vertex attribute, a varying or an `in` of a later
    /// stage) that no shader of its stage in the program reads.
    ///
    /// ## Why is this bad?
    /// An unread attribute is still fetched and bound by the host, and an
    /// unread varying still costs the previous stage's output and
    /// interpolation: work the scene does not need.
    ///
    /// ## Example
    /// ```glsl
    /// // file: example.vert
    /// #version 330 core
    /// in vec3 position;
    /// in vec3 tangent;
    /// void main() { gl_Position = vec4(position, 1.0); }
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
    /// in vec3 position;
    /// void main() { gl_Position = vec4(position, 1.0); }
    /// // file: example.frag
    /// #version 330 core
    /// out vec4 color;
    /// void main() { color = vec4(1.0); }
    /// ```
    ///
    /// ## References
    /// OpenGL 4.6 core profile §11.1.1 "Vertex Attributes" and §7.4.1 "Shader
    /// Interface Matching" (inputs the linker finds unused are inactive).
    pub static UNUSED_INPUT = {
        code: "GL0714",
        name: "unused-input",
        category: Perf,
        fix: None,
        program_check: check,
    }
}

fn check(context: &ProgramContext<'_>, out: &mut Vec<Diagnostic>) {
    for stage in context.stages() {
        let inputs = context.interface(stage, false);
        for input in &inputs {
            let read = inputs
                .iter()
                .any(|other| other.name == input.name && other.used);
            if read {
                continue;
            }
            out.push(
                Diagnostic::new(
                    &UNUSED_INPUT,
                    input.span,
                    format!("the {} input `{}` is never read", stage.name(), input.name),
                )
                .note("its value is still fetched or interpolated for every invocation")
                .help("remove it (and the output or attribute that feeds it)"),
            );
        }
    }
}
