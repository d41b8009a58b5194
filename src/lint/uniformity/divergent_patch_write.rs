use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::sema::effects::{closure, touches, Closure};
use crate::sema::qualifiers::Storage;
use crate::sema::resolve::node_span;
use crate::syntax::keywords::Renames;
use crate::syntax::{ast, Span, Stage};

declare_rule! {
    /// ## What it does
    /// Reports, in a tessellation control shader, a write to a per-patch
    /// output (`gl_TessLevelOuter`, `gl_TessLevelInner`, a `patch out`
    /// variable) in non-uniform control flow that is not guarded by a test
    /// that picks one invocation (`if (gl_InvocationID == 0)`), with a value
    /// that may differ between the writers (a literal, uniform or constant
    /// value is the same for all of them and is not reported).
    ///
    /// ## Why is this bad?
    /// Per-patch outputs are shared by every invocation of the patch. When
    /// several invocations write different values, which one the patch gets
    /// is undefined; when the subset is data-dependent, so is whether the
    /// output is written at all.
    ///
    /// ## Example
    /// ```glsl
    /// // file: example.tesc
    /// #version 400 core
    /// layout(vertices = 3) out;
    /// in float vLevel[];
    /// void main() {
    ///     gl_out[gl_InvocationID].gl_Position = gl_in[gl_InvocationID].gl_Position;
    ///     if (vLevel[gl_InvocationID] > 1.0) {
    ///         gl_TessLevelOuter[0] = vLevel[gl_InvocationID];
    ///     }
    /// }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// // file: example.tesc
    /// #version 400 core
    /// layout(vertices = 3) out;
    /// in float vLevel[];
    /// void main() {
    ///     gl_out[gl_InvocationID].gl_Position = gl_in[gl_InvocationID].gl_Position;
    ///     if (gl_InvocationID == 0) {
    ///         gl_TessLevelOuter[0] = max(max(vLevel[0], vLevel[1]), vLevel[2]);
    ///     }
    /// }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §4.3.6 "Output Variables" (per-patch outputs of a
    /// tessellation control shader are shared by the invocations of a patch;
    /// "the value of the output is undefined" when several invocations write
    /// it without synchronisation) and §7.1.3.
    pub static DIVERGENT_PATCH_WRITE = {
        code: "GL0605",
        name: "divergent-patch-write",
        category: Correctness,
        stages: Some(&[Stage::TessControl]),
        fix: None,
        check: check,
    }
}

/// Whether a condition picks one invocation: `gl_InvocationID == N`.
fn one_invocation(condition: &ast::Expr, renames: &Renames) -> bool {
    let ast::ExprData::Binary(op, a, b) = &condition.content else {
        return false;
    };
    if !matches!(op.content, ast::BinaryOpData::Equal) {
        return false;
    }
    let invocation = |e: &ast::Expr| matches!(&e.content, ast::ExprData::Variable(n) if renames.original(&n.0) == "gl_InvocationID");
    let constant = |e: &ast::Expr| crate::sema::consteval::literal_integer(e).is_some();
    (invocation(a) && constant(b)) || (invocation(b) && constant(a))
}

/// Whether an expression reads only literals, uniforms and constants, so
/// that every invocation that evaluates it gets the same value.
fn same_everywhere(expr: &ast::Expr, resolution: &crate::sema::resolve::Resolution) -> bool {
    use glsl_lang::visitor::{Host, Visit, Visitor};
    struct Reads<'r> {
        resolution: &'r crate::sema::resolve::Resolution,
        varying: bool,
    }
    impl Visitor for Reads<'_> {
        fn visit_expr(&mut self, expr: &ast::Expr) -> Visit {
            match &expr.content {
                ast::ExprData::Variable(name) => {
                    let storage = self
                        .resolution
                        .symbol_used(name)
                        .and_then(|i| self.resolution.storage.get(&i).copied());
                    let fixed = matches!(storage, Some(Storage::Uniform | Storage::Const))
                        || (storage.is_none() && name.0.starts_with("gl_Max"));
                    self.varying |= !fixed;
                }
                ast::ExprData::FunCall(..) => self.varying = true,
                _ => {}
            }
            Visit::Children
        }
    }
    let mut reads = Reads {
        resolution,
        varying: false,
    };
    expr.visit(&mut reads);
    !reads.varying
}

