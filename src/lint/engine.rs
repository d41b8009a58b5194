//! Runs one shader through the layers below and every rule, then applies the
//! user's selection, severities and suppressions.

use std::collections::HashSet;
use std::path::{Path, PathBuf};

use serde::Serialize;

use super::context::LintContext;
use super::diagnostic::Diagnostic;
use super::registry::RULES;
use super::settings::Settings;
use super::suppression;
use crate::sema::registry::{registry, registry_with};
use crate::sema::tables::tables;
use crate::sema::version::{parse_version_spec, Profile, ShaderVersion, VersionSource};
use crate::syntax::directives::{self, DirectiveScan};
use crate::syntax::keywords::join_type_words;
use crate::syntax::parse::{parse, MacroDirective, ParseRequest};
use crate::syntax::stage::StageSource;
use crate::syntax::{SourceFile, SourceMap, Stage};

/// One shader to check.
#[derive(Debug, Clone)]
pub struct Input {
    /// The path as the user gave it; shown in every output.
    pub path: PathBuf,
    pub bytes: Vec<u8>,
    /// `--stage`, which beats every other source of the stage.
    pub stage: Option<Stage>,
    /// Where `#include "..."` in this file starts; the file's folder, or `.` for stdin.
    pub directory: PathBuf,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Verdict {
    Accept,
    Reject,
}

/// The outcome for one shader (one stage of it, for combined-stage files).
#[derive(Debug)]
pub struct FileReport {
    pub path: PathBuf,
    pub stage: Option<Stage>,
    pub stage_source: Option<StageSource>,
    pub version: ShaderVersion,
    /// Whether a conforming compiler would accept the shader, whatever the config says.
    pub verdict: Verdict,
    /// The diagnostics to show, sorted by position.
    pub diagnostics: Vec<Diagnostic>,
    pub sources: SourceMap,
    /// Macros defined for this run beyond the settings (combined-stage files).
    pub stage_macro: Option<String>,
}

/// Checks one input: once, or once per stage for a combined-stage file. A panic in
/// glint becomes an `internal-error` diagnostic instead of ending the run.
pub fn check_source(input: &Input, settings: &Settings) -> Vec<FileReport> {
    match super::guard::catch(|| check_source_inner(input, settings)) {
        Ok(reports) => reports,
        Err(what) => vec![super::guard::internal_error_report(input, settings, &what)],
    }
}

fn check_source_inner(input: &Input, settings: &Settings) -> Vec<FileReport> {
    if input.stage.is_none() {
        if let Some(combined) = settings.combined_for(&input.path) {
            return combined
                .stages
                .iter()
                .map(|(stage, name)| {
                    check_one(
                        input,
                        settings,
                        Some((*stage, StageSource::Combined)),
                        Some(name.clone()),
                    )
                })
                .collect();
        }
    }
    vec![check_one(input, settings, None, None)]
}

fn resolve_stage(
    input: &Input,
    settings: &Settings,
    scan: &DirectiveScan,
) -> Option<(Stage, StageSource)> {
    if let Some(stage) = input.stage {
        return Some((stage, StageSource::CommandLine));
    }
    if let Some(stage) = settings.stage_for(&input.path) {
        return Some((stage, StageSource::Config));
    }
    if let Some(stage) = scan
        .stage_pragmas
        .iter()
        .find_map(|w| Stage::parse(&w.text))
    {
        return Some((stage, StageSource::Pragma));
    }
    Stage::from_path(&input.path).map(|s| (s, StageSource::Extension))
}

/// The version the shader is compiled as. An unknown or malformed `#version` falls
/// back to the default, so that the rest of the file is still checked.
pub fn resolve_version(scan: &DirectiveScan, settings: &Settings) -> ShaderVersion {
    let fallback = ShaderVersion {
        number: settings.default_version.0,
        profile: settings.default_version.1,
        source: if settings.default_version_configured {
            VersionSource::Config
        } else {
            VersionSource::Default
        },
    };
    let Some(directive) = &scan.version else {
        return fallback;
    };
    let Some((number, _)) = directive
        .number
        .as_ref()
        .and_then(|w| parse_version_spec(&w.text))
    else {
        return fallback;
    };
    let profile_word = directive.profile.as_ref().map(|w| w.text.as_str());
    // A profile word the version does not allow is reported by `invalid-profile`;
    // the rest of the file is checked as the version the number names.
    let row = match profile_word {
        Some("es") => tables()
            .version(number, true)
            .or_else(|| tables().version(number, false)),
        _ => tables()
            .version(number, false)
            .or_else(|| tables().version(number, true)),
    };
    let Some(row) = row else {
        return fallback;
    };
    let profile = profile_word
        .filter(|w| row.allows_profile(w))
        .and_then(Profile::parse)
        .unwrap_or_else(|| row.default_profile());
    ShaderVersion {
        number,
        profile,
        source: VersionSource::Directive,
    }
}

/// The scan with the `#extension` lines handed to the preprocessor that it did
/// not act on (those in an inactive `#if`/`#ifdef` region) masked, as the
/// scan itself masks `#if 0` regions: a directive in code the preprocessor
/// skips has no effect, and is no error (GLSL 4.60 §3.3). The lines blanked
/// before the parse (`lines_rules_report`), and files that did not parse,
/// keep the scan's own judgement.
fn without_inactive_extensions(
    mut scan: DirectiveScan,
    active: Option<&[crate::syntax::Span]>,
    main: &SourceFile,
) -> DirectiveScan {
    let Some(active) = active else {
        return scan;
    };
    let line = |offset: u32| main.line_col(offset as usize).line;
    let active_lines: HashSet<u32> = active
        .iter()
        .filter(|span| span.file == 0)
        .map(|span| line(span.start))
        .collect();
    for directive in &mut scan.extensions {
        if directive.reaches_the_preprocessor()
            && directive.span.file == 0
            && !active_lines.contains(&line(directive.span.start))
        {
            directive.masked = true;
        }
    }
    scan
}

/// Directive lines the rules report themselves; the parser is spared them, so
/// that each problem is reported once.
fn lines_rules_report(
    scan: &DirectiveScan,
    version: &ShaderVersion,
) -> Vec<std::ops::Range<usize>> {
    let mut ranges = Vec::new();
    if let Some(directive) = &scan.version {
        let profile_ok = match (
            &directive.profile,
            tables().version(version.number, version.is_es()),
        ) {
            (Some(word), Some(row)) => row.allows_profile(&word.text),
            (None, Some(row)) => !row.profile_required,
            (_, None) => false,
        };
        if version.source != VersionSource::Directive || !directive.extra.is_empty() || !profile_ok
        {
            ranges.push(directive.span.range());
        }
    }
    ranges.extend(scan.repeated_versions.iter().map(|s| s.range()));
    for extension in &scan.extensions {
        if !extension.masked && !extension.reaches_the_preprocessor() {
            ranges.push(extension.span.range());
        }
    }
    ranges
}

/// The words to rename for this shader: those its version leaves free, minus those
/// that an enabled extension makes keywords.
/// The multi-word type names (`unsigned int`) that the enabled extensions add.
fn multi_word_types(enabled: &HashSet<String>) -> Vec<&'static str> {
    enabled
        .iter()
        .filter_map(|name| tables().extension(name))
        .flat_map(|row| &row.type_names)
        .filter(|name| name.contains(' '))
        .map(String::as_str)
        .collect()
}

