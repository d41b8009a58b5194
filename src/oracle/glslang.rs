//! glslang (`glslangValidator` from the Khronos reference compiler) as an oracle.
//!
//! Each shader is compiled with its stage given (`-S`), with all errors
//! (`-C`), and, when the file has no `#version`, with the version glint
//! resolved (`-d` and `--glsl-version`): glslang would otherwise compile it as
//! ES 1.00. Shaders with the same flags share a process, because glslang's
//! start-up is a large part of its time; a batch whose output cannot be split
//! by file, or that times out, is run again one shader at a time. Programs
//! are linked with `-l`.
//!
//! The output is one header line per file (its path, as given) followed by
//! `ERROR: 0:LINE: 'token' : message` and `WARNING: ...` lines; link errors
//! (`ERROR: Linking fragment stage: ...`) may continue on indented lines.
//! Exit codes: 0 accepted, 1 usage or I/O error, 2 a compile error, 3 a link error.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

use super::process::{run_with_timeout, ProcessError};
use super::{
    MessageSeverity, OracleKind, OracleMessage, OracleOptions, OracleReport, OracleShader,
    OracleVerdict,
};
use crate::sema::version::Profile;
use crate::syntax::Stage;

const ORACLE: OracleKind = OracleKind::Glslang;

/// glslang's version line (`Glslang Version: ...`), or why it cannot be run.
pub fn version(options: &OracleOptions) -> Result<String, String> {
    let finished = run_with_timeout(
        Command::new(&options.glslang).arg("--version"),
        options.timeout,
    )
    .map_err(|e| e.to_string())?;
    if finished.code != Some(0) {
        return Err(format!(
            "`{} --version` exited with {:?}",
            options.glslang.display(),
            finished.code
        ));
    }
    Ok(finished
        .stdout
        .lines()
        .next()
        .unwrap_or("glslang")
        .trim()
        .to_owned())
}

fn stage_word(stage: Stage) -> &'static str {
    match stage {
        Stage::Vertex => "vert",
        Stage::TessControl => "tesc",
        Stage::TessEvaluation => "tese",
        Stage::Geometry => "geom",
        Stage::Fragment => "frag",
        Stage::Compute => "comp",
    }
}

/// The flags that tell glslang the version of a shader without `#version`.
fn version_flags(shader: &OracleShader) -> Vec<String> {
    if shader.has_version_directive {
        return Vec::new();
    }
    let version = shader.version;
    match (version.number, version.profile) {
        // glslang's own default.
        (100, Profile::Es) => Vec::new(),
        (number, Profile::Es) => vec!["--glsl-version".into(), format!("{number}es")],
        (110, _) => vec!["-d".into()],
        (number, _) => vec!["-d".into(), "--glsl-version".into(), number.to_string()],
    }
}

/// The flags every shader of a batch must share.
fn shared_flags(shader: &OracleShader) -> Option<Vec<String>> {
    let stage = shader.stage?;
    let mut flags = vec![
        "-C".to_owned(),
        "-S".to_owned(),
        stage_word(stage).to_owned(),
    ];
    flags.extend(version_flags(shader));
    flags.extend(define_flags(shader));
    Some(flags)
}

fn define_flags(shader: &OracleShader) -> Vec<String> {
    let mut flags = Vec::new();
    if shader.vulkan {
        flags.extend(["--target-env".to_owned(), "vulkan1.0".to_owned()]);
    }
    for (name, value) in &shader.defines {
        flags.push(match value {
            Some(value) => format!("-D{name}={value}"),
            None => format!("-D{name}"),
        });
    }
    for root in &shader.include_roots {
        flags.push(format!("-I{}", absolute(root).display()));
    }
    // glslang sees the staged link (see [`Staged`]), whose folder is not the
    // file's: the file's own folder comes last, which glslang searches first.
    let own = absolute(&shader.path);
    if shader.text.is_none() {
        if let Some(folder) = own.parent() {
            flags.push(format!("-I{}", folder.display()));
        }
    }
    flags
}

/// Groups shaders that can share a glslang process: same flags, at most
/// `options.batch` each. Shaders glslang cannot take get no batch (see [`check_batch`]).
pub fn plan_batches(shaders: &[OracleShader], options: &OracleOptions) -> Vec<Vec<usize>> {
    let mut groups: BTreeMap<Vec<String>, Vec<usize>> = BTreeMap::new();
    for (index, shader) in shaders.iter().enumerate() {
        let key = shared_flags(shader).unwrap_or_default();
        groups.entry(key).or_default().push(index);
    }
    let mut batches = Vec::new();
    for (key, members) in groups {
        if key.is_empty() {
            batches.extend(members.into_iter().map(|m| vec![m]));
            continue;
        }
        for chunk in members.chunks(options.batch.max(1)) {
            batches.push(chunk.to_vec());
        }
    }
    batches
}

