use glsl_lang::visitor::{Host, Visit, Visitor};

use super::defines_main;
use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::sema::resolve::{node_span, root_variable};
use crate::syntax::keywords::Renames;
use crate::syntax::{ast, Span, Stage};

declare_rule! {
    /// ## What it does
    /// Reports a vertex shader with a `main` that never writes `gl_Position`
    /// (no assignment to it anywhere in the shader).
    ///
    /// ## Why is this bad?
    /// GLSL 1.10–1.30 say every execution of a vertex shader must write
    /// `gl_Position`; from 1.40 the position is undefined when it is not
    /// written. Unless a tessellation or geometry stage computes the position
    /// instead, nothing is drawn where expected. A single shader cannot tell,
    /// so this is a warning; the program check decides.
    ///
    /// ## Example
    /// ```glsl
    /// // file: example.vert
    /// #version 330 core
    /// in vec3 position;
    /// out vec3 world;
    /// void main() { world = position; }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// // file: example.vert
    /// #version 330 core
    /// in vec3 position;
    /// out vec3 world;
    /// void main() {
    ///     world = position;
    ///     gl_Position = vec4(position, 1.0);
    /// }
    /// ```
    ///
    /// ## References
    /// GLSL 1.30 §7.1 ("must be written to"); GLSL 1.40 §7.1 ("Its value is undefined if
    /// the vertex shader executable does not write gl_Position"); GLSL 4.60 §7.1.1.
    pub static POSITION_NOT_WRITTEN = {
        code: "GL0506",
        name: "position-not-written",
        category: Correctness,
        stages: Some(&[Stage::Vertex]),
        fix: None,
        check: check,
    }
}

struct Writes<'a> {
    renames: &'a Renames,
    found: bool,
}

impl Visitor for Writes<'_> {
    fn visit_expr(&mut self, expr: &ast::Expr) -> Visit {
        if let ast::ExprData::Assignment(target, _, _) = &expr.content {
            if let Some(name) = root_variable(target) {
                if self.renames.original(&name.0) == "gl_Position" {
                    self.found = true;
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
    let renames = &context.parse.renames;
    // Recovery removes statements: a file with syntax errors may have lost its write.
    if !context.parse.errors.is_empty() || !defines_main(unit, renames) {
        return;
    }
    let mut writes = Writes {
        renames,
        found: false,
    };
    unit.visit(&mut writes);
    if writes.found {
        return;
    }
    let main = unit.0.iter().find_map(|e| match &e.content {
        ast::ExternalDeclarationData::FunctionDefinition(f)
            if renames.original(&f.prototype.name.0) == "main" =>
        {
            Some(node_span(&f.prototype.name))
        }
        _ => None,
    });
    out.push(
        Diagnostic::new(&POSITION_NOT_WRITTEN, main.unwrap_or(Span::new(0, 0, 0)), "`gl_Position` is never written")
            .note("the clip-space position is undefined unless a later stage (tessellation or geometry) writes it")
            .help("assign `gl_Position` in `main`"),
    );
}
