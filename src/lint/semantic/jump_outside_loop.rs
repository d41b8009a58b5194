use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::sema::resolve::node_span;
use crate::syntax::ast;
use crate::syntax::Span;

declare_rule! {
    /// ## What it does
    /// Reports `break` outside a loop or `switch`, `continue` outside a loop, and
    /// `case` or `default` labels outside a `switch`.
    ///
    /// ## Why is this bad?
    /// These statements have nothing to jump to; the specification makes them
    /// compile errors.
    ///
    /// ## Example
    /// ```glsl
    /// #version 330 core
    /// out vec4 color;
    /// void main() {
    ///     color = vec4(1.0);
    ///     if (color.r > 0.5) break;
    /// }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 330 core
    /// out vec4 color;
    /// void main() {
    ///     color = vec4(1.0);
    ///     if (color.r > 0.5) return;
    /// }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §6.4 "Jumps" and §6.2 "Selection" (`case` labels); GLSL 1.10 §6.4.
    pub static JUMP_OUTSIDE_LOOP = {
        code: "GL0208",
        name: "jump-outside-loop",
        category: Semantic,
        stages: None,
        fix: None,
        check: check,
    }
}

#[derive(Clone, Copy, Default)]
struct Within {
    loop_: bool,
    switch: bool,
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let Some(unit) = &context.parse.unit else {
        return;
    };
    let mut found: Vec<(Span, &'static str)> = Vec::new();
    for external in &unit.0 {
        if let ast::ExternalDeclarationData::FunctionDefinition(definition) = &external.content {
            for statement in &definition.statement.statement_list {
                walk(statement, Within::default(), &mut found);
            }
        }
    }
    for (span, what) in found {
        let (message, note, help) = match what {
            "break" => (
                "`break` outside a loop or `switch`",
                "`break` leaves the innermost loop or `switch`, and there is none",
                "use `return` to leave the function",
            ),
            "continue" => (
                "`continue` outside a loop",
                "`continue` starts the next iteration of the innermost loop, and there is none",
                "use `return` to leave the function",
            ),
            _ => (
                "`case` label outside a `switch`",
                "labels only mark the branches of a `switch`",
                "wrap the labels in a `switch (...) { }`",
            ),
        };
        out.push(
            Diagnostic::new(&JUMP_OUTSIDE_LOOP, span, message)
                .note(note)
                .help(help),
        );
    }
}

fn walk(statement: &ast::Statement, within: Within, found: &mut Vec<(Span, &'static str)>) {
    match &statement.content {
        ast::StatementData::Jump(jump) => match jump.content {
            ast::JumpStatementData::Break if !within.loop_ && !within.switch => {
                found.push((node_span(jump), "break"))
            }
            ast::JumpStatementData::Continue if !within.loop_ => {
                found.push((node_span(jump), "continue"))
            }
            _ => {}
        },
        ast::StatementData::CaseLabel(label) if !within.switch => {
            found.push((node_span(label), "case"))
        }
        ast::StatementData::Selection(selection) => match &selection.rest.content {
            ast::SelectionRestStatementData::Statement(then) => walk(then, within, found),
            ast::SelectionRestStatementData::Else(then, otherwise) => {
                walk(then, within, found);
                walk(otherwise, within, found);
            }
        },
        ast::StatementData::Switch(switch) => {
            // A `switch` body: `break` is fine, labels are fine; `continue` still needs a loop.
            let inner = Within {
                switch: true,
                ..within
            };
            for statement in &switch.body {
                walk(statement, inner, found);
            }
        }
        ast::StatementData::Iteration(iteration) => {
            // A loop's body: labels of an enclosing `switch` do not reach into it.
            let inner = Within {
                loop_: true,
                switch: false,
            };
            match &iteration.content {
                ast::IterationStatementData::While(_, body)
                | ast::IterationStatementData::DoWhile(body, _)
                | ast::IterationStatementData::For(_, _, body) => walk(body, inner, found),
            }
        }
        ast::StatementData::Compound(compound) => {
            for statement in &compound.statement_list {
                walk(statement, within, found);
            }
        }
        _ => {}
    }
}