/// The extensions a shader enables with `#extension`, those its target
/// turns on by itself (GL_KHR_vulkan_glsl under `--target-env vulkan`), and
/// on desktop GLSL those on by default that the shader does not disable
/// (GL_ARB_texture_rectangle).
fn enabled_extensions(
    scan: &directives::DirectiveScan,
    settings: &Settings,
    version: &ShaderVersion,
) -> HashSet<String> {
    let mut enabled = scan.enabled_extensions();
    if !version.is_es() {
        let disabled = scan.disabled_extensions();
        enabled.extend(
            tables()
                .extensions
                .iter()
                .filter(|row| row.implicit && !disabled.contains(&row.name))
                .map(|row| row.name.clone()),
        );
    }
    enabled.extend(
        tables()
            .target_extensions(settings.target_env())
            .map(|row| row.name.clone()),
    );
    enabled
}

/// Hides from the parser the syntax enabled extensions add that glsl-lang
/// lacks (literal strings).
fn extension_syntax(text: &mut String, enabled: &HashSet<String>) {
    for name in enabled {
        if let Some(function) = tables()
            .extension(name)
            .and_then(|row| row.string_argument.as_deref())
        {
            crate::syntax::extension_syntax::blank_string_literals(text, function);
        }
    }
}

/// The macros the target's own extensions predefine (`VULKAN 100`).
fn target_defines(settings: &Settings) -> Vec<(String, Option<String>)> {
    tables()
        .target_extensions(settings.target_env())
        .flat_map(|row| &row.defines)
        .map(|(name, value)| (name.clone(), Some(value.clone())))
        .collect()
}

