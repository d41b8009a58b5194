//! Program rules: the checks that need every shader of a program at once
//! (several shaders per stage allowed). `link` builds the [`ProgramContext`]
//! from shaders that compiled; each rule here reads it and pushes diagnostics
//! whose spans point into the program's [`SourceMap`] (one main file per
//! shader, in the order given).

pub mod block_mismatch;
pub mod builtin_varying_not_written;
pub mod conflicting_global;
pub mod duplicate_function;
pub mod fragment_output_locations;
pub mod incompatible_versions;
pub mod interface_type_mismatch;
pub mod interpolation_mismatch;
pub mod invariance_mismatch;
pub mod loop_beyond_scene_lights;
pub mod main_per_stage;
pub mod missing_vertex_stage;
pub mod position_required;
pub mod tess_control_without_evaluation;
pub mod undefined_function;
pub mod uniform_precision_mismatch;
pub mod unlinkable_shader;
pub mod unmatched_input;
pub mod unprovided_by_host;
pub mod unused_input;
pub mod unused_library_function;
pub mod unused_output;
pub mod unused_uniform;

use crate::sema::qualifiers::Storage;
use std::collections::{BTreeMap, BTreeSet, HashSet};
use std::path::PathBuf;

use super::diagnostic::Diagnostic;
use super::registry::RULES;
use super::rule::Check;
use super::settings::Settings;
use crate::sema::resolve::{node_span, parameter_types, Resolution, SymbolKind};
use crate::sema::types::Ty;
use crate::sema::version::ShaderVersion;
use crate::syntax::keywords::Renames;
use crate::syntax::{ast, SourceMap, Span, Stage};

/// The pipeline order of the graphics stages.
pub const ORDER: [Stage; 5] = [
    Stage::Vertex,
    Stage::TessControl,
    Stage::TessEvaluation,
    Stage::Geometry,
    Stage::Fragment,
];

/// One shader of the program that compiled and has a stage.
pub struct ProgramShader {
    pub path: PathBuf,
    pub shown: String,
    pub stage: Stage,
    pub version: ShaderVersion,
    /// The index of the shader's main file in the program's source map.
    pub file: u32,
    pub unit: ast::TranslationUnit,
    pub renames: Renames,
    pub resolution: Resolution,
    /// Names of the functions it calls and of the variables it assigns.
    pub calls: BTreeSet<String>,
    pub writes: BTreeSet<String>,
    /// Symbols that some expression uses (reads or writes), by index.
    pub used: HashSet<usize>,
    /// The declared interface as typed facts (qualifiers, blocks, structs).
    pub interface: crate::link::interface::Interface,
}

impl ProgramShader {
    /// A span of the shader's own analysis, moved into the program's source map.
    /// Spans in included files become the start of the shader.
    pub fn span(&self, span: Span) -> Span {
        if span.file == 0 {
            Span {
                file: self.file,
                ..span
            }
        } else {
            self.start()
        }
    }

    pub fn start(&self) -> Span {
        Span::new(self.file, 0, 0)
    }

    /// Function definitions: (name, parameter types, name span in the program).
    pub fn definitions(&self) -> Vec<(String, Vec<String>, Span)> {
        self.unit
            .0
            .iter()
            .filter_map(|external| match &external.content {
                ast::ExternalDeclarationData::FunctionDefinition(f) => Some((
                    self.renames.original(&f.prototype.name.0).to_owned(),
                    parameter_types(&f.prototype),
                    self.span(node_span(&f.prototype.name)),
                )),
                _ => None,
            })
            .collect()
    }

    /// Global prototypes: (name, parameter types, name span in the program).
    pub fn prototypes(&self) -> Vec<(String, Vec<String>, Span)> {
        self.unit
            .0
            .iter()
            .filter_map(|external| match &external.content {
                ast::ExternalDeclarationData::Declaration(d) => match &d.content {
                    ast::DeclarationData::FunctionPrototype(p) => Some((
                        self.renames.original(&p.name.0).to_owned(),
                        parameter_types(p),
                        self.span(node_span(&p.name)),
                    )),
                    _ => None,
                },
                _ => None,
            })
            .collect()
    }

