//! Arrays declared without a size (GLSL 1.20–4.60 §4.1.9): an array whose
//! size is implied by the constant indices it is used with, until a later
//! declaration in the same scope gives it one. Until then the specification
//! allows it only to be indexed with constant expressions; this module finds
//! every other use, and redeclarations that give a size too small for the
//! indices already used or another element type. Typed facts; the rule words
//! them.
//!
//! Arrays sized elsewhere are left out: members of `buffer` blocks (sized at
//! run time), stage inputs and outputs (sized by the stage's layout or by the
//! program), and builtins.

use std::collections::{HashMap, HashSet};

use glsl_lang::visitor::{Host, Visit, Visitor};

use super::consteval;
use super::ids::NodeId;
use super::resolve::{node_span, Resolution};
use super::types::Ty;
use crate::sema::qualifiers::Storage;
use crate::syntax::{ast, Span};

/// How an array without a size is used where it needs one.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WholeUse {
    /// Assigned, or assigned from.
    Assignment,
    /// An operand of `==` or `!=`.
    Comparison,
    /// A function argument.
    Argument,
    /// Indexed with an expression that is not constant.
    VariableIndex,
    /// `.length()`.
    Length,
    /// Any other use of the whole array (an initializer, a `return`).
    Other,
}

#[derive(Debug, Clone, PartialEq)]
pub enum Problem {
    /// A use that needs the size before the array has one.
    Unsized(WholeUse),
    /// A redeclaration with a size no larger than an index already used.
    TooSmall {
        size: i64,
        index: i64,
        index_span: Span,
        first: Span,
    },
    /// A redeclaration with another element type.
    ElementChanged { from: Ty, to: Ty, first: Span },
    /// A builtin array sized (by a redeclaration or a constant index) past
    /// the implementation limit that bounds it, whatever the limit's value.
    BeyondLimit { limit: String, index: bool },
    /// A constant index at or past a size written with implementation limits
    /// (`gl_ClipDistance[gl_MaxClipDistances]`), whatever their values.
    IndexBeyondSize,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Finding {
    pub span: Span,
    /// The array's name as written.
    pub name: String,
    pub problem: Problem,
}

pub fn analyse(
    unit: &ast::TranslationUnit,
    resolution: &Resolution,
    types: &crate::sema::ids::NodeMap<Ty>,
) -> Vec<Finding> {
    let mut walk = Walk {
        resolution,
        types,
        unsized_symbols: HashSet::new(),
        sizes: HashMap::new(),
        largest: HashMap::new(),
        limit_sizes: HashMap::new(),
        constants: HashMap::new(),
        per_vertex: HashMap::new(),
        handled: HashSet::new(),
        findings: Vec::new(),
    };
    unit.visit(&mut walk);
    let mut findings = walk.findings;
    for &(earlier, later) in &resolution.redeclared_arrays {
        if !walk.unsized_symbols.contains(&earlier) {
            continue;
        }
        let first = &resolution.symbols[earlier];
        let second = &resolution.symbols[later];
        let element = |ty: &Ty| match ty {
            Ty::Array(element, _) => Some((**element).clone()),
            _ => None,
        };
        let to = walk.sizes.get(&later).map(|(ty, _)| ty.clone());
        let (Some(from), Some(to_ty)) = (element(&first.ty), to.as_ref().and_then(element)) else {
            continue;
        };
        if from.is_known() && to_ty.is_known() && from != to_ty {
            findings.push(Finding {
                span: second.span,
                name: second.name.clone(),
                problem: Problem::ElementChanged {
                    from,
                    to: to_ty,
                    first: first.span,
                },
            });
            continue;
        }
        let size = walk.sizes.get(&later).and_then(|(_, size)| *size);
        if let (Some(size), Some(&(index, index_span))) = (size, walk.largest.get(&earlier)) {
            if index >= size {
                findings.push(Finding {
                    span: second.span,
                    name: second.name.clone(),
                    problem: Problem::TooSmall {
                        size,
                        index,
                        index_span,
                        first: first.span,
                    },
                });
            }
        }
    }
    findings.sort_by_key(|f| f.span.start);
    findings
}

struct Walk<'a> {
    resolution: &'a Resolution,
    types: &'a crate::sema::ids::NodeMap<Ty>,
    /// Arrays declared without a size and without an initializer.
    unsized_symbols: HashSet<usize>,
    /// Every array declaration's type and size (declared, or from its initializer).
    sizes: HashMap<usize, (Ty, Option<i64>)>,
    /// The largest constant index used with each unsized array, and where.
    largest: HashMap<usize, (i64, Span)>,
    /// Array sizes written with implementation limits, folded at the limits'
    /// minimums and far larger.
    limit_sizes: HashMap<usize, [i64; 2]>,
    /// The integer `const` variables declared so far, folded at both factors
    /// (`const int last = gl_MaxDrawBuffers - 1;`).
    constants: HashMap<usize, [i64; 2]>,
    /// The members of each redeclared, arrayed `gl_PerVertex` block
    /// (`in gl_PerVertex { float gl_ClipDistance[4]; } gl_in[];`), by the
    /// instance's name: each member's size.
    per_vertex: HashMap<String, HashMap<String, MemberSize>>,
    /// Variable uses already judged in the context of their parent.
    handled: HashSet<NodeId>,
    findings: Vec<Finding>,
}

