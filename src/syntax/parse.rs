//! The one place that runs glsl-lang: preprocessing (with `#include`) and the
//! parse, with recovery so that one file reports several syntax errors.
//!
//! `parse` is deliberately non-generic: glsl-lang's generated parser is huge,
//! and every generic instantiation would compile it again.

use std::cell::RefCell;
use std::collections::{HashMap, HashSet};
use std::path::{Component, Path, PathBuf};
use std::rc::Rc;

use glsl_lang::ast;
use glsl_lang::lexer::full::fs::{FileSystem, PreprocessorExt};
use glsl_lang::parse::ParseOptions;
use glsl_lang_pp::exts::Registry;
use glsl_lang_pp::processor::fs::Processor;
use glsl_lang_pp::processor::nodes::{Define, DefineObject};
use glsl_lang_pp::processor::ProcessorStateBuilder;
use lang_util::error::ParseErrorKind;

use super::keywords::{mask_words, Renames};
use super::source::{SourceFile, SourceMap, Span};

/// What to parse and how.
pub struct ParseRequest<'a> {
    pub main: SourceFile,
    /// The directory that relative `#include "..."` in the main file start from.
    pub main_directory: PathBuf,
    /// The version to assume when the shader has no `#version` (110, 100, ...).
    pub default_version: u16,
    /// Words to rename before parsing because the shader's version does not reserve them.
    pub masked_words: HashSet<&'a str>,
    pub registry: &'a Registry,
    /// `-D NAME[=VALUE]`.
    pub defines: &'a [(String, Option<String>)],
    /// Folders that `#include` may read from (besides the main file's folder).
    pub include_roots: &'a [PathBuf],
    /// Allow includes outside every root.
    pub allow_include_outside_roots: bool,
    /// Stop after this many syntax errors.
    pub max_errors: usize,
    /// Names the parser must read as type names from the start: the builtin
    /// struct types the target declares (`gl_FogParameters`).
    pub type_names: Vec<String>,
    /// The preprocessed-token cap, as a factor of the source tokens (`syntax::expansion`).
    pub max_expansion: u64,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum SyntaxErrorKind {
    /// The parser met a token it did not expect, or the lexer a character it does not know.
    Syntax,
    /// The file ended inside a construct.
    UnexpectedEnd,
    /// A preprocessor error: `#error`, a malformed directive or macro.
    Preprocessor,
    IncludeNotFound,
    IncludeOutsideRoots,
    IncludeCycle,
}

/// A syntax error: data, not a diagnostic. The lint layer turns it into one.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SyntaxError {
    pub kind: SyntaxErrorKind,
    pub span: Span,
    pub message: String,
    pub notes: Vec<String>,
}

/// Parsing never fails: it returns what it could build and the errors it met.
#[derive(Debug)]
pub struct ParseOutput {
    pub sources: SourceMap,
    /// `None` when the file could not be parsed even after recovery.
    pub unit: Option<ast::TranslationUnit>,
    pub errors: Vec<SyntaxError>,
    pub renames: Renames,
    /// The text given to the parser for each file (after masking and recovery blanks).
    pub parsed_texts: Vec<String>,
    /// Identifiers in regions that recovery blanked: a later "not declared" for one
    /// of them is a consequence of the syntax error, not a finding of its own.
    pub recovered_names: HashSet<String>,
    /// `Some(cap)` when preprocessing would pass the token cap: nothing was parsed.
    pub expansion_cap: Option<u64>,
    /// The `#define` and `#undef` lines the preprocessor acted on (none in an
    /// inactive `#if` region), in the order it met them; empty when the file
    /// did not parse.
    pub macros: Vec<MacroDirective>,
    /// Where the `#extension` lines the preprocessor acted on start (none in
    /// an inactive `#if` region); `None` when the file did not parse.
    pub active_extensions: Option<Vec<Span>>,
    /// The `precise x;` redeclarations (GLSL 4.00 §4.7), which the tree holds
    /// as `Invariant` declarations: their ordinals among the tree's `Invariant`
    /// declarations in source order (`sema::qualifiers::precise_redeclarations`
    /// turns them into nodes).
    pub precise_redeclarations: Vec<u32>,
}

/// The directives a parse's preprocessor acted on.
#[derive(Default)]
pub(super) struct ActiveDirectives {
    pub(super) macros: Vec<MacroDirective>,
    extensions: Vec<Span>,
}

/// An active `#define` or `#undef`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct MacroDirective {
    pub name: String,
    /// The whole directive line.
    pub span: Span,
    pub kind: MacroDirectiveKind,
}

#[derive(Debug, Clone, PartialEq, Eq)]
pub enum MacroDirectiveKind {
    Define {
        /// A function-like macro's parameters.
        parameters: Option<Vec<String>>,
        /// The replacement list, each run of white space as one space.
        body: String,
    },
    Undef,
}

/// The `#define`/`#undef` and `#extension` lines among a lexer's active
/// directives.
fn macro_directives(directives: glsl_lang::lexer::full::Directives) -> ActiveDirectives {
    use glsl_lang_pp::processor::event::DirectiveKind;
    use glsl_lang_pp::processor::nodes::DefineKind;
    let normalized = |text: String| text.split_whitespace().collect::<Vec<_>>().join(" ");
    let extensions = directives
        .directives()
        .iter()
        .filter(|directive| matches!(directive.kind(), DirectiveKind::Extension(_)))
        .map(|directive| {
            let range = directive.text_range();
            Span::new(
                range.source_id().number(),
                usize::from(range.range().start()),
                usize::from(range.range().end()),
            )
        })
        .collect();
    let macros = directives
        .directives()
        .iter()
        .filter_map(|directive| {
            let range = directive.text_range();
            let span = Span::new(
                range.source_id().number(),
                usize::from(range.range().start()),
                usize::from(range.range().end()),
            );
            let (name, kind) = match directive.kind() {
                DirectiveKind::Define(define) => {
                    let (parameters, body) = match define.kind() {
                        DefineKind::Object(object) => (None, object.body().text().to_string()),
                        DefineKind::Function(function) => (
                            Some(function.arg_names().iter().map(|a| a.to_string()).collect()),
                            function.body().text().to_string(),
                        ),
                    };
                    (
                        define.name().to_owned(),
                        MacroDirectiveKind::Define {
                            parameters,
                            body: normalized(body),
                        },
                    )
                }
                DirectiveKind::Undef(undef) => (undef.ident.to_string(), MacroDirectiveKind::Undef),
                _ => return None,
            };
            Some(MacroDirective { name, span, kind })
        })
        .collect();
    ActiveDirectives { macros, extensions }
}

#[derive(Debug, Clone, thiserror::Error)]
pub(super) enum IncludeError {
    #[error("cannot find `{0}`")]
    NotFound(String),
    #[error("`{0}` is outside every include root")]
    OutsideRoots(String),
    #[error("cannot read `{0}`: {1}")]
    Read(String, String),
}

/// Files seen by the preprocessor, shared between the processor and the recovery loop.
#[derive(Default)]
pub(super) struct Files {
    /// Canonical path → index in `order`.
    by_path: HashMap<PathBuf, usize>,
    /// For each file id above 0, in the order the processor read them.
    order: Vec<IncludedFile>,
}

struct IncludedFile {
    canonical: PathBuf,
    source: SourceFile,
    /// The text handed to the parser (masked, with recovery blanks).
    parse_text: String,
}

struct GlintFs {
    /// Parse texts carried over from earlier attempts (recovery blanks), by canonical path.
    overrides: HashMap<PathBuf, String>,
    roots: Vec<PathBuf>,
    allow_outside: bool,
    masked_words: HashSet<String>,
    files: Rc<RefCell<Files>>,
    renames: Rc<RefCell<Renames>>,
}

impl FileSystem for GlintFs {
    type Error = IncludeError;

    fn canonicalize(&self, path: &Path) -> Result<PathBuf, Self::Error> {
        // Called once per `#include` the preprocessor opens (it caches reads).
        super::expansion::charge_include();
        let shown = shown_path(path);
        let mut candidates = vec![path.to_path_buf()];
        // Windows-style separators in an include name.
        if shown.contains('\\') {
            candidates.push(PathBuf::from(shown.replace('\\', "/")));
        }
        if path.is_absolute() {
            // ARB_shading_language_include names are absolute in a virtual tree:
            // look them up under each include root.
            let relative: PathBuf = path
                .components()
                .filter(|c| matches!(c, Component::Normal(_)))
                .collect();
            candidates.extend(self.roots.iter().map(|root| root.join(&relative)));
        }
        for candidate in candidates {
            let Ok(canonical) = std::fs::canonicalize(&candidate) else {
                continue;
            };
            if !canonical.is_file() {
                continue;
            }
            let inside = self.roots.iter().any(|root| {
                std::fs::canonicalize(root).is_ok_and(|root| canonical.starts_with(root))
            });
            if inside || self.allow_outside {
                return Ok(canonical);
            }
            return Err(IncludeError::OutsideRoots(shown));
        }
        Err(IncludeError::NotFound(shown))
    }

