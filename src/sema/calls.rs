//! The static call graph of a shader's own functions, and its cycles.

use std::collections::{BTreeMap, BTreeSet};

use super::resolve::node_span;
use crate::syntax::ast;
use crate::syntax::keywords::Renames;
use crate::syntax::Span;

/// A call that closes a cycle of calls, and the cycle (first function repeated last).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Recursion {
    pub call: Span,
    pub cycle: Vec<String>,
}

/// Calls from each defined function to functions the shader defines.
pub fn call_graph(
    unit: &ast::TranslationUnit,
    renames: &Renames,
) -> BTreeMap<String, Vec<(String, Span)>> {
    let mut graph: BTreeMap<String, Vec<(String, Span)>> = BTreeMap::new();
    let defined: BTreeSet<String> = unit
        .0
        .iter()
        .filter_map(|e| match &e.content {
            ast::ExternalDeclarationData::FunctionDefinition(d) => {
                Some(renames.original(&d.prototype.name.0).to_owned())
            }
            _ => None,
        })
        .collect();
    for external in &unit.0 {
        if let ast::ExternalDeclarationData::FunctionDefinition(definition) = &external.content {
            let name = renames.original(&definition.prototype.name.0).to_owned();
            let mut calls = Vec::new();
            for statement in &definition.statement.statement_list {
                statement_calls(statement, renames, &defined, &mut calls);
            }
            graph.entry(name).or_default().extend(calls);
        }
    }
    graph
}

/// Each cycle once, reported at the call that closes it.
pub fn recursions(graph: &BTreeMap<String, Vec<(String, Span)>>) -> Vec<Recursion> {
    let mut found = Vec::new();
    let mut reported: BTreeSet<BTreeSet<String>> = BTreeSet::new();
    for start in graph.keys() {
        let mut stack = vec![start.clone()];
        walk(
            graph,
            &mut stack,
            &mut found,
            &mut reported,
            &mut BTreeSet::new(),
        );
    }
    found
}

fn walk(
    graph: &BTreeMap<String, Vec<(String, Span)>>,
    stack: &mut Vec<String>,
    found: &mut Vec<Recursion>,
    reported: &mut BTreeSet<BTreeSet<String>>,
    done: &mut BTreeSet<String>,
) {
    let current = stack.last().expect("a function").clone();
    if stack.len() > 64 || !done.insert(current.clone()) {
        return;
    }
    for (callee, span) in graph.get(&current).into_iter().flatten() {
        if let Some(position) = stack.iter().position(|f| f == callee) {
            let mut cycle: Vec<String> = stack[position..].to_vec();
            let members: BTreeSet<String> = cycle.iter().cloned().collect();
            cycle.push(callee.clone());
            if reported.insert(members) {
                found.push(Recursion { call: *span, cycle });
            }
            continue;
        }
        stack.push(callee.clone());
        walk(graph, stack, found, reported, done);
        stack.pop();
    }
}