/// Compiles the shaders of one batch (from [`plan_batches`]); one report per shader, in order.
pub fn check_batch(shaders: &[&OracleShader], options: &OracleOptions) -> Vec<OracleReport> {
    let Some(first) = shaders.first() else {
        return Vec::new();
    };
    let Some(flags) = shared_flags(first) else {
        return shaders
            .iter()
            .map(|_| {
                OracleReport::undecided(
                    ORACLE,
                    OracleVerdict::NotApplicable,
                    "the shader's stage is unknown",
                )
            })
            .collect();
    };
    let staged = match Staged::new(shaders.iter().copied()) {
        Ok(staged) => staged,
        Err(error) => {
            return shaders
                .iter()
                .map(|_| OracleReport::undecided(ORACLE, OracleVerdict::Failed, error.clone()))
                .collect()
        }
    };
    let start = Instant::now();
    let result = run_with_timeout(
        Command::new(&options.glslang)
            .args(&flags)
            .args(&staged.paths),
        options.timeout,
    );
    let elapsed = start.elapsed().as_secs_f64() * 1000.0;
    let finished = match result {
        Ok(finished) => finished,
        Err(_) if shaders.len() > 1 => return retry_alone(shaders, options),
        Err(error) => {
            let verdict = match error {
                ProcessError::Timeout { .. } => OracleVerdict::Timeout,
                ProcessError::Spawn { .. } => OracleVerdict::Failed,
            };
            let mut report = OracleReport::undecided(ORACLE, verdict, error.to_string());
            report.time_ms = elapsed;
            return vec![report];
        }
    };
    if !matches!(finished.code, Some(0 | 2 | 3)) {
        if shaders.len() > 1 {
            return retry_alone(shaders, options);
        }
        let mut report = OracleReport::undecided(
            ORACLE,
            OracleVerdict::Failed,
            failure_detail(finished.code, &finished.stdout, &finished.stderr),
        );
        report.time_ms = elapsed;
        return vec![report];
    }
    let sections = split_by_file(&finished.stdout, &staged.paths);
    drop(staged);
    let any_error = sections
        .iter()
        .flatten()
        .any(|m| m.severity == MessageSeverity::Error);
    // A failing exit with no error to show is output we did not understand.
    if finished.code == Some(2) && !any_error {
        if shaders.len() > 1 {
            return retry_alone(shaders, options);
        }
        return vec![OracleReport::undecided(
            ORACLE,
            OracleVerdict::Failed,
            failure_detail(finished.code, &finished.stdout, &finished.stderr),
        )];
    }
    let share = elapsed / shaders.len() as f64;
    sections
        .into_iter()
        .zip(shaders)
        .map(|(messages, shader)| compile_report(messages, &shader.path, share))
        .collect()
}

fn retry_alone(shaders: &[&OracleShader], options: &OracleOptions) -> Vec<OracleReport> {
    shaders
        .iter()
        .flat_map(|shader| check_batch(std::slice::from_ref(shader), options))
        .collect()
}

fn failure_detail(code: Option<i32>, stdout: &str, stderr: &str) -> String {
    let said = stderr
        .lines()
        .chain(stdout.lines())
        .map(str::trim)
        .find(|l| !l.is_empty())
        .unwrap_or("no output");
    match code {
        Some(code) => format!("glslang exited with {code}: {said}"),
        None => format!("glslang was killed by a signal: {said}"),
    }
}

/// A shader's compile verdict: its compile errors. A link error of the
/// shader alone (a stage without `main`) belongs to the program.
fn compile_report(messages: Vec<RawMessage>, path: &Path, time_ms: f64) -> OracleReport {
    let rejects = messages
        .iter()
        .any(|m| m.severity == MessageSeverity::Error && !m.is_link());
    OracleReport {
        oracle: ORACLE,
        verdict: if rejects {
            OracleVerdict::Reject
        } else {
            OracleVerdict::Accept
        },
        messages: messages.into_iter().map(|m| m.mapped(path)).collect(),
        time_ms,
        detail: None,
    }
}