    fn exists(&self, path: &Path) -> bool {
        path.is_file()
    }

    fn read(&self, path: &Path) -> Result<std::borrow::Cow<'_, str>, Self::Error> {
        let mut files = self.files.borrow_mut();
        if let Some(&index) = files.by_path.get(path) {
            return Ok(with_final_newline(&files.order[index].parse_text).into());
        }
        let bytes =
            std::fs::read(path).map_err(|e| IncludeError::Read(shown_path(path), e.to_string()))?;
        let source = SourceFile::from_bytes(path, &bytes);
        let parse_text = match self.overrides.get(path) {
            Some(text) => text.clone(),
            None => {
                let mut text = prepare_text(&source);
                let words: HashSet<&str> = self.masked_words.iter().map(String::as_str).collect();
                mask_words(&mut text, &words, &mut self.renames.borrow_mut());
                text
            }
        };
        let index = files.order.len();
        files.by_path.insert(path.to_path_buf(), index);
        files.order.push(IncludedFile {
            canonical: path.to_path_buf(),
            source,
            parse_text: parse_text.clone(),
        });
        Ok(with_final_newline(&parse_text).into())
    }
}

/// A path for messages: relative to the working directory when it is under it,
/// so that messages do not depend on where a checkout lives.
pub fn shown_path(path: &Path) -> String {
    for base in working_directory() {
        if let Ok(relative) = path.strip_prefix(base) {
            return relative.display().to_string();
        }
    }
    path.display().to_string()
}

/// The working directory as the process sees it and canonicalized, read once.
pub fn working_directory() -> &'static [PathBuf] {
    static CWD: std::sync::OnceLock<Vec<PathBuf>> = std::sync::OnceLock::new();
    CWD.get_or_init(|| match std::env::current_dir() {
        Ok(cwd) => {
            let canonical = std::fs::canonicalize(&cwd).unwrap_or_else(|_| cwd.clone());
            vec![cwd, canonical]
        }
        Err(_) => Vec::new(),
    })
}

/// The text with a line break at its end. glsl-lang-pp loops forever on a `##`
/// that ends the file (`#define a##` without a newline); a final newline adds no
/// column, so every offset and position stays as it was.
fn with_final_newline(text: &str) -> String {
    let mut text = text.to_owned();
    if !text.ends_with('\n') {
        text.push('\n');
    }
    text
}

/// Replaces what the lexer must not see (a BOM, NUL bytes, replacement characters)
/// with spaces of the same byte length; encoding problems are reported elsewhere.
fn prepare_text(source: &SourceFile) -> String {
    let mut text = source.text.clone();
    blank_comment_stars(&mut text);
    neutralize_wide_int_literals(&mut text);
    neutralize_sized_literals(&mut text);
    if text.contains(['\u{feff}', '\u{fffd}', '\0']) {
        text = text
            .chars()
            .map(|c| match c {
                '\u{feff}' | '\u{fffd}' => "   ".to_owned(),
                '\0' => " ".to_owned(),
                other => other.to_string(),
            })
            .collect();
    }
    text
}

/// glsl-lang-pp's lexer misses the end of a block comment that ends in an even run
/// of `*` (`/***/`, `/* x **/`); the `*`s inside comment bodies are replaced by
/// spaces, which changes nothing that is parsed.
fn blank_comment_stars(text: &mut String) {
    if !text.contains("**") {
        return;
    }
    let mut bytes = std::mem::take(text).into_bytes();
    let mut index = 0;
    let mut in_line_comment = false;
    while index + 1 < bytes.len() {
        match (bytes[index], bytes[index + 1]) {
            (b'\n', _) => in_line_comment = false,
            (b'/', b'/') if !in_line_comment => in_line_comment = true,
            (b'/', b'*') if !in_line_comment => {
                let body = index + 2;
                let mut end = body;
                while end + 1 < bytes.len() && !(bytes[end] == b'*' && bytes[end + 1] == b'/') {
                    end += 1;
                }
                let stop = end.min(bytes.len());
                for byte in &mut bytes[body..stop] {
                    if *byte == b'*' {
                        *byte = b' ';
                    }
                }
                index = end + 2;
                continue;
            }
            _ => {}
        }
        index += 1;
    }
    *text = String::from_utf8(bytes).expect("ASCII replaced by ASCII");
}

/// The byte ranges of the numeric literal tokens of `text` (a digit that starts a
/// token, through the letters, digits, `_` and `.` that follow), outside comments.
fn number_tokens(text: &str) -> Vec<std::ops::Range<usize>> {
    let bytes = text.as_bytes();
    let word = |b: u8| b.is_ascii_alphanumeric() || b == b'_' || b == b'.';
    let mut tokens = Vec::new();
    let mut index = 0;
    while index < bytes.len() {
        let byte = bytes[index];
        if byte == b'/' && bytes.get(index + 1) == Some(&b'/') {
            index = text[index..].find('\n').map_or(bytes.len(), |o| index + o);
            continue;
        }
        if byte == b'/' && bytes.get(index + 1) == Some(&b'*') {
            index = text[index + 2..]
                .find("*/")
                .map_or(bytes.len(), |o| index + 2 + o + 2);
            continue;
        }
        if byte.is_ascii_digit() && (index == 0 || !word(bytes[index - 1])) {
            let start = index;
            while index < bytes.len() && word(bytes[index]) {
                index += 1;
            }
            tokens.push(start..index);
            continue;
        }
        index += 1;
    }
    tokens
}

/// Extensions that define literal suffixes glsl-lang's lexer does not know:
/// `l`/`L`, `ul`/`UL` (64-bit integers), `s`/`S`, `us`/`US` (16-bit integers),
/// `hf`/`HF` (16-bit floats).
const SIZED_LITERAL_EXTENSIONS: &[&str] = &[
    "GL_ARB_gpu_shader_int64",
    "GL_AMD_gpu_shader_int64",
    "GL_AMD_gpu_shader_int16",
    "GL_AMD_gpu_shader_half_float",
    "GL_NV_gpu_shader5",
    "GL_EXT_shader_explicit_arithmetic_types",
];

/// Where one of [`SIZED_LITERAL_EXTENSIONS`] is named, a sized literal's suffix
/// becomes spaces (`123L` → `123 `, `7UL` → `7U `, `1.5hf` → `1.5  `) and digits
/// of a value beyond 32 bits become zeros, so that the lexer reads an ordinary
/// literal of the same length. glint does not type these literals (their types
/// are extension types), so nothing is judged from the rewritten value.
fn neutralize_sized_literals(text: &mut String) {
    if !SIZED_LITERAL_EXTENSIONS.iter().any(|e| text.contains(e)) {
        return;
    }
    let tokens = number_tokens(text);
    let mut bytes = std::mem::take(text).into_bytes();
    for std::ops::Range { start, end: index } in tokens {
        let token = std::str::from_utf8(&bytes[start..index])
            .expect("ASCII token")
            .to_owned();
        let hex = token.starts_with("0x") || token.starts_with("0X");
        let lower = token.to_ascii_lowercase();
        let suffix = if lower.ends_with("lf") {
            0
        } else if !hex && lower.ends_with("hf") {
            2
        } else if lower.ends_with('l') || lower.ends_with('s') {
            // `ul` and `us` keep their `u`.
            1
        } else {
            0
        };
        if suffix == 0 {
            continue;
        }
        let keep = index - suffix;
        for byte in &mut bytes[keep..index] {
            *byte = b' ';
        }
        let digits = std::str::from_utf8(&bytes[start..keep]).expect("ASCII token");
        let digits = digits.trim_end_matches(['u', 'U']);
        let wide = if hex {
            u64::from_str_radix(&digits[2..], 16).map_or(true, |v| v > u64::from(u32::MAX))
        } else if digits.bytes().all(|b| b.is_ascii_digit()) {
            digits
                .parse::<u64>()
                .map_or(true, |v| v > u64::from(u32::MAX))
        } else {
            false
        };
        if wide {
            let first = start + if hex { 2 } else { 0 };
            let end = start + digits.len();
            for byte in &mut bytes[first..end] {
                *byte = b'0';
            }
        }
    }
    *text = String::from_utf8(bytes).expect("ASCII replaced by ASCII");
}

