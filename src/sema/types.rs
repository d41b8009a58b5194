//! A conservative type model for expressions: enough to tell, when every type
//! involved is known, that an assignment, an initializer, an operator or a
//! swizzle cannot be right. Anything glint cannot type exactly is `Unknown`,
//! and nothing is reported about it.

use std::fmt;

use crate::syntax::ast;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Base {
    Float,
    Double,
    Int,
    UInt,
    Bool,
}

impl Base {
    fn prefix(self) -> &'static str {
        match self {
            Base::Float => "",
            Base::Double => "d",
            Base::Int => "i",
            Base::UInt => "u",
            Base::Bool => "b",
        }
    }

    fn scalar(self) -> &'static str {
        match self {
            Base::Float => "float",
            Base::Double => "double",
            Base::Int => "int",
            Base::UInt => "uint",
            Base::Bool => "bool",
        }
    }
}

#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub enum Ty {
    Scalar(Base),
    /// 2 to 4 components.
    Vector(Base, u8),
    /// Columns, rows (float matrices; double matrices are `Unknown`).
    Matrix(u8, u8),
    /// A user struct or interface block, by name.
    Named(String),
    /// An array of known element type; the size when it is a literal.
    Array(Box<Ty>, Option<u32>),
    /// Samplers, images and `atomic_uint`, by name: known, but with no operators,
    /// components or conversions.
    Opaque(String),
    Void,
    /// Samplers, images, builtin structs, anything glint does not model.
    Unknown,
}

impl fmt::Display for Ty {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Ty::Scalar(base) => f.write_str(base.scalar()),
            Ty::Vector(base, n) => write!(f, "{}vec{n}", base.prefix()),
            Ty::Matrix(c, r) if c == r => write!(f, "mat{c}"),
            Ty::Matrix(c, r) => write!(f, "mat{c}x{r}"),
            Ty::Named(name) | Ty::Opaque(name) => f.write_str(name),
            Ty::Array(element, Some(n)) => write!(f, "{element}[{n}]"),
            Ty::Array(element, None) => write!(f, "{element}[]"),
            Ty::Void => f.write_str("void"),
            Ty::Unknown => f.write_str("?"),
        }
    }
}

impl Ty {
    /// An `int` or `uint` scalar.
    pub fn is_integer_scalar(&self) -> bool {
        matches!(self, Ty::Scalar(Base::Int | Base::UInt))
    }

    pub fn is_known(&self) -> bool {
        match self {
            Ty::Unknown => false,
            Ty::Array(element, _) => element.is_known(),
            _ => true,
        }
    }

    pub fn base(&self) -> Option<Base> {
        match self {
            Ty::Scalar(b) | Ty::Vector(b, _) => Some(*b),
            Ty::Matrix(..) => Some(Base::Float),
            _ => None,
        }
    }

    /// Number of components of a scalar or vector.
    pub fn width(&self) -> Option<u8> {
        match self {
            Ty::Scalar(_) => Some(1),
            Ty::Vector(_, n) => Some(*n),
            _ => None,
        }
    }
}

/// The type a type specifier names, with an optional extra array dimension.
pub fn from_specifier(specifier: &ast::TypeSpecifier) -> Ty {
    let mut base = from_non_array(&specifier.ty.content);
    if base == Ty::Unknown {
        if let Some(name) = opaque_name(&specifier.ty.content) {
            base = Ty::Opaque(name);
        }
    }
    match &specifier.array_specifier {
        Some(array) => with_array(base, array),
        None => base,
    }
}

