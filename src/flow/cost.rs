//! The branch cost model (`glint cost`, `docs/cost-model.md`): the cost of
//! every statement, branch, loop and function of a shader, in abstract issue
//! slots weighted by `rules/cost.toml` for a target profile, along three
//! paths: the cheapest, the most expensive, and the divergent one (both sides
//! of every branch that may diverge, the worse side of every uniform one).
//! Produces data; the rules and `glint cost` report it.

use std::collections::{BTreeMap, HashMap, HashSet};
use std::sync::OnceLock;

use serde::Deserialize;

use crate::sema::consteval::literal_integer;
use crate::sema::ids::{NodeId, NodeSet};
use crate::sema::qualifiers::Storage;
use crate::sema::resolve::{node_span, Resolution};
use crate::sema::types::{Base, Ty};
use crate::syntax::ast;
use crate::syntax::keywords::Renames;
use crate::syntax::Span;

#[derive(Debug, Clone, Deserialize)]
pub struct Profile {
    pub name: String,
    pub width: u32,
    pub description: String,
}

#[derive(Debug, Clone, Deserialize)]
struct OperatorRow {
    operators: Vec<String>,
    weight: f64,
    category: String,
}

#[derive(Debug, Clone, Deserialize)]
struct FunctionRow {
    names: Vec<String>,
    weight: f64,
    #[serde(default = "yes")]
    per_component: bool,
    #[serde(default)]
    components: Option<String>,
    category: String,
}

fn yes() -> bool {
    true
}

#[derive(Debug, Clone, Deserialize)]
struct AccessRow {
    storage: Vec<String>,
    weight: f64,
    category: String,
}

#[derive(Debug, Clone, Deserialize)]
struct SelectRow {
    max_side: f64,
}

#[derive(Debug, Deserialize)]
struct CostFile {
    select: SelectRow,
    #[serde(rename = "profile")]
    profiles: Vec<Profile>,
    #[serde(rename = "operator")]
    operators: Vec<OperatorRow>,
    #[serde(rename = "function")]
    functions: Vec<FunctionRow>,
    #[serde(rename = "access", default)]
    accesses: Vec<AccessRow>,
}

const COST: &str = include_str!(concat!(env!("OUT_DIR"), "/cost.json"));

fn table() -> &'static CostFile {
    static TABLE: OnceLock<CostFile> = OnceLock::new();
    TABLE.get_or_init(|| serde_json::from_str(COST).expect("rules/cost.toml"))
}

/// The table's operators and functions by name, built once: `analyse` runs
/// several times a file, and building them was a twentieth of the check of a
/// suite of small shaders.
type Lookups = (
    HashMap<&'static str, (f64, Category)>,
    HashMap<&'static str, &'static FunctionRow>,
);

fn lookups() -> &'static Lookups {
    static LOOKUPS: OnceLock<Lookups> = OnceLock::new();
    LOOKUPS.get_or_init(|| {
        let file = table();
        let mut operators = HashMap::new();
        for row in &file.operators {
            for op in &row.operators {
                operators.insert(op.as_str(), (row.weight, Category::parse(&row.category)));
            }
        }
        let mut functions = HashMap::new();
        for row in &file.functions {
            for name in &row.names {
                functions.insert(name.as_str(), row);
            }
        }
        (operators, functions)
    })
}

/// The dearest side (in slots) of an `if` that compilers still flatten into a
/// select (`[select]` in `rules/cost.toml`).
pub fn select_limit() -> f64 {
    table().select.max_side
}

/// The profiles of `rules/cost.toml`.
pub fn profiles() -> &'static [Profile] {
    &table().profiles
}

/// Where a cost goes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Category {
    Alu,
    Texture,
    Other,
}

impl Category {
    fn parse(word: &str) -> Category {
        match word {
            "texture" => Category::Texture,
            "other" => Category::Other,
            _ => Category::Alu,
        }
    }
}

/// A cost split by category.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Breakdown {
    pub alu: f64,
    pub texture: f64,
    pub other: f64,
}

impl Breakdown {
    pub fn total(&self) -> f64 {
        self.alu + self.texture + self.other
    }

    fn of(category: Category, amount: f64) -> Breakdown {
        let mut b = Breakdown::default();
        match category {
            Category::Alu => b.alu = amount,
            Category::Texture => b.texture = amount,
            Category::Other => b.other = amount,
        }
        b
    }

    fn plus(self, o: Breakdown) -> Breakdown {
        Breakdown {
            alu: self.alu + o.alu,
            texture: self.texture + o.texture,
            other: self.other + o.other,
        }
    }

    fn times(self, n: f64) -> Breakdown {
        Breakdown {
            alu: self.alu * n,
            texture: self.texture * n,
            other: self.other * n,
        }
    }

    fn cheaper(self, o: Breakdown) -> Breakdown {
        if o.total() < self.total() {
            o
        } else {
            self
        }
    }

    fn dearer(self, o: Breakdown) -> Breakdown {
        if o.total() > self.total() {
            o
        } else {
            self
        }
    }
}

