//! Definite assignment and reachability over the structured tree of each
//! function: which locals are read before any value reaches them, and which
//! non-`void` functions can reach their end without a `return`.
//!
//! The analysis follows the statements, not a control-flow graph: `if`
//! branches meet at their end, loops are assumed to run zero times (once for
//! `do`-`while` and for a `for` whose literal bounds make it run), `break`
//! states meet after the loop, `return`, `discard` and `continue` end a path.
//! A write to any part of a variable (an element, a component) counts as a
//! write of all of it, so that what is reported is never assigned at all on
//! the paths that reach the read.
//!
//! Only what the text proves is reported. A read that a condition guards,
//! when that condition came after the `if`, loop or `switch` that assigned the
//! variable on some paths only, is not reported (the conditions may be the
//! same); nor is a read guarded inside a loop that assigns the variable later
//! in its body (a later trip reads the earlier trip's value), unless the
//! variable is declared inside that loop. An `inout` parameter of a user
//! function whose body assigns it before any read is written, not read, by a
//! call.

use std::collections::{HashMap, HashSet};

use super::builtins::builtins;
use super::resolve::{node_span, Resolution};
use crate::syntax::ast;
use crate::syntax::keywords::Renames;
use crate::syntax::Span;

/// A read of a local that no assignment reaches on at least one path.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct UninitialisedRead {
    pub name: String,
    pub span: Span,
    pub declared: Span,
    /// The `if`, loop or `switch` after which the variable is assigned on some
    /// paths only, when there is one.
    pub partly_at: Option<Span>,
}

/// A non-`void` function whose end some path reaches.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct MissingReturn {
    pub function: String,
    pub name_span: Span,
    /// The last statement of the body, through which control falls off the end
    /// (`None` for an empty body).
    pub last: Option<Span>,
}

#[derive(Debug, Clone, Default)]
pub struct Findings {
    pub uninitialised: Vec<UninitialisedRead>,
    pub missing_returns: Vec<MissingReturn>,
}

/// The variables assigned on every path to a point; `None` where no path arrives.
type State = Option<HashSet<usize>>;

fn meet(a: State, b: State) -> State {
    match (a, b) {
        (None, other) | (other, None) => other,
        (Some(a), Some(b)) => Some(a.intersection(&b).copied().collect()),
    }
}

pub fn analyse(
    unit: &ast::TranslationUnit,
    resolution: &Resolution,
    renames: &Renames,
) -> Findings {
    let mut directions: HashMap<String, Vec<Vec<(bool, bool)>>> = HashMap::new();
    for prototype in super::resolve::function_prototypes(unit) {
        let list = prototype
            .parameters
            .iter()
            .map(|p| {
                let qualifier = match &p.content {
                    ast::FunctionParameterDeclarationData::Named(q, _)
                    | ast::FunctionParameterDeclarationData::Unnamed(q, _) => q.as_ref(),
                };
                parameter_direction(qualifier)
            })
            .collect();
        directions
            .entry(renames.original(&prototype.name.0).to_owned())
            .or_default()
            .push(list);
    }
    let mut analyser = Analyser {
        resolution,
        renames,
        directions,
        tracked: HashMap::new(),
        partly: HashMap::new(),
        declared_in: HashMap::new(),
        written: Vec::new(),
        loops: Vec::new(),
        pending: Vec::new(),
        depth: 0,
        reported: HashSet::new(),
        breaks: Vec::new(),
        findings: Findings::default(),
    };
    let definitions: Vec<&ast::FunctionDefinition> = unit
        .0
        .iter()
        .filter_map(|external| match &external.content {
            ast::ExternalDeclarationData::FunctionDefinition(definition) => Some(definition),
            _ => None,
        })
        .collect();
    analyser.inout_parameters_read(&definitions);
    for definition in definitions {
        analyser.function(definition);
    }
    analyser.findings
}

/// (reads the argument, writes it) for a parameter qualifier.
pub(crate) fn parameter_direction(qualifier: Option<&ast::TypeQualifier>) -> (bool, bool) {
    let mut direction = (true, false);
    for spec in qualifier.into_iter().flat_map(|q| q.qualifiers.iter()) {
        if let ast::TypeQualifierSpecData::Storage(storage) = &spec.content {
            match storage.content {
                ast::StorageQualifierData::Out => direction = (false, true),
                ast::StorageQualifierData::InOut => direction = (true, true),
                _ => {}
            }
        }
    }
    direction
}

