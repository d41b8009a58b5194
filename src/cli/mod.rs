//! The command line: `check` (the default), `explain`, `rules`, `debug`, `config`.
//! Reads files and the config, runs the engine in parallel, prints, and sets the
//! exit code: 0 clean, 1 findings at the failing level, 2 usage, config or I/O error.

mod cache;
pub mod config;
pub mod cost;
mod files;
mod init;
mod oracle;
pub(crate) mod programs;
pub mod progress;
pub mod reference;
pub mod stress;
mod watch;

use std::io::{IsTerminal, Read, Write};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use clap::{Args, Parser, Subcommand, ValueEnum};
use codespan_reporting::term::termcolor::{ColorChoice, StandardStream};
use rayon::prelude::*;

use crate::lint::registry::{find, RULES};
use crate::lint::{check_source, FileReport, Input, Settings, Severity};
use crate::report;
use crate::syntax::Stage;

#[derive(Parser, Debug)]
#[command(
    name = "glint",
    version,
    about = "A GLSL linter and validator",
    args_conflicts_with_subcommands = true
)]
pub struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
    #[command(flatten)]
    check: CheckArgs,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Check shaders (the default command).
    Check(CheckArgs),
    /// The lowest `#version` that accepts each shader, and the `#extension` lines it needs.
    Version {
        /// Files and folders.
        paths: Vec<PathBuf>,
        /// `text` or `json` (`markdown` prints the text).
        #[arg(long, value_enum, default_value = "text")]
        format: ListFormat,
        /// The stage of every input.
        #[arg(long)]
        stage: Option<String>,
        #[command(flatten)]
        common: CommonArgs,
    },
    /// Check a program: the given shaders linked together.
    Link {
        /// The program's shaders (several per stage allowed).
        paths: Vec<PathBuf>,
        /// `text` or `json` (`markdown` prints the text).
        #[arg(long, value_enum, default_value = "text")]
        format: ListFormat,
        /// As for `check`: do not read or write the result cache. Linking
        /// reads no cache today, so scripts may pass it to every command.
        #[arg(long)]
        no_cache: bool,
        /// Exit 0 even when the program has errors.
        #[arg(long)]
        exit_zero: bool,
        #[command(flatten)]
        cross_check: oracle::CrossCheckArgs,
        #[command(flatten)]
        common: CommonArgs,
    },
    /// Only the shaders (and configured programs) on which glint and other
    /// compilers disagree, grouped by kind (`--cross-check`, default glslang).
    Disagreements {
        /// Files and folders.
        paths: Vec<PathBuf>,
        /// `text` or `json` (`markdown` prints the text).
        #[arg(long, value_enum, default_value = "text")]
        format: ListFormat,
        #[command(flatten)]
        cross_check: oracle::CrossCheckArgs,
        #[command(flatten)]
        common: CommonArgs,
    },
    /// Rewrite GLSL 1.10/1.20 programs for a core version (a diff unless --write).
    Migrate(MigrateArgs),
    /// Apply the fixes of the diagnostics (safe ones; unsafe too with `--unsafe`).
    Fix(FixArgs),
    /// Show a rule's documentation.
    Explain {
        /// A code (`GL0001`) or a name (`syntax-error`).
        rule: String,
    },
    /// List every rule.
    Rules {
        /// `text`, `json`, or `markdown` (the page docs/rules.md is).
        #[arg(long, value_enum, default_value = "text")]
        format: ListFormat,
    },
    /// The branch cost model: best, worst and divergent path per shader.
    Cost(cost::CostArgs),
    /// Run `main` in f64, f32 and f16 on sampled inputs: bits of error per output.
    Stress(stress::StressArgs),
    /// Debug views of glint's layers.
    Debug {
        #[command(subcommand)]
        view: DebugView,
    },
    /// Translate a GLSL 4.40-4.60 core shader to WGSL or SPIR-V (through naga).
    Translate {
        /// The shader.
        file: PathBuf,
        /// `wgsl` or `spirv`.
        #[arg(long)]
        to: String,
        /// Write here instead of stdout.
        #[arg(short, long)]
        output: Option<PathBuf>,
        #[command(flatten)]
        common: CommonArgs,
    },
    /// The GL driver child of `--cross-check gl` (internal).
    #[command(name = "__gl-oracle", hide = true)]
    GlOracle { request: PathBuf },
    /// Run the language server on stdin and stdout (`docs/lsp.md`).
    Lsp,
    /// The result cache: where it is and what it holds (`info`), or remove it (`clean`).
    Cache {
        #[command(subcommand)]
        action: cache::CacheAction,
    },
    /// Write a commented `glint.toml` for the shaders of a folder.
    Init(init::InitArgs),
    /// Show the resolved configuration.
    Config {
        /// Print the settings (the default and only action; kept for scripts).
        #[arg(long)]
        show: bool,
        #[command(flatten)]
        common: CommonArgs,
    },
}

#[derive(Args, Debug, Clone)]
pub struct MigrateArgs {
    /// Files and folders; files with the same folder and base name form a program.
    paths: Vec<PathBuf>,
    /// The target version.
    #[arg(long, default_value_t = 400)]
    to: u16,
    /// The target profile: `core` or `compatibility`.
    #[arg(long, default_value = "core")]
    profile: String,
    /// Write the migrated files (atomically); without it, print a diff.
    #[arg(long)]
    write: bool,
    /// Print a diff and write nothing (the default).
    #[arg(long, conflicts_with = "write")]
    diff: bool,
    /// With `--write`: also write read-only files, and files with hard links (in place).
    #[arg(long, requires = "write")]
    force: bool,
    /// Prefix of the names migration declares.
    #[arg(long, default_value = "glint_")]
    prefix: String,
    /// EXT_geometry_shader4 shaders: the input primitive (default: from the input array sizes).
    #[arg(long, value_name = "PRIMITIVE")]
    geometry_input: Option<String>,
    /// EXT_geometry_shader4 shaders: the output primitive (points, line_strip, triangle_strip).
    #[arg(long, value_name = "PRIMITIVE")]
    geometry_output: Option<String>,
    /// EXT_geometry_shader4 shaders: max_vertices (default: a static count of EmitVertex()).
    #[arg(long, value_name = "N")]
    max_vertices: Option<u32>,
    /// Clamp the new colour outputs to [0, 1] in the shader, as fixed-function
    /// vertex colour clamping (GL_CLAMP_VERTEX_COLOR) did.
    #[arg(long)]
    clamp_colors: bool,
    /// Colour builtins the application shaded with glShadeModel(GL_FLAT)
    /// (`gl_FrontColor`...): their new outputs and inputs are declared `flat`.
    #[arg(long, value_name = "NAME", value_delimiter = ',')]
    flat: Vec<String>,
    /// `text` (diffs and the host report) or `json`.
    #[arg(long, value_enum, default_value = "text")]
    format: ListFormat,
    /// Link each migrated program in these tools too (`glslang`, `gl`); a
    /// program they reject is not written.
    #[command(flatten)]
    cross_check: oracle::CrossCheckArgs,
    #[command(flatten)]
    common: CommonArgs,
}

#[derive(Args, Debug, Clone, Default)]
pub struct FixArgs {
    /// Files and folders to fix.
    paths: Vec<PathBuf>,
    /// Also apply fixes that may change the shader's meaning.
    #[arg(long = "unsafe")]
    include_unsafe: bool,
    /// Print a unified diff of the fixes and write nothing (exit 1 when there are any).
    #[arg(long)]
    diff: bool,
    /// Also write read-only files, and files with hard links (in place).
    #[arg(long)]
    force: bool,
    /// The stage of every input.
    #[arg(long)]
    stage: Option<String>,
    #[command(flatten)]
    common: CommonArgs,
}

