use crate::declare_rule;
use crate::link::interface::BlockStorage;
use crate::lint::diagnostic::Diagnostic;
use crate::lint::program::{producer_of, ProgramContext};

declare_rule! {
    /// ## What it does
    /// Reports an input of a stage that the stage statically reads and that no
    /// output of the previous stage of the program provides: matched by
    /// `location` when both sides declare one, otherwise by name (blocks by
    /// block name). An input declared but never read needs no producer.
    ///
    /// ## Why is this bad?
    /// An input that the consumer reads needs a producer; the specification
    /// makes a statically read input without one a link error (Mesa rejects
    /// the program, some drivers silently read zero).
    ///
    /// ## Example
    /// ```glsl
    /// // file: example.vert
    /// #version 330 core
    /// out vec3 normal;
    /// void main() { normal = vec3(0.0, 0.0, 1.0); gl_Position = vec4(0.0); }
    /// // file: example.frag
    /// #version 330 core
    /// in vec3 normalDir;
    /// out vec4 color;
    /// void main() { color = vec4(normalDir, 1.0); }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// // file: example.vert
    /// #version 330 core
    /// out vec3 normal;
    /// void main() { normal = vec3(0.0, 0.0, 1.0); gl_Position = vec4(0.0); }
    /// // file: example.frag
    /// #version 330 core
    /// in vec3 normal;
    /// out vec4 color;
    /// void main() { color = vec4(normal, 1.0); }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §4.3.4 "Input Variables" and OpenGL 4.6 §7.4.1 "Shader
    /// Interface Matching" (an input statically read with no matching output
    /// is a link error; "declared but no static use" is allowed); ESSL 1.00
    /// §4.3.5 and §10.12, ESSL 3.00 §4.3.10, ESSL 3.10 §9.1 (the same table);
    /// GLSL 4.60 §4.4.1 (matching by location).
    pub static UNMATCHED_INPUT = {
        code: "GL0705",
        name: "unmatched-input",
        category: Link,
        fix: None,
        program_check: check,
    }
}

fn check(context: &ProgramContext<'_>, out: &mut Vec<Diagnostic>) {
    for (producer, consumer) in context.pairs() {
        let outputs = context.interface(producer, true);
        for input in context.interface(consumer, false) {
            // Only a statically read input needs a producer (the table of §4.3.4).
            if producer_of(&outputs, &input).is_some() || !input.used {
                continue;
            }
            // A member of a producer's block without instance name: one name
            // for two objects, which `block-mismatch` reports.
            let member_of_block = context.of_stage(producer).any(|p| {
                p.interface.blocks.iter().any(|b| {
                    b.storage == BlockStorage::Out
                        && b.instance.is_none()
                        && b.members.iter().any(|m| m.name == input.name)
                })
            });
            if member_of_block {
                continue;
            }
            let what = match input.location {
                Some(location) => format!("at location {location}"),
                None => format!("named `{}`", input.name.trim_start_matches("block ")),
            };
            out.push(
                Diagnostic::new(
                    &UNMATCHED_INPUT,
                    input.span,
                    format!(
                        "the {} input `{}` has no matching {} output",
                        consumer.name(),
                        input.name,
                        producer.name()
                    ),
                )
                .note(format!(
                    "no shader of the {} stage declares an output {what}",
                    producer.name()
                ))
                .help(format!(
                    "declare and write the output in the {} stage, or remove the input",
                    producer.name()
                )),
            );
        }
    }
}