/// Whether a `for` loop's body runs at least once: `for (int i = A; i < B; ...)`
/// (or `<=`, `>`, `>=`, `!=`) with integer literals for which the condition holds
/// at the start.
fn runs_once(init: &ast::ForInitStatement, condition: Option<&ast::Condition>) -> bool {
    let ast::ForInitStatementData::Declaration(declaration) = &init.content else {
        return false;
    };
    let ast::DeclarationData::InitDeclaratorList(list) = &declaration.content else {
        return false;
    };
    let literal = |expr: &ast::Expr| match expr.content {
        ast::ExprData::IntConst(n) => Some(i64::from(n)),
        ast::ExprData::UIntConst(n) => Some(i64::from(n)),
        _ => None,
    };
    let (Some(name), Some(initializer)) = (&list.head.name, &list.head.initializer) else {
        return false;
    };
    let ast::InitializerData::Simple(start) = &initializer.content else {
        return false;
    };
    let Some(start) = literal(start) else {
        return false;
    };
    let Some(ast::ConditionData::Expr(condition)) = condition.map(|c| &c.content) else {
        return false;
    };
    let ast::ExprData::Binary(op, left, right) = &condition.content else {
        return false;
    };
    let ast::ExprData::Variable(variable) = &left.content else {
        return false;
    };
    let Some(bound) = literal(right) else {
        return false;
    };
    if variable.0 != name.0 {
        return false;
    }
    match op.content {
        ast::BinaryOpData::Lt => start < bound,
        ast::BinaryOpData::Lte => start <= bound,
        ast::BinaryOpData::Gt => start > bound,
        ast::BinaryOpData::Gte => start >= bound,
        ast::BinaryOpData::NonEqual => start != bound,
        _ => false,
    }
}

struct Analyser<'a> {
    resolution: &'a Resolution,
    renames: &'a Renames,
    directions: HashMap<String, Vec<Vec<(bool, bool)>>>,
    /// Symbol index by the span of its declaration.
    /// Locals declared without a value, by symbol index: where.
    tracked: HashMap<usize, Span>,
    /// How many loops enclose the declaration of each tracked local: a loop
    /// inside the declaration's scope declares a new variable at each trip.
    declared_in: HashMap<usize, usize>,
    /// Where a tracked local became assigned on some paths only (an `if` or a
    /// `switch`), and the branch depth of that statement.
    partly: HashMap<usize, (Span, usize)>,
    /// Every write so far in the function, in the order of the text.
    written: Vec<usize>,
    /// The depth of the body of each enclosing loop, innermost last.
    loops: Vec<usize>,
    /// Reads inside a loop that no assignment before them reaches, with their
    /// symbol and the number of enclosing loops (the outermost ones) in whose
    /// body a condition guards them: a write later in such a loop may reach
    /// the read on a later trip (`if (i > 0) … x; x = …;`), so the read is
    /// reported only if none of those loops writes the variable.
    pending: Vec<(UninitialisedRead, usize, usize)>,
    /// How many branches, loop bodies and `switch` bodies enclose the
    /// statement being analysed.
    depth: usize,
    reported: HashSet<usize>,
    /// The states at the `break`s of each enclosing loop or `switch`.
    breaks: Vec<State>,
    findings: Findings,
}

