//! `--cross-check` on `check` and `link`, and `glint disagreements`: runs the
//! oracles of `crate::oracle` over what glint checked, attaches their reports,
//! adds an `oracle-disagreement` diagnostic where they disagree, and ends the
//! run with a summary table.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Duration;

use clap::Args;

use super::{collect_inputs, run_parallel, settings, CommonArgs, ListFormat, ToolError};
use crate::link::LinkReport;
use crate::lint::{check_source, FileReport, Settings, Verdict};
use crate::oracle::gl::{self, DriverInfo, GlJob};
use crate::oracle::{
    glslang, OracleKind, OracleOptions, OracleReport, OracleShader, OracleVerdict,
};
use crate::report::{self, CrossCheckView, Disagreement};
use crate::sema::version::VersionSource;
use crate::syntax::Stage;

/// The naga crate's version, as locked in `Cargo.toml`.
const NAGA_VERSION: &str = "31";

#[derive(Args, Debug, Clone, Default)]
pub struct CrossCheckArgs {
    /// Also compile with other tools and report where they disagree with glint:
    /// `glslang` (`glslangValidator`, or the program `$GLINT_GLSLANG` names),
    /// `gl` (the OpenGL driver, through EGL) and `naga` (GLSL 4.40-4.60 core).
    #[arg(long, value_delimiter = ',', value_name = "ORACLES")]
    pub cross_check: Vec<String>,
    /// Seconds an oracle may take per call (a batch of shaders, or a program)
    /// before it is killed and the call reported as a timeout (default 20).
    #[arg(long, value_name = "SECONDS")]
    pub oracle_timeout: Option<f64>,
}

/// The oracles a run asked for, checked to be usable.
#[derive(Debug, Clone)]
pub struct Requested {
    pub oracles: Vec<OracleKind>,
    pub options: OracleOptions,
    /// Each oracle's name and version line.
    pub tools: Vec<(OracleKind, String)>,
    /// The GL driver, under `gl`.
    pub driver: Option<DriverInfo>,
}

/// The oracles of `--cross-check`, or `None` when it is absent. An unknown or
/// missing tool is a usage error (exit 2) naming what to install.
pub fn requested(args: &CrossCheckArgs) -> Result<Option<Requested>, ToolError> {
    if args.cross_check.is_empty() {
        return Ok(None);
    }
    let mut options = OracleOptions::default();
    if let Some(seconds) = args.oracle_timeout {
        if !(seconds.is_finite() && seconds > 0.0) {
            return Err(ToolError::Usage(format!(
                "`--oracle-timeout {seconds}`: the timeout must be a positive number of seconds"
            )));
        }
        options.timeout = Duration::from_secs_f64(seconds);
    }
    let mut oracles = Vec::new();
    let mut tools = Vec::new();
    let mut driver = None;
    for word in &args.cross_check {
        let oracle = OracleKind::parse(word).ok_or_else(|| {
            ToolError::Usage(format!(
                "`{word}` is not an oracle (available: glslang, gl, naga)"
            ))
        })?;
        if oracles.contains(&oracle) {
            continue;
        }
        let version = match oracle {
            OracleKind::Glslang => glslang::version(&options).map_err(|why| {
                ToolError::Usage(format!(
                    "`--cross-check glslang` needs `glslangValidator` ({why}): install the package `glslang-tools`, or set `GLINT_GLSLANG` to its path"
                ))
            })?,
            OracleKind::Gl => {
                let info = gl::probe(&options).map_err(|why| {
                    ToolError::Usage(format!(
                        "`--cross-check gl` cannot reach an OpenGL driver ({why}): install `libegl1 libegl-mesa0 libgl1-mesa-dri`, or your GPU's EGL driver"
                    ))
                })?;
                let line = format!(
                    "GL_RENDERER {}; GL_VERSION {}; GL_SHADING_LANGUAGE_VERSION {}",
                    info.renderer, info.version, info.glsl_version
                );
                driver = Some(info);
                line
            }
            OracleKind::Naga => format!("naga {} (in-process)", NAGA_VERSION),
        };
        oracles.push(oracle);
        tools.push((oracle, version));
    }
    Ok(Some(Requested {
        oracles,
        options,
        tools,
        driver,
    }))
}