/// The GLSL spelling of a sampler, image or `atomic_uint` type, from the tree's
/// variant name (`ISampler2DMS` → `isampler2DMS`).
fn opaque_name(ty: &ast::TypeSpecifierNonArrayData) -> Option<String> {
    let variant = format!("{ty:?}");
    if variant == "AtomicUInt" {
        return Some("atomic_uint".into());
    }
    let (prefix, rest) = match variant.as_bytes() {
        [b'I', b'S' | b'I', ..]
            if variant[1..].starts_with("Sampler") || variant[1..].starts_with("Image") =>
        {
            ("i", &variant[1..])
        }
        [b'U', b'S' | b'I', ..]
            if variant[1..].starts_with("Sampler") || variant[1..].starts_with("Image") =>
        {
            ("u", &variant[1..])
        }
        _ => ("", variant.as_str()),
    };
    let lowered = if let Some(tail) = rest.strip_prefix("Sampler") {
        format!("sampler{tail}")
    } else if let Some(tail) = rest.strip_prefix("Image") {
        format!("image{tail}")
    } else {
        return None;
    };
    // The tree spells multisample `Ms`; GLSL spells it `MS`.
    let lowered = lowered.replace("DMs", "DMS");
    lowered
        .chars()
        .all(|c| c.is_ascii_alphanumeric())
        .then(|| format!("{prefix}{lowered}"))
}

pub fn with_array(element: Ty, array: &ast::ArraySpecifier) -> Ty {
    // Arrays of arrays and sizes from constant expressions: only the simple case.
    if array.dimensions.len() != 1 || !element.is_known() {
        return Ty::Unknown;
    }
    let size = match &array.dimensions[0].content {
        ast::ArraySpecifierDimensionData::Unsized => None,
        ast::ArraySpecifierDimensionData::ExplicitlySized(expr) => match expr.content {
            ast::ExprData::IntConst(n) if n > 0 => Some(n as u32),
            ast::ExprData::UIntConst(n) if n > 0 => Some(n),
            _ => return Ty::Array(Box::new(element), None),
        },
    };
    Ty::Array(Box::new(element), size)
}

fn from_non_array(ty: &ast::TypeSpecifierNonArrayData) -> Ty {
    use ast::TypeSpecifierNonArrayData as T;
    match ty {
        T::Void => Ty::Void,
        T::Bool => Ty::Scalar(Base::Bool),
        T::Int => Ty::Scalar(Base::Int),
        T::UInt => Ty::Scalar(Base::UInt),
        T::Float => Ty::Scalar(Base::Float),
        T::Double => Ty::Scalar(Base::Double),
        T::Vec2 => Ty::Vector(Base::Float, 2),
        T::Vec3 => Ty::Vector(Base::Float, 3),
        T::Vec4 => Ty::Vector(Base::Float, 4),
        T::DVec2 => Ty::Vector(Base::Double, 2),
        T::DVec3 => Ty::Vector(Base::Double, 3),
        T::DVec4 => Ty::Vector(Base::Double, 4),
        T::BVec2 => Ty::Vector(Base::Bool, 2),
        T::BVec3 => Ty::Vector(Base::Bool, 3),
        T::BVec4 => Ty::Vector(Base::Bool, 4),
        T::IVec2 => Ty::Vector(Base::Int, 2),
        T::IVec3 => Ty::Vector(Base::Int, 3),
        T::IVec4 => Ty::Vector(Base::Int, 4),
        T::UVec2 => Ty::Vector(Base::UInt, 2),
        T::UVec3 => Ty::Vector(Base::UInt, 3),
        T::UVec4 => Ty::Vector(Base::UInt, 4),
        T::Mat2 | T::Mat22 => Ty::Matrix(2, 2),
        T::Mat3 | T::Mat33 => Ty::Matrix(3, 3),
        T::Mat4 | T::Mat44 => Ty::Matrix(4, 4),
        T::Mat23 => Ty::Matrix(2, 3),
        T::Mat24 => Ty::Matrix(2, 4),
        T::Mat32 => Ty::Matrix(3, 2),
        T::Mat34 => Ty::Matrix(3, 4),
        T::Mat42 => Ty::Matrix(4, 2),
        T::Mat43 => Ty::Matrix(4, 3),
        T::Struct(structure) => match &structure.name {
            Some(name) => Ty::Named(name.0.to_string()),
            None => Ty::Unknown,
        },
        T::TypeName(name) => {
            // Extension types the preprocessor registered (`samplerExternalOES`) are opaque.
            let opaque = [
                "sampler", "isampler", "usampler", "image", "iimage", "uimage",
            ];
            if opaque.iter().any(|p| name.0.starts_with(p)) {
                Ty::Opaque(name.0.to_string())
            } else {
                Ty::Named(name.0.to_string())
            }
        }
        _ => Ty::Unknown,
    }
}

