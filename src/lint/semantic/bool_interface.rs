use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::sema::resolve::node_span;
use crate::syntax::ast;

declare_rule! {
    /// ## What it does
    /// Reports a stage input or output (`in`, `out`, `attribute`, `varying`) of a
    /// boolean type: `bool`, `bvec2`, `bvec3` or `bvec4`.
    ///
    /// ## Why is this bad?
    /// Values that cross stages are interpolated or passed as numbers; the
    /// specification makes boolean inputs and outputs a compile error.
    ///
    /// ## Example
    /// ```glsl
    /// #version 330 core
    /// flat in bool lit;
    /// out vec4 color;
    /// void main() { color = lit ? vec4(1.0) : vec4(0.0); }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 330 core
    /// flat in int lit;
    /// out vec4 color;
    /// void main() { color = lit != 0 ? vec4(1.0) : vec4(0.0); }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §4.3.4 "Input Variables" and §4.3.6 "Output Variables" (no boolean type);
    /// GLSL 1.30 §4.3.4, §4.3.6.
    pub static BOOL_INTERFACE = {
        code: "GL0206",
        name: "bool-interface",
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
    for external in &unit.0 {
        let ast::ExternalDeclarationData::Declaration(declaration) = &external.content else {
            continue;
        };
        let ast::DeclarationData::InitDeclaratorList(list) = &declaration.content else {
            continue;
        };
        let ty = &list.head.ty;
        let Some(qualifier) = &ty.qualifier else {
            continue;
        };
        let direction = qualifier.qualifiers.iter().find_map(|q| match &q.content {
            ast::TypeQualifierSpecData::Storage(storage) => match storage.content {
                ast::StorageQualifierData::In => Some("input"),
                ast::StorageQualifierData::Out => Some("output"),
                ast::StorageQualifierData::Attribute => Some("attribute"),
                ast::StorageQualifierData::Varying => Some("varying"),
                _ => None,
            },
            _ => None,
        });
        let Some(direction) = direction else { continue };
        let boolean = matches!(
            ty.ty.ty.content,
            ast::TypeSpecifierNonArrayData::Bool
                | ast::TypeSpecifierNonArrayData::BVec2
                | ast::TypeSpecifierNonArrayData::BVec3
                | ast::TypeSpecifierNonArrayData::BVec4
        );
        if boolean {
            let type_name = match ty.ty.ty.content {
                ast::TypeSpecifierNonArrayData::BVec2 => "bvec2",
                ast::TypeSpecifierNonArrayData::BVec3 => "bvec3",
                ast::TypeSpecifierNonArrayData::BVec4 => "bvec4",
                _ => "bool",
            };
            out.push(
                Diagnostic::new(
                    &BOOL_INTERFACE,
                    node_span(&ty.ty),
                    format!("a stage {direction} cannot be `{type_name}`"),
                )
                .note("inputs and outputs between stages cannot have a boolean type")
                .help("use `int` (or `ivec`) with `flat`, and compare with `!= 0`"),
            );
        }
    }
}
