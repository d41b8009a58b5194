//! Declarations the grammar accepts in forms or places the specification
//! does not: function prototypes and `invariant` inside function bodies,
//! `invariant` on variables that are not outputs, qualifiers on return types,
//! `void` parameters beside others, `precision` statements for types that take
//! none, initializers on storage; and the qualifiers of every variable
//! declaration as typed facts (storage, interpolation, precision, repeats and
//! order) for the rules that judge their combinations; the arrays of arrays.
//! Also where the function bodies are, for directives that may appear only
//! outside them. One walk of the tree, on first use.

use glsl_lang::visitor::{Host, Visit, Visitor};

use super::ids::{NodeId, NodeSet};
use super::memory::{ImageComponent, Memory, MemoryQualifier};
use super::qualifiers::Storage;
use super::resolve::node_span;
use crate::syntax::{ast, Span};

#[derive(Debug, Clone, Default)]
pub struct Placement {
    /// Function prototypes inside a function body (their name).
    pub local_prototypes: Vec<Span>,
    /// `invariant` declarations or qualifiers inside a function body.
    pub local_invariants: Vec<Span>,
    /// Global declarations with the `invariant` qualifier: the qualifier, and
    /// the declaration's storage.
    pub invariant_globals: Vec<(Span, Option<Storage>)>,
    /// The body of every function definition.
    pub bodies: Vec<Span>,
    /// Qualifiers other than precision on a function's return type.
    pub return_qualifiers: Vec<Span>,
    /// `void` parameters that are not the whole list `(void)`: beside other
    /// parameters, named, or arrays.
    pub void_parameters: Vec<Span>,
    /// Variables declared `void` (the type).
    pub void_variables: Vec<Span>,
    /// Global declarations with an initializer and a storage qualifier: the
    /// initializer, the storage, and whether it is the null initializer `{}`.
    pub initialized_storage: Vec<(Span, Storage, bool)>,
    /// `const` variables declared without an initializer (global or local):
    /// the declarator's name.
    pub uninitialized_consts: Vec<Span>,
    /// `precision` statements whose type is not `int`, `float` or opaque:
    /// the type.
    pub precision_types: Vec<Span>,
    /// Each place (the declarator, or the type) that declares an array of
    /// arrays: a type or declaration with more than one dimension, counting
    /// the type's (`vec4[2] x`) and the declarator's (`x[2]`).
    pub arrays_of_arrays: Vec<Span>,
    /// The qualifiers of every variable declaration (globals and locals), for
    /// the rules that judge their combinations.
    pub qualified: Vec<Qualified>,
    /// `const` on an `out` or `inout` parameter: the `const`.
    pub const_written_parameters: Vec<Span>,
    /// A parameter's second direction (`in in`, `in out`) or second
    /// qualifier of another kind it may carry once.
    pub repeated_parameter_qualifiers: Vec<(Span, QualifierKind)>,
    /// The second `layout(…)` of any qualifier list that has more than one
    /// (declarations, blocks, standalone layouts, parameters).
    pub repeated_layouts: Vec<Span>,
    /// Qualifiers other than precision on the members of a structure, and
    /// whether each is a memory or layout qualifier (which bindless images
    /// carry as members).
    pub struct_member_qualifiers: Vec<(Span, bool)>,
    /// Structure or block members that define a structure in place
    /// (`struct { float f; } s;`): the inner specifier, and whether the
    /// member is an interface block's.
    pub embedded_structs: Vec<(Span, bool)>,
    /// Structure or block members without a declarator (`S;`).
    pub anonymous_members: Vec<Span>,
    /// Interface block members of an opaque type (or an array of one): the
    /// type specifier and the opaque type's name.
    pub opaque_block_members: Vec<(Span, String)>,
    /// Qualifiers a function parameter cannot carry: anything but `in`,
    /// `out`, `inout`, `const`, precision, memory qualifiers and `precise`.
    pub parameter_qualifiers: Vec<Span>,
    /// Declarations of image variables and parameters, and of anything else
    /// that carries an image format.
    pub images: Vec<ImageDeclaration>,
    /// Memory qualifiers on declarations that take none (neither an image, nor
    /// a buffer variable, nor a shader storage block).
    pub misplaced_memory: Vec<(Span, MemoryQualifier)>,
    /// The qualifiers of interface block members that can disagree with their
    /// block: the qualifier, the block's storage, and what the qualifier is.
    pub block_member_qualifiers: Vec<(Span, Option<Storage>, MemberQualifier)>,
}