/// The cost of a piece of code along the three paths.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct PathCost {
    pub best: Breakdown,
    pub worst: Breakdown,
    pub divergent: Breakdown,
}

impl PathCost {
    fn flat(b: Breakdown) -> PathCost {
        PathCost {
            best: b,
            worst: b,
            divergent: b,
        }
    }

    fn plus(self, o: PathCost) -> PathCost {
        PathCost {
            best: self.best.plus(o.best),
            worst: self.worst.plus(o.worst),
            divergent: self.divergent.plus(o.divergent),
        }
    }

    fn times(self, n: f64) -> PathCost {
        PathCost {
            best: self.best.times(n),
            worst: self.worst.times(n),
            divergent: self.divergent.times(n),
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BranchKind {
    If,
    Switch,
    Loop,
}

impl BranchKind {
    pub fn name(self) -> &'static str {
        match self {
            BranchKind::If => "if",
            BranchKind::Switch => "switch",
            BranchKind::Loop => "loop",
        }
    }
}

/// How many times a loop runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Trips {
    Known(u64),
    /// Not a constant; the body is counted once.
    Unknown,
}

/// One branch or loop: what it costs if every invocation takes the same way,
/// and if they diverge.
#[derive(Debug, Clone, PartialEq)]
pub struct Branch {
    pub kind: BranchKind,
    /// The statement.
    pub node: NodeId,
    pub span: Span,
    /// The condition (or the loop's condition).
    pub condition: Option<Span>,
    pub function: String,
    /// `Some(true)`: uniform; `Some(false)`: may diverge; `None`: not known.
    pub uniform: Option<bool>,
    /// The branch (condition and sides) when all invocations take one side: the dearer side.
    pub if_uniform: f64,
    /// When invocations diverge: every side.
    pub if_divergent: f64,
    /// The sides' own costs (then, else; each case of a switch; a loop's body).
    pub sides: Vec<f64>,
    /// Whether a side samples a texture.
    pub samples: bool,
    /// Inside a branch that may diverge. An `if` that is the `else` of another
    /// (`else if`) is nested only where the chain's first `if` is.
    pub nested_in_divergent: bool,
    /// An `if` whose sides are at most one assignment each (or such an `if`)
    /// of arithmetic only (no texture, memory or user function), each within
    /// `select_limit()`. Compilers evaluate both sides and select, whatever
    /// the invocations do, so divergence adds nothing to it.
    pub selectable: bool,
    pub trips: Option<Trips>,
}

impl Branch {
    pub fn extra(&self) -> f64 {
        self.if_divergent - self.if_uniform
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct FunctionCost {
    pub name: String,
    pub span: Span,
    pub cost: PathCost,
    /// A loop of unknown trip count was counted once.
    pub unknown_trips: bool,
}

#[derive(Debug, Clone, PartialEq)]
pub struct ShaderCost {
    pub profile: String,
    /// `main`'s cost, callees inlined.
    pub main: Option<FunctionCost>,
    pub functions: Vec<FunctionCost>,
    pub branches: Vec<Branch>,
    /// Cost per byte offset of the operation (file 0 only), once per run of
    /// its function, loop trip counts applied.
    pub at: BTreeMap<usize, f64>,
}

struct Walker<'a> {
    renames: &'a Renames,
    resolution: &'a Resolution,
    types: &'a crate::sema::ids::NodeMap<Ty>,
    uniform: &'a dyn Fn(NodeId) -> Option<bool>,
    width: f64,
    definitions: HashMap<String, &'a ast::FunctionDefinition>,
    memo: HashMap<String, (PathCost, bool)>,
    /// The functions being costed (a recursion guard).
    active: HashSet<String>,
    function: String,
    multiplier: f64,
    divergent_depth: usize,
    /// Set just before the `else` of an `if` is walked when that `else` is an
    /// `if`: whether the chain's first `if` is nested in a divergent branch.
    else_if_nested: Option<bool>,
    /// Whether the last `if` walked is selectable (see `Branch::selectable`).
    last_selectable: bool,
    /// Calls of user functions, of builtins that are not arithmetic, and
    /// stores to memory (`buffer`, `shared`) so far, counted to tell
    /// arithmetic sides.
    effects: usize,
    unknown_trips: bool,
    branches: Vec<Branch>,
    at: BTreeMap<usize, f64>,
    /// Recording is off while a callee is inlined into a caller.
    recording: bool,
    operators: &'static HashMap<&'static str, (f64, Category)>,
    functions: &'static HashMap<&'static str, &'static FunctionRow>,
    /// Global `const` integers with literal values, for trip counts.
    constants: HashMap<String, i64>,
    /// Count every loop body once (the static cost, as an instruction count sees it).
    loops_once: bool,
    /// Statements whose only effect is to assign dead locals (`sema::dead`): free.
    dead: &'a NodeSet,
}

/// The global `const int N = literal;` declarations.
fn constants(unit: &ast::TranslationUnit, renames: &Renames) -> HashMap<String, i64> {
    let mut out = HashMap::new();
    for external in &unit.0 {
        let ast::ExternalDeclarationData::Declaration(d) = &external.content else {
            continue;
        };
        let ast::DeclarationData::InitDeclaratorList(list) = &d.content else {
            continue;
        };
        let is_const = list.head.ty.qualifier.as_ref().is_some_and(|q| {
            q.qualifiers.iter().any(|s| {
                matches!(&s.content, ast::TypeQualifierSpecData::Storage(st) if matches!(st.content, ast::StorageQualifierData::Const))
            })
        });
        if !is_const {
            continue;
        }
        if let (Some(name), Some(init)) = (&list.head.name, &list.head.initializer) {
            if let ast::InitializerData::Simple(value) = &init.content {
                if let Some(v) = literal_integer(value) {
                    out.insert(renames.original(&name.0).to_owned(), v);
                }
            }
        }
    }
    out
}

fn components(ty: &Ty) -> f64 {
    match ty {
        Ty::Scalar(_) => 1.0,
        Ty::Vector(_, n) => f64::from(*n),
        Ty::Matrix(c, r) => f64::from(*c) * f64::from(*r),
        Ty::Array(element, Some(n)) => components(element) * f64::from(*n),
        _ => 1.0,
    }
}

impl<'a> Walker<'a> {
    fn ty(&self, expr: &ast::Expr) -> Ty {
        self.types
            .get(&NodeId::of(expr))
            .cloned()
            .unwrap_or(Ty::Unknown)
    }

