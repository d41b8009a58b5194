//! The declared interface of one shader, as typed facts for the program rules:
//! for each global variable (by symbol index) its precision (written, or the
//! default precision in effect where it is declared), interpolation,
//! auxiliary storage, invariance, `location`, `binding`, matrix layout and
//! folded initializer; every interface block with its members; the members of
//! every struct with their precisions; the builtins a shader declares
//! `invariant`. One walk over the global declarations, in order (default
//! precisions change as `precision` statements are met).

use std::collections::{BTreeMap, HashMap};

use crate::sema::consteval::{eval, layout_integer, NoNames, Value};
use crate::sema::resolve::{node_span, Resolution};
use crate::sema::tables::tables;
use crate::sema::types::{from_specifier, with_array, Base, Ty};
use crate::syntax::keywords::Renames;
use crate::syntax::{ast, Span, Stage};

#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Precision {
    Low,
    Medium,
    High,
}

impl Precision {
    pub fn keyword(self) -> &'static str {
        match self {
            Precision::Low => "lowp",
            Precision::Medium => "mediump",
            Precision::High => "highp",
        }
    }

    fn parse(word: &str) -> Option<Precision> {
        match word {
            "lowp" => Some(Precision::Low),
            "mediump" => Some(Precision::Medium),
            "highp" => Some(Precision::High),
            _ => None,
        }
    }

    fn of(qualifier: &ast::PrecisionQualifierData) -> Precision {
        match qualifier {
            ast::PrecisionQualifierData::Low => Precision::Low,
            ast::PrecisionQualifierData::Medium => Precision::Medium,
            ast::PrecisionQualifierData::High => Precision::High,
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Interpolation {
    Smooth,
    Flat,
    NoPerspective,
}

impl Interpolation {
    pub fn keyword(self) -> &'static str {
        match self {
            Interpolation::Smooth => "smooth",
            Interpolation::Flat => "flat",
            Interpolation::NoPerspective => "noperspective",
        }
    }
}

/// `centroid` or `sample` (GLSL 4.60 §4.3 "auxiliary storage qualifiers").
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Auxiliary {
    Centroid,
    Sample,
}

impl Auxiliary {
    pub fn keyword(self) -> &'static str {
        match self {
            Auxiliary::Centroid => "centroid",
            Auxiliary::Sample => "sample",
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MatrixLayout {
    RowMajor,
    ColumnMajor,
}

impl MatrixLayout {
    pub fn keyword(self) -> &'static str {
        match self {
            MatrixLayout::RowMajor => "row_major",
            MatrixLayout::ColumnMajor => "column_major",
        }
    }
}

/// The memory layout of a uniform or buffer block (GLSL 4.60 §4.4.5).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Packing {
    Shared,
    Packed,
    Std140,
    Std430,
}

impl Packing {
    pub fn keyword(self) -> &'static str {
        match self {
            Packing::Shared => "shared",
            Packing::Packed => "packed",
            Packing::Std140 => "std140",
            Packing::Std430 => "std430",
        }
    }
}

/// The storage of an interface block.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BlockStorage {
    Uniform,
    Buffer,
    In,
    Out,
}

impl BlockStorage {
    pub fn keyword(self) -> &'static str {
        match self {
            BlockStorage::Uniform => "uniform",
            BlockStorage::Buffer => "buffer",
            BlockStorage::In => "in",
            BlockStorage::Out => "out",
        }
    }
}

/// The qualifiers of one declaration (a variable, a block or a member).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Qualifiers {
    /// The precision written, or in GLSL ES the default in effect.
    pub precision: Option<Precision>,
    /// The interpolation qualifier written (none means smooth).
    pub interpolation: Option<Interpolation>,
    pub auxiliary: Option<Auxiliary>,
    /// `invariant` written on the declaration or given by a later `invariant x;`.
    pub invariant: bool,
    pub location: Option<i64>,
    pub binding: Option<i64>,
    pub matrix: Option<MatrixLayout>,
    /// The block layout written (`std140`, `shared`...).
    pub packing: Option<Packing>,
}

/// A global variable outside any block.
#[derive(Debug, Clone)]
pub struct Global {
    pub qualifiers: Qualifiers,
    /// The initializer's scalar components, when every one folds.
    pub initializer: Option<Vec<Value>>,
}

