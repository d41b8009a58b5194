//! Qualifiers as the semantic model records them: enums, never keywords as
//! strings. The words are for messages (`keyword`) and for matching the
//! tables under `rules/`, whose rows name qualifiers as the language spells
//! them.

use crate::syntax::ast;

/// A variable's storage qualifier (GLSL 4.60 §4.3), parameter directions
/// included.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Storage {
    Const,
    In,
    Out,
    InOut,
    Uniform,
    Buffer,
    Shared,
    Attribute,
    Varying,
}

impl Storage {
    /// The first storage qualifier of a qualifier list, if any.
    pub fn of(qualifier: Option<&ast::TypeQualifier>) -> Option<Storage> {
        qualifier?.qualifiers.iter().find_map(Storage::of_spec)
    }

    /// The storage a single qualifier gives; `None` for `centroid`, `patch`,
    /// `sample`, memory qualifiers and every other kind of qualifier.
    pub fn of_spec(spec: &ast::TypeQualifierSpec) -> Option<Storage> {
        use ast::StorageQualifierData as S;
        let ast::TypeQualifierSpecData::Storage(storage) = &spec.content else {
            return None;
        };
        Some(match storage.content {
            S::Const => Storage::Const,
            S::In => Storage::In,
            S::Out => Storage::Out,
            S::InOut => Storage::InOut,
            S::Uniform => Storage::Uniform,
            S::Buffer => Storage::Buffer,
            S::Shared => Storage::Shared,
            S::Attribute => Storage::Attribute,
            S::Varying => Storage::Varying,
            _ => return None,
        })
    }

    /// "a `uniform` variable", "an `out` variable".
    pub fn variable_phrase(self) -> String {
        let keyword = self.keyword();
        let article = if matches!(keyword, "attribute" | "in" | "inout" | "out") {
            "an"
        } else {
            "a"
        };
        format!("{article} `{keyword}` variable")
    }

    /// The keyword, as written in source and in the tables.
    pub fn keyword(self) -> &'static str {
        match self {
            Storage::Const => "const",
            Storage::In => "in",
            Storage::Out => "out",
            Storage::InOut => "inout",
            Storage::Uniform => "uniform",
            Storage::Buffer => "buffer",
            Storage::Shared => "shared",
            Storage::Attribute => "attribute",
            Storage::Varying => "varying",
        }
    }

    /// Whether it brings values into the stage (`in`, `attribute`, and
    /// `varying` in a fragment shader).
    pub fn is_input(self, fragment: bool) -> bool {
        matches!(self, Storage::In | Storage::Attribute) || (fragment && self == Storage::Varying)
    }

    /// Whether it sends values out of the stage (`out`, and `varying`
    /// outside a fragment shader).
    pub fn is_output(self, fragment: bool) -> bool {
        self == Storage::Out || (!fragment && self == Storage::Varying)
    }

    /// Whether a variable of this storage in `stage` is an array with one
    /// element per vertex (its outer dimension is the input primitive's or
    /// the output patch's vertex count, not part of its type as matched or
    /// counted): tessellation control inputs and outputs, tessellation
    /// evaluation and geometry inputs, none of them `patch` (GLSL 4.60 §4.3.4
    /// and §4.3.6).
    pub fn is_per_vertex(self, stage: crate::syntax::Stage, patch: bool) -> bool {
        per_vertex_interface(stage, self.is_input(false), self.is_output(false), patch)
    }
}

/// Whether an input (or output) of `stage` is an array with one element per
/// vertex: see [`Storage::is_per_vertex`]. For declarations read before
/// their storage is one word (`varying in` of GL_EXT_geometry_shader4).
pub fn per_vertex_interface(
    stage: crate::syntax::Stage,
    input: bool,
    output: bool,
    patch: bool,
) -> bool {
    use crate::syntax::Stage;
    !patch
        && match stage {
            Stage::TessControl => input || output,
            Stage::TessEvaluation | Stage::Geometry => input,
            _ => false,
        }
}

/// Why a variable cannot be written: the qualifier that makes it read-only.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ReadOnly {
    Const,
    Uniform,
    /// `in` (a stage input).
    In,
    Attribute,
    /// The memory qualifier `readonly`.
    ReadOnlyMemory,
}

impl ReadOnly {
    /// The keyword, as written in source.
    pub fn keyword(self) -> &'static str {
        match self {
            ReadOnly::Const => "const",
            ReadOnly::Uniform => "uniform",
            ReadOnly::In => "in",
            ReadOnly::Attribute => "attribute",
            ReadOnly::ReadOnlyMemory => "readonly",
        }
    }
}

/// An interpolation qualifier (GLSL 4.60 §4.5).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Interpolation {
    Smooth,
    Flat,
    NoPerspective,
}

impl Interpolation {
    /// The interpolation qualifier of a qualifier list, if any.
    pub fn of(qualifier: Option<&ast::TypeQualifier>) -> Option<Interpolation> {
        qualifier?
            .qualifiers
            .iter()
            .find_map(|spec| match &spec.content {
                ast::TypeQualifierSpecData::Interpolation(interpolation) => {
                    Some(match interpolation.content {
                        ast::InterpolationQualifierData::Smooth => Interpolation::Smooth,
                        ast::InterpolationQualifierData::Flat => Interpolation::Flat,
                        ast::InterpolationQualifierData::NoPerspective => {
                            Interpolation::NoPerspective
                        }
                    })
                }
                _ => None,
            })
    }

    pub fn keyword(self) -> &'static str {
        match self {
            Interpolation::Smooth => "smooth",
            Interpolation::Flat => "flat",
            Interpolation::NoPerspective => "noperspective",
        }
    }
}

impl std::fmt::Display for Storage {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.keyword())
    }
}

/// The `Invariant` declarations of `unit` that are `precise x;` (GLSL 4.00
/// §4.7: `precise` applied to a built-in or previously declared variable),
/// from the parse's ordinals (`ParseOutput::precise_redeclarations`).
pub fn precise_redeclarations(
    unit: &ast::TranslationUnit,
    ordinals: &[u32],
) -> crate::sema::ids::NodeSet {
    use glsl_lang::visitor::{Host, Visit, Visitor};
    struct Count<'a> {
        ordinals: &'a [u32],
        seen: u32,
        found: crate::sema::ids::NodeSet,
    }
    impl Visitor for Count<'_> {
        fn visit_declaration(&mut self, declaration: &ast::Declaration) -> Visit {
            if let ast::DeclarationData::Invariant(_) = declaration.content {
                if self.ordinals.contains(&self.seen) {
                    self.found.insert(crate::sema::ids::NodeId::of(declaration));
                }
                self.seen += 1;
            }
            Visit::Children
        }
        fn visit_expr(&mut self, _: &ast::Expr) -> Visit {
            Visit::Parent
        }
    }
    let mut count = Count {
        ordinals,
        seen: 0,
        found: Default::default(),
    };
    if !ordinals.is_empty() {
        unit.visit(&mut count);
    }
    count.found
}
