//! Dead values: the locals whose values never reach anything the shader
//! does. A flow-insensitive def-use graph per function: an assignment to a
//! local makes every local its value reads feed that local; a read anywhere
//! else (an output, a global, a `return`, a condition, a call's argument, an
//! index, an `out` parameter) is a root. A local is live when a root reaches
//! it; the graph over-approximates liveness, so what it calls dead is dead.

use std::collections::{BTreeSet, HashMap, HashSet};

use glsl_lang::visitor::{Host, Visit, Visitor};

use super::ids::{NodeId, NodeSet};
use super::resolve::{root_variable, Resolution, SymbolKind};
use crate::syntax::keywords::Renames;
use crate::syntax::{ast, Span};

/// A local whose value is never used.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct DeadValue {
    /// The local's symbol index.
    pub symbol: usize,
    pub name: String,
    /// Its declaration.
    pub span: Span,
    /// Built-in variables its value (transitively) reads, such as `gl_LightSource`.
    pub builtins: BTreeSet<String>,
}

#[derive(Debug, Clone, Default)]
pub struct DeadValues {
    pub values: Vec<DeadValue>,
    /// Statements whose only effect is to assign dead locals.
    pub statements: NodeSet,
}

struct Graph<'a> {
    resolution: &'a Resolution,
    renames: &'a Renames,
    /// Locals: symbol indices of variables declared in a function (parameters excluded).
    locals: &'a HashSet<usize>,
    feeds: HashMap<usize, BTreeSet<usize>>,
    roots: HashSet<usize>,
    /// Built-ins each local reads directly.
    builtins: HashMap<usize, BTreeSet<String>>,
    /// Locals each "pure" statement assigns, by statement.
    pure_statements: Vec<(NodeId, Vec<usize>)>,
}

/// Locals and built-ins an expression reads.
struct Reads<'a> {
    resolution: &'a Resolution,
    renames: &'a Renames,
    locals: &'a HashSet<usize>,
    found: BTreeSet<usize>,
    builtins: BTreeSet<String>,
    calls: bool,
}

impl Visitor for Reads<'_> {
    fn visit_expr(&mut self, expr: &ast::Expr) -> Visit {
        match &expr.content {
            ast::ExprData::Variable(name) => match self.resolution.symbol_used(name).as_ref() {
                Some(index) if self.locals.contains(index) => {
                    self.found.insert(*index);
                }
                Some(_) => {}
                None => {
                    let original = self.renames.original(&name.0);
                    if original.starts_with("gl_") {
                        self.builtins.insert(original.to_owned());
                    }
                }
            },
            ast::ExprData::FunCall(..) => self.calls = true,
            _ => {}
        }
        Visit::Children
    }
}

impl Graph<'_> {
    fn reads<T: Host>(&self, node: &T) -> (BTreeSet<usize>, BTreeSet<String>, bool) {
        let mut reads = Reads {
            resolution: self.resolution,
            renames: self.renames,
            locals: self.locals,
            found: BTreeSet::new(),
            builtins: BTreeSet::new(),
            calls: false,
        };
        node.visit(&mut reads);
        (reads.found, reads.builtins, reads.calls)
    }

    fn root_all<T: Host>(&mut self, node: &T) {
        let (found, _, _) = self.reads(node);
        self.roots.extend(found);
    }

    /// `target = value` (or `target op= value`): `value` feeds the target's
    /// local, or is a root when the target is not a local.
    fn assign(
        &mut self,
        target: &ast::Expr,
        value: Option<&ast::Expr>,
        compound: bool,
    ) -> Option<usize> {
        let local = root_variable(target)
            .and_then(|name| self.resolution.symbol_used(name))
            .filter(|i| self.locals.contains(i));
        let Some(local) = local else {
            self.root_all(target);
            if let Some(value) = value {
                self.root_all(value);
            }
            return None;
        };
        // Indices in the target (`a[i] = ...`) feed the local too.
        let (mut found, mut builtins, _) = self.reads(target);
        if !compound {
            found.remove(&local);
        }
        if let Some(value) = value {
            let (more, more_builtins, _) = self.reads(value);
            found.extend(more);
            builtins.extend(more_builtins);
        }
        for source in found {
            self.feeds.entry(source).or_default().insert(local);
        }
        self.builtins.entry(local).or_default().extend(builtins);
        Some(local)
    }

    fn expression_statement(&mut self, statement: &ast::Statement, expr: &ast::Expr) {
        match &expr.content {
            ast::ExprData::Assignment(target, op, value) => {
                let compound = !matches!(op.content, ast::AssignmentOpData::Equal);
                if let Some(local) = self.assign(target, Some(value), compound) {
                    let (_, _, calls) = self.reads(&**value);
                    if !calls {
                        self.pure_statements
                            .push((NodeId::of(statement), vec![local]));
                    }
                }
            }
            ast::ExprData::PostInc(target) | ast::ExprData::PostDec(target) => {
                self.assign(target, None, true);
            }
            ast::ExprData::Unary(op, target)
                if matches!(op.content, ast::UnaryOpData::Inc | ast::UnaryOpData::Dec) =>
            {
                self.assign(target, None, true);
            }
            _ => self.root_all(expr),
        }
    }

    fn declaration(&mut self, statement: Option<&ast::Statement>, declaration: &ast::Declaration) {
        let ast::DeclarationData::InitDeclaratorList(list) = &declaration.content else {
            return;
        };
        let mut assigned = Vec::new();
        let mut pure = true;
        let heads = std::iter::once((list.head.name.as_ref(), list.head.initializer.as_ref()))
            .chain(
                list.tail
                    .iter()
                    .map(|t| (Some(&t.ident.ident), t.initializer.as_ref())),
            );
        for (name, initializer) in heads.collect::<Vec<_>>() {
            let (Some(name), Some(initializer)) = (name, initializer) else {
                continue;
            };
            let Some(local) = self
                .resolution
                .symbol_declared(name)
                .filter(|i| self.locals.contains(i))
            else {
                self.root_all(initializer);
                continue;
            };
            let (found, builtins, calls) = self.reads(initializer);
            pure &= !calls;
            for source in found {
                self.feeds.entry(source).or_default().insert(local);
            }
            self.builtins.entry(local).or_default().extend(builtins);
            assigned.push(local);
        }
        if let (Some(statement), true, false) = (statement, pure, assigned.is_empty()) {
            self.pure_statements.push((NodeId::of(statement), assigned));
        }
    }

    fn statement(&mut self, statement: &ast::Statement) {
        use ast::StatementData as S;
        match &statement.content {
            S::Declaration(declaration) => self.declaration(Some(statement), declaration),
            S::Expression(expression) => {
                if let Some(expr) = &expression.0 {
                    self.expression_statement(statement, expr);
                }
            }
            S::Compound(compound) => {
                for s in &compound.statement_list {
                    self.statement(s);
                }
            }
            S::Selection(selection) => {
                self.root_all(&*selection.cond);
                match &selection.rest.content {
                    ast::SelectionRestStatementData::Statement(then) => self.statement(then),
                    ast::SelectionRestStatementData::Else(then, otherwise) => {
                        self.statement(then);
                        self.statement(otherwise);
                    }
                }
            }
            S::Switch(switch) => {
                self.root_all(&*switch.head);
                for s in &switch.body {
                    self.statement(s);
                }
            }
            S::Iteration(iteration) => match &iteration.content {
                ast::IterationStatementData::While(condition, body) => {
                    self.condition(condition);
                    self.statement(body);
                }
                ast::IterationStatementData::DoWhile(body, condition) => {
                    self.statement(body);
                    self.root_all(&**condition);
                }
                ast::IterationStatementData::For(init, rest, body) => {
                    match &init.content {
                        ast::ForInitStatementData::Declaration(d) => self.declaration(None, d),
                        ast::ForInitStatementData::Expression(Some(e)) => {
                            self.expression_statement(statement, e)
                        }
                        ast::ForInitStatementData::Expression(None) => {}
                    }
                    if let Some(condition) = &rest.condition {
                        self.condition(condition);
                    }
                    if let Some(post) = &rest.post_expr {
                        self.expression_statement(statement, post);
                    }
                    self.statement(body);
                }
            },
            S::Jump(jump) => {
                if let ast::JumpStatementData::Return(Some(value)) = &jump.content {
                    self.root_all(&**value);
                }
            }
            S::CaseLabel(_) => self.root_all(statement),
        }
    }

    fn condition(&mut self, condition: &ast::Condition) {
        match &condition.content {
            ast::ConditionData::Expr(e) => self.root_all(e),
            ast::ConditionData::Assignment(_, _, initializer) => self.root_all(initializer),
        }
    }
}