/// What the oracles said: one list of reports per file report and per program, in order.
pub struct CrossCheck {
    pub requested: Requested,
    pub files: Vec<Vec<OracleReport>>,
    pub programs: Vec<Vec<OracleReport>>,
}

impl CrossCheck {
    pub fn view(&self) -> CrossCheckView<'_> {
        CrossCheckView {
            tools: &self.requested.tools,
            driver: self.requested.driver.as_ref(),
            files: &self.files,
            programs: &self.programs,
        }
    }
}

/// How glint read a file, as an oracle needs it.
fn shader_of(report: &FileReport, settings: &Settings) -> OracleShader {
    let is_file = report.path.as_os_str() != "<stdin>";
    OracleShader {
        path: report.path.clone(),
        text: (!is_file).then(|| report.sources.main().text.clone()),
        stage: report.stage,
        version: report.version,
        has_version_directive: report.version.source == VersionSource::Directive,
        defines: settings.defines.clone(),
        include_roots: settings.include_roots.clone(),
        vulkan: settings.vulkan,
    }
}

/// A program's shader, read again (a link report keeps only the paths).
fn program_shader(path: &Path, settings: &Settings) -> OracleShader {
    let text = String::from_utf8_lossy(&std::fs::read(path).unwrap_or_default()).into_owned();
    let scan = crate::syntax::directives::scan(0, &text);
    let version = crate::lint::engine::resolve_version(&scan, settings);
    OracleShader {
        path: path.to_path_buf(),
        text: None,
        stage: Stage::from_path(path),
        version,
        has_version_directive: version.source == VersionSource::Directive,
        defines: settings.defines.clone(),
        include_roots: settings.include_roots.clone(),
        vulkan: settings.vulkan,
    }
}

/// Links programs whose files were written to disk (the results of `glint
/// migrate`, in a scratch folder) with the linking oracles requested
/// (`glslang`, `gl`; `naga` does not link). Per program, the first rejection
/// as `oracle: message`, or `None` when no oracle rejected it.
pub fn link_files(
    requested: &Requested,
    settings: &Settings,
    programs: &[Vec<PathBuf>],
) -> Vec<Option<String>> {
    let mut verdicts: Vec<Option<String>> = vec![None; programs.len()];
    let rejection = |report: &OracleReport| {
        (report.verdict == OracleVerdict::Reject).then(|| {
            let first = report
                .first_error()
                .map_or("rejected".to_owned(), |m| m.text.clone());
            format!("{}: {first}", report.oracle.name())
        })
    };
    for &oracle in &requested.oracles {
        let reports: Vec<OracleReport> = match oracle {
            OracleKind::Naga => continue,
            OracleKind::Glslang => programs
                .iter()
                .map(|files| {
                    let shaders: Vec<OracleShader> =
                        files.iter().map(|f| program_shader(f, settings)).collect();
                    glslang::check_program(&shaders, &requested.options)
                })
                .collect(),
            OracleKind::Gl => {
                let jobs: Vec<GlJob> = programs
                    .iter()
                    .map(|files| GlJob {
                        shaders: files.iter().map(|f| program_shader(f, settings)).collect(),
                        link: true,
                    })
                    .collect();
                gl::check(&jobs, &requested.options).1
            }
        };
        for (verdict, report) in verdicts.iter_mut().zip(&reports) {
            if verdict.is_none() {
                *verdict = rejection(report);
            }
        }
    }
    verdicts
}