fn is_unsized(array: Option<&ast::ArraySpecifier>) -> bool {
    array.is_some_and(|a| {
        matches!(
            a.dimensions.first().map(|d| &d.content),
            Some(ast::ArraySpecifierDimensionData::Unsized)
        )
    })
}

const FACTORS: [i64; 2] = consteval::ImplementationLimits::FACTORS;

/// The names of a constant expression at one of the two factors: builtin
/// limits, and the shader's integer constants folded before.
struct Limits<'w> {
    /// Which of [`FACTORS`].
    which: usize,
    resolution: &'w Resolution,
    constants: &'w HashMap<usize, [i64; 2]>,
}

impl consteval::Env for Limits<'_> {
    fn variable(&self, name: &ast::Identifier) -> consteval::Const {
        if let Some(symbol) = self.resolution.symbol_used(name) {
            return match self
                .constants
                .get(&symbol)
                .and_then(|values| i32::try_from(values[self.which]).ok())
            {
                Some(value) => consteval::Const::Value(consteval::Value::Int(value)),
                None => consteval::Const::Unknown,
            };
        }
        consteval::ImplementationLimits {
            factor: FACTORS[self.which],
        }
        .variable(name)
    }
    fn user_function(&self, _: &ast::Identifier) -> bool {
        false
    }
    fn array_length(&self, _: &ast::Expr) -> Option<u32> {
        None
    }
}

/// Whether `size` passes the bound of `row` at both factors.
fn beyond(size: [i64; 2], row: &super::builtins::UnsizedArrayRow) -> bool {
    FACTORS
        .iter()
        .zip(size)
        .all(|(&factor, size)| row.size(factor).is_some_and(|limit| size > limit))
}

fn unsized_builtin(name: &str) -> Option<&'static super::builtins::UnsizedArrayRow> {
    super::builtins::builtins()
        .unsized_arrays
        .iter()
        .find(|row| row.name == name)
}

fn literal_size(array: Option<&ast::ArraySpecifier>) -> Option<i64> {
    match &array?.dimensions.first()?.content {
        ast::ArraySpecifierDimensionData::ExplicitlySized(e) => {
            consteval::eval(e, &consteval::NoNames).value()?.integer()
        }
        ast::ArraySpecifierDimensionData::Unsized => None,
    }
}

