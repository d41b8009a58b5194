use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::sema::builtins::{builtins, Lookup};

declare_rule! {
    /// ## What it does
    /// Reports a builtin type that the shader's version, profile and enabled
    /// extensions do not have: `double` before GLSL 4.00 without
    /// `GL_ARB_gpu_shader_fp64`, `sampler2DMS` in GLSL ES 3.00,
    /// `samplerBuffer` in GLSL ES before 3.20 without `GL_OES_texture_buffer`
    /// or `GL_EXT_texture_buffer`, `sampler2DRect` in GLSL ES. Every place a
    /// type is named counts: declarations, parameters, return types,
    /// structure and block members, and constructors; an unsigned or double
    /// literal (`1u`, `1.0lf`) counts as a use of its type.
    ///
    /// The facts come from `rules/builtins/types.toml`, each row citing the
    /// specification's §4.1 or the extension that adds the type.
    ///
    /// ## Why is this bad?
    /// A type the version does not have is a reserved word or an unknown
    /// name there, and the shader does not compile. Drivers that accept it
    /// anyway are lenient, and the next one is not.
    ///
    /// ## Example
    /// ```glsl
    /// #version 330 core
    /// uniform double scale;
    /// out vec4 color;
    /// void main() {
    ///     color = vec4(float(scale));
    /// }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 330 core
    /// #extension GL_ARB_gpu_shader_fp64 : require
    /// uniform double scale;
    /// out vec4 color;
    /// void main() {
    ///     color = vec4(float(scale));
    /// }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §4.1 "Basic Types" and §3.6 "Keywords" (reserved words);
    /// ESSL 3.20 §4.1; the extension of each type (`rules/builtins/types.toml`).
    pub static TYPE_NOT_AVAILABLE = {
        code: "GL0250",
        name: "type-not-available",
        category: Semantic,
        stages: None,
        fix: None,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let Some(resolution) = context.resolution else {
        return;
    };
    if resolution.builtin_types.is_empty() {
        return;
    }
    let extensions = &context.enabled_extensions;
    let target = super::target(context, extensions);
    let tables = builtins();
    // Each type name is judged once, at the first place it is used: a shader
    // names `vec4` hundreds of times, and the table is looked up by scan.
    let mut judged = std::collections::HashSet::new();
    for used in &resolution.builtin_types {
        if !judged.insert(used.name.as_str()) {
            continue;
        }
        let Lookup::Unavailable(reasons) = tables.type_lookup(&used.name, &target) else {
            continue;
        };
        if super::extension_may_provide(Some(&reasons), extensions) {
            continue;
        }
        let mut diagnostic = super::not_available(
            &TYPE_NOT_AVAILABLE,
            used.span,
            &used.name,
            &reasons,
            context,
            tables.type_extensions(&used.name),
        );
        if used.literal {
            let written = context.parse.sources.text(used.span).to_owned();
            diagnostic.message = format!(
                "the literal `{written}` needs `{}`, which {}",
                used.name,
                diagnostic
                    .message
                    .trim_start_matches(&format!("`{}` ", used.name))
            );
        }
        out.push(diagnostic);
    }
}