/// Runs the oracles over the checked files and linked programs, and adds the
/// disagreement diagnostics to their reports.
pub fn run(
    requested: Requested,
    settings: &Settings,
    reports: &mut [FileReport],
    links: &mut [LinkReport],
    threads: Option<usize>,
) -> CrossCheck {
    let mut files: Vec<Vec<OracleReport>> = vec![Vec::new(); reports.len()];
    let mut programs: Vec<Vec<OracleReport>> = vec![Vec::new(); links.len()];
    for &oracle in &requested.oracles {
        match oracle {
            OracleKind::Glslang => {
                let shaders: Vec<OracleShader> =
                    reports.iter().map(|r| shader_of(r, settings)).collect();
                let batches = glslang::plan_batches(&shaders, &requested.options);
                let results = run_parallel(&batches, threads, |batch| {
                    let members: Vec<&OracleShader> = batch.iter().map(|&i| &shaders[i]).collect();
                    glslang::check_batch(&members, &requested.options)
                });
                for (batch, results) in batches.iter().zip(results) {
                    for (&index, result) in batch.iter().zip(results) {
                        files[index].push(result);
                    }
                }
                // A combined-stage file is compiled under macros glslang is not told.
                for (index, report) in reports.iter().enumerate() {
                    if report.stage_macro.is_some() {
                        if let Some(last) = files[index].last_mut() {
                            *last = OracleReport {
                                oracle,
                                verdict: OracleVerdict::NotApplicable,
                                messages: Vec::new(),
                                time_ms: 0.0,
                                detail: Some(
                                    "combined-stage files and permutations are not cross-checked"
                                        .into(),
                                ),
                            };
                        }
                    }
                }
                let linked = run_parallel(links, threads, |link| {
                    let shaders: Vec<OracleShader> = link
                        .files
                        .iter()
                        .map(|f| program_shader(f, settings))
                        .collect();
                    glslang::check_program(&shaders, &requested.options)
                });
                for (index, result) in linked.into_iter().enumerate() {
                    programs[index].push(result);
                }
            }
            OracleKind::Naga => {
                let results = run_parallel(reports, threads, |report| {
                    crate::oracle::naga::check(&shader_of(report, settings))
                });
                for (index, result) in results.into_iter().enumerate() {
                    files[index].push(result);
                }
            }
            OracleKind::Gl => {
                let mut jobs = Vec::new();
                let mut owners = Vec::new();
                for (index, report) in reports.iter().enumerate() {
                    let why = if settings.vulkan {
                        Some("the shaders are compiled for Vulkan, which an OpenGL driver does not take")
                    } else if report.stage.is_none() {
                        Some("the shader's stage is unknown")
                    } else if report.path.as_os_str() == "<stdin>" {
                        Some("stdin is not given to the GL driver")
                    } else if report.stage_macro.is_some() {
                        Some("combined-stage files and permutations are not cross-checked")
                    } else if report.version.source != VersionSource::Directive
                        && (report.version.number, report.version.profile)
                            != (110, crate::sema::version::Profile::Compatibility)
                    {
                        // A driver reads a file without `#version` as 1.10.
                        Some("the file has no `#version`, and a driver would read it as 1.10, not as the configured default")
                    } else {
                        None
                    };
                    if let Some(why) = why {
                        files[index].push(OracleReport {
                            oracle,
                            verdict: OracleVerdict::NotApplicable,
                            messages: Vec::new(),
                            time_ms: 0.0,
                            detail: Some(why.into()),
                        });
                        continue;
                    }
                    owners.push(Some(index));
                    jobs.push(GlJob {
                        shaders: vec![shader_of(report, settings)],
                        link: false,
                    });
                }
                for link in links.iter() {
                    owners.push(None);
                    jobs.push(GlJob {
                        shaders: link
                            .files
                            .iter()
                            .map(|f| program_shader(f, settings))
                            .collect(),
                        link: true,
                    });
                }
                let chunks: Vec<&[GlJob]> = jobs.chunks(requested.options.batch.max(1)).collect();
                let results = run_parallel(&chunks, threads, |chunk| {
                    gl::check(chunk, &requested.options).1
                });
                let mut program = 0;
                for (owner, result) in owners.into_iter().zip(results.into_iter().flatten()) {
                    match owner {
                        Some(index) => files[index].push(result),
                        None => {
                            programs[program].push(result);
                            program += 1;
                        }
                    }
                }
            }
        }
    }
    for (report, oracles) in reports.iter_mut().zip(&files) {
        let added = crate::lint::cross_check_file(report, oracles, settings);
        if !added.is_empty() {
            report.diagnostics.extend(added);
            report
                .diagnostics
                .sort_by_key(|d| (d.span.file, d.span.start));
        }
    }
    for (link, oracles) in links.iter_mut().zip(&programs) {
        let added = crate::lint::cross_check_program(&link.report, oracles, settings);
        if !added.is_empty() {
            let name = link.name.clone();
            link.report
                .diagnostics
                .extend(added.into_iter().map(|mut d| {
                    d.notes.insert(0, format!("in the program `{name}`"));
                    d
                }));
            link.report
                .diagnostics
                .sort_by_key(|d| (d.span.file, d.span.start));
        }
    }
    CrossCheck {
        requested,
        files,
        programs,
    }
}

