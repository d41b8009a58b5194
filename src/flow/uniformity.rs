//! Uniformity: for every value and every point of control of each function,
//! whether it may differ between the invocations that execute together, and
//! why (GLSL 4.60 §3.8.2 "Dynamically Uniform Expressions and Uniform Control
//! Flow").
//!
//! The analysis walks the structured tree, as `sema::definite` does: the two
//! sides of an `if` or `switch` meet at its end (the operands of `?:`, `&&`
//! and `||` run under their condition's control), a loop's body
//! is walked again until the non-uniform set stops growing (a loop nested `n`
//! deep is walked at most a few times per enclosing walk), and a `return` or
//! `discard` under non-uniform control makes the rest of the function
//! non-uniform, a `break` or `continue` the rest of its loop. Control flow
//! reconverges after every `if`, `switch` and loop, as the specification says.
//!
//! Every non-uniform value carries a [`CauseId`] into [`Analysis::causes`]:
//! the chain back to its source ("control flow depends on a possibly
//! non-uniform value" → "`t` is non-uniform because it is read from the input
//! `vUV`"). Functions are summarised once, callees first: their return value,
//! `out` parameters, the globals they write and their restricted operations
//! depend on which parameters are non-uniform (a bit per parameter), and are
//! instantiated at each call. A restricted operation whose control is
//! non-uniform inside its own function is recorded there; one that is
//! non-uniform only because of a caller is recorded at the call. The
//! per-statement facts (branches, loops, jumps) of a function are made
//! non-uniform, after every call is known, where they depend on a parameter
//! that some call passes a non-uniform argument for: a loop in a helper that
//! `main` calls with per-fragment values exits at a different trip in each
//! invocation.

use std::collections::{BTreeMap, HashMap, HashSet};

use super::tables::{uniformity_tables, OperationKind};
use crate::sema::builtins::builtins;
use crate::sema::ids::{NodeId, Recorded};
use crate::sema::qualifiers::Storage;
use crate::sema::resolve::{node_span, root_variable, Resolution, SymbolKind};
use crate::syntax::ast;
use crate::syntax::keywords::Renames;
use crate::syntax::Span;

/// An index into [`Analysis::causes`].
pub type CauseId = usize;

/// One step of a cause chain.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Cause {
    pub span: Span,
    pub kind: CauseKind,
    /// The step this one follows from.
    pub from: Option<CauseId>,
}

#[derive(Debug, Clone, PartialEq, Eq)]
pub enum CauseKind {
    /// A user-declared `in`, `varying` or `attribute` variable (span: its declaration).
    Input { name: String },
    /// A built-in input that differs between invocations (span: a use).
    Builtin { name: String, why: String },
    /// A `buffer` or `shared` variable, which other invocations may write.
    Memory { name: String, storage: &'static str },
    /// A built-in function whose result differs between invocations (atomics, image loads).
    SourceCall { function: String, why: String },
    /// A variable assigned a non-uniform value, or assigned in non-uniform control flow.
    Variable { name: String },
    /// A condition whose value is possibly non-uniform (span: the condition).
    Condition,
    /// A `return`, `discard`, `break` or `continue` that only some invocations take.
    Exit { keyword: &'static str },
    /// The result (or an `out` argument) of a call to a user function.
    Result { function: String },
    /// An argument that makes control flow inside the called function non-uniform.
    Argument { function: String },
}

/// A call that needs uniform control flow, with the verdict.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Operation {
    pub kind: OperationKind,
    /// The built-in called (`barrier`, `dFdx`, `texture`...).
    pub name: String,
    /// Where it is reported: the call of the built-in, or the call of the user
    /// function that reaches it from non-uniform control flow.
    pub span: Span,
    /// For a report at a user call: the built-in call inside the callee, and
    /// the function it is in.
    pub inner: Option<(Span, String)>,
    /// For a report at a user call: the function called there.
    pub callee: Option<String>,
    /// For a report at a user call: the condition in a callee through which
    /// its control flow depends on the call's arguments.
    pub condition: Option<Span>,
    /// The function that contains `span`.
    pub function: String,
    /// Why control flow is non-uniform there; `None` when it is uniform.
    pub control: Option<CauseId>,
}

/// What is known at one statement (for `glint debug uniformity`).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct StatementFact {
    /// The statement.
    pub node: NodeId,
    pub span: Span,
    pub function: String,
    /// Why control flow is non-uniform when the statement runs; `None`: uniform.
    pub control: Option<CauseId>,
    /// The value of the condition or of the variables the statement assigns.
    pub values: Vec<(String, Option<CauseId>)>,
    /// The parameters of the function (a bit per position) on which `control`
    /// and each of `values` also depend; once every call is known, those that
    /// some call passes a non-uniform argument for make them non-uniform.
    pub params: (u64, Vec<u64>),
}

#[derive(Debug, Clone, Default)]
pub struct Analysis {
    pub causes: Vec<Cause>,
    /// Every restricted operation, in source order.
    pub operations: Vec<Operation>,
    /// One fact per statement, in source order; empty unless asked for.
    pub statements: Vec<StatementFact>,
}

impl Analysis {
    /// The steps of a cause chain, each with the text that explains it.
    pub fn chain(&self, start: CauseId) -> Vec<(Span, String)> {
        let mut steps = Vec::new();
        let mut seen = HashSet::new();
        let mut current = Some(start);
        while let Some(id) = current {
            if !seen.insert(id) || steps.len() >= 8 {
                break;
            }
            let cause = &self.causes[id];
            current = cause.from;
            let text = match &cause.kind {
                CauseKind::Condition => {
                    "control flow depends on a possibly non-uniform value".to_owned()
                }
                CauseKind::Exit { keyword } => format!(
                    "some invocations may take this `{keyword}`, so the code after it runs in non-uniform control flow"
                ),
                CauseKind::Variable { name } => {
                    let reason = cause.from.map(|from| self.reason(from));
                    // The reason names the source, or the call: no step of its own.
                    if let Some(from) = cause.from {
                        match &self.causes[from].kind {
                            kind if kind.is_source() => current = None,
                            CauseKind::Result { .. } => current = self.causes[from].from,
                            _ => {}
                        }
                    }
                    format!(
                        "`{name}` is non-uniform because {}",
                        reason.unwrap_or_else(|| "it is assigned a non-uniform value".into())
                    )
                }
                CauseKind::Result { function } => {
                    format!("the value computed by `{function}` here is possibly non-uniform")
                }
                CauseKind::Argument { function } => format!(
                    "control flow in `{function}` depends on this argument, which is possibly non-uniform"
                ),
                source => self.source_text(source),
            };
            steps.push((cause.span, text));
        }
        steps
    }

    fn source_text(&self, kind: &CauseKind) -> String {
        match kind {
            CauseKind::Input { name } => {
                format!("`{name}` is an input, which may differ between invocations")
            }
            CauseKind::Builtin { name, why } => format!("`{name}` {why}"),
            CauseKind::Memory { name, storage } => format!(
                "`{name}` is a {} variable, which other invocations may write",
                storage
            ),
            CauseKind::SourceCall { function, why } => format!("`{function}` {why}"),
            _ => String::new(),
        }
    }