    fn issues(&self, count: f64) -> f64 {
        (count / self.width).ceil().max(1.0)
    }

    fn charge(&mut self, span: Span, amount: f64, category: Category) -> PathCost {
        if self.recording && span.file == 0 && amount > 0.0 {
            *self.at.entry(span.start as usize).or_insert(0.0) += amount * self.multiplier;
        }
        PathCost::flat(Breakdown::of(category, amount))
    }

    fn operator(&mut self, key: &str, span: Span, count: f64) -> PathCost {
        match self.operators.get(key).copied() {
            Some((weight, category)) => {
                let amount = weight * self.issues(count);
                self.charge(span, amount, category)
            }
            None => PathCost::default(),
        }
    }

    /// Whether an assignment's target lives outside registers: an output,
    /// a buffer or shared variable, or a built-in output (`gl_Position`...).
    fn stores_to_memory(&self, target: &ast::Expr) -> bool {
        let Some(root) = crate::sema::resolve::root_variable(target) else {
            return false;
        };
        match self.resolution.symbol_used(root).as_ref() {
            Some(index) => matches!(
                self.resolution.storage.get(index).copied(),
                Some(Storage::Out | Storage::Buffer | Storage::Shared | Storage::Varying)
            ),
            None => self.renames.original(&root.0).starts_with("gl_"),
        }
    }

    /// Whether a side just walked, of cost `cost`, is cheap enough to select:
    /// an `if` side (an `else if`) when that `if` is selectable, any other
    /// side when it costs at most the table's limit.
    fn side_fits(&self, side: &ast::Statement, cost: f64) -> bool {
        let mut side = side;
        while let ast::StatementData::Compound(compound) = &side.content {
            match compound.statement_list.as_slice() {
                [only] => side = only,
                _ => break,
            }
        }
        match &side.content {
            ast::StatementData::Selection(_) => self.last_selectable,
            _ => cost <= select_limit(),
        }
    }

    /// Whether an l-value is in a `buffer` block or `shared`: memory other
    /// invocations see, unlike an output.
    fn stores_to_shared_memory(&self, target: &ast::Expr) -> bool {
        crate::sema::resolve::root_variable(target)
            .and_then(|root| self.resolution.symbol_used(root))
            .is_some_and(|index| {
                matches!(
                    self.resolution.storage.get(&index).copied(),
                    Some(Storage::Buffer | Storage::Shared)
                )
            })
    }

    fn multiply(&mut self, span: Span, a: &Ty, b: &Ty, result: &Ty) -> PathCost {
        let mads = match (a, b) {
            (Ty::Matrix(c, r), Ty::Vector(_, _)) => f64::from(*c) * f64::from(*r),
            (Ty::Vector(_, _), Ty::Matrix(c, r)) => f64::from(*c) * f64::from(*r),
            (Ty::Matrix(c1, r1), Ty::Matrix(c2, _)) => {
                f64::from(*r1) * f64::from(*c2) * f64::from(*c1)
            }
            _ => return self.operator("*", span, components(result)),
        };
        self.operator("matrix*", span, mads)
    }

