//! Expression typing over the tree, conservatively: where every type involved is
//! known (user declarations, literals, constructors, the builtin variables the
//! tables type), it finds assignments and initializers that do not convert,
//! operators with no matching operands, bad swizzles and missing members, and
//! `return`s and conditions of the wrong type. Everything else is `Unknown`.

use std::collections::{HashMap, HashSet};

use super::builtins::builtins;
use super::consteval::{self, Const, Value};
use super::ids::NodeId;
use super::memory::{ImageComponent, Memory, MemoryQualifier};
use super::qualifiers::ReadOnly;
use super::resolve::{node_span, Resolution, SymbolKind};
use super::types::{self, arithmetic, assignable, common_base, swizzle, Base, Ty};
use crate::syntax::ast;
use crate::syntax::keywords::Renames;
use crate::syntax::Span;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ProblemKind {
    /// A value of one type where another is required.
    Mismatch,
    /// An operator applied to operands it has no form for.
    Operands,
    /// A swizzle or member that does not exist.
    Member,
    /// A constant index outside a vector, matrix or sized array.
    Index,
    /// An array of samplers or images indexed by a non-constant expression
    /// where the version allows only constant indices.
    OpaqueIndex,
    /// A fragment output array indexed by a non-constant expression where
    /// the version allows only constant indices (ESSL).
    OutputIndex,
    /// An array of uniform or shader storage blocks indexed by a
    /// non-constant expression where the version allows only constant indices.
    BlockIndex,
    /// An array declared with a size that is not positive.
    ArraySize,
    /// A call no declared overload of a user function accepts.
    Overload,
    /// A write to something that cannot be written.
    ReadOnly,
    /// A `switch` on a non-integer, a repeated `case`, or a second `default`.
    Switch,
    /// A non-constant expression where the version requires a constant one.
    NotConstant,
    /// A builtin's argument that must be a constant expression (in a range) and is not.
    ConstantArgument,
    /// A builtin's argument that must name a buffer, shared or input variable and does not.
    ArgumentStorage,
    /// An implicit conversion that can lose the sign or precision (not an error).
    Lossy,
    /// `{ }` where the grammar needs at least one initializer.
    EmptyInitializer,
    /// A constructor whose arguments cannot build its type.
    Constructor,
    /// `{ ... }` where the version has no initializer lists.
    InitializerList,
    /// A memory access its memory qualifiers forbid: a read of a `writeonly`
    /// buffer variable, an image builtin that reads a `writeonly` image or
    /// writes a `readonly` one, a load or atomic on an image without a format,
    /// a memory qualifier dropped by a user function's parameter.
    Memory,
}

const WRITEONLY_NOTE: &str = "a `writeonly` buffer variable can be written, never read (`+=`, `++` and `inout` arguments read it too)";

#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TypeProblem {
    pub kind: ProblemKind,
    pub span: Span,
    pub message: String,
    pub note: Option<String>,
    /// A second place that explains the problem (the non-constant part of an expression).
    pub label: Option<(Span, String)>,
}

pub fn check(
    unit: &ast::TranslationUnit,
    resolution: &Resolution,
    renames: &Renames,
    number: u16,
    es: bool,
    target: Option<&super::builtins::Target<'_>>,
) -> Vec<TypeProblem> {
    run(unit, resolution, renames, number, es, target, false).problems
}

/// `check`, and the type of every expression it visited.
pub fn check_with_types(
    unit: &ast::TranslationUnit,
    resolution: &Resolution,
    renames: &Renames,
    number: u16,
    es: bool,
    target: Option<&super::builtins::Target<'_>>,
) -> TypeFacts {
    run(unit, resolution, renames, number, es, target, true)
}

/// The type of every expression the typer visits, by span (`Unknown` where
/// glint does not model it), for analyses that weigh operations by their
/// component count.
pub fn expression_types(
    unit: &ast::TranslationUnit,
    resolution: &Resolution,
    renames: &Renames,
    number: u16,
    es: bool,
) -> crate::sema::ids::NodeMap<Ty> {
    run(unit, resolution, renames, number, es, None, true).types
}

fn run(
    unit: &ast::TranslationUnit,
    resolution: &Resolution,
    renames: &Renames,
    number: u16,
    es: bool,
    target: Option<&super::builtins::Target<'_>>,
    record: bool,
) -> TypeFacts {
    // A function's return type, when every declaration of the name agrees.
    let mut returns: HashMap<String, Option<Ty>> = HashMap::new();
    for symbol in resolution
        .symbols
        .iter()
        .filter(|s| s.kind == SymbolKind::Function)
    {
        let entry = returns
            .entry(symbol.name.clone())
            .or_insert_with(|| Some(symbol.ty.clone()));
        if entry.as_ref() != Some(&symbol.ty) {
            *entry = None;
        }
    }
    let signatures = signatures(unit, renames);
    let mut checker = Checker {
        target,
        signatures,
        resolution,
        renames,
        returns,
        number,
        es,
        conversions: target.map_or_else(
            || types::Conversions::of_version(number, es),
            types::Conversions::of,
        ),
        user_functions_hide_builtins: target
            .is_some_and(|t| builtins().feature("user-functions-hide-builtins", t)),
        separate_function_names: target
            .is_some_and(|t| !builtins().feature("shared-function-namespace", t)),
        final_label_needs_statement: target
            .is_some_and(|t| builtins().feature("switch-final-label-statement", t)),
        opaque_values: target.is_some_and(|t| builtins().feature("opaque-variables", t)),
        reported_increment: None,
        // Without a target (tests of the typer alone) nothing is reported.
        dynamic_opaque_indexing: target
            .is_none_or(|t| builtins().feature("dynamic-opaque-indexing", t)),
        return_conversions: target
            .is_none_or(|t| builtins().feature("implicit-return-conversion", t)),
        dynamic_uniform_block_indexing: target
            .is_none_or(|t| builtins().feature("dynamic-uniform-block-index", t)),
        dynamic_buffer_block_indexing: target
            .is_none_or(|t| builtins().feature("dynamic-buffer-block-index", t)),
        dynamic_output_indexing: target.is_none_or(|t| {
            t.stage != Some(crate::syntax::Stage::Fragment)
                || builtins().feature("dynamic-fragment-output-index", t)
        }),
        scalar_swizzle: target.is_none_or(|t| builtins().feature("scalar-swizzle", t)),
        problems: Vec::new(),
        return_type: None,
        constants: HashMap::new(),
        types: record.then(Default::default),
        folded: HashMap::new(),
        stored: HashSet::new(),
        memory_reported: HashSet::new(),
        declared_overloads: HashSet::new(),
    };
    for external in &unit.0 {
        match &external.content {
            ast::ExternalDeclarationData::Declaration(declaration) => {
                if let ast::DeclarationData::FunctionPrototype(prototype) = &declaration.content {
                    checker.written_array_parameters(prototype);
                    checker.declare_overload(prototype);
                }
                checker.fold_layouts(declaration);
                checker.declaration(declaration)
            }
            ast::ExternalDeclarationData::FunctionDefinition(definition) => {
                checker.written_array_parameters(&definition.prototype);
                checker.declare_overload(&definition.prototype);
                if let Some(qualifier) = &definition.prototype.ty.qualifier {
                    checker.fold_layout(qualifier);
                }
                checker.return_type = Some(types::from_specifier(&definition.prototype.ty.ty));
                for statement in &definition.statement.statement_list {
                    checker.statement(statement);
                }
                checker.return_type = None;
            }
            ast::ExternalDeclarationData::Preprocessor(_) => {}
        }
    }
    TypeFacts {
        problems: checker.problems,
        types: checker.types.unwrap_or_default(),
        folded: checker.folded,
    }
}

/// What the typer finds: problems, and (when asked) every expression's type;
/// always the folded layout values.
#[derive(Debug, Default)]
pub struct TypeFacts {
    pub problems: Vec<TypeProblem>,
    pub types: crate::sema::ids::NodeMap<Ty>,
    /// Layout qualifier values that are constant expressions, folded with
    /// the shader's `const` variables (GLSL 4.40 §4.4, ARB_enhanced_layouts).
    pub folded: HashMap<NodeId, consteval::Value>,
}

/// A binary operator as written.
/// The binary operator of a compound assignment (`+=` is `+`).
fn compound_operator(op: &ast::AssignmentOpData) -> Option<ast::BinaryOpData> {
    use ast::AssignmentOpData as A;
    use ast::BinaryOpData as B;
    Some(match op {
        A::Equal => return None,
        A::Mult => B::Mult,
        A::Div => B::Div,
        A::Mod => B::Mod,
        A::Add => B::Add,
        A::Sub => B::Sub,
        A::LShift => B::LShift,
        A::RShift => B::RShift,
        A::And => B::BitAnd,
        A::Xor => B::BitXor,
        A::Or => B::BitOr,
    })
}

pub fn binary_symbol(op: &ast::BinaryOpData) -> &'static str {
    use ast::BinaryOpData as B;
    match op {
        B::Or => "||",
        B::Xor => "^^",
        B::And => "&&",
        B::BitOr => "|",
        B::BitXor => "^",
        B::BitAnd => "&",
        B::Equal => "==",
        B::NonEqual => "!=",
        B::Lt => "<",
        B::Gt => ">",
        B::Lte => "<=",
        B::Gte => ">=",
        B::LShift => "<<",
        B::RShift => ">>",
        B::Add => "+",
        B::Sub => "-",
        B::Mult => "*",
        B::Div => "/",
        B::Mod => "%",
    }
}

/// One declared overload of a user function.
#[derive(Debug, Clone)]
struct Signature {
    parameters: Vec<Ty>,
    /// Per parameter: copied in, copied out.
    directions: Vec<(bool, bool)>,
    /// Per parameter: its memory qualifiers.
    memory: Vec<Memory>,
    returns: Ty,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Storage {
    Const,
    /// `uniform`, `in`, `out`, `buffer`, `shared`...: not judged for constness.
    Other,
}

/// The storage qualifier of a declaration, if any.
fn storage_of(qualifier: Option<&ast::TypeQualifier>) -> Option<Storage> {
    let qualifier = qualifier?;
    let mut found = None;
    for spec in &qualifier.qualifiers {
        if let ast::TypeQualifierSpecData::Storage(storage) = &spec.content {
            found = Some(match storage.content {
                ast::StorageQualifierData::Const => Storage::Const,
                _ => Storage::Other,
            });
            if found == Some(Storage::Other) {
                break;
            }
        }
    }
    found
}

/// (in, out) for a parameter's qualifiers: `out` copies out only, `inout` both ways.
fn direction(qualifier: Option<&ast::TypeQualifier>) -> (bool, bool) {
    let mut result = (true, false);
    for spec in qualifier.into_iter().flat_map(|q| q.qualifiers.iter()) {
        if let ast::TypeQualifierSpecData::Storage(storage) = &spec.content {
            match storage.content {
                ast::StorageQualifierData::Out => result = (false, true),
                ast::StorageQualifierData::InOut => result = (true, true),
                _ => {}
            }
        }
    }
    result
}

/// Whether an argument fits a parameter in the directions it is copied.
pub(crate) fn fits(
    argument: &Ty,
    parameter: &Ty,
    copy: (bool, bool),
    conversions: types::Conversions,
) -> bool {
    (!copy.0 || assignable(argument, parameter, conversions))
        && (!copy.1 || assignable(parameter, argument, conversions))
}

/// Each signature as a call would spell it: `` `f(float, int)` ``.
fn spelled_signatures<'s>(
    name: &str,
    signatures: impl Iterator<Item = &'s Signature>,
) -> Vec<String> {
    signatures
        .map(|c| {
            let parameters: Vec<String> = c.parameters.iter().map(Ty::to_string).collect();
            format!("`{name}({})`", parameters.join(", "))
        })
        .collect()
}

/// How one argument reaches its parameter, for the best-match ranking of
/// GLSL 4.00 §6.1.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Conversion {
    Exact,
    FloatToDouble,
    IntegerToFloat,
    IntegerToDouble,
    Other,
}