/// A builtin variable's type as the tables spell it: `vec4`, `float[]`, `int`,
/// `vec4[gl_VerticesIn][]` (EXT_geometry_shader4's `gl_TexCoordIn`, an array of arrays).
pub fn from_table(spelling: &str) -> Ty {
    let base = spelling
        .find('[')
        .map_or(spelling, |index| &spelling[..index]);
    let dimensions = spelling.matches('[').count();
    let element = match base.trim() {
        "float" => Ty::Scalar(Base::Float),
        "int" => Ty::Scalar(Base::Int),
        "uint" => Ty::Scalar(Base::UInt),
        "bool" => Ty::Scalar(Base::Bool),
        "vec2" => Ty::Vector(Base::Float, 2),
        "vec3" => Ty::Vector(Base::Float, 3),
        "vec4" => Ty::Vector(Base::Float, 4),
        "ivec2" => Ty::Vector(Base::Int, 2),
        "ivec3" => Ty::Vector(Base::Int, 3),
        "ivec4" => Ty::Vector(Base::Int, 4),
        "uvec3" => Ty::Vector(Base::UInt, 3),
        "mat2" => Ty::Matrix(2, 2),
        "mat3" => Ty::Matrix(3, 3),
        "mat4" => Ty::Matrix(4, 4),
        _ => Ty::Unknown,
    };
    (0..dimensions).fold(element, |inner, _| Ty::Array(Box::new(inner), None))
}

/// The implicit conversions of a version and its extensions (GLSL 4.60
/// §4.1.10; the `implicit-*` rows of `rules/language.toml`), and whether a
/// call that several overloads match through conversions is settled by the
/// best match (GLSL 4.00 §6.1) or is ambiguous.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Conversions {
    pub int_to_float: bool,
    pub uint_to_float: bool,
    pub int_to_uint: bool,
    /// int, uint and float to double.
    pub to_double: bool,
    pub best_match: bool,
}

impl Conversions {
    pub fn of(target: &super::builtins::Target<'_>) -> Conversions {
        let has = |name| super::builtins::builtins().feature(name, target);
        Conversions {
            int_to_float: has("implicit-int-to-float"),
            uint_to_float: has("implicit-uint-to-float"),
            int_to_uint: has("implicit-int-to-uint"),
            to_double: has("implicit-double-conversions"),
            best_match: has("overload-best-match"),
        }
    }

    /// The conversions of a version without its extensions (for analyses
    /// that have no target).
    pub fn of_version(number: u16, es: bool) -> Conversions {
        let extensions = std::collections::HashSet::new();
        let target = super::builtins::Target {
            version: super::version::ShaderVersion {
                number,
                profile: if es {
                    super::version::Profile::Es
                } else {
                    super::version::Profile::Core
                },
                source: super::version::VersionSource::Directive,
            },
            stage: None,
            extensions: &extensions,
            arb_compatibility: false,
        };
        Conversions::of(&target)
    }

    /// Whether a `from` value converts implicitly to `to`.
    pub fn implicit(self, from: Base, to: Base) -> bool {
        match (from, to) {
            (Base::Int, Base::Float) => self.int_to_float,
            (Base::UInt, Base::Float) => self.uint_to_float,
            (Base::Int, Base::UInt) => self.int_to_uint,
            (Base::Int | Base::UInt | Base::Float, Base::Double) => self.to_double,
            _ => false,
        }
    }
}

/// Whether a value of type `from` can initialise or be assigned to `to`:
/// equal types, or an implicit conversion the version allows.
pub fn assignable(from: &Ty, to: &Ty, conversions: Conversions) -> bool {
    if from == to {
        return true;
    }
    match (from, to) {
        (Ty::Array(a, sa), Ty::Array(b, sb)) => {
            a == b && (sa == sb || sa.is_none() || sb.is_none())
        }
        (Ty::Scalar(_), Ty::Scalar(_)) | (Ty::Vector(..), Ty::Vector(..)) => {
            if from.width() != to.width() {
                return false;
            }
            match (from.base(), to.base()) {
                (Some(f), Some(t)) => conversions.implicit(f, t),
                _ => false,
            }
        }
        _ => false,
    }
}

