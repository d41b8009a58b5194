//! `glint link`: the checks that need a whole program. A program is the set of
//! shaders given together; each file's stage comes from the usual rules. The
//! checks: one `main` per stage, every called prototype defined by a shader of
//! its stage, no function defined twice in a stage, the interfaces between
//! consecutive stages matched by name, and `gl_Position` written by the last
//! vertex-processing stage.

use std::collections::{BTreeMap, BTreeSet};
use std::path::PathBuf;

use glsl_lang::visitor::{Host, Visit, Visitor};

use crate::lint::{check_source, Input, Settings, Verdict};
use crate::sema::resolve::{node_span, parameter_types, Resolution, SymbolKind};
use crate::sema::types::Ty;
use crate::syntax::keywords::Renames;
use crate::syntax::{ast, SourceFile, Span, Stage};

#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Level {
    Warning,
    Error,
}

#[derive(Debug, Clone)]
pub struct LinkDiagnostic {
    pub level: Level,
    pub message: String,
    /// `file:line:column` where it applies, when one place does.
    pub at: Option<String>,
    pub notes: Vec<String>,
}

#[derive(Debug, Clone, Default)]
pub struct LinkReport {
    pub files: Vec<PathBuf>,
    pub diagnostics: Vec<LinkDiagnostic>,
}

impl LinkReport {
    pub fn errors(&self) -> usize {
        self.diagnostics
            .iter()
            .filter(|d| d.level == Level::Error)
            .count()
    }
}

struct Shader {
    shown: String,
    stage: Stage,
    version: u16,
    source: SourceFile,
    unit: ast::TranslationUnit,
    renames: Renames,
    resolution: Resolution,
}

impl Shader {
    fn at(&self, span: Span) -> String {
        let position = self.source.line_col(span.start as usize);
        format!("{}:{}:{}", self.shown, position.line, position.column)
    }
}

/// Names of the functions a shader calls.
struct Calls<'a> {
    renames: &'a Renames,
    names: BTreeSet<String>,
    writes: BTreeSet<String>,
}

impl Visitor for Calls<'_> {
    fn visit_expr(&mut self, expr: &ast::Expr) -> Visit {
        match &expr.content {
            ast::ExprData::FunCall(function, _) => {
                if let ast::FunIdentifierData::Expr(callee) = &function.content {
                    if let ast::ExprData::Variable(name) = &callee.content {
                        self.names.insert(self.renames.original(&name.0).to_owned());
                    }
                }
            }
            ast::ExprData::Assignment(target, _, _) => {
                if let Some(name) = crate::sema::resolve::root_variable(target) {
                    self.writes
                        .insert(self.renames.original(&name.0).to_owned());
                }
            }
            _ => {}
        }
        Visit::Children
    }
}

/// Function definitions of a stage by name and parameter types, with where.
type Definitions<'a> = BTreeMap<(String, Vec<String>), Vec<(&'a Shader, Span)>>;

const ORDER: [Stage; 5] = [
    Stage::Vertex,
    Stage::TessControl,
    Stage::TessEvaluation,
    Stage::Geometry,
    Stage::Fragment,
];

/// Global interface variables of a shader: (name, type, span), inputs or outputs.
fn interface(shader: &Shader, outputs: bool) -> Vec<(String, Ty, Span)> {
    let r = &shader.resolution;
    let mut found = Vec::new();
    for (index, symbol) in r.symbols.iter().enumerate() {
        if symbol.depth != 0
            || symbol.kind != SymbolKind::Variable
            || symbol.name.starts_with("gl_")
        {
            continue;
        }
        let Some(storage) = r.storage.get(&index) else {
            continue;
        };
        let is = match *storage {
            "out" => outputs,
            "in" => !outputs,
            // `varying` is the vertex stage's output and the fragment stage's input.
            "varying" => match shader.stage {
                Stage::Vertex => outputs,
                Stage::Fragment => !outputs,
                _ => outputs != matches!(symbol.ty, Ty::Array(..)),
            },
            _ => false,
        };
        if is {
            // A block instance matches by its block name (GLSL 4.60 §4.3.9), not its instance name.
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
            match block {
                Some(name) => found.push((format!("block {name}"), Ty::Named(name), symbol.span)),
                None => found.push((symbol.name.clone(), symbol.ty.clone(), symbol.span)),
            }
        }
    }
    found
}