/// Every disagreement of the run, files first, then programs.
pub fn disagreements<'a>(
    cross: &'a CrossCheck,
    reports: &'a [FileReport],
    links: &'a [LinkReport],
) -> Vec<Disagreement<'a>> {
    let mut out = Vec::new();
    for (report, oracles) in reports.iter().zip(&cross.files) {
        for oracle in oracles {
            if crate::lint::file_disagrees(report, oracle) {
                out.push(Disagreement {
                    kind: if report.verdict == Verdict::Reject {
                        format!("glint rejects, {} accepts", oracle.oracle.name())
                    } else {
                        format!("{} rejects, glint accepts", oracle.oracle.name())
                    },
                    name: report::display_path(&report.path),
                    report,
                    oracle,
                    program: false,
                });
            }
        }
    }
    for (link, oracles) in links.iter().zip(&cross.programs) {
        for oracle in oracles {
            if crate::lint::program_disagrees(&link.report, oracle) {
                out.push(Disagreement {
                    kind: if oracle.verdict == OracleVerdict::Accept {
                        format!("glint does not link, {} links", oracle.oracle.name())
                    } else {
                        format!("{} does not link, glint links", oracle.oracle.name())
                    },
                    name: link.name.clone(),
                    report: &link.report,
                    oracle,
                    program: true,
                });
            }
        }
    }
    out.sort_by(|a, b| (&a.kind, &a.name).cmp(&(&b.kind, &b.name)));
    out
}

/// The table that ends a cross-checked run: per oracle, how many shaders and
/// programs it agreed on, disagreed on, or could not judge, and its time.
pub fn summary_table(cross: &CrossCheck, reports: &[FileReport], links: &[LinkReport]) -> String {
    let mut out = String::from(
        "cross-check  kind      checked  agree  disagree  timeout  failed  n/a  time\n",
    );
    for (oracle, version) in &cross.requested.tools {
        let rows = [
            (
                "shaders",
                count(reports.iter().zip(&cross.files), *oracle, |r, o| {
                    crate::lint::file_disagrees(r, o)
                }),
            ),
            (
                "programs",
                count(
                    links.iter().map(|l| &l.report).zip(&cross.programs),
                    *oracle,
                    crate::lint::program_disagrees,
                ),
            ),
        ];
        for (kind, tally) in rows {
            if tally.checked == 0 {
                continue;
            }
            out.push_str(&format!(
                "{:<12} {:<9} {:>7}  {:>5}  {:>8}  {:>7}  {:>6}  {:>3}  {:.0} ms\n",
                oracle.name(),
                kind,
                tally.checked,
                tally.agree,
                tally.disagree,
                tally.timeout,
                tally.failed,
                tally.not_applicable,
                tally.time_ms
            ));
        }
        out.push_str(&format!("{:<12} {version}\n", ""));
    }
    out
}

#[derive(Default)]
struct Tally {
    checked: usize,
    agree: usize,
    disagree: usize,
    timeout: usize,
    failed: usize,
    not_applicable: usize,
    time_ms: f64,
}

fn count<'a>(
    pairs: impl Iterator<Item = (&'a FileReport, &'a Vec<OracleReport>)>,
    oracle: OracleKind,
    disagrees: impl Fn(&FileReport, &OracleReport) -> bool,
) -> Tally {
    let mut tally = Tally::default();
    for (report, reports) in pairs {
        for result in reports.iter().filter(|r| r.oracle == oracle) {
            tally.checked += 1;
            tally.time_ms += result.time_ms;
            match result.verdict {
                OracleVerdict::Timeout => tally.timeout += 1,
                OracleVerdict::Failed => tally.failed += 1,
                OracleVerdict::NotApplicable => tally.not_applicable += 1,
                _ if disagrees(report, result) => tally.disagree += 1,
                _ => tally.agree += 1,
            }
        }
    }
    tally
}

