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
    ///   `rules/language.toml`), and always inside an interface block;
    /// - an interface block member of an opaque type: a sampler or image
    ///   (allowed by `GL_ARB_bindless_texture`, the `opaque-block-members`
    ///   row) or an atomic counter (never).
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
    /// definitions cannot be nested inside a block", "Opaque types are not
    /// allowed"); GLSL 1.40 §4.3.5.1; ESSL 1.00 §4.1.8 and §10.9; ESSL 3.00
    /// §4.1.8 and §4.3.7; ARB_shader_atomic_counters.txt; ARB_bindless_texture.txt.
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
    let bindless = builtins().feature("opaque-block-members", &target);
    for (span, name) in &placement.opaque_block_members {
        if bindless && name != "atomic_uint" {
            continue;
        }
        out.push(
            Diagnostic::new(
                &INVALID_STRUCT_MEMBER,
                *span,
                format!("an interface block member of the opaque type `{name}`"),
            )
            .note(if name == "atomic_uint" {
                "atomic counters cannot be grouped into blocks".to_owned()
            } else {
                format!(
                    "opaque types are not allowed in blocks in {} without `GL_ARB_bindless_texture`",
                    crate::lint::names::spelled(context)
                )
            })
            .help(format!("declare it as a `uniform {name}` outside the block")),
        );
    }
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