impl Walk<'_> {
    /// `expr` folded with the implementation limits (and the constants
    /// declared before it) at both factors.
    fn limit_folded(&self, expr: &ast::Expr) -> Option<[i64; 2]> {
        let fold = |which| {
            let env = Limits {
                which,
                resolution: self.resolution,
                constants: &self.constants,
            };
            consteval::eval(expr, &env).value()?.integer()
        };
        Some([fold(0)?, fold(1)?])
    }

    fn limit_folded_size(&self, array: &ast::ArraySpecifier) -> Option<[i64; 2]> {
        match &array.dimensions.first()?.content {
            ast::ArraySpecifierDimensionData::ExplicitlySized(e) => self.limit_folded(e),
            ast::ArraySpecifierDimensionData::Unsized => None,
        }
    }

    /// Keeps the value of an integer `const` variable for the indices and
    /// sizes that name it.
    fn constant(&mut self, name: &ast::Identifier, initializer: Option<&ast::Initializer>) {
        let Some(symbol) = self.resolution.symbol_declared(name) else {
            return;
        };
        if self.resolution.read_only.get(&symbol) != Some(&super::qualifiers::ReadOnly::Const) {
            return;
        }
        let Some(ast::InitializerData::Simple(expr)) = initializer.map(|i| &i.content) else {
            return;
        };
        if let Some(values) = self.limit_folded(expr) {
            self.constants.insert(symbol, values);
        }
    }

    fn declared(
        &mut self,
        ty: &ast::FullySpecifiedType,
        name: &ast::Identifier,
        array: Option<&ast::ArraySpecifier>,
        initializer: Option<&ast::Initializer>,
    ) {
        let Some(symbol) = self.resolution.symbol_declared(name) else {
            return;
        };
        let array = array.or(ty.ty.array_specifier.as_ref());
        if array.is_none() {
            return;
        }
        let storage = self.resolution.storage.get(&symbol).copied();
        let sized_elsewhere = matches!(
            storage,
            Some(
                Storage::In
                    | Storage::Out
                    | Storage::Buffer
                    | Storage::Varying
                    | Storage::Attribute
                    | Storage::Shared
            )
        );
        let declared = &self.resolution.symbols[symbol].ty;
        let size = literal_size(array).or_else(|| {
            let init = initializer?;
            let ast::InitializerData::Simple(expr) = &init.content else {
                return None;
            };
            match self.types.get(&NodeId::of(&**expr)) {
                Some(Ty::Array(_, Some(n))) => Some(i64::from(*n)),
                _ => None,
            }
        });
        self.sizes.insert(symbol, (declared.clone(), size));
        // A literal size is the same at both factors; one written with limits
        // is kept for the constant indices that follow.
        let folded = match size {
            Some(size) => Some([size, size]),
            None => array.and_then(|a| self.limit_folded_size(a)),
        };
        if let (None, Some(folded)) = (size, folded) {
            self.limit_sizes.insert(symbol, folded);
        }
        if let (Some(folded), Some(row)) = (folded, unsized_builtin(&name.0)) {
            if beyond(folded, row) {
                self.findings.push(Finding {
                    span: node_span(name),
                    name: name.0.to_string(),
                    problem: Problem::BeyondLimit {
                        limit: row.size_text(),
                        index: false,
                    },
                });
            }
        }
        if is_unsized(array) && initializer.is_none() && !sized_elsewhere {
            self.unsized_symbols.insert(symbol);
        }
    }

    /// The unsized array `expr` names, when it is one.
    fn unsized_variable<'e>(&self, expr: &'e ast::Expr) -> Option<(usize, &'e ast::Identifier)> {
        let ast::ExprData::Variable(name) = &expr.content else {
            return None;
        };
        let symbol = self.resolution.symbol_used(name)?;
        self.unsized_symbols
            .contains(&symbol)
            .then_some((symbol, name))
    }

    /// A builtin array the shader has not redeclared (`gl_ClipDistance`), or
    /// an array sized with implementation limits, indexed with `index`.
    fn bounded_index(&mut self, base: &ast::Expr, index: &ast::Expr) {
        let ast::ExprData::Variable(name) = &base.content else {
            return;
        };
        let (bound, unsized_row) = match self.resolution.symbol_used(name) {
            Some(symbol) => match self.limit_sizes.get(&symbol) {
                Some(&size) => (size, None),
                None => return,
            },
            None => {
                // A builtin sized by its limit: only constant indices are judged.
                let sized = super::builtins::builtins()
                    .sized_arrays
                    .iter()
                    .find(|row| row.name == name.0.as_str());
                let Some(row) = unsized_builtin(&name.0).or(sized) else {
                    return;
                };
                let limits = FACTORS.map(|factor| row.size(factor));
                let [Some(low), Some(high)] = limits else {
                    return;
                };
                ([low, high], Some((row, sized.is_none())))
            }
        };
        let beyond = match unsized_row {
            Some((row, _)) => Problem::BeyondLimit {
                limit: row.size_text(),
                index: true,
            },
            None => Problem::IndexBeyondSize,
        };
        let predeclared_unsized = unsized_row.is_some_and(|(_, predeclared)| predeclared);
        self.judge_index(
            base,
            index,
            &name.0,
            Some(bound),
            beyond,
            predeclared_unsized,
        );
    }

    /// An index of the array `base` (shown as `name`) bounded by `bound` at
    /// both factors: `beyond` where it reaches the bound whatever the
    /// limits, and, for an array predeclared without a size, a variable
    /// index.
    fn judge_index(
        &mut self,
        base: &ast::Expr,
        index: &ast::Expr,
        name: &str,
        bound: Option<[i64; 2]>,
        beyond: Problem,
        predeclared_unsized: bool,
    ) {
        match self.limit_folded(index) {
            Some(value) if bound.is_some_and(|b| value.iter().zip(b).all(|(&v, b)| v >= b)) => {
                self.findings.push(Finding {
                    span: node_span(index),
                    name: name.to_owned(),
                    problem: beyond,
                });
            }
            None if predeclared_unsized && self.provably_variable(index) => {
                self.handled.insert(NodeId::of(base));
                self.findings.push(Finding {
                    span: node_span(base),
                    name: name.to_owned(),
                    problem: Problem::Unsized(WholeUse::VariableIndex),
                });
            }
            _ => {}
        }
    }

    /// Whether `index` reads a variable of the shader's that is not `const`
    /// (builtins and names glint does not resolve are given the benefit of
    /// the doubt).
    fn provably_variable(&self, index: &ast::Expr) -> bool {
        struct Reads<'r> {
            resolution: &'r Resolution,
            found: bool,
        }
        impl Visitor for Reads<'_> {
            fn visit_expr(&mut self, expr: &ast::Expr) -> Visit {
                if let ast::ExprData::Variable(name) = &expr.content {
                    if let Some(symbol) = self.resolution.symbol_used(name) {
                        if self.resolution.read_only.get(&symbol)
                            != Some(&crate::sema::qualifiers::ReadOnly::Const)
                        {
                            self.found = true;
                        }
                    }
                }
                Visit::Children
            }
        }
        let mut reads = Reads {
            resolution: self.resolution,
            found: false,
        };
        index.visit(&mut reads);
        reads.found
    }

    /// `.length()` of a builtin array the shader has not sized.
    /// A member of the per-vertex arrays of builtins (`gl_in[i].gl_ClipDistance`,
    /// `gl_out[gl_InvocationID].gl_CullDistance`) that is predeclared without
    /// a size, with its bound: the redeclared block's size for the member if
    /// it has one, else the limit of its `[[unsized_array]]` row.
    fn per_vertex_member<'e>(
        &self,
        expr: &'e ast::Expr,
    ) -> Option<(&'e ast::Identifier, PerVertexBound)> {
        let ast::ExprData::Dot(object, field) = &expr.content else {
            return None;
        };
        let array = match &object.content {
            ast::ExprData::Bracket(array, _) => array,
            _ => object,
        };
        let ast::ExprData::Variable(instance) = &array.content else {
            return None;
        };
        if !matches!(instance.0.as_str(), "gl_in" | "gl_out") {
            return None;
        }
        let row = unsized_builtin(&field.0)?;
        let redeclared = self
            .per_vertex
            .get(instance.0.as_str())
            .filter(|_| self.resolution.symbol_used(instance).is_some());
        let bound = match redeclared.and_then(|members| members.get(field.0.as_str())) {
            Some(MemberSize::Limits(size)) => PerVertexBound::Size(*size),
            // The typer judges constant indices of a literal size.
            Some(MemberSize::Literal) => return None,
            Some(MemberSize::Unsized) | None => PerVertexBound::Limit(row),
        };
        Some((field, bound))
    }

    /// A constant, or provably variable, index of a per-vertex member
    /// predeclared without a size.
    fn per_vertex_index(&mut self, base: &ast::Expr, index: &ast::Expr) {
        let Some((field, bound)) = self.per_vertex_member(base) else {
            return;
        };
        let (bounds, beyond) = match bound {
            PerVertexBound::Size(size) => (Some(size), Problem::IndexBeyondSize),
            PerVertexBound::Limit(row) => {
                let bounds = match FACTORS.map(|factor| row.size(factor)) {
                    [Some(low), Some(high)] => Some([low, high]),
                    _ => None,
                };
                (
                    bounds,
                    Problem::BeyondLimit {
                        limit: row.size_text(),
                        index: true,
                    },
                )
            }
        };
        let predeclared_unsized = matches!(bound, PerVertexBound::Limit(_));
        self.judge_index(base, index, &field.0, bounds, beyond, predeclared_unsized);
    }

    /// A redeclared, arrayed `gl_PerVertex` block: the sizes of its members,
    /// and those past the limit that bounds them.
    fn per_vertex_block(&mut self, block: &ast::Block) {
        if block.name.0 != "gl_PerVertex" {
            return;
        }
        let Some(instance) = &block.identifier else {
            return;
        };
        let mut members = HashMap::new();
        for field in &block.fields {
            for identifier in &field.identifiers {
                let array = identifier
                    .array_spec
                    .as_ref()
                    .or(field.ty.array_specifier.as_ref());
                let size = array.and_then(|a| self.limit_folded_size(a));
                let kind = match (size, literal_size(array)) {
                    (_, Some(_)) => MemberSize::Literal,
                    (Some(size), None) => MemberSize::Limits(size),
                    (None, None) => MemberSize::Unsized,
                };
                if let (Some(size), Some(row)) = (size, unsized_builtin(&identifier.ident.0)) {
                    if beyond(size, row) {
                        self.findings.push(Finding {
                            span: node_span(&identifier.ident),
                            name: identifier.ident.0.to_string(),
                            problem: Problem::BeyondLimit {
                                limit: row.size_text(),
                                index: false,
                            },
                        });
                    }
                }
                members.insert(identifier.ident.0.to_string(), kind);
            }
        }
        self.per_vertex
            .insert(instance.ident.0.to_string(), members);
    }

    fn builtin_length(&mut self, object: &ast::Expr) {
        if let Some((field, PerVertexBound::Limit(_))) = self.per_vertex_member(object) {
            self.findings.push(Finding {
                span: node_span(object),
                name: field.0.to_string(),
                problem: Problem::Unsized(WholeUse::Length),
            });
            return;
        }
        let ast::ExprData::Variable(name) = &object.content else {
            return;
        };
        if self.resolution.symbol_used(name).is_none() && unsized_builtin(&name.0).is_some() {
            self.handled.insert(NodeId::of(object));
            self.findings.push(Finding {
                span: node_span(object),
                name: name.0.to_string(),
                problem: Problem::Unsized(WholeUse::Length),
            });
        }
    }

    fn whole(&mut self, expr: &ast::Expr, how: WholeUse) {
        if let Some((_, name)) = self.unsized_variable(expr) {
            self.handled.insert(NodeId::of(expr));
            self.findings.push(Finding {
                span: node_span(expr),
                name: name.0.to_string(),
                problem: Problem::Unsized(how),
            });
        }
    }
}

