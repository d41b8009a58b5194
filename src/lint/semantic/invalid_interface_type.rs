use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::sema::builtins::builtins;
use crate::sema::resolve::{Resolution, SymbolKind};
use crate::sema::types::Ty;
use crate::syntax::Stage;

declare_rule! {
    /// ## What it does
    /// Reports GLSL ES stage inputs and outputs of a shape the language does
    /// not pass between stages:
    /// - an output of a vertex, tessellation or geometry shader, or an input
    ///   of a fragment, tessellation or geometry shader, that is an array of
    ///   structures, a structure holding an array, or a structure holding a
    ///   structure (after the per-vertex array of tessellation and geometry
    ///   interfaces);
    /// - a fragment shader output that is or holds a matrix.
    ///
    /// Booleans, opaque types, arrays of arrays and structures as fragment
    /// outputs, which the same lists forbid, are reported by `bool-interface`,
    /// `opaque-storage`, `array-of-arrays` and `invalid-qualifier-use`. The versions come from `rules/language.toml`
    /// (`es-varying-shapes`, `es-fragment-output-shapes`); desktop GLSL passes
    /// these shapes.
    ///
    /// ## Why is this bad?
    /// Each is a compile-time error in GLSL ES: its interfaces are flat lists
    /// of vectors, and a fragment output is one vector or scalar per location.
    ///
    /// ## Example
    /// ```glsl
    /// // file: light.vert
    /// #version 300 es
    /// struct Light { vec3 color[2]; };
    /// out Light light;
    /// void main() {
    ///     light.color[0] = vec3(1.0);
    ///     light.color[1] = vec3(0.0);
    ///     gl_Position = vec4(0.0);
    /// }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// // file: light.vert
    /// #version 300 es
    /// struct Light { vec3 color; vec3 rim; };
    /// out Light light;
    /// void main() {
    ///     light.color = vec3(1.0);
    ///     light.rim = vec3(0.0);
    ///     gl_Position = vec4(0.0);
    /// }
    /// ```
    ///
    /// ## References
    /// ESSL 3.00 §4.3.4 "Input Variables" and §4.3.6 "Output Variables" ("It is
    /// a compile-time error to declare a vertex shader output with, or that
    /// contains, any of the following types: … An array of structures, A
    /// structure containing an array, A structure containing a structure";
    /// fragment outputs: "A matrix, A structure"); ESSL 3.20 §4.3.4 and §4.3.6.
    pub static INVALID_INTERFACE_TYPE = {
        code: "GL0251",
        name: "invalid-interface-type",
        category: Semantic,
        stages: None,
        fix: None,
        check: check,
    }
}

/// What makes a type a shape the interface cannot pass.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Shape {
    ArrayOfStructures,
    StructureWithArray,
    StructureWithStructure,
    Matrix,
}

impl Shape {
    fn words(self) -> &'static str {
        match self {
            Shape::ArrayOfStructures => "an array of structures",
            Shape::StructureWithArray => "a structure that holds an array",
            Shape::StructureWithStructure => "a structure that holds a structure",
            Shape::Matrix => "a matrix",
        }
    }
}

/// The shader's structure types (`Resolution::members` also holds interface
/// blocks, which are no structures: an array of blocks is an interface).
struct Structures<'a> {
    names: std::collections::HashSet<&'a str>,
    resolution: &'a Resolution,
}

impl<'a> Structures<'a> {
    fn of(resolution: &'a Resolution) -> Structures<'a> {
        let names = resolution
            .symbols
            .iter()
            .filter(|s| s.kind == SymbolKind::Struct)
            .map(|s| s.name.as_str())
            .collect();
        Structures { names, resolution }
    }

    fn is_structure(&self, ty: &Ty) -> bool {
        matches!(ty, Ty::Named(name) if self.names.contains(name.as_str()))
    }

    /// The first forbidden shape of a stage-to-stage input or output.
    fn varying_shape(&self, ty: &Ty) -> Option<Shape> {
        match ty {
            Ty::Array(element, _) if self.is_structure(element) => Some(Shape::ArrayOfStructures),
            Ty::Named(name) if self.is_structure(ty) => self
                .resolution
                .members
                .get(name)?
                .iter()
                .find_map(|(_, member)| {
                    if matches!(member, Ty::Array(..)) {
                        Some(Shape::StructureWithArray)
                    } else if self.is_structure(member) {
                        Some(Shape::StructureWithStructure)
                    } else {
                        None
                    }
                }),
            _ => None,
        }
    }
}

/// The first forbidden shape of a fragment output.
fn output_shape(ty: &Ty) -> Option<Shape> {
    match ty {
        Ty::Array(element, _) => output_shape(element),
        Ty::Matrix(..) => Some(Shape::Matrix),
        _ => None,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let (Some(resolution), Some(stage)) = (context.resolution, context.stage) else {
        return;
    };
    if !context.version.is_es() {
        return;
    }
    let target = crate::lint::names::target(context, &context.enabled_extensions);
    let varyings = builtins().feature("es-varying-shapes", &target);
    let outputs = builtins().feature("es-fragment-output-shapes", &target);
    let fragment = stage == Stage::Fragment;
    let structures = Structures::of(resolution);
    for (index, symbol) in resolution.symbols.iter().enumerate() {
        if symbol.kind != SymbolKind::Variable || symbol.depth > 0 {
            continue;
        }
        let Some(storage) = resolution.storage.get(&index).copied() else {
            continue;
        };
        let input = storage.is_input(fragment) && stage != Stage::Vertex;
        let output = storage.is_output(fragment);
        // The outer array of a tessellation or geometry interface is one
        // element per vertex.
        let per_vertex = storage.is_per_vertex(stage, resolution.patch.contains(&index));
        let mut ty = &symbol.ty;
        if per_vertex {
            if let Ty::Array(element, _) = ty {
                ty = element;
            }
        }
        let (shape, what, rule) = if fragment && output && outputs {
            (
                output_shape(ty),
                "fragment output",
                "a fragment output is a scalar or vector (or an array of them) per location, never a matrix",
            )
        } else if (input || output) && varyings {
            (
                structures.varying_shape(ty),
                if output { "stage output" } else { "stage input" },
                "stage inputs and outputs cannot be, or hold, an array of structures, a structure holding an array, or a structure holding a structure",
            )
        } else {
            continue;
        };
        let Some(shape) = shape else {
            continue;
        };
        out.push(
            Diagnostic::new(
                &INVALID_INTERFACE_TYPE,
                symbol.span,
                format!("the {what} `{}` is {}", symbol.name, shape.words()),
            )
            .note(format!(
                "in {}, {rule}",
                crate::lint::names::spelled(context)
            ))
            .help(match shape {
                Shape::Matrix => "output one vector per column, each at its own location",
                _ => "flatten it into separate inputs and outputs of vectors and scalars",
            }),
        );
    }
}