    /// "it is read from the input `vUV`": why a variable assigned from `from` is non-uniform.
    fn reason(&self, from: CauseId) -> String {
        match &self.causes[from].kind {
            CauseKind::Input { name } => format!("it is read from the input `{name}`"),
            CauseKind::Builtin { name, why } => format!("it is read from `{name}`, which {why}"),
            CauseKind::Memory { name, storage } => format!(
                "it is read from the {storage} variable `{name}`, which other invocations may write"
            ),
            CauseKind::SourceCall { function, why } => {
                format!("it is the result of `{function}`, which {why}")
            }
            CauseKind::Variable { name } => format!("it is computed from `{name}`"),
            CauseKind::Condition | CauseKind::Exit { .. } | CauseKind::Argument { .. } => {
                "it is assigned in non-uniform control flow".to_owned()
            }
            CauseKind::Result { function } => {
                format!("it is computed from the result of `{function}`")
            }
        }
    }

    /// The non-uniform operations of a kind, in source order.
    pub fn non_uniform(&self, kind: OperationKind) -> impl Iterator<Item = &Operation> {
        self.operations
            .iter()
            .filter(move |op| op.kind == kind && op.control.is_some())
    }
}

impl CauseKind {
    /// A step that starts a chain.
    pub fn is_source(&self) -> bool {
        matches!(
            self,
            CauseKind::Input { .. }
                | CauseKind::Builtin { .. }
                | CauseKind::Memory { .. }
                | CauseKind::SourceCall { .. }
        )
    }
}

/// Runs the analysis over every function of a parsed shader. `statements`
/// asks for the per-statement facts of the debug view.
pub fn analyse(
    unit: &ast::TranslationUnit,
    resolution: &Resolution,
    renames: &Renames,
    statements: bool,
    types: &crate::sema::ids::NodeMap<crate::sema::types::Ty>,
) -> Analysis {
    let graph = crate::sema::calls::call_graph(unit, renames);
    let targets = crate::sema::calls::overload_calls(unit, renames, types).targets;
    analyse_with_calls(
        unit,
        resolution,
        renames,
        statements,
        &graph,
        Some(&targets),
    )
}

/// [`analyse`] with the shader's call graph (`sema::calls::call_graph`)
/// and the definition each call goes to (`sema::calls::OverloadCalls::targets`)
/// computed already: the lint context builds them once for every rule. A
/// call `targets` pins to one overload sees that overload's summary; any
/// other call of a name the shader defines sees the union of its overloads'.
pub fn analyse_with_calls(
    unit: &ast::TranslationUnit,
    resolution: &Resolution,
    renames: &Renames,
    statements: bool,
    graph: &crate::sema::calls::CallGraph,
    targets: Option<&crate::sema::ids::NodeMap<usize>>,
) -> Analysis {
    let definitions: Vec<&ast::FunctionDefinition> = unit
        .0
        .iter()
        .filter_map(|e| match &e.content {
            ast::ExternalDeclarationData::FunctionDefinition(d) => Some(d),
            _ => None,
        })
        .collect();
    let order = callees_first(graph, renames, &definitions);
    let mut shared = Shared {
        resolution,
        renames,
        globals: HashMap::new(),
        summaries: HashMap::new(),
        by_definition: vec![None; definitions.len()],
        targets,
        analysis: Analysis::default(),
        operations: Recorded::default(),
        statements: statements.then(Recorded::default),
        source_causes: HashMap::new(),
        budget: STATEMENT_BUDGET,
        read_only: HashSet::new(),
        arguments: Vec::new(),
    };
    for external in &unit.0 {
        if let ast::ExternalDeclarationData::Declaration(declaration) = &external.content {
            if let ast::DeclarationData::Block(block) = &declaration.content {
                shared.note_read_only(block);
            }
        }
    }
    // Globals are followed flow-insensitively across functions: a global that
    // some function writes a non-uniform value to is non-uniform everywhere.
    // Each round can only add to that set.
    for _round in 0..8 {
        let before: HashSet<usize> = shared.globals.keys().copied().collect();
        shared.summaries.clear();
        shared.by_definition.iter_mut().for_each(|s| *s = None);
        shared.arguments.clear();
        for &index in &order {
            let summary = FunctionAnalyser::run(&mut shared, definitions[index]);
            shared.by_definition[index] = Some(summary.clone());
            shared
                .summaries
                .entry(summary.name.clone())
                .and_modify(|existing: &mut Summary| existing.merge(&summary))
                .or_insert(summary);
        }
        let after: HashSet<usize> = shared.globals.keys().copied().collect();
        if after == before {
            break;
        }
    }
    if shared.budget == 0 {
        return Analysis::default();
    }
    let parameters = parameter_causes(&mut shared);
    let mut analysis = shared.analysis;
    analysis.operations = shared
        .operations
        .into_sorted(|op| (op.span, op.inner.as_ref().map(|(at, _)| *at)));
    analysis.statements = shared
        .statements
        .map(|s| s.into_sorted(|fact| fact.span))
        .unwrap_or_default();
    for fact in &mut analysis.statements {
        let Some(causes) = parameters.get(&fact.function) else {
            continue;
        };
        let through = |bits: u64| {
            (0..causes.len().min(64))
                .filter(|p| bits & (1 << p) != 0)
                .find_map(|p| causes[p])
        };
        if fact.control.is_none() {
            fact.control = through(fact.params.0);
        }
        for (i, (_, value)) in fact.values.iter_mut().enumerate() {
            if value.is_none() {
                *value = fact.params.1.get(i).copied().and_then(through);
            }
        }
    }
    analysis
}

/// For each function, the cause that makes each parameter non-uniform: the
/// first call (in source order) that passes it a non-uniform argument,
/// directly or through the caller's own parameters; `None` where every call
/// passes a uniform one.
fn parameter_causes(shared: &mut Shared<'_>) -> HashMap<String, Vec<Option<CauseId>>> {
    let edges = std::mem::take(&mut shared.arguments);
    // Functions by index, looked up once: every pass visits every edge, and
    // on a chain of calls as long as the pass limit the hashing of names in
    // those visits was a tenth of a big file's check.
    let mut function_index: HashMap<&str, usize> = HashMap::new();
    let mut ends: Vec<(usize, usize)> = Vec::with_capacity(edges.len());
    for edge in &edges {
        let next = function_index.len();
        let callee = *function_index.entry(edge.callee.as_str()).or_insert(next);
        let next = function_index.len();
        let caller = *function_index.entry(edge.caller.as_str()).or_insert(next);
        ends.push((callee, caller));
    }
    let mut causes: Vec<Vec<Option<CauseId>>> = vec![Vec::new(); function_index.len()];
    // Each pass can only fill more entries; a chain of calls needs one pass a step.
    for _pass in 0..=edges.len().min(64) {
        let mut changed = false;
        for (edge, &(callee, caller)) in edges.iter().zip(&ends) {
            let known = causes[callee].get(edge.position).copied().flatten();
            if known.is_some() {
                continue;
            }
            let from = edge.value.cause.or_else(|| {
                let caller = &causes[caller];
                (0..caller.len().min(64))
                    .filter(|p| edge.value.params & (1 << p) != 0)
                    .find_map(|p| caller[p])
            });
            let Some(from) = from else { continue };
            let cause = shared.cause(
                edge.at,
                CauseKind::Argument {
                    function: edge.callee.clone(),
                },
                Some(from),
            );
            let entry = &mut causes[callee];
            if entry.len() <= edge.position {
                entry.resize(edge.position + 1, None);
            }
            entry[edge.position] = Some(cause);
            changed = true;
        }
        if !changed {
            break;
        }
    }
    // Only functions with an entry set, as the callers expect.
    function_index
        .into_iter()
        .filter_map(|(name, index)| {
            let entry = std::mem::take(&mut causes[index]);
            (!entry.is_empty()).then(|| (name.to_owned(), entry))
        })
        .collect()
}

