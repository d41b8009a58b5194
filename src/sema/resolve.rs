//! Name resolution: which identifier uses a shader's own declarations cover, in
//! GLSL's scoping (declare before use; globals, functions, parameters, blocks,
//! `for`-init and condition scopes). What is left unresolved is data for the rules,
//! which look it up in the builtin tables.

use std::collections::{HashMap, HashSet};

use super::ids::NodeId;
use super::memory::{self, Memory};
use super::qualifiers::{Interpolation, ReadOnly, Storage};
use super::types::{self, Ty};
use crate::syntax::ast;
use crate::syntax::keywords::Renames;
use crate::syntax::Span;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum SymbolKind {
    Variable,
    Parameter,
    Function,
    Struct,
    /// An interface block's name (not a variable).
    Block,
}

#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Symbol {
    pub name: String,
    pub kind: SymbolKind,
    /// The declared type (a function's return type); `Unknown` when glint does not model it.
    pub ty: Ty,
    pub span: Span,
    /// The identifier node that declares it.
    pub node: NodeId,
    /// 0 for globals.
    pub depth: usize,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum UseKind {
    Variable,
    Function,
}

/// A use that no declaration of the shader covers at that point.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Unresolved {
    pub name: String,
    pub span: Span,
    pub kind: UseKind,
}

/// A name declared twice where the specification allows it once.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Redefinition {
    pub name: String,
    pub span: Span,
    pub previous: Span,
    /// Two function bodies with the same parameter types.
    pub function_body: bool,
    /// One of the two is a function and the other a variable (a conflict
    /// only where functions share the name space of variables; a structure's
    /// name is also its constructor's, so it always conflicts).
    pub function_and_variable: bool,
}

#[derive(Debug, Clone, Default)]
pub struct Resolution {
    pub redefinitions: Vec<Redefinition>,
    /// Symbols that cannot be written, by index, with the qualifier that says so.
    pub read_only: HashMap<usize, ReadOnly>,
    /// The storage qualifier of each variable or parameter that has one, by
    /// index (block members take their block's).
    pub storage: HashMap<usize, Storage>,
    /// The interpolation qualifier of each variable that has one, by index (an
    /// anonymous block's members take their own or else the block's; a named
    /// block's instance has the block's).
    pub interpolation: HashMap<usize, Interpolation>,
    /// The interpolation qualifier a named block's member declares itself, by
    /// (block, member).
    pub member_interpolation: HashMap<(String, String), Interpolation>,
    /// Globals qualified `patch`, by index.
    pub patch: HashSet<usize>,
    /// Parameters of function definitions (not of prototypes), by index.
    pub defined_parameters: HashSet<usize>,
    /// For each resolved variable use (by its identifier node), the symbol it refers to.
    pub uses: crate::sema::ids::NodeMap<usize>,
    /// For each declaring identifier node, the symbol it declares.
    pub declarations: crate::sema::ids::NodeMap<usize>,
    /// Every resolved use with where it is written, in tree order: for position
    /// queries (an editor's hover and go-to-definition), never for facts.
    pub use_sites: Vec<(Span, usize)>,
    /// Type names (in a declaration or a constructor) whose innermost
    /// declaration in scope is a variable or parameter of an inner scope that
    /// hides the structure (GLSL 4.60 §4.2.2), with that symbol.
    pub hidden_types: Vec<(Span, usize)>,
    /// (earlier, later) symbol indices of an array declared without a size and
    /// declared again in the same scope (GLSL 4.60 §4.1.9).
    pub redeclared_arrays: Vec<(usize, usize)>,
    /// Members of user structs and interface blocks, by type name.
    pub members: HashMap<String, Vec<(String, Ty)>>,
    /// The memory qualifiers of each variable or parameter that has some, by
    /// index (an anonymous block's members include the block's; a named
    /// block's instance has the block's).
    pub memory: HashMap<usize, Memory>,
    /// The memory qualifiers a named block's member declares itself, by
    /// (block, member).
    pub member_memory: HashMap<(String, String), Memory>,
    /// The image format layout qualifier of each image variable or parameter
    /// that has one, by index.
    pub formats: HashMap<usize, String>,
    pub symbols: Vec<Symbol>,
    pub unresolved: Vec<Unresolved>,
    /// Callee names (by identifier node) of calls that a user function
    /// declared before the call covers: where such a function hides the
    /// builtins of its name, only the user's overloads are candidates.
    pub user_callees: crate::sema::ids::NodeSet,
    /// Every function the shader declares or defines, wherever (for "declared later" notes).
    pub functions_anywhere: HashMap<String, Span>,
    /// Every variable name declared anywhere (for suggestions).
    pub names_anywhere: HashSet<String>,
    /// Every use of a builtin type (declarations, parameters, return types,
    /// members, constructors), in tree order.
    pub builtin_types: Vec<TypeUse>,
}

