use super::replacement_help;
use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::sema::builtins::builtins;

declare_rule! {
    /// ## What it does
    /// Reports `#extension GL_EXT_geometry_shader4` and
    /// `#extension GL_ARB_geometry_shader4` (with `enable`, `require` or
    /// `warn`). glint checks shaders written for them as the extensions
    /// define (`varying in`, `gl_PositionIn[]`, `gl_VerticesIn`...), and points
    /// to the GLSL 1.50 form, which `glint migrate` can produce.
    ///
    /// ## Why is this bad?
    /// Few drivers still implement these extensions' GLSL: glslang and Mesa
    /// do not, so such a shader fails to compile on most current systems.
    /// The specification allows them, so this is a portability warning.
    ///
    /// ## Example
    /// ```glsl
    /// // file: example.geom
    /// #version 120
    /// #extension GL_EXT_geometry_shader4 : enable
    /// void main() {
    ///     gl_Position = gl_PositionIn[0];
    ///     EmitVertex();
    /// }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// // file: example.geom
    /// #version 150
    /// layout(points) in;
    /// layout(points, max_vertices = 1) out;
    /// void main() {
    ///     gl_Position = gl_in[0].gl_Position;
    ///     EmitVertex();
    /// }
    /// ```
    ///
    /// ## References
    /// EXT_geometry_shader4, ARB_geometry_shader4; GLSL 1.50 §4.3.7 and §7.1 (geometry shaders
    /// in core); `rules/deprecations.toml`.
    pub static LEGACY_GEOMETRY_EXTENSION = {
        code: "GL0402",
        name: "legacy-geometry-extension",
        category: Portability,
        stages: None,
        fix: None,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    for directive in &context.scan.extensions {
        let Some(name) = &directive.name else {
            continue;
        };
        if directive.masked
            || directive
                .behavior
                .as_ref()
                .is_some_and(|b| b.text == "disable")
        {
            continue;
        }
        let Some(row) = builtins()
            .deprecation(&name.text)
            .filter(|r| r.kind == "extension")
        else {
            continue;
        };
        let mut diagnostic = Diagnostic::new(
            &LEGACY_GEOMETRY_EXTENSION,
            name.span,
            format!("`{}` is not implemented by glslang or Mesa", name.text),
        )
        .note(format!(
            "geometry shaders are core from GLSL 1.50 ({})",
            row.spec
        ));
        if let Some((help, _)) = replacement_help(&name.text) {
            diagnostic = diagnostic.help(help);
        }
        out.push(diagnostic);
    }
}
