//! `glint migrate`: rewrite a GLSL 1.10/1.20 program (its vertex and fragment
//! shaders together) for a core version, and report what the application must
//! now supply. What replaces each builtin comes from `rules/migrations.toml`
//! and `rules/deprecations.toml`; what the target version lacks, from the
//! builtin tables. Every migrated shader is checked again by glint at the
//! target version; a program that would not come out clean is left untouched,
//! with the reason. The migrated program is linked again with the program
//! rules (`link`), and written only if it links clean.

use std::collections::{BTreeMap, BTreeSet, HashMap};
use std::path::PathBuf;

use glsl_lang::visitor::{Host, Visit, Visitor};

mod spaces;
mod text;

use crate::lint::diagnostic::Edit;
use crate::lint::{check_source, Input, Settings, Verdict};
use crate::sema::builtins::{builtins, Lookup, MigrationRow, Target};
use crate::sema::resolve::{node_span, UseKind};
use crate::sema::version::{Profile, ShaderVersion, VersionSource};
use crate::syntax::keywords::Renames;
use crate::syntax::{ast, directives, Span, Stage};

#[derive(Debug, Clone)]
pub struct Options {
    /// The target version (`400`).
    pub to: u16,
    /// `core` (default) or `compatibility`.
    pub profile: Profile,
    /// Prefix of the names migration declares.
    pub prefix: String,
    /// For EXT/ARB_geometry_shader4 shaders: the input primitive (inferred from
    /// the input array sizes when absent), the output primitive (which the
    /// application used to set), and `max_vertices` (inferred from a static
    /// count of `EmitVertex()` calls when absent).
    pub geometry_input: Option<String>,
    pub geometry_output: Option<String>,
    pub max_vertices: Option<u32>,
    /// Clamp the colour outputs to [0, 1] in the shader, as fixed-function
    /// vertex colour clamping (`GL_CLAMP_VERTEX_COLOR`, on by default) did.
    pub clamp_colors: bool,
    /// The colour builtins (`gl_FrontColor`...) the application shaded flat
    /// (`glShadeModel(GL_FLAT)`): their new outputs and inputs get `flat`.
    pub flat: Vec<String>,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            to: 400,
            profile: Profile::Core,
            prefix: "glint_".into(),
            geometry_input: None,
            geometry_output: None,
            max_vertices: None,
            clamp_colors: false,
            flat: Vec::new(),
        }
    }
}

/// One file of a migrated program.
#[derive(Debug, Clone)]
pub struct FileResult {
    pub path: PathBuf,
    pub stage: Option<Stage>,
    pub before: String,
    /// The migrated text, unless the program could not be migrated.
    pub after: Option<String>,
}

/// What the application must now do.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct HostReport {
    /// (name, GLSL type, what to set it to)
    pub uniforms: Vec<(String, String, String)>,
    /// (name, location, what it carries)
    pub attributes: Vec<(String, u32, String)>,
    /// (name, location, what it is)
    pub outputs: Vec<(String, u32, String)>,
    /// (old name, new name): names of the program that are keywords at the target.
    pub renamed: Vec<(String, String)>,
    pub notes: Vec<String>,
}

#[derive(Debug, Clone)]
pub struct ProgramResult {
    pub files: Vec<FileResult>,
    pub host: HostReport,
    /// Why the program was left untouched, if it was.
    pub refused: Option<String>,
}

/// What one file uses, from its tree.
#[derive(Default)]
struct Usage {
    /// Builtin uses left unresolved: (name, span, kind).
    uses: Vec<(String, Span, UseKind)>,
    /// Largest constant index per array builtin; `None` when indexed with a variable.
    indices: HashMap<String, Option<u32>>,
    /// Struct fields read per struct builtin.
    fields: HashMap<String, BTreeSet<String>>,
    /// `gl_FragData[n]` expressions: (whole expression, n).
    frag_data: Vec<(Span, Option<u32>)>,
    /// Calls to the `shadow*` functions: (name span, call span).
    shadow_calls: Vec<(Span, Span)>,
    /// `ftransform()` calls.
    ftransform: Vec<Span>,
    /// The names of `EmitVertex()` calls.
    emits: Vec<Span>,
    /// `attribute` / `varying` qualifier spans.
    qualifiers: Vec<(&'static str, Span)>,
    /// Builtins written (for gl_FrontColor / gl_BackColor).
    written: BTreeSet<String>,
    /// `name[index]` on builtins: (name, name span, whole expression span).
    brackets: Vec<(String, Span, Span)>,
}

struct Collector<'a> {
    renames: &'a Renames,
    usage: &'a mut Usage,
}