/// A use of a builtin type: the type specifier (or the literal of the type)
/// and the type's name.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TypeUse {
    pub node: NodeId,
    pub span: Span,
    pub name: String,
    /// A literal of the type (`1u`), not its name.
    pub literal: bool,
}

impl Resolution {
    /// The opaque type a type is or holds, if any: through arrays and the
    /// shader's structures and blocks (sixteen levels deep at most).
    pub fn opaque_in(&self, ty: &Ty) -> Option<String> {
        self.opaque_within(ty, 0)
    }

    fn opaque_within(&self, ty: &Ty, depth: usize) -> Option<String> {
        match ty {
            Ty::Opaque(name) => Some(name.clone()),
            Ty::Array(element, _) => self.opaque_within(element, depth),
            Ty::Named(name) if depth < 16 => self
                .members
                .get(name)?
                .iter()
                .find_map(|(_, member)| self.opaque_within(member, depth + 1)),
            _ => None,
        }
    }

    /// The symbol a variable use refers to, when the shader declares it.
    pub fn symbol_used<T: lang_util::NodeContent>(
        &self,
        name: &lang_util::node::Node<T>,
    ) -> Option<usize> {
        self.uses.get(&NodeId::of(name)).copied()
    }

    /// The symbol an identifier declares, when it is a declaration.
    pub fn symbol_declared<T: lang_util::NodeContent>(
        &self,
        name: &lang_util::node::Node<T>,
    ) -> Option<usize> {
        self.declarations.get(&NodeId::of(name)).copied()
    }
}

pub fn resolve(unit: &ast::TranslationUnit, renames: &Renames) -> Resolution {
    let mut resolver = Resolver {
        renames,
        scopes: vec![HashMap::new()],
        out: Resolution::default(),
        bodies: HashMap::new(),
    };
    for external in &unit.0 {
        collect_functions(external, &mut resolver);
    }
    for external in &unit.0 {
        resolver.external(external);
    }
    resolver.out
}

/// The prototype of every function the shader declares or defines, in file order.
pub fn function_prototypes(
    unit: &ast::TranslationUnit,
) -> impl Iterator<Item = &ast::FunctionPrototype> {
    unit.0.iter().filter_map(prototype_of)
}

/// The prototype an external declaration declares or defines, if it is a function.
pub fn prototype_of(external: &ast::ExternalDeclaration) -> Option<&ast::FunctionPrototype> {
    match &external.content {
        ast::ExternalDeclarationData::FunctionDefinition(definition) => Some(&definition.prototype),
        ast::ExternalDeclarationData::Declaration(declaration) => match &declaration.content {
            ast::DeclarationData::FunctionPrototype(prototype) => Some(prototype),
            _ => None,
        },
        _ => None,
    }
}

/// The variable an l-value expression writes: `a` of `a[i].b.x`.
pub fn root_variable(expr: &ast::Expr) -> Option<&ast::Identifier> {
    let mut root = expr;
    while let ast::ExprData::Bracket(base, _) | ast::ExprData::Dot(base, _) = &root.content {
        root = base;
    }
    match &root.content {
        ast::ExprData::Variable(name) => Some(name),
        _ => None,
    }
}

/// The span of a tree node in the source map's numbering.
pub fn node_span<T: lang_util::NodeContent>(node: &lang_util::node::Node<T>) -> Span {
    span_of(node)
}

fn span_of<T: lang_util::NodeContent>(node: &lang_util::node::Node<T>) -> Span {
    match node.span {
        Some(span) => Span::new(
            span.source_id().number(),
            u32::from(span.start().offset) as usize,
            u32::from(span.end().offset) as usize,
        ),
        None => Span::new(0, 0, 0),
    }
}

