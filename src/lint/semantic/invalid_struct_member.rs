use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::sema::builtins::builtins;

declare_rule! {
    /// ## What it does
    /// Reports structure and interface block members the specification does
    /// not allow:
    /// - a member without a name (`S;`, an anonymous structure);
    /// - a member whose type is a structure defined in place
    ///   (`struct { float f; } s;`), from GLSL 1.20 and in every GLSL ES
    ///   version (the `embedded-struct-definitions` row of
    ///   `rules/language.toml`), and always inside an interface block.
    ///
    /// ## Why is this bad?
    /// Both are compile-time errors. GLSL 1.20 removed embedded structure
    /// definitions to match GLSL ES, whose structure names have one scope,
    /// and a member without a declarator declares nothing that could be
    /// selected.
    ///
    /// ## Example
    /// ```glsl
    /// // file: shade.vert
    /// #version 120
    /// struct Light {
    ///     struct { vec3 rgb; } color;
    ///     vec3 position;
    /// };
    /// uniform Light light;
    /// void main() { gl_Position = vec4(light.position + light.color.rgb, 1.0); }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// // file: shade.vert
    /// #version 120
    /// struct Color { vec3 rgb; };
    /// struct Light {
    ///     Color color;
    ///     vec3 position;
    /// };
    /// uniform Light light;
    /// void main() { gl_Position = vec4(light.position + light.color.rgb, 1.0); }
    /// ```
    ///
    /// ## References
    /// GLSL 1.10 §4.1.8 ("Anonymous structures are not supported; so embedded
    /// structures must have a declarator"); GLSL 1.20 §4.1.8 and GLSL 4.60
    /// §4.1.8 ("Anonymous structures are not supported. Embedded structure
    /// definitions are not supported."); GLSL 4.60 §4.3.9 ("Structure
    /// definitions cannot be nested inside a block"); ESSL 1.00 §4.1.8 and
    /// §10.9; ESSL 3.00 §4.1.8.
    pub static INVALID_STRUCT_MEMBER = {
        code: "GL0246",
        name: "invalid-struct-member",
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
    let embedded = builtins().feature("embedded-struct-definitions", &target);
    for &span in &placement.anonymous_members {
        out.push(
            Diagnostic::new(&INVALID_STRUCT_MEMBER, span, "a member without a name")
                .note("every member needs a declarator: anonymous structures are not supported")
                .help("name the member"),
        );
    }
    for &(span, block) in &placement.embedded_structs {
        if embedded && !block {
            continue;
        }
        let (message, note) = if block {
            (
                "a structure defined inside an interface block",
                "structure definitions cannot be nested inside a block".to_owned(),
            )
        } else {
            (
                "a structure defined inside a structure",
                format!(
                    "embedded structure definitions are not supported in {}",
                    crate::lint::names::spelled(context)
                ),
            )
        };
        out.push(
            Diagnostic::new(&INVALID_STRUCT_MEMBER, span, message)
                .note(note)
                .help("define the structure at global scope and name it as the member's type"),
        );
    }
}