/// The size a redeclared `gl_PerVertex` block gives a member.
#[derive(Clone, Copy)]
enum MemberSize {
    Unsized,
    /// A literal, judged by the typer.
    Literal,
    /// Written with implementation limits, folded at both factors.
    Limits([i64; 2]),
}

/// What bounds a per-vertex member predeclared without a size.
#[derive(Clone, Copy)]
enum PerVertexBound {
    /// The size a redeclaration of `gl_PerVertex` gives it, at both factors.
    Size([i64; 2]),
    /// The limit of its `[[unsized_array]]` row.
    Limit(&'static super::builtins::UnsizedArrayRow),
}

impl Visitor for Walk<'_> {
    fn visit_block(&mut self, block: &ast::Block) -> Visit {
        self.per_vertex_block(block);
        Visit::Children
    }

    fn visit_init_declarator_list(&mut self, list: &ast::InitDeclaratorList) -> Visit {
        if let Some(name) = &list.head.name {
            self.constant(name, list.head.initializer.as_ref());
            self.declared(
                &list.head.ty,
                name,
                list.head.array_specifier.as_ref(),
                list.head.initializer.as_ref(),
            );
        }
        for tail in &list.tail {
            self.constant(&tail.ident.ident, tail.initializer.as_ref());
            self.declared(
                &list.head.ty,
                &tail.ident.ident,
                tail.ident.array_spec.as_ref(),
                tail.initializer.as_ref(),
            );
        }
        Visit::Children
    }