/// A block member's qualifier that only some blocks allow.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MemberQualifier {
    Storage(Storage),
    Interpolation,
    Auxiliary,
}

/// What a variable declaration's qualifiers say, and of what type.
#[derive(Debug, Clone)]
pub struct Qualified {
    /// Inside a function body.
    pub local: bool,
    pub storage: Option<Storage>,
    /// Whether the storage is `inout` (a global `inout` is not a storage the
    /// grammar gives globals).
    pub inout: bool,
    /// An interpolation qualifier (`smooth`, `flat`, `noperspective`).
    pub interpolation: Option<Span>,
    /// A precision qualifier.
    pub precision: Option<Span>,
    /// The type: the specifier, and its kind.
    pub ty: Span,
    pub kind: TypeKind,
    /// The declaration declares a struct type (`highp struct s { … };`).
    pub declares_struct: bool,
    /// A second qualifier of a kind a declaration may carry once (storage,
    /// auxiliary storage, interpolation, precision, `invariant`, `precise`):
    /// the second one, and the kind.
    pub repeated: Option<(Span, QualifierKind)>,
    /// An auxiliary storage qualifier (`centroid`, `sample`, `patch`).
    pub auxiliary: Option<Span>,
    /// The first qualifier that comes after one the strict order of GLSL
    /// before 4.20 puts after it (`out layout(…)`, `in centroid`), and the
    /// one it follows.
    pub misordered: Option<(Span, Span)>,
}

/// A declaration of an image (or of another type with an image format).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ImageDeclaration {
    /// The type specifier.
    pub ty: Span,
    pub type_name: String,
    /// The image's component type; `None` when the type is not an image.
    pub component: Option<ImageComponent>,
    /// The format layout qualifier, and its span.
    pub format: Option<(String, Span)>,
    pub memory: Memory,
    /// A function parameter (formats and the readonly/writeonly demands of
    /// GLSL ES apply to image variables, not to parameters).
    pub parameter: bool,
}

/// The kinds of qualifiers a declaration has at most one of.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum QualifierKind {
    Storage,
    Auxiliary,
    Interpolation,
    Precision,
    Invariant,
    Precise,
}

impl QualifierKind {
    pub fn name(self) -> &'static str {
        match self {
            QualifierKind::Storage => "storage",
            QualifierKind::Auxiliary => "auxiliary storage",
            QualifierKind::Interpolation => "interpolation",
            QualifierKind::Precision => "precision",
            QualifierKind::Invariant => "invariant",
            QualifierKind::Precise => "precise",
        }
    }
}

/// A qualifier's place in the strict order (GLSL 1.30 §4.7): `precise`,
/// `invariant`, interpolation or layout, auxiliary storage, storage,
/// precision. Memory qualifiers and `subroutine` have none.
fn order_rank(spec: &ast::TypeQualifierSpec) -> Option<u8> {
    use ast::StorageQualifierData as S;
    Some(match &spec.content {
        ast::TypeQualifierSpecData::Precise => 0,
        ast::TypeQualifierSpecData::Invariant => 1,
        ast::TypeQualifierSpecData::Interpolation(_) | ast::TypeQualifierSpecData::Layout(_) => 2,
        ast::TypeQualifierSpecData::Storage(storage) => match storage.content {
            S::Centroid | S::Patch | S::Sample => 3,
            S::Coherent
            | S::Volatile
            | S::Restrict
            | S::ReadOnly
            | S::WriteOnly
            | S::Subroutine(_) => return None,
            _ => 4,
        },
        ast::TypeQualifierSpecData::Precision(_) => 5,
    })
}

fn misordered(qualifier: &ast::TypeQualifier) -> Option<(Span, Span)> {
    let mut highest: Option<(u8, Span)> = None;
    for spec in &qualifier.qualifiers {
        let Some(rank) = order_rank(spec) else {
            continue;
        };
        match highest {
            Some((top, at)) if rank < top => return Some((node_span(spec), at)),
            Some((top, _)) if rank == top => {}
            _ => highest = Some((rank, node_span(spec))),
        }
    }
    None
}