struct Walk<'a> {
    resolution: &'a crate::sema::resolve::Resolution,
    renames: &'a Renames,
    functions: &'a Closure,
    shared: &'a [String],
    found: Vec<(Span, String)>,
}

impl Walk<'_> {
    fn statement(&mut self, statement: &ast::Statement, guarded: bool) {
        use ast::StatementData as S;
        match &statement.content {
            S::Expression(_) | S::Declaration(_) if !guarded => {
                // `gl_TessLevelOuter[0] = 1.0;` writes the same value from every writer.
                if let S::Expression(e) = &statement.content {
                    if let Some(ast::ExprData::Assignment(_, op, value)) =
                        e.0.as_ref().map(|x| &x.content)
                    {
                        if matches!(op.content, ast::AssignmentOpData::Equal)
                            && same_everywhere(value, self.resolution)
                        {
                            return;
                        }
                    }
                }
                if let Some(name) = self
                    .shared
                    .iter()
                    .find(|n| touches(statement, self.renames, self.functions, n))
                {
                    self.found.push((node_span(statement), name.clone()));
                }
            }
            S::Compound(c) => {
                for s in &c.statement_list {
                    self.statement(s, guarded);
                }
            }
            S::Selection(selection) => {
                let guard = guarded || one_invocation(&selection.cond, self.renames);
                match &selection.rest.content {
                    ast::SelectionRestStatementData::Statement(then) => self.statement(then, guard),
                    ast::SelectionRestStatementData::Else(then, otherwise) => {
                        self.statement(then, guard);
                        self.statement(otherwise, guarded);
                    }
                }
            }
            S::Iteration(iteration) => match &iteration.content {
                ast::IterationStatementData::While(_, body)
                | ast::IterationStatementData::DoWhile(body, _)
                | ast::IterationStatementData::For(_, _, body) => self.statement(body, guarded),
            },
            S::Switch(switch) => {
                for s in &switch.body {
                    self.statement(s, guarded);
                }
            }
            _ => {}
        }
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let (Some(unit), Some(resolution)) = (&context.parse.unit, context.resolution) else {
        return;
    };
    if !context.parse.errors.is_empty() {
        return;
    }
    let renames = &context.parse.renames;
    let mut shared: Vec<String> = vec!["gl_TessLevelOuter".into(), "gl_TessLevelInner".into()];
    shared.extend(
        resolution
            .patch
            .iter()
            .filter(|i| {
                resolution
                    .storage
                    .get(i)
                    .is_some_and(|s| *s == Storage::Out)
            })
            .map(|i| resolution.symbols[*i].name.clone()),
    );
    let functions = closure(unit, renames);
    let Some(main) = crate::sema::effects::main_body(unit, renames) else {
        return;
    };
    let mut walk = Walk {
        resolution,
        renames,
        functions: &functions,
        shared: &shared,
        found: Vec::new(),
    };
    for statement in &main.statement.statement_list {
        walk.statement(statement, false);
    }
    if walk.found.is_empty() {
        return;
    }
    let Some(analysis) = context.uniformity() else {
        return;
    };
    for (span, name) in walk.found {
        let Some(fact) = analysis.statements.iter().find(|f| f.span == span) else {
            continue;
        };
        let Some(control) = fact.control else {
            continue;
        };
        let mut diagnostic = Diagnostic::new(
            &DIVERGENT_PATCH_WRITE,
            span,
            format!("the per-patch output `{name}` is written by only some of the patch's invocations, with values that may differ"),
        )
        .note("per-patch outputs are shared: when several invocations write them, the value the patch gets is undefined");
        for (at, text) in analysis.chain(control).into_iter().take(4) {
            diagnostic = diagnostic.label(at, text);
        }
        out.push(
            diagnostic
                .help("write per-patch outputs from one invocation: `if (gl_InvocationID == 0)`"),
        );
    }
}
