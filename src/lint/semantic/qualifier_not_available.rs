use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::lint::names;
use crate::sema::builtins::{builtins, Lookup};
use crate::sema::resolve::node_span;
use crate::syntax::ast;

declare_rule! {
    /// ## What it does
    /// Reports a storage or interpolation qualifier on a global declaration that
    /// the shader's version, profile or stage does not have: `in` and `out`
    /// before 1.30, `attribute` outside vertex shaders or in a 4.20+ core shader,
    /// `varying` in GLSL ES 3.00, `patch` outside tessellation, `shared` outside
    /// compute. Driven by `rules/qualifiers.toml`.
    ///
    /// ## Why is this bad?
    /// Each qualifier exists from a version on, in some stages; anywhere else the
    /// specification makes it a compile error (or a reserved word).
    ///
    /// ## Example
    /// ```glsl
    /// // file: example.vert
    /// #version 120
    /// in vec3 position;
    /// void main() { gl_Position = vec4(position, 1.0); }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// // file: example.vert
    /// #version 120
    /// attribute vec3 position;
    /// void main() { gl_Position = vec4(position, 1.0); }
    /// ```
    ///
    /// ## References
    /// GLSL 1.20 §4.3 (global qualifiers), GLSL 1.30 §4.3.4–4.3.7, GLSL 4.20 §4.3, ESSL 3.00 §3.8;
    /// each row of `rules/qualifiers.toml` cites its own.
    pub static QUALIFIER_NOT_AVAILABLE = {
        code: "GL0209",
        name: "qualifier-not-available",
        category: Semantic,
        stages: None,
        fix: None,
        check: check,
    }
}

fn qualifier_word(spec: &ast::TypeQualifierSpec) -> Option<&'static str> {
    use ast::StorageQualifierData as S;
    match &spec.content {
        ast::TypeQualifierSpecData::Storage(storage) => Some(match storage.content {
            S::Attribute => "attribute",
            S::Varying => "varying",
            S::In => "in",
            S::Out => "out",
            S::Centroid => "centroid",
            S::Patch => "patch",
            S::Sample => "sample",
            S::Buffer => "buffer",
            S::Shared => "shared",
            _ => return None,
        }),
        ast::TypeQualifierSpecData::Interpolation(interpolation) => {
            Some(match interpolation.content {
                ast::InterpolationQualifierData::Flat => "flat",
                ast::InterpolationQualifierData::Smooth => "smooth",
                ast::InterpolationQualifierData::NoPerspective => "noperspective",
            })
        }
        _ => None,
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
        let qualifier = match &declaration.content {
            ast::DeclarationData::InitDeclaratorList(list) => list.head.ty.qualifier.as_ref(),
            ast::DeclarationData::Block(block) => Some(&block.qualifier),
            ast::DeclarationData::TypeOnly(qualifier) => Some(qualifier),
            _ => None,
        };
        let Some(qualifier) = qualifier else { continue };
        for spec in &qualifier.qualifiers {
            let Some(word) = qualifier_word(spec) else {
                continue;
            };
            let Lookup::Unavailable(reasons) = builtins().qualifier(word, &target) else {
                continue;
            };
            // `layout(local_size_x = 8) in;` declares no variable: the stage
            // rule for the qualifier's variables does not apply to it.
            let only_stage = reasons
                .iter()
                .all(|r| matches!(r, crate::sema::builtins::Missing::WrongStage { .. }));
            if only_stage && matches!(declaration.content, ast::DeclarationData::TypeOnly(_)) {
                continue;
            }
            let rows = builtins().qualifiers.iter().filter(|q| q.name == word);
            let extensions = rows.flat_map(|q| q.presence.extensions.iter().cloned());
            out.push(names::not_available(
                &QUALIFIER_NOT_AVAILABLE,
                node_span(spec),
                word,
                &reasons,
                context,
                extensions,
            ));
        }
    }
}
