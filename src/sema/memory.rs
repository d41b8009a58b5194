//! Memory qualifiers (GLSL 4.60 §4.10) and image formats (§4.4.8) as data:
//! which qualifiers a declaration carries, and what component type an image
//! type has. The resolver records them per symbol; placement and the typer
//! read them.

use crate::syntax::ast;

/// One memory qualifier.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum MemoryQualifier {
    Coherent,
    Volatile,
    Restrict,
    ReadOnly,
    WriteOnly,
}

impl MemoryQualifier {
    pub const ALL: [MemoryQualifier; 5] = [
        MemoryQualifier::Coherent,
        MemoryQualifier::Volatile,
        MemoryQualifier::Restrict,
        MemoryQualifier::ReadOnly,
        MemoryQualifier::WriteOnly,
    ];

    pub fn keyword(self) -> &'static str {
        match self {
            MemoryQualifier::Coherent => "coherent",
            MemoryQualifier::Volatile => "volatile",
            MemoryQualifier::Restrict => "restrict",
            MemoryQualifier::ReadOnly => "readonly",
            MemoryQualifier::WriteOnly => "writeonly",
        }
    }

    fn bit(self) -> u8 {
        1 << self as u8
    }

    /// The memory qualifier a qualifier spec is, if it is one.
    pub fn of_spec(spec: &ast::TypeQualifierSpec) -> Option<MemoryQualifier> {
        use ast::StorageQualifierData as S;
        let ast::TypeQualifierSpecData::Storage(storage) = &spec.content else {
            return None;
        };
        Some(match storage.content {
            S::Coherent => MemoryQualifier::Coherent,
            S::Volatile => MemoryQualifier::Volatile,
            S::Restrict => MemoryQualifier::Restrict,
            S::ReadOnly => MemoryQualifier::ReadOnly,
            S::WriteOnly => MemoryQualifier::WriteOnly,
            _ => return None,
        })
    }
}

/// The set of memory qualifiers of a declaration.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Hash)]
pub struct Memory(u8);

impl Memory {
    pub fn of(qualifier: Option<&ast::TypeQualifier>) -> Memory {
        let mut memory = Memory::default();
        for spec in qualifier.into_iter().flat_map(|q| q.qualifiers.iter()) {
            if let Some(q) = MemoryQualifier::of_spec(spec) {
                memory.0 |= q.bit();
            }
        }
        memory
    }

    pub fn has(self, qualifier: MemoryQualifier) -> bool {
        self.0 & qualifier.bit() != 0
    }

    pub fn union(self, other: Memory) -> Memory {
        Memory(self.0 | other.0)
    }

    pub fn is_empty(self) -> bool {
        self.0 == 0
    }

    /// The qualifiers in the set, in the order of [`MemoryQualifier::ALL`].
    pub fn iter(self) -> impl Iterator<Item = MemoryQualifier> {
        MemoryQualifier::ALL
            .into_iter()
            .filter(move |q| self.has(*q))
    }
}

/// The component type of an image type, which its format must match.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ImageComponent {
    Float,
    Int,
    Uint,
}

impl ImageComponent {
    /// The component type of an image type by its keyword (`image2D`,
    /// `iimageBuffer`, `u64image2D`...); `None` for every other type.
    pub fn of_type(name: &str) -> Option<ImageComponent> {
        let prefixes = [
            ("i64image", ImageComponent::Int),
            ("u64image", ImageComponent::Uint),
            ("iimage", ImageComponent::Int),
            ("uimage", ImageComponent::Uint),
            ("image", ImageComponent::Float),
        ];
        prefixes
            .into_iter()
            .find(|(prefix, _)| name.starts_with(prefix))
            .map(|(_, component)| component)
    }

    /// The word `rules/layout.toml` spells it with.
    pub fn word(self) -> &'static str {
        match self {
            ImageComponent::Float => "float",
            ImageComponent::Int => "int",
            ImageComponent::Uint => "uint",
        }
    }

    /// The image keyword prefix.
    pub fn prefix(self) -> &'static str {
        match self {
            ImageComponent::Float => "image",
            ImageComponent::Int => "iimage",
            ImageComponent::Uint => "uimage",
        }
    }
}

/// The image format layout qualifier of a declaration (`layout(rgba8)`), with
/// the identifier node, if it has one.
pub fn format_of(qualifier: Option<&ast::TypeQualifier>) -> Option<&ast::LayoutQualifierSpec> {
    qualifier?
        .qualifiers
        .iter()
        .filter_map(|spec| match &spec.content {
            ast::TypeQualifierSpecData::Layout(layout) => Some(layout),
            _ => None,
        })
        .flat_map(|layout| layout.ids.iter())
        .find(|id| match &id.content {
            ast::LayoutQualifierSpecData::Identifier(name, None) => {
                super::builtins::builtins().image_format(&name.0).is_some()
            }
            _ => false,
        })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn image_components_follow_the_keyword() {
        assert_eq!(
            ImageComponent::of_type("image2D"),
            Some(ImageComponent::Float)
        );
        assert_eq!(
            ImageComponent::of_type("iimageBuffer"),
            Some(ImageComponent::Int)
        );
        assert_eq!(
            ImageComponent::of_type("uimage2DMSArray"),
            Some(ImageComponent::Uint)
        );
        assert_eq!(
            ImageComponent::of_type("i64image2D"),
            Some(ImageComponent::Int)
        );
        assert_eq!(ImageComponent::of_type("sampler2D"), None);
        assert_eq!(ImageComponent::of_type("isampler2D"), None);
        assert_eq!(ImageComponent::of_type("uint"), None);
    }
}
