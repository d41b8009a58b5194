use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use glsl_lang::visitor::{Host, Visit, Visitor};

use crate::syntax::ast;
use crate::syntax::Stage;

declare_rule! {
    /// ## What it does
    /// Reports a `discard` statement in a shader that is not a fragment shader.
    ///
    /// ## Why is this bad?
    /// `discard` exists only in fragment shaders; anywhere else the specification
    /// makes it a compile error.
    ///
    /// ## Example
    /// ```glsl
    /// // file: example.vert
    /// #version 330 core
    /// in vec4 position;
    /// void main() {
    ///     if (position.w == 0.0) discard;
    ///     gl_Position = position;
    /// }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// // file: example.vert
    /// #version 330 core
    /// in vec4 position;
    /// void main() {
    ///     gl_Position = position.w == 0.0 ? vec4(2.0, 2.0, 2.0, 1.0) : position;
    /// }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §6.4 "Jumps" ("only allowed within fragment shaders"); GLSL 1.10 §6.4.
    pub static DISCARD_OUTSIDE_FRAGMENT = {
        code: "GL0204",
        name: "discard-outside-fragment",
        category: Semantic,
        stages: Some(&[Stage::Vertex, Stage::TessControl, Stage::TessEvaluation, Stage::Geometry, Stage::Compute]),
        fix: None,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let Some(unit) = &context.parse.unit else {
        return;
    };
    let stage = context.stage.map_or("this", |s| s.name());
    let mut discards = Discards(Vec::new());
    unit.visit(&mut discards);
    for span in discards.0 {
        out.push(
            Diagnostic::new(&DISCARD_OUTSIDE_FRAGMENT, span, format!("`discard` in a {stage} shader"))
                .note("`discard` is only allowed in fragment shaders")
                .help("remove it; to drop a primitive, move it out of the clip volume or skip `EmitVertex()` in a geometry shader"),
        );
    }
}

/// The spans of every `discard` statement.
struct Discards(Vec<crate::syntax::Span>);

impl Visitor for Discards {
    fn visit_jump_statement(&mut self, jump: &ast::JumpStatement) -> Visit {
        if matches!(jump.content, ast::JumpStatementData::Discard) {
            self.0.push(crate::sema::resolve::node_span(jump));
        }
        Visit::Children
    }
}