/// Links the shaders as one program (`-l`). glslang takes each file's stage
/// from its extension, so a program whose files lack stage extensions is not linked.
pub fn check_program(shaders: &[OracleShader], options: &OracleOptions) -> OracleReport {
    for shader in shaders {
        let from_name = Stage::from_path(&shader.path);
        if shader.stage.is_none() || from_name != shader.stage || shader.text.is_some() {
            return OracleReport::undecided(
                ORACLE,
                OracleVerdict::NotApplicable,
                format!(
                    "glslang links files by their stage extension, and `{}` has none",
                    shader.path.display()
                ),
            );
        }
    }
    let mut flags = vec!["-C".to_owned(), "-l".to_owned()];
    if let Some(first) = shaders.first() {
        // glslang has one set of version flags per run.
        flags.extend(version_flags(first));
        flags.extend(define_flags(first));
    }
    let staged = match Staged::new(shaders.iter()) {
        Ok(staged) => staged,
        Err(error) => return OracleReport::undecided(ORACLE, OracleVerdict::Failed, error),
    };
    let result = run_with_timeout(
        Command::new(&options.glslang)
            .args(&flags)
            .args(&staged.paths),
        options.timeout,
    );
    let finished = match result {
        Ok(finished) => finished,
        Err(error) => {
            let verdict = match error {
                ProcessError::Timeout { .. } => OracleVerdict::Timeout,
                ProcessError::Spawn { .. } => OracleVerdict::Failed,
            };
            let mut report = OracleReport::undecided(ORACLE, verdict, error.to_string());
            report.time_ms = options.timeout.as_secs_f64() * 1000.0;
            return report;
        }
    };
    let time_ms = finished.elapsed.as_secs_f64() * 1000.0;
    if !matches!(finished.code, Some(0 | 2 | 3)) {
        let mut report = OracleReport::undecided(
            ORACLE,
            OracleVerdict::Failed,
            failure_detail(finished.code, &finished.stdout, &finished.stderr),
        );
        report.time_ms = time_ms;
        return report;
    }
    let mut messages = Vec::new();
    let mut rejects = finished.code != Some(0);
    let sections = split_by_file(&finished.stdout, &staged.paths);
    drop(staged);
    for (section, path) in sections.into_iter().zip(shaders.iter().map(|s| &s.path)) {
        for message in section {
            rejects |= message.severity == MessageSeverity::Error;
            if message.is_link() {
                messages.push(OracleMessage {
                    file: None,
                    ..message.mapped(path)
                });
            } else {
                messages.push(message.mapped(path));
            }
        }
    }
    OracleReport {
        oracle: ORACLE,
        verdict: if rejects {
            OracleVerdict::Reject
        } else {
            OracleVerdict::Accept
        },
        messages,
        time_ms,
        detail: None,
    }
}

/// `path` made absolute against the working directory (oracles run in a
/// private folder of their own).
fn absolute(path: &Path) -> PathBuf {
    if path.is_absolute() {
        return path.to_path_buf();
    }
    std::env::current_dir()
        .map(|cwd| cwd.join(path))
        .unwrap_or_else(|_| path.to_path_buf())
}

/// The files of one glslang invocation, under names of glint's own making in
/// a private folder (mode 0700, an unpredictable name, removed when dropped):
/// `glint-staged-N.EXT` for the invocation's Nth shader, a symbolic link to
/// the file (or the text of stdin, written out). glslang prints these names
/// as its per-file headers, so its output maps to files by position in the
/// invocation, whatever the user's names hold (newlines, tabs, a leading
/// `-`, another file's name).
struct Staged {
    paths: Vec<PathBuf>,
    _dir: tempfile::TempDir,
}

impl Staged {
    fn new<'a>(shaders: impl Iterator<Item = &'a OracleShader>) -> Result<Staged, String> {
        let dir = super::process::private_dir()
            .map_err(|e| format!("cannot make a private folder for glslang: {e}"))?;
        let mut paths = Vec::new();
        for (index, shader) in shaders.enumerate() {
            let extension = shader.stage.map_or("glsl", stage_word);
            let path = dir.path().join(format!("glint-staged-{index}.{extension}"));
            match &shader.text {
                Some(text) => std::fs::write(&path, text)
                    .map_err(|e| format!("cannot stage stdin for glslang: {e}"))?,
                None => std::os::unix::fs::symlink(absolute(&shader.path), &path)
                    .map_err(|e| format!("cannot stage a file for glslang: {e}"))?,
            }
            paths.push(path);
        }
        Ok(Staged { paths, _dir: dir })
    }
}