/// The kind of a qualifier that a declaration may carry once; `None` for
/// layout and memory qualifiers, which may repeat.
fn kind_of(spec: &ast::TypeQualifierSpec) -> Option<QualifierKind> {
    use ast::StorageQualifierData as S;
    Some(match &spec.content {
        ast::TypeQualifierSpecData::Storage(storage) => match storage.content {
            S::Centroid | S::Patch | S::Sample => QualifierKind::Auxiliary,
            S::Coherent | S::Volatile | S::Restrict | S::ReadOnly | S::WriteOnly => return None,
            S::Subroutine(_) => return None,
            _ => QualifierKind::Storage,
        },
        ast::TypeQualifierSpecData::Interpolation(_) => QualifierKind::Interpolation,
        ast::TypeQualifierSpecData::Precision(_) => QualifierKind::Precision,
        ast::TypeQualifierSpecData::Invariant => QualifierKind::Invariant,
        ast::TypeQualifierSpecData::Precise => QualifierKind::Precise,
        ast::TypeQualifierSpecData::Layout(_) => return None,
    })
}

/// The second qualifier of a kind already seen in `specs`.
/// `varying in` and `varying out` (EXT_gpu_shader4, EXT_geometry_shader4)
/// count as one storage qualifier.
fn repeated_kind<'s>(
    specs: impl Iterator<Item = &'s ast::TypeQualifierSpec>,
) -> Option<(Span, QualifierKind)> {
    use ast::StorageQualifierData as S;
    let mut seen = Vec::new();
    let mut varying = false;
    let mut direction = false;
    for spec in specs {
        if let ast::TypeQualifierSpecData::Storage(storage) = &spec.content {
            match storage.content {
                S::Varying if direction && !varying => {
                    varying = true;
                    continue;
                }
                S::In | S::Out if varying && !direction => {
                    direction = true;
                    continue;
                }
                S::Varying => varying = true,
                S::In | S::Out => direction = true,
                _ => {}
            }
        }
        if let Some(kind) = kind_of(spec) {
            if seen.contains(&kind) {
                return Some((node_span(spec), kind));
            }
            seen.push(kind);
        }
    }
    None
}

#[derive(Debug, Clone, PartialEq, Eq)]
pub enum TypeKind {
    Bool,
    /// A struct declared in place or named (the name may also be another type).
    Named(String),
    /// A sampler, image or `atomic_uint`.
    Opaque,
    Other,
}

/// `precise` names the `Invariant` declarations that are `precise x;`
/// redeclarations (`qualifiers::precise_redeclarations`), which may stand in
/// a function body.
pub fn analyse(unit: &ast::TranslationUnit, precise: &NodeSet) -> Placement {
    let mut finder = Finder {
        placement: Placement::default(),
        depth: 0,
        precise,
    };
    unit.visit(&mut finder);
    finder.placement
}

struct Finder<'a> {
    placement: Placement,
    /// Function bodies entered.
    depth: usize,
    precise: &'a NodeSet,
}

fn invariant_of(qualifier: &ast::TypeQualifier) -> Option<(Span, Option<Storage>)> {
    let invariant = qualifier
        .qualifiers
        .iter()
        .find(|q| matches!(q.content, ast::TypeQualifierSpecData::Invariant))?;
    let storage = storage_of(qualifier).map(|(_, s)| s);
    Some((node_span(invariant), storage))
}

/// The storage qualifier of a declaration, with its span.
fn storage_of(qualifier: &ast::TypeQualifier) -> Option<(Span, Storage)> {
    qualifier
        .qualifiers
        .iter()
        .find_map(|q| Storage::of_spec(q).map(|kind| (node_span(q), kind)))
}

