use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::lint::names;
use crate::sema::builtins::builtins;
use crate::sema::resolve::node_span;
use crate::syntax::{ast, Stage};

declare_rule! {
    /// ## What it does
    /// Reports an interface block that the shader's version or stage does not
    /// have: `uniform` blocks before GLSL 1.40 (ES 3.00), `buffer` blocks
    /// before 4.30 (ES 3.10), `in` and `out` blocks before 1.50 (ES 3.20, or
    /// GL_EXT_shader_io_blocks), and, in every version, an input block in a
    /// vertex shader or an output block in a fragment shader. The versions
    /// are in `rules/language.toml`.
    ///
    /// ## Why is this bad?
    /// The specification makes each of these a compile error.
    ///
    /// ## Example
    /// ```glsl
    /// // file: example.frag
    /// #version 300 es
    /// precision mediump float;
    /// in Surface { vec4 tint; } surface;
    /// out vec4 color;
    /// void main() { color = surface.tint; }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// // file: example.frag
    /// #version 300 es
    /// precision mediump float;
    /// in vec4 surface_tint;
    /// out vec4 color;
    /// void main() { color = surface_tint; }
    /// ```
    ///
    /// ## References
    /// GLSL 1.40 §4.3.5.1 "Uniform Blocks"; GLSL 1.50 §4.3.7 "Interface Blocks" ("It is
    /// illegal to have an input block in a vertex shader or an output block in a fragment
    /// shader"); GLSL 4.30 §4.3.9; ESSL 3.00 §4.3.7, ESSL 3.10 §4.3.9, ESSL 3.20 §4.3.9.
    pub static BLOCK_NOT_AVAILABLE = {
        code: "GL0229",
        name: "block-not-available",
        category: Semantic,
        stages: None,
        fix: None,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let Some(unit) = &context.parse.unit else {
        return;
    };
    let target = names::target(context, &context.enabled_extensions);
    for external in &unit.0 {
        let ast::ExternalDeclarationData::Declaration(declaration) = &external.content else {
            continue;
        };
        let ast::DeclarationData::Block(block) = &declaration.content else {
            continue;
        };
        let storage = block
            .qualifier
            .qualifiers
            .iter()
            .find_map(|q| match &q.content {
                ast::TypeQualifierSpecData::Storage(s) => match s.content {
                    ast::StorageQualifierData::Uniform => Some(("uniform", "uniform-blocks")),
                    ast::StorageQualifierData::Buffer => Some(("buffer", "buffer-blocks")),
                    ast::StorageQualifierData::In => Some(("in", "in-out-blocks")),
                    ast::StorageQualifierData::Out => Some(("out", "in-out-blocks")),
                    _ => None,
                },
                _ => None,
            });
        let Some((word, feature)) = storage else {
            continue;
        };
        let name = context.parse.renames.original(&block.name.0).to_owned();
        let span = node_span(&block.name);
        let wrong_end = matches!(
            (context.stage, word),
            (Some(Stage::Vertex), "in") | (Some(Stage::Fragment), "out")
        );
        if wrong_end {
            let what = if word == "in" {
                "a vertex shader has no input blocks"
            } else {
                "a fragment shader has no output blocks"
            };
            out.push(
                Diagnostic::new(
                    &BLOCK_NOT_AVAILABLE,
                    span,
                    format!("`{word}` block `{name}` is not allowed here"),
                )
                .note(format!("{what} (GLSL 1.50 §4.3.7)"))
                .help(format!(
                    "declare the members as separate `{word}` variables"
                )),
            );
            continue;
        }
        let (reasons, extensions) = builtins().feature_missing(feature, &target);
        if reasons.is_empty()
            || names::uncatalogued_extension(&context.enabled_extensions).is_some()
        {
            continue;
        }
        let diagnostic = Diagnostic::new(
            &BLOCK_NOT_AVAILABLE,
            span,
            format!(
                "`{word}` blocks are not available in {}",
                names::spelled(context)
            ),
        );
        let mut diagnostic =
            names::explain_missing(diagnostic, "BLOCKS", &reasons, context, &extensions);
        for note in &mut diagnostic.notes {
            *note = note
                .replace("`BLOCKS` exists", &format!("`{word}` blocks exist"))
                .replace("`BLOCKS`", &format!("`{word}` blocks"));
        }
        out.push(diagnostic);
    }
}