/// Statement visits per shader before the analysis gives up: about a hundred
/// times what the largest shaders of the corpora need.
const STATEMENT_BUDGET: usize = 1_000_000;

/// Indices into `definitions` with every callee before its callers (cycles,
/// which are errors, in any order).
fn callees_first(
    graph: &crate::sema::calls::CallGraph,
    renames: &Renames,
    definitions: &[&ast::FunctionDefinition],
) -> Vec<usize> {
    let mut by_name: HashMap<&str, Vec<usize>> = HashMap::new();
    for (i, d) in definitions.iter().enumerate() {
        by_name
            .entry(renames.original(&d.prototype.name.0))
            .or_default()
            .push(i);
    }
    let mut order = Vec::new();
    let mut done: HashSet<String> = HashSet::new();
    fn visit(
        name: &str,
        graph: &BTreeMap<String, Vec<(String, Span)>>,
        by_name: &HashMap<&str, Vec<usize>>,
        done: &mut HashSet<String>,
        order: &mut Vec<usize>,
        depth: usize,
    ) {
        if depth > 64 || !done.insert(name.to_owned()) {
            return;
        }
        for (callee, _) in graph.get(name).into_iter().flatten() {
            visit(callee, graph, by_name, done, order, depth + 1);
        }
        order.extend(by_name.get(name).into_iter().flatten().copied());
    }
    for d in definitions {
        let name = renames.original(&d.prototype.name.0);
        visit(name, graph, &by_name, &mut done, &mut order, 0);
    }
    order
}

/// A value's uniformity inside a function: non-uniform for a reason of its
/// own (`cause`), or if one of the parameters in `params` is at the call.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
struct Value {
    cause: Option<CauseId>,
    params: u64,
}

impl Value {
    const UNIFORM: Value = Value {
        cause: None,
        params: 0,
    };

    fn join(self, other: Value) -> Value {
        Value {
            cause: self.cause.or(other.cause),
            params: self.params | other.params,
        }
    }

    fn is_uniform(self) -> bool {
        self.cause.is_none() && self.params == 0
    }

    /// What the fixed point compares: whether, not why.
    fn shape(self) -> (bool, u64) {
        (self.cause.is_some(), self.params)
    }
}

/// A restricted operation whose control depends on the caller.
#[derive(Debug, Clone)]
struct PendingOperation {
    kind: OperationKind,
    name: String,
    /// The built-in call, and the function it is in.
    inner: (Span, String),
    /// The built-in call.
    inner_node: NodeId,
    control: Value,
    /// The condition through which `control` depends on parameters.
    condition: Option<Span>,
}

/// A function as its callers see it.
#[derive(Debug, Clone, Default)]
struct Summary {
    name: String,
    returned: Value,
    /// The value of each parameter at the function's exits (used for `out` and `inout`).
    outs: Vec<Value>,
    /// Parameter directions: (reads, writes).
    directions: Vec<(bool, bool)>,
    globals_written: Vec<(usize, Value)>,
    pending: Vec<PendingOperation>,
    /// Control at a `discard` the function may execute.
    discards: Option<Value>,
}

impl Summary {
    /// Overloads share a name; callers see their union.
    fn merge(&mut self, other: &Summary) {
        self.returned = self.returned.join(other.returned);
        for (i, value) in other.outs.iter().enumerate() {
            if i < self.outs.len() {
                self.outs[i] = self.outs[i].join(*value);
            } else {
                self.outs.push(*value);
                self.directions.push(other.directions[i]);
            }
        }
        self.globals_written
            .extend(other.globals_written.iter().copied());
        self.pending.extend(other.pending.iter().cloned());
        self.discards = match (self.discards, other.discards) {
            (Some(a), Some(b)) => Some(a.join(b)),
            (a, b) => a.or(b),
        };
    }
}

struct Shared<'a> {
    resolution: &'a Resolution,
    renames: &'a Renames,
    /// Private globals some function writes a non-uniform value to.
    globals: HashMap<usize, CauseId>,
    /// Each name's overloads' summaries, joined (`Summary::merge`).
    summaries: HashMap<String, Summary>,
    /// Each function definition's own summary, by its index among the
    /// unit's definitions (`None` until it is analysed in this round).
    by_definition: Vec<Option<Summary>>,
    /// The definition each pinned call goes to (`sema::calls::OverloadCalls::targets`).
    targets: Option<&'a crate::sema::ids::NodeMap<usize>>,
    analysis: Analysis,
    /// Keyed by (the call where reported, the inner built-in call): later
    /// walks overwrite earlier ones.
    operations: Recorded<(NodeId, Option<NodeId>), Operation>,
    statements: Option<Recorded<NodeId, StatementFact>>,
    /// One source cause per variable or built-in name.
    source_causes: HashMap<String, CauseId>,
    /// `readonly` buffer variables: no invocation of the shader writes them.
    read_only: HashSet<usize>,
    /// Statement visits left: loops nested very deep re-walk their inner
    /// bodies many times, and past this the analysis gives up (no findings).
    budget: usize,
    /// Every argument of every user call in the last round (with the
    /// per-statement facts only).
    arguments: Vec<ArgumentEdge>,
}

/// An argument passed to a user function's parameter at one call.
struct ArgumentEdge {
    callee: String,
    position: usize,
    /// The argument.
    at: Span,
    caller: String,
    value: Value,
}

