use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::sema::qualifiers::Storage;
use crate::sema::resolve::{node_span, SymbolKind};
use crate::syntax::ast;

declare_rule! {
    /// ## What it does
    /// Reports a variable of an opaque type (a sampler, an image,
    /// `atomic_uint`, or a structure or array holding one) that is not a
    /// `uniform` or an `in` function parameter: a local variable, a global
    /// with another storage qualifier (or none), or an `out`/`inout`
    /// parameter.
    ///
    /// ## Why is this bad?
    /// Opaque values are handles the implementation binds from the API; a
    /// shader cannot create, copy into or return them. The specification makes
    /// these declarations compile errors. GL_ARB_bindless_texture lifts the
    /// restriction for samplers and images (the `opaque-variables` row of
    /// `rules/language.toml`), except that they still cannot be fragment
    /// shader outputs; `atomic_uint` stays restricted.
    ///
    /// ## Example
    /// ```glsl
    /// #version 120
    /// uniform sampler2D tex;
    /// varying vec2 uv;
    /// void main() {
    ///     sampler2D copy = tex;
    ///     gl_FragColor = texture2D(copy, uv);
    /// }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 120
    /// uniform sampler2D tex;
    /// varying vec2 uv;
    /// void main() {
    ///     gl_FragColor = texture2D(tex, uv);
    /// }
    /// ```
    ///
    /// ## References
    /// GLSL 1.10 §4.1.7 "Samplers" ("can only be declared as function parameters
    /// or uniform variables"); GLSL 4.60 §4.1.7 "Opaque Types" (not l-values, not
    /// `out`/`inout` parameters); ESSL 3.00 §4.1.7; ARB_bindless_texture.txt
    /// (§4.3.6 edit: "samplers and images are not allowed as fragment shader
    /// outputs").
    pub static OPAQUE_STORAGE = {
        code: "GL0233",
        name: "opaque-storage",
        category: Semantic,
        stages: None,
        fix: None,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let (Some(unit), Some(resolution)) = (&context.parse.unit, context.resolution) else {
        return;
    };
    let target = crate::lint::names::target(context, &context.enabled_extensions);
    let handles = crate::sema::builtins::builtins().feature("opaque-variables", &target);
    // Under bindless texture, samplers and images are values like any other.
    let lifted = |opaque: &str| handles && opaque != "atomic_uint";
    for (index, symbol) in resolution.symbols.iter().enumerate() {
        if symbol.kind != SymbolKind::Variable {
            continue;
        }
        let Some(opaque) = resolution.opaque_in(&symbol.ty) else {
            continue;
        };
        let storage = resolution.storage.get(&index).copied();
        if lifted(&opaque) {
            let fragment_output = context.stage == Some(crate::syntax::Stage::Fragment)
                && symbol.depth == 0
                && storage == Some(Storage::Out);
            if fragment_output {
                out.push(
                    Diagnostic::new(
                        &OPAQUE_STORAGE,
                        symbol.span,
                        format!("`{}` holds a `{opaque}` but is a fragment output", symbol.name),
                    )
                    .note("bindless texture lets samplers and images be shader inputs and outputs, but never fragment shader outputs (ARB_bindless_texture §4.3.6)")
                    .help("write the handle out as a `uvec2`, or pass it to a later stage from another one"),
                );
            }
            continue;
        }
        let (message, help) = if symbol.depth > 0 {
            (
                format!(
                    "`{}` holds a `{opaque}` but is a local variable",
                    symbol.name
                ),
                "use the uniform itself, or pass it to a function as an `in` parameter".to_owned(),
            )
        } else if storage != Some(Storage::Uniform) {
            (
                format!("`{}` holds a `{opaque}` but is not `uniform`", symbol.name),
                "declare it `uniform`".to_owned(),
            )
        } else {
            continue;
        };
        out.push(
            Diagnostic::new(&OPAQUE_STORAGE, symbol.span, message)
                .note("opaque types can only be uniforms or `in` function parameters (GLSL 4.60 §4.1.7)")
                .help(help),
        );
    }
    for prototype in crate::sema::resolve::function_prototypes(unit) {
        for parameter in &prototype.parameters {
            let (qualifier, specifier, array) = match &parameter.content {
                ast::FunctionParameterDeclarationData::Named(q, d) => {
                    (q.as_ref(), &d.ty, d.ident.array_spec.as_ref())
                }
                ast::FunctionParameterDeclarationData::Unnamed(q, t) => (q.as_ref(), t, None),
            };
            let writes = qualifier
                .into_iter()
                .flat_map(|q| q.qualifiers.iter())
                .find_map(|q| match &q.content {
                    ast::TypeQualifierSpecData::Storage(s) => match s.content {
                        ast::StorageQualifierData::Out => Some("out"),
                        ast::StorageQualifierData::InOut => Some("inout"),
                        _ => None,
                    },
                    _ => None,
                });
            let Some(direction) = writes else { continue };
            let mut ty = crate::sema::types::from_specifier(specifier);
            if let Some(array) = array {
                ty = crate::sema::types::with_array(ty, array);
            }
            if let Some(opaque) = resolution.opaque_in(&ty).filter(|o| !lifted(o)) {
                out.push(
                    Diagnostic::new(
                        &OPAQUE_STORAGE,
                        node_span(parameter),
                        format!("a `{opaque}` cannot be an `{direction}` parameter"),
                    )
                    .note("opaque types are not l-values: a function cannot write one (GLSL 4.60 §4.1.7)")
                    .help("make it an `in` parameter"),
                );
            }
        }
    }
}
