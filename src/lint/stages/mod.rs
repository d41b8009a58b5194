//! Rules about one stage's own declarations: the standalone layouts that
//! tessellation, geometry and compute shaders need, `barrier()` placement,
//! and what the declared primitive implies.

pub mod barrier_placement;
pub mod beyond_minimum_limit;
pub mod conflicting_stage_layout;
pub mod early_tests_frag_depth;
pub mod emit_count;
pub mod frag_depth_some_paths;
pub mod interface_array_size;
pub mod missing_stage_layout;
pub mod output_after_emit;
pub mod position_not_written;
pub mod tcs_output_index;
pub mod tess_coord_z;
pub mod tess_level_every_invocation;

use crate::sema::consteval;
use crate::sema::resolve::node_span;
use crate::syntax::keywords::Renames;
use crate::syntax::{ast, Span};

/// One identifier of a standalone `layout(...) in;` / `layout(...) out;`.
pub struct DefaultLayout {
    /// `in` or `out`.
    pub storage: &'static str,
    /// Lower case.
    pub id: String,
    pub value: Option<i64>,
    /// The value's expression, when it is not a literal: its folded value is
    /// in `LintContext::folded`.
    pub expression: Option<crate::sema::ids::NodeId>,
    pub span: Span,
    /// Which default-layout declaration it belongs to (in file order).
    pub declaration: usize,
}

pub fn default_layouts(unit: &ast::TranslationUnit) -> Vec<DefaultLayout> {
    let mut out = Vec::new();
    for (index, external) in unit.0.iter().enumerate() {
        let ast::ExternalDeclarationData::Declaration(declaration) = &external.content else {
            continue;
        };
        let ast::DeclarationData::TypeOnly(qualifier) = &declaration.content else {
            continue;
        };
        let storage = qualifier.qualifiers.iter().find_map(|q| match &q.content {
            ast::TypeQualifierSpecData::Storage(s) => match s.content {
                ast::StorageQualifierData::In => Some("in"),
                ast::StorageQualifierData::Out => Some("out"),
                _ => None,
            },
            _ => None,
        });
        let Some(storage) = storage else { continue };
        for spec in &qualifier.qualifiers {
            let ast::TypeQualifierSpecData::Layout(layout) = &spec.content else {
                continue;
            };
            for id in &layout.ids {
                if let ast::LayoutQualifierSpecData::Identifier(name, value) = &id.content {
                    out.push(DefaultLayout {
                        storage,
                        id: name.0.to_ascii_lowercase(),
                        value: value.as_deref().and_then(consteval::literal_integer),
                        expression: value.as_deref().map(crate::sema::ids::NodeId::of),
                        span: node_span(name),
                        declaration: index,
                    });
                }
            }
        }
    }
    out
}

/// Whether the shader defines `main` (a complete stage, not a library file).
pub fn defines_main(unit: &ast::TranslationUnit, renames: &Renames) -> bool {
    unit.0.iter().any(|e| match &e.content {
        ast::ExternalDeclarationData::FunctionDefinition(f) => {
            renames.original(&f.prototype.name.0) == "main"
        }
        _ => false,
    })
}

/// (storage, words, what, example, one_of) per stage: the standalone layouts a
/// stage needs. `one_of` groups are alternatives (one primitive); the others are
/// settings, each with one value.
pub type Need = (
    &'static str,
    &'static [&'static str],
    &'static str,
    &'static str,
    bool,
);

pub fn needs(stage: crate::syntax::Stage) -> &'static [Need] {
    use crate::syntax::Stage;
    match stage {
        Stage::TessControl => &[(
            "out",
            &["vertices"],
            "output patch size",
            "layout(vertices = 3) out;",
            false,
        )],
        Stage::TessEvaluation => &[(
            "in",
            &["triangles", "quads", "isolines"],
            "primitive mode",
            "layout(triangles) in;",
            true,
        )],
        Stage::Geometry => &[
            (
                "in",
                &[
                    "points",
                    "lines",
                    "lines_adjacency",
                    "triangles",
                    "triangles_adjacency",
                ],
                "input primitive",
                "layout(triangles) in;",
                true,
            ),
            (
                "out",
                &["points", "line_strip", "triangle_strip"],
                "output primitive",
                "layout(triangle_strip, max_vertices = 3) out;",
                true,
            ),
            (
                "out",
                &["max_vertices"],
                "`max_vertices`",
                "layout(triangle_strip, max_vertices = 3) out;",
                false,
            ),
        ],
        Stage::Compute => &[(
            "in",
            &[
                "local_size_x",
                "local_size_y",
                "local_size_z",
                "local_size_x_id",
                "local_size_y_id",
                "local_size_z_id",
                // GL_ARB_compute_variable_group_size: a size given at dispatch.
                "local_size_variable",
            ],
            "workgroup size",
            "layout(local_size_x = 64) in;",
            false,
        )],
        _ => &[],
    }
}