impl Shared<'_> {
    fn cause(&mut self, span: Span, kind: CauseKind, from: Option<CauseId>) -> CauseId {
        self.analysis.causes.push(Cause { span, kind, from });
        self.analysis.causes.len() - 1
    }

    fn source(&mut self, key: String, span: Span, kind: CauseKind) -> CauseId {
        if let Some(&id) = self.source_causes.get(&key) {
            return id;
        }
        let id = self.cause(span, kind, None);
        self.source_causes.insert(key, id);
        id
    }

    /// Records the variables of a `readonly` buffer block (or its `readonly` members).
    fn note_read_only(&mut self, block: &ast::Block) {
        let read_only = |qualifier: Option<&ast::TypeQualifier>| {
            qualifier.is_some_and(|q| {
                q.qualifiers.iter().any(|spec| {
                    matches!(&spec.content, ast::TypeQualifierSpecData::Storage(storage)
                        if matches!(storage.content, ast::StorageQualifierData::ReadOnly))
                })
            })
        };
        let whole = read_only(Some(&block.qualifier));
        match &block.identifier {
            Some(instance) => {
                if whole {
                    if let Some(index) = self.resolution.symbol_declared(&instance.ident) {
                        self.read_only.insert(index);
                    }
                }
            }
            None => {
                for field in &block.fields {
                    if whole || read_only(field.qualifier.as_ref()) {
                        for identifier in &field.identifiers {
                            if let Some(index) = self.resolution.symbol_declared(&identifier.ident)
                            {
                                self.read_only.insert(index);
                            }
                        }
                    }
                }
            }
        }
    }

    /// The value a read of a variable or built-in yields before the function writes it.
    fn initial(&mut self, symbol: Option<usize>, name: &str, span: Span) -> Value {
        let Some(index) = symbol else {
            return self.builtin(name, span);
        };
        let resolution = self.resolution;
        let declared = &resolution.symbols[index];
        if declared.depth > 0 {
            return Value::UNIFORM;
        }
        match resolution.storage.get(&index).copied() {
            Some(Storage::In | Storage::Varying | Storage::Attribute) => Value {
                cause: Some(self.source(
                    format!("#{index}"),
                    declared.span,
                    CauseKind::Input {
                        name: declared.name.clone(),
                    },
                )),
                params: 0,
            },
            // What no invocation writes reads the same for all at a uniform index.
            Some(Storage::Buffer) if self.read_only.contains(&index) => Value::UNIFORM,
            Some(storage @ (Storage::Buffer | Storage::Shared)) => Value {
                cause: Some(self.source(
                    format!("#{index}"),
                    declared.span,
                    CauseKind::Memory {
                        name: declared.name.clone(),
                        storage: storage.keyword(),
                    },
                )),
                params: 0,
            },
            Some(Storage::Uniform | Storage::Const) => Value::UNIFORM,
            _ => Value {
                cause: self.globals.get(&index).copied(),
                params: 0,
            },
        }
    }

    fn builtin(&mut self, name: &str, span: Span) -> Value {
        let uniform = match uniformity_tables().input(name) {
            Some(row) => row.uniform.then_some(()).ok_or_else(|| row.why.clone()),
            None => {
                let inputs = builtins()
                    .variable_rows(name)
                    .any(|row| row.storage == "in");
                if inputs {
                    Err("is an input, which may differ between invocations".to_owned())
                } else {
                    Ok(())
                }
            }
        };
        match uniform {
            Ok(()) => Value::UNIFORM,
            Err(why) => Value {
                cause: Some(self.source(
                    name.to_owned(),
                    span,
                    CauseKind::Builtin {
                        name: name.to_owned(),
                        why,
                    },
                )),
                params: 0,
            },
        }
    }
}

/// The state that the two sides of a branch fork and merge.
#[derive(Debug, Clone, Default)]
struct State {
    /// Values of the variables written so far, by symbol index.
    vars: HashMap<usize, Value>,
    /// Values of written built-in variables, by name.
    builtins: HashMap<String, Value>,
    /// A `return` or `discard` some invocations took on a path to here.
    exited: Value,
    /// A `break` some invocations took in the innermost loop or `switch`.
    broken: Value,
    /// A `continue` some invocations took in the innermost loop.
    continued: Value,
}

impl State {
    fn join(&self, other: &State) -> State {
        let mut vars = self.vars.clone();
        for (k, v) in &other.vars {
            let entry = vars.entry(*k).or_default();
            *entry = entry.join(*v);
        }
        let mut builtins = self.builtins.clone();
        for (k, v) in &other.builtins {
            let entry = builtins.entry(k.clone()).or_default();
            *entry = entry.join(*v);
        }
        State {
            vars,
            builtins,
            exited: self.exited.join(other.exited),
            broken: self.broken.join(other.broken),
            continued: self.continued.join(other.continued),
        }
    }

    fn same_shape(&self, other: &State) -> bool {
        let shape = |s: &State| {
            let mut vars: Vec<(usize, (bool, u64))> =
                s.vars.iter().map(|(k, v)| (*k, v.shape())).collect();
            vars.sort_unstable();
            let mut builtins: Vec<(String, (bool, u64))> = s
                .builtins
                .iter()
                .map(|(k, v)| (k.clone(), v.shape()))
                .collect();
            builtins.sort_unstable();
            (
                vars,
                builtins,
                s.exited.shape(),
                s.broken.shape(),
                s.continued.shape(),
            )
        };
        shape(self) == shape(other)
    }
}

struct FunctionAnalyser<'s, 'a> {
    shared: &'s mut Shared<'a>,
    function: String,
    /// Control from the enclosing conditions.
    control: Value,
    /// The parameters by symbol index, in order.
    parameters: Vec<usize>,
    returned: Value,
    outs: Vec<Value>,
    pending: Vec<PendingOperation>,
    discards: Option<Value>,
    globals_written: HashMap<usize, Value>,
    /// Conditions that depend on parameters only, with those parameters.
    param_conditions: Vec<(Span, u64)>,
    /// While a loop's step runs: its control without the body's `return`s
    /// and `discard`s, for the locals it writes.
    local_control: Option<Value>,
    /// The control where each local was declared: a write under that same
    /// control is seen only by the invocations that run the region, so the
    /// region's own condition does not make the value non-uniform.
    declared_under: HashMap<usize, Value>,
}

impl<'s, 'a> FunctionAnalyser<'s, 'a> {
    fn run(shared: &'s mut Shared<'a>, definition: &ast::FunctionDefinition) -> Summary {
        let function = shared
            .renames
            .original(&definition.prototype.name.0)
            .to_owned();
        let mut parameters = Vec::new();
        let mut directions = Vec::new();
        let mut state = State::default();
        for parameter in &definition.prototype.parameters {
            let (qualifier, declarator) = match &parameter.content {
                ast::FunctionParameterDeclarationData::Named(q, d) => (q.as_ref(), Some(d)),
                ast::FunctionParameterDeclarationData::Unnamed(q, _) => (q.as_ref(), None),
            };
            let Some(declarator) = declarator else {
                continue;
            };
            let Some(index) = shared.resolution.symbol_declared(&declarator.ident.ident) else {
                continue;
            };
            let position = parameters.len();
            let bit = if position < 64 { 1 << position } else { 0 };
            state.vars.insert(
                index,
                Value {
                    cause: None,
                    params: bit,
                },
            );
            parameters.push(index);
            directions.push(crate::sema::definite::parameter_direction(qualifier));
        }
        let mut analyser = FunctionAnalyser {
            shared,
            function: function.clone(),
            control: Value::UNIFORM,
            outs: vec![Value::UNIFORM; parameters.len()],
            parameters,
            returned: Value::UNIFORM,
            pending: Vec::new(),
            discards: None,
            globals_written: HashMap::new(),
            param_conditions: Vec::new(),
            local_control: None,
            declared_under: HashMap::new(),
        };
        for statement in &definition.statement.statement_list {
            analyser.statement(statement, &mut state);
        }
        analyser.exit(&state);
        let mut globals_written: Vec<(usize, Value)> =
            analyser.globals_written.into_iter().collect();
        globals_written.sort_unstable_by_key(|(k, _)| *k);
        Summary {
            name: function,
            returned: analyser.returned,
            outs: analyser.outs,
            directions,
            globals_written,
            pending: analyser.pending,
            discards: analyser.discards,
        }
    }

    /// Control at this point: the enclosing conditions and the early exits taken so far.
    fn effective(&self, state: &State) -> Value {
        self.control
            .join(state.exited)
            .join(state.broken)
            .join(state.continued)
    }

    fn exit(&mut self, state: &State) {
        for (position, index) in self.parameters.iter().enumerate() {
            if let Some(value) = state.vars.get(index) {
                self.outs[position] = self.outs[position].join(*value);
            }
        }
    }