fn conversion(from: &Ty, to: &Ty) -> Conversion {
    if from == to {
        return Conversion::Exact;
    }
    match (from.base(), to.base()) {
        (Some(Base::Float), Some(Base::Double)) => Conversion::FloatToDouble,
        (Some(Base::Int | Base::UInt), Some(Base::Float)) => Conversion::IntegerToFloat,
        (Some(Base::Int | Base::UInt), Some(Base::Double)) => Conversion::IntegerToDouble,
        _ => Conversion::Other,
    }
}

/// GLSL 4.60 §6.1: an exact match is better than any conversion; float to
/// double better than any other conversion; int or uint to float better than
/// int or uint to double. Other pairs are neither better nor worse.
fn better_conversion(a: Conversion, b: Conversion) -> bool {
    use Conversion::*;
    match (a, b) {
        (Exact, other) => other != Exact,
        (FloatToDouble, other) => !matches!(other, Exact | FloatToDouble),
        (IntegerToFloat, IntegerToDouble) => true,
        _ => false,
    }
}

/// Whether `a` is a better match than `b` for the call: better for some
/// argument and worse for none. An `in` argument converts to the parameter,
/// an `out` parameter to the argument.
fn better_match(a: &Signature, b: &Signature, arguments: &[Ty]) -> bool {
    let rank = |s: &Signature, i: usize| {
        let (argument, parameter) = (&arguments[i], &s.parameters[i]);
        if s.directions[i].0 {
            conversion(argument, parameter)
        } else {
            conversion(parameter, argument)
        }
    };
    let mut some_better = false;
    for i in 0..arguments.len() {
        let (ra, rb) = (rank(a, i), rank(b, i));
        if better_conversion(rb, ra) {
            return false;
        }
        some_better |= better_conversion(ra, rb);
    }
    some_better
}

/// The user functions' overloads by name, from prototypes and definitions
/// (duplicates, a prototype and its definition, collapse).
fn signatures(unit: &ast::TranslationUnit, renames: &Renames) -> HashMap<String, Vec<Signature>> {
    let mut out: HashMap<String, Vec<Signature>> = HashMap::new();
    for prototype in super::resolve::function_prototypes(unit) {
        let signature = signature_of(prototype);
        let entry = out
            .entry(renames.original(&prototype.name.0).to_owned())
            .or_default();
        if !entry.iter().any(|s| s.parameters == signature.parameters) {
            entry.push(signature);
        }
    }
    out
}

/// The overload a prototype (or a definition's) declares.
fn signature_of(prototype: &ast::FunctionPrototype) -> Signature {
    {
        let mut parameters = Vec::new();
        let mut directions = Vec::new();
        let mut memory = Vec::new();
        for parameter in &prototype.parameters {
            let (qualifier, ty) = match &parameter.content {
                ast::FunctionParameterDeclarationData::Named(qualifier, declarator) => {
                    let ty = types::from_specifier(&declarator.ty);
                    let ty = match &declarator.ident.array_spec {
                        Some(array) => types::with_array(ty, array),
                        None => ty,
                    };
                    (qualifier.as_ref(), ty)
                }
                ast::FunctionParameterDeclarationData::Unnamed(qualifier, specifier) => {
                    (qualifier.as_ref(), types::from_specifier(specifier))
                }
            };
            if ty == Ty::Void {
                continue;
            }
            parameters.push(ty);
            directions.push(direction(qualifier));
            memory.push(Memory::of(qualifier));
        }
        Signature {
            parameters,
            directions,
            memory,
            returns: types::from_specifier(&prototype.ty.ty),
        }
    }
}

struct Checker<'a> {
    target: Option<&'a super::builtins::Target<'a>>,
    signatures: HashMap<String, Vec<Signature>>,
    /// The overloads declared so far in the walk, by name and parameter
    /// types: a call may use only those (GLSL 4.60 §6.1, "All functions must
    /// be either declared with a prototype or defined with a body before they
    /// are called").
    declared_overloads: HashSet<(String, Vec<Ty>)>,
    resolution: &'a Resolution,
    renames: &'a Renames,
    returns: HashMap<String, Option<Ty>>,
    number: u16,
    es: bool,
    /// The version's implicit conversions and overload ranking.
    conversions: types::Conversions,
    /// A user function hides the builtins of its name (GLSL 1.20 on; the
    /// `user-functions-hide-builtins` row); false without a target.
    user_functions_hide_builtins: bool,
    /// A `switch` must have a statement after its last label.
    final_label_needs_statement: bool,
    /// Samplers and images are values (bindless texture).
    opaque_values: bool,
    /// The `++`/`--` inside a chain already reported as no l-value.
    reported_increment: Option<NodeId>,
    /// Arrays of samplers and images may be indexed by non-constant
    /// (dynamically uniform) expressions.
    dynamic_opaque_indexing: bool,
    /// Whether a fragment output array may be indexed by a non-constant
    /// expression (`dynamic-fragment-output-index`; true outside fragment
    /// shaders).
    dynamic_output_indexing: bool,
    /// Whether arrays of uniform blocks (`dynamic-uniform-block-index`) and
    /// of shader storage blocks (`dynamic-buffer-block-index`) may be indexed
    /// by non-constant expressions.
    dynamic_uniform_block_indexing: bool,
    dynamic_buffer_block_indexing: bool,
    /// Whether a `return` value converts to the return type
    /// (`implicit-return-conversion`).
    return_conversions: bool,
    /// Whether component selection applies to scalars (`f.xx`), GLSL 4.20's
    /// addition (the `scalar-swizzle` row).
    scalar_swizzle: bool,
    /// Function names have a name space of their own (GLSL 1.10; the
    /// `shared-function-namespace` row absent); false without a target.
    separate_function_names: bool,
    problems: Vec<TypeProblem>,
    return_type: Option<Ty>,
    /// The constness of each `const` variable's initializer, by symbol index.
    constants: HashMap<usize, Const>,
    /// Every expression's type, when asked for (`expression_types`).
    types: Option<crate::sema::ids::NodeMap<Ty>>,
    /// The folded value of each layout qualifier's value that is a constant
    /// expression, by node, with the shader's constants in scope.
    folded: HashMap<NodeId, consteval::Value>,
    /// Expressions that are only written (the target of `=`, an `out`
    /// argument, the array of `.length()`), so not reads of their memory.
    stored: HashSet<NodeId>,
    /// Expressions whose memory access was reported once already.
    memory_reported: HashSet<NodeId>,
}

impl consteval::Env for Checker<'_> {
    fn variable(&self, name: &ast::Identifier) -> Const {
        let span = node_span(name);
        let shown = self.renames.original(&name.0);
        if let Some(index) = self.resolution.symbol_used(name) {
            let symbol = &self.resolution.symbols[index];
            if let Some(constness) = self.constants.get(&index) {
                return match constness {
                    Const::NotConstant { .. } => Const::NotConstant {
                        span,
                        why: format!(
                            "`{shown}` is `const` but its initializer is not a constant expression"
                        ),
                    },
                    other => other.clone(),
                };
            }
            let why = match symbol.kind {
                SymbolKind::Parameter => format!(
                    "`{shown}` is a function parameter, never a constant expression (even when `const`)"
                ),
                SymbolKind::Variable => match self.resolution.read_only.get(&index) {
                    Some(ReadOnly::Const) => return Const::Unknown,
                    Some(qualifier) => {
                        let what = match qualifier {
                            ReadOnly::Uniform => "a uniform",
                            ReadOnly::In => "a stage input",
                            ReadOnly::Attribute => "a vertex attribute",
                            _ => "a read-only variable",
                        };
                        format!("`{shown}` is {what}, not a constant")
                    }
                    None => format!("`{shown}` is not declared `const`"),
                },
                _ => return Const::Unknown,
            };
            return Const::NotConstant { span, why };
        }
        let mut rows = builtins().variable_rows(shown).peekable();
        if rows.peek().is_none() {
            return Const::Unknown;
        }
        let rows: Vec<_> = rows.collect();
        if rows.iter().all(|r| r.storage == "const") {
            Const::Constant
        } else if rows.iter().all(|r| r.storage != "const") {
            Const::NotConstant {
                span,
                why: format!("`{shown}` is a builtin variable, not a builtin constant"),
            }
        } else {
            Const::Unknown
        }
    }

    fn user_function(&self, name: &ast::Identifier) -> bool {
        let original = self.renames.original(&name.0);
        self.resolution.functions_anywhere.contains_key(original)
    }

    fn array_length(&self, expr: &ast::Expr) -> Option<u32> {
        let ast::ExprData::Variable(name) = &expr.content else {
            return None;
        };
        let index = self.resolution.symbol_used(name)?;
        match &self.resolution.symbols[index].ty {
            Ty::Array(_, Some(n)) => Some(*n),
            _ => None,
        }
    }

    fn sequence_is_constant(&self) -> bool {
        self.feature("sequence-constant-expressions")
    }

    fn builtin_calls_constant(&self) -> bool {
        self.feature("constant-builtin-calls")
    }
}