fn masked_words_for(enabled: &HashSet<String>, version: &ShaderVersion) -> HashSet<&'static str> {
    let mut masked = tables()
        .masked_words(version.number, version.is_es())
        .clone();
    for row in enabled.iter().filter_map(|name| tables().extension(name)) {
        for keyword in &row.keywords {
            masked.remove(keyword.as_str());
        }
    }
    masked
}

/// The builtin struct type names the target declares, which the parser must
/// read as types.
fn builtin_type_names(
    version: ShaderVersion,
    stage: Option<Stage>,
    enabled: &HashSet<String>,
    settings: &Settings,
) -> Vec<String> {
    let target = crate::sema::builtins::Target {
        version,
        stage,
        extensions: enabled,
        arb_compatibility: settings.arb_compatibility,
    };
    let mut names: Vec<String> = crate::sema::builtins::builtins()
        .available_struct_names(&target)
        .map(str::to_owned)
        .collect();
    // The types of the target's own extensions: no `#extension` tells the
    // preprocessor's registry about them.
    names.extend(
        tables()
            .target_extensions(settings.target_env())
            .flat_map(|row| row.type_names.iter().cloned()),
    );
    names
}

fn check_one(
    input: &Input,
    settings: &Settings,
    forced_stage: Option<(Stage, StageSource)>,
    stage_macro: Option<String>,
) -> FileReport {
    let main = SourceFile::from_bytes(&input.path, &input.bytes);
    let scan = directives::scan(0, &main.text);
    let stage = forced_stage.or_else(|| resolve_stage(input, settings, &scan));
    let version = resolve_version(&scan, settings);
    if let Some(refusal) = super::limits::before_parse(main.text.as_bytes(), &scan) {
        let sources = SourceMap::new(main);
        // A refused file gets its one diagnostic, and no analysis.
        return file_report(
            input,
            settings,
            stage,
            version,
            sources,
            &scan,
            stage_macro,
            vec![refusal],
        );
    }
    let enabled = enabled_extensions(&scan, settings, &version);

    let unknown: Vec<&str> = scan
        .extensions
        .iter()
        .filter_map(|e| e.name.as_ref())
        .map(|w| w.text.as_str())
        .filter(|name| *name != "all" && tables().extension(name).is_none())
        .collect();
    let owned_registry;
    let registry = if unknown.is_empty() {
        registry()
    } else {
        owned_registry = registry_with(&unknown);
        &owned_registry
    };

    let mut defines = settings.defines.clone();
    defines.extend(target_defines(settings));
    // GLSL 1.50 §3.3: a shader compiled for the compatibility profile sees
    // `GL_compatibility_profile` defined to 1 (versions with profiles only).
    if version.profile == Profile::Compatibility
        && tables()
            .version(version.number, false)
            .is_some_and(|row| !row.profiles.is_empty())
    {
        defines.push(("GL_compatibility_profile".to_owned(), Some("1".to_owned())));
    }
    if let Some(name) = &stage_macro {
        defines.push((name.clone(), None));
    }
    let mut main_for_parse = main.clone();
    for range in lines_rules_report(&scan, &version) {
        blank_range(&mut main_for_parse.text, range);
    }
    join_type_words(&mut main_for_parse.text, &multi_word_types(&enabled));
    extension_syntax(&mut main_for_parse.text, &enabled);
    let masked = masked_words_for(&enabled, &version);
    let type_names = builtin_type_names(version, stage.map(|s| s.0), &enabled, settings);
    let request = ParseRequest {
        main: main_for_parse,
        main_directory: input.directory.clone(),
        default_version: version.number,
        masked_words: masked,
        registry,
        defines: &defines,
        include_roots: &settings.include_roots,
        allow_include_outside_roots: settings.allow_include_outside_roots,
        max_errors: settings.max_syntax_errors,
        type_names,
        max_expansion: settings.max_expansion,
    };
    let mut parsed = parse(&request);
    let scan = without_inactive_extensions(scan, parsed.active_extensions.as_deref(), &main);
    // The parse saw the blanked text; show the user's.
    let mut sources = SourceMap::new(main);
    for file in parsed.sources.files().iter().skip(1) {
        sources.add(file.clone());
    }
    parsed.sources = sources.clone();
    if let Some(refusal) = super::limits::after_parse(&mut parsed) {
        // A refused file gets its one diagnostic, and no analysis.
        return file_report(
            input,
            settings,
            stage,
            version,
            sources,
            &scan,
            stage_macro,
            vec![refusal],
        );
    }

    let resolution = parsed
        .unit
        .as_ref()
        .map(|unit| crate::sema::resolve::resolve(unit, &parsed.renames));
    // Builtin overloads are judged only when no enabled extension may add overloads.
    let builtins_judged = crate::lint::names::uncatalogued_extension(&enabled).is_none();
    let target = crate::sema::builtins::Target {
        version,
        stage: stage.map(|s| s.0),
        extensions: &enabled,
        arb_compatibility: settings.arb_compatibility,
    };
    let type_facts = match (&parsed.unit, &resolution) {
        (Some(unit), Some(resolution)) => crate::sema::typecheck::check_with_types(
            unit,
            resolution,
            &parsed.renames,
            version.number,
            version.is_es(),
            builtins_judged.then_some(&target),
        ),
        _ => Default::default(),
    };
    let context = LintContext {
        enabled_extensions: enabled.clone(),
        type_problems: &type_facts.problems,
        flow: std::cell::OnceCell::new(),
        minimum: std::cell::OnceCell::new(),
        uniformity: std::cell::OnceCell::new(),
        expression_types: &type_facts.types,
        folded: &type_facts.folded,
        cost: std::cell::OnceCell::new(),
        dead: std::cell::OnceCell::new(),
        placement: std::cell::OnceCell::new(),
        precise_redeclarations: std::cell::OnceCell::new(),
        interface_layout: std::cell::OnceCell::new(),
        implicit_arrays: std::cell::OnceCell::new(),
        calls: std::cell::OnceCell::new(),
        overload_calls: std::cell::OnceCell::new(),
        ranges: std::cell::OnceCell::new(),
        resolution: resolution.as_ref(),
        path: &input.path,
        stage: stage.map(|s| s.0),
        stage_source: stage.map(|s| s.1),
        sources: &sources,
        scan: &scan,
        parse: &parsed,
        version,
        settings,
    };
    let mut found = Vec::new();
    // A rule the selection leaves out runs only when its findings make the
    // verdict (which is computed before selection): the analyses only it
    // asks for are then never computed.
    let selection = settings.selection_for(&input.path);
    for rule in RULES {
        if let super::rule::Check::File(check) = rule.check {
            if rule.applies_to(context.stage)
                && (rule.category.rejects() || selection.enabled(rule))
            {
                check(&context, &mut found);
            }
        }
    }
    mark_expansions(&mut found, &parsed.macros, &sources);
    file_report(
        input,
        settings,
        stage,
        version,
        sources,
        &scan,
        stage_macro,
        found,
    )
}