/// The type without the per-vertex array of tessellation and geometry interfaces.
fn per_vertex(ty: &Ty, stage: Stage, outputs: bool, patch: bool) -> Ty {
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

pub fn link(inputs: &[Input], settings: &Settings) -> LinkReport {
    let mut report = LinkReport {
        files: inputs.iter().map(|i| i.path.clone()).collect(),
        ..LinkReport::default()
    };
    let mut shaders = Vec::new();
    for input in inputs {
        let shown = crate::syntax::parse::shown_path(&input.path);
        let checked = check_source(input, settings);
        let Some(first) = checked.first() else {
            continue;
        };
        if first.verdict == Verdict::Reject {
            report.diagnostics.push(LinkDiagnostic {
                level: Level::Error,
                message: format!("`{shown}` does not compile, so the program cannot link"),
                at: None,
                notes: vec!["`glint check` on the file shows why".into()],
            });
            continue;
        }
        let Some(stage) = first.stage else {
            report.diagnostics.push(LinkDiagnostic {
                level: Level::Error,
                message: format!("the stage of `{shown}` is unknown"),
                at: None,
                notes: vec![
                    "give it a stage extension, `#pragma shader_stage(...)`, or `--stage`".into(),
                ],
            });
            continue;
        };
        let Some((parsed, resolution)) = crate::lint::engine::analysis(input, settings) else {
            continue;
        };
        let Some(unit) = parsed.unit.clone() else {
            continue;
        };
        shaders.push(Shader {
            shown,
            stage,
            version: first.version.number,
            source: first.sources.main().clone(),
            unit,
            renames: parsed.renames,
            resolution,
        });
    }
    let push = |report: &mut LinkReport,
                level,
                message: String,
                at: Option<String>,
                notes: Vec<String>| {
        report.diagnostics.push(LinkDiagnostic {
            level,
            message,
            at,
            notes,
        });
    };

    let stages: BTreeSet<Stage> = shaders.iter().map(|s| s.stage).collect();
    for stage in &stages {
        let of_stage: Vec<&Shader> = shaders.iter().filter(|s| s.stage == *stage).collect();
        // Definitions and prototypes, by name and parameter types.
        let mut definitions: Definitions<'_> = BTreeMap::new();
        let mut prototypes: Vec<(&Shader, String, Vec<String>, Span)> = Vec::new();
        for shader in &of_stage {
            for external in &shader.unit.0 {
                match &external.content {
                    ast::ExternalDeclarationData::FunctionDefinition(f) => {
                        let name = shader.renames.original(&f.prototype.name.0).to_owned();
                        definitions
                            .entry((name, parameter_types(&f.prototype)))
                            .or_default()
                            .push((shader, node_span(&f.prototype.name)));
                    }
                    ast::ExternalDeclarationData::Declaration(d) => {
                        if let ast::DeclarationData::FunctionPrototype(p) = &d.content {
                            let name = shader.renames.original(&p.name.0).to_owned();
                            prototypes.push((shader, name, parameter_types(p), node_span(&p.name)));
                        }
                    }
                    _ => {}
                }
            }
        }
        let mains: Vec<&(&Shader, Span)> = definitions
            .iter()
            .filter(|((name, _), _)| name == "main")
            .flat_map(|(_, v)| v)
            .collect();
        match mains.len() {
            0 => push(
                &mut report,
                Level::Error,
                format!("the {} stage has no `main`", stage.name()),
                None,
                vec![format!(
                    "its shaders: {}",
                    of_stage
                        .iter()
                        .map(|s| format!("`{}`", s.shown))
                        .collect::<Vec<_>>()
                        .join(", ")
                )],
            ),
            1 => {}
            _ => push(
                &mut report,
                Level::Error,
                format!(
                    "the {} stage defines `main` {} times",
                    stage.name(),
                    mains.len()
                ),
                Some(mains[1].0.at(mains[1].1)),
                mains
                    .iter()
                    .map(|(s, span)| format!("`main` is defined at {}", s.at(*span)))
                    .collect(),
            ),
        }
        for ((name, params), places) in &definitions {
            if places.len() > 1 && name != "main" {
                push(
                    &mut report,
                    Level::Error,
                    format!(
                        "`{name}({})` is defined {} times in the {} stage",
                        params.join(", "),
                        places.len(),
                        stage.name()
                    ),
                    Some(places[1].0.at(places[1].1)),
                    places
                        .iter()
                        .map(|(s, span)| format!("defined at {}", s.at(*span)))
                        .collect(),
                );
            }
        }
        for (shader, name, params, span) in &prototypes {
            if definitions.contains_key(&(name.clone(), params.clone())) {
                continue;
            }
            let mut calls = Calls {
                renames: &shader.renames,
                names: BTreeSet::new(),
                writes: BTreeSet::new(),
            };
            shader.unit.visit(&mut calls);
            if !calls.names.contains(name) {
                continue;
            }
            let others: Vec<String> = definitions
                .iter()
                .filter(|((n, _), _)| n == name)
                .flat_map(|((n, p), places)| {
                    places.iter().map(move |(s, _)| {
                        format!("`{}` defines only `{n}({})`", s.shown, p.join(", "))
                    })
                })
                .collect();
            let mut notes = if others.is_empty() {
                vec![format!(
                    "no shader of the {} stage defines `{name}`",
                    stage.name()
                )]
            } else {
                others
            };
            notes.push(
                "link the shader that defines it, or make the prototype match the definition"
                    .into(),
            );
            push(
                &mut report,
                Level::Error,
                format!(
                    "`{name}({})` is called but never defined",
                    params.join(", ")
                ),
                Some(shader.at(*span)),
                notes,
            );
        }
    }

    // Interfaces between consecutive stages.
    let present: Vec<Stage> = ORDER
        .iter()
        .copied()
        .filter(|s| stages.contains(s))
        .collect();
    for pair in present.windows(2) {
        let (producer, consumer) = (pair[0], pair[1]);
        let outputs: Vec<(String, Ty, Span, &Shader)> = shaders
            .iter()
            .filter(|s| s.stage == producer)
            .flat_map(|s| {
                interface(s, true)
                    .into_iter()
                    .map(move |(n, t, sp)| (n, t, sp, s))
            })
            .collect();
        let inputs: Vec<(String, Ty, Span, &Shader)> = shaders
            .iter()
            .filter(|s| s.stage == consumer)
            .flat_map(|s| {
                interface(s, false)
                    .into_iter()
                    .map(move |(n, t, sp)| (n, t, sp, s))
            })
            .collect();
        for (name, ty, span, shader) in &inputs {
            match outputs.iter().find(|o| o.0 == *name) {
                None => push(
                    &mut report,
                    Level::Error,
                    format!(
                        "the {} input `{name}` has no matching {} output",
                        consumer.name(),
                        producer.name()
                    ),
                    Some(shader.at(*span)),
                    vec![format!(
                        "no shader of the {} stage declares an output `{name}`",
                        producer.name()
                    )],
                ),
                Some((_, out_ty, out_span, out_shader)) => {
                    let index = shader
                        .resolution
                        .symbols
                        .iter()
                        .position(|s| s.span == *span);
                    let patch = index.is_some_and(|i| shader.resolution.patch.contains(&i));
                    let a = per_vertex(out_ty, producer, true, patch);
                    let b = per_vertex(ty, consumer, false, patch);
                    if a.is_known() && b.is_known() && a != b {
                        push(
                            &mut report,
                            Level::Error,
                            format!("`{name}` is a `{a}` output but a `{b}` input"),
                            Some(shader.at(*span)),
                            vec![format!(
                                "the output is declared at {}",
                                out_shader.at(*out_span)
                            )],
                        );
                    }
                }
            }
        }
        for (name, _, span, shader) in &outputs {
            if !inputs.iter().any(|i| i.0 == *name) {
                push(
                    &mut report,
                    Level::Warning,
                    format!(
                        "the {} output `{name}` is never read by the {} stage",
                        producer.name(),
                        consumer.name()
                    ),
                    Some(shader.at(*span)),
                    vec!["it costs interpolation and varying space for nothing".into()],
                );
            }
        }
    }

    // gl_Position from the last vertex-processing stage.
    if let Some(last) = present
        .iter()
        .rev()
        .copied()
        .find(|s| *s != Stage::Fragment && *s != Stage::TessControl)
    {
        let shaders_of: Vec<&Shader> = shaders.iter().filter(|s| s.stage == last).collect();
        let writes = shaders_of.iter().any(|s| {
            let mut calls = Calls {
                renames: &s.renames,
                names: BTreeSet::new(),
                writes: BTreeSet::new(),
            };
            s.unit.visit(&mut calls);
            calls.writes.contains("gl_Position")
        });
        if !writes && !shaders_of.is_empty() {
            let version = shaders_of.iter().map(|s| s.version).min().unwrap_or(110);
            let required = version <= 130 && last == Stage::Vertex;
            push(
                &mut report,
                if required {
                    Level::Error
                } else {
                    Level::Warning
                },
                format!(
                    "no shader of the {} stage writes `gl_Position`",
                    last.name()
                ),
                None,
                vec![if required {
                    format!(
                        "GLSL {}.{:02} §7.1: a vertex shader must write `gl_Position`",
                        version / 100,
                        version % 100
                    )
                } else {
                    "the position is undefined (GLSL 1.40 and later §7.1)".into()
                }],
            );
        }
    }
    report
}

/// The report as text.
pub fn render(report: &LinkReport) -> String {
    let mut out = String::new();
    for d in &report.diagnostics {
        let level = match d.level {
            Level::Error => "error",
            Level::Warning => "warning",
        };
        out.push_str(&format!("{level}: {}\n", d.message));
        if let Some(at) = &d.at {
            out.push_str(&format!("  --> {at}\n"));
        }
        for note in &d.notes {
            out.push_str(&format!("  = note: {note}\n"));
        }
    }
    let names: Vec<String> = report
        .files
        .iter()
        .map(|f| crate::syntax::parse::shown_path(f))
        .collect();
    out.push_str(&format!(
        "linked {}: {} error{}, {} warning{}\n",
        names.join(" + "),
        report.errors(),
        if report.errors() == 1 { "" } else { "s" },
        report.diagnostics.len() - report.errors(),
        if report.diagnostics.len() - report.errors() == 1 {
            ""
        } else {
            "s"
        },
    ));
    out
}