/// The qualifier that makes a declared variable read-only, if any.
fn read_only_reason(qualifier: Option<&ast::TypeQualifier>) -> Option<ReadOnly> {
    qualifier?
        .qualifiers
        .iter()
        .find_map(|spec| match &spec.content {
            ast::TypeQualifierSpecData::Storage(storage) => match storage.content {
                ast::StorageQualifierData::Const => Some(ReadOnly::Const),
                ast::StorageQualifierData::Uniform => Some(ReadOnly::Uniform),
                ast::StorageQualifierData::In => Some(ReadOnly::In),
                ast::StorageQualifierData::Attribute => Some(ReadOnly::Attribute),
                ast::StorageQualifierData::ReadOnly => Some(ReadOnly::ReadOnlyMemory),
                _ => None,
            },
            _ => None,
        })
}

fn collect_functions(external: &ast::ExternalDeclaration, resolver: &mut Resolver<'_>) {
    let Some(prototype) = prototype_of(external) else {
        return;
    };
    let name = resolver.original(&prototype.name.0);
    resolver
        .out
        .functions_anywhere
        .entry(name)
        .or_insert_with(|| span_of(&prototype.name));
}

struct Resolver<'a> {
    renames: &'a Renames,
    /// Innermost last: name → kind, where it was declared, and its symbol index.
    scopes: Vec<HashMap<String, (SymbolKind, Span, usize)>>,
    out: Resolution,
    /// Function bodies by name and parameter types.
    bodies: HashMap<(String, Vec<String>), Span>,
}

/// The parameter types of a prototype, as GLSL text (`vec3`, `float[4]`). Parameter
/// qualifiers are left out: two bodies that differ only in them are still one
/// signature defined twice (GLSL 4.60 §6.1, overloads differ by parameter type).
pub fn parameter_types(prototype: &ast::FunctionPrototype) -> Vec<String> {
    prototype
        .parameters
        .iter()
        .map(|parameter| {
            let (specifier, array) = match &parameter.content {
                ast::FunctionParameterDeclarationData::Named(_, d) => {
                    (&d.ty, d.ident.array_spec.as_ref())
                }
                ast::FunctionParameterDeclarationData::Unnamed(_, t) => (t, None),
            };
            let mut text = String::new();
            let mut state = glsl_lang::transpiler::glsl::FormattingState::default();
            let _ =
                glsl_lang::transpiler::glsl::show_type_specifier(&mut text, specifier, &mut state);
            if let Some(array) = array {
                let _ = glsl_lang::transpiler::glsl::show_array_spec(&mut text, array, &mut state);
            }
            text
        })
        .filter(|t| t != "void")
        .collect()
}

