use crate::declare_rule;
use crate::lint::diagnostic::Diagnostic;
use crate::lint::program::ProgramContext;

declare_rule! {
    /// ## What it does
    /// Reports a shader of a program that cannot take part in the link: it
    /// does not compile, or glint cannot tell its stage.
    ///
    /// ## Why is this bad?
    /// A program links only when every one of its shaders compiled; the other
    /// program checks skip such a shader, so their silence means nothing.
    ///
    /// ## Example
    /// ```glsl
    /// // file: example.vert
    /// #version 330 core
    /// void main() { gl_Position = vec4(0.0) }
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
    /// // file: example.frag
    /// #version 330 core
    /// out vec4 color;
    /// void main() { color = vec4(1.0); }
    /// ```
    ///
    /// ## References
    /// OpenGL 4.6 core profile §7.3 "Program Objects" (linking fails when a
    /// shader attached to the program has not been compiled successfully).
    pub static UNLINKABLE_SHADER = {
        code: "GL0700",
        name: "unlinkable-shader",
        category: Link,
        fix: None,
        program_check: check,
    }
}

fn check(context: &ProgramContext<'_>, out: &mut Vec<Diagnostic>) {
    for shader in context.unlinkable {
        let span = crate::syntax::Span::new(shader.file, 0, 0);
        let diagnostic = if shader.does_not_compile {
            Diagnostic::new(
                &UNLINKABLE_SHADER,
                span,
                format!(
                    "`{}` does not compile, so the program cannot link",
                    shader.shown
                ),
            )
            .note("`glint check` on the file shows why")
        } else {
            Diagnostic::new(
                &UNLINKABLE_SHADER,
                span,
                format!("the stage of `{}` is unknown", shader.shown),
            )
            .help("give it a stage extension, `#pragma shader_stage(...)`, or a `stages` entry in `glint.toml`")
        };
        out.push(diagnostic);
    }
}