/// A signed integer literal whose bit pattern fits 32 bits but exceeds `INT_MAX`
/// (`0xffffffff`, `2147483648`) is valid GLSL ("the bit pattern of the literal is
/// always used unmodified", GLSL 4.60 §4.1.3), but glsl-lang rejects it. Such a
/// literal is rewritten to zeros of the same length before parsing; its value is
/// read back from the original text when one is needed.
fn neutralize_wide_int_literals(text: &mut String) {
    let mut hits = Vec::new();
    for range in number_tokens(text) {
        let token = &text[range.clone()];
        let value = if let Some(hex) = token
            .strip_prefix("0x")
            .or_else(|| token.strip_prefix("0X"))
        {
            u64::from_str_radix(hex, 16).ok()
        } else if token.bytes().all(|b| b.is_ascii_digit()) {
            if token.len() > 1 && token.starts_with('0') {
                u64::from_str_radix(&token[1..], 8).ok()
            } else {
                token.parse::<u64>().ok()
            }
        } else {
            None
        };
        if value.is_some_and(|v| v > i32::MAX as u64 && v <= u32::MAX as u64) {
            hits.push(range);
        }
    }
    if hits.is_empty() {
        return;
    }
    let mut bytes = std::mem::take(text).into_bytes();
    for hit in hits {
        for byte in &mut bytes[hit] {
            *byte = b'0';
        }
    }
    *text = String::from_utf8(bytes).expect("ASCII replaced by ASCII");
}

/// Parses a shader. Never fails: errors come back as data.
pub fn parse(request: &ParseRequest<'_>) -> ParseOutput {
    let renames = Rc::new(RefCell::new(Renames::default()));
    let mut main_text = prepare_text(&request.main);
    mask_words(
        &mut main_text,
        &request.masked_words,
        &mut renames.borrow_mut(),
    );

    let mut roots = vec![request.main_directory.clone()];
    roots.extend(request.include_roots.iter().cloned());
    let masked: HashSet<String> = request.masked_words.iter().map(|w| w.to_string()).collect();

    let mut errors: Vec<SyntaxError> = Vec::new();
    // A file without the word `include` (and no line continuation that could
    // split it) opens no other file, and neither does one whose directive scan
    // finds no `#include` line: the two scans that follow includes (each
    // scanning the main file again) are spared.
    let may_include = (main_text.contains("include") || main_text.contains('\\'))
        && !super::directives::scan(0, &main_text).includes.is_empty();
    let cycles = if may_include {
        super::includes::find_cycles(&main_text, &request.main_directory, &roots)
    } else {
        Vec::new()
    };
    for cycle in cycles {
        let chain: Vec<String> = cycle.chain.iter().map(|p| shown_path(p)).collect();
        errors.push(SyntaxError {
            kind: SyntaxErrorKind::IncludeCycle,
            span: Span::new(0, cycle.directive.start, cycle.directive.end),
            message: "`#include` leads into an include cycle".into(),
            notes: vec![
                format!("the cycle: {}", chain.join(" → ")),
                "no include guard breaks it, so preprocessing would never end".into(),
            ],
        });
        blank(&mut main_text, cycle.directive);
    }
    let reachable = if may_include {
        super::expansion::reachable(&main_text, &request.main_directory, &roots)
    } else {
        super::expansion::Reachable {
            texts: vec![main_text.clone()],
            includes: vec![Vec::new()],
        }
    };
    let (source_tokens, estimate) = super::expansion::measure(&reachable);
    let cap = super::expansion::cap(
        source_tokens,
        request.max_expansion,
        crate::lint::limits::EXPANSION_ALLOWANCE,
    );
    if estimate > cap as f64 {
        let mut output = finish(request, main_text, Files::default(), None, errors, &renames);
        output.expansion_cap = Some(cap);
        return output;
    }
    // Blanked regions carried from one attempt to the next, per canonical include path.
    let mut include_texts: HashMap<PathBuf, String> = HashMap::new();
    let mut seen_positions: HashSet<(usize, u32)> = HashSet::new();
    let mut attempts = 0;
    // The token stream recorded after the first failure (`syntax::replay`):
    // later attempts parse it instead of preprocessing the text again.
    let mut recording: Option<super::replay::Recording> = None;

    loop {
        let (attempt, mut files) = match recording.as_mut() {
            Some(record) => {
                let attempt = replay_attempt(request, record, &main_text);
                (attempt, std::mem::take(&mut record.files))
            }
            None => {
                let files = Rc::new(RefCell::new(Files::default()));
                let fs = GlintFs {
                    roots: roots.clone(),
                    allow_outside: request.allow_include_outside_roots,
                    masked_words: masked.clone(),
                    overrides: include_texts.clone(),
                    files: files.clone(),
                    renames: renames.clone(),
                };
                let attempt = match run_parser(request, fs, &main_text, cap, attempts == 0) {
                    Run::Recorded(record) => {
                        recording = Some(*record);
                        continue;
                    }
                    Run::Attempt(attempt) => attempt,
                };
                let files = Rc::try_unwrap(files)
                    .map(RefCell::into_inner)
                    .unwrap_or_else(|shared| std::mem::take(&mut *shared.borrow_mut()));
                (attempt, files)
            }
        };

        // File ids: 0 is the main file; the processor numbers includes in the order it
        // first parses them, which is the order of `read` calls.
        let file_index = |id: u32| -> Option<usize> {
            if id == 0 {
                None
            } else {
                Some(id as usize - 1)
            }
        };

        match attempt {
            Attempt::Parsed(unit, active, precise) => {
                let mut output = finish(request, main_text, files, Some(*unit), errors, &renames);
                output.precise_redeclarations = precise;
                output.macros = active.macros;
                output.active_extensions = Some(active.extensions);
                return output;
            }
            Attempt::Capped => {
                let mut output = finish(request, main_text, files, None, errors, &renames);
                output.expansion_cap = Some(cap);
                return output;
            }
            Attempt::Failed(failure) => {
                let file_id = failure.span.file;
                let key = (file_id as usize, failure.span.start);
                let repeated = !seen_positions.insert(key);
                if !repeated {
                    errors.push(failure.error(file_id));
                }
                let stop = failure.kind == SyntaxErrorKind::UnexpectedEnd
                    || errors.len() >= request.max_errors
                    || attempts >= request.max_errors * 2;
                attempts += 1;
                if stop {
                    return finish(request, main_text, files, None, errors, &renames);
                }
                // Blank the failing region and try again; when the same place fails
                // again, blank its whole line, and give up when that changes nothing.
                let mut region = failure.blank.clone();
                if repeated || region.is_empty() {
                    let file_text = match file_index(file_id) {
                        None => main_text.clone(),
                        Some(index) => files
                            .order
                            .get(index)
                            .map(|f| f.parse_text.clone())
                            .unwrap_or_default(),
                    };
                    region = line_region(&file_text, failure.span.start as usize);
                    let unchanged = file_text
                        .get(region.clone())
                        .is_none_or(|t| t.bytes().all(|b| b == b' ' || b == b'\r' || b == b'\t'));
                    if unchanged {
                        return finish(request, main_text, files, None, errors, &renames);
                    }
                }
                // The recorded stream goes on only where blanking the text
                // would change nothing but the failing statement's tokens.
                let replayed = recording
                    .take()
                    .filter(|_| failure.kind == SyntaxErrorKind::Syntax);
                recording = replayed.and_then(|mut record| {
                    let text = match file_index(file_id) {
                        None => main_text.as_str(),
                        Some(index) => files.order.get(index)?.parse_text.as_str(),
                    };
                    record
                        .blank(file_id, text, region.clone())
                        .then_some(record)
                });
                match file_index(file_id) {
                    None => blank(&mut main_text, region),
                    Some(index) => {
                        if let Some(file) = files.order.get_mut(index) {
                            blank(&mut file.parse_text, region);
                            include_texts.insert(file.canonical.clone(), file.parse_text.clone());
                        } else {
                            return finish(request, main_text, files, None, errors, &renames);
                        }
                    }
                }
                if let Some(record) = recording.as_mut() {
                    record.files = std::mem::take(&mut files);
                }
            }
        }
    }
}

fn finish(
    request: &ParseRequest<'_>,
    main_text: String,
    files: Files,
    unit: Option<ast::TranslationUnit>,
    mut errors: Vec<SyntaxError>,
    renames: &Rc<RefCell<Renames>>,
) -> ParseOutput {
    let mut sources = SourceMap::new(request.main.clone());
    let mut parsed_texts = vec![main_text];
    for file in files.order {
        sources.add(file.source);
        parsed_texts.push(file.parse_text);
    }
    // Errors in files the processor did not hand back (should not happen) go to the main file.
    for error in &mut errors {
        if error.span.file as usize >= sources.files().len() {
            error.span = Span::new(0, 0, 0);
        }
    }
    errors.sort_by_key(|e| (e.span.file, e.span.start));
    // Messages name tokens as the parser saw them; show renamed words as written.
    let renames = renames.borrow().clone();
    for error in &mut errors {
        for (replacement, original) in renames.map() {
            let quoted = format!("`{replacement}`");
            if error.message.contains(&quoted) {
                error.message = error.message.replace(&quoted, &format!("`{original}`"));
            }
        }
    }
    let mut recovered_names = HashSet::new();
    for (file, parsed) in sources.files().iter().zip(&parsed_texts) {
        collect_blanked_names(&file.text, parsed, &mut recovered_names);
    }
    ParseOutput {
        sources,
        unit,
        errors,
        renames,
        parsed_texts,
        recovered_names,
        expansion_cap: None,
        macros: Vec::new(),
        active_extensions: None,
        precise_redeclarations: Vec::new(),
    }
}