#[derive(Debug, Clone)]
pub struct Member {
    pub name: String,
    pub ty: Ty,
    pub qualifiers: Qualifiers,
    pub span: Span,
}

#[derive(Debug, Clone)]
pub struct Block {
    pub name: String,
    pub storage: BlockStorage,
    /// The instance name, and whether it is an array (with its literal size).
    pub instance: Option<String>,
    pub array: Option<Option<u32>>,
    pub members: Vec<Member>,
    /// The block's own qualifiers (`binding`, `location`, matrix layout, interpolation).
    pub qualifiers: Qualifiers,
    /// The block name, in the shader's own spans.
    pub span: Span,
    /// The instance's symbol, or the first member's for a block without one.
    pub symbols: Vec<usize>,
}

#[derive(Debug, Clone, Default)]
pub struct Interface {
    /// Global variables outside blocks, by symbol index.
    pub globals: HashMap<usize, Global>,
    pub blocks: Vec<Block>,
    /// The members of each user struct, by struct name.
    pub structs: HashMap<String, Vec<Member>>,
    /// Builtin variables the shader declares `invariant` (`invariant
    /// gl_Position;`), with the identifier's span in the shader.
    pub invariant_builtins: BTreeMap<String, Span>,
}

impl Interface {
    /// The shader's interface block of this name and storage.
    pub fn block(&self, name: &str, storage: BlockStorage) -> Option<&Block> {
        self.blocks
            .iter()
            .find(|b| b.name == name && b.storage == storage)
    }
}

/// The precision class a type takes its default from: `float`, `int`, or
/// the opaque type's name (GLSL ES 3.20 §4.7.4); `None` for types without
/// precision (`bool`, structs, whose members have their own).
fn precision_class(ty: &Ty) -> Option<String> {
    match ty {
        Ty::Scalar(Base::Float) | Ty::Vector(Base::Float, _) | Ty::Matrix(..) => {
            Some("float".into())
        }
        Ty::Scalar(Base::Int | Base::UInt) | Ty::Vector(Base::Int | Base::UInt, _) => {
            Some("int".into())
        }
        Ty::Opaque(name) => Some(name.clone()),
        Ty::Array(element, _) => precision_class(element),
        _ => None,
    }
}

struct Walker<'a> {
    renames: &'a Renames,
    resolution: &'a Resolution,
    /// The `Invariant` declarations that are `precise x;`, which need not
    /// match between stages (GLSL 4.60 §4.9).
    precise: &'a crate::sema::ids::NodeSet,
    /// Default precisions in effect, by precision class (GLSL ES only).
    defaults: Option<HashMap<String, Precision>>,
    out: Interface,
}

/// Collects the interface facts of a shader.
pub fn interface(
    unit: &ast::TranslationUnit,
    renames: &Renames,
    resolution: &Resolution,
    precise: &crate::sema::ids::NodeSet,
    stage: Stage,
    es: bool,
) -> Interface {
    let defaults = es.then(|| {
        tables()
            .precision_defaults
            .iter()
            .filter(|d| d.stages.is_empty() || d.stages.iter().any(|s| s == stage.name()))
            .filter_map(|d| Precision::parse(&d.precision).map(|p| (d.ty.clone(), p)))
            .collect()
    });
    let mut walker = Walker {
        renames,
        resolution,
        precise,
        defaults,
        out: Interface::default(),
    };
    for external in &unit.0 {
        let ast::ExternalDeclarationData::Declaration(declaration) = &external.content else {
            continue;
        };
        walker.declaration(declaration);
    }
    walker.out
}