/// `glint disagreements PATHS`: only the files (and configured programs) on
/// which glint and the oracles disagree, grouped by kind. Exit 1 when there is any.
pub fn disagreements_command(
    paths: &[PathBuf],
    format: ListFormat,
    cross_check: &CrossCheckArgs,
    common: &CommonArgs,
) -> Result<ExitCode, ToolError> {
    let (settings, config_path) = settings(common)?;
    let mut args = cross_check.clone();
    if args.cross_check.is_empty() {
        args.cross_check = vec!["glslang".into()];
    }
    let requested = requested(&args)?.expect("an oracle is always requested");
    let inputs = collect_inputs(paths, None, false)?;
    let mut reports: Vec<FileReport> = run_parallel(&inputs, None, |i| check_source(i, &settings))
        .into_iter()
        .flatten()
        .collect();
    reports.sort_by(|a, b| {
        (&a.path, a.stage, &a.stage_macro).cmp(&(&b.path, b.stage, &b.stage_macro))
    });
    // The config's programs whose files are all among the inputs.
    let checked: std::collections::HashSet<PathBuf> = inputs
        .iter()
        .map(|i| super::programs::normal(&i.path))
        .collect();
    let programs: Vec<_> = super::configured_programs(config_path.as_deref(), None)?
        .into_iter()
        .filter(|p| {
            p.files
                .iter()
                .all(|f| checked.contains(&super::programs::normal(f)))
        })
        .collect();
    let mut links = if programs.is_empty() {
        Vec::new()
    } else {
        super::link_variants(&programs, &settings, None)?.0
    };
    let cross = run(requested, &settings, &mut reports, &mut links, None);
    let found = disagreements(&cross, &reports, &links);
    let mut stdout = std::io::stdout().lock();
    if format == ListFormat::Json {
        let _ = write!(
            stdout,
            "{}",
            report::render_disagreements_json(&found, reports.len(), links.len(), &cross.view())
        );
    } else {
        let mut kind = None;
        for item in &found {
            if kind != Some(&item.kind) {
                let members = found.iter().filter(|f| f.kind == item.kind).count();
                let _ = writeln!(stdout, "{} ({members}):", item.kind);
                kind = Some(&item.kind);
            }
            let _ = writeln!(stdout, "  {}", item.name);
            let ours = item
                .report
                .diagnostics
                .iter()
                .find(|d| d.rule.category.is_spec_error());
            if let Some(ours) = ours {
                let (start, _) = report::span_range(item.report, ours.span);
                let _ = writeln!(
                    stdout,
                    "    glint: {}:{}: {} ({})",
                    report::span_path(item.report, ours.span),
                    start.line,
                    ours.message,
                    ours.rule.code
                );
            }
            if let Some(theirs) = item.oracle.first_error() {
                let position = theirs.line.map_or(String::new(), |l| format!("{l}: "));
                let _ = writeln!(
                    stdout,
                    "    {}: {position}{}",
                    item.oracle.oracle.name(),
                    theirs.text
                );
            }
        }
        let _ = write!(stdout, "{}", summary_table(&cross, &reports, &links));
    }
    Ok(if found.is_empty() {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}

/// `glint translate --to wgsl|spirv FILE`: naga's translation of a shader it
/// reads (GLSL 4.40 to 4.60 core; vertex, fragment or compute).
pub fn translate_command(
    file: &Path,
    to: &str,
    output: Option<&Path>,
    common: &CommonArgs,
) -> Result<ExitCode, ToolError> {
    let target = match to {
        "wgsl" => crate::oracle::naga::Target::Wgsl,
        "spirv" | "spv" => crate::oracle::naga::Target::Spirv,
        other => {
            return Err(ToolError::Usage(format!(
                "`{other}` is not a translation target (wgsl or spirv)"
            )))
        }
    };
    let (settings, _) = settings(common)?;
    let inputs = collect_inputs(&[file.to_path_buf()], None, false)?;
    let input = inputs
        .first()
        .ok_or_else(|| ToolError::Io(format!("cannot read `{}`", file.display())))?;
    let report = check_source(input, &settings)
        .into_iter()
        .next()
        .ok_or_else(|| ToolError::Io(format!("cannot check `{}`", file.display())))?;
    let bytes = crate::oracle::naga::translate(&shader_of(&report, &settings), target)
        .map_err(|why| ToolError::Usage(format!("cannot translate `{}`: {why}", file.display())))?;
    match output {
        Some(path) => crate::fix::write::write_output(path, &bytes, Default::default())
            .map_err(|e| ToolError::Io(format!("cannot write `{}`: {e}", path.display())))?,
        None => {
            let mut stdout = std::io::stdout().lock();
            stdout
                .write_all(&bytes)
                .map_err(|e| ToolError::Io(format!("cannot write the translation: {e}")))?;
        }
    }
    Ok(ExitCode::SUCCESS)
}