#[derive(Subcommand, Debug)]
enum DebugView {
    /// The directive scan and the parser's tokens.
    Tokens {
        /// The shader.
        file: PathBuf,
    },
    /// The syntax tree.
    Ast {
        /// The shader.
        file: PathBuf,
    },
    /// Preprocess and parse only, with recovery: how many declarations and syntax errors.
    Parse {
        /// The shader.
        file: PathBuf,
    },
    /// Resolved declarations and the uses left to the builtin tables.
    Symbols {
        /// The shader.
        file: PathBuf,
    },
    /// The uniformity analysis per statement, with the cause of each non-uniform verdict.
    Uniformity {
        /// The shader.
        file: PathBuf,
        /// Print the cause graph in Graphviz `dot` syntax instead.
        #[arg(long)]
        dot: bool,
    },
    /// The value ranges of the operands of every operation the numeric rules judge.
    Ranges {
        /// The shader.
        file: PathBuf,
    },
}

#[derive(Clone, Copy, Debug, ValueEnum, PartialEq, Eq)]
enum ListFormat {
    Text,
    Json,
    Markdown,
}

#[derive(Clone, Copy, Debug, ValueEnum, PartialEq, Eq)]
pub enum Format {
    Human,
    Short,
    Json,
    Sarif,
    Github,
}

#[derive(Clone, Copy, Debug, ValueEnum, PartialEq, Eq)]
enum Color {
    Auto,
    Always,
    Never,
}

#[derive(Clone, Copy, Debug, ValueEnum, PartialEq, Eq)]
enum FailOn {
    Error,
    Warning,
    Info,
    Hint,
}

/// Options that shape the settings, shared by `check` and `config`.
#[derive(Args, Debug, Clone, Default)]
pub struct CommonArgs {
    /// The config file (default: `glint.toml` found from the working directory up).
    #[arg(long)]
    config: Option<PathBuf>,
    /// Ignore any `glint.toml`.
    #[arg(long)]
    no_config: bool,
    /// The version of shaders without `#version`: `110` (default), `100es`, `330core`...
    #[arg(long, value_name = "VERSION")]
    default_version: Option<String>,
    /// What the shaders are compiled for: `opengl` (default) or `vulkan`
    /// (GL_KHR_vulkan_glsl: `set`, `push_constant`, `constant_id`...).
    #[arg(long, value_name = "ENV")]
    target_env: Option<String>,
    /// An include root.
    #[arg(short = 'I', value_name = "DIR")]
    include: Vec<PathBuf>,
    /// A macro, `NAME` or `NAME=VALUE`.
    #[arg(short = 'D', value_name = "NAME[=VALUE]")]
    define: Vec<String>,
    /// Run only these rules (codes, prefixes, names or categories, comma-separated).
    #[arg(long, value_delimiter = ',')]
    select: Option<Vec<String>>,
    /// Run these rules as well.
    #[arg(long, value_delimiter = ',')]
    extend_select: Vec<String>,
    /// Do not run these rules.
    #[arg(long, value_delimiter = ',')]
    ignore: Vec<String>,
}

#[derive(Args, Debug, Clone, Default)]
pub struct CheckArgs {
    /// Files and folders to check; `-` reads stdin (needs `--stage`). With
    /// `--stage`, no path and a piped stdin, stdin is read.
    paths: Vec<PathBuf>,
    /// The output format (default: human; `README.md`, Formats).
    #[arg(long, value_enum)]
    format: Option<Format>,
    /// Colour the human output (default: auto, on a terminal).
    #[arg(long, value_enum)]
    color: Option<Color>,
    /// The stage of every input (beats the config, `#pragma shader_stage` and the extension).
    #[arg(long)]
    stage: Option<String>,
    /// Exit 1 when a diagnostic reaches this level (default: error).
    #[arg(long, value_enum)]
    fail_on: Option<FailOn>,
    /// Exit 0 even when diagnostics reach the failing level.
    #[arg(long)]
    exit_zero: bool,
    /// Worker threads (default: every core).
    #[arg(long)]
    jobs: Option<usize>,
    /// Also report each shader's minimum `#version` and needless `#extension`
    /// lines (re-checks the shader at every version of its family).
    #[arg(long)]
    min_version: bool,
    /// Check exactly the programs of a scene, in every permutation: those of
    /// `[scene]` in `glint.toml`, or of the manifest FILE.
    #[arg(long, value_name = "FILE", num_args = 0..=1)]
    scene: Option<Option<PathBuf>>,
    /// Do not read or write the result cache (`.glint-cache/`).
    #[arg(long)]
    no_cache: bool,
    /// Check, then check again whenever a shader, a file it includes or the
    /// config changes, printing only the diagnostics that appeared (`+`) or
    /// went away (`-`); runs until interrupted.
    #[arg(long)]
    watch: bool,
    #[command(flatten)]
    cross_check: oracle::CrossCheckArgs,
    #[command(flatten)]
    common: CommonArgs,
}