    /// The cost of a call or constructor. Out of line: `expr` recurses once
    /// per nested expression, and its frame is what deep expressions cost.
    #[inline(never)]
    fn fun_call(
        &mut self,
        expr: &ast::Expr,
        span: Span,
        function: &ast::FunIdentifier,
        arguments: &[ast::Expr],
    ) -> PathCost {
        let mut cost = PathCost::default();
        for argument in arguments {
            cost = cost.plus(self.expr(argument));
        }
        match &function.content {
            ast::FunIdentifierData::Expr(callee) => {
                let ast::ExprData::Variable(name) = &callee.content else {
                    return cost;
                };
                let name = self.renames.original(&name.0).to_owned();
                if let Some(definition) = self.definitions.get(&name).copied() {
                    self.effects += 1;
                    return cost.plus(self.call(&name, definition));
                }
                if let Some(row) = self.functions.get(name.as_str()).copied() {
                    let count = if !row.per_component {
                        1.0
                    } else if row.components.as_deref() == Some("argument") {
                        arguments.first().map_or(1.0, |a| components(&self.ty(a)))
                    } else {
                        components(&self.ty(expr))
                    };
                    let amount = if row.per_component {
                        row.weight * self.issues(count)
                    } else {
                        row.weight
                    };
                    let category = Category::parse(&row.category);
                    if !matches!(category, Category::Alu) {
                        self.effects += 1;
                    }
                    return cost.plus(self.charge(span, amount, category));
                }
                cost
            }
            ast::FunIdentifierData::TypeSpecifier(_) => {
                // A constructor converts each argument whose base
                // type differs from the result's; the compiler folds
                // the conversion of a literal.
                let result = self.ty(expr);
                let base = |t: &Ty| match t {
                    Ty::Scalar(b) | Ty::Vector(b, _) => Some(*b),
                    Ty::Matrix(..) => Some(Base::Float),
                    _ => None,
                };
                let Some(to) = base(&result) else {
                    return cost;
                };
                let count: f64 = arguments
                    .iter()
                    .filter(|a| !crate::sema::consteval::is_literal(a))
                    .map(|a| self.ty(a))
                    .filter(|t| base(t).is_some_and(|b| b != to))
                    .map(|t| components(&t))
                    .sum();
                if count > 0.0 {
                    cost.plus(self.operator("constructor", span, count.min(components(&result))))
                } else {
                    cost
                }
            }
        }
    }

    fn expr(&mut self, expr: &ast::Expr) -> PathCost {
        use ast::ExprData as E;
        let span = node_span(expr);
        match &expr.content {
            E::Variable(name) => {
                let symbol = self.resolution.symbol_used(name);
                let storage = symbol.and_then(|i| self.resolution.storage.get(&i).copied());
                match storage {
                    Some(storage) => {
                        let row = table()
                            .accesses
                            .iter()
                            .find(|r| r.storage.iter().any(|s| s == storage.keyword()));
                        match row {
                            Some(row) => {
                                self.charge(span, row.weight, Category::parse(&row.category))
                            }
                            None => PathCost::default(),
                        }
                    }
                    None => PathCost::default(),
                }
            }
            E::IntConst(_)
            | E::UIntConst(_)
            | E::BoolConst(_)
            | E::FloatConst(_)
            | E::DoubleConst(_) => PathCost::default(),
            E::Unary(op, operand) => {
                let inner = self.expr(operand);
                let count = components(&self.ty(operand));
                let key = match op.content {
                    ast::UnaryOpData::Minus => "unary-",
                    ast::UnaryOpData::Not => "!",
                    ast::UnaryOpData::Complement => "~",
                    ast::UnaryOpData::Inc | ast::UnaryOpData::Dec => "+",
                    ast::UnaryOpData::Add => return inner,
                };
                inner.plus(self.operator(key, span, count))
            }
            E::Binary(op, a, b) => {
                let cost = self.expr(a).plus(self.expr(b));
                let result = self.ty(expr);
                if matches!(op.content, ast::BinaryOpData::Mult) {
                    let (ta, tb) = (self.ty(a), self.ty(b));
                    return cost.plus(self.multiply(span, &ta, &tb, &result));
                }
                let key = crate::sema::typecheck::binary_symbol(&op.content);
                let count = match key {
                    "&&" | "||" | "^^" | "==" | "!=" => components(&self.ty(a)),
                    _ => components(&result),
                };
                cost.plus(self.operator(key, span, count))
            }
            E::Ternary(c, a, b) => {
                // A select: compilers evaluate both sides and pick per lane.
                let cost = self.expr(c).plus(self.expr(a)).plus(self.expr(b));
                let count = components(&self.ty(expr));
                cost.plus(self.operator("?:", span, count))
            }
            E::Assignment(target, op, value) => {
                let mut cost = self.expr(target).plus(self.expr(value));
                if self.stores_to_memory(target) {
                    if self.stores_to_shared_memory(target) {
                        self.effects += 1;
                    }
                    let count = components(&self.ty(target));
                    cost = cost.plus(self.operator("store", span, count));
                }
                let key = match op.content {
                    ast::AssignmentOpData::Equal => return cost,
                    ast::AssignmentOpData::Mult => "*",
                    ast::AssignmentOpData::Div | ast::AssignmentOpData::Mod => "/",
                    ast::AssignmentOpData::Add | ast::AssignmentOpData::Sub => "+",
                    _ => "&",
                };
                let count = components(&self.ty(target));
                cost.plus(self.operator(key, span, count))
            }
            E::Bracket(base, index) => self.expr(base).plus(self.expr(index)),
            E::Dot(base, _) => self.expr(base),
            E::PostInc(operand) | E::PostDec(operand) => {
                let inner = self.expr(operand);
                let count = components(&self.ty(operand));
                inner.plus(self.operator("+", span, count))
            }
            E::Comma(a, b) => self.expr(a).plus(self.expr(b)),
            E::FunCall(function, arguments) => self.fun_call(expr, span, function, arguments),
        }
    }