impl Analyser<'_> {
    fn function(&mut self, definition: &ast::FunctionDefinition) {
        self.function_with(definition, &HashMap::new());
    }

    /// Analyses a function whose parameters in `unset` (symbol indices) are
    /// treated as locals declared without a value.
    fn function_with(
        &mut self,
        definition: &ast::FunctionDefinition,
        unset: &HashMap<usize, usize>,
    ) {
        self.tracked.clear();
        self.declared_in.clear();
        self.reported.clear();
        self.partly.clear();
        self.written.clear();
        self.loops.clear();
        self.pending.clear();
        self.depth = 0;
        for parameter in &definition.prototype.parameters {
            if let ast::FunctionParameterDeclarationData::Named(_, declarator) = &parameter.content
            {
                let name = &declarator.ident.ident;
                if let Some(index) = self.symbol_declared(name) {
                    if unset.contains_key(&index) {
                        self.tracked.insert(index, node_span(name));
                    }
                }
            }
        }
        let mut state: State = Some(HashSet::new());
        for statement in &definition.statement.statement_list {
            state = self.statement(statement, state);
        }
        let returns_value = !matches!(
            definition.prototype.ty.ty.ty.content,
            ast::TypeSpecifierNonArrayData::Void
        );
        if returns_value && state.is_some() {
            self.findings.missing_returns.push(MissingReturn {
                function: self
                    .renames
                    .original(&definition.prototype.name.0)
                    .to_owned(),
                name_span: node_span(&definition.prototype.name),
                last: definition.statement.statement_list.last().map(node_span),
            });
        }
    }

    /// Finds the `inout` parameters of user functions that the body never
    /// reads before assigning them, and marks them as written only in the
    /// directions, so that passing a local without a value to one (a function
    /// that fills two matrices through `inout`) is not a read of that local.
    fn inout_parameters_read(&mut self, definitions: &[&ast::FunctionDefinition]) {
        let mut unread: Vec<(String, usize, usize)> = Vec::new();
        for definition in definitions {
            let parameters = &definition.prototype.parameters;
            let mut inout = HashMap::new();
            for (i, parameter) in parameters.iter().enumerate() {
                let ast::FunctionParameterDeclarationData::Named(qualifier, declarator) =
                    &parameter.content
                else {
                    continue;
                };
                if parameter_direction(qualifier.as_ref()) != (true, true) {
                    continue;
                }
                if let Some(index) = self.symbol_declared(&declarator.ident.ident) {
                    inout.insert(index, i);
                }
            }
            if inout.is_empty() {
                continue;
            }
            self.function_with(definition, &inout);
            let read: HashSet<usize> = std::mem::take(&mut self.findings.uninitialised)
                .iter()
                .filter_map(|r| {
                    inout
                        .iter()
                        .find(|(&index, _)| self.tracked.get(&index) == Some(&r.declared))
                        .map(|(_, &i)| i)
                })
                .collect();
            self.findings = Findings::default();
            let name = self
                .renames
                .original(&definition.prototype.name.0)
                .to_owned();
            for &i in inout.values() {
                if !read.contains(&i) {
                    unread.push((name.clone(), parameters.len(), i));
                }
            }
        }
        for (name, count, i) in unread {
            for overload in self.directions.get_mut(&name).into_iter().flatten() {
                if overload.len() == count {
                    overload[i] = (false, true);
                }
            }
        }
    }

    /// Records the assignments of `before` that `after` lost at `at`.
    fn note_partial(&mut self, branches: &[&State], at: Span) {
        let mut any = HashSet::new();
        let mut all: Option<HashSet<usize>> = None;
        for state in branches.iter().copied().flatten() {
            any.extend(state.iter().copied());
            all = Some(match all {
                None => state.clone(),
                Some(all) => all.intersection(state).copied().collect(),
            });
        }
        let all = all.unwrap_or_default();
        for index in any.difference(&all) {
            self.partly.entry(*index).or_insert((at, self.depth));
        }
    }

    fn statement(&mut self, statement: &ast::Statement, state: State) -> State {
        state.as_ref()?;
        match &statement.content {
            ast::StatementData::Declaration(declaration) => self.declaration(declaration, state),
            ast::StatementData::Expression(expression) => match &expression.0 {
                Some(expr) => self.expr(expr, state),
                None => state,
            },
            ast::StatementData::Selection(selection) => {
                let state = self.expr(&selection.cond, state);
                match &selection.rest.content {
                    ast::SelectionRestStatementData::Statement(then) => {
                        let after_then = self.branch(then, state.clone());
                        self.note_partial(&[&after_then, &state], node_span(statement));
                        meet(after_then, state)
                    }
                    ast::SelectionRestStatementData::Else(then, otherwise) => {
                        let after_then = self.branch(then, state.clone());
                        let after_else = self.branch(otherwise, state);
                        self.note_partial(&[&after_then, &after_else], node_span(statement));
                        meet(after_then, after_else)
                    }
                }
            }
            ast::StatementData::Switch(switch) => {
                let entry = self.expr(&switch.head, state);
                self.breaks.push(None);
                let mut current: State = None;
                let mut has_default = false;
                let mut ends = Vec::new();
                for statement in &switch.body {
                    if let ast::StatementData::CaseLabel(label) = &statement.content {
                        has_default |= matches!(label.content, ast::CaseLabelData::Def);
                        current = meet(current, entry.clone());
                        continue;
                    }
                    current = self.branch(statement, current);
                }
                let broken = self.breaks.pop().flatten();
                ends.push(current);
                ends.push(broken);
                if !has_default {
                    ends.push(entry);
                }
                let refs: Vec<&State> = ends.iter().collect();
                self.note_partial(&refs, node_span(statement));
                ends.into_iter().fold(None, meet)
            }
            ast::StatementData::Iteration(iteration) => {
                self.iteration(node_span(statement), iteration, state)
            }
            ast::StatementData::Jump(jump) => match &jump.content {
                ast::JumpStatementData::Return(Some(value)) => {
                    self.expr(value, state);
                    None
                }
                ast::JumpStatementData::Break => {
                    if let Some(top) = self.breaks.last_mut() {
                        *top = meet(top.take(), state);
                    }
                    None
                }
                _ => None,
            },
            ast::StatementData::Compound(compound) => {
                let mut state = state;
                for statement in &compound.statement_list {
                    state = self.statement(statement, state);
                }
                state
            }
            ast::StatementData::CaseLabel(_) => state,
        }
    }

    /// A statement that runs only on some paths: an arm of an `if`, a
    /// statement of a `switch`, a loop body.
    fn branch(&mut self, statement: &ast::Statement, state: State) -> State {
        self.depth += 1;
        let state = self.statement(statement, state);
        self.depth -= 1;
        state
    }

    fn iteration(&mut self, at: Span, iteration: &ast::IterationStatement, state: State) -> State {
        let start = self.written.len();
        self.loops.push(self.depth + 1);
        let state = self.loop_statement(at, iteration, state);
        self.loops.pop();
        let in_loop: HashSet<usize> = self.written[start..].iter().copied().collect();
        let level = self.loops.len();
        // Reads guarded inside this loop that a write in the loop may reach.
        let declared_in = &self.declared_in;
        self.pending.retain(|(_, index, guarded)| {
            let outside = declared_in.get(index).is_none_or(|&loops| loops <= level);
            !(level < *guarded && outside && in_loop.contains(index))
        });
        if self.loops.is_empty() {
            for (read, index, _) in std::mem::take(&mut self.pending) {
                if self.reported.insert(index) {
                    self.findings.uninitialised.push(read);
                }
            }
        }
        state
    }

    fn loop_statement(
        &mut self,
        at: Span,
        iteration: &ast::IterationStatement,
        state: State,
    ) -> State {
        let always = |condition: Option<&ast::Condition>| match condition.map(|c| &c.content) {
            None => true,
            Some(ast::ConditionData::Expr(expr)) => {
                matches!(expr.content, ast::ExprData::BoolConst(true))
            }
            Some(_) => false,
        };
        self.breaks.push(None);
        let after = match &iteration.content {
            ast::IterationStatementData::While(condition, body) => {
                let state = self.condition(condition, state);
                let end = self.branch(body, state.clone());
                self.note_partial(&[&end, &state], at);
                if always(Some(condition)) {
                    None
                } else {
                    state
                }
            }
            ast::IterationStatementData::DoWhile(body, condition) => {
                let end = self.branch(body, state);
                let end = self.expr(condition, end);
                if matches!(condition.content, ast::ExprData::BoolConst(true)) {
                    None
                } else {
                    end
                }
            }
            ast::IterationStatementData::For(init, rest, body) => {
                let state = match &init.content {
                    ast::ForInitStatementData::Declaration(declaration) => {
                        self.declaration(declaration, state)
                    }
                    ast::ForInitStatementData::Expression(Some(expr)) => self.expr(expr, state),
                    ast::ForInitStatementData::Expression(None) => state,
                };
                let state = match &rest.condition {
                    Some(condition) => self.condition(condition, state),
                    None => state,
                };
                let end = self.branch(body, state.clone());
                if let Some(post) = &rest.post_expr {
                    self.expr(post, end.clone());
                }
                if always(rest.condition.as_ref()) {
                    None
                } else if runs_once(init, rest.condition.as_ref()) {
                    end
                } else {
                    self.note_partial(&[&end, &state], at);
                    state
                }
            }
        };
        let broken = self.breaks.pop().flatten();
        meet(after, broken)
    }

    fn condition(&mut self, condition: &ast::Condition, state: State) -> State {
        match &condition.content {
            ast::ConditionData::Expr(expr) => self.expr(expr, state),
            ast::ConditionData::Assignment(_, name, initializer) => {
                let state = self.initializer(initializer, state);
                self.assign_name(name, state)
            }
        }
    }

    fn declaration(&mut self, declaration: &ast::Declaration, state: State) -> State {
        let ast::DeclarationData::InitDeclaratorList(list) = &declaration.content else {
            return state;
        };
        let mut state = state;
        let mut declarators = Vec::new();
        if let Some(name) = &list.head.name {
            declarators.push((name, list.head.initializer.as_ref()));
        }
        for rest in &list.tail {
            declarators.push((&rest.ident.ident, rest.initializer.as_ref()));
        }
        for (name, initializer) in declarators {
            match initializer {
                Some(initializer) => {
                    state = self.initializer(initializer, state);
                    state = self.assign_name(name, state);
                }
                None => {
                    if let Some(index) = self.symbol_declared(name) {
                        self.tracked.insert(index, node_span(name));
                        self.declared_in.insert(index, self.loops.len());
                    }
                }
            }
        }
        state
    }

    fn initializer(&mut self, initializer: &ast::Initializer, state: State) -> State {
        match &initializer.content {
            ast::InitializerData::Simple(expr) => self.expr(expr, state),
            ast::InitializerData::List(items) => items
                .iter()
                .fold(state, |state, item| self.initializer(item, state)),
        }
    }

    fn symbol_declared(&self, name: &ast::Identifier) -> Option<usize> {
        self.resolution.symbol_declared(name)
    }

    fn assign_name(&mut self, name: &ast::Identifier, state: State) -> State {
        let mut state = state;
        if let (Some(index), Some(set)) = (self.symbol_declared(name), state.as_mut()) {
            set.insert(index);
            self.written.push(index);
        }
        state
    }

    /// The variable an l-value writes, after evaluating the indices inside it.
    fn write_target(&mut self, target: &ast::Expr, state: State) -> (State, Option<usize>) {
        match &target.content {
            ast::ExprData::Variable(name) => (state, self.resolution.symbol_used(name)),
            ast::ExprData::Bracket(base, index) => {
                let state = self.expr(index, state);
                self.write_target(base, state)
            }
            ast::ExprData::Dot(base, _) => self.write_target(base, state),
            _ => (self.expr(target, state), None),
        }
    }

    /// Marks the variable of an l-value whose indices were already evaluated as
    /// written. It evaluates nothing: evaluating the target again at each
    /// level would make `------x` exponential.
    fn write(&mut self, target: &ast::Expr, mut state: State) -> State {
        if let (Some(index), Some(set)) = (self.written_variable(target), state.as_mut()) {
            set.insert(index);
            self.written.push(index);
        }
        state
    }

    /// The variable an l-value names, through its indices and fields.
    fn written_variable(&self, target: &ast::Expr) -> Option<usize> {
        let mut target = target;
        loop {
            match &target.content {
                ast::ExprData::Variable(name) => return self.resolution.symbol_used(name),
                ast::ExprData::Bracket(base, _) | ast::ExprData::Dot(base, _) => target = base,
                _ => return None,
            }
        }
    }

    fn read(&mut self, name: &ast::Identifier, state: &State) {
        let Some(set) = state else { return };
        let span = node_span(name);
        let Some(index) = self.resolution.symbol_used(name) else {
            return;
        };
        let Some(&declared) = self.tracked.get(&index) else {
            return;
        };
        if set.contains(&index) {
            return;
        }
        let partly = self.partly.get(&index).copied();
        // A read under a condition that came after the partial assignment may
        // be guarded by the same condition (`if (a || b) x = …; if (a) … x`,
        // `while (…) a[count++] = …; for (i < count) … a[i]`): the unassigned
        // path is then not known to reach it.
        if partly.is_some_and(|(_, depth)| self.depth > depth) {
            return;
        }
        if self.reported.contains(&index) {
            return;
        }
        let read = UninitialisedRead {
            name: self.renames.original(&name.0).to_owned(),
            span,
            declared,
            partly_at: partly.map(|(at, _)| at),
        };
        // The enclosing loops in whose body a condition guards this read: the
        // outermost ones, since bodies nest.
        let guarded = self.loops.iter().filter(|&&body| self.depth > body).count();
        if guarded == 0 {
            self.reported.insert(index);
            self.findings.uninitialised.push(read);
        } else {
            self.pending.push((read, index, guarded));
        }
    }

    /// Whether argument `i` of a call to `name` with `count` arguments is
    /// written (an `out` or `inout` parameter of some overload), and whether it is read.
    fn argument_direction(&self, name: &str, i: usize, count: usize) -> (bool, bool) {
        if let Some(overloads) = self.directions.get(name) {
            let matching: Vec<(bool, bool)> = overloads
                .iter()
                .filter(|o| o.len() == count)
                .filter_map(|o| o.get(i).copied())
                .collect();
            if !matching.is_empty() {
                let writes = matching.iter().any(|d| d.1);
                let only_out = matching.iter().all(|d| !d.0);
                return (!only_out, writes);
            }
        }
        let mut writes = false;
        let mut reads = false;
        for row in builtins().function_rows(name) {
            if row.params.len() != count {
                continue;
            }
            if let Some((r, w)) = row.parameter_direction(i) {
                reads |= r;
                writes |= w;
            }
        }
        (reads || !writes, writes)
    }

    fn expr(&mut self, expr: &ast::Expr, state: State) -> State {
        state.as_ref()?;
        match &expr.content {
            ast::ExprData::Variable(name) => {
                self.read(name, &state);
                state
            }
            ast::ExprData::IntConst(_)
            | ast::ExprData::UIntConst(_)
            | ast::ExprData::BoolConst(_)
            | ast::ExprData::FloatConst(_)
            | ast::ExprData::DoubleConst(_) => state,
            ast::ExprData::Unary(op, operand) => {
                let state = self.expr(operand, state);
                if matches!(op.content, ast::UnaryOpData::Inc | ast::UnaryOpData::Dec) {
                    self.write(operand, state)
                } else {
                    state
                }
            }
            ast::ExprData::PostInc(operand) | ast::ExprData::PostDec(operand) => {
                let state = self.expr(operand, state);
                self.write(operand, state)
            }
            ast::ExprData::Binary(op, left, right) => {
                let state = self.expr(left, state);
                if matches!(op.content, ast::BinaryOpData::And | ast::BinaryOpData::Or) {
                    // The right operand may not run: its writes are not definite.
                    let after = self.expr(right, state.clone());
                    meet(after, state)
                } else {
                    self.expr(right, state)
                }
            }
            ast::ExprData::Ternary(condition, yes, no) => {
                let state = self.expr(condition, state);
                let a = self.expr(yes, state.clone());
                let b = self.expr(no, state);
                meet(a, b)
            }
            ast::ExprData::Assignment(target, op, value) => {
                let state = self.expr(value, state);
                let state = if matches!(op.content, ast::AssignmentOpData::Equal) {
                    // Only the indices inside the target are read.
                    self.write_target(target, state).0
                } else {
                    self.expr(target, state)
                };
                self.write(target, state)
            }
            ast::ExprData::Bracket(base, index) => {
                let state = self.expr(base, state);
                self.expr(index, state)
            }
            ast::ExprData::Dot(base, _) => self.expr(base, state),
            ast::ExprData::FunCall(function, arguments) => {
                let name = match &function.content {
                    ast::FunIdentifierData::Expr(callee) => match &callee.content {
                        ast::ExprData::Variable(name) => {
                            Some(self.renames.original(&name.0).to_owned())
                        }
                        // `a.length()` reads nothing of `a`'s value.
                        ast::ExprData::Dot(_, method) if method.0 == "length" => return state,
                        _ => None,
                    },
                    ast::FunIdentifierData::TypeSpecifier(_) => None,
                };
                let mut state = state;
                let mut written = Vec::new();
                for (i, argument) in arguments.iter().enumerate() {
                    let (reads, writes) = match &name {
                        Some(name) => self.argument_direction(name, i, arguments.len()),
                        None => (true, false),
                    };
                    if reads {
                        state = self.expr(argument, state);
                    } else {
                        // Indices inside an `out` argument are still read.
                        let (s, _) = self.write_target(argument, state);
                        state = s;
                    }
                    if writes {
                        written.push(argument);
                    }
                }
                for argument in written {
                    state = self.write(argument, state);
                }
                state
            }
            ast::ExprData::Comma(left, right) => {
                let state = self.expr(left, state);
                self.expr(right, state)
            }
        }
    }
}