impl Walker<'_> {
    fn name(&self, identifier: &ast::Identifier) -> String {
        self.renames.original(&identifier.0).to_owned()
    }

    fn declaration(&mut self, declaration: &ast::Declaration) {
        match &declaration.content {
            ast::DeclarationData::Precision(precision, specifier) => {
                let class = precision_class(&from_specifier(specifier));
                if let (Some(defaults), Some(class)) = (&mut self.defaults, class) {
                    defaults.insert(class, Precision::of(&precision.content));
                }
            }
            ast::DeclarationData::Invariant(_)
                if self
                    .precise
                    .contains(&crate::sema::ids::NodeId::of(declaration)) => {}
            ast::DeclarationData::Invariant(identifier) => {
                // `invariant x;` names a global declared before it (GLSL ES 1.00
                // §4.6.1), which this walk, in declaration order, has already met.
                let name = self.name(identifier);
                let resolution = self.resolution;
                let global = self
                    .out
                    .globals
                    .iter_mut()
                    .find(|(index, _)| resolution.symbols[**index].name == name);
                match global {
                    Some((_, global)) => global.qualifiers.invariant = true,
                    None if name.starts_with("gl_") => {
                        self.out
                            .invariant_builtins
                            .insert(name, node_span(identifier));
                    }
                    None => {}
                }
            }
            ast::DeclarationData::InitDeclaratorList(list) => self.variables(list),
            ast::DeclarationData::Block(block) => self.block(block),
            _ => {}
        }
    }

    /// The qualifiers written, with the default precision of `ty` where none is.
    fn qualifiers(&self, qualifier: Option<&ast::TypeQualifier>, ty: &Ty) -> Qualifiers {
        let mut found = Qualifiers::default();
        if let Some(qualifier) = qualifier {
            for spec in &qualifier.qualifiers {
                match &spec.content {
                    ast::TypeQualifierSpecData::Precision(p) => {
                        found.precision = Some(Precision::of(&p.content))
                    }
                    ast::TypeQualifierSpecData::Interpolation(i) => {
                        found.interpolation = Some(match i.content {
                            ast::InterpolationQualifierData::Smooth => Interpolation::Smooth,
                            ast::InterpolationQualifierData::Flat => Interpolation::Flat,
                            ast::InterpolationQualifierData::NoPerspective => {
                                Interpolation::NoPerspective
                            }
                        })
                    }
                    ast::TypeQualifierSpecData::Storage(s) => match s.content {
                        ast::StorageQualifierData::Centroid => {
                            found.auxiliary = Some(Auxiliary::Centroid)
                        }
                        ast::StorageQualifierData::Sample => {
                            found.auxiliary = Some(Auxiliary::Sample)
                        }
                        _ => {}
                    },
                    ast::TypeQualifierSpecData::Invariant => found.invariant = true,
                    ast::TypeQualifierSpecData::Layout(layout) => {
                        for id in &layout.ids {
                            match &id.content {
                                ast::LayoutQualifierSpecData::Identifier(name, None) => {
                                    match name.0.as_str() {
                                        "row_major" => found.matrix = Some(MatrixLayout::RowMajor),
                                        "column_major" => {
                                            found.matrix = Some(MatrixLayout::ColumnMajor)
                                        }
                                        "packed" => found.packing = Some(Packing::Packed),
                                        "std140" => found.packing = Some(Packing::Std140),
                                        "std430" => found.packing = Some(Packing::Std430),
                                        _ => {}
                                    }
                                }
                                ast::LayoutQualifierSpecData::Shared => {
                                    found.packing = Some(Packing::Shared)
                                }
                                _ => {}
                            }
                        }
                    }
                    _ => {}
                }
            }
            found.location = layout_integer(qualifier, "location").flatten();
            found.binding = layout_integer(qualifier, "binding").flatten();
        }
        if found.precision.is_none() {
            found.precision = self.default_precision(ty);
        }
        found
    }

    fn default_precision(&self, ty: &Ty) -> Option<Precision> {
        let defaults = self.defaults.as_ref()?;
        defaults.get(&precision_class(ty)?).copied()
    }

    fn variables(&mut self, list: &ast::InitDeclaratorList) {
        let head = &list.head;
        let base = from_specifier(&head.ty.ty);
        if let ast::TypeSpecifierNonArrayData::Struct(definition) = &head.ty.ty.ty.content {
            self.structure(definition);
        }
        let qualifier = head.ty.qualifier.as_ref();
        let declared = std::iter::once((head.name.as_ref(), head.initializer.as_ref())).chain(
            list.tail
                .iter()
                .map(|t| (Some(&t.ident.ident), t.initializer.as_ref())),
        );
        for (name, initializer) in declared {
            let Some(name) = name else {
                continue;
            };
            let Some(symbol) = self.resolution.symbol_declared(name) else {
                continue;
            };
            let qualifiers = self.qualifiers(qualifier, &base);
            let initializer = initializer.and_then(folded_initializer);
            self.out.globals.insert(
                symbol,
                Global {
                    qualifiers,
                    initializer,
                },
            );
        }
    }

    fn members(&mut self, fields: &[ast::StructFieldSpecifier]) -> Vec<Member> {
        let mut members = Vec::new();
        for field in fields {
            if let ast::TypeSpecifierNonArrayData::Struct(definition) = &field.ty.ty.content {
                self.structure(definition);
            }
            let base = from_specifier(&field.ty);
            let qualifiers = self.qualifiers(field.qualifier.as_ref(), &base);
            for identifier in &field.identifiers {
                let ty = match &identifier.array_spec {
                    Some(array) => with_array(base.clone(), array),
                    None => base.clone(),
                };
                members.push(Member {
                    name: self.name(&identifier.ident),
                    ty,
                    qualifiers: qualifiers.clone(),
                    span: node_span(&identifier.ident),
                });
            }
        }
        members
    }

    fn structure(&mut self, definition: &ast::StructSpecifier) {
        let Some(name) = &definition.name else {
            return;
        };
        let name = self.renames.original(&name.0).to_owned();
        let members = self.members(&definition.fields);
        self.out.structs.entry(name).or_insert(members);
    }

    fn block(&mut self, block: &ast::Block) {
        let storage = block
            .qualifier
            .qualifiers
            .iter()
            .find_map(|q| match &q.content {
                ast::TypeQualifierSpecData::Storage(s) => match s.content {
                    ast::StorageQualifierData::Uniform => Some(BlockStorage::Uniform),
                    ast::StorageQualifierData::Buffer => Some(BlockStorage::Buffer),
                    ast::StorageQualifierData::In => Some(BlockStorage::In),
                    ast::StorageQualifierData::Out => Some(BlockStorage::Out),
                    _ => None,
                },
                _ => None,
            });
        let Some(storage) = storage else {
            return;
        };
        let qualifiers = self.qualifiers(Some(&block.qualifier), &Ty::Unknown);
        let mut members = self.members(&block.fields);
        // Members take the block's matrix layout and interpolation unless they give their own.
        for member in &mut members {
            member.qualifiers.matrix = member.qualifiers.matrix.or(qualifiers.matrix);
            member.qualifiers.interpolation =
                member.qualifiers.interpolation.or(qualifiers.interpolation);
        }
        let (instance, array) = match &block.identifier {
            Some(identifier) => (
                Some(self.name(&identifier.ident)),
                identifier.array_spec.as_ref().map(|array| {
                    match with_array(Ty::Scalar(Base::Float), array) {
                        Ty::Array(_, size) => size,
                        _ => None,
                    }
                }),
            ),
            None => (None, None),
        };
        let symbols = match &block.identifier {
            Some(identifier) => self
                .resolution
                .symbol_declared(&identifier.ident)
                .into_iter()
                .collect(),
            None => block
                .fields
                .iter()
                .flat_map(|f| &f.identifiers)
                .filter_map(|i| self.resolution.symbol_declared(&i.ident))
                .collect(),
        };
        self.out.blocks.push(Block {
            name: self.name(&block.name),
            storage,
            instance,
            array,
            members,
            qualifiers,
            span: node_span(&block.name),
            symbols,
        });
    }
}