/// Says where a diagnostic's span is a macro invocation: the code it is
/// about is the macro's replacement, which the source under the span does not
/// show. A fix that would edit an invocation is withdrawn, since it would
/// rewrite the call of the macro rather than the code it expands to.
fn mark_expansions(found: &mut [Diagnostic], macros: &[MacroDirective], sources: &SourceMap) {
    if macros.is_empty() {
        return;
    }
    let expansions = crate::syntax::macros::Expansions::new(macros, sources);
    for diagnostic in found {
        if let Some(expansion) = expansions.at(diagnostic.span) {
            let definition = expansion.definition;
            let file = sources.get(definition.span.file);
            let line = file.line_col(definition.span.start as usize).line;
            let place = if definition.span.file == diagnostic.span.file {
                format!("line {line}")
            } else {
                let name = file.path.file_name().unwrap_or(file.path.as_os_str());
                format!("line {line} of {}", name.to_string_lossy())
            };
            diagnostic.notes.push(format!(
                "in the expansion of `{}` (defined at {place})",
                definition.name
            ));
            // The directive without the line break that ends it.
            let line_text = sources.text(definition.span);
            let mut span = definition.span;
            span.end -= (line_text.len() - line_text.trim_end().len()) as u32;
            diagnostic.labels.push(super::diagnostic::Label {
                span,
                message: format!("`{}` is defined here", definition.name),
            });
        }
        let edits_expansion = diagnostic
            .fix
            .as_ref()
            .is_some_and(|fix| fix.edits.iter().any(|edit| expansions.overlaps(edit.span)));
        if edits_expansion {
            diagnostic.fix = None;
            diagnostic
                .notes
                .push("no fix is offered: it would edit a macro invocation".to_owned());
        }
    }
}