/// Identifiers of `original` whose bytes recovery replaced by spaces in `parsed`.
fn collect_blanked_names(original: &str, parsed: &str, names: &mut HashSet<String>) {
    let (original_bytes, parsed_bytes) = (original.as_bytes(), parsed.as_bytes());
    if original_bytes.len() != parsed_bytes.len() {
        return;
    }
    let mut index = 0;
    while index < original_bytes.len() {
        let byte = original_bytes[index];
        if byte.is_ascii_alphabetic() || byte == b'_' {
            let start = index;
            while index < original_bytes.len()
                && (original_bytes[index].is_ascii_alphanumeric() || original_bytes[index] == b'_')
            {
                index += 1;
            }
            if parsed_bytes[start..index].iter().all(|&b| b == b' ') {
                names.insert(original[start..index].to_owned());
            }
        } else {
            index += 1;
        }
    }
}

fn blank(text: &mut String, region: std::ops::Range<usize>) {
    let end = region.end.min(text.len());
    let start = region.start.min(end);
    let mut bytes = std::mem::take(text).into_bytes();
    for byte in &mut bytes[start..end] {
        if *byte != b'\n' && *byte != b'\r' {
            *byte = b' ';
        }
    }
    // Blanking may split a multi-byte character at the region's edges; those are
    // replaced by spaces as well.
    *text = String::from_utf8(bytes).unwrap_or_else(|e| {
        let bytes = e.into_bytes();
        String::from_utf8_lossy(&bytes)
            .chars()
            .map(|c| if c == '\u{fffd}' { ' ' } else { c })
            .collect()
    });
}

enum Attempt {
    /// The tree, the directives acted on, and the ordinals of its `precise x;`
    /// redeclarations (`descent::take_precise_redeclarations`).
    Parsed(Box<ast::TranslationUnit>, ActiveDirectives, Vec<u32>),
    /// The preprocessed tokens reached the cap (`syntax::expansion`).
    Capped,
    Failed(Failure),
}

struct Failure {
    kind: SyntaxErrorKind,
    span: Span,
    message: String,
    notes: Vec<String>,
    /// The region to blank before the next attempt, in the failing file.
    blank: std::ops::Range<usize>,
}

impl Failure {
    fn error(&self, file: u32) -> SyntaxError {
        SyntaxError {
            kind: self.kind,
            span: Span { file, ..self.span },
            message: self.message.clone(),
            notes: self.notes.clone(),
        }
    }
}

/// A starting state built on this thread, with what it was built from: the
/// registry's extension names in its iteration order, and the macros.
struct CachedState {
    extensions: Vec<glsl_lang_pp::exts::names::ExtNameAtom>,
    defines: Vec<(String, Option<String>)>,
    state: glsl_lang_pp::processor::ProcessorState,
}

/// How many starting states a thread keeps: a suite mixes a few sets of
/// macros (`GL_compatibility_profile` for some versions, a stage macro).
const CACHED_STATES: usize = 4;

thread_local! {
    /// Most recently used last.
    static STATES: RefCell<Vec<CachedState>> = const { RefCell::new(Vec::new()) };
}

/// The preprocessor's starting state: the registry and the `-D` macros. It
/// defines a macro for every extension of the registry, which cost a file as
/// much as its directive scan: the states are kept per thread and built
/// again only for a registry that names other extensions (or the same in
/// another order, which builds the same state) or other macros. Each run of
/// the preprocessor takes its own copy (it defines and undefines as it goes).
fn processor_state(request: &ParseRequest<'_>) -> glsl_lang_pp::processor::ProcessorState {
    STATES.with(|cache| {
        let mut cache = cache.borrow_mut();
        let extension_count = request.registry.all().count();
        let hit = cache.iter().position(|cached| {
            cached.defines == request.defines
                && cached.extensions.len() == extension_count
                && cached
                    .extensions
                    .iter()
                    .zip(request.registry.all())
                    .all(|(name, spec)| name == spec.name())
        });
        if let Some(index) = hit {
            let cached = cache.remove(index);
            let state = cached.state.clone();
            cache.push(cached);
            return state;
        }
        let state = build_processor_state(request);
        if cache.len() == CACHED_STATES {
            cache.remove(0);
        }
        cache.push(CachedState {
            extensions: request
                .registry
                .all()
                .map(|spec| spec.name().clone())
                .collect(),
            defines: request.defines.to_vec(),
            state: state.clone(),
        });
        state
    })
}

fn build_processor_state(request: &ParseRequest<'_>) -> glsl_lang_pp::processor::ProcessorState {
    let mut state = ProcessorStateBuilder::new(request.registry);
    for (name, value) in request.defines {
        let body = value.as_deref().unwrap_or("1");
        if let Ok(object) = body.parse::<DefineObject>() {
            state = state.definition(Define::object(name.as_str().into(), object, false));
        }
    }
    state.finish()
}

/// Which parser `run_parser` uses (see [`with_parser`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ParserChoice {
    /// glint's recursive-descent parser (`syntax::descent`); on any syntax error
    /// glsl-lang's parser runs again over the same tokens, so that errors and
    /// recovery are glsl-lang's, and recovery parses the recorded token
    /// stream again (`syntax::replay`).
    DescentThenGlslLang,
    /// As `DescentThenGlslLang`, but every attempt of recovery preprocesses
    /// the blanked text again and runs glsl-lang's parser on it: the
    /// reference the replay is tested against.
    DescentThenGlslLangFromText,
    /// glsl-lang's LALR parser only.
    GlslLang,
    /// The recursive-descent parser only: where it gives up, the attempt fails
    /// with a placeholder error and recovery stops (for the differential test).
    DescentOnly,
}

thread_local! {
    static PARSER: std::cell::Cell<ParserChoice> =
        const { std::cell::Cell::new(ParserChoice::DescentThenGlslLang) };
}

/// Runs `job` with `choice` as this thread's parser.
pub fn with_parser<R>(choice: ParserChoice, job: impl FnOnce() -> R) -> R {
    let previous = PARSER.with(|parser| parser.replace(choice));
    struct Restore(ParserChoice);
    impl Drop for Restore {
        fn drop(&mut self) {
            PARSER.with(|parser| parser.set(self.0));
        }
    }
    let _restore = Restore(previous);
    job()
}

impl GlintFs {
    /// The same file system for another run of the preprocessor.
    fn again(&self) -> GlintFs {
        GlintFs {
            overrides: self.overrides.clone(),
            roots: self.roots.clone(),
            allow_outside: self.allow_outside,
            masked_words: self.masked_words.clone(),
            files: self.files.clone(),
            renames: self.renames.clone(),
        }
    }
}

/// What [`run_parser`] did: an attempt, or, where the descent parser gave
/// up, a recording of the token stream for the attempts of recovery.
enum Run {
    Attempt(Attempt),
    Recorded(Box<super::replay::Recording>),
}

/// One attempt from the text. `first` is false once an attempt failed: the
/// descent parser would stop at an error again, so the token stream is
/// recorded at once.
fn run_parser(
    request: &ParseRequest<'_>,
    fs: GlintFs,
    main_text: &str,
    cap: u64,
    first: bool,
) -> Run {
    let choice = PARSER.with(std::cell::Cell::get);
    if choice == ParserChoice::GlslLang {
        return Run::Attempt(run_glsl_lang(request, fs, main_text, cap));
    }
    if choice == ParserChoice::DescentThenGlslLangFromText && !first {
        return Run::Attempt(run_glsl_lang(request, fs, main_text, cap));
    }
    let fallback = fs.again();
    if first || choice == ParserChoice::DescentOnly {
        let keep = choice == ParserChoice::DescentThenGlslLang;
        match run_descent(request, fs, main_text, cap, keep) {
            Descent::Parsed(unit, macros, precise) => {
                return Run::Attempt(Attempt::Parsed(unit, macros, precise))
            }
            Descent::Recorded(record) => return Run::Recorded(record),
            Descent::GaveUp => {}
        }
    }
    if choice == ParserChoice::DescentOnly {
        return Run::Attempt(Attempt::Failed(Failure {
            kind: SyntaxErrorKind::UnexpectedEnd,
            span: Span::new(0, 0, 0),
            message: "the recursive-descent parser gave up".into(),
            notes: Vec::new(),
            blank: 0..0,
        }));
    }
    // The files the first run read are read again, in the same order.
    *fallback.files.borrow_mut() = Files::default();
    if choice == ParserChoice::DescentThenGlslLangFromText {
        return Run::Attempt(run_glsl_lang(request, fallback, main_text, cap));
    }
    let again = fallback.again();
    match record_stream(request, fallback, main_text, cap) {
        Recorded::Stream(record) => Run::Recorded(record),
        Recorded::Capped => Run::Attempt(Attempt::Capped),
        Recorded::Panicked => {
            *again.files.borrow_mut() = Files::default();
            Run::Attempt(run_glsl_lang(request, again, main_text, cap))
        }
    }
}

