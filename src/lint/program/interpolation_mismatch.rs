use crate::declare_rule;
use crate::lint::diagnostic::Diagnostic;
use crate::lint::program::{producer_of, InterfaceVariable, ProgramContext};
use crate::sema::tables::tables;

declare_rule! {
    /// ## What it does
    /// Reports an output and the input it feeds whose interpolation
    /// qualifiers (`flat`, `noperspective`, `smooth` or none) differ, in the
    /// versions whose specification requires them to match
    /// (`interpolation_must_match` in `rules/versions.toml`: GLSL 4.20 and
    /// 4.30, GLSL ES 3.00).
    ///
    /// ## Why is this bad?
    /// Those versions make the mismatch a link error. GLSL 4.40 removed the
    /// requirement (the fragment shader's qualifier wins), so the same program
    /// links on one driver and not on another depending on the version it
    /// declares.
    ///
    /// ## Example
    /// ```glsl
    /// // file: example.vert
    /// #version 430 core
    /// flat out int id;
    /// void main() { id = gl_VertexID; gl_Position = vec4(0.0); }
    /// // file: example.frag
    /// #version 430 core
    /// in float id;
    /// out vec4 color;
    /// void main() { color = vec4(id); }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// // file: example.vert
    /// #version 430 core
    /// flat out int id;
    /// void main() { id = gl_VertexID; gl_Position = vec4(0.0); }
    /// // file: example.frag
    /// #version 430 core
    /// flat in int id;
    /// out vec4 color;
    /// void main() { color = vec4(float(id)); }
    /// ```
    ///
    /// ## References
    /// GLSL 4.20 and 4.30 §4.5 "Interpolation Qualifiers" ("the input and
    /// output don't match if their interpolation qualifiers (or lack thereof)
    /// are not the same"); ESSL 3.00 §4.3.9; GLSL 4.40 changes, bug 10990.
    pub static INTERPOLATION_MISMATCH = {
        code: "GL0717",
        name: "interpolation-mismatch",
        category: Link,
        fix: None,
        program_check: check,
    }
}

fn kind(variable: &InterfaceVariable<'_>) -> &'static str {
    let name = variable.name.trim_start_matches("block ");
    let symbol = &variable.shader.resolution.symbols[variable.symbol].name;
    variable
        .shader
        .interpolation
        .get(symbol)
        .or_else(|| variable.shader.interpolation.get(name))
        .copied()
        .unwrap_or("smooth")
}

fn check(context: &ProgramContext<'_>, out: &mut Vec<Diagnostic>) {
    for (producer, consumer) in context.pairs() {
        let outputs = context.interface(producer, true);
        for input in context.interface(consumer, false) {
            let Some(output) = producer_of(&outputs, &input) else {
                continue;
            };
            let row = [input.shader, output.shader]
                .into_iter()
                .filter_map(|s| tables().version(s.version.number, s.version.is_es()))
                .find(|row| row.interpolation_must_match);
            let Some(row) = row else {
                continue;
            };
            let (a, b) = (kind(output), kind(&input));
            if a == b {
                continue;
            }
            out.push(
                Diagnostic::new(
                    &INTERPOLATION_MISMATCH,
                    input.span,
                    format!("`{}` is a `{b}` input but a `{a}` output", input.name),
                )
                .label(
                    output.span,
                    format!("the {} output is declared here", producer.name()),
                )
                .note(row.interpolation_spec.clone())
                .help(format!("qualify both `{a}`, or both `{b}`")),
            );
        }
    }
}
