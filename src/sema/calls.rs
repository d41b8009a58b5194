//! The static call graph of a shader's own functions, and its cycles.

use std::collections::{BTreeMap, BTreeSet};

use glsl_lang::visitor::{Host, Visit, Visitor};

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
    let mut graph: BTreeMap<String, Vec<(String, Span)>> = BTreeMap::new();
    for external in &unit.0 {
        if let ast::ExternalDeclarationData::FunctionDefinition(definition) = &external.content {
            let mut collector = Calls {
                renames,
                defined: &defined,
                found: Vec::new(),
            };
            definition.statement.visit(&mut collector);
            let name = renames.original(&definition.prototype.name.0).to_owned();
            graph.entry(name).or_default().extend(collector.found);
        }
    }
    graph
}

/// Collects the calls of a function body to the shader's own functions.
struct Calls<'a> {
    renames: &'a Renames,
    defined: &'a BTreeSet<String>,
    found: Vec<(String, Span)>,
}

impl Visitor for Calls<'_> {
    fn visit_expr(&mut self, expr: &ast::Expr) -> Visit {
        if let ast::ExprData::FunCall(function, _) = &expr.content {
            if let ast::FunIdentifierData::Expr(callee) = &function.content {
                if let ast::ExprData::Variable(name) = &callee.content {
                    let original = self.renames.original(&name.0);
                    if self.defined.contains(original) {
                        self.found.push((original.to_owned(), node_span(name)));
                    }
                }
            }
        }
        Visit::Children
    }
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