impl Resolver<'_> {
    fn original(&self, name: &str) -> String {
        self.renames.original(name).to_owned()
    }

    fn declare<T: lang_util::NodeContent>(
        &mut self,
        name: &str,
        kind: SymbolKind,
        node: &lang_util::node::Node<T>,
    ) {
        self.declare_typed(name, kind, node, Ty::Unknown);
    }

    fn declare_typed<T: lang_util::NodeContent>(
        &mut self,
        name: &str,
        kind: SymbolKind,
        node: &lang_util::node::Node<T>,
        ty: Ty,
    ) {
        let span = span_of(node);
        let node = NodeId::of(node);
        let name = self.original(name);
        if matches!(kind, SymbolKind::Variable | SymbolKind::Parameter) {
            self.out.names_anywhere.insert(name.clone());
        }
        // Functions overload one another; anything else may be declared once per scope
        // (GLSL 4.60 §4.2.2; parameters share the body's outermost scope). Names of
        // the builtin namespace (`gl_PerVertex` members, redeclared builtins) are the
        // builtin rules' business.
        if !name.starts_with("gl_") {
            if let Some(&(previous_kind, previous, _)) =
                self.scopes.last().and_then(|s| s.get(&name))
            {
                let both_functions =
                    previous_kind == SymbolKind::Function && kind == SymbolKind::Function;
                // Block names live in a namespace of their own for this purpose.
                let block = previous_kind == SymbolKind::Block || kind == SymbolKind::Block;
                // An unsized array may be redeclared with a size (GLSL 4.60 §4.1.9).
                let previous_ty = self
                    .scopes
                    .last()
                    .and_then(|s| s.get(&name))
                    .map(|&(_, _, i)| &self.out.symbols[i].ty);
                let sizing = matches!(previous_ty, Some(Ty::Array(_, None)));
                if sizing && !both_functions && !block {
                    if let Some(&(_, _, previous_index)) =
                        self.scopes.last().and_then(|s| s.get(&name))
                    {
                        self.out
                            .redeclared_arrays
                            .push((previous_index, self.out.symbols.len()));
                    }
                }
                if !both_functions && !block && !sizing {
                    self.out.redefinitions.push(Redefinition {
                        name: name.clone(),
                        span,
                        previous,
                        function_body: false,
                        function_and_variable: matches!(
                            (previous_kind, kind),
                            (
                                SymbolKind::Function,
                                SymbolKind::Variable | SymbolKind::Parameter
                            ) | (
                                SymbolKind::Variable | SymbolKind::Parameter,
                                SymbolKind::Function
                            )
                        ),
                    });
                }
            }
        }
        let index = self.out.symbols.len();
        self.out.symbols.push(Symbol {
            name: name.clone(),
            kind,
            ty,
            span,
            node,
            depth: self.scopes.len() - 1,
        });
        self.out.declarations.insert(node, index);
        self.scopes
            .last_mut()
            .expect("a scope")
            .insert(name, (kind, span, index));
    }

    /// Records the storage qualifier of the symbol declared last.
    fn mark_storage(&mut self, qualifier: Option<&ast::TypeQualifier>) {
        let index = self.out.symbols.len() - 1;
        if let Some(storage) = Storage::of(qualifier) {
            self.out.storage.insert(index, storage);
        }
        if let Some(interpolation) = Interpolation::of(qualifier) {
            self.out.interpolation.insert(index, interpolation);
        }
        let patch = qualifier.is_some_and(|q| {
            q.qualifiers.iter().any(|spec| {
                matches!(&spec.content, ast::TypeQualifierSpecData::Storage(s)
                    if matches!(s.content, ast::StorageQualifierData::Patch))
            })
        });
        if patch {
            self.out.patch.insert(index);
        }
    }

    /// Records the memory qualifiers and image format of the symbol declared last.
    fn mark_memory(&mut self, qualifiers: &[Option<&ast::TypeQualifier>]) {
        let index = self.out.symbols.len() - 1;
        let memory = qualifiers
            .iter()
            .fold(Memory::default(), |m, q| m.union(Memory::of(*q)));
        if !memory.is_empty() {
            self.out.memory.insert(index, memory);
        }
        if let Some(format) = qualifiers.iter().find_map(|q| memory::format_of(*q)) {
            if let ast::LayoutQualifierSpecData::Identifier(name, _) = &format.content {
                self.out.formats.insert(index, name.0.to_string());
            }
        }
    }

    /// Marks the symbol declared last as read-only.
    fn mark_read_only(&mut self, reason: ReadOnly) {
        let index = self.out.symbols.len() - 1;
        self.out.read_only.insert(index, reason);
    }

    fn lookup(&self, name: &str) -> Option<SymbolKind> {
        self.lookup_index(name).map(|(kind, _)| kind)
    }

    fn lookup_index(&self, name: &str) -> Option<(SymbolKind, usize)> {
        self.scopes
            .iter()
            .rev()
            .find_map(|scope| scope.get(name).map(|&(kind, _, index)| (kind, index)))
    }

    fn push(&mut self) {
        self.scopes.push(HashMap::new());
    }

    fn pop(&mut self) {
        self.scopes.pop();
    }

    fn external(&mut self, external: &ast::ExternalDeclaration) {
        match &external.content {
            ast::ExternalDeclarationData::Preprocessor(_) => {}
            ast::ExternalDeclarationData::Declaration(declaration) => self.declaration(declaration),
            ast::ExternalDeclarationData::FunctionDefinition(definition) => {
                let name = self.original(&definition.prototype.name.0);
                let key = (name.clone(), parameter_types(&definition.prototype));
                let span = span_of(&definition.prototype.name);
                if let Some(&previous) = self.bodies.get(&key) {
                    self.out.redefinitions.push(Redefinition {
                        name,
                        span,
                        previous,
                        function_body: true,
                        function_and_variable: false,
                    });
                } else {
                    self.bodies.insert(key, span);
                }
                self.prototype_header(&definition.prototype);
                self.push();
                let first = self.out.symbols.len();
                self.parameters(&definition.prototype);
                self.out
                    .defined_parameters
                    .extend(first..self.out.symbols.len());
                // The body's outermost block shares the parameters' scope.
                for statement in &definition.statement.statement_list {
                    self.statement(statement);
                }
                self.pop();
            }
        }
    }

    fn prototype_header(&mut self, prototype: &ast::FunctionPrototype) {
        self.fully_specified_type(&prototype.ty);
        let name = prototype.name.0.to_string();
        let ty = types::from_specifier(&prototype.ty.ty);
        self.declare_typed(&name, SymbolKind::Function, &prototype.name, ty);
    }

    fn parameters(&mut self, prototype: &ast::FunctionPrototype) {
        for parameter in &prototype.parameters {
            match &parameter.content {
                ast::FunctionParameterDeclarationData::Named(_, declarator) => {
                    self.type_specifier(&declarator.ty);
                    self.arrayed(&declarator.ident);
                    let name = declarator.ident.ident.0.to_string();
                    let mut ty = types::from_specifier(&declarator.ty);
                    if let Some(array) = &declarator.ident.array_spec {
                        ty = types::with_array(ty, array);
                    }
                    self.declare_typed(&name, SymbolKind::Parameter, &declarator.ident.ident, ty);
                    if let ast::FunctionParameterDeclarationData::Named(Some(qualifier), _) =
                        &parameter.content
                    {
                        self.mark_memory(&[Some(qualifier)]);
                        if read_only_reason(Some(qualifier)) == Some(ReadOnly::Const) {
                            self.mark_read_only(ReadOnly::Const);
                        }
                    }
                }
                ast::FunctionParameterDeclarationData::Unnamed(_, specifier) => {
                    self.type_specifier(specifier)
                }
            }
        }
    }

    fn declaration(&mut self, declaration: &ast::Declaration) {
        match &declaration.content {
            ast::DeclarationData::FunctionPrototype(prototype) => {
                self.prototype_header(prototype);
                self.push();
                self.parameters(prototype);
                self.pop();
            }
            ast::DeclarationData::InitDeclaratorList(list) => {
                let head = &list.head;
                self.fully_specified_type(&head.ty);
                if let Some(array) = &head.array_specifier {
                    self.array_specifier(array);
                }
                // The name is in scope in its own initializer only after the
                // declarator (GLSL 4.60 §4.2.2); resolve the initializer first.
                if let Some(initializer) = &head.initializer {
                    self.initializer(initializer);
                }
                let base = types::from_specifier(&head.ty.ty);
                if let Some(name) = &head.name {
                    let ty = match &head.array_specifier {
                        Some(array) => types::with_array(base.clone(), array),
                        None => base.clone(),
                    };
                    self.declare_typed(&name.0, SymbolKind::Variable, name, ty);
                    self.mark_storage(head.ty.qualifier.as_ref());
                    self.mark_memory(&[head.ty.qualifier.as_ref()]);
                    if let Some(reason) = read_only_reason(head.ty.qualifier.as_ref()) {
                        self.mark_read_only(reason);
                    }
                }
                for rest in &list.tail {
                    self.arrayed(&rest.ident);
                    if let Some(initializer) = &rest.initializer {
                        self.initializer(initializer);
                    }
                    let ty = match &rest.ident.array_spec {
                        Some(array) => types::with_array(base.clone(), array),
                        None => base.clone(),
                    };
                    self.declare_typed(
                        &rest.ident.ident.0,
                        SymbolKind::Variable,
                        &rest.ident.ident,
                        ty,
                    );
                    self.mark_storage(head.ty.qualifier.as_ref());
                    self.mark_memory(&[head.ty.qualifier.as_ref()]);
                    if let Some(reason) = read_only_reason(head.ty.qualifier.as_ref()) {
                        self.mark_read_only(reason);
                    }
                }
            }
            ast::DeclarationData::Precision(_, _) => {}
            ast::DeclarationData::Block(block) => {
                let block_name = self.original(&block.name.0);
                self.layout_values(&block.qualifier);
                for field in &block.fields {
                    if let Some(qualifier) = &field.qualifier {
                        self.layout_values(qualifier);
                    }
                }
                self.declare(&block.name.0, SymbolKind::Block, &block.name);
                let members = self.members_of(&block.fields);
                for field in &block.fields {
                    self.type_specifier(&field.ty);
                    for identifier in &field.identifiers {
                        self.arrayed(identifier);
                    }
                }
                for field in &block.fields {
                    let memory = Memory::of(field.qualifier.as_ref());
                    if !memory.is_empty() {
                        for identifier in &field.identifiers {
                            self.out.member_memory.insert(
                                (block_name.clone(), self.original(&identifier.ident.0)),
                                memory,
                            );
                        }
                    }
                    if let Some(interpolation) = Interpolation::of(field.qualifier.as_ref()) {
                        for identifier in &field.identifiers {
                            self.out.member_interpolation.insert(
                                (block_name.clone(), self.original(&identifier.ident.0)),
                                interpolation,
                            );
                        }
                    }
                }
                match &block.identifier {
                    Some(instance) => {
                        self.arrayed(instance);
                        let mut ty = Ty::Named(block_name.clone());
                        if let Some(array) = &instance.array_spec {
                            ty = types::with_array(ty, array);
                        }
                        self.declare_typed(
                            &instance.ident.0,
                            SymbolKind::Variable,
                            &instance.ident,
                            ty,
                        );
                        self.mark_storage(Some(&block.qualifier));
                        self.mark_memory(&[Some(&block.qualifier)]);
                        if let Some(reason) = read_only_reason(Some(&block.qualifier)) {
                            self.mark_read_only(reason);
                        }
                    }
                    None => {
                        // An anonymous block's members are names of the enclosing scope.
                        let mut types = members.iter();
                        for field in &block.fields {
                            let member_reason = read_only_reason(field.qualifier.as_ref());
                            for identifier in &field.identifiers {
                                let Some((_, ty)) = types.next() else { break };
                                self.declare_typed(
                                    &identifier.ident.0,
                                    SymbolKind::Variable,
                                    &identifier.ident,
                                    ty.clone(),
                                );
                                self.mark_storage(Some(&block.qualifier));
                                if let Some(own) = Interpolation::of(field.qualifier.as_ref()) {
                                    self.out
                                        .interpolation
                                        .insert(self.out.symbols.len() - 1, own);
                                }
                                self.mark_memory(&[
                                    Some(&block.qualifier),
                                    field.qualifier.as_ref(),
                                ]);
                                if let Some(reason) =
                                    read_only_reason(Some(&block.qualifier)).or(member_reason)
                                {
                                    self.mark_read_only(reason);
                                }
                            }
                        }
                    }
                }
                self.out.members.entry(block_name).or_insert(members);
            }
            ast::DeclarationData::TypeOnly(qualifier) => self.layout_values(qualifier),
            // `invariant x;` and `precise x;` qualify a built-in or previously
            // declared variable (GLSL 4.60 §4.8.1, §4.9): a name no declaration
            // covers goes to the unresolved, the built-ins among them included.
            ast::DeclarationData::Invariant(name) => {
                let original = self.original(&name.0);
                if self.lookup_index(&original).is_none() {
                    self.out.unresolved.push(Unresolved {
                        name: original,
                        span: span_of(name),
                        kind: UseKind::Variable,
                    });
                }
            }
        }
    }

    fn fully_specified_type(&mut self, ty: &ast::FullySpecifiedType) {
        if let Some(qualifier) = &ty.qualifier {
            self.layout_values(qualifier);
        }
        self.type_specifier(&ty.ty);
    }

    /// Layout values may be constant expressions naming the shader's
    /// constants (GLSL 4.40 §4.4): resolve their uses.
    fn layout_values(&mut self, qualifier: &ast::TypeQualifier) {
        for spec in &qualifier.qualifiers {
            if let ast::TypeQualifierSpecData::Layout(layout) = &spec.content {
                for id in &layout.ids {
                    if let ast::LayoutQualifierSpecData::Identifier(_, Some(value)) = &id.content {
                        self.expr(value);
                    }
                }
            }
        }
    }

    fn type_specifier(&mut self, specifier: &ast::TypeSpecifier) {
        let builtin = match &specifier.ty.content {
            ast::TypeSpecifierNonArrayData::Struct(_) => None,
            // A name the tables know that no user structure declares.
            ast::TypeSpecifierNonArrayData::TypeName(name) => {
                let found = self.lookup_index(&name.0);
                if let Some((kind, index)) = found {
                    // A function of the name may be a subroutine type.
                    if matches!(kind, SymbolKind::Variable | SymbolKind::Parameter) {
                        self.out.hidden_types.push((node_span(name), index));
                    }
                }
                found.is_none().then(|| name.0.to_string())
            }
            _ => {
                let mut text = String::new();
                let mut state = glsl_lang::transpiler::glsl::FormattingState::default();
                glsl_lang::transpiler::glsl::show_type_specifier_non_array(
                    &mut text,
                    &specifier.ty,
                    &mut state,
                )
                .ok()
                .map(|_| text)
            }
        };
        if let Some(name) = builtin {
            self.out.builtin_types.push(TypeUse {
                node: NodeId::of(&specifier.ty),
                span: node_span(&specifier.ty),
                name,
                literal: false,
            });
        }
        if let ast::TypeSpecifierNonArrayData::Struct(structure) = &specifier.ty.content {
            for field in &structure.fields {
                self.type_specifier(&field.ty);
                for identifier in &field.identifiers {
                    self.arrayed(identifier);
                }
            }
            if let Some(name) = &structure.name {
                let members = self.members_of(&structure.fields);
                self.out.members.insert(name.0.to_string(), members);
                self.declare_typed(
                    &name.0,
                    SymbolKind::Struct,
                    name,
                    Ty::Named(name.0.to_string()),
                );
            }
        }
        if let Some(array) = &specifier.array_specifier {
            self.array_specifier(array);
        }
    }

    fn members_of(&self, fields: &[ast::StructFieldSpecifier]) -> Vec<(String, Ty)> {
        let mut members = Vec::new();
        for field in fields {
            let base = types::from_specifier(&field.ty);
            for identifier in &field.identifiers {
                let ty = match &identifier.array_spec {
                    Some(array) => types::with_array(base.clone(), array),
                    None => base.clone(),
                };
                members.push((self.original(&identifier.ident.0), ty));
            }
        }
        members
    }

    fn arrayed(&mut self, identifier: &ast::ArrayedIdentifier) {
        if let Some(array) = &identifier.array_spec {
            self.array_specifier(array);
        }
    }

    fn array_specifier(&mut self, array: &ast::ArraySpecifier) {
        for dimension in &array.dimensions {
            if let ast::ArraySpecifierDimensionData::ExplicitlySized(expr) = &dimension.content {
                self.expr(expr);
            }
        }
    }

    fn initializer(&mut self, initializer: &ast::Initializer) {
        match &initializer.content {
            ast::InitializerData::Simple(expr) => self.expr(expr),
            ast::InitializerData::List(list) => {
                for item in list {
                    self.initializer(item);
                }
            }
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
                self.expr(&selection.cond);
                match &selection.rest.content {
                    ast::SelectionRestStatementData::Statement(then) => self.scoped_statement(then),
                    ast::SelectionRestStatementData::Else(then, otherwise) => {
                        self.scoped_statement(then);
                        self.scoped_statement(otherwise);
                    }
                }
            }
            ast::StatementData::Switch(switch) => {
                self.expr(&switch.head);
                self.push();
                for statement in &switch.body {
                    self.statement(statement);
                }
                self.pop();
            }
            ast::StatementData::CaseLabel(label) => {
                if let ast::CaseLabelData::Case(expr) = &label.content {
                    self.expr(expr);
                }
            }
            ast::StatementData::Iteration(iteration) => {
                self.push();
                match &iteration.content {
                    ast::IterationStatementData::While(condition, body) => {
                        self.condition(condition);
                        self.loop_body(body);
                    }
                    ast::IterationStatementData::DoWhile(body, condition) => {
                        self.scoped_statement(body);
                        self.expr(condition);
                    }
                    ast::IterationStatementData::For(init, rest, body) => {
                        match &init.content {
                            ast::ForInitStatementData::Expression(Some(expr)) => self.expr(expr),
                            ast::ForInitStatementData::Expression(None) => {}
                            ast::ForInitStatementData::Declaration(declaration) => {
                                self.declaration(declaration)
                            }
                        }
                        if let Some(condition) = &rest.condition {
                            self.condition(condition);
                        }
                        if let Some(post) = &rest.post_expr {
                            self.expr(post);
                        }
                        self.loop_body(body);
                    }
                }
                self.pop();
            }
            ast::StatementData::Jump(jump) => {
                if let ast::JumpStatementData::Return(Some(expr)) = &jump.content {
                    self.expr(expr);
                }
            }
            ast::StatementData::Compound(compound) => {
                self.push();
                for statement in &compound.statement_list {
                    self.statement(statement);
                }
                self.pop();
            }
        }
    }

    /// The body of a `for` or `while` loop shares the scope of the loop's
    /// header, braces or not (GLSL 4.60 §4.2.2: "the sub-statement itself does
    /// not introduce a new scope"; the grammar's `statement_no_new_scope` from
    /// GLSL 1.10 and ESSL 1.00 on).
    fn loop_body(&mut self, body: &ast::Statement) {
        match &body.content {
            ast::StatementData::Compound(compound) => {
                for statement in &compound.statement_list {
                    self.statement(statement);
                }
            }
            _ => self.statement(body),
        }
    }

    /// The body of an `if`, `do` loop or `else` is a scope of its own even without braces.
    fn scoped_statement(&mut self, statement: &ast::Statement) {
        self.push();
        self.statement(statement);
        self.pop();
    }

    fn condition(&mut self, condition: &ast::Condition) {
        match &condition.content {
            ast::ConditionData::Expr(expr) => self.expr(expr),
            ast::ConditionData::Assignment(ty, name, initializer) => {
                self.fully_specified_type(ty);
                self.initializer(initializer);
                self.declare(&name.0, SymbolKind::Variable, name);
            }
        }
    }

    fn expr(&mut self, expr: &ast::Expr) {
        // Long operator chains nest deeply; walk the left spine with a loop.
        let mut current = expr;
        loop {
            match &current.content {
                ast::ExprData::UIntConst(_) | ast::ExprData::DoubleConst(_) => {
                    // An unsigned or double literal exists where its type does.
                    let name = match current.content {
                        ast::ExprData::UIntConst(_) => "uint",
                        _ => "double",
                    };
                    self.out.builtin_types.push(TypeUse {
                        node: NodeId::of(current),
                        span: node_span(current),
                        name: name.to_owned(),
                        literal: true,
                    });
                    return;
                }
                ast::ExprData::Variable(name) => {
                    let original = self.original(&name.0);
                    if let Some((_, index)) = self.lookup_index(&original) {
                        self.out.uses.insert(NodeId::of(name), index);
                        self.out.use_sites.push((span_of(name), index));
                    } else {
                        self.out.unresolved.push(Unresolved {
                            name: original,
                            span: span_of(name),
                            kind: UseKind::Variable,
                        });
                    }
                    return;
                }
                ast::ExprData::IntConst(_)
                | ast::ExprData::BoolConst(_)
                | ast::ExprData::FloatConst(_) => return,
                ast::ExprData::Unary(_, operand)
                | ast::ExprData::PostInc(operand)
                | ast::ExprData::PostDec(operand)
                | ast::ExprData::Dot(operand, _) => current = operand,
                ast::ExprData::Binary(_, left, right)
                | ast::ExprData::Assignment(left, _, right)
                | ast::ExprData::Bracket(left, right)
                | ast::ExprData::Comma(left, right) => {
                    self.expr(right);
                    current = left;
                }
                ast::ExprData::Ternary(condition, then, otherwise) => {
                    self.expr(then);
                    self.expr(otherwise);
                    current = condition;
                }
                ast::ExprData::FunCall(function, arguments) => {
                    for argument in arguments {
                        self.expr(argument);
                    }
                    match &function.content {
                        ast::FunIdentifierData::TypeSpecifier(specifier) => {
                            self.type_specifier(specifier);
                            return;
                        }
                        ast::FunIdentifierData::Expr(callee) => match &callee.content {
                            ast::ExprData::Variable(name) => {
                                let original = self.original(&name.0);
                                // A subroutine uniform is a variable that is called.
                                let declared = matches!(
                                    self.lookup(&original),
                                    Some(
                                        SymbolKind::Function
                                            | SymbolKind::Struct
                                            | SymbolKind::Variable
                                    )
                                );
                                if self.lookup(&original) == Some(SymbolKind::Function) {
                                    self.out.user_callees.insert(NodeId::of(name));
                                }
                                if !declared {
                                    self.out.unresolved.push(Unresolved {
                                        name: original,
                                        span: span_of(name),
                                        kind: UseKind::Function,
                                    });
                                } else if let Some((SymbolKind::Variable, index)) =
                                    self.lookup_index(&original)
                                {
                                    // The variable the call names (a subroutine
                                    // uniform, or a variable hiding a function).
                                    self.out.uses.insert(NodeId::of(name), index);
                                    self.out.use_sites.push((span_of(name), index));
                                }
                                return;
                            }
                            // `array.length()` and other method forms: resolve the object.
                            _ => current = callee,
                        },
                    }
                }
            }
        }
    }
}
