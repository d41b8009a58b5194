//! Overload resolution against the builtin function table: which rows of a
//! builtin accept the argument types, and the return type of the match, with
//! the table's generic families (genType, vec, mat, gvec4, gsampler…) bound
//! consistently across one prototype. Spellings glint cannot read make the row
//! match anything, so an unread table entry never produces an error.

use super::builtins::{builtins, FunctionRow, Target};
use super::types::{assignable, Base, Conversions, Ty};

#[derive(Debug, Clone, PartialEq, Eq)]
pub enum CallResult {
    /// A row accepts the arguments; its return type (`Unknown` if unread).
    Matched(Ty),
    /// Rows exist for the target and none accepts the arguments.
    NoMatch { candidates: Vec<String> },
    /// Not judged: no row for the target, or an unread spelling.
    Unknown,
}

#[derive(Debug, Clone, Default)]
struct Binding {
    /// Size of genType-like (1-4) and vec-like (2-4) families.
    size: Option<u8>,
    /// The `g` prefix: Float (""), Int ("i") or UInt ("u").
    prefix: Option<Base>,
    matrix: Option<Ty>,
}

/// A table spelling: concrete type, or a generic family.
enum Spelling {
    Concrete(Ty),
    /// genType family: base, and whether size 1 (scalar) is included.
    Generic(Base, bool),
    /// `mat` (float matrices of any shape, one per prototype).
    Matrix,
    /// `gvec4`.
    GVec4,
    /// `gsampler2D` → the sampler name without the `g`.
    GOpaque(String),
    Unread,
}

fn concrete(spelling: &str) -> Option<Ty> {
    let ty = super::types::from_table(spelling);
    if ty.is_known() {
        return Some(ty);
    }
    let matrix = |c: u8, r: u8| Some(Ty::Matrix(c, r));
    match spelling {
        "void" => Some(Ty::Void),
        "double" => Some(Ty::Scalar(Base::Double)),
        "uvec2" => Some(Ty::Vector(Base::UInt, 2)),
        "uvec4" => Some(Ty::Vector(Base::UInt, 4)),
        "bvec2" => Some(Ty::Vector(Base::Bool, 2)),
        "bvec3" => Some(Ty::Vector(Base::Bool, 3)),
        "bvec4" => Some(Ty::Vector(Base::Bool, 4)),
        "dvec2" => Some(Ty::Vector(Base::Double, 2)),
        "dvec3" => Some(Ty::Vector(Base::Double, 3)),
        "dvec4" => Some(Ty::Vector(Base::Double, 4)),
        "mat2x2" => matrix(2, 2),
        "mat3x3" => matrix(3, 3),
        "mat4x4" => matrix(4, 4),
        "mat2x3" => matrix(2, 3),
        "mat2x4" => matrix(2, 4),
        "mat3x2" => matrix(3, 2),
        "mat3x4" => matrix(3, 4),
        "mat4x2" => matrix(4, 2),
        "mat4x3" => matrix(4, 3),
        _ if spelling.starts_with("sampler")
            || spelling.starts_with("image")
            || spelling.starts_with("isampler")
            || spelling.starts_with("usampler")
            || spelling.starts_with("iimage")
            || spelling.starts_with("uimage")
            || spelling == "atomic_uint" =>
        {
            Some(Ty::Opaque(spelling.to_owned()))
        }
        _ => None,
    }
}

fn read(spelling: &str) -> Spelling {
    let spelling = spelling
        .trim_start_matches("inout ")
        .trim_start_matches("out ")
        .trim();
    match spelling {
        "genType" | "genFType" => Spelling::Generic(Base::Float, true),
        "genDType" => Spelling::Generic(Base::Double, true),
        "genIType" => Spelling::Generic(Base::Int, true),
        "genUType" => Spelling::Generic(Base::UInt, true),
        "genBType" => Spelling::Generic(Base::Bool, true),
        "vec" => Spelling::Generic(Base::Float, false),
        "ivec" => Spelling::Generic(Base::Int, false),
        "uvec" => Spelling::Generic(Base::UInt, false),
        "bvec" => Spelling::Generic(Base::Bool, false),
        "dvec" => Spelling::Generic(Base::Double, false),
        "mat" => Spelling::Matrix,
        "gvec4" => Spelling::GVec4,
        _ if spelling.starts_with("gsampler") || spelling.starts_with("gimage") => {
            Spelling::GOpaque(spelling[1..].to_owned())
        }
        _ => concrete(spelling).map_or(Spelling::Unread, Spelling::Concrete),
    }
}

/// `isampler2D` → (Int, `sampler2D`); `image2D` → (Float, `image2D`).
fn split_prefix(name: &str) -> (Base, &str) {
    for (prefix, base) in [("i", Base::Int), ("u", Base::UInt)] {
        if let Some(rest) = name.strip_prefix(prefix) {
            if rest.starts_with("sampler") || rest.starts_with("image") {
                return (base, rest);
            }
        }
    }
    (Base::Float, name)
}

fn shape(base: Base, size: u8) -> Ty {
    if size == 1 {
        Ty::Scalar(base)
    } else {
        Ty::Vector(base, size)
    }
}

