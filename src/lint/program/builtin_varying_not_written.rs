use crate::declare_rule;
use crate::lint::diagnostic::Diagnostic;
use crate::lint::program::{listing, ProgramContext};
use crate::sema::builtins::builtins;
use crate::syntax::Stage;

declare_rule! {
    /// ## What it does
    /// Reports a fragment shader that reads a fixed-function varying
    /// (`gl_Color`, `gl_SecondaryColor`, `gl_TexCoord[]`, `gl_FogFragCoord`)
    /// that no shader of the stage before it writes (`gl_FrontColor` or
    /// `gl_BackColor` for `gl_Color`, and so on, from
    /// `rules/builtins/varying_pairs.toml`).
    ///
    /// ## Why is this bad?
    /// These built-ins always exist, so the program links, but the
    /// specification leaves the value undefined when the vertex side does not
    /// write it: the fragment shader reads garbage, or zero on some drivers.
    ///
    /// ## Example
    /// ```glsl
    /// // file: example.vert
    /// #version 120
    /// void main() { gl_Position = ftransform(); }
    /// // file: example.frag
    /// #version 120
    /// void main() { gl_FragColor = gl_Color; }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// // file: example.vert
    /// #version 120
    /// void main() { gl_FrontColor = gl_Color; gl_Position = ftransform(); }
    /// // file: example.frag
    /// #version 120
    /// void main() { gl_FragColor = gl_Color; }
    /// ```
    ///
    /// ## References
    /// GLSL 1.20 §7.6 "Varying Variables" (a built-in varying "should be
    /// written to if any functionality in a corresponding fragment shader ...
    /// uses it ... Otherwise, behavior is undefined"); GLSL 4.60 §7.1.1.
    pub static BUILTIN_VARYING_NOT_WRITTEN = {
        code: "GL0718",
        name: "builtin-varying-not-written",
        category: Correctness,
        fix: None,
        program_check: check,
    }
}

fn check(context: &ProgramContext<'_>, out: &mut Vec<Diagnostic>) {
    let Some((producer, _)) = context
        .pairs()
        .into_iter()
        .find(|(_, consumer)| *consumer == Stage::Fragment)
    else {
        return;
    };
    for pair in &builtins().varying_pairs {
        let written = context
            .of_stage(producer)
            .any(|s| pair.outputs.iter().any(|o| s.writes.contains(o)));
        if written {
            continue;
        }
        for shader in context.of_stage(Stage::Fragment) {
            let Some(read) = shader
                .resolution
                .unresolved
                .iter()
                .find(|u| u.name == pair.input)
            else {
                continue;
            };
            out.push(
                Diagnostic::new(
                    &BUILTIN_VARYING_NOT_WRITTEN,
                    shader.span(read.span),
                    format!(
                        "the fragment stage reads `{}`, which no {} shader writes",
                        pair.input,
                        producer.name()
                    ),
                )
                .note(format!("its value is undefined ({})", pair.spec))
                .help(format!(
                    "write {} in the {} stage",
                    listing(&pair.outputs).replace("` and `", "` or `"),
                    producer.name()
                )),
            );
            break;
        }
    }
}
