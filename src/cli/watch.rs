//! `glint check --watch`: check, then check again whenever a file changes,
//! printing only what changed: the diagnostics that appeared (`+`) and those
//! that went away (`-`), per file.
//!
//! A change re-checks only what depends on it: the shader itself, or the
//! shaders whose include graph (the static scan the cache keys cover,
//! `cache::Cache::included`) reaches the changed file. Each round goes
//! through the result cache, so a file saved unchanged costs a lookup. Events
//! are debounced: a round starts once no event came for [`QUIET`] (at most
//! [`LONGEST_WAIT`] after the first), so an editor's save (write, rename,
//! touch) is one round. The config's programs are linked again each round
//! through the cache, and their diagnostics compared the same way.

use std::collections::{BTreeMap, HashSet};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::mpsc;
use std::time::{Duration, Instant};

use notify::{EventKind, RecursiveMode, Watcher};

use super::{cache, CheckArgs, Format, ToolError};
use crate::lint::{FileReport, Input, Settings};

/// The quiet time that ends a burst of events.
const QUIET: Duration = Duration::from_millis(150);
/// The longest a burst may delay its round.
const LONGEST_WAIT: Duration = Duration::from_secs(2);

/// One diagnostic as `--watch` compares them: by file, code, message and the
/// text it points at, not by position, so that a line inserted above it does
/// not make it "fixed" and "new".
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord)]
struct Line {
    key: (String, String, String, String),
    /// The `short` rendering, at its current position.
    shown: String,
}

struct FileState {
    /// The path as `check` shows it.
    name: String,
    bytes: Vec<u8>,
    /// Canonical paths of the files it includes.
    included: HashSet<PathBuf>,
    lines: Vec<Line>,
    errors: usize,
    warnings: usize,
    infos: usize,
}

struct Session<'a> {
    args: &'a CheckArgs,
    settings: Settings,
    config_path: Option<PathBuf>,
    stage: Option<crate::syntax::Stage>,
    files: BTreeMap<PathBuf, FileState>,
    /// The config's programs whose shaders are all checked, by name.
    programs: BTreeMap<String, FileState>,
}

pub(super) fn run(args: CheckArgs) -> Result<ExitCode, ToolError> {
    if args.scene.is_some() {
        return Err(ToolError::Usage(
            "`--watch` checks files; it does not take `--scene`".into(),
        ));
    }
    if super::oracle::requested(&args.cross_check)?.is_some() {
        return Err(ToolError::Usage(
            "`--watch` does not run `--cross-check`".into(),
        ));
    }
    if matches!(
        args.format,
        Some(Format::Json | Format::Sarif | Format::Github)
    ) {
        return Err(ToolError::Usage(
            "`--watch` prints changes as text (`--format human` or `short`)".into(),
        ));
    }
    if args.paths.iter().any(|p| p.as_os_str() == "-") {
        return Err(ToolError::Usage("`--watch` cannot read stdin (`-`)".into()));
    }
    let (mut settings, config_path) = super::settings(&args.common)?;
    settings.min_version |= args.min_version;
    let stage = super::parse_stage(args.stage.as_ref())?;
    let mut session = Session {
        args: &args,
        settings,
        config_path,
        stage,
        files: BTreeMap::new(),
        programs: BTreeMap::new(),
    };

    let (sender, events) = mpsc::channel();
    let mut watcher = notify::recommended_watcher(move |event| {
        let _ = sender.send(event);
    })
    .map_err(|e| ToolError::Io(format!("cannot watch files: {e}")))?;
    // Watched folders, and whether their subfolders are watched too.
    let mut watched: std::collections::HashMap<PathBuf, bool> = std::collections::HashMap::new();
    let roots = session.roots();
    for root in &roots {
        watch(&mut watcher, &mut watched, root)?;
    }
    for root in session.settings.include_roots.clone() {
        if root.exists() {
            watch(&mut watcher, &mut watched, &root)?;
        }
    }
    if let Some(config) = &session.config_path {
        watch(&mut watcher, &mut watched, config)?;
    }

    let inputs = session.inputs()?;
    session.first_round(inputs)?;
    let mut stdout = std::io::stdout().lock();
    let _ = writeln!(
        stdout,
        "watching {} shader{} for changes (Ctrl-C to stop)",
        session.files.len(),
        if session.files.len() == 1 { "" } else { "s" }
    );
    let _ = stdout.flush();
    drop(stdout);

    while let Some(changed) = next_burst(&events) {
        let config_changed = session
            .config_path
            .as_ref()
            .and_then(|p| std::fs::canonicalize(p).ok())
            .is_some_and(|config| changed.contains(&config));
        if config_changed {
            match super::settings(&args.common) {
                Ok((mut settings, config_path)) => {
                    settings.min_version |= args.min_version;
                    session.settings = settings;
                    session.config_path = config_path;
                }
                Err(error) => {
                    super::report_tool_error(&error);
                    continue;
                }
            }
        }
        match session.inputs() {
            Ok(inputs) => session.round(inputs, &changed, config_changed),
            Err(error) => super::report_tool_error(&error),
        }
        // Files included from outside the watched folders are watched too.
        let outside: Vec<PathBuf> = session
            .files
            .values()
            .flat_map(|f| &f.included)
            .filter_map(|p| p.parent().map(Path::to_path_buf))
            .filter(|dir| {
                !watched.iter().any(|(folder, recursive)| {
                    dir == folder || (*recursive && dir.starts_with(folder))
                })
            })
            .collect();
        for dir in outside {
            let _ = watch(&mut watcher, &mut watched, &dir);
        }
    }
    Ok(ExitCode::SUCCESS)
}