/// A shader's report from what its rules found: the verdict (before selection
/// and suppressions), then the diagnostics the user is shown.
#[allow(clippy::too_many_arguments)]
pub(crate) fn file_report(
    input: &Input,
    settings: &Settings,
    stage: Option<(Stage, StageSource)>,
    version: ShaderVersion,
    sources: SourceMap,
    scan: &DirectiveScan,
    stage_macro: Option<String>,
    found: Vec<Diagnostic>,
) -> FileReport {
    let verdict = if found.iter().any(Diagnostic::rejects) {
        Verdict::Reject
    } else {
        Verdict::Accept
    };
    let diagnostics = finish_diagnostics(found, &input.path, settings, scan, &sources);
    FileReport {
        path: input.path.clone(),
        stage: stage.map(|s| s.0),
        stage_source: stage.map(|s| s.1),
        version,
        verdict,
        diagnostics,
        sources,
        stage_macro,
    }
}

fn blank_range(text: &mut String, range: std::ops::Range<usize>) {
    let end = range.end.min(text.len());
    let start = range.start.min(end);
    let replaced: String = text[start..end]
        .chars()
        .map(|c| {
            if c == '\n' || c == '\r' {
                c.to_string()
            } else {
                " ".repeat(c.len_utf8())
            }
        })
        .collect();
    text.replace_range(start..end, &replaced);
}

pub(crate) fn finish_diagnostics(
    found: Vec<Diagnostic>,
    path: &Path,
    settings: &Settings,
    scan: &DirectiveScan,
    sources: &SourceMap,
) -> Vec<Diagnostic> {
    let selection = settings.selection_for(path);
    let mut seen = HashSet::new();
    let mut kept: Vec<Diagnostic> = found
        .into_iter()
        .filter(|d| selection.enabled(d.rule))
        .filter(|d| seen.insert((d.rule.code, d.span, d.message.clone())))
        .map(|mut d| {
            d.severity = selection.severity(d.rule);
            d
        })
        .collect();
    kept = suppression::apply(kept, scan, sources, &selection);
    kept.sort_by(|a, b| {
        (
            a.span.file,
            a.span.start,
            a.span.end,
            a.rule.code,
            &a.message,
        )
            .cmp(&(
                b.span.file,
                b.span.start,
                b.span.end,
                b.rule.code,
                &b.message,
            ))
    });
    kept
}

fn debug_request<'a>(
    input: &Input,
    settings: &'a Settings,
    registry: &'a glsl_lang_pp::exts::Registry,
) -> ParseRequest<'a> {
    let mut main = SourceFile::from_bytes(&input.path, &input.bytes);
    let scan = directives::scan(0, &main.text);
    let version = resolve_version(&scan, settings);
    let enabled = enabled_extensions(&scan, settings, &version);
    let type_names = builtin_type_names(version, input.stage, &enabled, settings);
    join_type_words(&mut main.text, &multi_word_types(&enabled));
    extension_syntax(&mut main.text, &enabled);
    ParseRequest {
        type_names,
        main,
        main_directory: input.directory.clone(),
        default_version: version.number,
        masked_words: masked_words_for(&enabled, &version),
        registry,
        defines: &settings.defines,
        include_roots: &settings.include_roots,
        allow_include_outside_roots: settings.allow_include_outside_roots,
        max_errors: settings.max_syntax_errors,
        max_expansion: settings.max_expansion,
    }
}

fn unknown_extensions(input: &Input) -> Vec<String> {
    let main = SourceFile::from_bytes(&input.path, &input.bytes);
    directives::scan(0, &main.text)
        .extensions
        .iter()
        .filter_map(|e| e.name.as_ref())
        .map(|w| w.text.clone())
        .filter(|n| n != "all" && tables().extension(n).is_none())
        .collect()
}

/// What the syntax layer returns for `input` (decode, scan, preprocess, parse
/// with recovery), for the test that compares the two parsers.
pub fn parse_output(input: &Input, settings: &Settings) -> crate::syntax::parse::ParseOutput {
    let unknown = unknown_extensions(input);
    let registry = registry_with(&unknown.iter().map(String::as_str).collect::<Vec<_>>());
    parse(&debug_request(input, settings, &registry))
}