impl Checker<'_> {
    fn problem(&mut self, kind: ProblemKind, span: Span, message: String, note: Option<String>) {
        self.problems.push(TypeProblem {
            kind,
            span,
            message,
            note,
            label: None,
        });
    }

    fn problem_at(
        &mut self,
        kind: ProblemKind,
        span: Span,
        message: String,
        label: (Span, String),
    ) {
        self.problems.push(TypeProblem {
            kind,
            span,
            message,
            note: None,
            label: Some(label),
        });
    }

    /// The constness of `expr`, through this shader's symbols.
    fn constness(&self, expr: &ast::Expr) -> Const {
        consteval::eval(expr, self)
    }

    fn initializer_constness(&self, initializer: &ast::Initializer) -> Const {
        match &initializer.content {
            ast::InitializerData::Simple(expr) => self.constness(expr),
            ast::InitializerData::List(items) => {
                let mut result = Const::Constant;
                for item in items {
                    match self.initializer_constness(item) {
                        c @ Const::NotConstant { .. } => return c,
                        Const::Unknown => result = Const::Unknown,
                        _ => {}
                    }
                }
                result
            }
        }
    }

    /// Why the target lacks the `rules/language.toml` feature `name`, said of
    /// `what`: the version that brings it and the extensions that do.
    fn missing_note(&self, name: &str, what: &str) -> String {
        let Some(target) = self.target else {
            return format!("{what} are not available here");
        };
        let remedy = builtins().feature_remedy(name, target);
        let family = if self.es { " es" } else { "" };
        let mut ways: Vec<String> = remedy
            .from
            .map(|v| format!("`#version {v}{family}`"))
            .into_iter()
            .collect();
        ways.extend(
            remedy
                .extensions
                .iter()
                .map(|e| format!("`#extension {e} : enable`")),
        );
        if ways.is_empty() {
            format!(
                "{what} are not part of {}",
                if self.es { "ESSL" } else { "this version" }
            )
        } else {
            format!("{what} need {}", ways.join(" or "))
        }
    }

    fn feature(&self, name: &str) -> bool {
        self.target
            .is_none_or(|target| builtins().feature(name, target))
    }

    /// Folds the layout values of a global declaration's qualifiers (the
    /// declaration's own, a block's, its members').
    fn fold_layouts(&mut self, declaration: &ast::Declaration) {
        match &declaration.content {
            ast::DeclarationData::InitDeclaratorList(list) => {
                if let Some(qualifier) = &list.head.ty.qualifier {
                    self.fold_layout(qualifier);
                }
            }
            ast::DeclarationData::TypeOnly(qualifier) => self.fold_layout(qualifier),
            ast::DeclarationData::Block(block) => {
                self.fold_layout(&block.qualifier);
                for field in &block.fields {
                    if let Some(qualifier) = &field.qualifier {
                        self.fold_layout(qualifier);
                    }
                }
            }
            ast::DeclarationData::FunctionPrototype(prototype) => {
                if let Some(qualifier) = &prototype.ty.qualifier {
                    self.fold_layout(qualifier);
                }
            }
            ast::DeclarationData::Precision(..) | ast::DeclarationData::Invariant(_) => {}
        }
    }

    fn fold_layout(&mut self, qualifier: &ast::TypeQualifier) {
        for spec in &qualifier.qualifiers {
            let ast::TypeQualifierSpecData::Layout(layout) = &spec.content else {
                continue;
            };
            for id in &layout.ids {
                let ast::LayoutQualifierSpecData::Identifier(_, Some(expr)) = &id.content else {
                    continue;
                };
                if consteval::is_literal(expr) {
                    continue;
                }
                if let Some(value) = consteval::eval(expr, &*self).value() {
                    self.folded.insert(NodeId::of(expr), value);
                }
            }
        }
    }

    /// An `out` or `inout` parameter copies its value back by assignment,
    /// which arrays lack before GLSL 1.20 and ESSL 3.00.
    fn written_array_parameters(&mut self, prototype: &ast::FunctionPrototype) {
        for parameter in &prototype.parameters {
            let (qualifier, specifier, declarator_array) = match &parameter.content {
                ast::FunctionParameterDeclarationData::Named(qualifier, declarator) => (
                    qualifier.as_ref(),
                    &declarator.ty,
                    declarator.ident.array_spec.is_some(),
                ),
                ast::FunctionParameterDeclarationData::Unnamed(qualifier, specifier) => {
                    (qualifier.as_ref(), specifier, false)
                }
            };
            let array = declarator_array || specifier.array_specifier.is_some();
            if array && direction(qualifier).1 {
                self.lacks(
                    "array-assignment-and-equality",
                    ProblemKind::ReadOnly,
                    node_span(parameter),
                    "an `out` or `inout` array parameter is not available",
                );
            }
        }
    }

    fn lacks(&mut self, feature: &str, kind: ProblemKind, span: Span, what: &str) -> bool {
        if self.feature(feature) {
            return false;
        }
        let version = format!(
            "GLSL {}{}.{:02}",
            if self.es { "ES " } else { "" },
            self.number / 100,
            self.number % 100
        );
        let note = builtins()
            .features
            .iter()
            .find(|row| row.name == feature)
            .map(|row| format!("see {}", row.presence.spec));
        self.problem(kind, span, format!("{what} in {version}"), note);
        true
    }

    fn declared(&self, name: &ast::Identifier) -> Ty {
        self.resolution
            .symbol_declared(name)
            .map_or(Ty::Unknown, |index| {
                self.known(self.resolution.symbols[index].ty.clone())
            })
    }

    /// A named type is modelled only when it is a struct or block of the shader;
    /// other type names (extension types such as `float16_t`) are `Unknown`.
    fn known(&self, ty: Ty) -> Ty {
        match ty {
            Ty::Named(ref name) if !self.resolution.members.contains_key(name) => Ty::Unknown,
            Ty::Array(element, size) => match self.known(*element) {
                Ty::Unknown => Ty::Unknown,
                element => Ty::Array(Box::new(element), size),
            },
            other => other,
        }
    }

    fn check_initializer(&mut self, target: Ty, initializer: &ast::Initializer) {
        let ast::InitializerData::Simple(expr) = &initializer.content else {
            return;
        };
        let value = self.expr(expr);
        if target.is_known() && value.is_known() && !assignable(&value, &target, self.conversions) {
            self.problem(
                ProblemKind::Mismatch,
                node_span(expr),
                format!("cannot initialise a `{target}` with a `{value}`"),
                self.conversion_note(&value, &target),
            );
        } else {
            self.lossy(&value, &target, expr);
        }
    }

    /// An implicit conversion that can change the value: `int` to `uint` (the
    /// sign), `int` or `uint` to `float` (integers above 2^24). A constant whose
    /// value converts exactly is not reported.
    fn lossy(&mut self, from: &Ty, to: &Ty, expr: &ast::Expr) {
        let base = |ty: &Ty| match ty {
            Ty::Scalar(b) => Some((*b, 1)),
            Ty::Vector(b, n) => Some((*b, *n)),
            _ => None,
        };
        let (Some((from_base, n)), Some((to_base, m))) = (base(from), base(to)) else {
            return;
        };
        if n != m {
            return;
        }
        let why = match (from_base, to_base) {
            (Base::Int, Base::UInt) => "a negative value wraps around",
            (Base::Int | Base::UInt, Base::Float) => "integers above 2^24 (16777216) are rounded",
            _ => return,
        };
        if let Some(value) = self.constness(expr).value().and_then(Value::integer) {
            let exact = match to_base {
                Base::UInt => value >= 0,
                _ => value.abs() <= 1 << 24,
            };
            if exact {
                return;
            }
        }
        self.problem(
            ProblemKind::Lossy,
            node_span(expr),
            format!("implicit conversion from `{from}` to `{to}` may change the value"),
            Some(why.to_owned()),
        );
    }

    fn conversion_note(&self, from: &Ty, to: &Ty) -> Option<String> {
        let same_shape = from.width().is_some() && from.width() == to.width();
        if !same_shape {
            return None;
        }
        Some(if self.es {
            "GLSL ES has no implicit conversions: convert explicitly, for example with a constructor".to_owned()
        } else {
            format!(
                "no implicit conversion from `{from}` to `{to}` in GLSL {}.{:02}",
                self.number / 100,
                self.number % 100
            )
        })
    }

    fn array_sizes(&mut self, array: Option<&ast::ArraySpecifier>) {
        let Some(array) = array else { return };
        for dimension in &array.dimensions {
            let ast::ArraySpecifierDimensionData::ExplicitlySized(expr) = &dimension.content else {
                continue;
            };
            let ty = self.expr(expr);
            let span = node_span(expr);
            match self.constness(expr) {
                Const::Value(value) => match value.integer() {
                    Some(n) if n <= 0 => self.problem(
                        ProblemKind::ArraySize,
                        span,
                        format!("an array size must be positive, not {n}"),
                        None,
                    ),
                    Some(_) => {}
                    None => self.problem(
                        ProblemKind::ArraySize,
                        span,
                        format!("an array size must be an integer, not `{value}`"),
                        Some(
                            "the size is a constant integral expression (GLSL 4.60 §4.1.9)".into(),
                        ),
                    ),
                },
                Const::NotConstant { span: part, why } => self.problem_at(
                    ProblemKind::ArraySize,
                    span,
                    "an array size must be a constant integer expression".into(),
                    (part, why),
                ),
                Const::Constant if ty.is_known() && !ty.is_integer_scalar() => self.problem(
                    ProblemKind::ArraySize,
                    span,
                    format!("an array size must be an integer, not a `{ty}`"),
                    Some("the size is a constant integral expression (GLSL 4.60 §4.1.9)".into()),
                ),
                _ => {}
            }
        }
    }

    /// `{ }` is not in the grammar (GLSL 4.60 §9: `{ initializer-list }`);
    /// GL_EXT_null_initializer adds it, as the null value of the type it
    /// initialises, at any level of a list.
    fn empty_lists(&mut self, initializer: &ast::Initializer) {
        let ast::InitializerData::List(items) = &initializer.content else {
            return;
        };
        if items.is_empty() && !self.feature("null-initializer") {
            self.problem(
                ProblemKind::EmptyInitializer,
                node_span(initializer),
                "an initializer list needs at least one initializer".into(),
                Some("the grammar is `{ initializer-list }` (GLSL 4.60 §9); `{ }` needs GL_EXT_null_initializer".into()),
            );
        } else if !items.is_empty() && !self.feature("initializer-lists") {
            self.problem(
                ProblemKind::InitializerList,
                node_span(initializer),
                "this version has no `{ }` initializer lists".into(),
                Some("brace initializers came with GLSL 4.20 §4.1.11 (or GL_ARB_shading_language_420pack); before, an initializer is an expression".into()),
            );
            return;
        }
        for item in items {
            self.empty_lists(item);
        }
    }

    /// The symbol a declared name created.
    fn symbol_of(&self, name: &ast::Identifier) -> Option<usize> {
        self.resolution.symbol_declared(name)
    }

    /// Judge a declarator's initializer for constness, and remember a `const`'s.
    fn initializer_constness_check(
        &mut self,
        qualifier: Option<&ast::TypeQualifier>,
        name: &ast::Identifier,
        initializer: &ast::Initializer,
    ) {
        let storage = storage_of(qualifier);
        let Some(index) = self.symbol_of(name) else {
            return;
        };
        let global = self.resolution.symbols[index].depth == 0;
        let is_const = storage == Some(Storage::Const);
        let must = match storage {
            Some(Storage::Const) => global || !self.feature("non-constant-local-const-initializer"),
            None => global && !self.feature("non-constant-global-initializer"),
            Some(Storage::Other) => false,
        };
        if !is_const && !must {
            return;
        }
        let constness = self.initializer_constness(initializer);
        if must {
            if let Const::NotConstant { span, why } = &constness {
                let shown = self.renames.original(&name.0).to_owned();
                let message = if is_const {
                    format!("the initializer of `const` `{shown}` is not a constant expression")
                } else {
                    format!("the initializer of global `{shown}` is not a constant expression")
                };
                self.problem_at(
                    ProblemKind::NotConstant,
                    node_span(initializer),
                    message,
                    (*span, why.clone()),
                );
            }
        }
        if is_const {
            self.constants.insert(index, constness);
        }
    }

    fn declaration(&mut self, declaration: &ast::Declaration) {
        let ast::DeclarationData::InitDeclaratorList(list) = &declaration.content else {
            return;
        };
        self.array_sizes(list.head.array_specifier.as_ref());
        self.array_sizes(list.head.ty.ty.array_specifier.as_ref());
        for rest in &list.tail {
            self.array_sizes(rest.ident.array_spec.as_ref());
        }
        let qualifier = list.head.ty.qualifier.as_ref();
        let initializers = list
            .head
            .initializer
            .iter()
            .chain(list.tail.iter().filter_map(|r| r.initializer.as_ref()));
        for initializer in initializers {
            self.empty_lists(initializer);
        }
        if let (Some(name), Some(initializer)) = (&list.head.name, &list.head.initializer) {
            let target = self.declared(name);
            self.check_initializer(target, initializer);
            self.initializer_constness_check(qualifier, name, initializer);
        }
        for rest in &list.tail {
            if let Some(initializer) = &rest.initializer {
                let target = self.declared(&rest.ident.ident);
                self.check_initializer(target, initializer);
                self.initializer_constness_check(qualifier, &rest.ident.ident, initializer);
            }
        }
    }

    fn condition(&mut self, expr: &ast::Expr, what: &str) {
        let ty = self.expr(expr);
        if ty.is_known() && ty != Ty::Scalar(Base::Bool) {
            self.problem(
                ProblemKind::Mismatch,
                node_span(expr),
                format!("the condition of `{what}` must be a `bool`, not a `{ty}`"),
                Some("GLSL converts nothing to `bool` implicitly".into()),
            );
        }
    }

    fn statement(&mut self, statement: &ast::Statement) {
        match &statement.content {
            ast::StatementData::Declaration(declaration) => self.declaration(declaration),
            ast::StatementData::Expression(expression) => {
                if let Some(expr) = &expression.0 {
                    self.expr(expr);
                }
            }
            ast::StatementData::Selection(selection) => {
                self.condition(&selection.cond, "if");
                match &selection.rest.content {
                    ast::SelectionRestStatementData::Statement(then) => self.statement(then),
                    ast::SelectionRestStatementData::Else(then, otherwise) => {
                        self.statement(then);
                        self.statement(otherwise);
                    }
                }
            }
            ast::StatementData::Switch(switch) => {
                let reserved = crate::sema::tables::tables()
                    .word("switch")
                    .filter(|row| row.only_reserved_at(self.number, self.es));
                if let Some(row) = reserved {
                    let from = if self.es {
                        row.es_keyword_from
                            .map(|n| format!("GLSL ES {}.{:02}", n / 100, n % 100))
                    } else {
                        row.desktop_keyword_from
                            .map(|n| format!("GLSL {}.{:02}", n / 100, n % 100))
                    };
                    self.problem(
                        ProblemKind::Switch,
                        node_span(statement),
                        "`switch` is a reserved word in this version, not a statement".into(),
                        from.map(|from| format!("`switch` statements arrive with {from}")),
                    );
                }
                let head = self.expr(&switch.head);
                let integer = matches!(head, Ty::Scalar(Base::Int | Base::UInt));
                if head.is_known() && !integer {
                    self.problem(
                        ProblemKind::Switch,
                        node_span(&switch.head),
                        format!("`switch` needs an `int` or `uint`, not a `{head}`"),
                        None,
                    );
                }
                let mut labels: HashMap<i64, Span> = HashMap::new();
                let mut default: Option<Span> = None;
                for statement in &switch.body {
                    if let ast::StatementData::CaseLabel(label) = &statement.content {
                        match &label.content {
                            ast::CaseLabelData::Case(expr) => {
                                let value = match expr.content {
                                    ast::ExprData::IntConst(n) => Some(n as i64),
                                    ast::ExprData::UIntConst(n) => Some(n as i64),
                                    _ => None,
                                };
                                if let Some(value) = value {
                                    let span = node_span(label);
                                    if labels.insert(value, span).is_some() {
                                        self.problem(
                                            ProblemKind::Switch,
                                            span,
                                            format!(
                                                "`case {value}` appears twice in this `switch`"
                                            ),
                                            None,
                                        );
                                    }
                                }
                            }
                            ast::CaseLabelData::Def => {
                                let span = node_span(label);
                                if default.replace(span).is_some() {
                                    self.problem(
                                        ProblemKind::Switch,
                                        span,
                                        "a second `default` in this `switch`".into(),
                                        None,
                                    );
                                }
                            }
                        }
                    }
                    self.statement(statement);
                }
                let last_is_label = switch
                    .body
                    .last()
                    .is_some_and(|s| matches!(s.content, ast::StatementData::CaseLabel(_)));
                if self.final_label_needs_statement && last_is_label {
                    if let Some(last) = switch.body.last() {
                        self.problem(
                            ProblemKind::Switch,
                            node_span(last),
                            "the last label of this `switch` is followed by no statement".into(),
                            Some("a label must be followed by a statement before the end of its `switch`; a lone `break;` will do".into()),
                        );
                    }
                }
            }
            ast::StatementData::Iteration(iteration) => match &iteration.content {
                ast::IterationStatementData::While(condition, body) => {
                    if let ast::ConditionData::Expr(expr) = &condition.content {
                        self.condition(expr, "while");
                    }
                    self.statement(body);
                }
                ast::IterationStatementData::DoWhile(body, condition) => {
                    self.statement(body);
                    self.condition(condition, "do-while");
                }
                ast::IterationStatementData::For(init, rest, body) => {
                    match &init.content {
                        ast::ForInitStatementData::Declaration(declaration) => {
                            self.declaration(declaration)
                        }
                        ast::ForInitStatementData::Expression(Some(expr)) => {
                            self.expr(expr);
                        }
                        ast::ForInitStatementData::Expression(None) => {}
                    }
                    if let Some(condition) = &rest.condition {
                        if let ast::ConditionData::Expr(expr) = &condition.content {
                            self.condition(expr, "for");
                        }
                    }
                    if let Some(post) = &rest.post_expr {
                        self.expr(post);
                    }
                    self.statement(body);
                }
            },
            ast::StatementData::Jump(jump) => {
                if let ast::JumpStatementData::Return(value) = &jump.content {
                    self.return_statement(node_span(jump), value.as_deref());
                }
            }
            ast::StatementData::Compound(compound) => {
                for statement in &compound.statement_list {
                    self.statement(statement);
                }
            }
            ast::StatementData::CaseLabel(_) => {}
        }
    }

    fn return_statement(&mut self, span: Span, value: Option<&ast::Expr>) {
        let expected = self.return_type.clone().unwrap_or(Ty::Unknown);
        match value {
            Some(expr) => {
                let ty = self.expr(expr);
                if expected == Ty::Void {
                    self.problem(
                        ProblemKind::Mismatch,
                        node_span(expr),
                        "a `void` function cannot return a value".into(),
                        None,
                    );
                } else if expected.is_known() && ty.is_known() {
                    // Before GLSL 4.20 a returned value is not converted.
                    let conversions = if self.return_conversions {
                        self.conversions
                    } else {
                        types::Conversions::default()
                    };
                    if !assignable(&ty, &expected, conversions) {
                        let note = if assignable(&ty, &expected, self.conversions) {
                            Some("in this version a returned value is not converted: its type must be the function's return type".into())
                        } else {
                            self.conversion_note(&ty, &expected)
                        };
                        self.problem(
                            ProblemKind::Mismatch,
                            node_span(expr),
                            format!("returns a `{ty}` from a function that returns `{expected}`"),
                            note,
                        );
                    }
                }
            }
            None => {
                if expected.is_known() && expected != Ty::Void {
                    self.problem(
                        ProblemKind::Mismatch,
                        span,
                        format!("`return` without a value in a function that returns `{expected}`"),
                        None,
                    );
                }
            }
        }
    }

    fn variable(&self, name: &ast::Identifier) -> Ty {
        if let Some(index) = self.resolution.symbol_used(name) {
            let symbol = &self.resolution.symbols[index];
            return match symbol.kind {
                SymbolKind::Variable | SymbolKind::Parameter => self.known(symbol.ty.clone()),
                _ => Ty::Unknown,
            };
        }
        let original = self.renames.original(&name.0);
        let mut rows = builtins().variable_rows(original);
        match (rows.next(), rows.next()) {
            // One spelling of the type for every version: trust it.
            (Some(row), None) => types::from_table(&row.ty),
            (Some(row), Some(other))
                if row.ty == other.ty
                    && builtins().variable_rows(original).all(|r| r.ty == row.ty) =>
            {
                types::from_table(&row.ty)
            }
            _ => Ty::Unknown,
        }
    }

    fn expr(&mut self, expr: &ast::Expr) -> Ty {
        let ty = self.expr_inner(expr);
        if let Some(types) = &mut self.types {
            types.insert(NodeId::of(expr), ty.clone());
        }
        ty
    }

    fn expr_inner(&mut self, expr: &ast::Expr) -> Ty {
        match &expr.content {
            ast::ExprData::Variable(name) => {
                self.writeonly_variable(expr, name);
                self.variable(name)
            }
            ast::ExprData::IntConst(_) => Ty::Scalar(Base::Int),
            ast::ExprData::UIntConst(_) => Ty::Scalar(Base::UInt),
            ast::ExprData::BoolConst(_) => Ty::Scalar(Base::Bool),
            ast::ExprData::FloatConst(_) => Ty::Scalar(Base::Float),
            ast::ExprData::DoubleConst(_) => Ty::Scalar(Base::Double),
            ast::ExprData::Unary(op, operand) => {
                if matches!(op.content, ast::UnaryOpData::Inc | ast::UnaryOpData::Dec) {
                    self.increment_target(expr, operand);
                }
                let ty = self.expr(operand);
                self.unary(expr, &op.content, ty)
            }
            ast::ExprData::PostInc(operand) | ast::ExprData::PostDec(operand) => {
                self.increment_target(expr, operand);
                let ty = self.expr(operand);
                let op = if matches!(expr.content, ast::ExprData::PostInc(_)) {
                    ast::UnaryOpData::Inc
                } else {
                    ast::UnaryOpData::Dec
                };
                self.arithmetic_unary(expr, &op, ty)
            }
            ast::ExprData::Binary(op, left, right) => {
                let (l, r) = (self.expr(left), self.expr(right));
                self.binary(expr, &op.content, l, r)
            }
            ast::ExprData::Ternary(condition, then, otherwise) => {
                self.condition(condition, "?:");
                let (a, b) = (self.expr(then), self.expr(otherwise));
                self.ternary(expr, a, b)
            }
            ast::ExprData::Assignment(target, op, value) => {
                self.assignment(expr, target, op, value)
            }
            ast::ExprData::Bracket(base, index) => self.bracket(base, index),
            ast::ExprData::Dot(base, field) => {
                let ty = self.expr(base);
                if let Ty::Named(block) = &ty {
                    self.writeonly_member(expr, block, field);
                }
                let field_name = self.renames.original(&field.0).to_owned();
                match &ty {
                    Ty::Vector(b, _) | Ty::Scalar(b)
                        if matches!(ty, Ty::Vector(..)) || self.scalar_swizzle =>
                    {
                        let width = match ty {
                            Ty::Vector(_, n) => n,
                            _ => 1,
                        };
                        match swizzle(*b, width, &field_name) {
                            Ok(result) => result,
                            Err(why) => {
                                self.problem(
                                    ProblemKind::Member,
                                    node_span(field),
                                    format!("`.{field_name}` is not a swizzle of `{ty}`"),
                                    Some(why),
                                );
                                Ty::Unknown
                            }
                        }
                    }
                    Ty::Scalar(_) => {
                        self.problem(
                            ProblemKind::Member,
                            node_span(field),
                            format!("`.{field_name}` selects components of a scalar `{ty}`"),
                            Some(self.missing_note("scalar-swizzle", "swizzles of scalars")),
                        );
                        Ty::Unknown
                    }
                    Ty::Opaque(name) => {
                        self.problem(
                            ProblemKind::Member,
                            node_span(field),
                            format!("a `{name}` has no components or members"),
                            None,
                        );
                        Ty::Unknown
                    }
                    Ty::Named(name) => match self.resolution.members.get(name) {
                        Some(members) => match members.iter().find(|(m, _)| *m == field_name) {
                            Some((_, member)) => member.clone(),
                            None => {
                                let list: Vec<String> =
                                    members.iter().map(|(m, _)| format!("`{m}`")).collect();
                                self.problem(
                                    ProblemKind::Member,
                                    node_span(field),
                                    format!("`{name}` has no member `{field_name}`"),
                                    Some(format!("its members are {}", list.join(", "))),
                                );
                                Ty::Unknown
                            }
                        },
                        None => Ty::Unknown,
                    },
                    _ => Ty::Unknown,
                }
            }
            ast::ExprData::FunCall(function, arguments) => self.call(expr, function, arguments),
            ast::ExprData::Comma(left, right) => {
                self.expr(left);
                self.expr(right)
            }
        }
    }

    /// Checks a constructor's arguments against the type it builds (GLSL 4.60
    /// §5.4, ESSL 3.00 §5.4) and returns the type built: an array constructor
    /// without a size is sized by its arguments.
    fn constructor(
        &mut self,
        expr: &ast::Expr,
        ty: &Ty,
        arguments: &[ast::Expr],
        argument_types: &[Ty],
    ) -> Ty {
        if !argument_types.iter().all(Ty::is_known) {
            return match ty {
                Ty::Array(element, None) => {
                    Ty::Array(element.clone(), Some(arguments.len() as u32))
                }
                other => other.clone(),
            };
        }
        let span = node_span(expr);
        match ty {
            Ty::Array(element, size) => {
                self.lacks(
                    "array-constructors",
                    ProblemKind::Constructor,
                    span,
                    "array constructors are not available",
                );
                if let Some(size) = size {
                    if *size as usize != arguments.len() {
                        self.problem(
                            ProblemKind::Constructor,
                            span,
                            format!(
                                "`{ty}` is built from {size} arguments, not {}",
                                arguments.len()
                            ),
                            Some("an array constructor takes exactly one argument per element (GLSL 4.60 §5.4.4)".into()),
                        );
                    }
                }
                for (argument, argument_ty) in arguments.iter().zip(argument_types) {
                    if !assignable(argument_ty, element, self.conversions) {
                        self.problem(
                            ProblemKind::Constructor,
                            node_span(argument),
                            format!("a `{argument_ty}` cannot be an element of `{ty}`"),
                            Some(format!(
                                "each argument must be a `{element}`{} (GLSL 4.60 §5.4.4)",
                                if self.es {
                                    ""
                                } else {
                                    " or convert to one implicitly"
                                }
                            )),
                        );
                    }
                }
                Ty::Array(
                    element.clone(),
                    Some(size.unwrap_or(arguments.len() as u32)),
                )
            }
            Ty::Named(name) => {
                let Some(members) = self.resolution.members.get(name).cloned() else {
                    return ty.clone();
                };
                // A structure without members is already an error (of the grammar).
                if members.is_empty() {
                    return ty.clone();
                }
                if members.len() != arguments.len() {
                    self.problem(
                        ProblemKind::Constructor,
                        span,
                        format!(
                            "`{name}` has {} members but its constructor is given {} argument{}",
                            members.len(),
                            arguments.len(),
                            if arguments.len() == 1 { "" } else { "s" }
                        ),
                        Some("a structure constructor takes one argument per member, in order (GLSL 4.60 §5.4.3)".into()),
                    );
                    return ty.clone();
                }
                for ((argument, argument_ty), (member, member_ty)) in
                    arguments.iter().zip(argument_types).zip(&members)
                {
                    if member_ty.is_known() && !assignable(argument_ty, member_ty, self.conversions)
                    {
                        self.problem(
                            ProblemKind::Constructor,
                            node_span(argument),
                            format!("a `{argument_ty}` cannot set the member `{member}` of `{name}`, a `{member_ty}`"),
                            Some("each argument must have its member's type, or convert to it implicitly (GLSL 4.60 §5.4.3)".into()),
                        );
                    }
                }
                ty.clone()
            }
            Ty::Scalar(_) | Ty::Vector(..) | Ty::Matrix(..) => {
                self.numeric_constructor(span, ty, arguments, argument_types);
                ty.clone()
            }
            _ => ty.clone(),
        }
    }

    /// Scalar, vector and matrix constructors (GLSL 4.60 §5.4.1, §5.4.2): every
    /// argument a scalar, vector or matrix; enough components, and no argument
    /// beyond the last one used; a matrix argument only alone.
    fn numeric_constructor(
        &mut self,
        span: Span,
        ty: &Ty,
        arguments: &[ast::Expr],
        argument_types: &[Ty],
    ) {
        if matches!(ty, Ty::Matrix(..))
            && argument_types.iter().any(|t| matches!(t, Ty::Matrix(..)))
            && self.lacks(
                "matrix-from-matrix-constructors",
                ProblemKind::Constructor,
                span,
                "a matrix constructor from a matrix is not available",
            )
        {
            return;
        }
        if arguments.is_empty() {
            self.problem(
                ProblemKind::Constructor,
                span,
                format!("`{ty}()` has no arguments"),
                Some("a constructor needs at least one argument (GLSL 4.60 §5.4.1)".into()),
            );
            return;
        }
        let components = |t: &Ty| -> Option<u32> {
            match t {
                Ty::Scalar(_) => Some(1),
                Ty::Vector(_, n) => Some(u32::from(*n)),
                Ty::Matrix(c, r) => Some(u32::from(*c) * u32::from(*r)),
                _ => None,
            }
        };
        // Opaque values are operands of indexing, member selection and
        // parentheses only (GLSL 4.60 §4.1.7); GL_ARB_bindless_texture
        // converts a sampler or image to a `uvec2` handle.
        if let Some((argument, Ty::Opaque(name))) = argument_types
            .iter()
            .enumerate()
            .find(|(_, t)| matches!(t, Ty::Opaque(_)))
        {
            let handle = matches!(ty, Ty::Vector(Base::UInt, 2))
                && arguments.len() == 1
                && name != "atomic_uint"
                && self
                    .target
                    .is_some_and(|t| builtins().feature("opaque-handle-constructors", t));
            if !handle {
                self.problem(
                    ProblemKind::Constructor,
                    node_span(&arguments[argument]),
                    format!("the `{ty}` constructor cannot take the opaque `{name}`"),
                    Some("except for array indexing, structure member selection and parentheses, opaque variables are not allowed to be operands in expressions (GLSL 4.60 §4.1.7)".into()),
                );
            }
            return;
        }
        for (argument, argument_ty) in arguments.iter().zip(argument_types) {
            if components(argument_ty).is_none() {
                self.problem(
                    ProblemKind::Constructor,
                    node_span(argument),
                    format!("a `{argument_ty}` cannot be an argument of a `{ty}` constructor"),
                    Some("scalar, vector and matrix constructors take scalars, vectors and matrices (GLSL 4.60 §5.4.1)".into()),
                );
                return;
            }
        }
        if arguments.len() == 1
            && (matches!(argument_types[0], Ty::Scalar(_))
                || matches!((ty, &argument_types[0]), (Ty::Matrix(..), Ty::Matrix(..))))
        {
            return;
        }
        if matches!(ty, Ty::Matrix(..)) {
            if let Some((argument, _)) = arguments
                .iter()
                .zip(argument_types)
                .find(|(_, t)| matches!(t, Ty::Matrix(..)))
            {
                self.problem(
                    ProblemKind::Constructor,
                    node_span(argument),
                    format!("a matrix argument of a `{ty}` constructor must be its only argument"),
                    Some("GLSL 4.60 §5.4.2: a matrix constructed from a matrix takes no other argument".into()),
                );
                return;
            }
        }
        let Some(needed) = components(ty) else { return };
        let sizes: Vec<u32> = argument_types.iter().filter_map(components).collect();
        let total: u32 = sizes.iter().sum();
        let before_last = total - sizes.last().copied().unwrap_or(0);
        if total < needed {
            self.problem(
                ProblemKind::Constructor,
                span,
                format!("`{ty}` needs {needed} components but its arguments give {total}"),
                Some("GLSL 4.60 §5.4.1: not enough components to initialise the constructed value is an error".into()),
            );
        } else if before_last >= needed {
            self.problem(
                ProblemKind::Constructor,
                span,
                format!("`{ty}` is given arguments beyond the last one it uses"),
                Some(format!("its {needed} components are filled before the last argument (GLSL 4.60 §5.4.1)")),
            );
        }
    }

    /// The name a call calls, when it is a builtin (not a function of the shader).
    fn builtin_callee(&self, function: &ast::FunIdentifier) -> Option<String> {
        let ast::FunIdentifierData::Expr(callee) = &function.content else {
            return None;
        };
        let ast::ExprData::Variable(name) = &callee.content else {
            return None;
        };
        let original = self.renames.original(&name.0);
        (!self.resolution.functions_anywhere.contains_key(original)).then(|| original.to_owned())
    }

    /// Arguments of builtins that must be constant expressions, from
    /// `rules/builtins/constant_arguments.toml`.
    fn constant_arguments(&mut self, original: &str, arguments: &[ast::Expr], types: &[Ty]) {
        for row in builtins()
            .constant_arguments
            .iter()
            .filter(|r| r.name == original)
        {
            let index = if row.last {
                arguments.len().checked_sub(1)
            } else {
                Some(row.argument)
            };
            let Some(argument) = index.and_then(|i| arguments.get(i)) else {
                continue;
            };
            if self
                .target
                .is_some_and(|t| row.lifted_by.iter().any(|e| t.extensions.contains(e)))
            {
                continue;
            }
            if !row.types.is_empty() {
                let ty = index.and_then(|i| types.get(i)).map(Ty::to_string);
                if !ty.is_some_and(|ty| row.types.contains(&ty)) {
                    continue;
                }
            }
            let span = node_span(argument);
            let ordinal = index.map_or(0, |i| i + 1);
            match self.constness(argument) {
                Const::NotConstant { span: part, why } => self.problem_at(
                    ProblemKind::ConstantArgument,
                    span,
                    format!("argument {ordinal} of `{original}` must be a constant expression"),
                    (part, why),
                ),
                Const::Value(value) => {
                    let Some(n) = value.integer() else { continue };
                    let low = row.min.is_some_and(|min| n < min);
                    let high = row.max.is_some_and(|max| n > max);
                    let not_power = row.power_of_two && n > 0 && n & (n - 1) != 0;
                    if low || high || not_power {
                        let mut wanted = Vec::new();
                        match (row.min, row.max) {
                            (Some(min), Some(max)) => wanted.push(format!("from {min} to {max}")),
                            (Some(min), None) => wanted.push(format!("at least {min}")),
                            (None, Some(max)) => wanted.push(format!("at most {max}")),
                            (None, None) => {}
                        }
                        if row.power_of_two {
                            wanted.push("a power of two".to_owned());
                        }
                        self.problem(
                            ProblemKind::ConstantArgument,
                            span,
                            format!("argument {ordinal} of `{original}` cannot be {n}"),
                            Some(format!(
                                "it must be {} ({})",
                                wanted.join(" and "),
                                row.spec
                            )),
                        );
                    }
                }
                _ => {}
            }
        }
    }

    /// Arguments of builtins that must name a variable of some storage, from
    /// `rules/builtins/argument_storage.toml`.
    fn argument_storage(&mut self, original: &str, arguments: &[ast::Expr]) {
        for row in builtins()
            .argument_storage
            .iter()
            .filter(|r| r.name == original)
        {
            let Some(argument) = arguments.get(row.argument) else {
                continue;
            };
            // The root variable, and whether a field or component is selected on the way.
            let mut root = argument;
            let mut selection = None;
            loop {
                match &root.content {
                    ast::ExprData::Bracket(base, _) => root = base,
                    ast::ExprData::Dot(base, field) => {
                        selection.get_or_insert(node_span(field));
                        root = base;
                    }
                    _ => break,
                }
            }
            let ordinal = row.argument + 1;
            let wanted: Vec<String> = row.storage.iter().map(|s| format!("`{s}`")).collect();
            let wanted = wanted.join(" or ");
            let article = if wanted.starts_with("`in") { "an" } else { "a" };
            let ast::ExprData::Variable(variable) = &root.content else {
                self.problem(
                    ProblemKind::ArgumentStorage,
                    node_span(argument),
                    format!(
                        "argument {ordinal} of `{original}` must be {article} {wanted} variable"
                    ),
                    Some(format!("it is a computed value ({})", row.spec)),
                );
                continue;
            };
            let shown = self.renames.original(&variable.0).to_owned();
            let Some(index) = self.resolution.symbol_used(variable) else {
                continue; // a builtin variable or an unresolved name: not judged
            };
            let storage = self.resolution.storage.get(&index).copied();
            let ok = storage.is_some_and(|s| row.storage.iter().any(|w| w == s.keyword()));
            if !ok {
                let what = storage.map_or("has no storage qualifier".to_owned(), |s| {
                    format!("is a `{}` variable", s.keyword())
                });
                self.problem_at(
                    ProblemKind::ArgumentStorage,
                    node_span(argument),
                    format!(
                        "argument {ordinal} of `{original}` must be {article} {wanted} variable"
                    ),
                    (node_span(variable), format!("`{shown}` {what}")),
                );
                continue;
            }
            if let (true, true, Some(field)) = (row.es_no_selection, self.es, selection) {
                self.problem_at(
                    ProblemKind::ArgumentStorage,
                    node_span(argument),
                    format!("argument {ordinal} of `{original}` cannot select a component or field in GLSL ES"),
                    (field, "selected here".to_owned()),
                );
            }
        }
    }

    /// Overload resolution among a user function's declarations, when every type
    /// is known and no builtin shares the name: the return type of the match, or
    /// `Unknown` after reporting that nothing matches.
    /// A call: a user function, a builtin or a constructor (out of
    /// [`Self::expr_inner`], whose frame every nested expression pays for).
    #[inline(never)]
    fn call(
        &mut self,
        expr: &ast::Expr,
        function: &ast::FunIdentifier,
        arguments: &[ast::Expr],
    ) -> Ty {
        self.mark_out_arguments(function, arguments);
        let argument_types: Vec<Ty> = arguments.iter().map(|a| self.expr(a)).collect();
        self.written_arguments(function, arguments);
        if let Some(name) = self.builtin_callee(function) {
            self.constant_arguments(&name, arguments, &argument_types);
            self.argument_storage(&name, arguments);
            self.image_access(&name, arguments);
        } else {
            self.dropped_memory(function, arguments, &argument_types);
        }
        if let ast::FunIdentifierData::Expr(callee) = &function.content {
            if let ast::ExprData::Variable(name) = &callee.content {
                if self.hidden_callee(name) {
                    return Ty::Unknown;
                }
                if let Some(ty) = self.user_call(name, &argument_types) {
                    return ty;
                }
                if let Some(ty) = self.builtin_call(name, &argument_types) {
                    return ty;
                }
            }
        }
        match &function.content {
            ast::FunIdentifierData::TypeSpecifier(specifier) => {
                let ty = self.known(types::from_specifier(specifier));
                self.constructor(expr, &ty, arguments, &argument_types)
            }
            ast::FunIdentifierData::Expr(callee) => match &callee.content {
                ast::ExprData::Variable(name) => {
                    let original = self.renames.original(&name.0);
                    self.returns
                        .get(original)
                        .cloned()
                        .flatten()
                        .unwrap_or(Ty::Unknown)
                }
                ast::ExprData::Dot(object, method)
                    if self.renames.original(&method.0) == "length" =>
                {
                    // A query, not a read (GLSL 4.60 §4.10).
                    self.mark_stored(object);
                    let object_ty = self.expr(object);
                    if !arguments.is_empty() {
                        self.problem(
                            ProblemKind::Member,
                            node_span(method),
                            "`length()` takes no arguments".into(),
                            Some("the length method of arrays, vectors and matrices has no parameters (GLSL 4.60 §5.9)".into()),
                        );
                    }
                    if matches!(object_ty, Ty::Array(..)) {
                        self.lacks(
                            "array-length-method",
                            ProblemKind::Member,
                            node_span(method),
                            "the `length()` method of arrays is not available",
                        );
                    }
                    Ty::Scalar(Base::Int)
                }
                _ => Ty::Unknown,
            },
        }
    }

    /// An assignment (`=`, `op=`). Out of line: `expr_inner` recurses once
    /// per nested expression, and its frame is what deep expressions cost.
    #[inline(never)]
    fn assignment(
        &mut self,
        expr: &ast::Expr,
        target: &ast::Expr,
        op: &ast::AssignmentOp,
        value: &ast::Expr,
    ) -> Ty {
        if matches!(op.content, ast::AssignmentOpData::Equal) {
            self.mark_stored(target);
        }
        self.check_lvalue(target);
        let (t, v) = (self.expr(target), self.expr(value));
        if matches!(t, Ty::Array(..)) {
            self.lacks(
                "array-assignment-and-equality",
                ProblemKind::ReadOnly,
                node_span(target),
                "assignment to a whole array is not available",
            );
        }
        if matches!(op.content, ast::AssignmentOpData::Equal)
            && t.is_known()
            && v.is_known()
            && !assignable(&v, &t, self.conversions)
        {
            let note = self.conversion_note(&v, &t);
            self.problem(
                ProblemKind::Mismatch,
                node_span(value),
                format!("cannot assign a `{v}` to a `{t}`"),
                note,
            );
        } else if matches!(op.content, ast::AssignmentOpData::Equal) {
            self.lossy(&v, &t, value);
        } else if let Some(binary) = compound_operator(&op.content) {
            // `a op= b` is `a = a op b` (GLSL 4.60 §5.8): the operator must
            // apply, and its result must be assignable to `a`.
            let result = self.binary(expr, &binary, t.clone(), v.clone());
            if t.is_known() && result.is_known() && !assignable(&result, &t, self.conversions) {
                self.problem(
                    ProblemKind::Operands,
                    node_span(expr),
                    format!(
                        "`{}=` of a `{v}` gives a `{result}`, which cannot be stored in a `{t}`",
                        binary_symbol(&binary)
                    ),
                    None,
                );
            }
        }
        t
    }

    /// Which rule, if any, wants constant indices into `base`, an array of
    /// `element`: arrays of samplers and images (`dynamic-opaque-indexing`),
    /// of uniform or storage blocks (`dynamic-uniform-block-index`,
    /// `dynamic-buffer-block-index`), and fragment output arrays
    /// (`dynamic-fragment-output-index`); with the problem's words.
    fn constant_index_required(
        &self,
        base: &ast::Expr,
        element: &Ty,
    ) -> Option<(ProblemKind, String, String)> {
        use crate::sema::qualifiers::Storage;
        if matches!(element, Ty::Opaque(name) if name != "atomic_uint") {
            return (!self.dynamic_opaque_indexing).then(|| {
                (
                    ProblemKind::OpaqueIndex,
                    format!("an array of `{element}` indexed by a non-constant expression"),
                    "in this version arrays of samplers and images may only be indexed by constant integral expressions".to_owned(),
                )
            });
        }
        let ast::ExprData::Variable(name) = &base.content else {
            return None;
        };
        let symbol = self.resolution.symbol_used(name)?;
        let storage = self.resolution.storage.get(&symbol)?;
        let shown = self.renames.original(&name.0);
        if let Ty::Named(block) = element {
            let (kind, allowed) = match storage {
                Storage::Uniform => ("uniform", self.dynamic_uniform_block_indexing),
                Storage::Buffer => ("shader storage", self.dynamic_buffer_block_indexing),
                _ => return None,
            };
            let is_block = self
                .resolution
                .symbols
                .iter()
                .any(|s| s.kind == SymbolKind::Block && s.name == *block);
            return (!allowed && is_block).then(|| {
                (
                    ProblemKind::BlockIndex,
                    format!("the array of {kind} blocks `{shown}` indexed by a non-constant expression"),
                    format!("in this version arrays of {kind} blocks may only be indexed by constant integral expressions"),
                )
            });
        }
        (*storage == Storage::Out && !self.dynamic_output_indexing).then(|| {
            (
                ProblemKind::OutputIndex,
                format!("the fragment output array `{shown}` indexed by a non-constant expression"),
                "GLSL ES allows only constant integral indices into fragment output arrays"
                    .to_owned(),
            )
        })
    }

    /// An indexing (`a[i]`). Out of line, as [`Self::assignment`].
    #[inline(never)]
    fn bracket(&mut self, base: &ast::Expr, index: &ast::Expr) -> Ty {
        let ty = self.expr(base);
        self.expr(index);
        let constness = self.constness(index);
        if let (Ty::Array(element, _), consteval::Const::NotConstant { span, why }) =
            (&ty, &constness)
        {
            if let Some((kind, message, note)) = self.constant_index_required(base, element) {
                self.problems.push(TypeProblem {
                    kind,
                    span: node_span(index),
                    message,
                    note: Some(note),
                    label: Some((*span, why.clone())),
                });
            }
        }
        let constant = constness.value().and_then(Value::integer);
        let size = match &ty {
            Ty::Vector(_, n) => Some(*n as i64),
            Ty::Matrix(columns, _) => Some(*columns as i64),
            Ty::Array(_, Some(n)) => Some(*n as i64),
            _ => None,
        };
        if let Some(value) = constant {
            if value < 0 || size.is_some_and(|size| value >= size) {
                let range = size.map_or("indices are never negative".to_owned(), |size| {
                    format!("`{ty}` has indices 0 to {}", size - 1)
                });
                self.problem(
                    ProblemKind::Index,
                    node_span(index),
                    format!("index {value} is out of range"),
                    Some(range),
                );
                return Ty::Unknown;
            }
        }
        match ty {
            Ty::Array(element, _) => *element,
            Ty::Vector(b, _) => Ty::Scalar(b),
            Ty::Matrix(_, rows) => Ty::Vector(Base::Float, rows),
            _ => Ty::Unknown,
        }
    }

    /// The type of a prefix operator's result. Out of line, as
    /// [`Self::assignment`].
    #[inline(never)]
    fn unary(&mut self, expr: &ast::Expr, op: &ast::UnaryOpData, ty: Ty) -> Ty {
        match op {
            ast::UnaryOpData::Complement => {
                if !self.feature("integer-operators") {
                    self.problem(
                        ProblemKind::Operands,
                        node_span(expr),
                        "`~` is reserved in this version".into(),
                        Some("the integer operators arrive with GLSL 1.30 and GLSL ES 3.00".into()),
                    );
                    return Ty::Unknown;
                }
                let integer = matches!(
                    ty,
                    Ty::Scalar(Base::Int | Base::UInt) | Ty::Vector(Base::Int | Base::UInt, _)
                );
                if ty.is_known() && !integer {
                    self.problem(
                        ProblemKind::Operands,
                        node_span(expr),
                        format!("`~` needs an integer operand, not a `{ty}`"),
                        Some("GLSL 4.60 §5.9: the operand of `~` is a signed or unsigned integer or integer vector".into()),
                    );
                    return Ty::Unknown;
                }
                ty
            }
            ast::UnaryOpData::Not => {
                if ty.is_known() && ty != Ty::Scalar(Base::Bool) {
                    self.problem(
                        ProblemKind::Operands,
                        node_span(expr),
                        format!("`!` needs a `bool`, not a `{ty}`"),
                        Some("use `not()` for boolean vectors".into()),
                    );
                    return Ty::Unknown;
                }
                Ty::Scalar(Base::Bool)
            }
            _ => self.arithmetic_unary(expr, op, ty),
        }
    }

    /// Marks an l-value chain (`a`, `a[i]`, `a.b.c`) as written, not read.
    #[inline(never)]
    fn mark_stored(&mut self, target: &ast::Expr) {
        let mut current = target;
        loop {
            self.stored.insert(NodeId::of(current));
            match &current.content {
                ast::ExprData::Bracket(base, _) | ast::ExprData::Dot(base, _) => current = base,
                _ => break,
            }
        }
    }

    /// Marks the arguments a call only writes (`out` parameters of every
    /// overload with that many parameters).
    #[inline(never)]
    fn mark_out_arguments(&mut self, function: &ast::FunIdentifier, arguments: &[ast::Expr]) {
        let out_only = self.argument_directions(function, arguments.len(), |d| d == (false, true));
        for (argument, out) in arguments.iter().zip(out_only) {
            if out {
                self.mark_stored(argument);
            }
        }
    }

    fn memory_problem(&mut self, at: &ast::Expr, span: Span, message: String, note: String) {
        if self.memory_reported.insert(NodeId::of(at)) {
            self.problem(ProblemKind::Memory, span, message, Some(note));
        }
    }

    /// A read of a `writeonly` buffer variable (GLSL 4.60 §4.10: "It is a
    /// compile-time error ... to read from a buffer variable qualified with
    /// writeonly").
    #[inline(never)]
    fn writeonly_variable(&mut self, expr: &ast::Expr, name: &ast::Identifier) {
        if self.stored.contains(&NodeId::of(expr)) {
            return;
        }
        let Some(index) = self.resolution.symbol_used(name) else {
            return;
        };
        let buffer = self.resolution.storage.get(&index).copied()
            == Some(crate::sema::qualifiers::Storage::Buffer);
        let writeonly = self
            .resolution
            .memory
            .get(&index)
            .is_some_and(|m| m.has(MemoryQualifier::WriteOnly));
        if buffer && writeonly {
            let shown = self.renames.original(&name.0).to_owned();
            self.memory_problem(
                expr,
                node_span(name),
                format!("`{shown}` is read, but it is `writeonly`"),
                WRITEONLY_NOTE.into(),
            );
        }
    }

    /// A read of a named block's `writeonly` member (`block.member`).
    #[inline(never)]
    fn writeonly_member(&mut self, expr: &ast::Expr, block: &str, field: &ast::Identifier) {
        if self.stored.contains(&NodeId::of(expr)) {
            return;
        }
        let member = self.renames.original(&field.0).to_owned();
        let writeonly = self
            .resolution
            .member_memory
            .get(&(block.to_owned(), member.clone()))
            .is_some_and(|m| m.has(MemoryQualifier::WriteOnly));
        if writeonly {
            self.memory_problem(
                expr,
                node_span(field),
                format!("`.{member}` is read, but it is `writeonly`"),
                WRITEONLY_NOTE.into(),
            );
        }
    }

    /// The variable an argument names (through indices and members), its
    /// symbol, and its memory qualifiers.
    fn argument_memory<'e>(
        &self,
        argument: &'e ast::Expr,
    ) -> Option<(&'e ast::Identifier, usize, Memory)> {
        let root = super::resolve::root_variable(argument)?;
        let index = self.resolution.symbol_used(root)?;
        let memory = self
            .resolution
            .memory
            .get(&index)
            .copied()
            .unwrap_or_default();
        Some((root, index, memory))
    }

    /// An image builtin that reads a `writeonly` image, writes a `readonly`
    /// one, or loads from an image without a format
    /// (`rules/builtins/memory_access.toml`).
    #[inline(never)]
    fn image_access(&mut self, original: &str, arguments: &[ast::Expr]) {
        let Some(row) = builtins().memory_access(original) else {
            return;
        };
        let Some(argument) = arguments.first() else {
            return;
        };
        let Some((root, index, memory)) = self.argument_memory(argument) else {
            return;
        };
        let shown = self.renames.original(&root.0).to_owned();
        let image = match &self.resolution.symbols[index].ty {
            Ty::Opaque(name) => ImageComponent::of_type(name).is_some(),
            Ty::Array(inner, _) => {
                matches!(&**inner, Ty::Opaque(name) if ImageComponent::of_type(name).is_some())
            }
            _ => false,
        };
        if !image {
            return;
        }
        if row.reads && memory.has(MemoryQualifier::WriteOnly) {
            self.memory_problem(
                argument,
                node_span(argument),
                format!("`{original}` reads the image `{shown}`, which is `writeonly`"),
                "a `writeonly` image cannot be passed to a built-in function that reads image memory".into(),
            );
        } else if row.writes && memory.has(MemoryQualifier::ReadOnly) {
            self.memory_problem(
                argument,
                node_span(argument),
                format!("`{original}` writes the image `{shown}`, which is `readonly`"),
                "a `readonly` image cannot be passed to a built-in function that modifies image memory".into(),
            );
        } else if row.format
            && self.resolution.symbols[index].kind == SymbolKind::Variable
            && !self.resolution.formats.contains_key(&index)
            // Without GL_EXT_shader_image_load_formatted an image without a
            // format is `writeonly` or already an error where declared; with
            // it, loads are allowed and atomics still need the format.
            && row.writes
            && self.feature("unformatted-image-loads")
        {
            self.memory_problem(
                argument,
                node_span(argument),
                format!("`{original}` needs an image with a format, and `{shown}` has none"),
                "an image passed to an image load or atomic function must be declared with a format layout qualifier (`layout(rgba8)`, `layout(r32ui)`...)".into(),
            );
        }
    }

    /// An image argument whose memory qualifiers the user function's parameter
    /// drops (GLSL 4.60 §4.10: only `restrict` can be taken away).
    #[inline(never)]
    fn dropped_memory(
        &mut self,
        function: &ast::FunIdentifier,
        arguments: &[ast::Expr],
        argument_types: &[Ty],
    ) {
        let ast::FunIdentifierData::Expr(callee) = &function.content else {
            return;
        };
        let ast::ExprData::Variable(name) = &callee.content else {
            return;
        };
        let original = self.renames.original(&name.0).to_owned();
        let Some(candidates) = self.signatures.get(&original) else {
            return;
        };
        let chosen = candidates
            .iter()
            .find(|c| c.parameters == argument_types)
            .or_else(|| {
                let same: Vec<&Signature> = candidates
                    .iter()
                    .filter(|c| c.parameters.len() == arguments.len())
                    .collect();
                (same.len() == 1).then(|| same[0])
            });
        let Some(chosen) = chosen.cloned() else {
            return;
        };
        for (position, argument) in arguments.iter().enumerate() {
            let Some(Ty::Opaque(_)) = argument_types.get(position) else {
                continue;
            };
            let Some((root, _, memory)) = self.argument_memory(argument) else {
                continue;
            };
            let parameter = chosen.memory.get(position).copied().unwrap_or_default();
            let dropped = memory
                .iter()
                .find(|q| *q != MemoryQualifier::Restrict && !parameter.has(*q));
            if let Some(first) = dropped {
                let shown = self.renames.original(&root.0).to_owned();
                self.memory_problem(
                    argument,
                    node_span(argument),
                    format!(
                        "`{shown}` is `{}`, and parameter {} of `{original}` is not",
                        first.keyword(),
                        position + 1
                    ),
                    "an image passed to a user function keeps its `coherent`, `volatile`, `readonly` and `writeonly` qualifiers: the parameter must have them too (only `restrict` can be dropped)".into(),
                );
            }
        }
    }

    fn declare_overload(&mut self, prototype: &ast::FunctionPrototype) {
        let name = self.renames.original(&prototype.name.0).to_owned();
        self.declared_overloads
            .insert((name, signature_of(prototype).parameters));
    }

    fn user_call(&mut self, name: &ast::Identifier, arguments: &[Ty]) -> Option<Ty> {
        let original = self.renames.original(&name.0).to_owned();
        let resolved = self.resolution.symbol_used(name).is_some()
            || self.resolution.functions_anywhere.contains_key(&original);
        let all = self.signatures.get(&original)?.clone();
        // Only the overloads declared before the call are candidates; those
        // declared later are named in the note.
        let (candidates, later): (Vec<Signature>, Vec<Signature>) =
            all.into_iter().partition(|s| {
                self.declared_overloads
                    .contains(&(original.clone(), s.parameters.clone()))
            });
        if candidates.is_empty() {
            // Resolution reports a name with no overload declared before.
            return None;
        }
        // A user function declared before the call hides the builtins of
        // its name where the version says so (GLSL 1.20 and 4.60 §4.2.1:
        // "it hides all functions declared with that name in the outer
        // scope"); elsewhere the builtins' overloads are candidates too.
        let named_builtin = builtins().function_rows(&original).next().is_some();
        let hides = named_builtin
            && self.resolution.user_callees.contains(&NodeId::of(name))
            && self.user_functions_hide_builtins;
        let builtin = named_builtin && !hides;
        let all_known = arguments.iter().all(Ty::is_known)
            && candidates
                .iter()
                .all(|c| c.parameters.iter().all(Ty::is_known));
        if !resolved || builtin || !all_known {
            return None;
        }
        if let Some(exact) = candidates.iter().find(|c| c.parameters == arguments) {
            return Some(exact.returns.clone());
        }
        // Whether an overload takes the arguments through implicit conversions.
        let conversions = self.conversions;
        let takes = |c: &&Signature| {
            c.parameters.len() == arguments.len()
                && c.parameters
                    .iter()
                    .zip(arguments)
                    .zip(&c.directions)
                    .all(|((p, a), copy)| fits(a, p, *copy, conversions))
        };
        let convertible: Vec<&Signature> = candidates.iter().filter(takes).collect();
        match convertible.len() {
            1 => Some(convertible[0].returns.clone()),
            0 => {
                let shown: Vec<String> = arguments.iter().map(|a| format!("`{a}`")).collect();
                let list = spelled_signatures(&original, candidates.iter());
                let mut note = if hides {
                    format!("declared: {}; a function declared in the shader hides every builtin `{original}`", list.join(", "))
                } else {
                    format!("declared: {}", list.join(", "))
                };
                let after: Vec<&Signature> = later.iter().filter(takes).collect();
                if !after.is_empty() {
                    let list = spelled_signatures(&original, after.into_iter());
                    note.push_str(&format!(
                        "; {} is declared only after this call, and a function must be declared before it is called",
                        list.join(", ")
                    ));
                }
                self.problem(
                    ProblemKind::Overload,
                    node_span(name),
                    format!("no overload of `{original}` takes ({})", shown.join(", ")),
                    Some(note),
                );
                Some(Ty::Unknown)
            }
            _ => {
                let best = convertible.iter().find(|a| {
                    self.conversions.best_match
                        && convertible
                            .iter()
                            .all(|b| std::ptr::eq(**a, *b) || better_match(a, b, arguments))
                });
                if let Some(best) = best {
                    return Some(best.returns.clone());
                }
                let list = spelled_signatures(&original, convertible.iter().copied());
                let shown: Vec<String> = arguments.iter().map(|a| format!("`{a}`")).collect();
                let why = if self.conversions.best_match {
                    "none of them is a better match than every other (GLSL 4.60 §6.1)"
                } else {
                    "when conversions are needed, only one overload may match (GLSL 1.30 §6.1)"
                };
                self.problem(
                    ProblemKind::Overload,
                    node_span(name),
                    format!(
                        "the call of `{original}` with ({}) is ambiguous",
                        shown.join(", ")
                    ),
                    Some(format!(
                        "{} match through implicit conversions; {why}",
                        list.join(" and ")
                    )),
                );
                Some(Ty::Unknown)
            }
        }
    }

    /// The type of `c ? a : b` (GLSL 4.60 §5.7, ESSL 3.00 §5.7): the second
    /// and third expressions must have one type, or convert to one. Out of
    /// line: `expr` recurses once per nested expression, and its frame is
    /// what deep expressions cost.
    #[inline(never)]
    fn ternary(&mut self, expr: &ast::Expr, a: Ty, b: Ty) -> Ty {
        if matches!(a, Ty::Array(..)) || matches!(b, Ty::Array(..)) {
            self.lacks(
                "array-selection-operands",
                ProblemKind::Operands,
                node_span(expr),
                "arrays as the second and third expressions of `?:` are not allowed",
            );
        }
        if a == b {
            a
        } else if !a.is_known() || !b.is_known() {
            Ty::Unknown
        } else if assignable(&a, &b, self.conversions) {
            b
        } else if assignable(&b, &a, self.conversions) {
            a
        } else {
            // GLSL 4.60 §5.7, ESSL 3.00 §5.7: the second and third
            // expressions must have one type, or convert to one.
            self.problem(
                ProblemKind::Operands,
                node_span(expr),
                format!("the sides of `?:` are a `{a}` and a `{b}`"),
                Some("the second and third expressions of `?:` must have the same type, or one must convert implicitly to the other's".into()),
            );
            Ty::Unknown
        }
    }

    /// Reports a call of a name that a variable hides (GLSL 4.60 §4.2.1; GLSL
    /// 1.20 §4.1.10): whether it did.
    #[inline(never)]
    fn hidden_callee(&mut self, name: &ast::Identifier) -> bool {
        // GLSL 1.10 gives functions a name space of their own: a variable
        // hides no function there.
        if self.separate_function_names {
            return false;
        }
        // A variable hides every function of its name in its
        // scope (GLSL 4.60 §4.2.1; GLSL 1.20 §4.1.10).
        // A subroutine uniform is a variable that is called:
        // its type is the subroutine type, not a value type.
        let hidden_by = self.resolution.symbol_used(name).filter(|&index| {
            let symbol = &self.resolution.symbols[index];
            matches!(
                symbol.kind,
                super::resolve::SymbolKind::Variable | super::resolve::SymbolKind::Parameter
            ) && matches!(
                symbol.ty,
                Ty::Scalar(_) | Ty::Vector(..) | Ty::Matrix(..) | Ty::Array(..) | Ty::Opaque(_)
            )
        });
        if let Some(index) = hidden_by {
            let shown = self.renames.original(&name.0).to_owned();
            let symbol = &self.resolution.symbols[index];
            let declared = symbol.span;
            self.problems.push(TypeProblem {
                kind: ProblemKind::Overload,
                span: node_span(name),
                message: format!("`{shown}` is a variable here, not a function"),
                note: Some("a variable hides every function of the same name in its scope".into()),
                label: Some((declared, format!("`{shown}` is declared here"))),
            });
            return true;
        }
        false
    }

    /// `-`, `+`, `++` and `--` take integer and floating-point scalars,
    /// vectors and matrices (GLSL 4.60 §5.9): not arrays, structures, booleans
    /// or opaque values.
    #[inline(never)]
    fn arithmetic_unary(&mut self, expr: &ast::Expr, op: &ast::UnaryOpData, ty: Ty) -> Ty {
        let arithmetic = match &ty {
            Ty::Scalar(base) | Ty::Vector(base, _) => *base != Base::Bool,
            Ty::Matrix(..) | Ty::Unknown => true,
            Ty::Named(name) => !self.resolution.members.contains_key(name.as_str()),
            Ty::Array(..) | Ty::Opaque(_) | Ty::Void => false,
        };
        if arithmetic {
            return ty;
        }
        let symbol = match op {
            ast::UnaryOpData::Inc => "++",
            ast::UnaryOpData::Dec => "--",
            ast::UnaryOpData::Add => "+",
            _ => "-",
        };
        self.problem(
            ProblemKind::Operands,
            node_span(expr),
            format!("no unary `{symbol}` for a `{ty}`"),
            Some("the arithmetic unary operators take integer and floating-point scalars, vectors and matrices (GLSL 4.60 §5.9)".into()),
        );
        Ty::Unknown
    }

    /// The arguments a call writes (`out` and `inout` parameters of every
    /// overload with that many parameters) must be writable l-values.
    #[inline(never)]
    fn written_arguments(&mut self, function: &ast::FunIdentifier, arguments: &[ast::Expr]) {
        let written = self.argument_directions(function, arguments.len(), |(_, writes)| writes);
        for (argument, writes) in arguments.iter().zip(written) {
            if writes {
                self.check_lvalue(argument);
            }
        }
    }

    /// For each argument of a call with `count` arguments: whether every
    /// overload of the callee with that many parameters (a user function's,
    /// or else a builtin's) copies it in the way `test` asks ((copied in,
    /// copied out) per parameter). All `false` for an unknown callee.
    fn argument_directions(
        &self,
        function: &ast::FunIdentifier,
        count: usize,
        test: impl Fn((bool, bool)) -> bool,
    ) -> Vec<bool> {
        let ast::FunIdentifierData::Expr(callee) = &function.content else {
            return vec![false; count];
        };
        let ast::ExprData::Variable(name) = &callee.content else {
            return vec![false; count];
        };
        let original = self.renames.original(&name.0);
        match self.signatures.get(original) {
            Some(candidates) => {
                let matching: Vec<&Signature> = candidates
                    .iter()
                    .filter(|c| c.parameters.len() == count)
                    .collect();
                (0..count)
                    .map(|i| !matching.is_empty() && matching.iter().all(|c| test(c.directions[i])))
                    .collect()
            }
            None => {
                let rows: Vec<_> = builtins()
                    .function_rows(original)
                    .filter(|row| row.params.len() == count)
                    .collect();
                (0..count)
                    .map(|i| {
                        !rows.is_empty()
                            && rows
                                .iter()
                                .all(|row| row.parameter_direction(i).is_some_and(&test))
                    })
                    .collect()
            }
        }
    }

    /// Checks the operand of `++`/`--`. A chain of them (`----x`) is reported
    /// once, at the outermost: each inner result is no l-value either, and a
    /// problem for each would grow with the nesting.
    fn increment_target(&mut self, expr: &ast::Expr, operand: &ast::Expr) {
        let nested = matches!(
            &operand.content,
            ast::ExprData::PostInc(_) | ast::ExprData::PostDec(_)
        ) || matches!(&operand.content, ast::ExprData::Unary(op, _)
            if matches!(op.content, ast::UnaryOpData::Inc | ast::UnaryOpData::Dec));
        if self.reported_increment == Some(NodeId::of(expr)) {
            self.reported_increment = nested.then(|| NodeId::of(operand));
            return;
        }
        self.check_lvalue(operand);
        if nested {
            self.reported_increment = Some(NodeId::of(operand));
        }
    }

    /// Reports a write to a read-only variable (`const`, `uniform`, an input, a
    /// builtin input) or through a swizzle that repeats a component.
    fn check_lvalue(&mut self, target: &ast::Expr) {
        let mut current = target;
        loop {
            match &current.content {
                ast::ExprData::Dot(base, field) => {
                    let field_name = self.renames.original(&field.0).to_owned();
                    let base_ty = self.expr(base);
                    if let Ty::Named(block) = &base_ty {
                        if self
                            .resolution
                            .member_memory
                            .get(&(block.clone(), field_name.clone()))
                            .is_some_and(|m| m.has(MemoryQualifier::ReadOnly))
                        {
                            self.problem(
                                ProblemKind::ReadOnly,
                                node_span(field),
                                format!("cannot assign to `.{field_name}`: it is `readonly`"),
                                Some("uniforms, constants, inputs and `readonly` buffer variables are read-only".into()),
                            );
                            return;
                        }
                    }
                    if matches!(base_ty, Ty::Vector(..)) {
                        let mut seen = std::collections::HashSet::new();
                        if field_name.chars().any(|c| !seen.insert(c)) {
                            self.problem(
                                ProblemKind::ReadOnly,
                                node_span(field),
                                format!("cannot assign to `.{field_name}`: it repeats a component"),
                                Some(
                                    "a swizzle that is written must name each component once"
                                        .into(),
                                ),
                            );
                            return;
                        }
                    }
                    current = base;
                }
                ast::ExprData::Bracket(base, _) => current = base,
                ast::ExprData::Variable(name) => {
                    let shown = self.renames.original(&name.0).to_owned();
                    let reason = match self.resolution.symbol_used(name).as_ref() {
                        Some(index) => self
                            .resolution
                            .read_only
                            .get(index)
                            .map(|r| match r {
                                ReadOnly::In | ReadOnly::Attribute => "a stage input".to_owned(),
                                other => format!("`{}`", other.keyword()),
                            })
                            .or_else(|| {
                                // A fragment shader's `varying` is its input.
                                let fragment = self.target.and_then(|t| t.stage)
                                    == Some(crate::syntax::Stage::Fragment);
                                (fragment
                                    && self.resolution.storage.get(index).copied()
                                        == Some(crate::sema::qualifiers::Storage::Varying))
                                .then(|| "a stage input (a fragment shader's `varying`)".to_owned())
                            }),
                        None => {
                            let rows: Vec<_> = builtins().variable_rows(&shown).collect();
                            let read_only = !rows.is_empty()
                                && rows.iter().all(|r| {
                                    matches!(r.storage.as_str(), "in" | "uniform" | "const")
                                });
                            read_only.then(|| "a builtin input".to_owned())
                        }
                    };
                    if let Some(reason) = reason {
                        self.problem(
                            ProblemKind::ReadOnly,
                            node_span(name),
                            format!("cannot assign to `{shown}`: it is {reason}"),
                            Some("uniforms, constants and inputs are read-only".into()),
                        );
                    }
                    return;
                }
                other => {
                    let what = match other {
                        ast::ExprData::IntConst(_)
                        | ast::ExprData::UIntConst(_)
                        | ast::ExprData::BoolConst(_)
                        | ast::ExprData::FloatConst(_)
                        | ast::ExprData::DoubleConst(_) => "a literal",
                        ast::ExprData::FunCall(..) => "the result of a call or constructor",
                        _ => "the result of an operator",
                    };
                    self.problem(
                        ProblemKind::ReadOnly,
                        node_span(current),
                        format!("cannot assign to {what}: it is not an l-value"),
                        Some("only variables, their elements, members and swizzles can be written, and passed to `out` and `inout` parameters".into()),
                    );
                    return;
                }
            }
        }
    }

    /// A call of a builtin function (a name the shader does not declare).
    fn builtin_call(&mut self, name: &ast::Identifier, arguments: &[Ty]) -> Option<Ty> {
        let original = self.renames.original(&name.0).to_owned();
        if self.resolution.symbol_used(name).is_some()
            || self.resolution.functions_anywhere.contains_key(&original)
        {
            return None;
        }
        let target = self.target?;
        match super::overloads::resolve_builtin(&original, arguments, target, self.conversions) {
            super::overloads::CallResult::Matched(ty) => Some(ty),
            super::overloads::CallResult::Unknown => None,
            super::overloads::CallResult::NoMatch { candidates } => {
                let shown: Vec<String> = arguments.iter().map(|a| format!("`{a}`")).collect();
                let mut list = candidates
                    .iter()
                    .take(6)
                    .cloned()
                    .collect::<Vec<_>>()
                    .join(", ");
                if candidates.len() > 6 {
                    list.push_str(&format!(" and {} more", candidates.len() - 6));
                }
                self.problem(
                    ProblemKind::Overload,
                    node_span(name),
                    format!("no overload of `{original}` takes ({})", shown.join(", ")),
                    Some(format!("the overloads here: {list}")),
                );
                Some(Ty::Unknown)
            }
        }
    }

    fn binary(&mut self, expr: &ast::Expr, op: &ast::BinaryOpData, l: Ty, r: Ty) -> Ty {
        use ast::BinaryOpData as B;
        let symbol = binary_symbol(op);
        let known = l.is_known() && r.is_known();
        let operands = |checker: &mut Self, note: Option<String>| {
            checker.problem(
                ProblemKind::Operands,
                node_span(expr),
                format!("no `{symbol}` for a `{l}` and a `{r}`"),
                note,
            );
            Ty::Unknown
        };
        match op {
            B::Add | B::Sub | B::Mult | B::Div => {
                if !known {
                    return Ty::Unknown;
                }
                match arithmetic(&l, &r, matches!(op, B::Mult), self.conversions) {
                    Some(ty) => ty,
                    None => {
                        let note = if l.width().is_some()
                            && r.width().is_some()
                            && l.width() != r.width()
                            && l.width() != Some(1)
                            && r.width() != Some(1)
                        {
                            Some(
                                "component-wise operators need vectors of the same size".to_owned(),
                            )
                        } else if self.es && l.base() != r.base() {
                            Some("GLSL ES has no implicit conversions".to_owned())
                        } else {
                            None
                        };
                        operands(self, note)
                    }
                }
            }
            B::Lt | B::Gt | B::Lte | B::Gte => {
                if known {
                    let scalar_numbers = matches!((&l, &r), (Ty::Scalar(a), Ty::Scalar(b))
                        if *a != Base::Bool && *b != Base::Bool && common_base(*a, *b, self.conversions).is_some());
                    if !scalar_numbers {
                        let note =
                            (l.width().unwrap_or(1) > 1 || r.width().unwrap_or(1) > 1).then(|| {
                                "compare vectors with `lessThan()`, `greaterThan()` and their kin"
                                    .to_owned()
                            });
                        return operands(self, note);
                    }
                }
                Ty::Scalar(Base::Bool)
            }
            B::Or | B::Xor | B::And => {
                if known && (l != Ty::Scalar(Base::Bool) || r != Ty::Scalar(Base::Bool)) {
                    return operands(self, Some("logical operators take `bool` operands".into()));
                }
                Ty::Scalar(Base::Bool)
            }
            B::Equal | B::NonEqual => {
                if !self.opaque_values
                    && (self.resolution.opaque_in(&l).is_some()
                        || self.resolution.opaque_in(&r).is_some())
                {
                    return operands(
                        self,
                        Some("opaque values (samplers, images, atomic counters) and structures or arrays holding them are not operands of any operator".into()),
                    );
                }
                if (matches!(l, Ty::Array(..)) || matches!(r, Ty::Array(..)))
                    && self.lacks(
                        "array-assignment-and-equality",
                        ProblemKind::Operands,
                        node_span(expr),
                        &format!("`{symbol}` on arrays is not available"),
                    )
                {
                    return Ty::Scalar(Base::Bool);
                }
                if known
                    && !(assignable(&l, &r, self.conversions)
                        || assignable(&r, &l, self.conversions))
                {
                    return operands(self, None);
                }
                Ty::Scalar(Base::Bool)
            }
            B::BitOr | B::BitXor | B::BitAnd | B::LShift | B::RShift | B::Mod => {
                if !self.feature("integer-operators") {
                    self.problem(
                        ProblemKind::Operands,
                        node_span(expr),
                        format!("`{symbol}` is reserved in this version"),
                        Some("the integer operators arrive with GLSL 1.30 and GLSL ES 3.00".into()),
                    );
                    return Ty::Unknown;
                }
                let integer = |t: &Ty| {
                    matches!(t.base(), Some(Base::Int | Base::UInt)) && !matches!(t, Ty::Matrix(..))
                };
                if !known {
                    return Ty::Unknown;
                }
                if !integer(&l) || !integer(&r) {
                    return operands(self, Some(format!("`{symbol}` takes integer operands")));
                }
                let (lw, rw) = (l.width().unwrap_or(1), r.width().unwrap_or(1));
                if matches!(op, B::LShift | B::RShift) {
                    // GLSL 4.60 §5.9: the signedness may differ; a scalar first operand
                    // takes a scalar second one, a vector one a scalar or a vector of its size.
                    if rw != 1 && lw != rw {
                        return operands(
                            self,
                            Some("a shift's second operand is a scalar, or a vector of the first operand's size".into()),
                        );
                    }
                    return l;
                }
                // `%`, `&`, `|`, `^`: the same signedness after implicit conversions,
                // and vectors of one size (or a scalar with a vector).
                if lw != 1 && rw != 1 && lw != rw {
                    return operands(
                        self,
                        Some("component-wise operators need vectors of the same size".into()),
                    );
                }
                let (Some(lb), Some(rb)) = (l.base(), r.base()) else {
                    return Ty::Unknown;
                };
                let Some(base) = common_base(lb, rb, self.conversions) else {
                    return operands(
                        self,
                        Some(format!("`{symbol}` needs operands of one signedness: convert one with `int()` or `uint()`")),
                    );
                };
                let width = lw.max(rw);
                if width == 1 {
                    Ty::Scalar(base)
                } else {
                    Ty::Vector(base, width)
                }
            }
        }
    }
}
