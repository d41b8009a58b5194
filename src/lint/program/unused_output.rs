use crate::declare_rule;
use crate::lint::diagnostic::Diagnostic;
use crate::lint::program::{producer_of, ProgramContext};

declare_rule! {
    /// ## What it does
    /// Reports an output of a stage that the next stage of the program does
    /// not declare as an input.
    ///
    /// ## Why is this bad?
    /// The producer computes and the hardware carries a value that nobody
    /// reads: interpolation and varying space spent for nothing. It is often
    /// a renamed or forgotten input on the other side.
    ///
    /// ## Example
    /// ```glsl
    /// // file: example.vert
    /// #version 330 core
    /// out vec3 normal;
    /// out vec2 uv;
    /// void main() { normal = vec3(0.0); uv = vec2(0.0); gl_Position = vec4(0.0); }
    /// // file: example.frag
    /// #version 330 core
    /// in vec3 normal;
    /// out vec4 color;
    /// void main() { color = vec4(normal, 1.0); }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// // file: example.vert
    /// #version 330 core
    /// out vec3 normal;
    /// void main() { normal = vec3(0.0); gl_Position = vec4(0.0); }
    /// // file: example.frag
    /// #version 330 core
    /// in vec3 normal;
    /// out vec4 color;
    /// void main() { color = vec4(normal, 1.0); }
    /// ```
    ///
    /// ## References
    /// OpenGL 4.6 §7.4.1 "Shader Interface Matching" (an output with no
    /// matching input is allowed; its value is discarded).
    pub static UNUSED_OUTPUT = {
        code: "GL0707",
        name: "unused-output",
        category: Perf,
        fix: None,
        program_check: check,
    }
}

fn check(context: &ProgramContext<'_>, out: &mut Vec<Diagnostic>) {
    for (producer, consumer) in context.pairs() {
        let outputs = context.interface(producer, true);
        let inputs = context.interface(consumer, false);
        for (index, output) in outputs.iter().enumerate() {
            let consumed = inputs.iter().any(|input| {
                producer_of(&outputs, input).is_some_and(|o| std::ptr::eq(o, &outputs[index]))
            });
            if consumed {
                continue;
            }
            out.push(
                Diagnostic::new(
                    &UNUSED_OUTPUT,
                    output.span,
                    format!(
                        "the {} output `{}` is never read by the {} stage",
                        producer.name(),
                        output.name,
                        consumer.name()
                    ),
                )
                .note("it costs interpolation and varying space for nothing")
                .help(format!(
                    "remove it, or declare the matching input in the {} stage",
                    consumer.name()
                )),
            );
        }
    }
}
