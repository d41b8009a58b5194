use glsl_lang::visitor::{Host, Visit, Visitor};

use crate::declare_rule;
use crate::lint::diagnostic::Diagnostic;
use crate::lint::program::ProgramContext;
use crate::sema::builtins::builtins;
use crate::sema::resolve::node_span;
use crate::syntax::{ast, Span};

declare_rule! {
    /// ## What it does
    /// In a scene whose manifest says how many fixed-function lights the
    /// program is used with (`lights = N`), reports a loop bounded by
    /// `gl_MaxLights` when N is smaller.
    ///
    /// ## Why is this bad?
    /// The shader evaluates the lighting of every light the implementation
    /// supports (at least 8) for every vertex or fragment, while the scene
    /// enables N: the thesis' point that a shader should implement only the
    /// fixed-function parts it needs.
    ///
    /// ## Example
    /// ```glsl
    /// // file: example.vert
    /// // host: lights = 1
    /// #version 120
    /// void main() {
    ///     vec4 c = vec4(0.0);
    ///     for (int i = 0; i < gl_MaxLights; i++) {
    ///         c += gl_LightSource[i].diffuse;
    ///     }
    ///     gl_FrontColor = c;
    ///     gl_Position = ftransform();
    /// }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// // file: example.vert
    /// // host: lights = 1
    /// #version 120
    /// const int LIGHTS = 1;
    /// void main() {
    ///     vec4 c = vec4(0.0);
    ///     for (int i = 0; i < LIGHTS; i++) {
    ///         c += gl_LightSource[i].diffuse;
    ///     }
    ///     gl_FrontColor = c;
    ///     gl_Position = ftransform();
    /// }
    /// ```
    ///
    /// ## References
    /// GLSL 1.20 §7.4 "Built-In Constants" (`gl_MaxLights` is at least 8) and
    /// §7.5 "Built-In Uniform State" (`gl_LightSource[gl_MaxLights]`).
    pub static LOOP_BEYOND_SCENE_LIGHTS = {
        code: "GL0719",
        name: "loop-beyond-scene-lights",
        category: Perf,
        fix: None,
        program_check: check,
    }
}

/// `for` loops whose condition reads `gl_MaxLights`.
struct Loops<'a> {
    renames: &'a crate::syntax::keywords::Renames,
    found: Vec<Span>,
}

impl Visitor for Loops<'_> {
    fn visit_statement(&mut self, statement: &ast::Statement) -> Visit {
        if let ast::StatementData::Iteration(iteration) = &statement.content {
            if let ast::IterationStatementData::For(_, rest, _) = &iteration.content {
                if let Some(ast::ConditionData::Expr(condition)) =
                    rest.condition.as_ref().map(|c| &c.content)
                {
                    let mut reads = Reads {
                        renames: self.renames,
                        found: false,
                    };
                    condition.visit(&mut reads);
                    if reads.found {
                        self.found.push(node_span(statement));
                    }
                }
            }
        }
        Visit::Children
    }
}

struct Reads<'a> {
    renames: &'a crate::syntax::keywords::Renames,
    found: bool,
}

impl Visitor for Reads<'_> {
    fn visit_expr(&mut self, expr: &ast::Expr) -> Visit {
        if let ast::ExprData::Variable(name) = &expr.content {
            self.found |= self.renames.original(&name.0) == "gl_MaxLights";
        }
        Visit::Children
    }
}

fn check(context: &ProgramContext<'_>, out: &mut Vec<Diagnostic>) {
    let Some(lights) = context.host.and_then(|h| h.lights) else {
        return;
    };
    for shader in context.shaders {
        let mut loops = Loops {
            renames: &shader.renames,
            found: Vec::new(),
        };
        shader.unit.visit(&mut loops);
        if loops.found.is_empty() {
            continue;
        }
        // The minimum gl_MaxLights of the shader's version, from the table.
        let minimum = builtins()
            .variable_rows("gl_MaxLights")
            .find_map(|row| row.value.as_ref().and_then(|v| v.as_i64()))
            .unwrap_or(8);
        if i64::from(lights) >= minimum {
            continue;
        }
        for span in loops.found {
            out.push(
                Diagnostic::new(
                    &LOOP_BEYOND_SCENE_LIGHTS,
                    shader.span(span),
                    format!("the loop runs over `gl_MaxLights` (at least {minimum}) lights, but the scene enables {lights}"),
                )
                .note(format!("the scene's manifest gives `lights = {lights}` for program `{}`", context.name))
                .help(format!("bound the loop by a constant {lights}, or by a uniform light count")),
            );
        }
    }
}
