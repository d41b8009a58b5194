use super::order::{self, before};
use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::syntax::{ast, Span, Stage};

declare_rule! {
    /// ## What it does
    /// Reports a use of something whose value a later `layout` declaration
    /// fixes:
    /// - `gl_WorkGroupSize` in a compute shader before
    ///   `layout(local_size_x = ...) in;` (or with none at all);
    /// - `gl_in.length()`, or the `length()` of an unsized geometry input
    ///   array, before the input primitive (`layout(triangles) in;`);
    /// - `gl_out.length()`, or the `length()` of an unsized tessellation
    ///   control output array, before `layout(vertices = N) out;`.
    ///
    /// ## Why is this bad?
    /// The value does not exist yet at that point of the shader; the
    /// specification makes each of these a compile error.
    ///
    /// ## Example
    /// ```glsl
    /// // file: example.comp
    /// #version 430 core
    /// shared float tile[gl_WorkGroupSize.x];
    /// layout(local_size_x = 64) in;
    /// void main() { tile[gl_LocalInvocationID.x] = 0.0; }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// // file: example.comp
    /// #version 430 core
    /// layout(local_size_x = 64) in;
    /// shared float tile[gl_WorkGroupSize.x];
    /// void main() { tile[gl_LocalInvocationID.x] = 0.0; }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §7.1.6 (gl_WorkGroupSize: "a compile-time error to use gl_WorkGroupSize ...
    /// before that shader has declared a fixed workgroup size"); §4.4.1, Geometry Shader Inputs ("a
    /// layout must be declared before any use of the method length()"); §4.4.2,
    /// Tessellation Control Outputs.
    pub static USED_BEFORE_LAYOUT = {
        code: "GL0226",
        name: "used-before-layout",
        category: Semantic,
        stages: None,
        fix: None,
        check: check,
    }
}

/// The first standalone `layout(...) <storage>;` whose identifier `wanted` accepts.
fn first_layout(
    unit: &ast::TranslationUnit,
    storage: &str,
    wanted: impl Fn(&str) -> bool,
) -> Option<Span> {
    crate::lint::stages::default_layouts(unit)
        .into_iter()
        .find(|l| l.storage == storage && wanted(&l.id))
        .map(|l| l.span)
}

/// Global `in` (or `out`) arrays declared without a size.
fn unsized_arrays(
    unit: &ast::TranslationUnit,
    storage: ast::StorageQualifierData,
    renames: &crate::syntax::keywords::Renames,
) -> Vec<String> {
    let mut names = Vec::new();
    for external in &unit.0 {
        let ast::ExternalDeclarationData::Declaration(declaration) = &external.content else {
            continue;
        };
        let ast::DeclarationData::InitDeclaratorList(list) = &declaration.content else {
            continue;
        };
        let Some(qualifier) = &list.head.ty.qualifier else {
            continue;
        };
        let has_storage = qualifier.qualifiers.iter().any(|q| {
            matches!(&q.content, ast::TypeQualifierSpecData::Storage(s) if s.content == storage)
        });
        let no_size = list.head.array_specifier.as_ref().is_some_and(|a| {
            matches!(
                a.dimensions.first().map(|d| &d.content),
                Some(ast::ArraySpecifierDimensionData::Unsized)
            )
        });
        if let (true, true, Some(name)) = (has_storage, no_size, &list.head.name) {
            names.push(renames.original(&name.0).to_owned());
        }
    }
    names
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let (Some(unit), Some(stage)) = (&context.parse.unit, context.stage) else {
        return;
    };
    let renames = &context.parse.renames;
    let uses = order::uses(unit, renames);
    let report = |out: &mut Vec<Diagnostic>,
                  span: Span,
                  message: String,
                  layout: Option<Span>,
                  missing: &str| {
        let mut diagnostic = Diagnostic::new(&USED_BEFORE_LAYOUT, span, message);
        match layout {
            Some(at) => {
                diagnostic = diagnostic.label(at, "the layout that fixes it comes only here")
            }
            None => diagnostic = diagnostic.note(format!("the shader never declares `{missing}`")),
        }
        out.push(diagnostic.help(format!("declare `{missing}` before this use")));
    };
    match stage {
        Stage::Compute => {
            let words = [
                "local_size_x",
                "local_size_y",
                "local_size_z",
                "local_size_x_id",
                "local_size_y_id",
                "local_size_z_id",
            ];
            let layout = first_layout(unit, "in", |id| words.contains(&id));
            if let Some(first) = uses
                .iter()
                .find(|u| u.name == "gl_WorkGroupSize" && layout.is_none_or(|l| before(u.span, l)))
            {
                report(
                    out,
                    first.span,
                    "`gl_WorkGroupSize` is used before the workgroup size is declared".into(),
                    layout,
                    "layout(local_size_x = ...) in;",
                );
            }
        }
        Stage::Geometry => {
            let layout = first_layout(unit, "in", |id| {
                crate::sema::emits::primitive_vertices(id).is_some()
            });
            let mut arrays = unsized_arrays(unit, ast::StorageQualifierData::In, renames);
            arrays.push("gl_in".into());
            for u in uses.iter().filter(|u| u.length && arrays.contains(&u.name)) {
                if layout.is_none_or(|l| before(u.span, l)) {
                    report(
                        out,
                        u.span,
                        format!(
                            "`{}.length()` is used before the input primitive is declared",
                            u.name
                        ),
                        layout,
                        "layout(<input primitive>) in;",
                    );
                }
            }
        }
        Stage::TessControl => {
            let layout = first_layout(unit, "out", |id| id == "vertices");
            let mut arrays = unsized_arrays(unit, ast::StorageQualifierData::Out, renames);
            arrays.push("gl_out".into());
            for u in uses.iter().filter(|u| u.length && arrays.contains(&u.name)) {
                if layout.is_none_or(|l| before(u.span, l)) {
                    report(
                        out,
                        u.span,
                        format!(
                            "`{}.length()` is used before the output patch size is declared",
                            u.name
                        ),
                        layout,
                        "layout(vertices = N) out;",
                    );
                }
            }
        }
        _ => {}
    }
}