    /// A user function's cost, inlined at each call.
    fn call(&mut self, name: &str, definition: &'a ast::FunctionDefinition) -> PathCost {
        if let Some((cost, unknown)) = self.memo.get(name).copied() {
            self.unknown_trips |= unknown;
            return cost;
        }
        if self.active.contains(name) {
            return PathCost::default();
        }
        self.evaluate(name, definition)
    }

    /// Costs the functions `root` reaches, each after the functions it calls
    /// (a depth-first walk of the call graph with its own stack), so that
    /// `call` finds every callee costed: a chain of a thousand calls is a
    /// loop here, not a thousand nested walks. A call back into a function
    /// on the stack (recursion, itself an error) costs nothing, as in `call`.
    fn callees_first(&mut self, root: &str, calls: &crate::sema::calls::CallGraph) {
        if self.memo.contains_key(root) {
            return;
        }
        let mut stack: Vec<(&str, usize)> = vec![(root, 0)];
        self.active.clear();
        self.active.insert(root.to_owned());
        while let Some(&(name, next)) = stack.last() {
            let edges = calls.get(name).map_or(&[][..], Vec::as_slice);
            if let Some((callee, _)) = edges.get(next) {
                if let Some(top) = stack.last_mut() {
                    top.1 += 1;
                }
                let callee = callee.as_str();
                if !self.memo.contains_key(callee)
                    && self.definitions.contains_key(callee)
                    && self.active.insert(callee.to_owned())
                {
                    stack.push((callee, 0));
                }
                continue;
            }
            stack.pop();
            if name == root {
                // The caller's own walk (in `analyse`) records its branches.
                break;
            }
            // The functions still on the stack are its callers.
            self.active.remove(name);
            if let Some(definition) = self.definitions.get(name).copied() {
                self.evaluate(name, definition);
            }
        }
        self.active.clear();
    }

    /// Costs a user function's body once, as a callee (nothing recorded), and
    /// keeps the result for every later call.
    fn evaluate(&mut self, name: &str, definition: &'a ast::FunctionDefinition) -> PathCost {
        let saved = (
            std::mem::replace(&mut self.function, name.to_owned()),
            std::mem::replace(&mut self.multiplier, 1.0),
            std::mem::replace(&mut self.unknown_trips, false),
            std::mem::replace(&mut self.recording, false),
        );
        self.active.insert(name.to_owned());
        let cost = self.list(&definition.statement.statement_list);
        self.active.remove(name);
        let unknown = self.unknown_trips;
        self.memo.insert(name.to_owned(), (cost, unknown));
        (
            self.function,
            self.multiplier,
            self.unknown_trips,
            self.recording,
        ) = saved;
        self.unknown_trips |= unknown;
        cost
    }

    fn list(&mut self, statements: &[ast::Statement]) -> PathCost {
        let mut cost = PathCost::default();
        for statement in statements {
            cost = cost.plus(self.statement(statement));
        }
        cost
    }

    fn declaration(&mut self, declaration: &ast::Declaration) -> PathCost {
        let ast::DeclarationData::InitDeclaratorList(list) = &declaration.content else {
            return PathCost::default();
        };
        let mut cost = PathCost::default();
        let initializers = list
            .head
            .initializer
            .iter()
            .chain(list.tail.iter().filter_map(|t| t.initializer.as_ref()));
        for initializer in initializers.collect::<Vec<_>>() {
            cost = cost.plus(self.initializer(initializer));
        }
        cost
    }

    fn initializer(&mut self, initializer: &ast::Initializer) -> PathCost {
        match &initializer.content {
            ast::InitializerData::Simple(expr) => self.expr(expr),
            ast::InitializerData::List(items) => {
                let mut cost = PathCost::default();
                for item in items {
                    cost = cost.plus(self.initializer(item));
                }
                cost
            }
        }
    }

    /// Runs `body` as one side of a branch that may diverge.
    fn side(&mut self, divergent: bool, body: impl FnOnce(&mut Self) -> PathCost) -> PathCost {
        if divergent {
            self.divergent_depth += 1;
        }
        let cost = body(self);
        if divergent {
            self.divergent_depth -= 1;
        }
        cost
    }

