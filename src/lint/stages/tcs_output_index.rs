use glsl_lang::visitor::{Host, Visit, Visitor};

use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::sema::qualifiers::Storage;
use crate::sema::resolve::{node_span, Resolution};
use crate::syntax::keywords::Renames;
use crate::syntax::{ast, Span, Stage};

declare_rule! {
    /// ## What it does
    /// Reports a write, in a tessellation control shader, to a per-vertex
    /// output (`gl_out[i]`, or a non-`patch` `out` array) at an index that is
    /// not `gl_InvocationID`. An alias made with `#define` is the same
    /// identifier once preprocessed, and is accepted.
    ///
    /// ## Why is this bad?
    /// Each invocation owns one output vertex; writing another invocation's
    /// vertex races with it. The specification makes it a compile-time or
    /// link-time error.
    ///
    /// ## Example
    /// ```glsl
    /// // file: example.tesc
    /// #version 400 core
    /// layout(vertices = 3) out;
    /// void main() {
    ///     gl_out[0].gl_Position = gl_in[0].gl_Position;
    ///     gl_TessLevelOuter[0] = 1.0;
    /// }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// // file: example.tesc
    /// #version 400 core
    /// layout(vertices = 3) out;
    /// void main() {
    ///     gl_out[gl_InvocationID].gl_Position = gl_in[gl_InvocationID].gl_Position;
    ///     gl_TessLevelOuter[0] = 1.0;
    /// }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §4.3.6 "Output Variables" ("If a per-vertex output variable is used as an
    /// l-value, it is a compile-time or link-time error if the expression indicating the
    /// vertex index is not the identifier gl_InvocationID").
    pub static TCS_OUTPUT_INDEX = {
        code: "GL0507",
        name: "tcs-output-index",
        category: Semantic,
        stages: Some(&[Stage::TessControl]),
        fix: None,
        check: check,
    }
}

struct Finder<'a> {
    renames: &'a Renames,
    resolution: &'a Resolution,
    found: Vec<(Span, String)>,
}

impl Finder<'_> {
    fn per_vertex(&self, name: &ast::Identifier) -> Option<String> {
        let shown = self.renames.original(&name.0).to_owned();
        if shown == "gl_out" {
            return Some(shown);
        }
        let index = self.resolution.symbol_used(name)?;
        let symbol = &self.resolution.symbols[index];
        let output =
            symbol.depth == 0 && self.resolution.storage.get(&index) == Some(&Storage::Out);
        let arrayed = matches!(symbol.ty, crate::sema::types::Ty::Array(..));
        // `patch out` arrays are shared by the patch, not per vertex.
        (output && arrayed && !self.resolution.patch.contains(&index)).then_some(shown)
    }

    fn write(&mut self, target: &ast::Expr) {
        let mut expr = target;
        loop {
            match &expr.content {
                ast::ExprData::Dot(base, _) => expr = base,
                ast::ExprData::Bracket(base, index) => {
                    if let ast::ExprData::Variable(name) = &base.content {
                        if let Some(shown) = self.per_vertex(name) {
                            let is_invocation = matches!(&index.content,
                                ast::ExprData::Variable(i) if self.renames.original(&i.0) == "gl_InvocationID");
                            if !is_invocation {
                                self.found.push((node_span(index), shown));
                            }
                        }
                        return;
                    }
                    expr = base;
                }
                _ => return,
            }
        }
    }
}

impl Visitor for Finder<'_> {
    fn visit_expr(&mut self, expr: &ast::Expr) -> Visit {
        match &expr.content {
            ast::ExprData::Assignment(target, _, _) => self.write(target),
            ast::ExprData::Unary(op, target)
                if matches!(op.content, ast::UnaryOpData::Inc | ast::UnaryOpData::Dec) =>
            {
                self.write(target)
            }
            ast::ExprData::PostInc(target) | ast::ExprData::PostDec(target) => self.write(target),
            _ => {}
        }
        Visit::Children
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let (Some(unit), Some(resolution)) = (&context.parse.unit, context.resolution) else {
        return;
    };
    let mut finder = Finder {
        renames: &context.parse.renames,
        resolution,
        found: Vec::new(),
    };
    unit.visit(&mut finder);
    for (span, name) in finder.found {
        out.push(
            Diagnostic::new(&TCS_OUTPUT_INDEX, span, format!("`{name}` is written at an index that is not `gl_InvocationID`"))
                .note("an invocation may write only its own output vertex")
                .help("index per-vertex outputs with `gl_InvocationID`; share data through `patch out` variables instead"),
        );
    }
}