/// A tool error: printed, exit 2.
#[derive(Debug, thiserror::Error)]
pub enum ToolError {
    #[error("{0}")]
    Usage(String),
    #[error(transparent)]
    Config(#[from] config::ConfigError),
    #[error("{0}")]
    Io(String),
}

pub fn main() -> ExitCode {
    // Panics inside a file's check are caught and reported as `internal-error`.
    std::panic::set_hook(Box::new(|info| {
        if crate::syntax::parse::IN_PARSER.with(|flag| flag.get()) {
            return;
        }
        let location = info
            .location()
            .map(|l| format!(" at {}:{}", l.file(), l.line()))
            .unwrap_or_default();
        eprintln!("glint: internal error{location} (please report it)");
    }));
    let cli = Cli::parse();
    match run(cli) {
        Ok(code) => code,
        Err(error) => {
            report_tool_error(&error);
            ExitCode::from(2)
        }
    }
}

fn report_tool_error(error: &ToolError) {
    let mut stderr = std::io::stderr();
    if let ToolError::Config(config_error) = error {
        if let Some(span) = &config_error.span {
            use codespan_reporting::diagnostic::{Diagnostic, Label};
            let mut files = codespan_reporting::files::SimpleFiles::new();
            let id = files.add(
                config_error.path.display().to_string(),
                config_error.text.clone(),
            );
            let diagnostic = Diagnostic::error()
                .with_message(format!("invalid config: {}", config_error.message))
                .with_labels(vec![Label::primary(id, span.clone())]);
            let mut writer = StandardStream::stderr(ColorChoice::Never);
            let _ = codespan_reporting::term::emit(
                &mut writer,
                &Default::default(),
                &files,
                &diagnostic,
            );
            return;
        }
        let _ = writeln!(
            stderr,
            "error: invalid config {}: {}",
            config_error.path.display(),
            config_error.message
        );
        return;
    }
    let _ = writeln!(stderr, "error: {error}");
}

fn run(cli: Cli) -> Result<ExitCode, ToolError> {
    match cli.command {
        None => check(cli.check),
        Some(Command::Check(args)) => check(args),
        Some(Command::Fix(args)) => fix_command(args),
        Some(Command::Migrate(args)) => migrate_command(args),
        Some(Command::Link {
            paths,
            format,
            no_cache: _,
            exit_zero,
            cross_check,
            common,
        }) => link_command(&paths, format, &cross_check, &common).map(|code| {
            if exit_zero {
                ExitCode::SUCCESS
            } else {
                code
            }
        }),
        Some(Command::Disagreements {
            paths,
            format,
            cross_check,
            common,
        }) => oracle::disagreements_command(&paths, format, &cross_check, &common),
        Some(Command::Version {
            paths,
            format,
            stage,
            common,
        }) => version_command(&paths, format, stage.as_ref(), &common),
        Some(Command::Explain { rule }) => explain(&rule),
        Some(Command::Rules { format }) => {
            list_rules(format);
            Ok(ExitCode::SUCCESS)
        }
        Some(Command::Debug { view }) => debug(view),
        Some(Command::Translate {
            file,
            to,
            output,
            common,
        }) => oracle::translate_command(&file, &to, output.as_deref(), &common),
        Some(Command::GlOracle { request }) => {
            Ok(ExitCode::from(crate::oracle::gl::child_main(&request) as u8))
        }
        Some(Command::Cost(args)) => cost::run(args),
        Some(Command::Init(args)) => init::run(args),
        Some(Command::Cache { action }) => cache::run(action),
        Some(Command::Stress(args)) => stress::run(args),
        Some(Command::Lsp) => match crate::lsp::run_stdio() {
            Ok(()) => Ok(ExitCode::SUCCESS),
            Err(error) => Err(ToolError::Io(format!(
                "the language server stopped: {error}"
            ))),
        },
        Some(Command::Config { show: _, common }) => {
            let settings = settings(&common)?;
            print!("{}", show_settings(&settings.0, settings.1.as_deref()));
            Ok(ExitCode::SUCCESS)
        }
    }
}

/// The settings from the config file (if any) and the command line, and the config's path.
pub fn settings(common: &CommonArgs) -> Result<(Settings, Option<PathBuf>), ToolError> {
    let mut settings = Settings::default();
    let config_path = if common.no_config {
        None
    } else if let Some(path) = &common.config {
        if !path.is_file() {
            return Err(ToolError::Io(format!(
                "cannot read the config `{}`",
                path.display()
            )));
        }
        Some(path.clone())
    } else {
        std::env::current_dir()
            .ok()
            .and_then(|dir| config::find(&dir))
    };
    if let Some(path) = &config_path {
        let (file, text) = config::load(path)?;
        config::apply(&file, &text, path, &mut settings)?;
    }
    if let Some(version) = &common.default_version {
        settings.default_version = config::parse_default_version(version).ok_or_else(|| {
            ToolError::Usage(format!(
                "`{version}` is not a GLSL version (try 110, 100es, 330core)"
            ))
        })?;
        settings.default_version_configured = false;
    }
    if let Some(env) = &common.target_env {
        settings.vulkan = config::parse_target_env(env).ok_or_else(|| {
            ToolError::Usage(format!(
                "`{env}` is not a target environment (opengl or vulkan)"
            ))
        })?;
    }
    settings
        .include_roots
        .extend(common.include.iter().cloned());
    for define in &common.define {
        let (name, value) = match define.split_once('=') {
            Some((name, value)) => (name.to_owned(), Some(value.to_owned())),
            None => (define.clone(), None),
        };
        if name.is_empty() || !name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_') {
            return Err(ToolError::Usage(format!(
                "`-D {define}`: `{name}` is not a macro name"
            )));
        }
        settings.defines.push((name, value));
    }
    if let Some(select) = &common.select {
        settings.selection.select = Some(select.clone());
    }
    settings
        .selection
        .extend_select
        .extend(common.extend_select.iter().cloned());
    settings
        .selection
        .ignore
        .extend(common.ignore.iter().cloned());
    for selector in settings
        .selection
        .select
        .iter()
        .flatten()
        .chain(&settings.selection.extend_select)
        .chain(&settings.selection.ignore)
    {
        if !RULES
            .iter()
            .any(|r| crate::lint::settings::selector_matches(selector, r))
        {
            return Err(ToolError::Usage(format!(
                "`{selector}` selects no rule (see `glint rules`)"
            )));
        }
    }
    Ok((settings, config_path))
}

/// A TOML string, quoted and escaped.
fn toml_string(text: &str) -> String {
    toml::Value::String(text.to_owned()).to_string()
}

fn toml_list<S: AsRef<str>>(items: &[S]) -> String {
    let items: Vec<String> = items.iter().map(|i| toml_string(i.as_ref())).collect();
    format!("[{}]", items.join(", "))
}

fn toml_selection(out: &mut String, selection: &crate::lint::settings::Selection) {
    match &selection.select {
        Some(select) => out.push_str(&format!(
            "select = {}
",
            toml_list(select)
        )),
        None => out.push_str(
            "# select: not set, every rule enabled by default runs
",
        ),
    }
    out.push_str(&format!(
        "extend-select = {}
",
        toml_list(&selection.extend_select)
    ));
    out.push_str(&format!(
        "ignore = {}
",
        toml_list(&selection.ignore)
    ));
}

/// The resolved settings as a `glint.toml` would write them, then every rule's state.
fn show_settings(settings: &Settings, config: Option<&Path>) -> String {
    let mut out = String::new();
    out.push_str(&format!(
        "# config: {}\n",
        config.map_or("(none)".to_owned(), |p| p.display().to_string())
    ));
    let (number, profile) = settings.default_version;
    out.push_str(&format!(
        "default-version = \"{number} {}\"\n",
        profile.name()
    ));
    out.push_str(&format!(
        "target-env = \"{}\"\n",
        if settings.vulkan { "vulkan" } else { "opengl" }
    ));
    toml_selection(&mut out, &settings.selection);
    let roots: Vec<String> = settings
        .include_roots
        .iter()
        .map(|p| p.display().to_string())
        .collect();
    out.push_str(&format!("include = {}\n", toml_list(&roots)));
    let exclude: Vec<&str> = settings.exclude.iter().map(|g| g.glob().glob()).collect();
    out.push_str(&format!("exclude = {}\n", toml_list(&exclude)));
    out.push_str(&format!(
        "allow-include-outside-roots = {}\n",
        settings.allow_include_outside_roots
    ));
    out.push_str(&format!(
        "arb-compatibility = {}\nmin-version = {}\ncost-profile = {}\ncost-threshold = {}\n",
        settings.arb_compatibility,
        settings.min_version,
        toml_string(&settings.cost_profile),
        settings.cost_threshold
    ));
    let severity_table = |severity: &std::collections::HashMap<String, Severity>| {
        let mut entries: Vec<String> = severity
            .iter()
            .map(|(key, value)| format!("{} = {}", toml_string(key), toml_string(value.name())))
            .collect();
        entries.sort();
        entries
    };
    out.push_str("\n[severity]\n");
    for entry in severity_table(&settings.selection.severity) {
        out.push_str(&format!("{entry}\n"));
    }
    out.push_str("\n[defines]\n");
    for (name, value) in &settings.defines {
        out.push_str(&format!(
            "{name} = {}\n",
            toml_string(value.as_deref().unwrap_or(""))
        ));
    }
    out.push_str("\n[stages]\n");
    for (pattern, stage) in &settings.stage_patterns {
        out.push_str(&format!(
            "{} = {}\n",
            toml_string(pattern.glob().glob()),
            toml_string(stage.name())
        ));
    }
    for combined in &settings.combined {
        out.push_str(&format!(
            "\n[[combined]]\nfiles = {}\n",
            toml_string(combined.pattern.glob().glob())
        ));
        let stages: Vec<String> = combined
            .stages
            .iter()
            .map(|(stage, name)| format!("{} = {}", stage.name(), toml_string(name)))
            .collect();
        out.push_str(&format!("stages = {{ {} }}\n", stages.join(", ")));
    }
    for item in &settings.overrides {
        out.push_str(&format!(
            "\n[[overrides]]\nfiles = {}\n",
            toml_string(item.pattern.glob().glob())
        ));
        toml_selection(&mut out, &item.selection);
        let entries = severity_table(&item.selection.severity);
        if !entries.is_empty() {
            out.push_str(&format!("severity = {{ {} }}\n", entries.join(", ")));
        }
    }
    out.push_str("\n# rules: code, name, severity, whether it runs\n");
    for rule in RULES {
        let selection = &settings.selection;
        out.push_str(&format!(
            "# {} {:<28} {:<8} {}\n",
            rule.code,
            rule.name,
            selection.severity(rule).name(),
            if selection.enabled(rule) { "on" } else { "off" }
        ));
    }
    out
}

