use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::sema::builtins::builtins;
use crate::sema::qualifiers::Storage;

declare_rule! {
    /// ## What it does
    /// Reports an initializer on a variable whose value comes from outside
    /// the shader: an input (`in`, `attribute`, a fragment shader's
    /// `varying`), an output, a `buffer` or `shared` variable, and a
    /// `uniform` where the version has no uniform initializers (GLSL 1.10 and
    /// every GLSL ES; the `uniform-initializers` row of `rules/language.toml`).
    /// It also reports the opposite: a `const` variable declared without an
    /// initializer.
    ///
    /// ## Why is this bad?
    /// Inputs are set by the previous stage, outputs are written by the
    /// shader, uniforms by the API: the specification rejects an initializer
    /// on them (uniform initializers arrive with GLSL 1.20 and set the value
    /// at link time). A `const` variable can get its value nowhere but its
    /// declaration, so it must be initialised there (GLSL 4.60 §4.3.2).
    ///
    /// ## Example
    /// ```glsl
    /// #version 300 es
    /// precision mediump float;
    /// uniform vec4 tint = vec4(1.0);
    /// out vec4 color;
    /// void main() { color = tint; }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 300 es
    /// precision mediump float;
    /// uniform vec4 tint;
    /// out vec4 color;
    /// void main() { color = tint; }
    /// ```
    ///
    /// ## References
    /// GLSL 1.20 §4.3.5 "Uniform" (initializers, set at link time); GLSL 4.60 §4.3
    /// and §4.3.4-4.3.6; ESSL 1.00 §4.3 ("Uniforms, attributes and varyings may not
    /// have initializers"); ESSL 3.00 §4.3 and errors S0050-S0052; GLSL 1.10 §4.3.2
    /// and GLSL 4.60 §4.3.2 "Constant Qualifier" (a `const` variable must be
    /// initialized in its declaration).
    pub static STORAGE_INITIALIZER = {
        code: "GL0242",
        name: "storage-initializer",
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
    let target = crate::lint::names::target(context, &context.enabled_extensions);
    let uniforms = builtins().feature("uniform-initializers", &target);
    // GL_EXT_null_initializer: `{}` zero-fills `shared` variables too.
    let null_initializers = builtins().feature("null-initializer", &target);
    for &span in &placement.uninitialized_consts {
        out.push(
            Diagnostic::new(
                &STORAGE_INITIALIZER,
                span,
                "a `const` variable without an initializer",
            )
            .note("a `const` variable gets its value only from its declaration, so it must have an initializer")
            .help("give it its value in the declaration, or drop `const`"),
        );
    }
    for &(span, storage, null) in &placement.initialized_storage {
        let forbidden = match storage {
            Storage::Shared if null && null_initializers => false,
            Storage::Uniform => !uniforms,
            Storage::In
            | Storage::Out
            | Storage::Varying
            | Storage::Attribute
            | Storage::Buffer
            | Storage::Shared => true,
            Storage::Const | Storage::InOut => false,
        };
        if !forbidden {
            continue;
        }
        let keyword = storage.keyword();
        let note = if storage == Storage::Uniform {
            format!(
                "{} has no uniform initializers; the API sets a uniform's value",
                crate::lint::names::spelled(context)
            )
        } else {
            format!("a `{keyword}` variable gets its value from outside the declaration")
        };
        out.push(
            Diagnostic::new(
                &STORAGE_INITIALIZER,
                span,
                format!("an initializer on {}", storage.variable_phrase()),
            )
            .note(note)
            .help("remove the initializer and set the value where it comes from"),
        );
    }
}
