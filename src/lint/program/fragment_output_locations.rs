use crate::declare_rule;
use crate::lint::diagnostic::Diagnostic;
use crate::lint::program::ProgramContext;
use crate::sema::builtins::{builtins, Target};
use crate::sema::qualifiers::Storage;
use crate::syntax::Stage;

declare_rule! {
    /// ## What it does
    /// Reports a GLSL ES program whose fragment stage declares more than one
    /// output when some of them have no `layout(location = N)`. The versions
    /// come from the `fragment-output-locations` row of `rules/language.toml`
    /// (GLSL ES 3.00 on). Desktop GLSL lets the application bind unqualified
    /// outputs, so it is not reported there.
    ///
    /// ## Why is this bad?
    /// Only a lone output defaults to location 0; with several, the program
    /// cannot say which draw buffer each one writes, and it does not link.
    ///
    /// ## Example
    /// ```glsl
    /// // file: gbuffer.frag
    /// #version 300 es
    /// precision mediump float;
    /// out vec4 albedo;
    /// out vec4 normal;
    /// void main() {
    ///     albedo = vec4(1.0);
    ///     normal = vec4(0.0, 0.0, 1.0, 0.0);
    /// }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// // file: gbuffer.frag
    /// #version 300 es
    /// precision mediump float;
    /// layout(location = 0) out vec4 albedo;
    /// layout(location = 1) out vec4 normal;
    /// void main() {
    ///     albedo = vec4(1.0);
    ///     normal = vec4(0.0, 0.0, 1.0, 0.0);
    /// }
    /// ```
    ///
    /// ## References
    /// ESSL 3.00 §4.3.8.2 "Output Layout Qualifiers" ("If there is more than
    /// one output, the location must be specified for all outputs"); ESSL 3.10
    /// §4.4.2 and ESSL 3.20 §4.4.2 ("If there is more than one fragment
    /// output, the location must be specified for all outputs").
    pub static FRAGMENT_OUTPUT_LOCATIONS = {
        code: "GL0723",
        name: "fragment-output-locations",
        category: Link,
        fix: None,
        program_check: check,
    }
}

fn check(context: &ProgramContext<'_>, out: &mut Vec<Diagnostic>) {
    let no_extensions = std::collections::HashSet::new();
    let shaders: Vec<_> = context.of_stage(Stage::Fragment).collect();
    let Some(first) = shaders.first() else {
        return;
    };
    let target = Target {
        version: first.version,
        stage: Some(Stage::Fragment),
        extensions: &no_extensions,
        arb_compatibility: false,
    };
    if !builtins().feature("fragment-output-locations", &target) {
        return;
    }
    // (shader, symbol, has a location), in declaration order.
    let mut outputs = Vec::new();
    for shader in &shaders {
        for (index, storage) in shader.globals() {
            let symbol = &shader.resolution.symbols[index];
            if storage != Storage::Out || symbol.name.starts_with("gl_") {
                continue;
            }
            let located = shader
                .global(index)
                .is_some_and(|g| g.qualifiers.location.is_some());
            outputs.push((*shader, symbol, located));
        }
    }
    if outputs.len() < 2 {
        return;
    }
    let located = outputs.iter().filter(|(_, _, l)| *l).count();
    for (shader, symbol, has_location) in &outputs {
        if *has_location {
            continue;
        }
        let others: Vec<String> = outputs
            .iter()
            .filter(|(_, other, _)| other.name != symbol.name)
            .take(3)
            .map(|(_, other, _)| format!("`{}`", other.name))
            .collect();
        out.push(
            Diagnostic::new(
                &FRAGMENT_OUTPUT_LOCATIONS,
                shader.span(symbol.span),
                format!(
                    "the fragment output `{}` has no location, and the stage has {} outputs",
                    symbol.name,
                    outputs.len()
                ),
            )
            .note(format!(
                "in GLSL ES only a lone fragment output defaults to location 0; beside {} every output needs one ({} of {} have it)",
                others.join(", "),
                located,
                outputs.len()
            ))
            .help(format!(
                "declare it `layout(location = N) out`, with N the draw buffer `{}` writes",
                symbol.name
            )),
        );
    }
}