/// The syntax layer alone (decode, scan, preprocess, parse with recovery), for the
/// benchmark that keeps the later layers within a budget of the parse.
pub fn parse_only(input: &Input, settings: &Settings) -> usize {
    let unknown = unknown_extensions(input);
    let registry = registry_with(&unknown.iter().map(String::as_str).collect::<Vec<_>>());
    parse(&debug_request(input, settings, &registry))
        .errors
        .len()
}

/// `glint debug parse`: the syntax layer alone, summarised in one line (what
/// `benches/compare.py` times as preprocess + parse).
pub fn debug_parse(input: &Input, settings: &Settings) -> String {
    let unknown = unknown_extensions(input);
    let registry = registry_with(&unknown.iter().map(String::as_str).collect::<Vec<_>>());
    let parsed = parse(&debug_request(input, settings, &registry));
    let declarations = parsed.unit.as_ref().map_or(0, |unit| unit.0.len());
    format!(
        "{declarations} external declarations, {} syntax errors\n",
        parsed.errors.len()
    )
}

/// `glint debug tokens`: the tokens glsl-lang's parser receives, with positions.
pub fn debug_tokens(input: &Input, settings: &Settings) -> String {
    let unknown = unknown_extensions(input);
    let registry = registry_with(&unknown.iter().map(String::as_str).collect::<Vec<_>>());
    let request = debug_request(input, settings, &registry);
    let (tokens, error) = crate::syntax::parse::tokens(&request);
    let mut out = String::new();
    for token in tokens {
        let at = request.main.line_col(token.span.start as usize);
        let file = if token.span.file == 0 {
            String::new()
        } else {
            format!("[file {}] ", token.span.file)
        };
        out.push_str(&format!("{file}{}:{} {}\n", at.line, at.column, token.kind));
    }
    if let Some(error) = error {
        out.push_str(&format!("error: {error}\n"));
    }
    out
}

/// The tree and name resolution of a file, for tools that rewrite it
/// (`glint migrate`); `None` when it does not parse.
pub fn analysis(
    input: &Input,
    settings: &Settings,
) -> Option<(
    crate::syntax::parse::ParseOutput,
    crate::sema::resolve::Resolution,
)> {
    let unknown = unknown_extensions(input);
    let registry = registry_with(&unknown.iter().map(String::as_str).collect::<Vec<_>>());
    let parsed =
        super::limits::parse_within_limits(input, &debug_request(input, settings, &registry))
            .ok()?;
    if !parsed.errors.is_empty() {
        return None;
    }
    let resolution = crate::sema::resolve::resolve(parsed.unit.as_ref()?, &parsed.renames);
    Some((parsed, resolution))
}

/// The tree (recovered when the file has syntax errors) and its name
/// resolution, for the language server's navigation, which must work while
/// the user is typing.
pub fn analysis_with_errors(
    input: &Input,
    settings: &Settings,
) -> (
    crate::syntax::parse::ParseOutput,
    Option<crate::sema::resolve::Resolution>,
) {
    let unknown = unknown_extensions(input);
    let registry = registry_with(&unknown.iter().map(String::as_str).collect::<Vec<_>>());
    let parsed = parse(&debug_request(input, settings, &registry));
    let resolution = parsed
        .unit
        .as_ref()
        .map(|unit| crate::sema::resolve::resolve(unit, &parsed.renames));
    (parsed, resolution)
}

/// `glint debug symbols`: the declarations glint resolved, and the uses left to the builtins.
pub fn debug_symbols(input: &Input, settings: &Settings) -> String {
    let unknown = unknown_extensions(input);
    let registry = registry_with(&unknown.iter().map(String::as_str).collect::<Vec<_>>());
    let parsed =
        match super::limits::parse_within_limits(input, &debug_request(input, settings, &registry))
        {
            Ok(parsed) => parsed,
            Err(refusal) => return format!("no symbols: {}\n", refusal.message),
        };
    let Some(unit) = &parsed.unit else {
        return "no symbols: the file did not parse\n".to_owned();
    };
    let resolution = crate::sema::resolve::resolve(unit, &parsed.renames);
    let mut out = String::new();
    for symbol in &resolution.symbols {
        let at = parsed
            .sources
            .get(symbol.span.file)
            .line_col(symbol.span.start as usize);
        out.push_str(&format!(
            "{}:{} {}{:?} {}\n",
            at.line,
            at.column,
            "  ".repeat(symbol.depth),
            symbol.kind,
            symbol.name
        ));
    }
    out.push_str("\nunresolved (left to the builtin tables):\n");
    for unresolved in &resolution.unresolved {
        let at = parsed
            .sources
            .get(unresolved.span.file)
            .line_col(unresolved.span.start as usize);
        out.push_str(&format!(
            "{}:{} {:?} {}\n",
            at.line, at.column, unresolved.kind, unresolved.name
        ));
    }
    out
}