impl Visitor for Collector<'_> {
    fn visit_expr(&mut self, expr: &ast::Expr) -> Visit {
        match &expr.content {
            ast::ExprData::Bracket(base, index) => {
                if let ast::ExprData::Variable(variable) = &base.content {
                    let name = self.renames.original(&variable.0).to_owned();
                    if name.starts_with("gl_") {
                        self.usage.brackets.push((
                            name.clone(),
                            node_span(variable),
                            node_span(expr),
                        ));
                    }
                    let constant = match index.content {
                        ast::ExprData::IntConst(n) if n >= 0 => Some(n as u32),
                        ast::ExprData::UIntConst(n) => Some(n),
                        _ => None,
                    };
                    if name == "gl_FragData" {
                        self.usage.frag_data.push((node_span(expr), constant));
                    }
                    let entry = self.usage.indices.entry(name).or_insert(Some(0));
                    *entry = match (*entry, constant) {
                        (Some(a), Some(b)) => Some(a.max(b)),
                        _ => None,
                    };
                }
            }
            ast::ExprData::Dot(base, field) => {
                // A field of the builtin itself (`gl_LightSource[i].position`), not of a field.
                let mut inner = &**base;
                while let ast::ExprData::Bracket(array, _) = &inner.content {
                    inner = array;
                }
                let direct = match &inner.content {
                    ast::ExprData::Variable(name) => {
                        Some((self.renames.original(&name.0).to_owned(), inner))
                    }
                    _ => None,
                };
                if let Some((name, _)) = direct {
                    if name.starts_with("gl_") {
                        self.usage
                            .fields
                            .entry(name)
                            .or_default()
                            .insert(self.renames.original(&field.0).to_owned());
                    }
                }
            }
            ast::ExprData::FunCall(function, _) => {
                if let ast::FunIdentifierData::Expr(callee) = &function.content {
                    if let ast::ExprData::Variable(name) = &callee.content {
                        let original = self.renames.original(&name.0);
                        if original.starts_with("shadow") {
                            self.usage
                                .shadow_calls
                                .push((node_span(name), node_span(expr)));
                        } else if original == "ftransform" {
                            self.usage.ftransform.push(node_span(expr));
                        } else if original == "EmitVertex" {
                            self.usage.emits.push(node_span(name));
                        }
                    }
                }
            }
            ast::ExprData::Assignment(target, _, _) => {
                if let Some(name) = crate::sema::resolve::root_variable(target) {
                    self.usage
                        .written
                        .insert(self.renames.original(&name.0).to_owned());
                }
            }
            _ => {}
        }
        Visit::Children
    }

    fn visit_type_qualifier_spec(&mut self, spec: &ast::TypeQualifierSpec) -> Visit {
        if let ast::TypeQualifierSpecData::Storage(storage) = &spec.content {
            match storage.content {
                ast::StorageQualifierData::Attribute => {
                    self.usage.qualifiers.push(("attribute", node_span(spec)))
                }
                ast::StorageQualifierData::Varying => {
                    self.usage.qualifiers.push(("varying", node_span(spec)))
                }
                _ => {}
            }
        }
        Visit::Children
    }
}

/// The fixed-function colour outputs (`color = true` in `rules/migrations.toml`).
fn color_builtins() -> BTreeSet<&'static str> {
    builtins()
        .migrations
        .iter()
        .filter(|row| row.color)
        .map(|row| row.name.as_str())
        .collect()
}

fn migration_row(name: &str, stage: Option<Stage>) -> Option<&'static MigrationRow> {
    let stage_name = match stage {
        Some(Stage::Vertex) => "vertex",
        Some(Stage::Fragment) => "fragment",
        Some(Stage::Geometry) => "geometry",
        _ => "other",
    };
    builtins()
        .migrations
        .iter()
        .find(|row| row.name == name && (row.stage == stage_name || row.stage == "any"))
}

/// The type of field `field` of builtin struct `ty`, from the tables.
fn field_type(ty: &str, field: &str) -> Option<String> {
    builtins()
        .structs
        .iter()
        .find(|s| s.name == ty)?
        .fields
        .iter()
        .find(|f| f.name == field)
        .map(|f| f.ty.clone())
}

/// The EXT/ARB_geometry_shader4 `#extension` lines of a shader.
fn legacy_geometry_lines(scan: &directives::DirectiveScan) -> Vec<Span> {
    scan.extensions
        .iter()
        .filter(|e| !e.masked)
        .filter(|e| {
            e.name
                .as_ref()
                .and_then(|n| builtins().deprecation(&n.text))
                .is_some_and(|d| d.kind == "extension")
        })
        .map(|e| e.span)
        .collect()
}

/// The input primitive whose vertex count is the size of every sized `in` array.
fn input_primitive(unit: &ast::TranslationUnit) -> Option<&'static str> {
    let mut sizes = BTreeSet::new();
    for external in &unit.0 {
        let ast::ExternalDeclarationData::Declaration(declaration) = &external.content else {
            continue;
        };
        let ast::DeclarationData::InitDeclaratorList(list) = &declaration.content else {
            continue;
        };
        let input = list.head.ty.qualifier.as_ref().is_some_and(|q| {
            q.qualifiers.iter().any(|spec| {
                matches!(&spec.content, ast::TypeQualifierSpecData::Storage(s)
                    if matches!(s.content, ast::StorageQualifierData::In))
            })
        });
        let arrays = list
            .head
            .array_specifier
            .iter()
            .chain(list.tail.iter().filter_map(|t| t.ident.array_spec.as_ref()));
        for array in arrays.filter(|_| input) {
            if let Some(ast::ArraySpecifierDimensionData::ExplicitlySized(size)) =
                array.dimensions.first().map(|d| &d.content)
            {
                if let ast::ExprData::IntConst(n) = size.content {
                    sizes.insert(n);
                }
            }
        }
    }
    let mut sizes = sizes.into_iter();
    let (Some(size), None) = (sizes.next(), sizes.next()) else {
        return None;
    };
    crate::sema::emits::primitive_with(size)
}

/// `layout(location = N)` on this storage (`in`, `out`) where the target has it
/// (`rules/layout.toml`); `""` where it does not, so that the application binds
/// by name instead.
fn location_layout(target: &Target<'_>, storage: &str, location: u32) -> String {
    let legal = builtins().layouts.iter().any(|row| {
        row.name == "location"
            && row.positions.iter().any(|p| p == storage)
            && row.presence.available(target).is_ok()
            && !row.vulkan_only
    });
    if legal {
        format!("layout(location = {location}) ")
    } else {
        String::new()
    }
}