enum Recorded {
    Stream(Box<super::replay::Recording>),
    Capped,
    /// glsl-lang-pp panicked (see [`run_glsl_lang`]): its parser's run
    /// reports that.
    Panicked,
}

/// The preprocessor every run from the text uses: `fs`, with `#include <...>`
/// searching the roots (the main file's folder first).
fn processor(fs: GlintFs) -> Processor<GlintFs> {
    let roots = fs.roots.clone();
    let mut processor = Processor::new_with_fs(fs);
    processor.system_paths_mut().extend(roots);
    processor
}

/// The main text (with a final newline) opened in `processor` for lexing,
/// with the request's starting state and extension registry.
fn open_main<'p>(
    processor: &'p mut Processor<GlintFs>,
    request: &ParseRequest<'p>,
    main_text: &str,
) -> glsl_lang::lexer::full::fs::File<'p, 'p, GlintFs> {
    processor
        .open_source(&with_final_newline(main_text), &request.main_directory)
        .with_state(processor_state(request))
        .with_registry(request.registry)
}

fn parse_options(request: &ParseRequest<'_>) -> ParseOptions {
    ParseOptions {
        default_version: request.default_version,
        ..ParseOptions::default()
    }
}

/// The parse context of a run that parses: the text's subroutine type names
/// and the request's type names, known from the start.
fn parse_context(request: &ParseRequest<'_>, main_text: &str) -> glsl_lang::parse::ParseContext {
    let context = glsl_lang::parse::ParseContext::new_with_policy(SubroutineTypes::scan(main_text));
    for name in &request.type_names {
        context.add_type_name(ast::IdentifierData::from(name.as_str()).into());
    }
    context
}

/// Preprocesses and lexes the text to the end, recording what the lexer hands out.
fn record_stream(request: &ParseRequest<'_>, fs: GlintFs, main_text: &str, cap: u64) -> Recorded {
    use glsl_lang::lexer::LangLexer;

    let files = fs.files.clone();
    let mut processor = processor(fs);
    let file = open_main(&mut processor, request, main_text);
    let options = parse_options(request);
    let limit = super::expansion::limit_stream(cap);
    IN_PARSER.with(|flag| flag.set(true));
    // A context that learns no type name (nothing parses): the replay reads
    // every name again through the parse's own.
    let context = glsl_lang::parse::ParseContext::default();
    let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        let lexer =
            super::expansion::Capped::<glsl_lang::lexer::full::fs::Lexer<'_, '_, GlintFs>>::new(
                file, &options,
            );
        let mut tokens = lexer.run(context.clone());
        let mut record = super::replay::record(Vec::new(), &mut tokens, &context, request.defines);
        record.set_directives(macro_directives(tokens.into_inner().into_directives()));
        record
    }));
    IN_PARSER.with(|flag| flag.set(false));
    if limit.hit() {
        return Recorded::Capped;
    }
    match result {
        Ok(mut record) => {
            record.files = std::mem::take(&mut *files.borrow_mut());
            Recorded::Stream(Box::new(record))
        }
        Err(_) => Recorded::Panicked,
    }
}

static REPLAYED: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);

/// How many attempts of recovery this process ran over a recorded stream
/// (for the test that compares them with recovery from the text).
pub fn replayed_attempts() -> usize {
    REPLAYED.load(std::sync::atomic::Ordering::Relaxed)
}

/// One attempt of recovery over the recorded stream.
fn replay_attempt(
    request: &ParseRequest<'_>,
    record: &mut super::replay::Recording,
    main_text: &str,
) -> Attempt {
    let options = parse_options(request);
    let context = parse_context(request, main_text);
    REPLAYED.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    IN_PARSER.with(|flag| flag.set(true));
    let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        record.attempt(&context, &options)
    }));
    IN_PARSER.with(|flag| flag.set(false));
    match result {
        Ok(Ok(unit)) => Attempt::Parsed(
            Box::new(unit),
            record.directives.take().unwrap_or_default(),
            Vec::new(),
        ),
        Ok(Err(error)) => {
            let file_id = error.current_file().map(|f| f.number()).unwrap_or(0);
            let text = match file_id {
                0 => main_text,
                file => record
                    .files
                    .order
                    .get(file as usize - 1)
                    .map_or("", |f| f.parse_text.as_str()),
            };
            describe_failure(*error, file_id, text)
        }
        Err(_) => end_of_file_failure(main_text),
    }
}

/// What [`run_descent`] did.
enum Descent {
    Parsed(Box<ast::TranslationUnit>, ActiveDirectives, Vec<u32>),
    /// It gave up, and the stream it read is recorded to the end.
    Recorded(Box<super::replay::Recording>),
    /// It gave up (a syntax or lexical error, the token cap, a panic of the
    /// preprocessor, deep nesting) with no recording.
    GaveUp,
}

/// The recursive-descent parse over glsl-lang's preprocessor and lexer, as
/// [`run_glsl_lang`] sets them up. With `keep`, the tokens it reads are kept
/// ([`super::replay::Tee`]), and where it gives up the rest of the stream is
/// recorded too, for recovery.
fn run_descent(
    request: &ParseRequest<'_>,
    fs: GlintFs,
    main_text: &str,
    cap: u64,
    keep: bool,
) -> Descent {
    use glsl_lang::lexer::LangLexer;

    let files = fs.files.clone();
    let mut processor = processor(fs);
    let file = open_main(&mut processor, request, main_text);
    let options = parse_options(request);
    let limit = super::expansion::limit_stream(cap);
    IN_PARSER.with(|flag| flag.set(true));
    let context = parse_context(request, main_text);
    let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        let lexer =
            super::expansion::Capped::<glsl_lang::lexer::full::fs::Lexer<'_, '_, GlintFs>>::new(
                file, &options,
            );
        let mut tokens = lexer.run(context.clone());
        if !keep {
            return match super::descent::parse_translation_unit(&mut tokens, &context) {
                Some(unit) => Descent::Parsed(
                    Box::new(unit),
                    macro_directives(tokens.into_inner().into_directives()),
                    super::descent::take_precise_redeclarations(),
                ),
                None => Descent::GaveUp,
            };
        }
        let mut tee = super::replay::Tee::new(&mut tokens, context.clone());
        if let Some(unit) = super::descent::parse_translation_unit(&mut tee, &context) {
            return Descent::Parsed(
                Box::new(unit),
                macro_directives(tokens.into_inner().into_directives()),
                super::descent::take_precise_redeclarations(),
            );
        }
        let Some(kept) = tee.into_kept() else {
            return Descent::GaveUp;
        };
        let mut record = super::replay::record(kept, &mut tokens, &context, request.defines);
        record.set_directives(macro_directives(tokens.into_inner().into_directives()));
        Descent::Recorded(Box::new(record))
    }));
    IN_PARSER.with(|flag| flag.set(false));
    if limit.hit() {
        return Descent::GaveUp;
    }
    match result {
        Ok(Descent::Recorded(mut record)) => {
            record.files = std::mem::take(&mut *files.borrow_mut());
            Descent::Recorded(record)
        }
        Ok(other) => other,
        Err(_) => Descent::GaveUp,
    }
}

fn run_glsl_lang(request: &ParseRequest<'_>, fs: GlintFs, main_text: &str, cap: u64) -> Attempt {
    let include_texts: Rc<RefCell<Files>> = fs.files.clone();
    let mut processor = processor(fs);
    let file = open_main(&mut processor, request, main_text);
    let options = parse_options(request);
    let limit = super::expansion::limit_stream(cap);
    // glsl-lang-pp panics when asked for the location of an error after the last
    // file ended (an unterminated macro call at the end of the file); that is
    // reported as the end of file it is.
    IN_PARSER.with(|flag| flag.set(true));
    let context = parse_context(request, main_text);
    let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        glsl_lang::parse::ParseBuilder::<
            super::expansion::Capped<glsl_lang::lexer::full::fs::Lexer<'_, '_, GlintFs>>,
            ast::TranslationUnit,
        >::new(file)
        .opts(&options)
        .context(&context)
        .parse()
        .map(|(unit, _, tokens)| {
            (
                unit,
                macro_directives(tokens.into_inner().into_directives()),
            )
        })
        .map_err(Box::new)
    }));
    IN_PARSER.with(|flag| flag.set(false));
    if limit.hit() {
        return Attempt::Capped;
    }
    let Ok(result) = result else {
        return end_of_file_failure(main_text);
    };
    match result {
        Ok((unit, macros)) => Attempt::Parsed(Box::new(unit), macros, Vec::new()),
        Err(error) => {
            let file_id = error.current_file().map(|f| f.number()).unwrap_or(0);
            let text_of = |file: u32| -> String {
                if file == 0 {
                    main_text.to_owned()
                } else {
                    include_texts
                        .borrow()
                        .order
                        .get(file as usize - 1)
                        .map(|f| f.parse_text.clone())
                        .unwrap_or_default()
                }
            };
            let text = text_of(file_id);
            describe_failure(*error, file_id, &text)
        }
    }
}

