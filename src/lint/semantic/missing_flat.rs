use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::sema::builtins::builtins;
use crate::sema::qualifiers::{Interpolation, Storage};
use crate::sema::resolve::{Resolution, SymbolKind};
use crate::sema::types::{Base, Ty};
use crate::syntax::Stage;

declare_rule! {
    /// ## What it does
    /// Reports a fragment shader input that is, or contains, a type that
    /// cannot be interpolated and is not qualified `flat`: a signed or
    /// unsigned integer (GLSL from 1.30, GLSL ES from 3.00), a double, or,
    /// under bindless texture, a sampler or image. In GLSL ES 3.00 and 3.10
    /// it also reports vertex shader outputs that are, or contain, integers.
    /// Structures, arrays and interface block members count, each member
    /// with its own qualifier or else its block's.
    ///
    /// The versions come from `rules/language.toml`
    /// (`flat-integer-fragment-inputs`, `flat-integer-vertex-outputs`).
    ///
    /// ## Why is this bad?
    /// Integers and handles have no values between two vertices' values, so
    /// the specification requires the shader to say that the value of one
    /// vertex is used for the whole primitive. Without `flat` the shader does
    /// not compile.
    ///
    /// ## Example
    /// ```glsl
    /// #version 330 core
    /// in int material;
    /// out vec4 color;
    /// void main() {
    ///     color = vec4(float(material));
    /// }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 330 core
    /// flat in int material;
    /// out vec4 color;
    /// void main() {
    ///     color = vec4(float(material));
    /// }
    /// ```
    ///
    /// ## References
    /// GLSL 1.50 §4.3.4 and GLSL 4.60 §4.3.4 "Input Variables" ("Fragment
    /// shader inputs that are, or contain, integral or double-precision
    /// floating-point types must be qualified with the interpolation
    /// qualifier flat"); ESSL 3.00 §4.3.4 and §4.3.6; ESSL 3.20 §4.3.6;
    /// ARB_bindless_texture.txt (§4.3.4 edit).
    pub static MISSING_FLAT = {
        code: "GL0249",
        name: "missing-flat",
        category: Semantic,
        stages: Some(&[Stage::Vertex, Stage::Fragment]),
        fix: None,
        check: check,
    }
}

/// What in a type cannot be interpolated.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Held {
    Integer,
    Double,
    Handle,
}

impl Held {
    fn words(self) -> &'static str {
        match self {
            Held::Integer => "integers",
            Held::Double => "doubles",
            Held::Handle => "a sampler or image",
        }
    }
}

/// Whether `ty` holds what `wanted` accepts; a structure or block member
/// that is `flat` itself (`flat_member`) does not count.
fn holds(
    ty: &Ty,
    resolution: &Resolution,
    wanted: &dyn Fn(Held) -> bool,
    flat_member: &dyn Fn(&str, &str) -> bool,
    depth: usize,
) -> Option<Held> {
    let held = match ty {
        Ty::Scalar(base) | Ty::Vector(base, _) => match base {
            Base::Int | Base::UInt => Some(Held::Integer),
            Base::Double => Some(Held::Double),
            _ => None,
        },
        Ty::Opaque(name) if name != "atomic_uint" => Some(Held::Handle),
        Ty::Array(element, _) => return holds(element, resolution, wanted, flat_member, depth),
        Ty::Named(name) if depth < 16 => {
            return resolution
                .members
                .get(name)?
                .iter()
                .find_map(|(member, ty)| {
                    if flat_member(name, member) {
                        return None;
                    }
                    holds(ty, resolution, wanted, flat_member, depth + 1)
                })
        }
        _ => None,
    };
    held.filter(|h| wanted(*h))
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let Some(resolution) = context.resolution else {
        return;
    };
    let fragment = context.stage == Some(Stage::Fragment);
    let target = crate::lint::names::target(context, &context.enabled_extensions);
    let (integers, feature) = if fragment {
        (
            builtins().feature("flat-integer-fragment-inputs", &target),
            "fragment shader inputs",
        )
    } else {
        (
            builtins().feature("flat-integer-vertex-outputs", &target),
            "vertex shader outputs",
        )
    };
    // Doubles and handles must be `flat` wherever they can be fragment inputs;
    // a vertex output needs it only for integers, and only in ESSL 3.00/3.10.
    let wanted = |held: Held| match held {
        Held::Integer => integers,
        Held::Double | Held::Handle => fragment,
    };
    let flat_member = |block: &str, member: &str| {
        resolution
            .member_interpolation
            .get(&(block.to_owned(), member.to_owned()))
            == Some(&Interpolation::Flat)
    };
    for (index, symbol) in resolution.symbols.iter().enumerate() {
        if symbol.kind != SymbolKind::Variable || symbol.depth > 0 || symbol.name.starts_with("gl_")
        {
            continue;
        }
        let Some(storage) = resolution.storage.get(&index).copied() else {
            continue;
        };
        let interface = if fragment {
            storage.is_input(true)
        } else {
            storage.is_output(false)
        };
        if !interface || resolution.interpolation.get(&index) == Some(&Interpolation::Flat) {
            continue;
        }
        let Some(held) = holds(&symbol.ty, resolution, &wanted, &flat_member, 0) else {
            continue;
        };
        let what = if fragment {
            "fragment input"
        } else {
            "vertex output"
        };
        let citation = if context.version.is_es() {
            if fragment {
                "ESSL 3.00 §4.3.4"
            } else {
                "ESSL 3.00 §4.3.6"
            }
        } else if held == Held::Handle {
            "ARB_bindless_texture §4.3.4"
        } else {
            "GLSL 4.60 §4.3.4"
        };
        let keyword = if storage == Storage::Varying {
            "varying"
        } else if fragment {
            "in"
        } else {
            "out"
        };
        out.push(
            Diagnostic::new(
                &MISSING_FLAT,
                symbol.span,
                format!(
                    "the {what} `{}` holds {} and is not `flat`",
                    symbol.name,
                    held.words()
                ),
            )
            .note(format!(
                "{feature} that are, or contain, {} cannot be interpolated and must be qualified `flat` ({citation})",
                held.words()
            ))
            .help(format!("declare it `flat {keyword}`")),
        );
    }
}