    /// Control inside a construct whose condition has the value `condition`.
    fn under(&mut self, at: Span, condition: Value) -> Value {
        if condition.cause.is_none() && condition.params != 0 {
            self.param_conditions.push((at, condition.params));
        }
        let cause = condition
            .cause
            .map(|from| self.shared.cause(at, CauseKind::Condition, Some(from)));
        self.control.join(Value {
            cause,
            params: condition.params,
        })
    }

    fn record(&mut self, node: NodeId, span: Span, control: Value, values: Vec<(String, Value)>) {
        let function = self.function.clone();
        if let Some(statements) = &mut self.shared.statements {
            statements.insert(
                node,
                StatementFact {
                    node,
                    span,
                    function,
                    control: control.cause,
                    params: (
                        control.params,
                        values.iter().map(|(_, v)| v.params).collect(),
                    ),
                    values: values.into_iter().map(|(n, v)| (n, v.cause)).collect(),
                },
            );
        }
    }

    fn statement(&mut self, statement: &ast::Statement, state: &mut State) {
        if self.shared.budget == 0 {
            return;
        }
        self.shared.budget -= 1;
        let node = NodeId::of(statement);
        let span = node_span(statement);
        let control = self.effective(state);
        let facts = self.shared.statements.is_some();
        match &statement.content {
            ast::StatementData::Compound(compound) => {
                for statement in &compound.statement_list {
                    self.statement(statement, state);
                }
            }
            ast::StatementData::Expression(expression) => {
                let mut written = Vec::new();
                if let Some(expr) = &expression.0 {
                    self.expr(expr, state);
                    if facts {
                        if let Some(name) = assigned_name(expr) {
                            let name = self.shared.renames.original(&name.0).to_owned();
                            written.push((name, self.read_name(expr, state)));
                        }
                    }
                }
                if facts {
                    self.record(node, span, control, written);
                }
            }
            ast::StatementData::Declaration(declaration) => {
                let written = self.declaration(declaration, state);
                if facts {
                    self.record(node, span, control, written);
                }
            }
            ast::StatementData::Selection(selection) => {
                let condition = self.expr(&selection.cond, state);
                if facts {
                    self.record(node, span, control, vec![("condition".into(), condition)]);
                }
                let saved = self.control;
                self.control = self.under(node_span(&selection.cond), condition);
                let mut then_state = state.clone();
                match &selection.rest.content {
                    ast::SelectionRestStatementData::Statement(then) => {
                        self.statement(then, &mut then_state);
                        *state = then_state.join(state);
                    }
                    ast::SelectionRestStatementData::Else(then, otherwise) => {
                        self.statement(then, &mut then_state);
                        self.statement(otherwise, state);
                        *state = then_state.join(state);
                    }
                }
                self.control = saved;
            }
            ast::StatementData::Switch(switch) => {
                let head = self.expr(&switch.head, state);
                if facts {
                    self.record(node, span, control, vec![("selector".into(), head)]);
                }
                let saved = self.control;
                let saved_broken = state.broken;
                self.control = self.under(node_span(&switch.head), head);
                state.broken = Value::UNIFORM;
                let entry = state.clone();
                let mut ends = entry.clone();
                for statement in &switch.body {
                    if let ast::StatementData::CaseLabel(_) = &statement.content {
                        // A label is entered from the head or by falling through.
                        *state = state.join(&entry);
                        continue;
                    }
                    self.statement(statement, state);
                }
                ends = ends.join(state);
                *state = ends;
                state.broken = saved_broken;
                self.control = saved;
            }
            ast::StatementData::CaseLabel(_) => {}
            ast::StatementData::Iteration(iteration) => {
                self.iteration(node, span, control, iteration, state)
            }
            ast::StatementData::Jump(jump) => {
                let keyword = match &jump.content {
                    ast::JumpStatementData::Return(value) => {
                        let value = match value {
                            Some(value) => self.expr(value, state),
                            None => Value::UNIFORM,
                        };
                        // Invocations that return at different points return different values.
                        self.returned = self.returned.join(value).join(control);
                        self.exit(state);
                        "return"
                    }
                    ast::JumpStatementData::Discard => {
                        self.discards = Some(self.discards.unwrap_or_default().join(control));
                        "discard"
                    }
                    ast::JumpStatementData::Break => "break",
                    ast::JumpStatementData::Continue => "continue",
                };
                if facts {
                    self.record(node, span, control, Vec::new());
                }
                if !control.is_uniform() {
                    let exit = Value {
                        cause: control.cause.map(|from| {
                            self.shared
                                .cause(span, CauseKind::Exit { keyword }, Some(from))
                        }),
                        params: control.params,
                    };
                    match keyword {
                        "break" => state.broken = state.broken.join(exit),
                        "continue" => state.continued = state.continued.join(exit),
                        _ => state.exited = state.exited.join(exit),
                    }
                }
            }
        }
    }

    fn iteration(
        &mut self,
        node: NodeId,
        span: Span,
        control: Value,
        iteration: &ast::IterationStatement,
        state: &mut State,
    ) {
        let saved_control = self.control;
        let saved_broken = state.broken;
        let saved_continued = state.continued;
        state.broken = Value::UNIFORM;
        state.continued = Value::UNIFORM;
        if let ast::IterationStatementData::For(init, _, _) = &iteration.content {
            match &init.content {
                ast::ForInitStatementData::Expression(Some(expr)) => {
                    self.expr(expr, state);
                }
                ast::ForInitStatementData::Expression(None) => {}
                ast::ForInitStatementData::Declaration(declaration) => {
                    self.declaration(declaration, state);
                }
            }
        }
        let mut entry = state.clone();
        // Monotone: each walk can only make more values non-uniform. The bound
        // is a guard; in practice two or three walks reach the fixed point.
        for _walk in 0..16 {
            let mut current = entry.clone();
            let condition = match &iteration.content {
                ast::IterationStatementData::While(condition, _) => {
                    Some(self.condition(condition, &mut current))
                }
                ast::IterationStatementData::For(_, rest, _) => rest
                    .condition
                    .as_ref()
                    .map(|condition| self.condition(condition, &mut current)),
                ast::IterationStatementData::DoWhile(_, _) => None,
            };
            let condition_span = match &iteration.content {
                ast::IterationStatementData::While(condition, _) => node_span(condition),
                ast::IterationStatementData::For(_, rest, _) => {
                    rest.condition.as_ref().map_or(span, node_span)
                }
                ast::IterationStatementData::DoWhile(_, condition) => node_span(condition),
            };
            // Iterations some invocations run and others do not.
            let looping = current
                .broken
                .join(current.continued)
                .join(condition.unwrap_or_default());
            self.control = self.under(condition_span, looping);
            if self.shared.statements.is_some() {
                let value = condition.unwrap_or_default();
                self.record(node, span, control, vec![("condition".into(), value)]);
            }
            let body = match &iteration.content {
                ast::IterationStatementData::While(_, body)
                | ast::IterationStatementData::For(_, _, body)
                | ast::IterationStatementData::DoWhile(body, _) => body,
            };
            self.statement(body, &mut current);
            // `continue` jumps to the step and the condition: they run in its control.
            let after_body = self.effective(&current);
            let saved = self.control;
            // Locals written in the step do not count the invocations that
            // returned or discarded in the body: they have left.
            self.local_control = Some(saved.join(current.broken).join(current.continued));
            self.control = after_body;
            match &iteration.content {
                ast::IterationStatementData::For(_, rest, _) => {
                    if let Some(post) = &rest.post_expr {
                        self.expr(post, &mut current);
                    }
                }
                ast::IterationStatementData::DoWhile(_, condition) => {
                    let value = self.expr(condition, &mut current);
                    let value = value.join(current.broken);
                    let looping = self.under(node_span(condition), value);
                    current.continued = current.continued.join(Value {
                        cause: looping.cause.filter(|_| !value.is_uniform()),
                        params: value.params,
                    });
                }
                ast::IterationStatementData::While(..) => {}
            }
            self.local_control = None;
            self.control = saved;
            let next = entry.join(&current);
            let done = next.same_shape(&entry);
            entry = next;
            if done {
                break;
            }
        }
        // The invocations that entered the loop all leave it: control reconverges.
        *state = entry;
        state.broken = saved_broken;
        state.continued = saved_continued;
        self.control = saved_control;
    }

