use glsl_lang::visitor::{Host, Visit, Visitor};

use super::default_layouts;
use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::sema::resolve::node_span;
use crate::syntax::keywords::Renames;
use crate::syntax::{ast, Span, Stage};

declare_rule! {
    /// ## What it does
    /// Reports a read of `gl_TessCoord.z` (or `.b`, `.p`, or a swizzle with
    /// it) in a tessellation evaluation shader whose primitive mode is `quads`
    /// or `isolines`.
    ///
    /// ## Why is this bad?
    /// Only triangles use three barycentric coordinates; for quads and
    /// isolines the third component is always zero, so code that reads it is
    /// almost surely written for the wrong primitive.
    ///
    /// ## Example
    /// ```glsl
    /// // file: example.tese
    /// #version 400 core
    /// layout(quads) in;
    /// void main() {
    ///     gl_Position = vec4(gl_TessCoord.xyz, 1.0);
    /// }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// // file: example.tese
    /// #version 400 core
    /// layout(quads) in;
    /// void main() {
    ///     gl_Position = vec4(gl_TessCoord.xy, 0.0, 1.0);
    /// }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §7.1.3 (gl_TessCoord); the OpenGL 4.6 specification,
    /// tessellation primitive generation (quads and isolines generate (u, v, 0)).
    pub static TESS_COORD_Z = {
        code: "GL0504",
        name: "tess-coord-z",
        category: Correctness,
        stages: Some(&[Stage::TessEvaluation]),
        fix: None,
        check: check,
    }
}

struct Finder<'a> {
    renames: &'a Renames,
    found: Vec<Span>,
}

impl Visitor for Finder<'_> {
    fn visit_expr(&mut self, expr: &ast::Expr) -> Visit {
        if let ast::ExprData::Dot(base, field) = &expr.content {
            if let ast::ExprData::Variable(name) = &base.content {
                let swizzle = self.renames.original(&field.0);
                if self.renames.original(&name.0) == "gl_TessCoord"
                    && swizzle.contains(['z', 'b', 'p'])
                {
                    self.found.push(node_span(field));
                }
            }
        }
        Visit::Children
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let Some(unit) = &context.parse.unit else {
        return;
    };
    let Some(mode) = default_layouts(unit)
        .into_iter()
        .find(|l| l.storage == "in" && matches!(l.id.as_str(), "quads" | "isolines" | "triangles"))
    else {
        return;
    };
    if mode.id == "triangles" {
        return;
    }
    let mut finder = Finder {
        renames: &context.parse.renames,
        found: Vec::new(),
    };
    unit.visit(&mut finder);
    for span in finder.found {
        out.push(
            Diagnostic::new(
                &TESS_COORD_Z,
                span,
                format!("`gl_TessCoord.z` is always 0 with `{}`", mode.id),
            )
            .label(mode.span, "the primitive mode is declared here")
            .note("only `triangles` uses three barycentric coordinates")
            .help("use `gl_TessCoord.xy`"),
        );
    }
}