    fn statement(&mut self, statement: &ast::Statement) -> PathCost {
        use ast::StatementData as S;
        // Code that provably never contributes to a result costs nothing: the
        // compiler removes it.
        if self.dead.contains(&NodeId::of(statement)) {
            return PathCost::default();
        }
        match &statement.content {
            S::Declaration(declaration) => self.declaration(declaration),
            S::Expression(expression) => match &expression.0 {
                Some(expr) => self.expr(expr),
                None => PathCost::default(),
            },
            S::Compound(compound) => self.list(&compound.statement_list),
            S::Selection(selection) => {
                let span = node_span(statement);
                let uniform = (self.uniform)(NodeId::of(statement));
                let divergent = uniform != Some(true);
                let nested = self
                    .else_if_nested
                    .take()
                    .unwrap_or(self.divergent_depth > 0);
                let condition = self.expr(&selection.cond);
                let (then, otherwise) = match &selection.rest.content {
                    ast::SelectionRestStatementData::Statement(then) => (then, None),
                    ast::SelectionRestStatementData::Else(then, otherwise) => {
                        (then, Some(otherwise))
                    }
                };
                let effects_before = self.effects;
                let a = self.side(divergent, |w| w.statement(then));
                let then_fits = self.side_fits(then, a.divergent.total());
                let b = match otherwise {
                    Some(o) => self.side(divergent, |w| {
                        if matches!(o.content, S::Selection(_)) {
                            w.else_if_nested = Some(nested);
                        }
                        let cost = w.statement(o);
                        w.else_if_nested = None;
                        cost
                    }),
                    None => PathCost::default(),
                };
                let else_fits = otherwise.is_none_or(|o| self.side_fits(o, b.divergent.total()));
                let selectable = self.effects == effects_before
                    && then_fits
                    && else_fits
                    && flattenable(then)
                    && otherwise.is_none_or(|o| flattenable(o));
                self.last_selectable = selectable;
                let cost = PathCost {
                    best: condition.best.plus(a.best.cheaper(b.best)),
                    worst: condition.worst.plus(a.worst.dearer(b.worst)),
                    divergent: condition.divergent.plus(if divergent {
                        a.divergent.plus(b.divergent)
                    } else {
                        a.divergent.dearer(b.divergent)
                    }),
                };
                self.record(Branch {
                    kind: BranchKind::If,
                    node: NodeId::of(statement),
                    span,
                    condition: Some(node_span(&*selection.cond)),
                    function: self.function.clone(),
                    uniform,
                    if_uniform: condition.divergent.total()
                        + a.divergent.total().max(b.divergent.total()),
                    if_divergent: condition.divergent.total()
                        + a.divergent.total()
                        + b.divergent.total(),
                    sides: vec![a.divergent.total(), b.divergent.total()],
                    samples: a.divergent.texture + b.divergent.texture > 0.0,
                    nested_in_divergent: nested,
                    selectable,
                    trips: None,
                });
                cost
            }
            S::Switch(switch) => {
                let span = node_span(statement);
                let uniform = (self.uniform)(NodeId::of(statement));
                let divergent = uniform != Some(true);
                let nested = self.divergent_depth > 0;
                let head = self.expr(&switch.head);
                // Cases: the statements between labels.
                let mut cases: Vec<PathCost> = Vec::new();
                for body in &switch.body {
                    if matches!(body.content, S::CaseLabel(_)) {
                        cases.push(PathCost::default());
                        continue;
                    }
                    let cost = self.side(divergent, |w| w.statement(body));
                    match cases.last_mut() {
                        Some(last) => *last = last.plus(cost),
                        None => cases.push(cost),
                    }
                }
                let best = cases
                    .iter()
                    .map(|c| c.best)
                    .reduce(Breakdown::cheaper)
                    .unwrap_or_default();
                let worst = cases
                    .iter()
                    .map(|c| c.worst)
                    .reduce(Breakdown::dearer)
                    .unwrap_or_default();
                let all = cases
                    .iter()
                    .fold(Breakdown::default(), |s, c| s.plus(c.divergent));
                let dearest = cases
                    .iter()
                    .map(|c| c.divergent)
                    .reduce(Breakdown::dearer)
                    .unwrap_or_default();
                self.record(Branch {
                    kind: BranchKind::Switch,
                    node: NodeId::of(statement),
                    span,
                    condition: Some(node_span(&*switch.head)),
                    function: self.function.clone(),
                    uniform,
                    if_uniform: head.divergent.total() + dearest.total(),
                    if_divergent: head.divergent.total() + all.total(),
                    sides: cases.iter().map(|c| c.divergent.total()).collect(),
                    samples: all.texture > 0.0,
                    nested_in_divergent: nested,
                    selectable: false,
                    trips: None,
                });
                PathCost {
                    best: head.best.plus(best),
                    worst: head.worst.plus(worst),
                    divergent: head.divergent.plus(if divergent { all } else { dearest }),
                }
            }
            S::Iteration(iteration) => self.iteration(statement, iteration),
            S::Jump(jump) => match &jump.content {
                ast::JumpStatementData::Return(Some(value)) => self.expr(value),
                _ => PathCost::default(),
            },
            S::CaseLabel(_) => PathCost::default(),
        }
    }