impl Finder<'_> {
    fn members(&mut self, fields: &[ast::StructFieldSpecifier], block: bool) {
        for field in fields {
            if matches!(
                field.ty.ty.content,
                ast::TypeSpecifierNonArrayData::Struct(_)
            ) {
                self.placement
                    .embedded_structs
                    .push((node_span(&field.ty), block));
            }
            if field.identifiers.is_empty() {
                self.placement.anonymous_members.push(node_span(field));
            }
            if block {
                let mut ty = super::types::from_specifier(&field.ty);
                while let super::types::Ty::Array(element, _) = ty {
                    ty = *element;
                }
                if let super::types::Ty::Opaque(name) = ty {
                    self.placement
                        .opaque_block_members
                        .push((node_span(&field.ty), name));
                }
            }
        }
    }

    /// The image facts and misplaced memory qualifiers of a declaration.
    fn memory_facts(
        &mut self,
        qualifier: Option<&ast::TypeQualifier>,
        ty: &ast::TypeSpecifier,
        parameter: bool,
        memory_allowed: bool,
    ) {
        let type_name = match super::types::from_specifier(ty) {
            super::types::Ty::Opaque(name) => name,
            super::types::Ty::Array(inner, _) => inner.to_string(),
            other => other.to_string(),
        };
        let component = ImageComponent::of_type(&type_name);
        let format = super::memory::format_of(qualifier).and_then(|spec| match &spec.content {
            ast::LayoutQualifierSpecData::Identifier(name, _) => {
                Some((name.0.to_string(), node_span(spec)))
            }
            _ => None,
        });
        let memory = Memory::of(qualifier);
        if component.is_none() && !memory_allowed && !parameter {
            for spec in qualifier.into_iter().flat_map(|q| q.qualifiers.iter()) {
                if let Some(q) = MemoryQualifier::of_spec(spec) {
                    self.placement.misplaced_memory.push((node_span(spec), q));
                }
            }
        }
        if component.is_some() || format.is_some() {
            self.placement.images.push(ImageDeclaration {
                ty: node_span(ty),
                type_name,
                component,
                format,
                memory,
                parameter,
            });
        }
    }

    fn qualified(&mut self, qualifier: &ast::TypeQualifier, ty: &ast::TypeSpecifier) {
        use ast::TypeSpecifierNonArrayData as T;
        let mut facts = Qualified {
            local: self.depth > 0,
            storage: None,
            inout: false,
            interpolation: None,
            precision: None,
            ty: node_span(ty),
            kind: match &ty.ty.content {
                T::Bool | T::BVec2 | T::BVec3 | T::BVec4 => TypeKind::Bool,
                T::Struct(s) => {
                    TypeKind::Named(s.name.as_ref().map(|n| n.0.to_string()).unwrap_or_default())
                }
                T::TypeName(name) => TypeKind::Named(name.0.to_string()),
                _ if matches!(
                    super::types::from_specifier(ty),
                    super::types::Ty::Opaque(_)
                ) =>
                {
                    TypeKind::Opaque
                }
                _ => TypeKind::Other,
            },
            declares_struct: matches!(ty.ty.content, T::Struct(_)),
            repeated: repeated_kind(qualifier.qualifiers.iter()),
            misordered: misordered(qualifier),
            auxiliary: qualifier.qualifiers.iter().find_map(|q| match &q.content {
                ast::TypeQualifierSpecData::Storage(storage)
                    if matches!(
                        storage.content,
                        ast::StorageQualifierData::Centroid
                            | ast::StorageQualifierData::Sample
                            | ast::StorageQualifierData::Patch
                    ) =>
                {
                    Some(node_span(q))
                }
                _ => None,
            }),
        };
        if let Some((_, storage)) = storage_of(qualifier) {
            facts.storage = Some(storage);
        }
        self.memory_facts(
            Some(qualifier),
            ty,
            false,
            facts.storage == Some(Storage::Buffer),
        );
        for spec in &qualifier.qualifiers {
            match &spec.content {
                ast::TypeQualifierSpecData::Interpolation(_) => {
                    facts.interpolation.get_or_insert(node_span(spec));
                }
                ast::TypeQualifierSpecData::Precision(_) => {
                    facts.precision.get_or_insert(node_span(spec));
                }
                ast::TypeQualifierSpecData::Storage(storage)
                    if matches!(storage.content, ast::StorageQualifierData::InOut) =>
                {
                    facts.inout = true;
                }
                _ => {}
            }
        }
        self.placement.qualified.push(facts);
    }

    fn prototype(&mut self, prototype: &ast::FunctionPrototype) {
        if let Some(qualifier) = &prototype.ty.qualifier {
            // A subroutine function may carry `layout(index = N)`
            // (ARB_explicit_uniform_location §4.4.3).
            let subroutine = qualifier.qualifiers.iter().any(|spec| {
                matches!(&spec.content, ast::TypeQualifierSpecData::Storage(storage)
                    if matches!(storage.content, ast::StorageQualifierData::Subroutine(_)))
            });
            for spec in &qualifier.qualifiers {
                // Precision, and the qualifiers that name a function rather than
                // qualify its value: `subroutine(...)`, and `precise` (gpu_shader5).
                let allowed = match &spec.content {
                    ast::TypeQualifierSpecData::Precision(_)
                    | ast::TypeQualifierSpecData::Precise => true,
                    ast::TypeQualifierSpecData::Layout(_) => subroutine,
                    ast::TypeQualifierSpecData::Storage(storage) => {
                        matches!(storage.content, ast::StorageQualifierData::Subroutine(_))
                    }
                    _ => false,
                };
                if !allowed {
                    self.placement.return_qualifiers.push(node_span(spec));
                }
            }
        }
        let alone = prototype.parameters.len() == 1;
        for parameter in &prototype.parameters {
            let qualifier = match &parameter.content {
                ast::FunctionParameterDeclarationData::Named(q, _)
                | ast::FunctionParameterDeclarationData::Unnamed(q, _) => q.as_ref(),
            };
            if let Some(qualifier) = qualifier {
                for spec in &qualifier.qualifiers {
                    use ast::StorageQualifierData as S;
                    let allowed = match &spec.content {
                        ast::TypeQualifierSpecData::Storage(storage) => matches!(
                            storage.content,
                            S::In
                                | S::Out
                                | S::InOut
                                | S::Const
                                | S::Coherent
                                | S::Volatile
                                | S::Restrict
                                | S::ReadOnly
                                | S::WriteOnly
                        ),
                        ast::TypeQualifierSpecData::Precision(_)
                        | ast::TypeQualifierSpecData::Precise => true,
                        _ => false,
                    };
                    if !allowed {
                        self.placement.parameter_qualifiers.push(node_span(spec));
                    }
                }
                let constant = qualifier.qualifiers.iter().find(|q| {
                    matches!(&q.content, ast::TypeQualifierSpecData::Storage(s) if matches!(s.content, ast::StorageQualifierData::Const))
                });
                let written = qualifier.qualifiers.iter().any(|q| {
                    matches!(&q.content, ast::TypeQualifierSpecData::Storage(s)
                        if matches!(s.content, ast::StorageQualifierData::Out | ast::StorageQualifierData::InOut))
                });
                if let (Some(constant), true) = (constant, written) {
                    self.placement
                        .const_written_parameters
                        .push(node_span(constant));
                }
                // `const in` is a parameter's pair: `const` is read-only-ness,
                // `in` the direction; anything else repeats a kind.
                let direction = |q: &&ast::TypeQualifierSpec| {
                    matches!(&q.content, ast::TypeQualifierSpecData::Storage(s)
                        if matches!(s.content, ast::StorageQualifierData::In | ast::StorageQualifierData::Out | ast::StorageQualifierData::InOut))
                };
                let directions: Vec<_> = qualifier.qualifiers.iter().filter(direction).collect();
                let others = qualifier.qualifiers.iter().filter(|q| !direction(q));
                if let Some(second) = directions.get(1) {
                    self.placement
                        .repeated_parameter_qualifiers
                        .push((node_span(*second), QualifierKind::Storage));
                } else if let Some(repeated) = repeated_kind(others) {
                    self.placement.repeated_parameter_qualifiers.push(repeated);
                }
            }
            let parameter_type = match &parameter.content {
                ast::FunctionParameterDeclarationData::Named(_, declarator) => &declarator.ty,
                ast::FunctionParameterDeclarationData::Unnamed(_, ty) => ty,
            };
            self.memory_facts(qualifier, parameter_type, true, true);
            let (ty, named) = match &parameter.content {
                ast::FunctionParameterDeclarationData::Named(_, declarator) => {
                    (&declarator.ty, true)
                }
                ast::FunctionParameterDeclarationData::Unnamed(_, ty) => (ty, false),
            };
            if matches!(ty.ty.content, ast::TypeSpecifierNonArrayData::Void)
                && (!alone || named || ty.array_specifier.is_some())
            {
                self.placement.void_parameters.push(node_span(parameter));
            }
        }
    }
}