/// Whether `argument` fits `spelling`, binding generics; `None` when unread.
fn accepts(
    spelling: &Spelling,
    argument: &Ty,
    binding: &mut Binding,
    conversions: Conversions,
    direction: Direction,
) -> Option<bool> {
    // `in` converts the argument to the parameter, `out` the parameter to the
    // argument, and `inout` both ways (GLSL 4.60 §6.1.1).
    let converts = |from: &Ty, to: &Ty| match direction {
        Direction::In => assignable(from, to, conversions),
        Direction::Out => assignable(to, from, conversions),
        Direction::InOut => from == to,
    };
    Some(match spelling {
        Spelling::Concrete(ty) => converts(argument, ty),
        Spelling::Generic(base, scalar) => {
            let Some(size) = argument.width() else {
                return Some(false);
            };
            if size == 1 && !scalar {
                return Some(false);
            }
            if binding.size.is_some_and(|bound| bound != size) {
                return Some(false);
            }
            if !converts(argument, &shape(*base, size)) {
                return Some(false);
            }
            binding.size = Some(size);
            true
        }
        Spelling::Matrix => match argument {
            Ty::Matrix(..) => match &binding.matrix {
                Some(bound) => bound == argument,
                None => {
                    binding.matrix = Some(argument.clone());
                    true
                }
            },
            _ => false,
        },
        Spelling::GVec4 => match argument {
            Ty::Vector(base, 4) if matches!(base, Base::Float | Base::Int | Base::UInt) => {
                if binding.prefix.is_some_and(|p| p != *base) {
                    return Some(false);
                }
                binding.prefix = Some(*base);
                true
            }
            _ => false,
        },
        Spelling::GOpaque(rest) => match argument {
            Ty::Opaque(name) => {
                let (base, stripped) = split_prefix(name);
                if stripped != rest || binding.prefix.is_some_and(|p| p != base) {
                    return Some(false);
                }
                binding.prefix = Some(base);
                true
            }
            _ => false,
        },
        Spelling::Unread => return None,
    })
}

/// Which way a parameter's value is copied.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Direction {
    In,
    Out,
    InOut,
}

fn direction(parameter: &str) -> Direction {
    if parameter.starts_with("inout ") {
        Direction::InOut
    } else if parameter.starts_with("out ") {
        Direction::Out
    } else {
        Direction::In
    }
}

fn result(spelling: &Spelling, binding: &Binding) -> Ty {
    match spelling {
        Spelling::Concrete(ty) => ty.clone(),
        Spelling::Generic(base, _) => binding.size.map_or(Ty::Unknown, |size| shape(*base, size)),
        Spelling::Matrix => binding.matrix.clone().unwrap_or(Ty::Unknown),
        Spelling::GVec4 => Ty::Vector(binding.prefix.unwrap_or(Base::Float), 4),
        _ => Ty::Unknown,
    }
}

fn display(row: &FunctionRow) -> String {
    format!("`{} {}({})`", row.returns, row.name, row.params.join(", "))
}

/// Resolves a call of builtin `name` with known argument types.
pub fn resolve_builtin(
    name: &str,
    arguments: &[Ty],
    target: &Target<'_>,
    conversions: Conversions,
) -> CallResult {
    let rows: Vec<&FunctionRow> = builtins()
        .function_rows(name)
        .filter(|row| row.presence.available(target).is_ok())
        .collect();
    if rows.is_empty() || !arguments.iter().all(Ty::is_known) {
        return CallResult::Unknown;
    }
    let mut matches = Vec::new();
    for row in &rows {
        if row.params.len() != arguments.len() {
            continue;
        }
        let mut binding = Binding::default();
        let mut fits = true;
        for (parameter, argument) in row.params.iter().zip(arguments) {
            match accepts(
                &read(parameter),
                argument,
                &mut binding,
                conversions,
                direction(parameter),
            ) {
                Some(true) => {}
                Some(false) => {
                    fits = false;
                    break;
                }
                None => return CallResult::Unknown,
            }
        }
        if fits {
            matches.push(result(&read(&row.returns), &binding));
        }
    }
    if let Some(first) = matches.first() {
        // Several rows may match through conversions; agree on the type or say nothing.
        let same = matches.iter().all(|m| m == first);
        return CallResult::Matched(if same { first.clone() } else { Ty::Unknown });
    }
    // Every row of the right arity must have been read to call it a mismatch.
    let unread = rows.iter().any(|row| {
        row.params
            .iter()
            .any(|p| matches!(read(p), Spelling::Unread))
            || matches!(read(&row.returns), Spelling::Unread)
    });
    if unread {
        return CallResult::Unknown;
    }
    // The overloads that accept the most leading arguments come first.
    let leading = |row: &FunctionRow| {
        let mut binding = Binding::default();
        row.params
            .iter()
            .zip(arguments)
            .take_while(|(p, a)| {
                accepts(&read(p), a, &mut binding, conversions, direction(p)) == Some(true)
            })
            .count()
    };
    let mut ranked: Vec<(usize, String)> = rows
        .iter()
        .map(|row| (leading(row), display(row)))
        .collect();
    ranked.sort_by(|a, b| b.0.cmp(&a.0).then_with(|| a.1.cmp(&b.1)));
    let mut candidates: Vec<String> = Vec::new();
    for (_, candidate) in ranked {
        if !candidates.contains(&candidate) {
            candidates.push(candidate);
        }
    }
    CallResult::NoMatch { candidates }
}