/// The scalar components of a constant initializer (literals, folded scalar
/// expressions, constructors of them), or `None` when one does not fold.
fn folded_initializer(initializer: &ast::Initializer) -> Option<Vec<Value>> {
    let mut values = Vec::new();
    let mut pending = vec![initializer];
    let mut exprs = Vec::new();
    while let Some(next) = pending.pop() {
        match &next.content {
            ast::InitializerData::Simple(expr) => exprs.push(&**expr),
            ast::InitializerData::List(items) => pending.extend(items.iter().rev()),
        }
    }
    exprs.reverse();
    while let Some(expr) = exprs.pop() {
        if let Some(value) = eval(expr, &NoNames).value() {
            values.push(value);
            continue;
        }
        match &expr.content {
            ast::ExprData::FunCall(function, arguments)
                if matches!(function.content, ast::FunIdentifierData::TypeSpecifier(_)) =>
            {
                exprs.extend(arguments.iter().rev());
            }
            _ => return None,
        }
        if values.len() > 4096 {
            return None;
        }
    }
    Some(values)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn facts(text: &str, stage: Stage, es: bool) -> (Resolution, Interface) {
        let input = crate::lint::Input {
            bytes: text.as_bytes().to_vec(),
            directory: std::path::PathBuf::from("."),
            path: std::path::PathBuf::from(format!("test.{}", stage.extension())),
            stage: None,
        };
        let settings = crate::lint::Settings::default();
        let (parsed, _) = crate::lint::engine::analysis(&input, &settings).expect("parses");
        let unit = parsed.unit.expect("parses");
        let resolution = crate::sema::resolve::resolve(&unit, &parsed.renames);
        let precise =
            crate::sema::qualifiers::precise_redeclarations(&unit, &parsed.precise_redeclarations);
        let facts = interface(&unit, &parsed.renames, &resolution, &precise, stage, es);
        (resolution, facts)
    }

    fn global<'a>(r: &Resolution, i: &'a Interface, name: &str) -> &'a Global {
        let index = r.symbols.iter().position(|s| s.name == name).unwrap();
        &i.globals[&index]
    }

    #[test]
    fn default_precisions_follow_the_stage_and_precision_statements() {
        let text = "#version 100\nuniform float a;\nprecision mediump float;\nuniform float b;\nuniform int n;\n";
        let (r, v) = facts(text, Stage::Vertex, true);
        assert_eq!(
            global(&r, &v, "a").qualifiers.precision,
            Some(Precision::High)
        );
        assert_eq!(
            global(&r, &v, "b").qualifiers.precision,
            Some(Precision::Medium)
        );
        assert_eq!(
            global(&r, &v, "n").qualifiers.precision,
            Some(Precision::High)
        );
        let (r, f) = facts(text, Stage::Fragment, true);
        assert_eq!(global(&r, &f, "a").qualifiers.precision, None);
        assert_eq!(
            global(&r, &f, "n").qualifiers.precision,
            Some(Precision::Medium)
        );
        let (r, d) = facts(text, Stage::Fragment, false);
        assert_eq!(global(&r, &d, "n").qualifiers.precision, None);
    }

    #[test]
    fn invariance_interpolation_and_initializers() {
        let text = "#version 130\nflat out vec4 a;\nout vec4 b;\ninvariant b;\ninvariant gl_Position;\nuniform vec2 u = vec2(1.0, 2.0);\nuniform float w = sin(1.0);\n";
        let (r, i) = facts(text, Stage::Vertex, false);
        let a = global(&r, &i, "a");
        assert_eq!(a.qualifiers.interpolation, Some(Interpolation::Flat));
        assert!(!a.qualifiers.invariant);
        assert!(global(&r, &i, "b").qualifiers.invariant);
        assert!(i.invariant_builtins.contains_key("gl_Position"));
        assert_eq!(
            global(&r, &i, "u").initializer,
            Some(vec![Value::Float(1.0), Value::Float(2.0)])
        );
        assert_eq!(global(&r, &i, "w").initializer, None);
    }

    #[test]
    fn blocks_and_structs() {
        let text = "#version 300 es\nstruct S { mediump float x; float y; };\nlayout(row_major) uniform U { mat4 m; layout(column_major) mat4 n; } u[2];\n";
        let (_, i) = facts(text, Stage::Vertex, true);
        let s = &i.structs["S"];
        assert_eq!(s[0].qualifiers.precision, Some(Precision::Medium));
        assert_eq!(s[1].qualifiers.precision, Some(Precision::High));
        let block = i.block("U", BlockStorage::Uniform).unwrap();
        assert_eq!(block.instance.as_deref(), Some("u"));
        assert_eq!(block.array, Some(Some(2)));
        assert_eq!(
            block.members[0].qualifiers.matrix,
            Some(MatrixLayout::RowMajor)
        );
        assert_eq!(
            block.members[1].qualifiers.matrix,
            Some(MatrixLayout::ColumnMajor)
        );
    }
}
