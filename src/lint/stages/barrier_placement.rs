use glsl_lang::visitor::{Host, Visit, Visitor};

use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::sema::resolve::node_span;
use crate::syntax::keywords::Renames;
use crate::syntax::{ast, Span, Stage};

declare_rule! {
    /// ## What it does
    /// Reports a `barrier()` in a tessellation control shader that is not a
    /// statement of `main` outside all control flow: inside another function,
    /// inside an `if`, a loop or a `switch`, or after a `return` of `main`.
    /// The diagnostic points at the enclosing construct or the `return`.
    ///
    /// ## Why is this bad?
    /// Every invocation of a patch must reach the same barrier; the
    /// specification makes a misplaced one a compile-time error. (In compute
    /// shaders control flow is allowed if it is uniform; that is the
    /// uniformity analysis' business.)
    ///
    /// ## Example
    /// ```glsl
    /// // file: example.tesc
    /// #version 400 core
    /// layout(vertices = 3) out;
    /// void main() {
    ///     gl_out[gl_InvocationID].gl_Position = gl_in[gl_InvocationID].gl_Position;
    ///     if (gl_InvocationID == 0) {
    ///         barrier();
    ///     }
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
    ///     barrier();
    ///     if (gl_InvocationID == 0) {
    ///         gl_TessLevelOuter[0] = 1.0;
    ///     }
    /// }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §8.16 "Shader Invocation Control Functions" ("the barrier() function may
    /// only be placed inside the function main() of the shader and may not be called within
    /// any control flow. Barriers are also disallowed after a return statement").
    pub static BARRIER_PLACEMENT = {
        code: "GL0502",
        name: "barrier-placement",
        category: Semantic,
        stages: Some(&[Stage::TessControl]),
        fix: None,
        check: check,
    }
}

/// A misplaced barrier: where, the message, and the construct that explains it.
type Finding = (Span, String, Option<(Span, String)>);

struct Finder<'a> {
    renames: &'a Renames,
    in_main: bool,
    function: Span,
    /// The enclosing control-flow statements.
    flow: Vec<(Span, &'static str)>,
    /// A `return` already seen at the top level of `main`.
    returned: Option<Span>,
    found: Vec<Finding>,
}

impl Finder<'_> {
    fn statements(&mut self, list: &[ast::Statement]) {
        for statement in list {
            self.statement(statement);
        }
    }

    fn inside(&mut self, at: Span, kind: &'static str, body: impl FnOnce(&mut Self)) {
        self.flow.push((at, kind));
        body(self);
        self.flow.pop();
    }

    fn expr(&mut self, expr: &ast::Expr) {
        let mut calls = Calls {
            renames: self.renames,
            found: Vec::new(),
        };
        expr.visit(&mut calls);
        for span in calls.found {
            let problem = if !self.in_main {
                Some((
                    "`barrier()` is called outside `main`".to_owned(),
                    (self.function, "in this function".to_owned()),
                ))
            } else if let Some(&(at, kind)) = self.flow.last() {
                Some((
                    format!("`barrier()` is called inside {kind}"),
                    (at, format!("{kind} encloses it here")),
                ))
            } else {
                self.returned.map(|ret| {
                    (
                        "`barrier()` comes after a `return` of `main`".to_owned(),
                        (ret, "this `return` comes first".to_owned()),
                    )
                })
            };
            if let Some((message, label)) = problem {
                self.found.push((span, message, Some(label)));
            }
        }
    }

    fn statement(&mut self, statement: &ast::Statement) {
        let at = node_span(statement);
        match &statement.content {
            ast::StatementData::Compound(compound) => self.statements(&compound.statement_list),
            ast::StatementData::Expression(e) => {
                if let Some(e) = &e.0 {
                    self.expr(e);
                }
            }
            // `barrier()` returns `void`: it cannot be part of a declaration.
            ast::StatementData::Declaration(_) => {}
            ast::StatementData::Selection(selection) => {
                self.expr(&selection.cond);
                self.inside(at, "an `if`", |this| match &selection.rest.content {
                    ast::SelectionRestStatementData::Statement(then) => this.statement(then),
                    ast::SelectionRestStatementData::Else(then, otherwise) => {
                        this.statement(then);
                        this.statement(otherwise);
                    }
                });
            }
            ast::StatementData::Switch(switch) => {
                self.expr(&switch.head);
                self.inside(at, "a `switch`", |this| this.statements(&switch.body));
            }
            ast::StatementData::Iteration(iteration) => {
                self.inside(at, "a loop", |this| match &iteration.content {
                    ast::IterationStatementData::While(condition, body) => {
                        if let ast::ConditionData::Expr(e) = &condition.content {
                            this.expr(e);
                        }
                        this.statement(body);
                    }
                    ast::IterationStatementData::DoWhile(body, condition) => {
                        this.statement(body);
                        this.expr(condition);
                    }
                    ast::IterationStatementData::For(init, rest, body) => {
                        if let ast::ForInitStatementData::Expression(Some(e)) = &init.content {
                            this.expr(e);
                        }
                        if let Some(ast::ConditionData::Expr(e)) =
                            rest.condition.as_ref().map(|c| &c.content)
                        {
                            this.expr(e);
                        }
                        if let Some(post) = &rest.post_expr {
                            this.expr(post);
                        }
                        this.statement(body);
                    }
                })
            }
            ast::StatementData::Jump(jump) => {
                if let ast::JumpStatementData::Return(value) = &jump.content {
                    if let Some(value) = value {
                        self.expr(value);
                    }
                    if self.in_main && self.flow.is_empty() {
                        self.returned.get_or_insert(at);
                    }
                }
            }
            ast::StatementData::CaseLabel(_) => {}
        }
    }
}

/// The `barrier()` calls of an expression.
struct Calls<'a> {
    renames: &'a Renames,
    found: Vec<Span>,
}

impl Visitor for Calls<'_> {
    fn visit_expr(&mut self, expr: &ast::Expr) -> Visit {
        if let ast::ExprData::FunCall(function, _) = &expr.content {
            if let ast::FunIdentifierData::Expr(callee) = &function.content {
                if let ast::ExprData::Variable(name) = &callee.content {
                    if self.renames.original(&name.0) == "barrier" {
                        self.found.push(node_span(expr));
                    }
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
    for external in &unit.0 {
        let ast::ExternalDeclarationData::FunctionDefinition(definition) = &external.content else {
            continue;
        };
        let mut finder = Finder {
            renames,
            in_main: renames.original(&definition.prototype.name.0) == "main",
            function: node_span(&definition.prototype.name),
            flow: Vec::new(),
            returned: None,
            found: Vec::new(),
        };
        finder.statements(&definition.statement.statement_list);
        for (span, message, label) in finder.found {
            let mut diagnostic = Diagnostic::new(&BARRIER_PLACEMENT, span, message);
            if let Some((at, text)) = label {
                diagnostic = diagnostic.label(at, text);
            }
            out.push(
                diagnostic
                    .note("in a tessellation control shader, `barrier()` must be a statement of `main` outside all control flow and before any `return`")
                    .help("move the `barrier()` to the top level of `main`, before the branch that needs it"),
            );
        }
    }
}