    /// Global variables with a storage qualifier: (symbol index, storage).
    pub fn globals(&self) -> Vec<(usize, Storage)> {
        let r = &self.resolution;
        let mut found: Vec<(usize, Storage)> = r
            .symbols
            .iter()
            .enumerate()
            .filter(|(_, s)| s.depth == 0 && s.kind == SymbolKind::Variable)
            .filter_map(|(i, _)| r.storage.get(&i).map(|storage| (i, *storage)))
            .collect();
        found.sort_unstable_by_key(|(index, _)| *index);
        found
    }
}

/// What the host application provides to a program (a scene's manifest).
#[derive(Debug, Clone, Default)]
pub struct HostInterface {
    /// The uniforms it sets; `None` when the manifest does not say.
    pub uniforms: Option<BTreeSet<String>>,
    /// The vertex attributes it binds; `None` when the manifest does not say.
    pub attributes: Option<BTreeSet<String>>,
    /// How many fixed-function lights the scene enables.
    pub lights: Option<u32>,
}

/// A shader that cannot take part in the link, and why.
pub struct Unlinkable {
    pub shown: String,
    pub file: u32,
    pub does_not_compile: bool,
}

pub struct ProgramContext<'a> {
    pub name: &'a str,
    pub shaders: &'a [ProgramShader],
    pub unlinkable: &'a [Unlinkable],
    pub sources: &'a SourceMap,
    pub settings: &'a Settings,
    pub host: Option<&'a HostInterface>,
}

/// An input or output of a stage, matched across stages by name or location.
pub struct InterfaceVariable<'a> {
    pub shader: &'a ProgramShader,
    /// The variable's name, or `block B` for a block instance (matched by block name).
    pub name: String,
    pub ty: Ty,
    /// The declaration, in the program's source map.
    pub span: Span,
    pub symbol: usize,
    pub location: Option<i64>,
    pub patch: bool,
    /// Whether the shader statically uses it (any member, for a block without
    /// instance name).
    pub used: bool,
}

impl<'a> ProgramContext<'a> {
    /// The stages present, in pipeline order (compute last).
    pub fn stages(&self) -> Vec<Stage> {
        ORDER
            .iter()
            .chain(&[Stage::Compute])
            .copied()
            .filter(|stage| self.shaders.iter().any(|s| s.stage == *stage))
            .collect()
    }

    pub fn of_stage(&self, stage: Stage) -> impl Iterator<Item = &'a ProgramShader> {
        self.shaders.iter().filter(move |s| s.stage == stage)
    }

    /// Consecutive graphics stages: (producer, consumer).
    pub fn pairs(&self) -> Vec<(Stage, Stage)> {
        let present: Vec<Stage> = self
            .stages()
            .into_iter()
            .filter(|s| *s != Stage::Compute)
            .collect();
        present.windows(2).map(|w| (w[0], w[1])).collect()
    }

    /// The user-declared inputs (`outputs == false`) or outputs of a stage.
    /// A block is one entry named `block B` (matched by block name, GLSL
    /// 4.60 §4.3.9), with or without instance name; its type keeps the
    /// instance's array.
    pub fn interface(&self, stage: Stage, outputs: bool) -> Vec<InterfaceVariable<'a>> {
        let mut found = Vec::new();
        for shader in self.of_stage(stage) {
            let r = &shader.resolution;
            let storage = if outputs {
                crate::link::interface::BlockStorage::Out
            } else {
                crate::link::interface::BlockStorage::In
            };
            // The members of blocks without instance name, by symbol index.
            let anonymous: BTreeMap<usize, &crate::link::interface::Block> = shader
                .interface
                .blocks
                .iter()
                .filter(|b| b.storage == storage && b.instance.is_none())
                .flat_map(|b| b.symbols.iter().map(move |i| (*i, b)))
                .collect();
            let mut emitted = BTreeSet::new();
            for (index, storage) in shader.globals() {
                let symbol = &r.symbols[index];
                if symbol.name.starts_with("gl_") {
                    continue;
                }
                let is = match storage {
                    Storage::Out => outputs,
                    Storage::In | Storage::Attribute => !outputs,
                    // `varying` is the vertex stage's output and the fragment stage's input.
                    Storage::Varying => match stage {
                        Stage::Vertex => outputs,
                        Stage::Fragment => !outputs,
                        _ => outputs != matches!(symbol.ty, Ty::Array(..)),
                    },
                    _ => false,
                };
                if !is {
                    continue;
                }
                if let Some(block) = anonymous.get(&index) {
                    if block.name.starts_with("gl_") || !emitted.insert(block.name.clone()) {
                        continue;
                    }
                    found.push(InterfaceVariable {
                        shader,
                        name: format!("block {}", block.name),
                        ty: Ty::Named(block.name.clone()),
                        span: shader.span(block.span),
                        symbol: index,
                        location: block.qualifiers.location,
                        patch: block.symbols.iter().any(|i| r.patch.contains(i)),
                        used: block.symbols.iter().any(|i| shader.used.contains(i)),
                    });
                    continue;
                }
                // A block instance matches by its block name (GLSL 4.60 §4.3.9).
                let block = match &symbol.ty {
                    Ty::Named(name) => Some(name.clone()),
                    Ty::Array(element, _) => match &**element {
                        Ty::Named(name) => Some(name.clone()),
                        _ => None,
                    },
                    _ => None,
                }
                .filter(|name| {
                    r.symbols
                        .iter()
                        .any(|s| s.kind == SymbolKind::Block && s.name == *name)
                });
                let name = match block {
                    Some(block) => format!("block {block}"),
                    None => symbol.name.clone(),
                };
                let location = match shader.global(index) {
                    Some(global) => global.qualifiers.location,
                    None => shader
                        .interface
                        .blocks
                        .iter()
                        .find(|b| b.symbols.contains(&index))
                        .and_then(|b| b.qualifiers.location),
                };
                found.push(InterfaceVariable {
                    shader,
                    name,
                    ty: symbol.ty.clone(),
                    span: shader.span(symbol.span),
                    symbol: index,
                    location,
                    patch: r.patch.contains(&index),
                    used: shader.used.contains(&index),
                });
            }
        }
        found
    }
}