/// The pool for `jobs` threads (`None`: every core), built once per process:
/// its threads have the checking stack (`guard::FILE_STACK_BYTES`), room for
/// the deepest tree `lint::limits` lets through.
fn pool(jobs: Option<usize>) -> std::sync::Arc<rayon::ThreadPool> {
    static POOLS: std::sync::Mutex<Vec<(usize, std::sync::Arc<rayon::ThreadPool>)>> =
        std::sync::Mutex::new(Vec::new());
    let threads = jobs.unwrap_or(0);
    let mut pools = POOLS
        .lock()
        .unwrap_or_else(|poisoned| poisoned.into_inner());
    if let Some((_, pool)) = pools.iter().find(|(count, _)| *count == threads) {
        return pool.clone();
    }
    let pool = std::sync::Arc::new(
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .stack_size(crate::lint::guard::FILE_STACK_BYTES)
            .thread_name(|index| format!("glint-worker-{index}"))
            .build()
            .expect("a thread pool"),
    );
    pools.push((threads, pool.clone()));
    pool
}

/// Runs `job` over `items` on the pool whose threads have room for deeply nested shaders.
pub fn run_parallel<T: Sync, R: Send>(
    items: &[T],
    jobs: Option<usize>,
    job: impl Fn(&T) -> R + Sync + Send,
) -> Vec<R> {
    pool(jobs).install(|| items.par_iter().map(job).collect())
}

/// [`run_parallel`], the heaviest items first: each worker takes the heaviest
/// item not yet started, so that a big file late in path order does not run
/// alone at the end of the run. Results come back in the order of `items`.
pub fn run_parallel_heaviest_first<T: Sync, R: Send>(
    items: &[T],
    jobs: Option<usize>,
    weight: impl Fn(&T) -> usize,
    job: impl Fn(&T) -> R + Sync + Send,
) -> Vec<R> {
    let mut order: Vec<usize> = (0..items.len()).collect();
    order.sort_by_key(|&index| std::cmp::Reverse(weight(&items[index])));
    let next = std::sync::atomic::AtomicUsize::new(0);
    let slots: Vec<std::sync::Mutex<Option<R>>> =
        items.iter().map(|_| std::sync::Mutex::new(None)).collect();
    pool(jobs).broadcast(|_| loop {
        let taken = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        let Some(&index) = order.get(taken) else {
            break;
        };
        let result = job(&items[index]);
        *slots[index]
            .lock()
            .unwrap_or_else(|poisoned| poisoned.into_inner()) = Some(result);
    });
    slots
        .into_iter()
        .map(|slot| {
            slot.into_inner()
                .unwrap_or_else(|poisoned| poisoned.into_inner())
                .expect("every item was taken by a worker")
        })
        .collect()
}

fn parse_stage(word: Option<&String>) -> Result<Option<Stage>, ToolError> {
    match word {
        Some(word) => Ok(Some(Stage::parse(word).ok_or_else(|| {
            ToolError::Usage(format!("`{word}` is not a stage (vertex, tess-control, tess-evaluation, geometry, fragment, compute)"))
        })?)),
        None => Ok(None),
    }
}

/// One shader file, read, with the folder its `#include`s start from.
pub(crate) fn read_input(file: &Path, stage: Option<Stage>) -> Result<Input, ToolError> {
    let bytes = std::fs::read(file)
        .map_err(|e| ToolError::Io(format!("cannot read `{}`: {e}", file.display())))?;
    let directory = file
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."))
        .to_path_buf();
    Ok(Input {
        path: file.to_path_buf(),
        bytes,
        stage,
        directory,
    })
}

/// The inputs a folder walk found, without those `exclude` names and those
/// another input `#include`s (a library file is checked through its
/// includers, not alone); files named on the command line are all kept.
fn only_checked_alone(inputs: Vec<Input>, paths: &[PathBuf], settings: &Settings) -> Vec<Input> {
    let named: std::collections::HashSet<PathBuf> = paths
        .iter()
        .filter(|p| p.is_file())
        .map(|p| programs::normal(p))
        .collect();
    let mut included = std::collections::HashSet::new();
    for input in &inputs {
        let text = String::from_utf8_lossy(&input.bytes);
        // The scan finds an `#include` only where the word is written whole;
        // this runs on one thread before the checks start.
        if !text.contains("include") {
            continue;
        }
        for include in crate::syntax::directives::scan(0, &text).includes {
            let Some(name) = include.path else { continue };
            included.insert(programs::normal(&input.directory.join(&name.text)));
            for root in &settings.include_roots {
                included.insert(programs::normal(&root.join(&name.text)));
            }
        }
    }
    inputs
        .into_iter()
        .filter(|input| {
            let path = programs::normal(&input.path);
            named.contains(&path)
                || !(included.contains(&path) || settings.exclude.iter().any(|g| g.is_match(&path)))
        })
        .collect()
}

/// The shaders under `paths` (`.` when empty), read; `-` is stdin when `stdin_ok`.
fn collect_inputs(
    paths: &[PathBuf],
    stage: Option<Stage>,
    stdin_ok: bool,
) -> Result<Vec<Input>, ToolError> {
    // `cat f | glint check --stage fragment`: with a stage, no path and a
    // piped stdin, the input is stdin (as `-`), not the working directory.
    let piped = stdin_ok && paths.is_empty() && stage.is_some() && !std::io::stdin().is_terminal();
    let paths = if piped {
        vec![PathBuf::from("-")]
    } else if paths.is_empty() {
        vec![PathBuf::from(".")]
    } else {
        paths.to_vec()
    };
    let mut inputs = Vec::new();
    for path in &paths {
        if path.as_os_str() == "-" {
            if !stdin_ok {
                return Err(ToolError::Usage(
                    "this command cannot read stdin (`-`)".into(),
                ));
            }
            if stage.is_none() {
                return Err(ToolError::Usage(
                    "reading stdin (`-`) needs `--stage`".into(),
                ));
            }
            let mut bytes = Vec::new();
            std::io::stdin()
                .read_to_end(&mut bytes)
                .map_err(|e| ToolError::Io(format!("cannot read stdin: {e}")))?;
            inputs.push(Input {
                path: PathBuf::from("<stdin>"),
                bytes,
                stage,
                directory: PathBuf::from("."),
            });
            continue;
        }
        let found = files::collect(path).map_err(ToolError::Io)?;
        if found.is_empty() {
            return Err(ToolError::Io(format!(
                "no shaders found in `{}` (looked for .vert .tesc .tese .geom .frag .comp .glsl and their aliases)",
                path.display()
            )));
        }
        for file in found {
            inputs.push(read_input(&file, stage)?);
        }
    }
    Ok(inputs)
}