/// The dead locals of every function of a shader.
pub fn analyse(
    unit: &ast::TranslationUnit,
    resolution: &Resolution,
    renames: &Renames,
) -> DeadValues {
    let locals: HashSet<usize> = resolution
        .symbols
        .iter()
        .enumerate()
        .filter(|(i, s)| {
            s.depth > 0
                && s.kind == SymbolKind::Variable
                && !resolution.defined_parameters.contains(i)
                && !s.name.starts_with('_')
        })
        .map(|(i, _)| i)
        .collect();
    let mut graph = Graph {
        resolution,
        renames,
        locals: &locals,
        feeds: HashMap::new(),
        roots: HashSet::new(),
        builtins: HashMap::new(),
        pure_statements: Vec::new(),
    };
    for external in &unit.0 {
        if let ast::ExternalDeclarationData::FunctionDefinition(f) = &external.content {
            for statement in &f.statement.statement_list {
                graph.statement(statement);
            }
        }
    }
    // Live: reachable backwards from the roots (a local that feeds a live local is live).
    let mut fed_by: HashMap<usize, Vec<usize>> = HashMap::new();
    for (source, targets) in &graph.feeds {
        for target in targets {
            fed_by.entry(*target).or_default().push(*source);
        }
    }
    let mut live: HashSet<usize> = HashSet::new();
    let mut stack: Vec<usize> = graph.roots.iter().copied().collect();
    while let Some(local) = stack.pop() {
        if live.insert(local) {
            stack.extend(fed_by.get(&local).into_iter().flatten().copied());
        }
    }
    // Only locals named after their declaration (the others are `unused-variable`'s).
    let named: HashSet<usize> = resolution.uses.values().copied().collect();
    let mut values = Vec::new();
    for &local in &locals {
        if live.contains(&local) || !named.contains(&local) {
            continue;
        }
        // The built-ins that flow into it.
        let mut builtins = BTreeSet::new();
        let mut seen = HashSet::new();
        let mut stack = vec![local];
        while let Some(l) = stack.pop() {
            if !seen.insert(l) {
                continue;
            }
            builtins.extend(graph.builtins.get(&l).into_iter().flatten().cloned());
            stack.extend(fed_by.get(&l).into_iter().flatten().copied());
        }
        let symbol = &resolution.symbols[local];
        values.push(DeadValue {
            symbol: local,
            name: symbol.name.clone(),
            span: symbol.span,
            builtins,
        });
    }
    values.sort_by_key(|v| v.span.start);
    let all_dead = |assigned: &Vec<usize>| assigned.iter().all(|l| !live.contains(l));
    let statements = graph
        .pure_statements
        .iter()
        .filter(|(_, assigned)| all_dead(assigned))
        .map(|(node, _)| *node)
        .collect();
    DeadValues { values, statements }
}
