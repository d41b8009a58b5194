use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::sema::tables::tables;
use crate::sema::types::{from_specifier, Ty};

use super::precision::Walker;

declare_rule! {
    /// ## What it does
    /// Reports, in a GLSL ES shader, a sampler or image declaration without a
    /// precision qualifier whose type has no predeclared default precision
    /// (`sampler3D`, `sampler2DShadow`, `isampler2D`…) and no `precision`
    /// statement for it in scope. Only `sampler2D`, `samplerCube` (and a few
    /// others, see `rules/precision.toml`) have one.
    ///
    /// ## Why is this bad?
    /// GLSL ES requires every opaque declaration to have a precision, from its
    /// qualifier or a default; without one the compiler rejects the shader.
    ///
    /// ## Example
    /// ```glsl
    /// #version 300 es
    /// precision mediump float;
    /// uniform sampler3D volume;
    /// out vec4 color;
    /// void main() { color = texture(volume, vec3(0.5)); }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 300 es
    /// precision mediump float;
    /// uniform mediump sampler3D volume;
    /// out vec4 color;
    /// void main() { color = texture(volume, vec3(0.5)); }
    /// ```
    ///
    /// ## References
    /// ESSL 3.00 §4.5.4 "Default Precision Qualifiers" ("there is no default precision qualifier for the
    /// following sampler types"); ESSL 3.10 §4.7.4.
    pub static MISSING_SAMPLER_PRECISION = {
        code: "GL0219",
        name: "missing-sampler-precision",
        category: Semantic,
        stages: None,
        fix: None,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    if !context.version.is_es() {
        return;
    }
    let Some(unit) = &context.parse.unit else {
        return;
    };
    let stage = context.stage.map(|s| s.name());
    let needs = move |specifier: &crate::syntax::ast::TypeSpecifier| {
        let Ty::Opaque(name) = from_specifier(specifier) else {
            return None;
        };
        let has_default = tables().precision_defaults.iter().any(|d| {
            d.ty == name
                && (d.stages.is_empty() || stage.is_none_or(|s| d.stages.iter().any(|x| x == s)))
        });
        (!has_default).then(|| (name.clone(), name))
    };
    for (span, type_name) in Walker::run(unit, &needs) {
        out.push(
            Diagnostic::new(
                &MISSING_SAMPLER_PRECISION,
                span,
                format!("`{type_name}` has no precision qualifier and no default precision"),
            )
            .note(format!("GLSL ES predeclares no default precision for `{type_name}`"))
            .help(format!("qualify it (`uniform mediump {type_name} …`) or add `precision mediump {type_name};`")),
        );
    }
}