fn version_command(
    paths: &[PathBuf],
    format: ListFormat,
    stage: Option<&String>,
    common: &CommonArgs,
) -> Result<ExitCode, ToolError> {
    let (settings, _) = settings(common)?;
    let stage = parse_stage(stage)?;
    let inputs = collect_inputs(paths, stage, false)?;
    let reports = run_parallel(&inputs, None, |input| {
        crate::lint::guard::catch(|| crate::lint::minimum::analyse(input, &settings))
            .ok()
            .flatten()
    });
    let mut rows = Vec::new();
    for (input, report) in inputs.iter().zip(reports) {
        let shown = crate::syntax::parse::shown_path(&input.path);
        let declared = crate::syntax::directives::scan(0, &String::from_utf8_lossy(&input.bytes))
            .version
            .and_then(|v| v.number.map(|n| n.text));
        rows.push((shown, declared, report));
    }
    if format == ListFormat::Json {
        let files: Vec<serde_json::Value> = rows
            .iter()
            .map(|(path, declared, report)| {
                serde_json::json!({
                    "path": path,
                    "declared": declared,
                    "accepted": report.as_ref().map(|r| r.accepted),
                    "minimum": report.as_ref().and_then(|r| r.minimum).map(|m| m.directive()),
                    "extensions_at_minimum": report.as_ref().map(|r| r.needed_at_minimum.clone()),
                    "needless_extensions": report.as_ref().map(|r| r.needless.iter().map(|e| e.name.clone()).collect::<Vec<_>>()),
                })
            })
            .collect();
        println!(
            "{}",
            serde_json::to_string_pretty(&serde_json::json!({ "files": files }))
                .unwrap_or_default()
        );
        return Ok(ExitCode::SUCCESS);
    }
    for (path, declared, report) in rows {
        let declared = declared.map_or("no #version".to_owned(), |d| format!("#version {d}"));
        let Some(report) = report else {
            println!("{path}: not valid UTF-8");
            continue;
        };
        let minimum = match report.minimum {
            Some(m) => format!("accepted from `{}`", m.directive()),
            None => "accepted by no version".to_owned(),
        };
        let mut line = format!(
            "{path}: {declared} ({}); {minimum}",
            if report.accepted {
                "accepted"
            } else {
                "rejected"
            }
        );
        if !report.needed_at_minimum.is_empty() {
            line += &format!(" with {}", report.needed_at_minimum.join(", "));
        }
        if !report.needless.is_empty() {
            let names: Vec<&str> = report.needless.iter().map(|e| e.name.as_str()).collect();
            line += &format!("; needless here: {}", names.join(", "));
        }
        println!("{line}");
    }
    Ok(ExitCode::SUCCESS)
}

/// The programs of the config (`[[program]]`), or of a scene: `[scene]` in
/// the config when `scene` is `Some(None)`, the manifest when `Some(Some(file))`.
fn configured_programs(
    config_path: Option<&Path>,
    scene: Option<&Option<PathBuf>>,
) -> Result<Vec<programs::ResolvedProgram>, ToolError> {
    let base_of = |path: &Path| {
        path.parent()
            .filter(|p| !p.as_os_str().is_empty())
            .unwrap_or(Path::new("."))
            .to_path_buf()
    };
    match scene {
        Some(Some(file)) => {
            #[derive(serde::Deserialize)]
            #[serde(deny_unknown_fields)]
            struct Manifest {
                #[serde(default)]
                program: Vec<config::ProgramConfig>,
            }
            let text = std::fs::read_to_string(file).map_err(|e| {
                ToolError::Io(format!("cannot read the scene `{}`: {e}", file.display()))
            })?;
            let manifest: Manifest = toml::from_str(&text).map_err(|e| {
                ToolError::Config(config::ConfigError {
                    path: file.clone(),
                    text: text.clone(),
                    message: e
                        .message()
                        .trim()
                        .to_lowercase()
                        .trim_end_matches('.')
                        .to_owned(),
                    span: e.span(),
                })
            })?;
            if manifest.program.is_empty() {
                return Err(ToolError::Usage(format!(
                    "the scene `{}` lists no `[[program]]`",
                    file.display()
                )));
            }
            programs::resolve(&base_of(file), &manifest.program)
        }
        Some(None) => {
            let Some(path) = config_path else {
                return Err(ToolError::Usage(
                    "`--scene` without a file needs a `glint.toml` with `[[scene.program]]`".into(),
                ));
            };
            let (file, _) = config::load(path)?;
            let scene = file.scene.unwrap_or_default();
            if scene.program.is_empty() {
                return Err(ToolError::Usage(format!(
                    "`{}` has no `[[scene.program]]`",
                    path.display()
                )));
            }
            programs::resolve(&base_of(path), &scene.program)
        }
        None => match config_path {
            Some(path) => {
                let (file, _) = config::load(path)?;
                programs::resolve(&base_of(path), &file.program)
            }
            None => Ok(Vec::new()),
        },
    }
}

/// Links every distinct permutation of the programs.
fn link_variants(
    programs: &[programs::ResolvedProgram],
    settings: &Settings,
    jobs: Option<usize>,
) -> Result<(Vec<crate::link::LinkReport>, programs::PermutationCount), ToolError> {
    let (variants, count) = programs::variants(
        programs,
        settings,
        jobs,
        &std::collections::HashMap::new(),
        crate::lint::engine::token_hash,
    )?;
    let reports = link_all(programs, &variants, jobs, &crate::link::link_program);
    Ok((reports, count))
}

fn program_views(reports: &[crate::link::LinkReport]) -> Vec<report::ProgramView<'_>> {
    reports
        .iter()
        .map(|r| report::ProgramView {
            name: &r.name,
            report: &r.report,
            files: r.files.iter().map(|f| report::display_path(f)).collect(),
        })
        .collect()
}

fn link_command(
    paths: &[PathBuf],
    format: ListFormat,
    cross_check: &oracle::CrossCheckArgs,
    common: &CommonArgs,
) -> Result<ExitCode, ToolError> {
    let (settings, config_path) = settings(common)?;
    let oracles = oracle::requested(cross_check)?;
    let mut reports = if paths.is_empty() {
        let programs = configured_programs(config_path.as_deref(), None)?;
        if programs.is_empty() {
            return Err(ToolError::Usage(
                "no program to link: give its shaders, or declare `[[program]]` in glint.toml"
                    .into(),
            ));
        }
        link_variants(&programs, &settings, None)?.0
    } else {
        let inputs = collect_inputs(paths, None, false)?;
        vec![crate::link::link(&inputs, &settings)]
    };
    let cross = oracles.map(|o| oracle::run(o, &settings, &mut [], &mut reports, None));
    if format == ListFormat::Json {
        let mut checks: Vec<&FileReport> = reports.iter().flat_map(|r| &r.checks).collect();
        checks.sort_by(|a, b| (&a.path, a.stage).cmp(&(&b.path, b.stage)));
        checks.dedup_by(|a, b| a.path == b.path && a.stage == b.stage);
        print!(
            "{}",
            report::render_json_with_oracles(
                &checks,
                &program_views(&reports),
                None,
                cross.as_ref().map(|c| c.view()).as_ref()
            )
        );
    } else {
        for report in &reports {
            print!("{}", crate::link::render(report));
        }
        if let Some(cross) = &cross {
            print!("{}", oracle::summary_table(cross, &[], &reports));
        }
    }
    Ok(if reports.iter().any(|r| r.errors() > 0) {
        ExitCode::from(1)
    } else {
        ExitCode::SUCCESS
    })
}

