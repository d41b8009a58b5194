use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::sema::builtins::builtins;
use crate::sema::consteval;
use crate::sema::qualifiers::Storage;
use crate::sema::resolve::node_span;
use crate::sema::types::{self, Base, Ty};
use crate::syntax::{ast, Span, Stage};

declare_rule! {
    /// ## What it does
    /// Reports two stage inputs (or two stage outputs) with explicit
    /// `location`s that collide: they use the same component of the same
    /// location (component aliasing), or they share a location with different
    /// numeric types (floating-point or integer, 32 or 64 bits), different
    /// auxiliary storage (`patch`, `centroid`, `sample`) or different
    /// interpolation (`flat`, `smooth`, `noperspective`). It judges GLSL 4.30
    /// and later and ESSL, where a compiler may reject the shader; before 4.30
    /// an overlap fails only the link, and `link-location-overlap` reports it.
    ///
    /// Locations and components are counted as the specification says: a
    /// scalar or vector takes one location (a `dvec3` or `dvec4` two, except
    /// as a vertex input), a matrix one per column, an array one per element;
    /// the outer per-vertex array of tessellation and geometry interfaces is
    /// not counted. In OpenGL, vertex shader inputs may alias one another,
    /// components and types alike (the exception of §4.4.1, and issue 16 of
    /// GL_ARB_enhanced_layouts: an "uber-shader" reads one alias per path).
    ///
    /// ## Why is this bad?
    /// The specification makes component aliasing, and aliases of different
    /// type or qualification, a compile-time or link-time error: the two
    /// variables cannot both be stored in the same interface slot.
    ///
    /// ## Example
    /// ```glsl
    /// // file: example.frag
    /// #version 440 core
    /// layout(location = 1, component = 0) in smooth float depth;
    /// layout(location = 1, component = 1) in flat float material;
    /// out vec4 color;
    /// void main() { color = vec4(depth, material, 0.0, 1.0); }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// // file: example.frag
    /// #version 440 core
    /// layout(location = 1, component = 0) in smooth float depth;
    /// layout(location = 2, component = 0) in flat float material;
    /// out vec4 color;
    /// void main() { color = vec4(depth, material, 0.0, 1.0); }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §4.4.1 "Input Layout Qualifiers" (location counting, "Location
    /// aliasing") and §4.4.2; ESSL 3.20 §4.4.1; GL_ARB_enhanced_layouts issue 16.
    pub static LOCATION_ALIASING = {
        code: "GL0222",
        name: "location-aliasing",
        category: Semantic,
        stages: None,
        fix: None,
        check: check,
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Class {
    Float32,
    Integer32,
    Float64,
}

impl Class {
    fn name(self) -> &'static str {
        match self {
            Class::Float32 => "32-bit floating-point",
            Class::Integer32 => "32-bit integer",
            Class::Float64 => "64-bit floating-point",
        }
    }
}

/// (location, first component, one past the last component).
type Cell = (i64, u8, u8);

struct Slotted {
    name: String,
    span: Span,
    output: bool,
    index: i64,
    cells: Vec<Cell>,
    class: Class,
    auxiliary: &'static str,
    interpolation: &'static str,
}

/// The cells a value of `ty` takes from `location`, `component` on.
fn cells(ty: &Ty, location: i64, component: u8, vertex_input: bool) -> Option<(Vec<Cell>, Class)> {
    let scalar = |base: Base, n: u8| -> Option<(Vec<Cell>, Class)> {
        let (class, width) = match base {
            Base::Float => (Class::Float32, 1),
            Base::Int | Base::UInt => (Class::Integer32, 1),
            Base::Double => (Class::Float64, 2),
            Base::Bool => return None,
        };
        let used = n * width;
        let mut out = vec![(location, component, (component + used).min(4))];
        if component + used > 4 && !vertex_input {
            out.push((location + 1, 0, component + used - 4));
        } else if component + used > 4 {
            out[0].2 = 4;
        }
        Some((out, class))
    };
    match ty {
        Ty::Scalar(base) => scalar(*base, 1),
        Ty::Vector(base, n) => scalar(*base, *n),
        Ty::Matrix(columns, rows) => {
            let cells = (0..i64::from(*columns))
                .map(|c| (location + c, component, component + rows))
                .collect();
            Some((cells, Class::Float32))
        }
        Ty::Array(element, Some(size)) => {
            let (first, class) = cells(element, 0, component, vertex_input)?;
            let span = first.iter().map(|c| c.0).max().unwrap_or(0) + 1;
            let mut out = Vec::new();
            for i in 0..i64::from(*size) {
                out.extend(
                    first
                        .iter()
                        .map(|&(l, a, b)| (location + i * span + l, a, b)),
                );
            }
            Some((out, class))
        }
        _ => None,
    }
}

fn slotted(
    list: &ast::InitDeclaratorList,
    stage: Stage,
    renames: &crate::syntax::keywords::Renames,
) -> Option<Slotted> {
    use ast::StorageQualifierData as S;
    let qualifier = list.head.ty.qualifier.as_ref()?;
    let name = list.head.name.as_ref()?;
    let (mut direction, mut patch, mut auxiliary, mut interpolation) = (None, false, "", "smooth");
    for spec in &qualifier.qualifiers {
        match &spec.content {
            ast::TypeQualifierSpecData::Storage(storage) => match storage.content {
                S::In => direction = Some(false),
                S::Out => direction = Some(true),
                S::Patch => {
                    patch = true;
                    auxiliary = "patch";
                }
                S::Centroid => auxiliary = "centroid",
                S::Sample => auxiliary = "sample",
                _ => return None,
            },
            ast::TypeQualifierSpecData::Interpolation(i) => {
                interpolation = match i.content {
                    ast::InterpolationQualifierData::Flat => "flat",
                    ast::InterpolationQualifierData::Smooth => "smooth",
                    ast::InterpolationQualifierData::NoPerspective => "noperspective",
                }
            }
            _ => {}
        }
    }
    let output = direction?;
    let location = consteval::layout_integer(qualifier, "location")??;
    let component = match consteval::layout_integer(qualifier, "component") {
        None => 0,
        Some(Some(c)) if (0..4).contains(&c) => c as u8,
        Some(_) => return None,
    };
    let index = match consteval::layout_integer(qualifier, "index") {
        None => 0,
        Some(Some(i)) => i,
        Some(None) => return None,
    };
    let mut ty = types::from_specifier(&list.head.ty.ty);
    if let Some(array) = &list.head.array_specifier {
        ty = types::with_array(ty, array);
    }
    // The per-vertex outer array of tessellation and geometry interfaces is not counted.
    let storage = if output { Storage::Out } else { Storage::In };
    let per_vertex = storage.is_per_vertex(stage, patch);
    if per_vertex {
        ty = match ty {
            Ty::Array(element, _) => *element,
            _ => return None,
        };
    }
    let vertex_input = stage == Stage::Vertex && !output;
    let (cells, class) = cells(&ty, location, component, vertex_input)?;
    Some(Slotted {
        name: renames.original(&name.0).to_owned(),
        span: node_span(name),
        output,
        index,
        cells,
        class,
        auxiliary,
        interpolation,
    })
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let target = crate::lint::names::target(context, &context.enabled_extensions);
    // Before GLSL 4.30 an overlap fails the link, not the compile
    // (`link-location-overlap`).
    if builtins().feature("location-overlap-compile-error", &target) {
        overlaps(context, &LOCATION_ALIASING, out);
    }
}

/// Reports the global inputs and outputs of the shader whose locations
/// overlap, as `rule`'s diagnostics (this rule's where the version lets a
/// compiler reject them, `link-location-overlap`'s where only the link fails).
pub(crate) fn overlaps(
    context: &LintContext<'_>,
    rule: &'static crate::lint::rule::Rule,
    out: &mut Vec<Diagnostic>,
) {
    let (Some(unit), Some(stage)) = (&context.parse.unit, context.stage) else {
        return;
    };
    let renames = &context.parse.renames;
    let mut seen: Vec<Slotted> = Vec::new();
    for external in &unit.0 {
        let ast::ExternalDeclarationData::Declaration(declaration) = &external.content else {
            continue;
        };
        let ast::DeclarationData::InitDeclaratorList(list) = &declaration.content else {
            continue;
        };
        let Some(this) = slotted(list, stage, renames) else {
            continue;
        };
        for other in seen
            .iter()
            .filter(|o| o.output == this.output && o.index == this.index)
        {
            let shared: Vec<i64> = this
                .cells
                .iter()
                .filter(|c| other.cells.iter().any(|o| o.0 == c.0))
                .map(|c| c.0)
                .collect();
            let Some(&location) = shared.first() else {
                continue;
            };
            let overlap = this.cells.iter().find(|&&(l, a, b)| {
                other
                    .cells
                    .iter()
                    .any(|&(ol, oa, ob)| ol == l && a < ob && oa < b)
            });
            let vertex_input = stage == Stage::Vertex && !this.output;
            // OpenGL lets vertex inputs alias outright, whatever their types
            // (§4.4.1's exception; GL_ARB_enhanced_layouts issue 16).
            if vertex_input && !context.version.is_es() {
                continue;
            }
            let why = if let (Some(&(l, a, b)), false) = (overlap, vertex_input) {
                Some((
                    format!(
                        "`{}` uses components of location {l} that `{}` already uses",
                        this.name, other.name
                    ),
                    format!("components {a} to {} of location {l}", b - 1),
                ))
            } else if this.class != other.class {
                Some((
                    format!(
                        "`{}` shares location {location} with `{}` but has another numeric type",
                        this.name, other.name
                    ),
                    format!("{} here, {} there", this.class.name(), other.class.name()),
                ))
            } else if this.auxiliary != other.auxiliary || this.interpolation != other.interpolation
            {
                let show = |s: &Slotted| {
                    let aux = if s.auxiliary.is_empty() {
                        ""
                    } else {
                        s.auxiliary
                    };
                    format!("{} {}", aux, s.interpolation).trim().to_owned()
                };
                Some((
                    format!(
                        "`{}` shares location {location} with `{}` but is qualified differently",
                        this.name, other.name
                    ),
                    format!("`{}` here, `{}` there", show(&this), show(other)),
                ))
            } else {
                None
            };
            if let Some((message, note)) = why {
                out.push(
                    Diagnostic::new(rule, this.span, message)
                        .label(other.span, format!("`{}` is declared here", other.name))
                        .note(note)
                        .help("give it a location (or components) of its own, or make the aliases agree in type and qualifiers"),
                );
                break;
            }
        }
        seen.push(this);
    }
}