/// Migrates the shaders of one program.
pub fn migrate_program(inputs: &[Input], settings: &Settings, options: &Options) -> ProgramResult {
    let refuse = |files: Vec<FileResult>, why: String| ProgramResult {
        files,
        host: HostReport::default(),
        refused: Some(why),
    };
    let mut files: Vec<FileResult> = inputs
        .iter()
        .map(|input| FileResult {
            path: input.path.clone(),
            stage: None,
            before: String::from_utf8_lossy(&input.bytes).into_owned(),
            after: None,
        })
        .collect();
    let p = &options.prefix;
    let colors = color_builtins();
    if let Some(unknown) = options
        .flat
        .iter()
        .find(|name| !colors.contains(name.as_str()))
    {
        let list: Vec<String> = colors.iter().map(|c| format!("`{c}`")).collect();
        return refuse(
            files,
            format!(
                "`--flat {unknown}`: `glShadeModel` shaded only the colours ({})",
                list.join(", ")
            ),
        );
    }

    // Names that are keywords at the target are renamed first, in every file
    // alike (a varying keeps matching its other half), and the renamed text
    // is what the rest of the migration reads.
    let versions: Vec<u16> = files
        .iter()
        .map(|file| {
            directives::scan(0, &file.before)
                .version
                .as_ref()
                .and_then(|v| v.number.as_ref())
                .and_then(|n| n.text.parse::<u16>().ok())
                .unwrap_or(settings.default_version.0)
        })
        .collect();
    let sources: Vec<(&str, u16)> = files
        .iter()
        .zip(&versions)
        .map(|(file, version)| (file.before.as_str(), *version))
        .collect();
    let mut host = HostReport::default();
    for word in text::keyword_collisions(&sources, options.to) {
        let mut new = format!("{p}{word}");
        while files
            .iter()
            .any(|f| text::identifiers(&f.before).iter().any(|(_, w)| *w == new))
        {
            new.push('_');
        }
        host.renamed.push((word, new));
    }
    let renamed_inputs: Vec<Input> = inputs
        .iter()
        .map(|input| Input {
            bytes: text::rename_words(&String::from_utf8_lossy(&input.bytes), &host.renamed)
                .into_bytes(),
            ..input.clone()
        })
        .collect();
    let inputs = &renamed_inputs[..];
    let texts: Vec<String> = inputs
        .iter()
        .map(|input| String::from_utf8_lossy(&input.bytes).into_owned())
        .collect();

    // Analyse every file first: the program is migrated whole, or not at all.
    let mut analysed = Vec::new();
    for (index, input) in inputs.iter().enumerate() {
        let shown = crate::syntax::parse::shown_path(&input.path);
        let reports = check_source(input, settings);
        let Some(report) = reports.first() else {
            return refuse(files, format!("`{shown}` could not be read"));
        };
        files[index].stage = report.stage;
        if report.verdict == Verdict::Reject {
            let first = report
                .diagnostics
                .iter()
                .find(|d| d.rejects())
                .map_or(String::new(), |d| format!(": {}", d.message));
            return refuse(
                files,
                format!("`{shown}` is not valid as written{first}; fix it first"),
            );
        }
        let Some((parsed, resolution)) = crate::lint::engine::analysis(input, settings) else {
            return refuse(files, format!("`{shown}` does not parse"));
        };
        let mut usage = Usage::default();
        if let Some(unit) = &parsed.unit {
            unit.visit(&mut Collector {
                renames: &parsed.renames,
                usage: &mut usage,
            });
        }
        usage.uses = resolution
            .unresolved
            .iter()
            .map(|u| (u.name.clone(), u.span, u.kind))
            .collect();
        analysed.push((report.stage, parsed, usage));
    }

    let core = ShaderVersion {
        number: options.to,
        profile: options.profile,
        source: VersionSource::Directive,
    };
    // Program-wide sizes of the arrays that cross stages.
    let mut tex_coords: Option<u32> = Some(0);
    for (_, _, usage) in &analysed {
        if let Some(index) = usage.indices.get("gl_TexCoord") {
            tex_coords = match (tex_coords, index) {
                (Some(a), Some(b)) => Some(a.max(*b)),
                _ => None,
            };
        }
    }
    let tex_coord_size = tex_coords.map_or(8, |n| n + 1);
    let back_color = analysed
        .iter()
        .any(|(stage, _, u)| *stage != Some(Stage::Fragment) && u.written.contains("gl_BackColor"));
    let has_geometry = analysed
        .iter()
        .any(|(stage, _, _)| *stage == Some(Stage::Geometry));

    let mut uniforms_seen = BTreeSet::new();
    let mut next_attribute = 0u32;
    let mut attribute_locations: BTreeMap<String, u32> = BTreeMap::new();
    // Fixed-function attribute 0 was the position (glVertex, OpenGL 3.1
    // compatibility §2.7): its new input keeps location 0, whichever
    // attribute the shader reads first.
    let position_migrated = options.profile != Profile::Compatibility
        && analysed.iter().any(|(stage, _, usage)| {
            *stage == Some(Stage::Vertex)
                && (!usage.ftransform.is_empty()
                    || usage.uses.iter().any(|(name, _, _)| name == "gl_Vertex"))
        });
    if let Some(row) = migration_row("gl_Vertex", Some(Stage::Vertex)).filter(|_| position_migrated)
    {
        attribute_locations.insert(format!("{}{}", options.prefix, row.rename), 0);
        next_attribute = 1;
    }
    let mut results = Vec::new();
    // Colour outputs written: (file, builtin, new name, stage).
    let mut colors_written: Vec<(String, String, String, Option<Stage>)> = Vec::new();
    for (index, (stage, parsed, usage)) in analysed.iter().enumerate() {
        let input = &inputs[index];
        let text = &texts[index];
        let shown = crate::syntax::parse::shown_path(&input.path);
        let scan = directives::scan(0, text);
        // The migrated shader no longer enables EXT/ARB_geometry_shader4, nor
        // the extensions that are core at the target.
        let core_at_target = |name: &str| {
            crate::sema::tables::tables()
                .extension(name)
                .and_then(|row| row.core_in)
                .is_some_and(|v| v <= options.to)
        };
        let enabled: std::collections::HashSet<String> = scan
            .enabled_extensions()
            .into_iter()
            .filter(|e| {
                builtins()
                    .deprecation(e)
                    .is_none_or(|d| d.kind != "extension")
                    && !core_at_target(e)
            })
            .collect();
        let declared_version = scan
            .version
            .as_ref()
            .and_then(|v| v.number.as_ref())
            .and_then(|n| n.text.parse::<u16>().ok())
            .unwrap_or(110);
        let file_version = ShaderVersion {
            number: core.number.max(declared_version),
            ..core
        };
        let target = Target {
            version: file_version,
            stage: *stage,
            extensions: &enabled,
            arb_compatibility: false,
        };
        let mut edits = Vec::new();
        let mut declarations: Vec<String> = Vec::new();
        let mut declared: BTreeSet<String> = BTreeSet::new();

        // EXT/ARB_geometry_shader4 → the GLSL 1.50 form.
        let legacy_lines = legacy_geometry_lines(&scan);
        let legacy = *stage == Some(Stage::Geometry) && !legacy_lines.is_empty();
        // No stage of the migrated program enables EXT/ARB_geometry_shader4,
        // nor an extension that is core at the target: those lines go, each
        // with its line break.
        let mut dropped: Vec<Span> = legacy_lines.clone();
        for extension in scan.extensions.iter().filter(|e| !e.masked) {
            let Some(name) = extension.name.as_ref().map(|n| n.text.as_str()) else {
                continue;
            };
            if legacy_lines.contains(&extension.span) || !core_at_target(name) {
                continue;
            }
            dropped.push(extension.span);
            host.notes.push(format!(
                "`{shown}`: `{name}` is core in GLSL {}, so its `#extension` line was removed",
                options.to
            ));
        }
        for span in &dropped {
            let mut end = span.end as usize;
            if text[end..].starts_with("\r\n") {
                end += 2;
            } else if text[end..].starts_with('\n') {
                end += 1;
            }
            edits.push(Edit {
                span: Span::new(0, span.start as usize, end),
                replacement: String::new(),
            });
        }
        if legacy {
            let Some(unit) = parsed.unit.as_ref() else {
                return refuse(files, format!("`{shown}` does not parse"));
            };
            let input = options
                .geometry_input
                .clone()
                .or_else(|| input_primitive(unit).map(str::to_owned));
            let Some(input) = input else {
                return refuse(files, format!("`{shown}`: the input primitive cannot be told from the input arrays; give `--geometry-input points|lines|lines_adjacency|triangles|triangles_adjacency`"));
            };
            let Some(output) = options.geometry_output.clone() else {
                return refuse(files, format!("`{shown}`: the output primitive was set by the application; give `--geometry-output points|line_strip|triangle_strip`"));
            };
            let vertices_in = crate::sema::emits::primitive_vertices(&input);
            let Some(max) = options
                .max_vertices
                .or_else(|| crate::sema::emits::emit_bound(unit, &parsed.renames, vertices_in))
            else {
                return refuse(files, format!("`{shown}`: the number of EmitVertex() calls has no static bound; give `--max-vertices N`"));
            };
            declarations.push(format!("layout({input}) in;"));
            declarations.push(format!("layout({output}, max_vertices = {max}) out;"));
            host.notes.push(format!("`{shown}`: the geometry parameters the application set with glProgramParameteriEXT (input {input}, output {output}, {max} vertices) are now declared in the shader; remove those calls"));
            for (name, name_span, whole) in &usage.brackets {
                if let Some(row) =
                    migration_row(name, *stage).filter(|r| r.becomes == "per-vertex-member")
                {
                    edits.push(Edit {
                        span: *name_span,
                        replacement: "gl_in".into(),
                    });
                    edits.push(Edit {
                        span: Span::new(0, whole.end as usize, whole.end as usize),
                        replacement: format!(".{}", row.rename),
                    });
                }
            }
        }

        // #version first; the declarations after the leading `#extension` block.
        let version_line = options.profile.name();
        let directive = if options.to >= 150 {
            format!("#version {} {version_line}", options.to)
        } else {
            format!("#version {}", options.to)
        };
        let after_extensions = scan
            .extensions
            .iter()
            .filter(|e| !e.after_code && !dropped.contains(&e.span))
            .map(|e| e.span.end as usize)
            .max();
        let insert_at = match &scan.version {
            Some(version) => {
                // Never lower a version: a shader already at the target keeps its line.
                if declared_version < options.to {
                    edits.push(Edit {
                        span: version.span,
                        replacement: directive,
                    });
                }
                after_extensions
                    .unwrap_or(version.span.end as usize)
                    .max(version.span.end as usize)
            }
            None => {
                edits.push(Edit {
                    span: Span::new(0, 0, 0),
                    replacement: format!("{directive}\n"),
                });
                after_extensions.unwrap_or(0)
            }
        };
        // Under the compatibility profile, whatever the target keeps stays.
        let compatibility = options.profile == Profile::Compatibility;
        let kept_variable =
            |name: &str| compatibility && builtins().variable(name, &target) == Lookup::Available;
        let kept_function =
            |name: &str| compatibility && builtins().function(name, &target) == Lookup::Available;
        // A use the tree places where its name is not written came from a macro.
        let written_here = |span: &Span, name: &str| text.get(span.range()) == Some(name);
        let macro_of = |name: &str| {
            text::defines(text)
                .into_iter()
                .find(|d| d.body_words.iter().any(|(_, w)| w == name))
                .map(|d| d.name)
        };
        let in_macro = |name: &str| {
            let place = macro_of(name).map_or("a macro".to_owned(), |m| format!("the macro `{m}`"));
            format!("`{shown}` uses `{name}` inside {place}, where glint cannot rewrite it safely; expand the macro by hand first")
        };
        // What each migrated name became, for the bodies of `#define`s.
        let mut replaced: BTreeMap<String, String> = BTreeMap::new();

        // attribute / varying
        for (word, span) in &usage.qualifiers {
            if compatibility && builtins().qualifier(word, &target) == Lookup::Available {
                continue;
            }
            if *word == "varying" && legacy {
                // `varying in` / `varying out`: the second word stays; a plain
                // `varying` is an output (EXT_geometry_shader4 §4.3.6).
                let mut end = span.end as usize;
                while text[end..].starts_with([' ', '\t']) {
                    end += 1;
                }
                let next = text[end..]
                    .split(|c: char| !c.is_ascii_alphanumeric() && c != '_')
                    .next()
                    .unwrap_or("");
                if next == "in" || next == "out" {
                    edits.push(Edit {
                        span: Span::new(0, span.start as usize, end),
                        replacement: String::new(),
                    });
                } else {
                    edits.push(Edit {
                        span: *span,
                        replacement: "out".into(),
                    });
                }
                continue;
            }
            let replacement = match (*word, stage) {
                ("attribute", _) => "in",
                ("varying", Some(Stage::Vertex)) => "out",
                ("varying", _) => "in",
                _ => continue,
            };
            edits.push(Edit {
                span: *span,
                replacement: replacement.into(),
            });
        }

        // shadow*(...) returns a float now: keep the vec4 the old code expects.
        for (name_span, call_span) in &usage.shadow_calls {
            let name = &text[name_span.range()];
            if !name.starts_with("shadow") {
                return refuse(files, in_macro("shadow2D"));
            }
            if kept_function(name) {
                continue;
            }
            let new = match name {
                n if n.contains("ProjLod") => "textureProjLod",
                n if n.contains("Proj") => "textureProj",
                n if n.contains("Lod") => "textureLod",
                _ => "texture",
            };
            edits.push(Edit {
                span: *name_span,
                replacement: format!("vec4({new}"),
            });
            edits.push(Edit {
                span: Span::new(0, call_span.end as usize, call_span.end as usize),
                replacement: ")".into(),
            });
        }
        for span in usage
            .ftransform
            .iter()
            .filter(|_| !kept_function("ftransform"))
        {
            if !text[span.range()].starts_with("ftransform") {
                return refuse(files, in_macro("ftransform"));
            }
            edits.push(Edit {
                span: *span,
                replacement: format!("({p}ModelViewProjectionMatrix * {p}Vertex)"),
            });
            // ftransform() is the MVP matrix times the position: both from the table.
            if let Some(row) = migration_row("gl_ModelViewProjectionMatrix", *stage) {
                let name = format!("{p}{}", row.rename);
                if declared.insert(name.clone()) {
                    declarations.push(format!("uniform {} {name};", row.ty));
                }
                if uniforms_seen.insert(name.clone()) {
                    host.uniforms.push((
                        name,
                        row.ty.clone(),
                        with_space(&row.meaning, &row.name, &[]),
                    ));
                }
            }
            if let Some(row) = migration_row("gl_Vertex", *stage) {
                let name = format!("{p}{}", row.rename);
                if declared.insert(name.clone()) {
                    let location = *attribute_locations.entry(name.clone()).or_insert_with(|| {
                        next_attribute += 1;
                        next_attribute - 1
                    });
                    declarations.push(format!(
                        "{}in {} {name};",
                        location_layout(&target, "in", location),
                        row.ty
                    ));
                    host.attributes.push((name, location, row.meaning.clone()));
                }
            }
        }
        // gl_FragData[n] → one output per index
        for (span, constant) in usage
            .frag_data
            .iter()
            .filter(|_| !kept_variable("gl_FragData"))
        {
            if !text[span.range()].starts_with("gl_FragData") {
                return refuse(files, in_macro("gl_FragData"));
            }
            let Some(n) = constant else {
                return refuse(files, format!("`{shown}` indexes `gl_FragData` with a variable; give each draw buffer its own output first"));
            };
            edits.push(Edit {
                span: *span,
                replacement: format!("{p}FragData{n}"),
            });
            if declared.insert(format!("{p}FragData{n}")) {
                declarations.push(format!(
                    "{}out vec4 {p}FragData{n};",
                    location_layout(&target, "out", *n)
                ));
                host.outputs.push((
                    format!("{p}FragData{n}"),
                    *n,
                    format!("draw buffer {n} (was gl_FragData[{n}])"),
                ));
            }
        }

        // Builtin names.
        let flat = |builtin: &str| {
            if options.flat.iter().any(|f| f == builtin) {
                "flat "
            } else {
                ""
            }
        };
        for (name, span, kind) in &usage.uses {
            let here = written_here(span, name);
            if *kind == UseKind::Function {
                if name == "ftransform" || name.starts_with("shadow") {
                    continue;
                }
                let rows = builtins().function_rows(name).map(|r| &r.presence);
                if kept_function(name)
                    || builtins().function(name, &target) == Lookup::Available
                        && crate::lint::deprecated::deprecated_row(rows, &target).is_none()
                {
                    continue;
                }
                match builtins().deprecation(name).filter(|d| d.fix == "rename") {
                    Some(row) if builtins().function(&row.replacement, &target) == Lookup::Available => {
                        replaced.insert(name.clone(), row.replacement.clone());
                        if here {
                            edits.push(Edit { span: *span, replacement: row.replacement.clone() })
                        }
                    }
                    _ => {
                        return refuse(files, format!("`{shown}` calls `{name}`, which GLSL {} lacks and glint cannot replace mechanically", options.to))
                    }
                }
                continue;
            }
            let rows = builtins().variable_rows(name).map(|r| &r.presence);
            let current = kept_variable(name)
                || builtins().variable(name, &target) == Lookup::Available
                    && crate::lint::deprecated::deprecated_row(rows, &target).is_none();
            if name == "gl_FragData" || current {
                continue;
            }
            let Some(row) = migration_row(name, *stage) else {
                let why = builtins().deprecation(name).map_or(String::new(), |d| {
                    format!(" (use {} instead)", d.replacement)
                });
                return refuse(
                    files,
                    format!("`{shown}` uses `{name}`, which glint cannot migrate yet{why}"),
                );
            };
            match row.becomes.as_str() {
                "none" => {
                    return refuse(
                        files,
                        format!(
                            "`{shown}` uses `{name}`, which has no mechanical migration: {}",
                            row.reason
                        ),
                    )
                }
                "per-vertex-member" | "input-block-array" => {
                    if !here {
                        return refuse(files, in_macro(name));
                    }
                    if row.becomes == "per-vertex-member" {
                        continue;
                    }
                }
                "expression" => {
                    replaced.insert(name.clone(), row.rename.clone());
                    if here {
                        edits.push(Edit {
                            span: *span,
                            replacement: row.rename.clone(),
                        });
                    }
                    if !row.meaning.is_empty()
                        && declared.insert(name.clone())
                        && !name.ends_with("In")
                    {
                        host.notes.push(format!("`{shown}`: {}", row.meaning));
                    }
                    continue;
                }
                _ => {}
            }
            // A vertex output read by a geometry shader is that shader's `…In` input.
            let into_geometry = has_geometry
                && *stage == Some(Stage::Vertex)
                && row.becomes == "output"
                && migration_row(&format!("{name}In"), Some(Stage::Geometry)).is_some();
            let new_name = if name == "gl_Color" && *stage == Some(Stage::Fragment) && back_color {
                let choice = format!("(gl_FrontFacing ? {p}FrontColor : {p}BackColor)");
                replaced.insert(name.clone(), choice.clone());
                if here {
                    edits.push(Edit {
                        span: *span,
                        replacement: choice,
                    });
                }
                for side in ["FrontColor", "BackColor"] {
                    if declared.insert(format!("{p}{side}")) {
                        declarations
                            .push(format!("{}in vec4 {p}{side};", flat(&format!("gl_{side}"))));
                    }
                }
                if !host.notes.iter().any(|n| n.contains("gl_FrontFacing")) {
                    host.notes.push(format!("the vertex shader writes both colours: the fragment shader now picks `{p}FrontColor` or `{p}BackColor` with `gl_FrontFacing` (two-sided lighting is no longer a fixed-function switch)"));
                }
                continue;
            } else if into_geometry && name == "gl_TexCoord" {
                // Arrays a geometry shader reads per vertex travel in a block;
                // it has an instance name so that glint's linker matches it.
                format!("{p}Vertex{r}Out.{p}Vertex{r}", r = row.rename)
            } else if into_geometry {
                format!("{p}Vertex{}", row.rename)
            } else if row.becomes == "input-block-array" {
                format!("{p}{}In", row.rename)
            } else {
                format!("{p}{}", row.rename)
            };
            replaced.insert(name.clone(), new_name.clone());
            if row.becomes == "input-block-array" && !declared.contains(&new_name) {
                // `gl_TexCoordIn[v][i]` → `<prefix>VertexTexCoordIn[v].<prefix>VertexTexCoord[i]`
                for (_, name_span, whole) in usage.brackets.iter().filter(|b| b.0 == *name) {
                    edits.push(Edit {
                        span: *name_span,
                        replacement: new_name.clone(),
                    });
                    edits.push(Edit {
                        span: Span::new(0, whole.end as usize, whole.end as usize),
                        replacement: format!(".{p}{}", row.rename),
                    });
                }
            } else if here {
                edits.push(Edit {
                    span: *span,
                    replacement: new_name.clone(),
                });
            }
            if !declared.insert(new_name.clone()) {
                continue;
            }
            let indexed = builtins().variable_rows(name).any(|r| r.ty.contains('['));
            let array = if matches!(name.as_str(), "gl_TexCoord" | "gl_TexCoordIn") {
                Some(tex_coord_size)
            } else if indexed {
                Some(
                    usage
                        .indices
                        .get(name.as_str())
                        .copied()
                        .flatten()
                        .map_or(8, |n| n + 1),
                )
            } else {
                None
            };
            let suffix = array.map_or(String::new(), |n| format!("[{n}]"));
            // The colour a fixed-function `glShadeModel(GL_FLAT)` applied to.
            let shaded = match name.as_str() {
                "gl_Color" => "gl_FrontColor".to_owned(),
                "gl_SecondaryColor" => "gl_FrontSecondaryColor".to_owned(),
                other => other.trim_end_matches("In").to_owned(),
            };
            let interpolation = flat(&shaded);
            // Clamping applied to the last stage before rasterization.
            let last =
                *stage == Some(Stage::Geometry) || (*stage == Some(Stage::Vertex) && !has_geometry);
            if row.color && last {
                colors_written.push((shown.clone(), name.clone(), new_name.clone(), *stage));
            }
            match row.becomes.as_str() {
                "input" if *stage == Some(Stage::Vertex) => {
                    let location =
                        *attribute_locations
                            .entry(new_name.clone())
                            .or_insert_with(|| {
                                next_attribute += 1;
                                next_attribute - 1
                            });
                    declarations.push(format!(
                        "{}in {} {new_name};",
                        location_layout(&target, "in", location),
                        row.ty
                    ));
                    host.attributes
                        .push((new_name.clone(), location, row.meaning.clone()));
                }
                "input" if *stage == Some(Stage::Geometry) => {
                    declarations.push(format!("{interpolation}in {} {new_name}[];", row.ty))
                }
                "input-block-array" => declarations.push(format!(
                    "in {p}{rename}s {{\n    {interpolation}{} {p}{rename}{suffix};\n}} {new_name}[];",
                    row.ty,
                    rename = row.rename
                )),
                "input" => declarations.push(format!("{interpolation}in {} {new_name}{suffix};", row.ty)),
                "output" if *stage == Some(Stage::Fragment) => {
                    declarations.push(format!(
                        "{}out {} {new_name};",
                        location_layout(&target, "out", 0),
                        row.ty
                    ));
                    host.outputs
                        .push((new_name.clone(), 0, row.meaning.clone()));
                }
                "output" if into_geometry && name == "gl_TexCoord" => {
                    declarations.push(format!(
                        "out {p}Vertex{r}s {{\n    {interpolation}{} {p}Vertex{r}{suffix};\n}} {p}Vertex{r}Out;",
                        row.ty,
                        r = row.rename
                    ))
                }
                "output" => declarations.push(format!("{interpolation}out {} {new_name}{suffix};", row.ty)),
                "uniform" => {
                    declarations.push(format!("uniform {} {new_name}{suffix};", row.ty));
                    if uniforms_seen.insert(new_name.clone()) {
                        host.uniforms.push((
                            new_name.clone(),
                            format!("{}{suffix}", row.ty),
                            with_space(&row.meaning, &row.name, &[]),
                        ));
                    }
                }
                "struct-uniform" => {
                    let fields = usage.fields.get(name.as_str()).cloned().unwrap_or_default();
                    if fields.is_empty() {
                        return refuse(files, format!("`{shown}` uses `{name}` as a whole; glint migrates only field reads"));
                    }
                    let struct_name = format!("{p}{}", row.ty.trim_start_matches("gl_"));
                    let mut body = Vec::new();
                    for field in &fields {
                        let Some(ty) = field_type(&row.ty, field) else {
                            return refuse(
                                files,
                                format!(
                                    "`{shown}` reads `{name}.{field}`, which `{}` does not have",
                                    row.ty
                                ),
                            );
                        };
                        body.push(format!("    {ty} {field};"));
                    }
                    if declared.insert(struct_name.clone()) {
                        declarations
                            .push(format!("struct {struct_name} {{\n{}\n}};", body.join("\n")));
                    }
                    declarations.push(format!("uniform {struct_name} {new_name}{suffix};"));
                    if uniforms_seen.insert(new_name.clone()) {
                        let list: Vec<&str> = fields.iter().map(String::as_str).collect();
                        host.uniforms.push((
                            new_name.clone(),
                            format!("{struct_name}{suffix}"),
                            with_space(
                                &format!("{} ({})", row.meaning, list.join(", ")),
                                &row.name,
                                &list,
                            ),
                        ));
                    }
                }
                _ => {}
            }
        }

        // Builtins in `#define` bodies: a body is a token sequence, so a name
        // that became another name (or a parenthesised expression) is rewritten
        // in place; anything that needs the surrounding tree was refused above.
        for define in text::defines(text) {
            for (range, word) in &define.body_words {
                if let Some(new) = replaced.get(word) {
                    edits.push(Edit {
                        span: Span::new(0, range.start, range.end),
                        replacement: new.clone(),
                    });
                }
            }
        }

        // Fixed-function state the new outputs no longer get.
        let colors_here: Vec<(String, String)> = colors_written
            .iter()
            .filter(|c| c.0 == shown)
            .map(|c| (c.1.clone(), c.2.clone()))
            .collect();
        let mut appended = String::new();
        if !colors_here.is_empty() && options.clamp_colors {
            let clamps: Vec<String> = colors_here
                .iter()
                .map(|(_, new)| format!("    {new} = clamp({new}, 0.0, 1.0);"))
                .collect();
            if *stage == Some(Stage::Geometry) {
                for span in &usage.emits {
                    if !written_here(span, "EmitVertex") {
                        return refuse(files, in_macro("EmitVertex"));
                    }
                    edits.push(Edit {
                        span: *span,
                        replacement: format!("{p}EmitClampedVertex"),
                    });
                }
                declarations.push(format!(
                    "void {p}EmitClampedVertex()\n{{\n{}\n    EmitVertex();\n}}",
                    clamps.join("\n")
                ));
            } else {
                let Some(main) = parsed.unit.as_ref().and_then(main_name) else {
                    return refuse(
                        files,
                        format!("`{shown}` has no `main` to clamp the colours after"),
                    );
                };
                edits.push(Edit {
                    span: main,
                    replacement: format!("{p}unclamped_main"),
                });
                appended = format!(
                    "\n// Fixed-function vertex colour clamping (GL_CLAMP_VERTEX_COLOR), added by glint migrate.\nvoid main()\n{{\n    {p}unclamped_main();\n{}\n}}\n",
                    clamps.join("\n")
                );
            }
        }
        for (builtin, new) in &colors_here {
            if options.clamp_colors {
                host.notes.push(format!("`{shown}`: `{new}` is clamped to [0, 1] in the shader, as fixed-function vertex colour clamping (`GL_CLAMP_VERTEX_COLOR`) did for `{builtin}`"));
            } else {
                host.notes.push(format!("`{shown}`: fixed-function GL clamped `{builtin}` to [0, 1] per vertex (`GL_CLAMP_VERTEX_COLOR`, on by default) but nothing clamps `{new}`; pass `--clamp-colors` to clamp it in the shader if its values can leave [0, 1]"));
            }
            if options.flat.contains(builtin) {
                host.notes.push(format!("`{shown}`: `{new}` and its inputs are declared `flat`, as `glShadeModel(GL_FLAT)` shaded `{builtin}`"));
            } else {
                host.notes.push(format!("`{shown}`: `{new}` is interpolated smoothly; `glShadeModel(GL_FLAT)` no longer applies to it, so if the application used it pass `--flat {builtin}`"));
            }
        }
        if !appended.is_empty() {
            let end = text.len();
            edits.push(Edit {
                span: Span::new(0, end, end),
                replacement: appended,
            });
        }

        let insertion = if declarations.is_empty() {
            String::new()
        } else {
            format!(
                "\n// Declared by glint migrate (see the host report).\n{}\n",
                declarations.join("\n")
            )
        };
        edits.push(Edit {
            span: Span::new(0, insert_at, insert_at),
            replacement: insertion,
        });
        results.push(crate::fix::apply(text, &edits));
    }

    // Every migrated shader must be clean of errors at the target, and the
    // program must link clean: an output nobody reads or an input nobody
    // writes compiles, but is a program that no longer works.
    let probes: Vec<Input> = results
        .iter()
        .enumerate()
        .map(|(index, after)| Input {
            bytes: after.clone().into_bytes(),
            ..inputs[index].clone()
        })
        .collect();
    for (index, probe) in probes.iter().enumerate() {
        let reports = check_source(probe, settings);
        if let Some(error) = reports
            .iter()
            .flat_map(|r| &r.diagnostics)
            .find(|d| d.rule.category.is_spec_error())
        {
            let shown = crate::syntax::parse::shown_path(&inputs[index].path);
            return refuse(
                files,
                format!(
                    "the migrated `{shown}` would not compile ({}: {}); left untouched",
                    error.rule.code, error.message
                ),
            );
        }
    }
    if probes.len() > 1 {
        let linked = crate::link::link(&probes, settings);
        if let Some(error) = linked
            .report
            .diagnostics
            .iter()
            .find(|d| d.severity == crate::lint::Severity::Error)
        {
            let shown = linked
                .report
                .sources
                .files()
                .get(error.span.file as usize)
                .map(|f| crate::syntax::parse::shown_path(&f.path))
                .unwrap_or_default();
            // The same failure before migration is the program's, not migrate's.
            let original = crate::link::link(inputs, settings);
            let already = original
                .report
                .diagnostics
                .iter()
                .any(|d| d.rule.code == error.rule.code && d.message == error.message);
            let why = if already {
                format!(
                    "the program does not link as written ({}: {} in `{shown}`); fix it first",
                    error.rule.code, error.message
                )
            } else {
                format!(
                    "the migrated program would not link ({}: {} in `{shown}`); left untouched",
                    error.rule.code, error.message
                )
            };
            return refuse(files, why);
        }
    }
    for (file, after) in files.iter_mut().zip(results) {
        file.after = Some(after);
    }
    host.attributes.sort_by_key(|a| a.1);
    ProgramResult {
        files,
        host,
        refused: None,
    }
}