fn statement_calls(
    statement: &ast::Statement,
    renames: &Renames,
    defined: &BTreeSet<String>,
    out: &mut Vec<(String, Span)>,
) {
    match &statement.content {
        ast::StatementData::Declaration(declaration) => {
            if let ast::DeclarationData::InitDeclaratorList(list) = &declaration.content {
                let initializers = list
                    .head
                    .initializer
                    .iter()
                    .chain(list.tail.iter().filter_map(|t| t.initializer.as_ref()));
                for initializer in initializers {
                    initializer_calls(initializer, renames, defined, out);
                }
            }
        }
        ast::StatementData::Expression(expression) => {
            if let Some(expr) = &expression.0 {
                expr_calls(expr, renames, defined, out);
            }
        }
        ast::StatementData::Selection(selection) => {
            expr_calls(&selection.cond, renames, defined, out);
            match &selection.rest.content {
                ast::SelectionRestStatementData::Statement(then) => {
                    statement_calls(then, renames, defined, out)
                }
                ast::SelectionRestStatementData::Else(then, otherwise) => {
                    statement_calls(then, renames, defined, out);
                    statement_calls(otherwise, renames, defined, out);
                }
            }
        }
        ast::StatementData::Switch(switch) => {
            expr_calls(&switch.head, renames, defined, out);
            for statement in &switch.body {
                statement_calls(statement, renames, defined, out);
            }
        }
        ast::StatementData::Iteration(iteration) => match &iteration.content {
            ast::IterationStatementData::While(condition, body) => {
                if let ast::ConditionData::Expr(expr) = &condition.content {
                    expr_calls(expr, renames, defined, out);
                }
                statement_calls(body, renames, defined, out);
            }
            ast::IterationStatementData::DoWhile(body, condition) => {
                statement_calls(body, renames, defined, out);
                expr_calls(condition, renames, defined, out);
            }
            ast::IterationStatementData::For(init, rest, body) => {
                match &init.content {
                    ast::ForInitStatementData::Expression(Some(expr)) => {
                        expr_calls(expr, renames, defined, out)
                    }
                    ast::ForInitStatementData::Declaration(declaration) => {
                        let statement = ast::StatementData::Declaration((**declaration).clone());
                        statement_calls(
                            &ast::Statement::new(statement, None),
                            renames,
                            defined,
                            out,
                        );
                    }
                    _ => {}
                }
                if let Some(condition) = &rest.condition {
                    if let ast::ConditionData::Expr(expr) = &condition.content {
                        expr_calls(expr, renames, defined, out);
                    }
                }
                if let Some(post) = &rest.post_expr {
                    expr_calls(post, renames, defined, out);
                }
                statement_calls(body, renames, defined, out);
            }
        },
        ast::StatementData::Jump(jump) => {
            if let ast::JumpStatementData::Return(Some(expr)) = &jump.content {
                expr_calls(expr, renames, defined, out);
            }
        }
        ast::StatementData::Compound(compound) => {
            for statement in &compound.statement_list {
                statement_calls(statement, renames, defined, out);
            }
        }
        ast::StatementData::CaseLabel(_) => {}
    }
}

fn initializer_calls(
    initializer: &ast::Initializer,
    renames: &Renames,
    defined: &BTreeSet<String>,
    out: &mut Vec<(String, Span)>,
) {
    match &initializer.content {
        ast::InitializerData::Simple(expr) => expr_calls(expr, renames, defined, out),
        ast::InitializerData::List(items) => {
            for item in items {
                initializer_calls(item, renames, defined, out);
            }
        }
    }
}

fn expr_calls(
    expr: &ast::Expr,
    renames: &Renames,
    defined: &BTreeSet<String>,
    out: &mut Vec<(String, Span)>,
) {
    match &expr.content {
        ast::ExprData::FunCall(function, arguments) => {
            if let ast::FunIdentifierData::Expr(callee) = &function.content {
                if let ast::ExprData::Variable(name) = &callee.content {
                    let original = renames.original(&name.0);
                    if defined.contains(original) {
                        out.push((original.to_owned(), node_span(name)));
                    }
                }
            }
            for argument in arguments {
                expr_calls(argument, renames, defined, out);
            }
        }
        ast::ExprData::Unary(_, e)
        | ast::ExprData::PostInc(e)
        | ast::ExprData::PostDec(e)
        | ast::ExprData::Dot(e, _) => expr_calls(e, renames, defined, out),
        ast::ExprData::Binary(_, a, b)
        | ast::ExprData::Assignment(a, _, b)
        | ast::ExprData::Bracket(a, b)
        | ast::ExprData::Comma(a, b) => {
            expr_calls(a, renames, defined, out);
            expr_calls(b, renames, defined, out);
        }
        ast::ExprData::Ternary(a, b, c) => {
            expr_calls(a, renames, defined, out);
            expr_calls(b, renames, defined, out);
            expr_calls(c, renames, defined, out);
        }
        _ => {}
    }
}
