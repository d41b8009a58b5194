use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::sema::qualifiers::Storage;
use crate::syntax::Stage;

declare_rule! {
    /// ## What it does
    /// Reports `invariant` where no version allows it: on a variable that is
    /// not a shader output (a `uniform`, an `attribute`, a vertex shader's
    /// `in`, a `buffer`, `shared` or `const` variable, a plain global), and
    /// inside a function body.
    ///
    /// ## Why is this bad?
    /// Invariance is a promise about how an output is computed, so that two
    /// shaders that compute it the same way get the same value; an input or a
    /// uniform has nothing to compute. The specification allows `invariant`
    /// only on outputs (and, in some versions, the matching inputs of the next
    /// stage), and only at global scope, and rejects the shader otherwise.
    ///
    /// ## Example
    /// ```glsl
    /// #version 120
    /// invariant uniform vec4 offset;
    /// void main() { gl_Position = gl_Vertex + offset; }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 120
    /// uniform vec4 offset;
    /// invariant gl_Position;
    /// void main() { gl_Position = gl_Vertex + offset; }
    /// ```
    ///
    /// ## References
    /// GLSL 1.20 §4.6.1 "The Invariant Qualifier" ("Only variables output from a
    /// vertex shader can be candidates for invariance", "All uses of invariant must
    /// be at the global scope"); GLSL 1.30 §4.6.1; GLSL 4.60 §4.8.1; ESSL 1.00
    /// §4.6.1; ESSL 3.00 §4.6.1.
    pub static INVALID_INVARIANT = {
        code: "GL0236",
        name: "invalid-invariant",
        category: Semantic,
        stages: None,
        fix: None,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let Some(placement) = context.placement() else {
        return;
    };
    for &span in &placement.local_invariants {
        out.push(
            Diagnostic::new(
                &INVALID_INVARIANT,
                span,
                "`invariant` inside a function body",
            )
            .note("all uses of `invariant` must be at global scope")
            .help("move the `invariant` declaration out of the function, before any use of the variable"),
        );
    }
    let target = crate::lint::names::target(context, &context.enabled_extensions);
    let inputs = !crate::sema::builtins::builtins().feature("invariant-inputs", &target);
    for &(span, storage) in &placement.invariant_globals {
        // Before GLSL 4.20 (and in GLSL ES 1.00) a later stage's input may
        // be declared invariant to match its producer; a vertex input never.
        let input = matches!(storage, Some(Storage::In) | Some(Storage::Varying))
            && (inputs || context.stage == Some(Stage::Vertex));
        let input_of_vertex = storage == Some(Storage::In) && context.stage == Some(Stage::Vertex);
        let never = matches!(
            storage,
            Some(Storage::Uniform)
                | Some(Storage::Attribute)
                | Some(Storage::Buffer)
                | Some(Storage::Shared)
                | Some(Storage::Const)
                | None
        );
        let varying_output =
            storage == Some(Storage::Varying) && context.stage != Some(Stage::Fragment);
        if !(never || input_of_vertex || (input && !varying_output)) {
            continue;
        }
        let what = match storage {
            Some(Storage::In) if input_of_vertex => "a vertex shader input (`in`)".to_owned(),
            Some(Storage::In) | Some(Storage::Varying) => {
                format!(
                    "the input (`{}`)",
                    storage.map(Storage::keyword).unwrap_or("in")
                )
            }
            _ => storage
                .map(Storage::variable_phrase)
                .unwrap_or_else(|| "a variable that is not a shader output".to_owned()),
        };
        out.push(
            Diagnostic::new(&INVALID_INVARIANT, span, format!("`invariant` on {what}"))
                .note("only variables output from a shader can be declared invariant")
                .help("remove `invariant`, or put it on the output computed from this value"),
        );
    }
}