/// What a panic of glsl-lang-pp means: the file ended inside a macro call.
fn end_of_file_failure(main_text: &str) -> Attempt {
    let end = previous_token_end(main_text, main_text.len());
    Attempt::Failed(Failure {
        kind: SyntaxErrorKind::UnexpectedEnd,
        span: Span::new(0, end, end),
        message: "unexpected end of file".into(),
        notes: vec!["the file ends inside a macro call or a construct".into()],
        blank: end..end,
    })
}

/// The parser's error in lang-util's form, as the lexer's own `resolve_err`
/// gives it, but with the expected-token list grouped by [`group_expected`]
/// instead of lang-util's conversion, which rebuilds its token tables and
/// hashes every token name on every error: that was 80% of the time of a
/// suite with many syntax errors. The inner lexer gets the same error under a
/// variant without a list (same position, same token), and the list is put
/// back grouped.
pub(super) fn resolve_error<I: glsl_lang::lexer::LangLexerIterator>(
    inner: &I,
    error: RawError<I::Error>,
) -> lang_util::error::ParseError<I::Error> {
    resolve_error_with(error, |raw| inner.resolve_err(raw))
}

type RawError<E> =
    lalrpop_util::ParseError<lang_util::position::LexerPosition, glsl_lang::lexer::Token, E>;

/// [`resolve_error`] with the lexer's own resolution given as `resolve`.
pub(super) fn resolve_error_with<E: lang_util::error::LexicalError>(
    error: RawError<E>,
    resolve: impl Fn(RawError<E>) -> lang_util::error::ParseError<E>,
) -> lang_util::error::ParseError<E> {
    use lalrpop_util::ParseError as Raw;
    match error {
        Raw::UnrecognizedToken { token, expected } => {
            resolve(Raw::ExtraToken { token }).map(|kind| match kind {
                ParseErrorKind::ExtraToken { token } => ParseErrorKind::UnrecognizedToken {
                    token,
                    expected: group_expected(&expected),
                },
                other => other,
            })
        }
        Raw::UnrecognizedEof { location, expected } => {
            resolve(Raw::InvalidToken { location }).map(|kind| match kind {
                ParseErrorKind::InvalidToken => ParseErrorKind::UnrecognizedEof {
                    expected: group_expected(&expected),
                },
                other => other,
            })
        }
        other => resolve(other),
    }
}