    fn condition(&mut self, condition: &ast::Condition, state: &mut State) -> Value {
        match &condition.content {
            ast::ConditionData::Expr(expr) => self.expr(expr, state),
            ast::ConditionData::Assignment(_, name, initializer) => {
                let value = self.initializer(initializer, state);
                if let Some(index) = self.shared.resolution.symbol_declared(name) {
                    let name = self.shared.renames.original(&name.0).to_owned();
                    self.declared_under
                        .insert(index, self.local_control.unwrap_or(self.control));
                    let value =
                        self.assigned(&name, node_span(condition), value, state, Some(index));
                    state.vars.insert(index, value);
                    value
                } else {
                    value
                }
            }
        }
    }

    fn declaration(
        &mut self,
        declaration: &ast::Declaration,
        state: &mut State,
    ) -> Vec<(String, Value)> {
        let mut written = Vec::new();
        let ast::DeclarationData::InitDeclaratorList(list) = &declaration.content else {
            return written;
        };
        let mut declare = |this: &mut Self,
                           name: &ast::Identifier,
                           initializer: Option<&ast::Initializer>,
                           state: &mut State| {
            let Some(index) = this.shared.resolution.symbol_declared(name) else {
                return;
            };
            let value = match initializer {
                Some(initializer) => this.initializer(initializer, state),
                None => Value::UNIFORM,
            };
            let original = this.shared.renames.original(&name.0).to_owned();
            let local = (this.shared.resolution.symbols[index].depth > 0).then_some(index);
            if local.is_some() {
                this.declared_under
                    .insert(index, this.local_control.unwrap_or(this.control));
            }
            let value = this.assigned(&original, node_span(name), value, state, local);
            state.vars.insert(index, value);
            written.push((original, value));
        };
        if let Some(name) = &list.head.name {
            declare(self, name, list.head.initializer.as_ref(), state);
        }
        for rest in &list.tail {
            declare(self, &rest.ident.ident, rest.initializer.as_ref(), state);
        }
        written
    }

    fn initializer(&mut self, initializer: &ast::Initializer, state: &mut State) -> Value {
        match &initializer.content {
            ast::InitializerData::Simple(expr) => self.expr(expr, state),
            ast::InitializerData::List(list) => list.iter().fold(Value::UNIFORM, |acc, item| {
                acc.join(self.initializer(item, state))
            }),
        }
    }

    /// The value a variable holds after an assignment of `value` here. For a
    /// local (`local`: its symbol), an earlier `return` or `discard` that only
    /// some invocations took does not count: those invocations have left and
    /// never read it (their results, out parameters and globals still count
    /// it); nor does the control of the region it was declared in, when it is
    /// written under that same control.
    fn assigned(
        &mut self,
        name: &str,
        span: Span,
        value: Value,
        state: &State,
        local: Option<usize>,
    ) -> Value {
        let control = match local {
            Some(index) => {
                let here = self.local_control.unwrap_or(self.control);
                let region = if self.declared_under.get(&index) == Some(&here) {
                    Value::UNIFORM
                } else {
                    here
                };
                region.join(state.broken).join(state.continued)
            }
            None => self.effective(state),
        };
        let joined = value.join(control);
        if joined.is_uniform() {
            return joined;
        }
        let from = value.cause.or(control.cause);
        Value {
            cause: from.map(|from| {
                self.shared.cause(
                    span,
                    CauseKind::Variable {
                        name: name.to_owned(),
                    },
                    Some(from),
                )
            }),
            params: joined.params,
        }
    }

    /// Writes `value` to the variable an l-value names.
    fn write(&mut self, target: &ast::Expr, span: Span, value: Value, state: &mut State) {
        let Some(root) = root_variable(target) else {
            return;
        };
        let whole = matches!(target.content, ast::ExprData::Variable(_));
        let name = self.shared.renames.original(&root.0).to_owned();
        let symbol = self.shared.resolution.symbol_used(root);
        let local = symbol.filter(|&index| {
            let symbol = &self.shared.resolution.symbols[index];
            symbol.depth > 0 && symbol.kind == SymbolKind::Variable
        });
        let value = self.assigned(&name, span, value, state, local);
        match symbol {
            Some(index) => {
                let old = if whole {
                    Value::UNIFORM
                } else {
                    self.read_symbol(Some(index), &name, node_span(root), state)
                };
                let new = old.join(value);
                state.vars.insert(index, new);
                let symbol = &self.shared.resolution.symbols[index];
                if symbol.depth == 0 && symbol.kind == SymbolKind::Variable {
                    let entry = self.globals_written.entry(index).or_default();
                    *entry = entry.join(new);
                    if let Some(cause) = new.cause {
                        self.shared.globals.entry(index).or_insert(cause);
                    }
                }
            }
            None => {
                let old = if whole {
                    Value::UNIFORM
                } else {
                    state.builtins.get(&name).copied().unwrap_or_default()
                };
                state.builtins.insert(name, old.join(value));
            }
        }
    }

    fn read_symbol(
        &mut self,
        symbol: Option<usize>,
        name: &str,
        span: Span,
        state: &State,
    ) -> Value {
        match symbol {
            Some(index) => match state.vars.get(&index) {
                Some(value) => *value,
                None => self.shared.initial(Some(index), name, span),
            },
            None => match state.builtins.get(name) {
                Some(value) => *value,
                None => self.shared.initial(None, name, span),
            },
        }
    }

    /// The current value of the variable an expression assigns (for the debug view).
    fn read_name(&mut self, expr: &ast::Expr, state: &State) -> Value {
        let target = match &expr.content {
            ast::ExprData::Assignment(target, _, _)
            | ast::ExprData::PostInc(target)
            | ast::ExprData::PostDec(target) => target,
            _ => return Value::UNIFORM,
        };
        let Some(root) = root_variable(target) else {
            return Value::UNIFORM;
        };
        let name = self.shared.renames.original(&root.0).to_owned();
        let symbol = self.shared.resolution.symbol_used(root);
        self.read_symbol(symbol, &name, node_span(root), state)
    }