fn watch(
    watcher: &mut notify::RecommendedWatcher,
    watched: &mut std::collections::HashMap<PathBuf, bool>,
    path: &Path,
) -> Result<(), ToolError> {
    let mut canonical = std::fs::canonicalize(path).unwrap_or_else(|_| path.to_path_buf());
    let mode = if canonical.is_dir() {
        RecursiveMode::Recursive
    } else {
        // A file's folder: an editor that saves by renaming a new file over
        // the old one would end a watch on the file itself.
        if let Some(parent) = canonical.parent() {
            canonical = parent.to_path_buf();
        }
        RecursiveMode::NonRecursive
    };
    let recursive = mode == RecursiveMode::Recursive;
    if watched
        .get(&canonical)
        .is_some_and(|was| *was || !recursive)
    {
        return Ok(());
    }
    watched.insert(canonical.clone(), recursive);
    watcher
        .watch(&canonical, mode)
        .map_err(|e| ToolError::Io(format!("cannot watch `{}`: {e}", path.display())))
}

/// The canonical paths of the next burst of changes; `None` when the watcher is gone.
fn next_burst(events: &mpsc::Receiver<notify::Result<notify::Event>>) -> Option<HashSet<PathBuf>> {
    let mut changed = HashSet::new();
    loop {
        let event = events.recv().ok()?;
        take(event, &mut changed);
        if !changed.is_empty() {
            break;
        }
    }
    let started = Instant::now();
    while started.elapsed() < LONGEST_WAIT {
        match events.recv_timeout(QUIET) {
            Ok(event) => take(event, &mut changed),
            Err(mpsc::RecvTimeoutError::Timeout) => break,
            Err(mpsc::RecvTimeoutError::Disconnected) => break,
        }
    }
    Some(changed)
}

/// The paths an event changed: reads are not changes, and the cache's own
/// writes (`.glint-cache/`) are not the user's.
fn take(event: notify::Result<notify::Event>, changed: &mut HashSet<PathBuf>) {
    let Ok(event) = event else { return };
    if matches!(
        event.kind,
        EventKind::Access(_) | EventKind::Modify(notify::event::ModifyKind::Metadata(_))
    ) {
        return;
    }
    for path in event.paths {
        if path.components().any(|c| c.as_os_str() == cache::DIRECTORY) {
            continue;
        }
        changed.insert(canonical(&path));
    }
}

/// The canonical path, or for a file that is gone, its canonical folder joined with its name.
fn canonical(path: &Path) -> PathBuf {
    if let Ok(canonical) = std::fs::canonicalize(path) {
        return canonical;
    }
    match (path.parent(), path.file_name()) {
        (Some(parent), Some(name)) => std::fs::canonicalize(parent)
            .map(|p| p.join(name))
            .unwrap_or_else(|_| path.to_path_buf()),
        _ => path.to_path_buf(),
    }
}