/// A message as glslang printed it, before it is mapped to our file.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct RawMessage {
    pub severity: MessageSeverity,
    /// The source-string part of the position: `0` for the file itself, or an
    /// included file's name.
    pub source: Option<String>,
    pub line: Option<u32>,
    pub text: String,
}

impl RawMessage {
    fn is_link(&self) -> bool {
        self.line.is_none() && self.text.starts_with("Linking ")
    }

    fn mapped(self, path: &Path) -> OracleMessage {
        let file = match self.source.as_deref() {
            None | Some("0") => path.to_path_buf(),
            Some(included) => path
                .parent()
                .map(|p| p.join(included))
                .unwrap_or_else(|| PathBuf::from(included)),
        };
        OracleMessage {
            severity: self.severity,
            file: Some(file),
            line: self.line,
            text: self.text,
        }
    }
}

/// Splits glslang's output into one list of messages per input file. A file's
/// messages follow a line holding its path; a single file may have no such
/// line. Lines before any header go to the first file.
pub fn split_by_file(output: &str, paths: &[PathBuf]) -> Vec<Vec<RawMessage>> {
    let mut sections: Vec<Vec<RawMessage>> = vec![Vec::new(); paths.len()];
    let names: Vec<String> = paths.iter().map(|p| p.display().to_string()).collect();
    let mut current = 0;
    let mut next_header = 0;
    for line in output.lines() {
        // Headers come in input order; a message never looks like the next path.
        if let Some(offset) = names[next_header.min(names.len())..]
            .iter()
            .position(|n| n == line.trim_end())
        {
            current = next_header + offset;
            next_header = current + 1;
            continue;
        }
        if sections.is_empty() {
            break;
        }
        let section = &mut sections[current];
        if line.starts_with([' ', '\t']) && !line.trim().is_empty() {
            if let Some(last) = section.last_mut() {
                last.text = format!("{} {}", last.text.trim_end(), line.trim());
                continue;
            }
        }
        if let Some(message) = parse_line(line) {
            section.push(message);
        }
    }
    sections
}

/// One line of glslang's output: `ERROR: 0:12: 'token' : message`,
/// `WARNING: ...`, `ERROR: Linking vertex stage: ...`. The closing count
/// (`ERROR: 2 compilation errors.  No code generated.`) is not a message.
pub fn parse_line(line: &str) -> Option<RawMessage> {
    let line = line.trim_end();
    let (severity, rest) = if let Some(rest) = line.strip_prefix("ERROR: ") {
        (MessageSeverity::Error, rest)
    } else if let Some(rest) = line.strip_prefix("WARNING: ") {
        (MessageSeverity::Warning, rest)
    } else if let Some(rest) = line.strip_prefix("NOTE: ") {
        (MessageSeverity::Note, rest)
    } else if let Some(rest) = line.strip_prefix("INTERNAL ERROR: ") {
        (MessageSeverity::Error, rest)
    } else {
        return None;
    };
    if severity == MessageSeverity::Error && is_error_count(rest) {
        return None;
    }
    // `SOURCE:LINE: text`, where SOURCE is a string number or a file name.
    if let Some((position, text)) = split_position(rest) {
        return Some(RawMessage {
            severity,
            source: Some(position.0),
            line: Some(position.1),
            text: squeeze(text),
        });
    }
    Some(RawMessage {
        severity,
        source: None,
        line: None,
        text: squeeze(rest),
    })
}

fn is_error_count(rest: &str) -> bool {
    let mut words = rest.split_whitespace();
    words.next().is_some_and(|n| n.parse::<u32>().is_ok())
        && words.next().is_some_and(|w| w == "compilation")
}

fn split_position(rest: &str) -> Option<((String, u32), &str)> {
    let (before, after) = rest.split_once(": ")?;
    let (source, line) = before.rsplit_once(':')?;
    let line: u32 = line.parse().ok()?;
    if source.is_empty() || source.contains(' ') {
        return None;
    }
    Some(((source.to_owned(), line), after))
}