    fn expr(&mut self, expr: &ast::Expr, state: &mut State) -> Value {
        match &expr.content {
            ast::ExprData::Variable(name) => {
                let original = self.shared.renames.original(&name.0).to_owned();
                let symbol = self.shared.resolution.symbol_used(name);
                self.read_symbol(symbol, &original, node_span(name), state)
            }
            ast::ExprData::IntConst(_)
            | ast::ExprData::UIntConst(_)
            | ast::ExprData::BoolConst(_)
            | ast::ExprData::FloatConst(_)
            | ast::ExprData::DoubleConst(_) => Value::UNIFORM,
            ast::ExprData::Unary(op, operand) => {
                let value = self.expr(operand, state);
                if matches!(op.content, ast::UnaryOpData::Inc | ast::UnaryOpData::Dec) {
                    self.write(operand, node_span(expr), value, state);
                }
                value
            }
            ast::ExprData::PostInc(operand) | ast::ExprData::PostDec(operand) => {
                let value = self.expr(operand, state);
                self.write(operand, node_span(expr), value, state);
                value
            }
            ast::ExprData::Binary(op, left, right)
                if matches!(op.content, ast::BinaryOpData::And | ast::BinaryOpData::Or) =>
            {
                let left = self.expr(left, state);
                // The right operand runs only where the left one did not decide.
                // Its writes (rare) are not merged with the path that skips it:
                // under a non-uniform left operand they are non-uniform anyway.
                let saved = self.control;
                self.control = self.under(node_span(expr), left);
                let right = self.expr(right, state);
                self.control = saved;
                left.join(right)
            }
            ast::ExprData::Binary(..) => {
                // Long operator chains nest deeply: walk the left spine with a loop.
                let mut rights = Vec::new();
                let mut current = expr;
                while let ast::ExprData::Binary(op, left, right) = &current.content {
                    if matches!(op.content, ast::BinaryOpData::And | ast::BinaryOpData::Or) {
                        break;
                    }
                    rights.push(&**right);
                    current = left;
                }
                let mut value = self.expr(current, state);
                for right in rights.into_iter().rev() {
                    value = value.join(self.expr(right, state));
                }
                value
            }
            ast::ExprData::Ternary(condition, then, otherwise) => {
                let condition_value = self.expr(condition, state);
                // As for `&&`: the arms share one state.
                let saved = self.control;
                self.control = self.under(node_span(condition), condition_value);
                let then = self.expr(then, state);
                let otherwise = self.expr(otherwise, state);
                self.control = saved;
                condition_value.join(then).join(otherwise)
            }
            ast::ExprData::Assignment(target, op, value) => {
                let mut value = self.expr(value, state);
                if !matches!(op.content, ast::AssignmentOpData::Equal) {
                    value = value.join(self.expr(target, state));
                } else {
                    value = value.join(self.indices(target, state));
                }
                self.write(target, node_span(expr), value, state);
                value
            }
            ast::ExprData::Bracket(base, index) => {
                let base = self.expr(base, state);
                base.join(self.expr(index, state))
            }
            ast::ExprData::Dot(base, _) => self.expr(base, state),
            ast::ExprData::Comma(first, second) => {
                self.expr(first, state);
                self.expr(second, state)
            }
            ast::ExprData::FunCall(function, arguments) => {
                self.call(expr, function, arguments, state)
            }
        }
    }

    /// The values of the indices in an l-value (`i` of `a[i].x`).
    fn indices(&mut self, target: &ast::Expr, state: &mut State) -> Value {
        let mut value = Value::UNIFORM;
        let mut current = target;
        loop {
            match &current.content {
                ast::ExprData::Bracket(base, index) => {
                    value = value.join(self.expr(index, state));
                    current = base;
                }
                ast::ExprData::Dot(base, _) => current = base,
                _ => return value,
            }
        }
    }

    fn call(
        &mut self,
        expr: &ast::Expr,
        function: &ast::FunIdentifier,
        arguments: &[ast::Expr],
        state: &mut State,
    ) -> Value {
        let node = NodeId::of(expr);
        let span = node_span(expr);
        let values: Vec<Value> = arguments.iter().map(|a| self.expr(a, state)).collect();
        let joined = values.iter().fold(Value::UNIFORM, |a, b| a.join(*b));
        let name = match &function.content {
            ast::FunIdentifierData::TypeSpecifier(_) => return joined,
            ast::FunIdentifierData::Expr(callee) => match &callee.content {
                ast::ExprData::Variable(name) => self.shared.renames.original(&name.0).to_owned(),
                // `a.length()`: the size of an array, the same for every invocation.
                _ => return Value::UNIFORM,
            },
        };
        // The overload the call goes to, where it is pinned to one and
        // analysed already; else every overload of the name.
        let own = self
            .shared
            .targets
            .and_then(|targets| targets.get(&node))
            .and_then(|&index| self.shared.by_definition.get(index)?.as_ref());
        if let Some(summary) = own.or_else(|| self.shared.summaries.get(&name)).cloned() {
            return self.user_call(expr, &name, &summary, arguments, &values, state);
        }
        let kind = uniformity_tables()
            .operation(&name)
            .filter(|kind| !self.exempt(*kind, arguments.first()));
        if let Some(kind) = kind {
            let control = self.effective(state);
            let pending = PendingOperation {
                kind,
                name: name.clone(),
                inner: (span, self.function.clone()),
                inner_node: node,
                control,
                condition: None,
            };
            self.settle((node, None), span, None, None, pending);
        }
        if let Some(row) = uniformity_tables().source(&name) {
            let cause = self.shared.cause(
                span,
                CauseKind::SourceCall {
                    function: name.clone(),
                    why: row.why.clone(),
                },
                None,
            );
            return Value {
                cause: Some(cause),
                params: joined.params,
            };
        }
        joined
    }

    /// A lookup on a sampler the table exempts (a rectangle texture has no mipmaps).
    fn exempt(&self, kind: OperationKind, sampler: Option<&ast::Expr>) -> bool {
        let Some(root) = sampler.and_then(root_variable) else {
            return false;
        };
        let Some(index) = self.shared.resolution.symbol_used(root) else {
            return false;
        };
        let mut ty = &self.shared.resolution.symbols[index].ty;
        while let crate::sema::types::Ty::Array(element, _) = ty {
            ty = element;
        }
        match ty {
            crate::sema::types::Ty::Opaque(name) => uniformity_tables().exempt_sampler(kind, name),
            _ => false,
        }
    }

    /// Records a restricted operation at `span` when its verdict is known
    /// here: non-uniform for a reason of this function's own, or uniform in
    /// `main`. Elsewhere it waits for the callers.
    fn settle(
        &mut self,
        key: (NodeId, Option<NodeId>),
        span: Span,
        inner: Option<(Span, String)>,
        callee: Option<&str>,
        pending: PendingOperation,
    ) {
        let mut pending = pending;
        let control = pending.control;
        if pending.condition.is_none() && control.params != 0 {
            // The latest condition before the operation that reads those parameters.
            pending.condition = self
                .param_conditions
                .iter()
                .rev()
                .find(|(at, params)| at.start <= span.start && params & control.params != 0)
                .map(|(at, _)| *at);
        }
        if control.cause.is_some() || (control.params == 0 && self.function == "main") {
            let operation = Operation {
                kind: pending.kind,
                name: pending.name,
                span,
                inner,
                callee: callee.map(str::to_owned),
                condition: pending.condition,
                function: self.function.clone(),
                control: control.cause,
            };
            self.shared.operations.insert(key, operation);
        } else {
            self.pending.push(pending);
        }
    }