/// The common base two numeric bases convert to, if any.
pub fn common_base(a: Base, b: Base, conversions: Conversions) -> Option<Base> {
    if a == b {
        return Some(a);
    }
    if a == Base::Bool || b == Base::Bool {
        return None;
    }
    if conversions.implicit(a, b) {
        Some(b)
    } else if conversions.implicit(b, a) {
        Some(a)
    } else {
        None
    }
}

/// The result of an arithmetic operator (`+ - * /`) on two known types, or `None`
/// when no such operator exists. `multiply` selects the linear-algebra rules of `*`.
pub fn arithmetic(left: &Ty, right: &Ty, multiply: bool, conversions: Conversions) -> Option<Ty> {
    match (left, right) {
        (Ty::Matrix(c, r), Ty::Matrix(c2, r2)) => {
            if multiply {
                (c == r2).then_some(Ty::Matrix(*c2, *r))
            } else {
                (c == c2 && r == r2).then_some(left.clone())
            }
        }
        (Ty::Matrix(c, r), Ty::Vector(Base::Float, n)) if multiply => {
            (c == n).then_some(Ty::Vector(Base::Float, *r))
        }
        (Ty::Vector(Base::Float, n), Ty::Matrix(c, r)) if multiply => {
            (r == n).then_some(Ty::Vector(Base::Float, *c))
        }
        (Ty::Matrix(..), Ty::Scalar(b)) | (Ty::Scalar(b), Ty::Matrix(..)) => {
            common_base(*b, Base::Float, conversions).filter(|c| *c == Base::Float)?;
            Some(if matches!(left, Ty::Matrix(..)) {
                left.clone()
            } else {
                right.clone()
            })
        }
        (Ty::Scalar(a) | Ty::Vector(a, _), Ty::Scalar(b) | Ty::Vector(b, _)) => {
            if *a == Base::Bool || *b == Base::Bool {
                return None;
            }
            let base = common_base(*a, *b, conversions)?;
            match (left.width()?, right.width()?) {
                (1, 1) => Some(Ty::Scalar(base)),
                (1, n) | (n, 1) => Some(Ty::Vector(base, n)),
                (m, n) if m == n => Some(Ty::Vector(base, n)),
                _ => None,
            }
        }
        _ => None,
    }
}

/// The type of a swizzle of a vector (or scalar, from 4.20) of `width` components,
/// or why it is wrong.
pub fn swizzle(base: Base, width: u8, fields: &str) -> Result<Ty, String> {
    const SETS: [&str; 3] = ["xyzw", "rgba", "stpq"];
    let first = fields
        .chars()
        .next()
        .ok_or_else(|| "an empty swizzle".to_owned())?;
    let Some(set) = SETS.iter().find(|s| s.contains(first)) else {
        return Err(format!("`{first}` is not a vector component"));
    };
    if fields.chars().count() > 4 {
        return Err("a swizzle selects at most 4 components".into());
    }
    for c in fields.chars() {
        let Some(index) = set.find(c) else {
            return if SETS.iter().any(|s| s.contains(c)) {
                Err(format!(
                    "`{fields}` mixes component sets (`{set}` and another)"
                ))
            } else {
                Err(format!("`{c}` is not a vector component"))
            };
        };
        if index as u8 >= width {
            let ty = if width == 1 {
                Ty::Scalar(base)
            } else {
                Ty::Vector(base, width)
            };
            return Err(format!(
                "`{c}` is beyond the {width} component{} of `{ty}`",
                if width == 1 { "" } else { "s" }
            ));
        }
    }
    let count = fields.chars().count() as u8;
    Ok(if count == 1 {
        Ty::Scalar(base)
    } else {
        Ty::Vector(base, count)
    })
}