fn dimensions(array: Option<&ast::ArraySpecifier>) -> usize {
    array.map_or(0, |a| a.dimensions.len())
}

impl Finder<'_> {
    /// A declarator of a type with `type_dimensions` array dimensions: an
    /// array of arrays when the two together have more than one. A type with
    /// several dimensions is reported once, as a type.
    fn declarator(
        &mut self,
        type_dimensions: usize,
        identifier: &ast::Identifier,
        array: Option<&ast::ArraySpecifier>,
    ) {
        if type_dimensions <= 1 && type_dimensions + dimensions(array) > 1 {
            self.placement.arrays_of_arrays.push(node_span(identifier));
        }
    }
}

impl Visitor for Finder<'_> {
    fn visit_type_qualifier(&mut self, qualifier: &ast::TypeQualifier) -> Visit {
        let mut layouts = qualifier
            .qualifiers
            .iter()
            .filter(|q| matches!(q.content, ast::TypeQualifierSpecData::Layout(_)));
        if let (Some(_), Some(second)) = (layouts.next(), layouts.next()) {
            self.placement.repeated_layouts.push(node_span(second));
        }
        Visit::Children
    }

    /// A type with several dimensions, wherever it stands (declarations,
    /// parameters, members, return types, constructors in expressions).
    fn visit_type_specifier(&mut self, ty: &ast::TypeSpecifier) -> Visit {
        if dimensions(ty.array_specifier.as_ref()) > 1 {
            self.placement.arrays_of_arrays.push(node_span(ty));
        }
        Visit::Children
    }

    fn visit_init_declarator_list(&mut self, list: &ast::InitDeclaratorList) -> Visit {
        let type_dimensions = dimensions(list.head.ty.ty.array_specifier.as_ref());
        if let Some(name) = &list.head.name {
            self.declarator(type_dimensions, name, list.head.array_specifier.as_ref());
        }
        for rest in &list.tail {
            self.declarator(
                type_dimensions,
                &rest.ident.ident,
                rest.ident.array_spec.as_ref(),
            );
        }
        Visit::Children
    }

    fn visit_struct_field_specifier(&mut self, field: &ast::StructFieldSpecifier) -> Visit {
        let type_dimensions = dimensions(field.ty.array_specifier.as_ref());
        for identifier in &field.identifiers {
            self.declarator(
                type_dimensions,
                &identifier.ident,
                identifier.array_spec.as_ref(),
            );
        }
        Visit::Children
    }

    fn visit_function_parameter_declarator(
        &mut self,
        declarator: &ast::FunctionParameterDeclarator,
    ) -> Visit {
        let type_dimensions = dimensions(declarator.ty.array_specifier.as_ref());
        self.declarator(
            type_dimensions,
            &declarator.ident.ident,
            declarator.ident.array_spec.as_ref(),
        );
        Visit::Children
    }

    fn visit_struct_specifier(&mut self, specifier: &ast::StructSpecifier) -> Visit {
        self.members(&specifier.fields, false);
        // An image member (bindless texture puts images in structures) is an
        // image variable of every value of the structure: the format rules
        // apply to it. Its memory qualifiers are judged with the member's
        // other qualifiers.
        for field in &specifier.fields {
            let mut ty = super::types::from_specifier(&field.ty);
            while let super::types::Ty::Array(element, _) = ty {
                ty = *element;
            }
            let image = matches!(&ty, super::types::Ty::Opaque(name) if ImageComponent::of_type(name).is_some());
            if image || super::memory::format_of(field.qualifier.as_ref()).is_some() {
                self.memory_facts(field.qualifier.as_ref(), &field.ty, false, true);
            }
        }
        for field in &specifier.fields {
            let Some(qualifier) = &field.qualifier else {
                continue;
            };
            for spec in &qualifier.qualifiers {
                use ast::StorageQualifierData as S;
                let image_qualifier = match &spec.content {
                    ast::TypeQualifierSpecData::Precision(_) => continue,
                    ast::TypeQualifierSpecData::Layout(_) => true,
                    ast::TypeQualifierSpecData::Storage(storage) => matches!(
                        storage.content,
                        S::Coherent | S::Volatile | S::Restrict | S::ReadOnly | S::WriteOnly
                    ),
                    _ => false,
                };
                self.placement
                    .struct_member_qualifiers
                    .push((node_span(spec), image_qualifier));
            }
        }
        Visit::Children
    }

    fn visit_block(&mut self, block: &ast::Block) -> Visit {
        if let Some(identifier) = &block.identifier {
            self.declarator(0, &identifier.ident, identifier.array_spec.as_ref());
        }
        self.members(&block.fields, true);
        let block_storage = storage_of(&block.qualifier).map(|(_, s)| s);
        let buffer = block_storage == Some(Storage::Buffer);
        if !buffer {
            for spec in &block.qualifier.qualifiers {
                if let Some(q) = MemoryQualifier::of_spec(spec) {
                    self.placement.misplaced_memory.push((node_span(spec), q));
                }
            }
        }
        for field in &block.fields {
            self.memory_facts(field.qualifier.as_ref(), &field.ty, false, buffer);
        }
        for field in &block.fields {
            let Some(qualifier) = &field.qualifier else {
                continue;
            };
            for spec in &qualifier.qualifiers {
                use ast::StorageQualifierData as S;
                let what = match &spec.content {
                    ast::TypeQualifierSpecData::Interpolation(_) => MemberQualifier::Interpolation,
                    ast::TypeQualifierSpecData::Storage(storage) => match storage.content {
                        S::Centroid | S::Sample | S::Patch => MemberQualifier::Auxiliary,
                        _ => match Storage::of_spec(spec) {
                            Some(kind) => MemberQualifier::Storage(kind),
                            None => continue,
                        },
                    },
                    _ => continue,
                };
                self.placement
                    .block_member_qualifiers
                    .push((node_span(spec), block_storage, what));
            }
        }
        Visit::Children
    }

    fn visit_function_prototype(&mut self, prototype: &ast::FunctionPrototype) -> Visit {
        self.prototype(prototype);
        Visit::Children
    }

    fn visit_function_definition(&mut self, definition: &ast::FunctionDefinition) -> Visit {
        self.placement.bodies.push(node_span(&definition.statement));
        definition.prototype.visit(self);
        self.depth += 1;
        definition.statement.visit(self);
        self.depth -= 1;
        Visit::Parent
    }

    fn visit_declaration(&mut self, declaration: &ast::Declaration) -> Visit {
        let qualifier = match &declaration.content {
            ast::DeclarationData::FunctionPrototype(prototype) => {
                if self.depth > 0 {
                    self.placement
                        .local_prototypes
                        .push(node_span(&prototype.name));
                }
                return Visit::Children;
            }
            ast::DeclarationData::Invariant(_) => {
                if self.depth > 0 && !self.precise.contains(&NodeId::of(declaration)) {
                    self.placement.local_invariants.push(node_span(declaration));
                }
                return Visit::Children;
            }
            ast::DeclarationData::InitDeclaratorList(list) => {
                if matches!(
                    list.head.ty.ty.ty.content,
                    ast::TypeSpecifierNonArrayData::Void
                ) && list.head.name.is_some()
                {
                    self.placement
                        .void_variables
                        .push(node_span(&list.head.ty.ty));
                }
                if let Some(qualifier) = &list.head.ty.qualifier {
                    self.qualified(qualifier, &list.head.ty.ty);
                    let storage = storage_of(qualifier).map(|(_, s)| s);
                    if storage == Some(Storage::Const) {
                        let head = list
                            .head
                            .name
                            .as_ref()
                            .filter(|_| list.head.initializer.is_none());
                        let tail = list
                            .tail
                            .iter()
                            .filter(|t| t.initializer.is_none())
                            .map(|t| &t.ident.ident);
                        for name in head.into_iter().chain(tail) {
                            self.placement.uninitialized_consts.push(node_span(name));
                        }
                    }
                    if let (Some(storage), 0) = (storage, self.depth) {
                        let initializers = list
                            .head
                            .initializer
                            .iter()
                            .chain(list.tail.iter().filter_map(|t| t.initializer.as_ref()));
                        for initializer in initializers {
                            let null = matches!(&initializer.content, ast::InitializerData::List(items) if items.is_empty());
                            self.placement.initialized_storage.push((
                                node_span(initializer),
                                storage,
                                null,
                            ));
                        }
                    }
                }
                list.head.ty.qualifier.as_ref()
            }
            ast::DeclarationData::Block(block) => Some(&block.qualifier),
            ast::DeclarationData::TypeOnly(qualifier) => Some(qualifier),
            ast::DeclarationData::Precision(_, ty) => {
                use super::types::Ty;
                let allowed = matches!(
                    super::types::from_specifier(ty),
                    Ty::Scalar(super::types::Base::Int | super::types::Base::Float)
                        | Ty::Opaque(_)
                        | Ty::Unknown
                );
                if !allowed {
                    self.placement.precision_types.push(node_span(ty));
                }
                None
            }
        };
        if let Some((span, storage)) = qualifier.and_then(invariant_of) {
            if self.depth > 0 {
                self.placement.local_invariants.push(span);
            } else {
                self.placement.invariant_globals.push((span, storage));
            }
        }
        Visit::Children
    }
}