impl Session<'_> {
    fn roots(&self) -> Vec<PathBuf> {
        if self.args.paths.is_empty() {
            vec![PathBuf::from(".")]
        } else {
            self.args.paths.clone()
        }
    }

    /// The shaders `check` would check now, by canonical path.
    fn inputs(&self) -> Result<Vec<(PathBuf, Input)>, ToolError> {
        let inputs = super::only_checked_alone(
            super::collect_inputs(&self.roots(), self.stage, false)?,
            &self.args.paths,
            &self.settings,
        );
        Ok(inputs
            .into_iter()
            .map(|input| (canonical(&input.path), input))
            .collect())
    }

    /// Checks `inputs` through the cache; each with what it includes.
    fn check(
        &self,
        cache: Option<&cache::Cache>,
        inputs: &[&Input],
    ) -> Vec<(Vec<FileReport>, HashSet<PathBuf>)> {
        super::run_parallel_heaviest_first(
            inputs,
            self.args.jobs,
            |input| input.bytes.len(),
            |input| match cache {
                Some(cache) => (
                    cache.check(input, &self.settings),
                    cache.included(input, &self.settings),
                ),
                None => (
                    crate::lint::check_source(input, &self.settings),
                    cache::included_files(input, &self.settings),
                ),
            },
        )
    }

    /// Links the config's programs whose shaders are all among `inputs`, as
    /// `check` does, through the cache (a program none of whose files
    /// changed is a hit). A program that cannot be resolved is reported and
    /// left out.
    fn link(
        &self,
        cache: Option<&cache::Cache>,
        inputs: &[(PathBuf, Input)],
    ) -> Vec<crate::link::LinkReport> {
        use super::programs;
        let checked: std::collections::HashMap<PathBuf, &Input> = inputs
            .iter()
            .map(|(_, input)| (programs::normal(&input.path), input))
            .collect();
        let configured = match super::configured_programs(self.config_path.as_deref(), None) {
            Ok(configured) => configured,
            Err(error) => {
                super::report_tool_error(&error);
                return Vec::new();
            }
        };
        let chosen: Vec<programs::ResolvedProgram> = configured
            .into_iter()
            .filter(|program| {
                program
                    .files
                    .iter()
                    .all(|file| checked.contains_key(&programs::normal(file)))
            })
            .collect();
        let hash_one = |input: &Input, settings: &Settings| match cache {
            Some(cache) => cache.token_hash(input, settings),
            None => crate::lint::engine::token_hash(input, settings),
        };
        let variants =
            match programs::variants(&chosen, &self.settings, self.args.jobs, &checked, hash_one) {
                Ok((variants, _)) => variants,
                Err(error) => {
                    super::report_tool_error(&error);
                    return Vec::new();
                }
            };
        let link_one = |program: &crate::link::Program, settings: &Settings| match cache {
            Some(cache) => cache.link(program, settings),
            None => crate::link::link_program(program, settings),
        };
        super::link_all(&chosen, &variants, self.args.jobs, &link_one)
    }

    fn program_state(link: &crate::link::LinkReport) -> FileState {
        state(
            format!("program `{}`", link.name),
            Vec::new(),
            HashSet::new(),
            std::slice::from_ref(&link.report),
        )
    }

    fn first_round(&mut self, inputs: Vec<(PathBuf, Input)>) -> Result<(), ToolError> {
        let cache = super::open_cache(self.args, self.config_path.as_deref());
        let refs: Vec<&Input> = inputs.iter().map(|(_, input)| input).collect();
        let results = self.check(cache.as_ref(), &refs);
        let links = self.link(cache.as_ref(), &inputs);
        if let Some(cache) = &cache {
            cache.finish();
        }
        let mut all = Vec::new();
        for ((path, input), (reports, included)) in inputs.into_iter().zip(results) {
            self.files.insert(
                path,
                state(
                    crate::report::display_path(&input.path),
                    input.bytes,
                    included,
                    &reports,
                ),
            );
            all.extend(reports);
        }
        all.sort_by(|a, b| (&a.path, a.stage).cmp(&(&b.path, b.stage)));
        for link in &links {
            self.programs
                .insert(link.name.clone(), Self::program_state(link));
        }
        all.extend(links.into_iter().map(|link| link.report));
        let mut stdout = std::io::stdout().lock();
        match self.args.format.unwrap_or(Format::Human) {
            Format::Short => {
                let _ = write!(stdout, "{}", crate::report::render_short(&all));
            }
            _ => {
                let mut writer =
                    codespan_reporting::term::termcolor::StandardStream::stdout(self.color());
                crate::report::render_human(&all, &mut writer)
                    .map_err(|e| ToolError::Io(e.to_string()))?;
            }
        }
        let _ = writeln!(stdout, "{}", self.totals());
        Ok(())
    }

    fn color(&self) -> codespan_reporting::term::termcolor::ColorChoice {
        use codespan_reporting::term::termcolor::ColorChoice;
        use std::io::IsTerminal;
        match self.args.color {
            Some(super::Color::Always) => ColorChoice::Always,
            Some(super::Color::Never) => ColorChoice::Never,
            _ if std::io::stdout().is_terminal() => ColorChoice::Auto,
            _ => ColorChoice::Never,
        }
    }

    /// One round after a burst of changes: re-checks what depends on them and
    /// prints what changed.
    fn round(&mut self, inputs: Vec<(PathBuf, Input)>, changed: &HashSet<PathBuf>, all: bool) {
        let now: HashSet<&PathBuf> = inputs.iter().map(|(path, _)| path).collect();
        let removed: Vec<PathBuf> = self
            .files
            .keys()
            .filter(|path| !now.contains(path))
            .cloned()
            .collect();
        // A file created where an include pointed (and found nothing) may
        // now be included: its name in a shader's text is enough to re-check it.
        let created_names: Vec<String> = changed
            .iter()
            .filter(|path| path.is_file() && !now.contains(path))
            .filter_map(|path| path.file_name().map(|n| n.to_string_lossy().into_owned()))
            .collect();
        let affected: Vec<&(PathBuf, Input)> = inputs
            .iter()
            .filter(|(path, input)| match self.files.get(path) {
                None => true,
                Some(state) => {
                    all || state.bytes != input.bytes
                        || changed.contains(path)
                        || state.included.iter().any(|i| changed.contains(i))
                        || created_names.iter().any(|name| {
                            String::from_utf8_lossy(&input.bytes).contains(name.as_str())
                        })
                }
            })
            .collect();
        if affected.is_empty() && removed.is_empty() {
            return;
        }
        let refs: Vec<&Input> = affected.iter().map(|(_, input)| input).collect();
        let cache = super::open_cache(self.args, self.config_path.as_deref());
        let results = self.check(cache.as_ref(), &refs);
        let hits = cache.as_ref().map_or(0, |cache| {
            cache.hits.load(std::sync::atomic::Ordering::Relaxed)
        });
        let links = if self.programs.is_empty() && !all && !self.has_configured_programs() {
            Vec::new()
        } else {
            self.link(cache.as_ref(), &inputs)
        };
        if let Some(cache) = &cache {
            cache.finish();
        }
        let mut out = String::new();
        let mut differing = 0;
        for path in &removed {
            if let Some(state) = self.files.remove(path) {
                differing += 1;
                out.push_str(&format!(
                    "{}: removed ({} fixed)\n",
                    crate::report::escape_controls(&state.name),
                    state.lines.len()
                ));
                for line in &state.lines {
                    out.push_str(&format!("- {}\n", line.shown));
                }
            }
        }
        for ((path, input), (reports, included)) in affected.into_iter().zip(results) {
            let new = state(
                crate::report::display_path(&input.path),
                input.bytes.clone(),
                included,
                &reports,
            );
            let old_lines = self
                .files
                .get(path)
                .map(|s| s.lines.clone())
                .unwrap_or_default();
            let (appeared, fixed) = difference(&old_lines, &new.lines);
            if !appeared.is_empty() || !fixed.is_empty() {
                differing += 1;
                out.push_str(&format!(
                    "{}: {} new, {} fixed\n",
                    crate::report::escape_controls(&new.name),
                    appeared.len(),
                    fixed.len()
                ));
                for line in fixed {
                    out.push_str(&format!("- {}\n", line.shown));
                }
                for line in appeared {
                    out.push_str(&format!("+ {}\n", line.shown));
                }
            }
            self.files.insert(path.clone(), new);
        }
        let mut linked = BTreeMap::new();
        for link in &links {
            linked.insert(link.name.clone(), Self::program_state(link));
        }
        let names: std::collections::BTreeSet<String> =
            self.programs.keys().chain(linked.keys()).cloned().collect();
        for name in names {
            let old_lines = self
                .programs
                .get(&name)
                .map(|s| s.lines.clone())
                .unwrap_or_default();
            let new_lines = linked
                .get(&name)
                .map(|s| s.lines.clone())
                .unwrap_or_default();
            let (appeared, fixed) = difference(&old_lines, &new_lines);
            if appeared.is_empty() && fixed.is_empty() {
                continue;
            }
            differing += 1;
            out.push_str(&format!(
                "program `{}`: {} new, {} fixed\n",
                crate::report::escape_controls(&name),
                appeared.len(),
                fixed.len()
            ));
            for line in fixed {
                out.push_str(&format!("- {}\n", line.shown));
            }
            for line in appeared {
                out.push_str(&format!("+ {}\n", line.shown));
            }
        }
        self.programs = linked;
        let checked = refs.len();
        let mut stdout = std::io::stdout().lock();
        let _ = write!(
            stdout,
            "re-checked {checked} shader{}{}: {}\n{out}{}\n",
            if checked == 1 { "" } else { "s" },
            if hits > 0 {
                format!(" ({hits} from the cache)")
            } else {
                String::new()
            },
            if differing == 0 {
                "no change".to_owned()
            } else {
                format!(
                    "{differing} file{} changed",
                    if differing == 1 { "" } else { "s" }
                )
            },
            self.totals()
        );
        let _ = stdout.flush();
    }

    /// Whether the config declares programs (a round may make one linkable).
    fn has_configured_programs(&self) -> bool {
        self.config_path.as_deref().is_some_and(|path| {
            super::config::load(path).is_ok_and(|(file, _)| !file.program.is_empty())
        })
    }

    fn totals(&self) -> String {
        let plural = |n: usize| if n == 1 { "" } else { "s" };
        let (mut errors, mut warnings, mut infos) = (0, 0, 0);
        for state in self.files.values() {
            errors += state.errors;
            warnings += state.warnings;
            infos += state.infos;
        }
        let files = self.files.len();
        let mut text = format!(
            "checked {files} shader{}: {errors} error{}, {warnings} warning{}, {infos} info{}",
            plural(files),
            plural(errors),
            plural(warnings),
            plural(infos)
        );
        if !self.programs.is_empty() {
            let count = self.programs.len();
            let errors: usize = self.programs.values().map(|p| p.errors).sum();
            let warnings: usize = self.programs.values().map(|p| p.warnings).sum();
            text.push_str(&format!(
                "; linked {count} program{}: {errors} error{}, {warnings} warning{}",
                plural(count),
                plural(errors),
                plural(warnings)
            ));
        }
        text
    }
}

