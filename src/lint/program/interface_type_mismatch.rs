use crate::declare_rule;
use crate::lint::diagnostic::Diagnostic;
use crate::lint::program::{per_vertex, producer_of, same_type, ProgramContext};

declare_rule! {
    /// ## What it does
    /// Reports an input whose type differs from the output of the previous
    /// stage it matches, after removing the extra per-vertex array level of
    /// tessellation and geometry interfaces. Struct types match when they
    /// have the same name and the same members (names and types, in order).
    /// Also reports a `patch` output read as a per-vertex input, or the
    /// reverse.
    ///
    /// ## Why is this bad?
    /// Matched outputs and inputs must have the same type (the arrayed stages
    /// add exactly one array level); anything else is a link error.
    ///
    /// ## Example
    /// ```glsl
    /// // file: example.vert
    /// #version 330 core
    /// out vec3 uv;
    /// void main() { uv = vec3(0.0); gl_Position = vec4(0.0); }
    /// // file: example.frag
    /// #version 330 core
    /// in vec2 uv;
    /// out vec4 color;
    /// void main() { color = vec4(uv, 0.0, 1.0); }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// // file: example.vert
    /// #version 330 core
    /// out vec2 uv;
    /// void main() { uv = vec2(0.0); gl_Position = vec4(0.0); }
    /// // file: example.frag
    /// #version 330 core
    /// in vec2 uv;
    /// out vec4 color;
    /// void main() { color = vec4(uv, 0.0, 1.0); }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §4.3.4 "Input Variables" (outputs and inputs "of the same
    /// name must match in type and qualification"; per-vertex-arrayed
    /// interfaces have one more array dimension).
    pub static INTERFACE_TYPE_MISMATCH = {
        code: "GL0706",
        name: "interface-type-mismatch",
        category: Link,
        fix: None,
        program_check: check,
    }
}

fn check(context: &ProgramContext<'_>, out: &mut Vec<Diagnostic>) {
    for (producer, consumer) in context.pairs() {
        let outputs = context.interface(producer, true);
        for input in context.interface(consumer, false) {
            let Some(output) = producer_of(&outputs, &input) else {
                continue;
            };
            // Blocks match member by member (GLSL 4.60 §4.3.9).
            if let (Some(block), true) =
                (input.name.strip_prefix("block "), output.name == input.name)
            {
                let members = |v: &crate::lint::program::InterfaceVariable<'_>| {
                    v.shader
                        .resolution
                        .members
                        .get(block)
                        .cloned()
                        .unwrap_or_default()
                };
                let (ours, theirs) = (members(&input), members(output));
                let known = ours.iter().chain(&theirs).all(|(_, ty)| ty.is_known());
                if known && !ours.is_empty() && !theirs.is_empty() && ours != theirs {
                    let show = |m: &[(String, crate::sema::types::Ty)]| {
                        m.iter()
                            .map(|(n, ty)| format!("{ty} {n}"))
                            .collect::<Vec<_>>()
                            .join("; ")
                    };
                    out.push(
                        Diagnostic::new(
                            &INTERFACE_TYPE_MISMATCH,
                            input.span,
                            format!("the block `{block}` has other members than the {} output", producer.name()),
                        )
                        .label(output.span, format!("the {} output is declared here", producer.name()))
                        .note(format!("here: `{{ {} }}`", show(&ours)))
                        .note(format!("in the {} stage: `{{ {} }}`", producer.name(), show(&theirs)))
                        .help("declare the block with the same members, in the same order, in both stages"),
                    );
                    continue;
                }
                let a = per_vertex(&output.ty, producer, true, output.patch);
                let b = per_vertex(&input.ty, consumer, false, input.patch);
                let size = |ty: &crate::sema::types::Ty| match ty {
                    crate::sema::types::Ty::Array(_, Some(n)) => Some(Some(*n)),
                    crate::sema::types::Ty::Array(_, None) => Some(None),
                    _ => None,
                };
                let (sa, sb) = (size(&a), size(&b));
                let known = !matches!((sa, sb), (Some(None), _) | (_, Some(None)));
                if known && sa != sb {
                    let show = |s: Option<Option<u32>>| match s {
                        Some(Some(n)) => format!("an array of {n}"),
                        _ => "not an array".to_owned(),
                    };
                    out.push(
                        Diagnostic::new(
                            &INTERFACE_TYPE_MISMATCH,
                            input.span,
                            format!(
                                "the block `{block}` is {} here but {} in the {} stage",
                                show(sb),
                                show(sa),
                                producer.name()
                            ),
                        )
                        .label(output.span, format!("the {} output is declared here", producer.name()))
                        .note("a matched block declared as an array must have the same size on both sides (beyond the per-vertex level)")
                        .help("declare the block with the same array size in both stages"),
                    );
                }
                continue;
            }
            if output.patch != input.patch {
                let kind = |patch: bool| if patch { "a `patch`" } else { "a per-vertex" };
                out.push(
                    Diagnostic::new(
                        &INTERFACE_TYPE_MISMATCH,
                        input.span,
                        format!(
                            "`{}` is {} output but {} input",
                            input.name,
                            kind(output.patch),
                            kind(input.patch)
                        ),
                    )
                    .label(
                        output.span,
                        format!("the {} output is declared here", producer.name()),
                    )
                    .note("matched outputs and inputs must have the same qualification, `patch` included")
                    .help("qualify both `patch`, or neither"),
                );
                continue;
            }
            let a = per_vertex(&output.ty, producer, true, output.patch);
            let b = per_vertex(&input.ty, consumer, false, input.patch);
            if same_type(output.shader, &a, input.shader, &b) == Some(false) {
                let mut diagnostic = Diagnostic::new(
                    &INTERFACE_TYPE_MISMATCH,
                    input.span,
                    format!("`{}` is a `{a}` output but a `{b}` input", input.name),
                )
                .label(
                    output.span,
                    format!("the {} output is declared here", producer.name()),
                );
                if a == b {
                    diagnostic = diagnostic.note(format!(
                        "the struct `{a}` is defined with other members in the {} stage",
                        producer.name()
                    ));
                }
                out.push(diagnostic.help("declare both with the same type"));
            }
        }
    }
}
