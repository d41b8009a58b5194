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

/// Calls from each defined function to functions the shader defines, with
/// where each call is written.
pub type CallGraph = BTreeMap<String, Vec<(String, Span)>>;

/// Calls from each defined function to functions the shader defines.
pub fn call_graph(unit: &ast::TranslationUnit, renames: &Renames) -> CallGraph {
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

/// The calls between the shader's own overloads, from one walk of the
/// function bodies: each call pinned to one overload (`f(vec2)`) by the
/// typer's argument types, or by its arity where only one overload has it; a
/// call that cannot be pinned has neither an edge nor a target, so an
/// overload that calls another of its name (`blur(t, uv)` forwarding to
/// `blur(t, uv, sigma)`) is no recursion.
pub struct OverloadCalls {
    /// From each overload to the overloads it calls, with the callee's name
    /// at each call.
    pub graph: CallGraph,
    /// The definition each pinned call goes to, by the call expression's
    /// node: its index among the unit's function definitions in source order
    /// (the first definition of that overload).
    pub targets: crate::sema::ids::NodeMap<usize>,
}

/// [`OverloadCalls`] of a unit.
pub fn overload_calls(
    unit: &ast::TranslationUnit,
    renames: &Renames,
    types: &crate::sema::ids::NodeMap<super::types::Ty>,
) -> OverloadCalls {
    let pinned = pinned_calls(unit, renames, types);
    let mut by_caller: Vec<Vec<(String, Span)>> = vec![Vec::new(); pinned.signatures.len()];
    let mut targets = crate::sema::ids::NodeMap::default();
    for call in &pinned.calls {
        by_caller[call.caller].push((pinned.signatures[call.callee].clone(), call.at));
        targets.insert(call.node, call.callee);
    }
    let mut graph = CallGraph::new();
    for (signature, calls) in pinned.signatures.into_iter().zip(by_caller) {
        graph.entry(signature).or_default().extend(calls);
    }
    OverloadCalls { graph, targets }
}

/// The unit's function definitions by overload, and the calls pinned to one.
struct Pinned {
    /// Each definition's overload, `name(float, vec2)`, in source order.
    signatures: Vec<String>,
    calls: Vec<PinnedCall>,
}

struct PinnedCall {
    /// Indices into `Pinned::signatures`: the calling definition, and the
    /// first definition of the overload called.
    caller: usize,
    callee: usize,
    node: crate::sema::ids::NodeId,
    /// The callee's name at the call.
    at: Span,
}

fn pinned_calls(
    unit: &ast::TranslationUnit,
    renames: &Renames,
    types: &crate::sema::ids::NodeMap<super::types::Ty>,
) -> Pinned {
    use super::types::{self as ty, Ty};
    let parameters = |prototype: &ast::FunctionPrototype| -> Vec<Ty> {
        prototype
            .parameters
            .iter()
            .map(|parameter| match &parameter.content {
                ast::FunctionParameterDeclarationData::Named(_, declarator) => {
                    let base = ty::from_specifier(&declarator.ty);
                    match &declarator.ident.array_spec {
                        Some(array) => ty::with_array(base, array),
                        None => base,
                    }
                }
                ast::FunctionParameterDeclarationData::Unnamed(_, specifier) => {
                    ty::from_specifier(specifier)
                }
            })
            .filter(|t| *t != Ty::Void)
            .collect()
    };
    let key = |name: &str, parameters: &[Ty]| {
        let shown: Vec<String> = parameters.iter().map(Ty::to_string).collect();
        format!("{name}({})", shown.join(", "))
    };
    // Each name's overloads: their parameter types and first definition.
    let mut overloads: BTreeMap<String, Vec<(Vec<Ty>, usize)>> = BTreeMap::new();
    let mut signatures = Vec::new();
    let mut definitions = Vec::new();
    for external in &unit.0 {
        if let ast::ExternalDeclarationData::FunctionDefinition(definition) = &external.content {
            let name = renames.original(&definition.prototype.name.0).to_owned();
            let types = parameters(&definition.prototype);
            signatures.push(key(&name, &types));
            let index = definitions.len();
            let known = overloads.entry(name).or_default();
            if !known.iter().any(|(p, _)| *p == types) {
                known.push((types, index));
            }
            definitions.push(definition);
        }
    }
    let mut calls = Vec::new();
    for (caller, definition) in definitions.into_iter().enumerate() {
        let mut collector = PinCalls {
            renames,
            overloads: &overloads,
            types,
            caller,
            found: &mut calls,
        };
        definition.statement.visit(&mut collector);
    }
    Pinned { signatures, calls }
}

/// Collects the calls of a function body to the shader's own overloads.
struct PinCalls<'a> {
    renames: &'a Renames,
    overloads: &'a BTreeMap<String, Vec<(Vec<super::types::Ty>, usize)>>,
    types: &'a crate::sema::ids::NodeMap<super::types::Ty>,
    caller: usize,
    found: &'a mut Vec<PinnedCall>,
}

