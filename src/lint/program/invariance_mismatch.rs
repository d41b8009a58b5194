use crate::declare_rule;
use crate::link::interface::BlockStorage;
use crate::lint::diagnostic::Diagnostic;
use crate::lint::program::{producer_of, InterfaceVariable, ProgramContext};
use crate::sema::tables::tables;

declare_rule! {
    /// ## What it does
    /// Reports an output and the input it feeds of which one is declared
    /// `invariant` and the other not, in the versions whose specification
    /// requires invariance to match across stages (`invariance_must_match` in
    /// `rules/versions.toml`: GLSL ES 1.00, GLSL 1.20 to 4.10); and a builtin
    /// input declared `invariant` whose builtin output in the previous stage is
    /// not (`invariant_builtin_pairs`: GLSL ES 1.00 `gl_FragCoord` needs an
    /// invariant `gl_Position`, `gl_PointCoord` an invariant `gl_PointSize`).
    ///
    /// ## Why is this bad?
    /// Those versions make the mismatch a link error. From GLSL 4.20 and
    /// GLSL ES 3.00 only outputs need to be invariant, so a program that links
    /// there fails on the older versions.
    ///
    /// ## Example
    /// ```glsl
    /// // file: example.vert
    /// #version 100
    /// invariant varying vec4 color;
    /// void main() { color = vec4(1.0); gl_Position = vec4(0.0); }
    /// // file: example.frag
    /// #version 100
    /// precision mediump float;
    /// varying vec4 color;
    /// void main() { gl_FragColor = color; }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// // file: example.vert
    /// #version 100
    /// invariant varying vec4 color;
    /// void main() { color = vec4(1.0); gl_Position = vec4(0.0); }
    /// // file: example.frag
    /// #version 100
    /// precision mediump float;
    /// invariant varying vec4 color;
    /// void main() { gl_FragColor = color; }
    /// ```
    ///
    /// ## References
    /// ESSL 1.00 §4.6.4 "Invariance and Linkage" ("the invariance of varyings
    /// that are declared in both the vertex and fragment shaders must match";
    /// "gl_FragCoord can only be declared invariant if and only if gl_Position
    /// is declared invariant"); GLSL 1.20 §4.6.1 and issue 36; GLSL 1.30–4.10
    /// §4.3.9; GLSL 4.20 and ESSL 3.00 §4.6.1 (no longer required).
    pub static INVARIANCE_MISMATCH = {
        code: "GL0720",
        name: "invariance-mismatch",
        category: Link,
        fix: None,
        program_check: check,
    }
}

fn invariant(variable: &InterfaceVariable<'_>, outputs: bool) -> Option<bool> {
    let shader = variable.shader;
    match variable.name.strip_prefix("block ") {
        Some(block) => {
            let storage = if outputs {
                BlockStorage::Out
            } else {
                BlockStorage::In
            };
            let block = shader.interface.block(block, storage)?;
            Some(block.qualifiers.invariant)
        }
        None => shader
            .global(variable.symbol)
            .map(|g| g.qualifiers.invariant),
    }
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
                .find(|row| row.invariance_must_match);
            let Some(row) = row else {
                continue;
            };
            let (Some(theirs), Some(ours)) = (invariant(output, true), invariant(&input, false))
            else {
                continue;
            };
            if theirs == ours {
                continue;
            }
            let (is, is_not) = if theirs {
                (producer, consumer)
            } else {
                (consumer, producer)
            };
            out.push(
                Diagnostic::new(
                    &INVARIANCE_MISMATCH,
                    input.span,
                    format!(
                        "`{}` is `invariant` in the {} stage but not in the {} stage",
                        input.name,
                        is.name(),
                        is_not.name()
                    ),
                )
                .label(
                    output.span,
                    format!("the {} output is declared here", producer.name()),
                )
                .note(row.invariance_spec.clone())
                .help("declare both `invariant`, or neither"),
            );
        }
        // Builtin inputs whose invariance follows the previous stage's builtin output.
        for shader in context.of_stage(consumer) {
            let Some(row) = tables().version(shader.version.number, shader.version.is_es()) else {
                continue;
            };
            for (input, output) in &row.invariant_builtin_pairs {
                let Some(span) = shader.interface.invariant_builtins.get(input) else {
                    continue;
                };
                let provided = context
                    .of_stage(producer)
                    .any(|p| p.interface.invariant_builtins.contains_key(output));
                if provided {
                    continue;
                }
                out.push(
                    Diagnostic::new(
                        &INVARIANCE_MISMATCH,
                        shader.span(*span),
                        format!(
                            "`{input}` is declared `invariant` but the {} stage's `{output}` is not",
                            producer.name()
                        ),
                    )
                    .note(row.invariance_spec.clone())
                    .help(format!(
                        "add `invariant {output};` to the {} shader, or remove `invariant {input};`",
                        producer.name()
                    )),
                );
            }
        }
    }
}
