use crate::declare_rule;
use crate::lint::diagnostic::Diagnostic;
use crate::lint::program::ProgramContext;

declare_rule! {
    /// ## What it does
    /// Reports a function that a shader declares by prototype and calls, but
    /// that no shader of its stage defines with those parameter types. When a
    /// definition of the same name exists with other parameters, the note
    /// names it and its signature.
    ///
    /// ## Why is this bad?
    /// Calls are resolved at link time within the shaders of one stage; a
    /// prototype without a matching definition is a link error. The thesis'
    /// lighting library (`ApplyLight` defined in one file, declared in another)
    /// fails exactly this way when the prototype and the definition drift apart.
    ///
    /// ## Example
    /// ```glsl
    /// // file: example.vert
    /// #version 330 core
    /// vec4 shade(vec3 n, float k);
    /// void main() { gl_Position = shade(vec3(1.0), 0.5); }
    /// // file: lib.vert
    /// #version 330 core
    /// vec4 shade(vec3 n) { return vec4(n, 1.0); }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// // file: example.vert
    /// #version 330 core
    /// vec4 shade(vec3 n, float k);
    /// void main() { gl_Position = shade(vec3(1.0), 0.5); }
    /// // file: lib.vert
    /// #version 330 core
    /// vec4 shade(vec3 n, float k) { return vec4(n * k, 1.0); }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §6.1 "Function Definitions" ("the linker will only attempt to
    /// resolve that call within the set of shaders that are linked with it").
    pub static UNDEFINED_FUNCTION = {
        code: "GL0702",
        name: "undefined-function",
        category: Link,
        fix: None,
        program_check: check,
    }
}

fn check(context: &ProgramContext<'_>, out: &mut Vec<Diagnostic>) {
    for stage in context.stages() {
        let definitions: Vec<_> = context
            .of_stage(stage)
            .flat_map(|s| s.definitions().into_iter().map(move |d| (s, d)))
            .collect();
        for shader in context.of_stage(stage) {
            for (name, params, span) in shader.prototypes() {
                if !shader.calls.contains(&name)
                    || definitions
                        .iter()
                        .any(|(_, (n, p, _))| *n == name && *p == params)
                {
                    continue;
                }
                let mut diagnostic = Diagnostic::new(
                    &UNDEFINED_FUNCTION,
                    span,
                    format!(
                        "`{name}({})` is called but never defined",
                        params.join(", ")
                    ),
                );
                let others: Vec<_> = definitions
                    .iter()
                    .filter(|(_, (n, _, _))| *n == name)
                    .collect();
                if others.is_empty() {
                    diagnostic = diagnostic.note(format!(
                        "no shader of the {} stage defines `{name}`",
                        stage.name()
                    ));
                    // Calls resolve within a stage: a definition in another stage does not count.
                    for other in context.shaders.iter().filter(|s| s.stage != stage) {
                        for (n, p, at) in other.definitions() {
                            if n == name {
                                diagnostic = diagnostic.label(
                                    at,
                                    format!(
                                        "`{name}({})` is defined here, but in the {} stage",
                                        p.join(", "),
                                        other.stage.name()
                                    ),
                                );
                            }
                        }
                    }
                } else {
                    for (other, (_, p, at)) in others {
                        diagnostic = diagnostic.label(
                            *at,
                            format!("`{}` defines only `{name}({})`", other.shown, p.join(", ")),
                        );
                    }
                }
                out.push(diagnostic.help(
                    "link the shader that defines it, or make the prototype match the definition",
                ));
            }
        }
    }
}