impl Visitor for PinCalls<'_> {
    fn visit_expr(&mut self, expr: &ast::Expr) -> Visit {
        let ast::ExprData::FunCall(function, arguments) = &expr.content else {
            return Visit::Children;
        };
        let ast::FunIdentifierData::Expr(callee) = &function.content else {
            return Visit::Children;
        };
        let ast::ExprData::Variable(name) = &callee.content else {
            return Visit::Children;
        };
        let Some(candidates) = self.overloads.get(self.renames.original(&name.0)) else {
            return Visit::Children;
        };
        let argument_types: Vec<super::types::Ty> = arguments
            .iter()
            .map(|a| {
                self.types
                    .get(&crate::sema::ids::NodeId::of(a))
                    .cloned()
                    .unwrap_or(super::types::Ty::Unknown)
            })
            .collect();
        let exact: Vec<usize> = candidates
            .iter()
            .filter(|(p, _)| *p == argument_types)
            .map(|(_, index)| *index)
            .collect();
        let same_arity: Vec<usize> = candidates
            .iter()
            .filter(|(p, _)| p.len() == arguments.len())
            .map(|(_, index)| *index)
            .collect();
        if let ([one], _) | ([], [one]) = (exact.as_slice(), same_arity.as_slice()) {
            self.found.push(PinnedCall {
                caller: self.caller,
                callee: *one,
                node: crate::sema::ids::NodeId::of(expr),
                at: node_span(name),
            });
        }
        Visit::Children
    }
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

/// One cycle per strongly connected component of the call graph (a set of
/// functions that all reach each other, or one that calls itself), however
/// many functions it has: the shortest cycle through the component's first
/// function by name, reported at the call that closes it.
pub fn recursions(graph: &BTreeMap<String, Vec<(String, Span)>>) -> Vec<Recursion> {
    let mut found = Vec::new();
    for component in components(graph) {
        let members: BTreeSet<&str> = component.iter().map(String::as_str).collect();
        let start = component.iter().min().expect("a component has a member");
        if let Some(recursion) = shortest_cycle(graph, start, &members) {
            found.push(recursion);
        }
    }
    found.sort_by(|a, b| a.cycle.cmp(&b.cycle));
    found
}

/// The strongly connected components with a cycle in them (Tarjan's
/// algorithm, with an explicit stack so that long call chains cannot overflow).
fn components(graph: &BTreeMap<String, Vec<(String, Span)>>) -> Vec<Vec<String>> {
    let names: Vec<&String> = graph
        .keys()
        .chain(graph.values().flatten().map(|(callee, _)| callee))
        .collect::<BTreeSet<_>>()
        .into_iter()
        .collect();
    let index_of: BTreeMap<&str, usize> = names
        .iter()
        .enumerate()
        .map(|(i, n)| (n.as_str(), i))
        .collect();
    let edges: Vec<Vec<usize>> = names
        .iter()
        .map(|name| {
            graph
                .get(*name)
                .into_iter()
                .flatten()
                .map(|(callee, _)| index_of[callee.as_str()])
                .collect()
        })
        .collect();
    let count = names.len();
    let mut order = vec![usize::MAX; count];
    let mut low = vec![0; count];
    let mut on_stack = vec![false; count];
    let mut stack = Vec::new();
    let mut next = 0;
    let mut out = Vec::new();
    for root in 0..count {
        if order[root] != usize::MAX {
            continue;
        }
        // (node, index of the next edge to follow)
        let mut work = vec![(root, 0usize)];
        order[root] = next;
        low[root] = next;
        next += 1;
        stack.push(root);
        on_stack[root] = true;
        while let Some(&mut (node, ref mut edge)) = work.last_mut() {
            if let Some(&callee) = edges[node].get(*edge) {
                *edge += 1;
                if order[callee] == usize::MAX {
                    order[callee] = next;
                    low[callee] = next;
                    next += 1;
                    stack.push(callee);
                    on_stack[callee] = true;
                    work.push((callee, 0));
                } else if on_stack[callee] {
                    low[node] = low[node].min(order[callee]);
                }
                continue;
            }
            work.pop();
            if let Some(&(parent, _)) = work.last() {
                low[parent] = low[parent].min(low[node]);
            }
            if low[node] == order[node] {
                let mut component = Vec::new();
                loop {
                    let member = stack
                        .pop()
                        .expect("the component's members are on the stack");
                    on_stack[member] = false;
                    component.push(member);
                    if member == node {
                        break;
                    }
                }
                let cyclic = component.len() > 1 || edges[node].contains(&node);
                if cyclic {
                    out.push(component.into_iter().map(|i| names[i].clone()).collect());
                }
            }
        }
    }
    out
}

/// The shortest cycle from `start` back to it through `members` (breadth first).
fn shortest_cycle(
    graph: &BTreeMap<String, Vec<(String, Span)>>,
    start: &str,
    members: &BTreeSet<&str>,
) -> Option<Recursion> {
    let mut came_from: BTreeMap<&str, &str> = BTreeMap::new();
    let mut queue = std::collections::VecDeque::from([start]);
    while let Some(current) = queue.pop_front() {
        for (callee, span) in graph.get(current).into_iter().flatten() {
            if callee == start {
                let mut cycle = vec![current.to_owned()];
                let mut at = current;
                while at != start {
                    at = came_from[at];
                    cycle.push(at.to_owned());
                }
                cycle.reverse();
                cycle.push(start.to_owned());
                return Some(Recursion { call: *span, cycle });
            }
            if members.contains(callee.as_str())
                && callee != start
                && !came_from.contains_key(callee.as_str())
            {
                came_from.insert(callee, current);
                queue.push_back(callee);
            }
        }
    }
    None
}