/// glslang pads with double spaces (`'=' :  cannot convert`); one space reads better.
fn squeeze(text: &str) -> String {
    text.split_whitespace().collect::<Vec<_>>().join(" ")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_positioned_error_keeps_its_token_and_line() {
        let message = parse_line(
            "ERROR: 0:9: '=' :  cannot convert from ' const int' to ' global mediump float'",
        )
        .unwrap();
        assert_eq!(message.severity, MessageSeverity::Error);
        assert_eq!(message.source.as_deref(), Some("0"));
        assert_eq!(message.line, Some(9));
        assert_eq!(
            message.text,
            "'=' : cannot convert from ' const int' to ' global mediump float'"
        );
    }

    #[test]
    fn the_error_count_is_not_a_message() {
        assert_eq!(
            parse_line("ERROR: 10 compilation errors.  No code generated."),
            None
        );
    }

    #[test]
    fn an_unpositioned_error_has_no_line() {
        let message = parse_line("ERROR: #version: geometry shaders require es profile with version 310 or non-es profile with version 150 or above").unwrap();
        assert_eq!(message.line, None);
        assert!(message.text.starts_with("#version: geometry shaders"));
    }

    /// A capture under `tests/data/glslang/`: the command on its first line,
    /// glslang's output, and `# exit N` on its last line.
    fn capture(name: &str) -> (Vec<PathBuf>, String, i32) {
        let path = Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("tests/data/glslang")
            .join(format!("{name}.out"));
        let text = std::fs::read_to_string(path).unwrap();
        let mut lines: Vec<&str> = text.lines().collect();
        let command = lines.remove(0).strip_prefix("# glslangValidator ").unwrap();
        let exit = lines.pop().unwrap().strip_prefix("# exit ").unwrap();
        let mut paths = Vec::new();
        let mut words = command.split_whitespace();
        while let Some(word) = words.next() {
            if word == "-S" || word == "--glsl-version" {
                words.next();
            } else if !word.starts_with('-') {
                paths.push(PathBuf::from(word));
            }
        }
        let mut output = lines.join("\n");
        output.push('\n');
        (paths, output, exit.parse().unwrap())
    }

    fn errors(section: &[RawMessage]) -> usize {
        section
            .iter()
            .filter(|m| m.severity == MessageSeverity::Error)
            .count()
    }

    #[test]
    fn a_batch_splits_by_file_and_each_file_keeps_its_error_count() {
        let (paths, output, exit) = capture("batch-frag");
        assert_eq!(exit, 2);
        let sections = split_by_file(&output, &paths);
        // glslang's own `N compilation errors` line for each file.
        let counts: Vec<usize> = sections.iter().map(|s| errors(s)).collect();
        assert_eq!(counts, [82, 14, 49, 6]);
        assert_eq!(sections[3][0].line, Some(5));
        assert_eq!(sections[3][0].text, "'a' : redefinition");
    }

    #[test]
    fn syntax_errors_of_the_invalid_corpus_map_to_their_lines() {
        let (paths, output, _) = capture("invalid-batch");
        let sections = split_by_file(&output, &paths);
        let lines: Vec<Vec<Option<u32>>> = sections
            .iter()
            .map(|s| s.iter().map(|m| m.line).collect())
            .collect();
        assert_eq!(lines, [vec![Some(9)], vec![Some(9)], vec![Some(3)]]);
        let report = compile_report(sections[2].clone(), &paths[2], 1.0);
        assert_eq!(report.verdict, OracleVerdict::Reject);
        assert_eq!(report.messages[0].file.as_deref(), Some(paths[2].as_path()));
    }

    #[test]
    fn a_link_error_continues_on_an_indented_line() {
        let (paths, output, exit) = capture("phong-link");
        assert_eq!(exit, 3);
        let sections = split_by_file(&output, &paths);
        assert!(sections[0].is_empty());
        assert_eq!(sections[1].len(), 1);
        assert!(sections[1][0].is_link());
        assert_eq!(
            sections[1][0].text,
            "Linking fragment stage: No function definition (body) found: ApplyLight(vf4;vf3;vf3;vf3;f1;"
        );
        // A shader alone is accepted even when its program does not link.
        let report = compile_report(sections[1].clone(), &paths[1], 1.0);
        assert_eq!(report.verdict, OracleVerdict::Accept);
    }

    #[test]
    fn a_clean_single_file_prints_nothing() {
        let (paths, output, exit) = capture("single-clean");
        assert_eq!(exit, 0);
        assert_eq!(split_by_file(&output, &paths), vec![Vec::new()]);
        let (paths, output, _) = capture("no-main");
        assert_eq!(split_by_file(&output, &paths), vec![Vec::new(), Vec::new()]);
    }

    #[test]
    fn the_geometry_shader4_listing_fails_on_its_version() {
        let (paths, output, _) = capture("geometry-shader4");
        let section = &split_by_file(&output, &paths)[0];
        assert_eq!(errors(section), 10);
        assert_eq!(section[0].line, None);
        assert_eq!(section[1].severity, MessageSeverity::Warning);
        assert_eq!(section[1].line, Some(2));
    }
}