    /// The value a summary's `value` takes at a call with these arguments.
    fn instantiate(
        &mut self,
        value: Value,
        span: Span,
        function: &str,
        arguments: &[ast::Expr],
        values: &[Value],
        kind: fn(&str) -> CauseKind,
    ) -> Value {
        let mut result = Value::UNIFORM;
        if let Some(from) = value.cause {
            result.cause = Some(self.shared.cause(span, kind(function), Some(from)));
        }
        for (position, argument) in values.iter().enumerate().take(64) {
            if value.params & (1 << position) == 0 {
                continue;
            }
            result.params |= argument.params;
            if result.cause.is_none() {
                if let Some(from) = argument.cause {
                    let at = arguments.get(position).map_or(span, node_span);
                    result.cause = Some(self.shared.cause(at, kind(function), Some(from)));
                }
            }
        }
        result
    }

    fn user_call(
        &mut self,
        call: &ast::Expr,
        function: &str,
        summary: &Summary,
        arguments: &[ast::Expr],
        values: &[Value],
        state: &mut State,
    ) -> Value {
        let node = NodeId::of(call);
        let span = node_span(call);
        let result_kind: fn(&str) -> CauseKind = |f| CauseKind::Result {
            function: f.to_owned(),
        };
        let argument_kind: fn(&str) -> CauseKind = |f| CauseKind::Argument {
            function: f.to_owned(),
        };
        let control = self.effective(state);
        if self.shared.statements.is_some() {
            for (position, value) in values.iter().enumerate().take(64) {
                let at = arguments.get(position).map_or(span, node_span);
                self.shared.arguments.push(ArgumentEdge {
                    callee: function.to_owned(),
                    position,
                    at,
                    caller: self.function.clone(),
                    value: *value,
                });
            }
        }
        for pending in &summary.pending {
            let inside = self.instantiate(
                pending.control,
                span,
                function,
                arguments,
                values,
                argument_kind,
            );
            let at_call = control.join(inside);
            let inner = Some(pending.inner.clone());
            self.settle(
                (node, Some(pending.inner_node)),
                span,
                inner,
                Some(function),
                PendingOperation {
                    control: at_call,
                    ..pending.clone()
                },
            );
        }
        if let Some(discard) = summary.discards {
            let inside =
                self.instantiate(discard, span, function, arguments, values, argument_kind);
            let exit = control.join(inside);
            if !exit.is_uniform() {
                let cause = exit.cause.map(|from| {
                    self.shared
                        .cause(span, CauseKind::Exit { keyword: "discard" }, Some(from))
                });
                state.exited = state.exited.join(Value {
                    cause,
                    params: exit.params,
                });
            }
        }
        for &(global, value) in &summary.globals_written {
            let value = self.instantiate(value, span, function, arguments, values, result_kind);
            let value = value.join(control);
            let old = state.vars.get(&global).copied().unwrap_or_else(|| Value {
                cause: self.shared.globals.get(&global).copied(),
                params: 0,
            });
            let new = old.join(value);
            state.vars.insert(global, new);
            let entry = self.globals_written.entry(global).or_default();
            *entry = entry.join(new);
            if let Some(cause) = new.cause {
                self.shared.globals.entry(global).or_insert(cause);
            }
        }
        for (position, argument) in arguments.iter().enumerate() {
            let Some(&(_, writes)) = summary.directions.get(position) else {
                continue;
            };
            if !writes {
                continue;
            }
            let out = summary.outs[position];
            let value = self.instantiate(out, span, function, arguments, values, result_kind);
            self.write(argument, span, value, state);
        }
        self.instantiate(
            summary.returned,
            span,
            function,
            arguments,
            values,
            result_kind,
        )
    }
}

/// The variable an expression statement assigns, if any.
fn assigned_name(expr: &ast::Expr) -> Option<&ast::Identifier> {
    match &expr.content {
        ast::ExprData::Assignment(target, _, _)
        | ast::ExprData::PostInc(target)
        | ast::ExprData::PostDec(target) => root_variable(target),
        _ => None,
    }
}

/// `glint debug uniformity`: the analysis per statement, as text.
pub fn render_text(analysis: &Analysis, line_col: &dyn Fn(Span) -> (u32, u32)) -> String {
    let mut out = String::new();
    let describe = |cause: Option<CauseId>| match cause {
        None => "uniform".to_owned(),
        Some(id) => {
            let chain = analysis.chain(id);
            let steps: Vec<String> = chain
                .iter()
                .map(|(span, text)| {
                    let (line, column) = line_col(*span);
                    format!("{line}:{column} {text}")
                })
                .collect();
            format!("non-uniform ({})", steps.join(" <- "))
        }
    };
    let mut function = "";
    for fact in &analysis.statements {
        if fact.function != function {
            function = &fact.function;
            out.push_str(&format!("function {function}\n"));
        }
        let (line, column) = line_col(fact.span);
        out.push_str(&format!(
            "  {line}:{column} control: {}\n",
            describe(fact.control)
        ));
        for (name, value) in &fact.values {
            out.push_str(&format!("    {name}: {}\n", describe(*value)));
        }
    }
    out.push_str("operations\n");
    for operation in &analysis.operations {
        let (line, column) = line_col(operation.span);
        let via = match &operation.inner {
            Some((_, function)) => format!(" (through `{function}`)"),
            None => String::new(),
        };
        out.push_str(&format!(
            "  {line}:{column} `{}`{via}: {}\n",
            operation.name,
            describe(operation.control)
        ));
    }
    out
}

/// `glint debug uniformity --dot`: the cause graph, one node per cause step and
/// per restricted operation, each edge pointing towards the source.
pub fn render_dot(analysis: &Analysis, line_col: &dyn Fn(Span) -> (u32, u32)) -> String {
    let mut out =
        String::from("digraph uniformity {\n  node [shape=box, fontname=\"monospace\"];\n");
    let mut shown: HashSet<CauseId> = HashSet::new();
    let mut stack: Vec<CauseId> = Vec::new();
    for (index, operation) in analysis.operations.iter().enumerate() {
        let (line, column) = line_col(operation.span);
        let colour = if operation.control.is_some() {
            "red"
        } else {
            "darkgreen"
        };
        out.push_str(&format!(
            "  op{index} [label=\"{line}:{column} {}\", color={colour}];\n",
            escape(&operation.name)
        ));
        if let Some(control) = operation.control {
            out.push_str(&format!("  op{index} -> c{control};\n"));
            stack.push(control);
        }
    }
    while let Some(id) = stack.pop() {
        if !shown.insert(id) {
            continue;
        }
        let cause = &analysis.causes[id];
        let (line, column) = line_col(cause.span);
        let text = analysis
            .chain(id)
            .first()
            .map(|(_, t)| t.clone())
            .unwrap_or_default();
        out.push_str(&format!(
            "  c{id} [label=\"{line}:{column} {}\"];\n",
            escape(&text)
        ));
        if let Some(from) = cause.from {
            out.push_str(&format!("  c{id} -> c{from};\n"));
            stack.push(from);
        }
    }
    out.push_str("}\n");
    out
}

fn escape(text: &str) -> String {
    text.replace('\\', "\\\\").replace('"', "\\\"")
}