/// `glint debug uniformity [--dot]`: the uniformity analysis per statement, or
/// its cause graph.
pub fn debug_uniformity(input: &Input, settings: &Settings, dot: bool) -> String {
    let Some((parsed, resolution)) = analysis(input, settings) else {
        return "no analysis: the file did not parse without errors\n".to_owned();
    };
    let Some(unit) = &parsed.unit else {
        return "no analysis: the file did not parse without errors\n".to_owned();
    };
    // The version the check reads, for the typer that pins overloaded calls.
    let version = resolve_version(&directives::scan(0, &parsed.sources.get(0).text), settings);
    let types = crate::sema::typecheck::expression_types(
        unit,
        &resolution,
        &parsed.renames,
        version.number,
        version.is_es(),
    );
    let result = crate::flow::uniformity::analyse(unit, &resolution, &parsed.renames, true, &types);
    let line_col = |span: crate::syntax::Span| {
        let at = parsed.sources.get(span.file).line_col(span.start as usize);
        (at.line, at.column)
    };
    if dot {
        crate::flow::uniformity::render_dot(&result, &line_col)
    } else {
        crate::flow::uniformity::render_text(&result, &line_col)
    }
}

/// `glint debug ranges`: the operands' ranges at every site the numeric
/// rules judge (expressions typed as GLSL 4.60 would).
pub fn debug_ranges(input: &Input, settings: &Settings) -> String {
    let Some((parsed, resolution)) = analysis(input, settings) else {
        return "no analysis: the file did not parse without errors\n".to_owned();
    };
    let Some(unit) = &parsed.unit else {
        return "no analysis: the file did not parse without errors\n".to_owned();
    };
    let types =
        crate::sema::typecheck::expression_types(unit, &resolution, &parsed.renames, 460, false);
    let mut given = settings.ranges.clone();
    given.extend(crate::flow::ranges::annotations(
        &parsed.sources.main().text,
    ));
    let result = crate::flow::ranges::analyse(unit, &resolution, &parsed.renames, &types, &given);
    let line_col = |span: crate::syntax::Span| {
        let at = parsed.sources.get(span.file).line_col(span.start as usize);
        (at.line, at.column)
    };
    crate::flow::ranges::render_sites(&result, &line_col)
}

/// `glint debug ast`: the syntax tree, as glsl-lang builds it.
pub fn debug_ast(input: &Input, settings: &Settings) -> String {
    let unknown = unknown_extensions(input);
    let registry = registry_with(&unknown.iter().map(String::as_str).collect::<Vec<_>>());
    let parsed =
        match super::limits::parse_within_limits(input, &debug_request(input, settings, &registry))
        {
            Ok(parsed) => parsed,
            Err(refusal) => return format!("no tree: {}\n", refusal.message),
        };
    let mut out = match &parsed.unit {
        Some(unit) => format!("{unit:#?}\n"),
        None => "no tree: the file did not parse\n".to_owned(),
    };
    for error in &parsed.errors {
        out.push_str(&format!(
            "error {:?} {:?}: {}\n",
            error.kind, error.span, error.message
        ));
    }
    out
}

/// A hash of the token stream the parser receives after preprocessing: two
/// define sets that give the same hash compile to the same shader.
pub fn token_hash(input: &Input, settings: &Settings) -> u128 {
    let unknown = unknown_extensions(input);
    let registry = registry_with(&unknown.iter().map(String::as_str).collect::<Vec<_>>());
    let request = debug_request(input, settings, &registry);
    let (tokens, error) = crate::syntax::parse::tokens(&request);
    let mut hasher = xxhash_rust::xxh3::Xxh3::new();
    for token in &tokens {
        hasher.update(token.kind.as_bytes());
        hasher.update(b"\0");
    }
    if let Some(error) = error {
        hasher.update(error.as_bytes());
    }
    hasher.digest128()
}