fn migrate_command(args: MigrateArgs) -> Result<ExitCode, ToolError> {
    let (settings, _) = settings(&args.common)?;
    let profile = match args.profile.as_str() {
        "core" => crate::sema::version::Profile::Core,
        "compatibility" => crate::sema::version::Profile::Compatibility,
        other => {
            return Err(ToolError::Usage(format!(
                "`{other}` is not a profile (core or compatibility)"
            )))
        }
    };
    if crate::sema::tables::tables()
        .version(args.to, false)
        .is_none()
    {
        return Err(ToolError::Usage(format!(
            "`{}` is not a desktop GLSL version",
            args.to
        )));
    }
    let options = crate::migrate::Options {
        to: args.to,
        profile,
        prefix: args.prefix.clone(),
        geometry_input: args.geometry_input.clone(),
        geometry_output: args.geometry_output.clone(),
        max_vertices: args.max_vertices,
        clamp_colors: args.clamp_colors,
        flat: args.flat.clone(),
    };
    let oracles = oracle::requested(&args.cross_check)?;
    let inputs = collect_inputs(&args.paths, None, false)?;
    let programs = crate::migrate::programs(inputs);
    let mut results = run_parallel(&programs, None, |program| {
        crate::migrate::migrate_program(program, &settings, &options)
    });
    if let Some(requested) = &oracles {
        // The tools read files: each migrated program goes to its own scratch folder.
        let scratch = crate::oracle::process::private_dir()
            .map_err(|e| ToolError::Io(format!("cannot create a scratch folder: {e}")))?;
        let mut linked = Vec::new();
        let mut written = Vec::new();
        for (index, result) in results.iter().enumerate() {
            if result.refused.is_some() {
                continue;
            }
            let folder = scratch.path().join(index.to_string());
            std::fs::create_dir_all(&folder)
                .map_err(|e| ToolError::Io(format!("cannot write `{}`: {e}", folder.display())))?;
            let mut paths = Vec::new();
            for file in &result.files {
                let path = folder.join(file.path.file_name().unwrap_or_default());
                std::fs::write(&path, file.after.as_deref().unwrap_or(&file.before)).map_err(
                    |e| ToolError::Io(format!("cannot write `{}`: {e}", path.display())),
                )?;
                paths.push(path);
            }
            linked.push(index);
            written.push(paths);
        }
        let verdicts = oracle::link_files(requested, &settings, &written);
        for (index, verdict) in linked.into_iter().zip(verdicts) {
            if let Some(why) = verdict {
                let result = &mut results[index];
                result.refused = Some(format!(
                    "the migrated program does not link in {why}; left untouched"
                ));
                for file in &mut result.files {
                    file.after = None;
                }
            }
        }
    }
    if args.write {
        let options = crate::fix::WriteOptions { force: args.force };
        for result in results.iter_mut().filter(|r| r.refused.is_none()) {
            if let Err(why) = write_migrated(&result.files, options)? {
                result.refused = Some(why);
            }
        }
    }
    let mut refused = false;
    let mut json_programs = Vec::new();
    let mut stdout = std::io::stdout().lock();
    for result in &results {
        let names: Vec<String> = result
            .files
            .iter()
            .map(|f| crate::syntax::parse::shown_path(&f.path))
            .collect();
        if let Some(why) = &result.refused {
            refused = true;
            if args.format == ListFormat::Text {
                let _ = writeln!(stdout, "not migrated: {}: {why}", names.join(" + "));
            }
        }
        if args.format == ListFormat::Json {
            json_programs.push(serde_json::json!({
                "files": names,
                "migrated": result.refused.is_none(),
                "reason": result.refused,
                "outputs": result.files.iter().map(|f| f.after.clone()).collect::<Vec<_>>(),
                "host": {
                    "uniforms": result.host.uniforms.iter().map(|(n, t, m)| serde_json::json!({"name": n, "type": t, "meaning": m})).collect::<Vec<_>>(),
                    "attributes": result.host.attributes.iter().map(|(n, l, m)| serde_json::json!({"name": n, "location": l, "meaning": m})).collect::<Vec<_>>(),
                    "outputs": result.host.outputs.iter().map(|(n, l, m)| serde_json::json!({"name": n, "location": l, "meaning": m})).collect::<Vec<_>>(),
                    "renamed": result.host.renamed.iter().map(|(old, new)| serde_json::json!({"from": old, "to": new})).collect::<Vec<_>>(),
                    "notes": result.host.notes,
                },
            }));
            continue;
        }
        if result.refused.is_some() {
            continue;
        }
        let _ = writeln!(stdout, "program: {}", names.join(" + "));
        if !args.write {
            for (file, name) in result.files.iter().zip(&names) {
                if let Some(after) = &file.after {
                    let _ = write!(
                        stdout,
                        "{}",
                        crate::fix::unified_diff(name, &file.before, after)
                    );
                }
            }
        }
        let _ = write!(stdout, "{}", crate::migrate::render_host(&result.host));
    }
    if args.format == ListFormat::Json {
        let _ = writeln!(
            stdout,
            "{}",
            serde_json::to_string_pretty(&serde_json::json!({ "programs": json_programs }))
                .unwrap_or_default()
        );
    }
    Ok(if refused {
        ExitCode::from(1)
    } else {
        ExitCode::SUCCESS
    })
}

/// Writes a migrated program's changed files, all or none: every file is
/// asked first whether it may be written (`Ok(Err(why))` when one may not).
fn write_migrated(
    files: &[crate::migrate::FileResult],
    options: crate::fix::WriteOptions,
) -> Result<Result<(), String>, ToolError> {
    let changed: Vec<(&Path, &str)> = files
        .iter()
        .filter_map(|f| {
            f.after
                .as_deref()
                .filter(|a| *a != f.before)
                .map(|a| (f.path.as_path(), a))
        })
        .collect();
    for (path, _) in &changed {
        if let Err(why) = crate::fix::write::plan(path, options) {
            let shown = crate::syntax::parse::shown_path(path);
            return Ok(Err(format!(
                "`{shown}` is not written: {why}; left untouched"
            )));
        }
    }
    for (path, after) in changed {
        crate::fix::write_atomically(path, after.as_bytes(), options)
            .map_err(|e| ToolError::Io(format!("cannot write `{}`: {e}", path.display())))?;
    }
    Ok(Ok(()))
}