    fn visit_expr(&mut self, expr: &ast::Expr) -> Visit {
        match &expr.content {
            ast::ExprData::Bracket(base, index) => {
                self.bounded_index(base, index);
                self.per_vertex_index(base, index);
                if let Some((symbol, _)) = self.unsized_variable(base) {
                    self.handled.insert(NodeId::of(&**base));
                    match consteval::eval(index, &consteval::NoNames)
                        .value()
                        .and_then(consteval::Value::integer)
                    {
                        Some(value) => {
                            let entry = self
                                .largest
                                .entry(symbol)
                                .or_insert((value, node_span(index)));
                            if value > entry.0 {
                                *entry = (value, node_span(index));
                            }
                        }
                        None if self.provably_variable(index) => {
                            self.whole(base, WholeUse::VariableIndex)
                        }
                        None => {}
                    }
                }
            }
            ast::ExprData::FunCall(function, arguments) => {
                if let ast::FunIdentifierData::Expr(callee) = &function.content {
                    if let ast::ExprData::Dot(object, method) = &callee.content {
                        if method.0 == "length" {
                            self.whole(object, WholeUse::Length);
                            self.builtin_length(object);
                        }
                    }
                }
                for argument in arguments {
                    self.whole(argument, WholeUse::Argument);
                }
            }
            ast::ExprData::Binary(op, left, right)
                if matches!(
                    op.content,
                    ast::BinaryOpData::Equal | ast::BinaryOpData::NonEqual
                ) =>
            {
                self.whole(left, WholeUse::Comparison);
                self.whole(right, WholeUse::Comparison);
            }
            ast::ExprData::Assignment(target, _, value) => {
                self.whole(target, WholeUse::Assignment);
                self.whole(value, WholeUse::Assignment);
            }
            ast::ExprData::Variable(_) if !self.handled.contains(&NodeId::of(expr)) => {
                self.whole(expr, WholeUse::Other);
            }
            _ => {}
        }
        Visit::Children
    }
}