    fn record(&mut self, branch: Branch) {
        if self.recording {
            self.branches.push(branch);
        }
    }

    fn iteration(
        &mut self,
        statement: &ast::Statement,
        iteration: &ast::IterationStatement,
    ) -> PathCost {
        let span = node_span(statement);
        let uniform = (self.uniform)(NodeId::of(statement));
        let nested = self.divergent_depth > 0;
        let (init, condition, post, body, trips) = match &iteration.content {
            ast::IterationStatementData::For(init, rest, body) => {
                let trips = trip_count(init, rest, self.renames, &self.constants);
                let init = match &init.content {
                    ast::ForInitStatementData::Expression(Some(e)) => Some(e),
                    _ => None,
                };
                let condition = match rest.condition.as_ref().map(|c| &c.content) {
                    Some(ast::ConditionData::Expr(e)) => Some(e),
                    _ => None,
                };
                (init, condition, rest.post_expr.as_deref(), body, trips)
            }
            ast::IterationStatementData::While(condition, body) => {
                let condition = match &condition.content {
                    ast::ConditionData::Expr(e) => Some(e),
                    _ => None,
                };
                (None, condition, None, body, Trips::Unknown)
            }
            ast::IterationStatementData::DoWhile(body, condition) => {
                (None, Some(&**condition), None, body, Trips::Unknown)
            }
        };
        let n = match trips {
            _ if self.loops_once => 1.0,
            Trips::Known(n) => n as f64,
            Trips::Unknown => {
                self.unknown_trips = true;
                1.0
            }
        };
        let saved = self.multiplier;
        self.multiplier *= n;
        let divergent = uniform != Some(true);
        let init = init.map_or(PathCost::default(), |e| self.expr(e));
        let mut each = self.side(divergent, |w| w.statement(body));
        if let Some(c) = condition {
            each = each.plus(self.expr(c));
        }
        if let Some(p) = post {
            each = each.plus(self.expr(p));
        }
        self.multiplier = saved;
        let total = init.plus(each.times(n));
        self.record(Branch {
            kind: BranchKind::Loop,
            node: NodeId::of(statement),
            span,
            condition: condition.map(node_span),
            function: self.function.clone(),
            uniform,
            if_uniform: total.divergent.total(),
            if_divergent: total.divergent.total(),
            sides: vec![each.divergent.total()],
            samples: each.divergent.texture > 0.0,
            nested_in_divergent: nested,
            selectable: false,
            trips: Some(trips),
        });
        total
    }
}

/// The trip count of `for (int i = A; i < B; i++)`-shaped loops with literal
/// bounds (`<`, `<=`, `>`, `>=`, `!=`; `++`, `--`, `+= k`, `-= k`).
fn trip_count(
    init: &ast::ForInitStatement,
    rest: &ast::ForRestStatement,
    renames: &Renames,
    constants: &HashMap<String, i64>,
) -> Trips {
    // A literal, or a global `const int` with a literal initializer.
    let literal_integer = |e: &ast::Expr| -> Option<i64> {
        literal_integer(e).or_else(|| match &e.content {
            ast::ExprData::Variable(name) => constants.get(renames.original(&name.0)).copied(),
            _ => None,
        })
    };
    let attempt = || -> Option<u64> {
        let (variable, start) = match &init.content {
            ast::ForInitStatementData::Declaration(d) => match &d.content {
                ast::DeclarationData::InitDeclaratorList(list) => {
                    let name = list.head.name.as_ref()?;
                    let ast::InitializerData::Simple(value) =
                        &list.head.initializer.as_ref()?.content
                    else {
                        return None;
                    };
                    (
                        renames.original(&name.0).to_owned(),
                        literal_integer(value)?,
                    )
                }
                _ => return None,
            },
            ast::ForInitStatementData::Expression(Some(e)) => match &e.content {
                ast::ExprData::Assignment(target, op, value)
                    if matches!(op.content, ast::AssignmentOpData::Equal) =>
                {
                    let ast::ExprData::Variable(name) = &target.content else {
                        return None;
                    };
                    (
                        renames.original(&name.0).to_owned(),
                        literal_integer(value)?,
                    )
                }
                _ => return None,
            },
            _ => return None,
        };
        let ast::ConditionData::Expr(condition) = &rest.condition.as_ref()?.content else {
            return None;
        };
        let ast::ExprData::Binary(op, left, right) = &condition.content else {
            return None;
        };
        let ast::ExprData::Variable(name) = &left.content else {
            return None;
        };
        if renames.original(&name.0) != variable {
            return None;
        }
        let end = literal_integer(right)?;
        let step = match &rest.post_expr.as_deref()?.content {
            ast::ExprData::PostInc(_) => 1,
            ast::ExprData::PostDec(_) => -1,
            ast::ExprData::Unary(op, _) => match op.content {
                ast::UnaryOpData::Inc => 1,
                ast::UnaryOpData::Dec => -1,
                _ => return None,
            },
            ast::ExprData::Assignment(_, op, value) => {
                let k = literal_integer(value)?;
                match op.content {
                    ast::AssignmentOpData::Add => k,
                    ast::AssignmentOpData::Sub => -k,
                    _ => return None,
                }
            }
            _ => return None,
        };
        if step == 0 {
            return None;
        }
        use ast::BinaryOpData as B;
        let span = match op.content {
            B::Lt if step > 0 => end - start,
            B::Lte if step > 0 => end - start + 1,
            B::Gt if step < 0 => start - end,
            B::Gte if step < 0 => start - end + 1,
            B::NonEqual if (end - start) % step == 0 && (end - start) / step >= 0 => {
                return u64::try_from((end - start) / step).ok();
            }
            _ => return None,
        };
        let magnitude = step.abs();
        let count = if span <= 0 {
            0
        } else {
            (span + magnitude - 1) / magnitude
        };
        u64::try_from(count).ok().filter(|c| *c <= 1 << 20)
    };
    attempt().map_or(Trips::Unknown, Trips::Known)
}

/// How to cost a shader.
#[derive(Clone, Copy)]
pub struct Options<'a> {
    pub profile: &'a Profile,
    /// For a branch or loop statement, whether its condition is uniform.
    pub uniform: &'a dyn Fn(NodeId) -> Option<bool>,
    /// Count every loop body once (the static cost).
    pub loops_once: bool,
    /// Statements that only compute dead values (`sema::dead`): free.
    pub dead: &'a NodeSet,
    /// The shader's call graph (`sema::calls`): callees are costed before
    /// their callers, so no walk recurses from a call into its callee.
    pub calls: &'a crate::sema::calls::CallGraph,
}

/// Costs every function of a shader for a profile; `uniform` says, for a
/// branch or loop statement, whether its condition is uniform;
/// `loops_once` counts every loop body once (the static cost); statements in
/// `dead` (those that only compute dead values) cost nothing.
pub fn analyse(
    unit: &ast::TranslationUnit,
    resolution: &Resolution,
    renames: &Renames,
    types: &crate::sema::ids::NodeMap<Ty>,
    options: &Options<'_>,
) -> ShaderCost {
    let Options {
        profile,
        uniform,
        loops_once,
        dead,
        calls,
    } = *options;
    let mut definitions = HashMap::new();
    let mut order = Vec::new();
    for external in &unit.0 {
        if let ast::ExternalDeclarationData::FunctionDefinition(f) = &external.content {
            let name = renames.original(&f.prototype.name.0).to_owned();
            if !definitions.contains_key(&name) {
                order.push((name.clone(), node_span(&f.prototype.name)));
            }
            definitions.insert(name, f);
        }
    }
    let (operators, functions) = lookups();
    let mut walker = Walker {
        renames,
        resolution,
        types,
        uniform,
        width: f64::from(profile.width.max(1)),
        definitions,
        memo: HashMap::new(),
        active: HashSet::new(),
        function: String::new(),
        multiplier: 1.0,
        divergent_depth: 0,
        else_if_nested: None,
        effects: 0,
        last_selectable: false,
        unknown_trips: false,
        branches: Vec::new(),
        at: BTreeMap::new(),
        recording: true,
        operators,
        functions,
        constants: constants(unit, renames),
        loops_once,
        dead,
    };
    let mut costs = Vec::new();
    for (name, span) in &order {
        let definition = walker.definitions[name];
        walker.callees_first(name, calls);
        walker.function = name.clone();
        walker.multiplier = 1.0;
        walker.unknown_trips = false;
        walker.recording = true;
        walker.active = HashSet::from([name.clone()]);
        let cost = walker.list(&definition.statement.statement_list);
        costs.push(FunctionCost {
            name: name.clone(),
            span: *span,
            cost,
            unknown_trips: walker.unknown_trips,
        });
    }
    let mut branches = walker.branches;
    branches.sort_by_key(|b| (b.span.file, b.span.start));
    ShaderCost {
        profile: profile.name.clone(),
        main: costs.iter().find(|c| c.name == "main").cloned(),
        functions: costs,
        branches,
        at: walker.at,
    }
}

/// Whether a side of an `if` is at most one assignment, or an `if` whose
/// sides are: the shape compilers turn into a select.
fn flattenable(statement: &ast::Statement) -> bool {
    use ast::StatementData as S;
    match &statement.content {
        S::Expression(expression) => match &expression.0 {
            None => true,
            Some(expr) => matches!(expr.content, ast::ExprData::Assignment(..)),
        },
        S::Compound(compound) => match compound.statement_list.as_slice() {
            [] => true,
            [only] => flattenable(only),
            _ => false,
        },
        S::Selection(selection) => match &selection.rest.content {
            ast::SelectionRestStatementData::Statement(then) => flattenable(then),
            ast::SelectionRestStatementData::Else(then, otherwise) => {
                flattenable(then) && flattenable(otherwise)
            }
        },
        _ => false,
    }
}