fn fix_command(args: FixArgs) -> Result<ExitCode, ToolError> {
    let (settings, _) = settings(&args.common)?;
    let stage = parse_stage(args.stage.as_ref())?;
    let inputs = collect_inputs(&args.paths, stage, false)?;
    let outcomes = run_parallel(&inputs, None, |input| {
        crate::fix::fix(input, &settings, args.include_unsafe)
    });
    let mut failed = false;
    let (mut fixed_files, mut fixes) = (0, 0);
    let mut stdout = std::io::stdout().lock();
    for (input, outcome) in inputs.iter().zip(outcomes) {
        let shown = crate::syntax::parse::shown_path(&input.path);
        match outcome {
            crate::fix::Outcome::Refused { reason } => {
                eprintln!("glint: not fixing `{shown}`: {reason}");
                failed = true;
            }
            crate::fix::Outcome::Unchanged => {}
            crate::fix::Outcome::Fixed { text, applied } => {
                fixed_files += 1;
                fixes += applied.len();
                let before = String::from_utf8_lossy(&input.bytes);
                if args.diff {
                    let _ = write!(
                        stdout,
                        "{}",
                        crate::fix::unified_diff(&shown, &before, &text)
                    );
                    failed = true;
                } else {
                    let options = crate::fix::WriteOptions { force: args.force };
                    match crate::fix::write_atomically(&input.path, text.as_bytes(), options) {
                        Ok(()) => {
                            for line in &applied {
                                let _ = writeln!(stdout, "{shown}: fixed {line}");
                            }
                        }
                        Err(crate::fix::WriteError::Refused(why)) => {
                            eprintln!("glint: not fixing `{shown}`: {why}");
                            fixed_files -= 1;
                            fixes -= applied.len();
                            failed = true;
                        }
                        Err(e) => {
                            return Err(ToolError::Io(format!("cannot write `{shown}`: {e}")))
                        }
                    }
                }
            }
        }
    }
    let verb = if args.diff { "would fix" } else { "fixed" };
    let _ = writeln!(
        stdout,
        "{verb} {fixes} problem{} in {fixed_files} file{}",
        if fixes == 1 { "" } else { "s" },
        if fixed_files == 1 { "" } else { "s" }
    );
    Ok(if failed {
        ExitCode::from(1)
    } else {
        ExitCode::SUCCESS
    })
}

/// The cache for a run, unless `--no-cache`: beside the config, or in the
/// working directory.
fn open_cache(args: &CheckArgs, config_path: Option<&Path>) -> Option<cache::Cache> {
    if args.no_cache {
        return None;
    }
    let root = cache::project_root(config_path);
    let mut hasher = xxhash_rust::xxh3::Xxh3::new();
    if let Some(path) = config_path {
        hasher.update(&std::fs::read(path).unwrap_or_default());
    }
    hasher.update(format!("{:?} {:?} {}", args.common, args.stage, args.min_version).as_bytes());
    // A rebuilt glint may judge differently under the same version number.
    if let Some(metadata) = std::env::current_exe()
        .ok()
        .and_then(|exe| std::fs::metadata(exe).ok())
    {
        hasher.update(format!("{:?} {}", metadata.modified().ok(), metadata.len()).as_bytes());
    }
    Some(cache::Cache::open(&root, hasher.digest128()))
}

/// What `check` found beyond the files: linked programs, and for scenes the
/// permutation count and the files no program uses.
struct ProgramResults {
    links: Vec<crate::link::LinkReport>,
    permutations: Option<programs::PermutationCount>,
    unused: Vec<PathBuf>,
}

fn check(args: CheckArgs) -> Result<ExitCode, ToolError> {
    if args.watch {
        return watch::run(args);
    }
    let (mut settings, config_path) = settings(&args.common)?;
    settings.min_version |= args.min_version;
    let stage = parse_stage(args.stage.as_ref())?;
    let oracles = oracle::requested(&args.cross_check)?;
    let cache = open_cache(&args, config_path.as_deref());
    let show_progress = progress::allowed(
        args.format.unwrap_or(Format::Human),
        std::io::stderr().is_terminal(),
    );
    let check_one = |input: &Input, settings: &Settings| match &cache {
        Some(cache) if input.path.as_os_str() != "<stdin>" => cache.check(input, settings),
        _ => check_source(input, settings),
    };
    let hash_one = |input: &Input, settings: &Settings| match &cache {
        Some(cache) => cache.token_hash(input, settings),
        None => crate::lint::engine::token_hash(input, settings),
    };
    let link_one = |program: &crate::link::Program, settings: &Settings| match &cache {
        Some(cache) => cache.link(program, settings),
        None => crate::link::link_program(program, settings),
    };
    let (mut reports, results) = if let Some(scene) = &args.scene {
        let programs = configured_programs(config_path.as_deref(), Some(scene))?;
        let (variants, count) = programs::variants(
            &programs,
            &settings,
            args.jobs,
            &std::collections::HashMap::new(),
            hash_one,
        )?;
        // Each file once per distinct token stream.
        let mut seen = std::collections::HashSet::new();
        let mut jobs = Vec::new();
        for variant in &variants {
            for (input, hash) in variant.inputs.iter().zip(&variant.hashes) {
                if seen.insert((input.path.clone(), *hash)) {
                    let mut input = input.clone();
                    input.stage = input.stage.or(stage);
                    jobs.push((input, &variant.settings, variant.label.clone()));
                }
            }
        }
        let progress = progress::Progress::start(jobs.len(), show_progress);
        let reports: Vec<FileReport> = run_parallel_heaviest_first(
            &jobs,
            args.jobs,
            |(input, _, _)| input.bytes.len(),
            |(input, settings, label)| {
                let mut reports = check_one(input, settings);
                progress.advance();
                if let Some(label) = label {
                    for report in &mut reports {
                        report.stage_macro.get_or_insert_with(|| label.clone());
                    }
                }
                reports
            },
        )
        .into_iter()
        .flatten()
        .collect();
        progress.finish();
        let links = link_all(&programs, &variants, args.jobs, &link_one);
        // Shaders under the paths that no program of the scene uses.
        let used: std::collections::HashSet<PathBuf> = programs
            .iter()
            .flat_map(|p| &p.files)
            .map(|f| programs::normal(f))
            .collect();
        let roots = if args.paths.is_empty() {
            vec![PathBuf::from(".")]
        } else {
            args.paths.clone()
        };
        let mut unused = Vec::new();
        for root in &roots {
            for file in files::collect(root).unwrap_or_default() {
                if !used.contains(&programs::normal(&file)) {
                    unused.push(file);
                }
            }
        }
        (
            reports,
            ProgramResults {
                links,
                permutations: Some(count),
                unused,
            },
        )
    } else {
        let inputs = only_checked_alone(
            collect_inputs(&args.paths, stage, true)?,
            &args.paths,
            &settings,
        );
        let progress = progress::Progress::start(inputs.len(), show_progress);
        let reports: Vec<FileReport> = run_parallel_heaviest_first(
            &inputs,
            args.jobs,
            |input| input.bytes.len(),
            |input| {
                let reports = check_one(input, &settings);
                progress.advance();
                reports
            },
        )
        .into_iter()
        .flatten()
        .collect();
        progress.finish();
        // The config's programs whose shaders are all among the inputs.
        let checked: std::collections::HashMap<PathBuf, &Input> = inputs
            .iter()
            .map(|i| (programs::normal(&i.path), i))
            .collect();
        let mut programs = Vec::new();
        for program in configured_programs(config_path.as_deref(), None)? {
            let mut all = true;
            for file in &program.files {
                if checked.contains_key(&programs::normal(file)) {
                    continue;
                }
                if !file.is_file() {
                    return Err(ToolError::Io(format!(
                        "program `{}`: cannot read `{}`",
                        program.name,
                        file.display()
                    )));
                }
                all = false;
            }
            if all {
                programs.push(program);
            }
        }
        let (variants, count) =
            programs::variants(&programs, &settings, args.jobs, &checked, hash_one)?;
        let links = link_all(&programs, &variants, args.jobs, &link_one);
        (
            reports,
            ProgramResults {
                links,
                permutations: (count.total > count.distinct).then_some(count),
                unused: Vec::new(),
            },
        )
    };
    reports.sort_by(|a, b| {
        (&a.path, a.stage, &a.stage_macro).cmp(&(&b.path, b.stage, &b.stage_macro))
    });
    if let Some(cache) = &cache {
        cache.finish();
    }
    let mut results = results;
    let cross =
        oracles.map(|o| oracle::run(o, &settings, &mut reports, &mut results.links, args.jobs));
    output(&args, reports, results, cross.as_ref())
}

