use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::sema::builtins::builtins;
use crate::sema::placement::{MemberQualifier, QualifierKind, TypeKind};
use crate::sema::qualifiers::Storage;
use crate::syntax::Stage;

declare_rule! {
    /// ## What it does
    /// Reports qualifiers the specification does not allow together or in
    /// that place:
    /// - an interpolation qualifier (`smooth`, `flat`, `noperspective`) on a
    ///   local variable, a vertex shader input, a fragment shader output, or
    ///   a declaration whose storage is not `in` or `out` (`smooth varying`);
    /// - a precision qualifier on a `bool` type or on a structure;
    /// - `inout` on a global variable, and `const` on an `out` or `inout`
    ///   parameter;
    /// - before GLSL 4.20 and ESSL 3.10 (the `any-qualifier-order` row),
    ///   qualifiers out of the strict order (`out layout(location = 0)`,
    ///   `in centroid`, `highp in`), and more than one `layout(…)` in one
    ///   declaration (the `multiple-layout-qualifiers` row);
    /// - a `buffer` variable outside a block, and (when compiling for Vulkan)
    ///   a `uniform` of a non-opaque type outside a block;
    /// - two qualifiers of a kind a declaration carries once (`in out`,
    ///   `smooth flat`, `centroid centroid`, `const in` on a global; a
    ///   parameter's `const in` is its pair), and `centroid` or `sample` on a
    ///   vertex shader input or a fragment shader output, or on anything but
    ///   a global input or output (`sample uniform`);
    /// - any qualifier but precision on a structure member (bindless
    ///   textures add images as members, with their memory and format
    ///   qualifiers: the `image-struct-members` row), and on an
    ///   interface block member a storage qualifier other than the block's or
    ///   (in a `uniform` or `buffer` block) an interpolation or auxiliary
    ///   storage qualifier;
    /// - on a function parameter, a qualifier other than `in`, `out`,
    ///   `inout`, `const`, precision, memory qualifiers and `precise`
    ///   (`uniform float x`, `flat vec4 c`, `layout(rgba8) image2D i`);
    /// - a structure as a fragment shader output, or as an interface between
    ///   stages before GLSL 1.50 and ESSL 3.00 (the `interface-structs` row
    ///   of `rules/language.toml`).
    ///
    /// ## Why is this bad?
    /// Each is a compile-time error: interpolation happens only between
    /// stages, precision applies to numbers and opaque types, `inout` and
    /// `const` describe parameters that are copied in and out or not written.
    ///
    /// ## Example
    /// ```glsl
    /// // file: shade.vert
    /// #version 130
    /// smooth in vec4 position;
    /// void main() { gl_Position = position; }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// // file: shade.vert
    /// #version 130
    /// in vec4 position;
    /// smooth out vec4 color;
    /// void main() { gl_Position = position; color = position; }
    /// ```
    ///
    /// ## References
    /// GLSL 1.30 §4.3 ("interpolation qualifiers ... may only precede the qualifiers
    /// in, centroid in, out, or centroid out") and §4.3.4-4.3.6; GLSL 4.60 §4.5
    /// "Interpolation Qualifiers", §4.7.2 (precision on int, float and opaque types
    /// only), §4.3.5 and §4.3.7 (uniforms outside a block under Vulkan, buffer
    /// variables outside a block), §4.10 "Order and Repetition of Qualification", §6.1.1 (parameter
    /// qualifiers), §4.1.8 ("Member declarations may contain precision qualifiers, but use of any
    /// other qualifier results in a compile-time error"), §4.3.9 (block members' qualifiers "must
    /// declare an input, output, or uniform member consistent with the interface qualifier of the
    /// block"), §4.4 (one `layout` before 4.20); GLSL 1.30 §9 grammar (`centroid` only with `in`,
    /// `out`, `varying`); ESSL 1.00 §4.5.2; ESSL 3.00 §4.3 and §4.5.
    pub static INVALID_QUALIFIER_USE = {
        code: "GL0241",
        name: "invalid-qualifier-use",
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
    let interface_structs = builtins().feature("interface-structs", &target);
    let any_order = builtins().feature("any-qualifier-order", &target);
    if !builtins().feature("multiple-layout-qualifiers", &target) {
        for &span in &placement.repeated_layouts {
            out.push(
                Diagnostic::new(
                    &INVALID_QUALIFIER_USE,
                    span,
                    "a second layout qualifier in one declaration",
                )
                .note(format!(
                    "before GLSL 4.20 and GLSL ES 3.10 a declaration has at most one `layout(…)` ({})",
                    crate::lint::names::spelled(context)
                ))
                .help("merge the two into one `layout(…)`, or enable `GL_ARB_shading_language_420pack`"),
            );
        }
    }
    // Extensions that add interpolation qualifiers to `varying` (EXT_gpu_shader4).
    let varying_interpolation = context.enabled_extensions.iter().any(|name| {
        crate::sema::tables::tables()
            .extension(name)
            .is_some_and(|row| {
                row.keywords
                    .iter()
                    .any(|k| k == "flat" || k == "noperspective")
            })
    });
    let is_struct = |kind: &TypeKind| match kind {
        TypeKind::Named(name) => context
            .resolution
            .is_some_and(|r| r.members.contains_key(name.as_str())),
        _ => false,
    };
    let text = |span: crate::syntax::Span| context.text_at(span).to_owned();
    let image_members = builtins().feature("image-struct-members", &target);
    for &(span, image_qualifier) in &placement.struct_member_qualifiers {
        if image_qualifier && image_members {
            continue;
        }
        let word = text(span);
        out.push(
            Diagnostic::new(
                &INVALID_QUALIFIER_USE,
                span,
                format!("`{word}` on a structure member"),
            )
            .note("a structure's members may carry a precision qualifier, and no other")
            .help(format!(
                "remove `{word}`; qualify the variables of the structure's type instead"
            )),
        );
    }
    for &(span, block, what) in &placement.block_member_qualifiers {
        let word = text(span);
        let Some(block_word) = block.map(Storage::keyword) else {
            continue;
        };
        let note = match what {
            MemberQualifier::Storage(storage) if Some(storage) != block => {
                format!("a member's storage is its block's: `{block_word}`, written again or left out")
            }
            MemberQualifier::Interpolation | MemberQualifier::Auxiliary
                if matches!(block, Some(Storage::Uniform) | Some(Storage::Buffer)) =>
            {
                "interpolation and auxiliary storage qualifiers apply to the members of input and output blocks".to_owned()
            }
            _ => continue,
        };
        out.push(
            Diagnostic::new(
                &INVALID_QUALIFIER_USE,
                span,
                format!("`{word}` on a member of a `{block_word}` block"),
            )
            .note(note)
            .help(format!("remove `{word}`")),
        );
    }
    for facts in &placement.qualified {
        if let Some((span, kind)) = facts.repeated {
            out.push(repeated(span, kind, text(span)));
        }
        // EXT_gpu_shader4's grammar puts `centroid` and the interpolation
        // qualifiers of a `varying` in either order.
        if let (Some((span, after)), false) = (facts.misordered, any_order || varying_interpolation)
        {
            let (word, before) = (text(span), text(after));
            out.push(
                Diagnostic::new(
                    &INVALID_QUALIFIER_USE,
                    span,
                    format!("`{word}` after `{before}`"),
                )
                .note(format!(
                    "before GLSL 4.20 and GLSL ES 3.10 qualifiers follow a strict order: invariant, interpolation or layout, auxiliary storage, storage, precision ({})",
                    crate::lint::names::spelled(context)
                ))
                .help(format!("write `{word}` before `{before}`, or enable `GL_ARB_shading_language_420pack`")),
            );
        }
        if let Some(span) = facts.auxiliary {
            let word = text(span);
            // Locals are `local-storage-qualifier`'s (GL0231).
            let place = match (facts.storage, context.stage) {
                _ if facts.local => None,
                // `patch` on a vertex input or a fragment output is the stage
                // rules' to judge.
                (Some(Storage::In), Some(Stage::Vertex)) if word != "patch" => {
                    Some("a vertex shader input".to_owned())
                }
                (Some(Storage::Out), Some(Stage::Fragment)) if word != "patch" => {
                    Some("a fragment shader output".to_owned())
                }
                (Some(Storage::In) | Some(Storage::Out) | Some(Storage::Varying), _) => None,
                (storage, _) => Some(match storage.map(Storage::keyword) {
                    Some(keyword) => format!("a `{keyword}` declaration"),
                    None => "a declaration without `in` or `out`".to_owned(),
                }),
            };
            if let Some(place) = place {
                out.push(
                    Diagnostic::new(&INVALID_QUALIFIER_USE, span, format!("`{word}` on {place}"))
                        .note("auxiliary storage qualifiers apply to the interfaces between stages")
                        .help(format!("remove `{word}`")),
                );
            }
        }
        if let Some(span) = facts.interpolation {
            let word = text(span);
            let problem = match facts.storage {
                _ if facts.local => Some("a local variable".to_owned()),
                Some(Storage::In) if context.stage == Some(Stage::Vertex) => {
                    Some("a vertex shader input".to_owned())
                }
                Some(Storage::Out) if context.stage == Some(Stage::Fragment) => {
                    Some("a fragment shader output".to_owned())
                }
                Some(Storage::In) | Some(Storage::Out) => None,
                Some(Storage::Varying) if varying_interpolation => None,
                storage => Some(match storage.map(Storage::keyword) {
                    Some(keyword) => format!("a `{keyword}` declaration"),
                    None => "a declaration without `in` or `out`".to_owned(),
                }),
            };
            if let Some(what) = problem {
                out.push(
                    Diagnostic::new(
                        &INVALID_QUALIFIER_USE,
                        span,
                        format!("`{word}` on {what}"),
                    )
                    .note("interpolation qualifiers apply to the outputs of one stage and the inputs of the next, declared with `in` or `out`")
                    .help(format!("remove `{word}`")),
                );
            }
        }
        if let Some(span) = facts.precision {
            let what = if facts.kind == TypeKind::Bool {
                Some("a boolean type")
            } else if facts.declares_struct || is_struct(&facts.kind) {
                Some("a structure")
            } else {
                None
            };
            if let Some(what) = what {
                let word = text(span);
                out.push(
                    Diagnostic::new(&INVALID_QUALIFIER_USE, span, format!("`{word}` on {what}"))
                        .note("precision qualifiers apply to integer, floating-point and opaque types only")
                        .help(format!("remove `{word}`; qualify the structure's members instead")),
                );
            }
        }
        if facts.storage == Some(Storage::Buffer) && !facts.local {
            out.push(
                Diagnostic::new(
                    &INVALID_QUALIFIER_USE,
                    facts.ty,
                    "a `buffer` variable outside a block",
                )
                .note("`buffer` declares shader storage blocks; buffer variables are their members")
                .help("declare it inside a `buffer` block: `buffer Data { … };`"),
            );
        }
        // A type name that is no structure of the shader (`texture2D`,
        // `subpassInput`, an extension's type) is not judged.
        let value_type = match &facts.kind {
            TypeKind::Bool | TypeKind::Other => true,
            TypeKind::Named(_) => is_struct(&facts.kind),
            TypeKind::Opaque => false,
        };
        if context.settings.vulkan
            && facts.storage == Some(Storage::Uniform)
            && !facts.local
            && value_type
        {
            out.push(
                Diagnostic::new(&INVALID_QUALIFIER_USE, facts.ty, "a `uniform` variable outside a block, when compiling for Vulkan")
                    .note("Vulkan has no default uniform block: only opaque types (samplers, images) may be uniforms outside a block")
                    .help("put it in a uniform block (`layout(set = 0, binding = 0) uniform Params { … };`) or a push constant block"),
            );
        }
        if facts.inout && !facts.local {
            out.push(
                Diagnostic::new(
                    &INVALID_QUALIFIER_USE,
                    facts.ty,
                    "`inout` on a global variable",
                )
                .note("`inout` qualifies function parameters only")
                .help("use `in` or `out`, or make it a parameter"),
            );
        }
        if !facts.local && is_struct(&facts.kind) {
            let fragment_output =
                facts.storage == Some(Storage::Out) && context.stage == Some(Stage::Fragment);
            let interface = matches!(facts.storage, Some(Storage::Varying))
                || (facts.storage == Some(Storage::Out) && context.stage != Some(Stage::Fragment))
                || (facts.storage == Some(Storage::In)
                    && !matches!(context.stage, Some(Stage::Vertex) | None));
            if fragment_output {
                out.push(
                    Diagnostic::new(&INVALID_QUALIFIER_USE, facts.ty, "a structure as a fragment shader output")
                        .note("fragment outputs are scalars, vectors and arrays of these; structures cannot be output")
                        .help("declare one output per member"),
                );
            } else if interface && !interface_structs {
                out.push(
                    Diagnostic::new(
                        &INVALID_QUALIFIER_USE,
                        facts.ty,
                        format!(
                            "a structure as a stage interface in {}",
                            crate::lint::names::spelled(context)
                        ),
                    )
                    .note("before GLSL 1.50 and GLSL ES 3.00, structures cannot be inputs or outputs between stages")
                    .help("pass each member as its own variable, or use a later version"),
                );
            }
        }
    }
    for &span in &placement.parameter_qualifiers {
        out.push(
            Diagnostic::new(
                &INVALID_QUALIFIER_USE,
                span,
                format!("`{}` on a function parameter", text(span)),
            )
            .note("a parameter takes only `in`, `out`, `inout`, `const`, precision and memory qualifiers (and `precise`)")
            .help("remove the qualifier; a parameter's value comes from the caller"),
        );
    }
    for &(span, kind) in &placement.repeated_parameter_qualifiers {
        out.push(repeated(span, kind, text(span)));
    }
    for &span in &placement.const_written_parameters {
        out.push(
            Diagnostic::new(
                &INVALID_QUALIFIER_USE,
                span,
                "`const` on an `out` or `inout` parameter",
            )
            .note("`const` parameters are read-only, and `out` or `inout` parameters are written")
            .help("remove `const`"),
        );
    }
}

fn repeated(span: crate::syntax::Span, kind: QualifierKind, word: String) -> Diagnostic {
    Diagnostic::new(
        &INVALID_QUALIFIER_USE,
        span,
        format!("a second {} qualifier, `{word}`", kind.name()),
    )
    .note(format!(
        "a declaration carries at most one {} qualifier (layout and memory qualifiers may repeat)",
        kind.name()
    ))
    .help(format!(
        "remove `{word}` or the other {} qualifier",
        kind.name()
    ))
}