/// The token kinds of glsl-lang's lexer (`type name`, `identifier`...) and
/// their member tokens as bit sets, built once.
struct TokenKinds {
    /// Parser token name → bit.
    bit: rustc_hash::FxHashMap<&'static str, usize>,
    /// Each kind, its members, and the kinds whose members include all of its own.
    kinds: Vec<(&'static str, Vec<u64>)>,
    covered_by: Vec<Vec<usize>>,
}

fn token_kinds() -> &'static TokenKinds {
    static KINDS: std::sync::OnceLock<TokenKinds> = std::sync::OnceLock::new();
    KINDS.get_or_init(|| {
        let descriptors = <glsl_lang::lexer::Token as lang_util::token::Token>::all_tokens();
        let mut bit = rustc_hash::FxHashMap::default();
        for descriptor in descriptors {
            let next = bit.len();
            bit.entry(descriptor.parser_token).or_insert(next);
        }
        let words = bit.len().div_ceil(64);
        let mut kinds: Vec<(&'static str, Vec<u64>)> = Vec::new();
        for descriptor in descriptors {
            let member = bit[descriptor.parser_token];
            for kind in descriptor.kinds {
                let index = match kinds.iter().position(|(name, _)| name == kind) {
                    Some(index) => index,
                    None => {
                        kinds.push((kind, vec![0; words]));
                        kinds.len() - 1
                    }
                };
                kinds[index].1[member / 64] |= 1 << (member % 64);
            }
        }
        let subset = |a: &[u64], b: &[u64]| a.iter().zip(b).all(|(a, b)| a & !b == 0);
        let covered_by = kinds
            .iter()
            .map(|(name, members)| {
                kinds
                    .iter()
                    .enumerate()
                    .filter(|(_, (other, others))| other != name && subset(members, others))
                    .map(|(index, _)| index)
                    .collect()
            })
            .collect();
        TokenKinds {
            bit,
            kinds,
            covered_by,
        }
    })
}

/// The expected tokens grouped as lang-util groups them (exactly its result):
/// each kind all of whose tokens are expected stands for them, a kind whose
/// tokens another such kind includes is dropped, the tokens no kind covers
/// stay, and the list is sorted (names with spaces first, by name; then
/// longer names first).
fn group_expected(expected: &[String]) -> Vec<String> {
    let table = token_kinds();
    let words = table.bit.len().div_ceil(64);
    let mut expected_bits = vec![0u64; words];
    // Each expected name's bit, looked up once.
    let mut bits: Vec<Option<usize>> = Vec::with_capacity(expected.len());
    let mut leftovers: Vec<&str> = Vec::new();
    for name in expected {
        let bit = table.bit.get(name.as_str()).copied();
        match bit {
            Some(bit) => expected_bits[bit / 64] |= 1 << (bit % 64),
            None => leftovers.push(name),
        }
        bits.push(bit);
    }
    let subset = |a: &[u64], b: &[u64]| a.iter().zip(b).all(|(a, b)| a & !b == 0);
    let mut seen = vec![0u64; words];
    let mut chosen = vec![false; table.kinds.len()];
    for (index, (_, members)) in table.kinds.iter().enumerate() {
        if subset(members, &expected_bits) {
            for (seen, member) in seen.iter_mut().zip(members) {
                *seen |= member;
            }
            chosen[index] = true;
        }
    }
    let mut result: Vec<&str> = (0..table.kinds.len())
        .filter(|&index| chosen[index] && !table.covered_by[index].iter().any(|&o| chosen[o]))
        .map(|index| table.kinds[index].0)
        .collect();
    for (name, bit) in expected.iter().zip(&bits) {
        if let Some(bit) = *bit {
            if seen[bit / 64] & (1 << (bit % 64)) == 0 {
                leftovers.push(name);
            }
        }
    }
    // The tokens no kind covers, each once.
    leftovers.sort_unstable();
    leftovers.dedup();
    result.extend(leftovers);
    // Names with spaces first, by name; then longer names first, by name.
    let mut keyed: Vec<(bool, std::cmp::Reverse<usize>, &str)> = result
        .into_iter()
        .map(|name| {
            let spaced = name.contains(' ');
            (
                !spaced,
                std::cmp::Reverse(if spaced { 0 } else { name.len() }),
                name,
            )
        })
        .collect();
    keyed.sort_unstable();
    keyed
        .into_iter()
        .map(|(_, _, name)| name.to_owned())
        .collect()
}

/// `subroutine vec3 shadeModel(...);` declares `shadeModel` as a type that
/// `subroutine uniform shadeModel name;` then uses. glsl-lang promotes a function
/// prototype's name to a type name when its policy says so; the names come
/// from a scan of the text for subroutine prototypes.
#[derive(Debug, Default)]
struct SubroutineTypes {
    names: HashSet<String>,
}

impl SubroutineTypes {
    fn scan(text: &str) -> SubroutineTypes {
        let mut names = HashSet::new();
        let mut rest = text;
        while let Some(index) = rest.find("subroutine") {
            let after = &rest[index + "subroutine".len()..];
            let before_ok = index == 0
                || !rest.as_bytes()[index - 1].is_ascii_alphanumeric()
                    && rest.as_bytes()[index - 1] != b'_';
            rest = after;
            if !before_ok || !after.starts_with(|c: char| c.is_whitespace()) {
                continue;
            }
            // `subroutine TYPE NAME (`: the word before the first `(`, when no `;` comes first.
            let Some(paren) = after.find('(') else { break };
            let head = &after[..paren];
            if head.contains([';', '{', '}']) {
                continue;
            }
            let words: Vec<&str> = head.split_whitespace().collect();
            if words.len() >= 2 && !words.contains(&"uniform") {
                names.insert(words[words.len() - 1].to_owned());
            }
        }
        SubroutineTypes { names }
    }
}

impl glsl_lang::lexer::TypeTablePolicy for SubroutineTypes {
    fn promote_to_type_name(
        &self,
        name: &ast::Identifier,
        _: glsl_lang::lexer::IdentifierContext,
    ) -> bool {
        self.names.contains(name.0.as_str())
    }
}

thread_local! {
    /// Set while glsl-lang runs, so that the panic hook stays quiet about its panics.
    pub static IN_PARSER: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

pub(super) type LexError = glsl_lang::lexer::full::LexicalError<IncludeError>;

fn describe_failure(
    error: lang_util::error::ParseError<LexError>,
    file: u32,
    text: &str,
) -> Attempt {
    let range = error.pos();
    let start = (u32::from(range.start()) as usize).min(text.len());
    let end = (u32::from(range.end()) as usize).clamp(start, text.len());
    let span = Span::new(file, start, end);
    let statement = statement_region(text, start, end);
    let line = line_region(text, start);
    let failure = |kind, message: String, notes: Vec<String>, blank| {
        Attempt::Failed(Failure {
            kind,
            span,
            message,
            notes,
            blank,
        })
    };
    match error.into_inner() {
        ParseErrorKind::InvalidToken => failure(
            SyntaxErrorKind::Syntax,
            "invalid token".into(),
            vec![],
            statement,
        ),
        ParseErrorKind::UnrecognizedEof { expected } => Attempt::Failed(Failure {
            span: {
                let at = previous_token_end(text, start);
                Span::new(file, at, at)
            },
            ..match failure(
                SyntaxErrorKind::UnexpectedEnd,
                expected_message(&expected, None, text, start)
                    .unwrap_or_else(|| "unexpected end of file".into()),
                vec!["the file ends before the construct is complete".into()],
                start..start,
            ) {
                Attempt::Failed(f) => f,
                Attempt::Parsed(..) | Attempt::Capped => unreachable!("failure builds a failure"),
            }
        }),
        ParseErrorKind::UnrecognizedToken { token, expected } => {
            let found = token_text(&token.formatted);
            let cleaned = clean_expected(&expected);
            let wants_semicolon = cleaned.iter().any(|e| e == ";");
            let previous = previous_token_end(text, start);
            let on_new_line = text[previous..start].contains('\n');
            let closing = matches!(found.as_str(), ")" | "]");
            if closing && !cleaned.contains(&found) {
                // A closing bracket nothing opened: report it, drop its statement.
                return failure(
                    SyntaxErrorKind::Syntax,
                    format!("unexpected `{found}`: nothing to close"),
                    expected_note(&expected),
                    statement,
                );
            }
            // The previous token could end a statement: a name, a literal, `)`, `]`, `++`.
            // A directive's last word (`#version 130`, where recovery blanked
            // what followed it) ends no statement.
            let in_directive = text[..previous]
                .rsplit('\n')
                .next()
                .is_some_and(|line| line.trim_start().starts_with('#'));
            let ends_operand = previous > 0
                && !in_directive
                && matches!(text.as_bytes()[previous - 1], b'a'..=b'z' | b'A'..=b'Z' | b'0'..=b'9' | b'_' | b')' | b']' | b'.' | b'+' | b'-');
            let unfinished = statement.start.min(start) < start;
            if wants_semicolon
                && ends_operand
                && unfinished
                && (on_new_line || matches!(found.as_str(), "}"))
            {
                // A missing `;` is reported where it is missing: after the previous token.
                let message =
                    if cleaned.iter().any(|e| e == ",") && cleaned.iter().any(|e| e == "=") {
                        "expected `;` after the declaration".to_owned()
                    } else {
                        "expected `;`".to_owned()
                    };
                let mut notes = vec![format!("found `{found}` instead")];
                notes.extend(expected_note(&expected));
                return Attempt::Failed(Failure {
                    kind: SyntaxErrorKind::Syntax,
                    span: Span::new(file, previous, previous),
                    message,
                    notes,
                    // Drop the unfinished statement, keep the token that ended it.
                    blank: statement.start.min(start)..start,
                });
            }
            let message = expected_message(&expected, Some(&found), text, start)
                .unwrap_or_else(|| unexpected_message(&found, text, start));
            let blank = if found == "{" || found == "}" {
                start..end
            } else {
                statement
            };
            failure(
                SyntaxErrorKind::Syntax,
                message,
                expected_note(&expected),
                blank,
            )
        }
        ParseErrorKind::ExtraToken { token } => failure(
            SyntaxErrorKind::Syntax,
            format!("unexpected `{}`", token_text(&token.formatted)),
            vec![],
            start..end,
        ),
        ParseErrorKind::LexicalError { error } => match error {
            glsl_lang::lexer::full::LexicalError::Token { kind, .. } => {
                let found = text.get(start..end).unwrap_or("").to_owned();
                let message = match kind {
                    glsl_lang_pp::types::token::ErrorKind::InvalidToken
                        if is_reserved_word(&found) =>
                    {
                        format!("`{found}` is a reserved word")
                    }
                    _ if found.trim().is_empty() => "invalid character".to_owned(),
                    _ => format!("invalid token `{}`", found.escape_debug()),
                };
                // The whole statement goes, so that one stray character is one error.
                let blank = statement;
                failure(SyntaxErrorKind::Syntax, message, vec![], blank)
            }
            glsl_lang::lexer::full::LexicalError::Processor(processor_error) => {
                let message = preprocessor_message(&processor_error.to_string());
                if message.contains("could not find file") {
                    let name = message
                        .rsplit(' ')
                        .next()
                        .unwrap_or("")
                        .trim_matches(['<', '>', '"']);
                    return failure(
                        SyntaxErrorKind::IncludeNotFound,
                        format!("cannot find `{name}`"),
                        vec![],
                        line,
                    );
                }
                failure(SyntaxErrorKind::Preprocessor, message, vec![], line)
            }
            glsl_lang::lexer::full::LexicalError::Io(located) => {
                let kind = match located.inner() {
                    IncludeError::NotFound(_) | IncludeError::Read(..) => {
                        SyntaxErrorKind::IncludeNotFound
                    }
                    IncludeError::OutsideRoots(_) => SyntaxErrorKind::IncludeOutsideRoots,
                };
                let message = located.inner().to_string();
                failure(kind, message, vec![], line)
            }
        },
    }
}

/// glsl-lang describes tokens as "identifier `x`" or "`;`": keep the text.
fn token_text(formatted: &str) -> String {
    match (formatted.find('`'), formatted.rfind('`')) {
        (Some(first), Some(last)) if last > first => formatted[first + 1..last].to_owned(),
        _ => formatted.to_owned(),
    }
}

/// The end of the token before `offset`, skipping white space and `//` comments.
fn previous_token_end(text: &str, offset: usize) -> usize {
    let bytes = text.as_bytes();
    let mut at = offset.min(bytes.len());
    loop {
        while at > 0 && bytes[at - 1].is_ascii_whitespace() {
            at -= 1;
        }
        let line_start = text[..at].rfind('\n').map_or(0, |i| i + 1);
        match text[line_start..at].find("//") {
            Some(comment) if at > 0 => at = line_start + comment,
            _ => return at,
        }
    }
}

fn is_reserved_word(word: &str) -> bool {
    matches!(
        word,
        "common"
            | "partition"
            | "active"
            | "asm"
            | "class"
            | "union"
            | "enum"
            | "typedef"
            | "template"
            | "this"
            | "resource"
            | "goto"
            | "inline"
            | "noinline"
            | "public"
            | "static"
            | "extern"
            | "external"
            | "interface"
            | "long"
            | "short"
            | "half"
            | "fixed"
            | "unsigned"
            | "superp"
            | "input"
            | "output"
            | "filter"
            | "sizeof"
            | "cast"
            | "namespace"
            | "using"
    )
}

fn preprocessor_message(raw: &str) -> String {
    // glsl-lang-pp prefixes "0:LINE:COL: " and quotes the directive as "'#name' : ".
    let mut text = raw.trim();
    if let Some(index) = text.find(": ") {
        if text[..index]
            .chars()
            .all(|c| c.is_ascii_digit() || c == ':')
        {
            text = &text[index + 2..];
        }
    }
    let text = text.replace("' : ", "`: ").replacen('\'', "`", 1);
    let lowered = lowercase_first(text.trim().trim_end_matches('.'));
    if let Some(rest) = lowered.strip_prefix("error directive: ") {
        return format!("`#error`: {rest}");
    }
    lowered
}

fn lowercase_first(text: &str) -> String {
    let mut chars = text.chars();
    match chars.next() {
        Some(first) => first.to_lowercase().collect::<String>() + chars.as_str(),
        None => String::new(),
    }
}

/// The statement around an error: from after the previous `;`, `{` or `}` to the next `;`
/// (inclusive), stopping before a brace.
fn statement_region(text: &str, start: usize, end: usize) -> std::ops::Range<usize> {
    let bytes = text.as_bytes();
    let mut from = start;
    while from > 0 && !matches!(bytes[from - 1], b';' | b'{' | b'}') {
        from -= 1;
    }
    // Keep preprocessor lines and line starts: start the blank at the error's line
    // when the statement began on a directive line.
    let mut to = end.max(start);
    while to < bytes.len() && !matches!(bytes[to], b';' | b'{' | b'}') {
        to += 1;
    }
    if to < bytes.len() && bytes[to] == b';' {
        to += 1;
    }
    let line_start = text[..start].rfind('\n').map_or(0, |i| i + 1);
    let directive_between = from < line_start
        && text[from..line_start]
            .lines()
            .any(|l| l.trim_start().starts_with('#'));
    if directive_between {
        from = line_start;
    }
    if to <= start {
        to = (start + 1).min(bytes.len());
    }
    from..to
}

fn line_region(text: &str, offset: usize) -> std::ops::Range<usize> {
    let start = text[..offset.min(text.len())]
        .rfind('\n')
        .map_or(0, |i| i + 1);
    let mut end = offset.min(text.len());
    let bytes = text.as_bytes();
    while end < bytes.len() {
        if bytes[end] == b'\n' && (end == 0 || bytes[end - 1] != b'\\') {
            break;
        }
        end += 1;
    }
    start..end
}

fn brace_depth(text: &str, offset: usize) -> i32 {
    let mut depth = 0;
    let mut chars = text[..offset.min(text.len())].char_indices().peekable();
    let bytes = text.as_bytes();
    while let Some((index, ch)) = chars.next() {
        match ch {
            '/' if bytes.get(index + 1) == Some(&b'/') => {
                while let Some(&(_, c)) = chars.peek() {
                    if c == '\n' {
                        break;
                    }
                    chars.next();
                }
            }
            '/' if bytes.get(index + 1) == Some(&b'*') => {
                chars.next();
                let mut previous = ' ';
                for (_, c) in chars.by_ref() {
                    if previous == '*' && c == '/' {
                        break;
                    }
                    previous = c;
                }
            }
            '{' => depth += 1,
            '}' => depth -= 1,
            _ => {}
        }
    }
    depth
}

fn clean_expected(expected: &[String]) -> Vec<String> {
    let mut out: Vec<String> = expected
        .iter()
        .map(|e| e.trim_matches('"').to_owned())
        .collect();
    out.sort();
    out.dedup();
    out
}

/// A short message when what the parser expected is clear.
fn expected_message(
    expected: &[String],
    found: Option<&str>,
    text: &str,
    offset: usize,
) -> Option<String> {
    let expected = clean_expected(expected);
    let has = |token: &str| expected.iter().any(|e| e == token);
    let found_text = found.map(|f| format!(" before `{f}`")).unwrap_or_default();
    // At the end of the file a `;` is always welcome inside a block (an empty
    // statement); where a `}` could stand, the block is what is unfinished.
    if found.is_none() && has("}") {
        return Some("expected `}` before the end of the file".into());
    }
    if found.is_none() && has(")") {
        return Some("expected `)` before the end of the file".into());
    }
    if has(";") && has(",") && has("=") {
        return Some("expected `;` after the declaration".into());
    }
    if has(";") && (expected.len() <= 12 || found.is_none()) {
        return Some(format!("expected `;`{found_text}"));
    }
    if expected.len() == 1 {
        return Some(format!("expected `{}`{found_text}", expected[0]));
    }
    if has(")") && expected.len() <= 4 {
        return Some(format!("expected `)`{found_text}"));
    }
    // The file ends where an operand must come (after an operator, `(` or `=`).
    if found.is_none() && has("identifier") && has("literal") {
        return Some("expected an expression before the end of the file".into());
    }
    if found.is_none() && brace_depth(text, offset) > 0 {
        return Some("expected `}` before the end of the file".into());
    }
    None
}

fn unexpected_message(found: &str, text: &str, offset: usize) -> String {
    if brace_depth(text, offset) <= 0 && !matches!(found, "{" | "}") {
        format!("unexpected `{found}` at file scope")
    } else {
        format!("unexpected `{found}`")
    }
}

fn expected_note(expected: &[String]) -> Vec<String> {
    let expected = clean_expected(expected);
    if expected.is_empty() || expected.len() > 6 {
        return vec![];
    }
    let list: Vec<String> = expected.iter().map(|e| format!("`{e}`")).collect();
    vec![format!("expected one of {}", list.join(", "))]
}

/// One token as the parser receives it, for `glint debug tokens`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct DebugToken {
    pub span: Span,
    pub kind: String,
}

/// The token stream glsl-lang's lexer hands the parser (after preprocessing and
/// renaming), or the first lexical error.
pub fn tokens(request: &ParseRequest<'_>) -> (Vec<DebugToken>, Option<String>) {
    use glsl_lang::lexer::LangLexer;

    let renames = Rc::new(RefCell::new(Renames::default()));
    let mut main_text = prepare_text(&request.main);
    mask_words(
        &mut main_text,
        &request.masked_words,
        &mut renames.borrow_mut(),
    );
    let mut roots = vec![request.main_directory.clone()];
    roots.extend(request.include_roots.iter().cloned());
    let fs = GlintFs {
        overrides: HashMap::new(),
        roots: roots.clone(),
        allow_outside: request.allow_include_outside_roots,
        masked_words: request.masked_words.iter().map(|w| w.to_string()).collect(),
        files: Rc::new(RefCell::new(Files::default())),
        renames: renames.clone(),
    };
    let mut processor = processor(fs);
    let file = processor
        .open_source(&main_text, &request.main_directory)
        .with_state(processor_state(request))
        .with_registry(request.registry);
    let options = parse_options(request);
    let lexer = glsl_lang::lexer::full::fs::Lexer::new(file, &options);
    let mut out = Vec::new();
    IN_PARSER.with(|flag| flag.set(true));
    let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        for item in lexer.run(glsl_lang::parse::ParseContext::default()) {
            match item {
                Ok((start, token, end)) => out.push(DebugToken {
                    span: Span::new(
                        start.source_id.number(),
                        u32::from(start.offset) as usize,
                        u32::from(end.offset) as usize,
                    ),
                    kind: format!("{token:?}"),
                }),
                Err(error) => return Some(error.to_string()),
            }
        }
        None
    }));
    IN_PARSER.with(|flag| flag.set(false));
    let error = result.unwrap_or_else(|_| Some("the lexer stopped at the end of the file".into()));
    (out, error)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// lang-util's own grouping of an expected-token list, through its conversion.
    fn lang_util_grouping(expected: &[String]) -> Vec<String> {
        let raw: lalrpop_util::ParseError<
            lang_util::position::LexerPosition,
            glsl_lang::lexer::Token,
            LexError,
        > = lalrpop_util::ParseError::UnrecognizedEof {
            location: Default::default(),
            expected: expected.to_vec(),
        };
        match ParseErrorKind::from(raw) {
            ParseErrorKind::UnrecognizedEof { expected } => expected,
            other => panic!("unexpected conversion {other:?}"),
        }
    }

    #[test]
    fn grouping_the_expected_tokens_matches_lang_util() {
        let names: Vec<String> = <glsl_lang::lexer::Token as lang_util::token::Token>::all_tokens()
            .iter()
            .map(|d| d.parser_token.to_owned())
            .collect();
        let mut lists: Vec<Vec<String>> = vec![Vec::new(), names.clone()];
        // Every kind whole, every kind but one member, and pseudo-random subsets.
        let kinds = token_kinds();
        for (_, members) in &kinds.kinds {
            let whole: Vec<String> = names
                .iter()
                .filter(|n| {
                    let bit = kinds.bit[n.as_str()];
                    members[bit / 64] & (1 << (bit % 64)) != 0
                })
                .cloned()
                .collect();
            lists.push(whole.clone());
            lists.push(whole[1..].to_vec());
        }
        let mut state: u64 = 0x9e37_79b9_7f4a_7c15;
        for round in 0..60 {
            let keep = [2, 4, 8, 16][round % 4];
            let list = names
                .iter()
                .filter(|_| {
                    state = state
                        .wrapping_mul(6364136223846793005)
                        .wrapping_add(1442695040888963407);
                    !(state >> 33).is_multiple_of(keep)
                })
                .cloned()
                .chain(["\"not a token\"".to_owned()])
                .collect();
            lists.push(list);
        }
        for list in lists {
            assert_eq!(
                group_expected(&list),
                lang_util_grouping(&list),
                "for {list:?}"
            );
        }
    }
}