fn link_all(
    programs: &[programs::ResolvedProgram],
    variants: &[programs::Variant],
    jobs: Option<usize>,
    link_one: &(dyn Fn(&crate::link::Program, &Settings) -> crate::link::LinkReport + Sync),
) -> Vec<crate::link::LinkReport> {
    run_parallel(variants, jobs, |variant| {
        let program = &programs[variant.program];
        let name = match &variant.label {
            Some(label) => format!("{} [{label}]", program.name),
            None => program.name.clone(),
        };
        link_one(
            &crate::link::Program {
                name,
                inputs: variant.inputs.clone(),
                host: program.host.clone(),
            },
            &variant.settings,
        )
    })
}

fn output(
    args: &CheckArgs,
    reports: Vec<FileReport>,
    results: ProgramResults,
    cross: Option<&oracle::CrossCheck>,
) -> Result<ExitCode, ToolError> {
    let ProgramResults {
        links,
        permutations,
        unused,
    } = results;
    let format = args.format.unwrap_or(Format::Human);
    let stdout = std::io::stdout();
    let views = program_views(&links);
    let scene = permutations.map(|count| report::SceneSummary {
        permutations: count.total,
        distinct: count.distinct,
        unused: unused.iter().map(|f| report::display_path(f)).collect(),
    });
    let plural = |n: usize| if n == 1 { "" } else { "s" };
    match format {
        Format::Human => {
            let choice = match args.color.unwrap_or(Color::Auto) {
                Color::Always => ColorChoice::Always,
                Color::Never => ColorChoice::Never,
                Color::Auto if stdout.is_terminal() => ColorChoice::Auto,
                Color::Auto => ColorChoice::Never,
            };
            let mut writer = StandardStream::stdout(choice);
            report::render_human(&reports, &mut writer)
                .map_err(|e| ToolError::Io(e.to_string()))?;
            for link in &links {
                report::render_human(std::slice::from_ref(&link.report), &mut writer)
                    .map_err(|e| ToolError::Io(e.to_string()))?;
            }
            if let Some(scene) = &scene {
                for file in &scene.unused {
                    let _ = writeln!(
                        writer,
                        "info: `{file}` is used by no program of the scene (not checked)"
                    );
                }
                let _ = writeln!(
                    writer,
                    "{} permutation{}, {} distinct",
                    scene.permutations,
                    plural(scene.permutations),
                    scene.distinct
                );
            }
            let summary = report::summarize(&reports);
            let _ = write!(
                writer,
                "checked {} shader{}: {} error{}, {} warning{}, {} info{}",
                summary.files,
                plural(summary.files),
                summary.errors,
                plural(summary.errors),
                summary.warnings,
                plural(summary.warnings),
                summary.infos,
                plural(summary.infos),
            );
            if !links.is_empty() {
                let errors: usize = links.iter().map(|l| l.errors()).sum();
                let warnings: usize = links.iter().map(|l| l.warnings()).sum();
                let _ = write!(
                    writer,
                    "; linked {} program{}: {} error{}, {} warning{}",
                    links.len(),
                    plural(links.len()),
                    errors,
                    plural(errors),
                    warnings,
                    plural(warnings)
                );
            }
            let _ = writeln!(writer);
            if let Some(cross) = cross {
                let _ = write!(writer, "{}", oracle::summary_table(cross, &reports, &links));
            }
        }
        Format::Json => print!(
            "{}",
            report::render_json_with_oracles(
                &reports,
                &views,
                scene.as_ref(),
                cross.map(|c| c.view()).as_ref()
            )
        ),
        Format::Short | Format::Sarif | Format::Github => {
            let all: Vec<&FileReport> = reports
                .iter()
                .chain(links.iter().map(|l| &l.report))
                .collect();
            let text = match format {
                Format::Short => report::render_short(&all),
                Format::Sarif => report::render_sarif(&all),
                _ => report::render_github(&all),
            };
            print!("{text}");
        }
    }
    let threshold = match args.fail_on.unwrap_or(FailOn::Error) {
        FailOn::Error => Severity::Error,
        FailOn::Warning => Severity::Warning,
        FailOn::Info => Severity::Info,
        FailOn::Hint => Severity::Hint,
    };
    let failing = reports
        .iter()
        .chain(links.iter().map(|l| &l.report))
        .flat_map(|r| &r.diagnostics)
        .any(|d| d.severity >= threshold);
    Ok(if failing && !args.exit_zero {
        ExitCode::from(1)
    } else {
        ExitCode::SUCCESS
    })
}

fn explain(key: &str) -> Result<ExitCode, ToolError> {
    let rule = find(key).ok_or_else(|| {
        ToolError::Usage(format!("no rule is called `{key}` (see `glint rules`)"))
    })?;
    println!("# {} ({})\n", rule.name, rule.code);
    println!(
        "category: {} · default severity: {} · fix: {} · {}\n",
        rule.category.name(),
        rule.default_severity().name(),
        match rule.fix {
            crate::lint::rule::FixAvailability::None => "none",
            crate::lint::rule::FixAvailability::Sometimes => "sometimes",
            crate::lint::rule::FixAvailability::Always => "always",
        },
        if rule.category.rejects() {
            "the shader is invalid"
        } else {
            "the shader stays valid"
        }
    );
    println!("{}", rule.documentation());
    Ok(ExitCode::SUCCESS)
}

fn list_rules(format: ListFormat) {
    match format {
        ListFormat::Json => print!("{}", report::rules_json()),
        ListFormat::Markdown => print!("{}", report::rules_markdown()),
        ListFormat::Text => {
            for rule in RULES {
                println!(
                    "{}  {:<28} {:<12} {:<8} {}",
                    rule.code,
                    rule.name,
                    rule.category.name(),
                    rule.default_severity().name(),
                    rule.summary()
                );
            }
        }
    }
}

fn debug(view: DebugView) -> Result<ExitCode, ToolError> {
    let file = match &view {
        DebugView::Tokens { file }
        | DebugView::Ast { file }
        | DebugView::Parse { file }
        | DebugView::Symbols { file }
        | DebugView::Uniformity { file, .. }
        | DebugView::Ranges { file } => file,
    };
    let input = read_input(file, None)?;
    let (settings, _) = settings(&CommonArgs::default())?;
    // On a checking thread's stack, and a panic is a message, as in `check`.
    let text = crate::lint::guard::on_file_stack(|| match view {
        DebugView::Tokens { .. } => crate::lint::engine::debug_tokens(&input, &settings),
        DebugView::Ast { .. } => crate::lint::engine::debug_ast(&input, &settings),
        DebugView::Parse { .. } => crate::lint::engine::debug_parse(&input, &settings),
        DebugView::Symbols { .. } => crate::lint::engine::debug_symbols(&input, &settings),
        DebugView::Uniformity { dot, .. } => {
            crate::lint::engine::debug_uniformity(&input, &settings, dot)
        }
        DebugView::Ranges { .. } => crate::lint::engine::debug_ranges(&input, &settings),
    })
    .map_err(|what| ToolError::Io(format!("glint failed on `{}`: {what}", file.display())))?;
    print!("{text}");
    Ok(ExitCode::SUCCESS)
}