/// A uniform's meaning for the host report, with the space the application
/// must supply it in (`rules/spaces.toml`).
fn with_space(meaning: &str, builtin: &str, fields: &[&str]) -> String {
    match spaces::describe(builtin, fields) {
        Some(space) => format!("{meaning}; {space}"),
        None => meaning.to_owned(),
    }
}

/// The span of the name of the shader's `main` definition.
fn main_name(unit: &ast::TranslationUnit) -> Option<Span> {
    unit.0.iter().find_map(|external| match &external.content {
        ast::ExternalDeclarationData::FunctionDefinition(function)
            if function.prototype.name.0.as_str() == "main" =>
        {
            Some(node_span(&function.prototype.name))
        }
        _ => None,
    })
}

/// Groups inputs into programs: files in the same folder with the same base name
/// (`phong.vert` + `phong.frag`), in path order.
pub fn programs(inputs: Vec<Input>) -> Vec<Vec<Input>> {
    let mut groups: BTreeMap<(PathBuf, String), Vec<Input>> = BTreeMap::new();
    for input in inputs {
        let folder = input.path.parent().map(PathBuf::from).unwrap_or_default();
        let name = input
            .path
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        let stem = name.split('.').next().unwrap_or("").to_owned();
        groups.entry((folder, stem)).or_default().push(input);
    }
    groups.into_values().collect()
}

/// The host report as text.
pub fn render_host(host: &HostReport) -> String {
    let mut out = String::new();
    if !host.uniforms.is_empty() {
        out.push_str("uniforms to set:\n");
        for (name, ty, meaning) in &host.uniforms {
            out.push_str(&format!("  {ty} {name}: {meaning}\n"));
        }
    }
    if !host.attributes.is_empty() {
        out.push_str("attribute locations to bind:\n");
        for (name, location, meaning) in &host.attributes {
            out.push_str(&format!("  {location} {name}: {meaning}\n"));
        }
    }
    if !host.outputs.is_empty() {
        out.push_str("fragment outputs:\n");
        for (name, location, meaning) in &host.outputs {
            out.push_str(&format!("  {location} {name}: {meaning}\n"));
        }
    }
    if !host.renamed.is_empty() {
        out.push_str(
            "names renamed (keywords at the target), in every file and for the application:\n",
        );
        for (old, new) in &host.renamed {
            out.push_str(&format!("  {old} -> {new}\n"));
        }
    }
    for note in &host.notes {
        out.push_str(&format!("note: {note}\n"));
    }
    out
}
