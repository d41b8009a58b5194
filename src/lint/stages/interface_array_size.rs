use super::default_layouts;
use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::sema::resolve::node_span;
use crate::syntax::{ast, Span, Stage};

declare_rule! {
    /// ## What it does
    /// Reports a per-vertex array whose explicit size contradicts the stage's
    /// layout: a geometry shader input sized differently from its input
    /// primitive (1 for `points`, 2 for `lines`, 3 for `triangles`, 4 for
    /// `lines_adjacency`, 6 for `triangles_adjacency`) or from another sized
    /// input, and a tessellation control output sized differently from
    /// `layout(vertices = N)`. Unsized arrays are fine: the layout sizes them.
    ///
    /// ## Why is this bad?
    /// The specification makes inconsistent sizes a compile-time error.
    ///
    /// ## Example
    /// ```glsl
    /// // file: example.geom
    /// #version 150
    /// layout(lines) in;
    /// layout(line_strip, max_vertices = 2) out;
    /// in vec3 colors[3];
    /// out vec3 color;
    /// void main() {
    ///     color = colors[0];
    ///     gl_Position = gl_in[0].gl_Position;
    ///     EmitVertex();
    /// }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// // file: example.geom
    /// #version 150
    /// layout(lines) in;
    /// layout(line_strip, max_vertices = 2) out;
    /// in vec3 colors[];
    /// out vec3 color;
    /// void main() {
    ///     color = colors[0];
    ///     gl_Position = gl_in[0].gl_Position;
    ///     EmitVertex();
    /// }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §4.4.1, Geometry Shader Inputs ("It is a compile-time error if a layout
    /// declaration's array size ... does not match all the explicit array sizes"); §4.4.2,
    /// Tessellation Control Outputs ("does not match the array size specified in any output
    /// variable declaration in the same shader").
    pub static INTERFACE_ARRAY_SIZE = {
        code: "GL0508",
        name: "interface-array-size",
        category: Semantic,
        stages: Some(&[Stage::Geometry, Stage::TessControl]),
        fix: None,
        check: check,
    }
}

/// Sized, non-`patch` global arrays with the given storage: (name, size, span of the size).
fn sized_arrays(
    unit: &ast::TranslationUnit,
    renames: &crate::syntax::keywords::Renames,
    wanted: ast::StorageQualifierData,
) -> Vec<(String, i64, Span)> {
    let mut out = Vec::new();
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
        let storages: Vec<&ast::StorageQualifierData> = qualifier
            .qualifiers
            .iter()
            .filter_map(|q| match &q.content {
                ast::TypeQualifierSpecData::Storage(s) => Some(&s.content),
                _ => None,
            })
            .collect();
        if !storages.contains(&&wanted) || storages.contains(&&ast::StorageQualifierData::Patch) {
            continue;
        }
        let declarators =
            std::iter::once((list.head.name.as_ref(), list.head.array_specifier.as_ref())).chain(
                list.tail
                    .iter()
                    .map(|t| (Some(&t.ident.ident), t.ident.array_spec.as_ref())),
            );
        for (name, array) in declarators {
            let (Some(name), Some(array)) = (name, array) else {
                continue;
            };
            if let Some(ast::ArraySpecifierDimensionData::ExplicitlySized(size)) =
                array.dimensions.first().map(|d| &d.content)
            {
                if let ast::ExprData::IntConst(n) = size.content {
                    out.push((
                        renames.original(&name.0).to_owned(),
                        i64::from(n),
                        node_span(size),
                    ));
                }
            }
        }
    }
    out
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let (Some(unit), Some(stage)) = (&context.parse.unit, context.stage) else {
        return;
    };
    let renames = &context.parse.renames;
    let layouts = default_layouts(unit);
    let (arrays, expected) = match stage {
        Stage::Geometry => {
            let primitive = layouts.iter().filter(|l| l.storage == "in").find_map(|l| {
                let n = i64::from(crate::sema::emits::primitive_vertices(&l.id)?);
                Some((n, format!("the input primitive `{}`", l.id), l.span))
            });
            (
                sized_arrays(unit, renames, ast::StorageQualifierData::In),
                primitive,
            )
        }
        Stage::TessControl => {
            let vertices = layouts
                .iter()
                .find(|l| l.id == "vertices")
                .and_then(|l| l.value.map(|v| (v, format!("`vertices = {v}`"), l.span)));
            (
                sized_arrays(unit, renames, ast::StorageQualifierData::Out),
                vertices,
            )
        }
        _ => return,
    };
    // Without a layout, the first sized array sets the size the others must match.
    let reference = expected.or_else(|| {
        arrays
            .first()
            .map(|(name, n, span)| (*n, format!("`{name}[{n}]`"), *span))
    });
    let Some((size, what, at)) = reference else {
        return;
    };
    for (name, n, span) in &arrays {
        if *n != size {
            out.push(
                Diagnostic::new(
                    &INTERFACE_ARRAY_SIZE,
                    *span,
                    format!("`{name}` has {n} elements, but {what} means {size}"),
                )
                .label(at, "the size comes from here")
                .help(format!(
                    "declare `{name}` unsized (`{name}[]`) so that the layout sizes it"
                )),
            );
        }
    }
}