/// The output an input reads: by location when both declare one (GLSL 4.60
/// §4.4.1 "Input Layout Qualifiers"), otherwise by name.
pub fn producer_of<'b, 'a>(
    outputs: &'b [InterfaceVariable<'a>],
    input: &InterfaceVariable<'a>,
) -> Option<&'b InterfaceVariable<'a>> {
    if let Some(location) = input.location {
        if let Some(found) = outputs.iter().find(|o| o.location == Some(location)) {
            return Some(found);
        }
    }
    outputs
        .iter()
        .find(|o| o.name == input.name && (o.location.is_none() || input.location.is_none()))
}

/// The type without the per-vertex array of tessellation and geometry interfaces.
pub fn per_vertex(ty: &Ty, stage: Stage, outputs: bool, patch: bool) -> Ty {
    let arrayed = !patch
        && match stage {
            Stage::TessControl => true,
            Stage::TessEvaluation | Stage::Geometry => !outputs,
            _ => false,
        };
    match (arrayed, ty) {
        (true, Ty::Array(element, _)) => (**element).clone(),
        _ => ty.clone(),
    }
}

/// The names of the functions a function definition calls.
pub fn calls_of(definition: &ast::FunctionDefinition, renames: &Renames) -> BTreeSet<String> {
    crate::sema::effects::effects(definition, renames).calls
}

/// Whether a global is a member of an anonymous block (declared as a global
/// name, but laid out with its block).
pub fn is_block_member(resolution: &Resolution, name: &str) -> bool {
    resolution.symbols.iter().any(|s| {
        s.kind == SymbolKind::Block
            && resolution
                .members
                .get(&s.name)
                .is_some_and(|members| members.iter().any(|(m, _)| m == name))
    })
}

impl ProgramShader {
    /// Collects what the program rules ask of a shader's tree.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        path: PathBuf,
        shown: String,
        stage: Stage,
        version: ShaderVersion,
        file: u32,
        unit: ast::TranslationUnit,
        renames: Renames,
        resolution: Resolution,
        precise_redeclarations: &[u32],
    ) -> ProgramShader {
        let facts = crate::sema::effects::effects(&unit, &renames);
        let (calls, writes) = (facts.calls, facts.assigns);
        let used = resolution.uses.values().copied().collect();
        let precise =
            crate::sema::qualifiers::precise_redeclarations(&unit, precise_redeclarations);
        let interface = crate::link::interface::interface(
            &unit,
            &renames,
            &resolution,
            &precise,
            stage,
            version.is_es(),
        );
        ProgramShader {
            path,
            shown,
            stage,
            version,
            file,
            unit,
            renames,
            resolution,
            calls,
            writes,
            used,
            interface,
        }
    }

    /// The interface facts of a global outside blocks, by symbol index.
    pub fn global(&self, symbol: usize) -> Option<&crate::link::interface::Global> {
        self.interface.globals.get(&symbol)
    }
}