fn state(
    name: String,
    bytes: Vec<u8>,
    included: HashSet<PathBuf>,
    reports: &[FileReport],
) -> FileState {
    let summary = crate::report::summarize(reports);
    let mut lines = Vec::new();
    for report in reports {
        for diagnostic in &report.diagnostics {
            let (start, _) = crate::report::span_range(report, diagnostic.span);
            let shown = format!(
                "{}:{}:{}: {}[{}]: {}",
                crate::report::escape_controls(&crate::report::span_path(report, diagnostic.span)),
                start.line,
                start.column,
                diagnostic.severity.name(),
                diagnostic.rule.code,
                crate::report::escape_controls(&diagnostic.message)
            );
            lines.push(Line {
                key: (
                    crate::report::span_path(report, diagnostic.span),
                    diagnostic.rule.code.to_owned(),
                    diagnostic.message.clone(),
                    report.sources.text(diagnostic.span).to_owned(),
                ),
                shown,
            });
        }
    }
    FileState {
        name,
        bytes,
        included,
        lines,
        errors: summary.errors,
        warnings: summary.warnings,
        infos: summary.infos,
    }
}

/// The lines of `new` that `old` lacks, and those of `old` that `new` lacks,
/// as multisets by key.
fn difference<'a>(old: &'a [Line], new: &'a [Line]) -> (Vec<&'a Line>, Vec<&'a Line>) {
    let mut remaining: Vec<Option<&Line>> = old.iter().map(Some).collect();
    let mut appeared = Vec::new();
    for line in new {
        match remaining
            .iter_mut()
            .find(|slot| slot.is_some_and(|o| o.key == line.key))
        {
            Some(slot) => *slot = None,
            None => appeared.push(line),
        }
    }
    let fixed = remaining.into_iter().flatten().collect();
    (appeared, fixed)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn line(code: &str, message: &str, at: &str) -> Line {
        Line {
            key: ("a.frag".into(), code.into(), message.into(), "x".into()),
            shown: format!("a.frag:{at}: {code} {message}"),
        }
    }

    #[test]
    fn a_moved_diagnostic_is_neither_new_nor_fixed() {
        let old = [line("GL0001", "one", "1:1"), line("GL0002", "two", "2:1")];
        let new = [
            line("GL0001", "one", "5:1"),
            line("GL0003", "three", "6:1"),
            line("GL0003", "three", "7:1"),
        ];
        let (appeared, fixed) = difference(&old, &new);
        assert_eq!(appeared.len(), 2);
        assert!(appeared.iter().all(|l| l.key.1 == "GL0003"));
        assert_eq!(fixed.len(), 1);
        assert_eq!(fixed[0].key.1, "GL0002");
    }
}