/// Whether two types, each read in its own shader, are the same type: struct
/// types must have the same name and the same members, in order, with the
/// same names and types, recursively (GLSL 4.60 §4.2 "Scoping": "structures
/// must have the same name, sequence of type names, and type definitions, and
/// member names"; ESSL 1.00 §11.4 L0001). `None` when glint cannot tell.
pub fn same_type(a: &ProgramShader, ta: &Ty, b: &ProgramShader, tb: &Ty) -> Option<bool> {
    same_type_at(a, ta, b, tb, 0)
}

fn same_type_at(
    a: &ProgramShader,
    ta: &Ty,
    b: &ProgramShader,
    tb: &Ty,
    depth: usize,
) -> Option<bool> {
    if !ta.is_known() || !tb.is_known() || depth > 16 {
        return None;
    }
    match (ta, tb) {
        (Ty::Array(ea, na), Ty::Array(eb, nb)) => {
            if na.is_some() && nb.is_some() && na != nb {
                return Some(false);
            }
            same_type_at(a, ea, b, eb, depth + 1)
        }
        (Ty::Named(na), Ty::Named(nb)) => {
            if na != nb {
                return Some(false);
            }
            let (Some(ma), Some(mb)) = (a.interface.structs.get(na), b.interface.structs.get(nb))
            else {
                return Some(true);
            };
            if ma.len() != mb.len() {
                return Some(false);
            }
            let mut known = true;
            for (x, y) in ma.iter().zip(mb) {
                if x.name != y.name {
                    return Some(false);
                }
                match same_type_at(a, &x.ty, b, &y.ty, depth + 1) {
                    Some(false) => return Some(false),
                    None => known = false,
                    Some(true) => {}
                }
            }
            known.then_some(true)
        }
        _ => Some(ta == tb),
    }
}

/// Runs every program rule, then applies the selection and severities of the
/// file each diagnostic points into.
pub fn run(context: &ProgramContext<'_>) -> Vec<Diagnostic> {
    let mut found = Vec::new();
    // With a shader missing, what the others lack or leave unread says
    // nothing: only `unlinkable-shader` is reported.
    let whole = context.unlinkable.is_empty();
    for rule in RULES {
        if let Check::Program(check) = rule.check {
            if whole || rule.code == "GL0700" {
                check(context, &mut found);
            }
        }
    }
    // Each file's suppression comments, scanned once.
    let mut suppressions: std::collections::HashMap<u32, super::suppression::FileSuppressions> =
        std::collections::HashMap::new();
    let mut kept: Vec<Diagnostic> = found
        .into_iter()
        .filter_map(|mut d| {
            let path = &context.sources.get(d.span.file).path;
            let selection = context.settings.selection_for(path);
            if !selection.enabled(d.rule) {
                return None;
            }
            d.severity = selection.severity(d.rule);
            // `// glint-disable-next-line GL0707` in the shader it points into.
            let file = suppressions.entry(d.span.file).or_insert_with(|| {
                super::suppression::FileSuppressions::new(&context.sources.get(d.span.file).text)
            });
            if file.suppresses(d.span.start as usize, &d) {
                return None;
            }
            Some(d)
        })
        .collect();
    kept.sort_by(|a, b| {
        (a.span.file, a.span.start, a.rule.code, &a.message).cmp(&(
            b.span.file,
            b.span.start,
            b.rule.code,
            &b.message,
        ))
    });
    kept
}

/// `a`, `b` and `c` as "`a`, `b` and `c`".
pub fn listing(names: &[String]) -> String {
    let quoted: Vec<String> = names.iter().map(|n| format!("`{n}`")).collect();
    match quoted.len() {
        0 => String::new(),
        1 => quoted[0].clone(),
        n => format!("{} and {}", quoted[..n - 1].join(", "), quoted[n - 1]),
    }
}
