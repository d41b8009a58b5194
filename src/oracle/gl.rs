//! The GL driver as an oracle: compile each shader and link each program on
//! a real OpenGL implementation, through headless EGL (Mesa llvmpipe on CI,
//! the user's driver elsewhere).
//!
//! The driver never runs inside glint: glint starts itself again with the
//! hidden subcommand `__gl-oracle REQUEST` ([`child_main`]), with a timeout, so
//! that a driver that crashes or hangs costs one verdict, not the run. The
//! child loads `libEGL` at run time (no link-time dependency on GL), takes a
//! display from `EGL_PLATFORM_SURFACELESS_MESA`, else the EGL device platform,
//! else the default display, and creates a compatibility context (the highest
//! the driver gives) for compatibility and pre-1.40 shaders and a core 4.5
//! context for the others. `MESA_SHADER_CACHE_DISABLE=true` is set for it:
//! with the cache, Mesa was seen to call a fragment shader compiled because
//! the same text had compiled as a vertex shader.
//!
//! The request and the answer are framed, so that no file name and no driver
//! output can be read as something else: every field is a netstring,
//! `LENGTH:BYTES,`. The request (a file in a private folder) holds per job
//! the fields `compile`|`link`, `core`|`compat`, the shader count, then per
//! shader its stage and its absolute path (raw bytes: any name, newlines and
//! tabs included). The child answers on a descriptor of its own (its stdout
//! is pointed at its stderr before the driver loads, so that a driver that
//! prints cannot break the answer), in records of three fields: `renderer`,
//! `version` and `glsl` (the driver's strings), then per job `start N`,
//! `log N SHADER<TAB>LINE`... and `done N accept|reject`. The parent checks
//! that every record is whole and names the job in progress; the first one
//! that does not ends the child's answer there, and the jobs left go to a new
//! child, so one bad answer never moves a verdict to another job.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;

use super::process::{run_with_timeout, ProcessError};
use super::{
    MessageSeverity, OracleKind, OracleMessage, OracleOptions, OracleReport, OracleShader,
    OracleVerdict,
};
use crate::sema::version::Profile;
use crate::syntax::Stage;

const ORACLE: OracleKind = OracleKind::Gl;

/// The environment variable that makes the child misbehave, for tests:
/// `abort` (a driver crash) or `hang` (a driver that never returns).
pub const CHILD_TEST_HOOK: &str = "GLINT_GL_CHILD_TEST";

/// The driver's own description of itself.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct DriverInfo {
    pub renderer: String,
    pub version: String,
    pub glsl_version: String,
}

/// One call to the driver: a shader compiled alone, or a program linked.
#[derive(Debug, Clone)]
pub struct GlJob {
    pub shaders: Vec<OracleShader>,
    pub link: bool,
}

/// Which context a shader needs.
fn profile_word(shader: &OracleShader) -> &'static str {
    let version = shader.version;
    if version.profile == Profile::Compatibility || version.number < 140 {
        "compat"
    } else {
        "core"
    }
}

fn stage_word(stage: Stage) -> &'static str {
    stage.name()
}

/// Whether the driver can be reached: the child starts, creates its
/// contexts and reports the driver. The error says what to install.
pub fn probe(options: &OracleOptions) -> Result<DriverInfo, String> {
    match run_child(&[], options) {
        Ok((Some(info), _)) => Ok(info),
        Ok((None, _)) => Err("the GL child reported no driver".into()),
        Err(failure) => Err(failure.error.to_string()),
    }
}

#[derive(Debug, thiserror::Error)]
enum ChildError {
    #[error("{0}")]
    Timeout(ProcessError),
    /// The child died in a job (a driver crash): that job's failure.
    #[error("{0}")]
    Crashed(String),
    /// No driver could be reached: every job's failure.
    #[error("no OpenGL through EGL: {0}")]
    NoDriver(String),
}

/// What a child that failed left: the driver it found, the jobs it finished, and why.
struct ChildFailure {
    info: Option<DriverInfo>,
    done: Vec<OracleReport>,
    error: ChildError,
}

/// Compiles or links every job; one report per job, in order, and the
/// driver's description when the child got that far.
pub fn check(jobs: &[GlJob], options: &OracleOptions) -> (Option<DriverInfo>, Vec<OracleReport>) {
    if jobs.is_empty() {
        return (None, Vec::new());
    }
    let failure = match run_child(jobs, options) {
        Ok(result) => return result,
        Err(failure) => failure,
    };
    let ChildFailure {
        info,
        mut done,
        error,
    } = *failure;
    match error {
        ChildError::NoDriver(_) => {
            let detail = error.to_string();
            done.extend(
                jobs[done.len()..].iter().map(|_| {
                    OracleReport::undecided(ORACLE, OracleVerdict::Failed, detail.clone())
                }),
            );
            (info, done)
        }
        // The output of a killed child is lost: each job again, alone.
        ChildError::Timeout(_) if jobs.len() > 1 => {
            let mut reports = Vec::new();
            let mut info = info;
            for job in jobs {
                let (found, mut one) = check(std::slice::from_ref(job), options);
                info = info.or(found);
                reports.append(&mut one);
            }
            (info, reports)
        }
        ChildError::Timeout(ref process) => {
            let mut report =
                OracleReport::undecided(ORACLE, OracleVerdict::Timeout, process.to_string());
            report.time_ms = options.timeout.as_secs_f64() * 1000.0;
            (info, vec![report])
        }
        // The job in progress failed; those after it go to a new child.
        ChildError::Crashed(ref why) => {
            let failed = done.len();
            done.push(OracleReport::undecided(
                ORACLE,
                OracleVerdict::Failed,
                why.clone(),
            ));
            let (found, mut rest) = check(&jobs[failed + 1..], options);
            done.append(&mut rest);
            (info.or(found), done)
        }
    }
}

/// Runs one child over `jobs`.
fn run_child(
    jobs: &[GlJob],
    options: &OracleOptions,
) -> Result<(Option<DriverInfo>, Vec<OracleReport>), Box<ChildFailure>> {
    let fail = |why: String| {
        Box::new(ChildFailure {
            info: None,
            done: Vec::new(),
            error: ChildError::NoDriver(why),
        })
    };
    let scratch = super::process::private_dir().map_err(|e| {
        fail(format!(
            "cannot make a private folder for the GL child: {e}"
        ))
    })?;
    let request_path = scratch.path().join("request");
    std::fs::write(&request_path, encode_request(jobs))
        .map_err(|e| fail(format!("cannot write the GL request: {e}")))?;
    let exe = options
        .glint_exe
        .clone()
        .or_else(|| std::env::current_exe().ok())
        .ok_or_else(|| fail("cannot find glint's own executable".into()))?;
    let start = std::time::Instant::now();
    let finished = run_with_timeout(
        Command::new(exe)
            .arg("__gl-oracle")
            .arg(&request_path)
            .env("MESA_SHADER_CACHE_DISABLE", "true"),
        options.timeout,
    );
    let elapsed = start.elapsed().as_secs_f64() * 1000.0;
    let finished = match finished {
        Ok(finished) => finished,
        Err(error @ ProcessError::Timeout { .. }) => {
            return Err(Box::new(ChildFailure {
                info: None,
                done: Vec::new(),
                error: ChildError::Timeout(error),
            }))
        }
        Err(error) => return Err(fail(error.to_string())),
    };
    let parsed = parse_child_output(&finished.stdout, jobs);
    let share = elapsed / jobs.len() as f64;
    let mut done = parsed.done;
    for report in &mut done {
        report.time_ms = share;
    }
    if finished.code == Some(0) && done.len() == jobs.len() {
        return Ok((parsed.info, done));
    }
    let said = finished
        .stderr
        .lines()
        .rev()
        .find(|l| !l.trim().is_empty())
        .unwrap_or("")
        .trim()
        .to_owned();
    let error = if parsed.info.is_none() {
        ChildError::NoDriver(if said.is_empty() {
            "the GL child ended before it reached a driver".into()
        } else {
            said
        })
    } else {
        ChildError::Crashed(match finished.code {
            Some(code) => format!("the GL child exited with {code} on this shader: {said}"),
            None => "the GL child was killed by a signal on this shader (a driver crash)".into(),
        })
    };
    Err(Box::new(ChildFailure {
        info: parsed.info,
        done,
        error,
    }))
}

/// A fragment shader rendered sample by sample for `glint stress
/// --cross-check gl`: sample `i` is drawn (a triangle that covers the
/// viewport) into pixel `(i % width, i / width)` of an RGBA32F framebuffer
/// with a 32-bit float depth attachment (the depth test passes always),
/// with its own uniforms; `vertex` passes the fragment shader's inputs on
/// from uniforms.
#[derive(Debug, Clone)]
pub struct RenderJob {
    pub core: bool,
    /// Draw each sample as a point one pixel wide at the uniform
    /// `glint_point` (NDC of the 1 x 1 viewport), not as a triangle.
    pub points: bool,
    pub vertex: String,
    pub fragment: String,
    pub width: usize,
    /// Per sample: (uniform name, integer, values).
    pub samples: Vec<Vec<(String, bool, Vec<f64>)>>,
    /// The samplers to bind a texture to: (uniform name, target: `1D`,
    /// `2D`, `3D`, `Cube` or `Rect`). Each is a 1 x 1 texture of one RGBA8
    /// texel, sampled nearest, so that every lookup returns that texel.
    pub textures: Vec<(String, String)>,
    /// Per sample, the texel of each texture (unorm bytes), in `textures` order.
    pub texels: Vec<Vec<[u8; 4]>>,
}

/// The pixels of a render job, in sample order, or why there are none (no
/// driver, a compile or link error, a crash).
pub fn render(
    job: &RenderJob,
    options: &OracleOptions,
) -> Result<(DriverInfo, Vec<Pixel>), String> {
    let scratch = super::process::private_dir()
        .map_err(|e| format!("cannot make a private folder for the GL child: {e}"))?;
    let request_path = scratch.path().join("request");
    std::fs::write(&request_path, encode_render(job))
        .map_err(|e| format!("cannot write the GL request: {e}"))?;
    let exe = options
        .glint_exe
        .clone()
        .or_else(|| std::env::current_exe().ok())
        .ok_or("cannot find glint's own executable")?;
    let finished = run_with_timeout(
        Command::new(exe)
            .arg("__gl-oracle")
            .arg(&request_path)
            .env("MESA_SHADER_CACHE_DISABLE", "true"),
        options.timeout,
    )
    .map_err(|e| e.to_string())?;
    let mut input = finished.stdout.as_bytes();
    let mut info = DriverInfo::default();
    let mut pixels = vec![[f32::NAN; 5]; job.samples.len()];
    let mut seen = 0;
    while let (Some(key), Some(index), Some(payload)) = (
        unframe(&mut input),
        unframe(&mut input),
        unframe(&mut input),
    ) {
        let payload = String::from_utf8_lossy(payload).into_owned();
        match key {
            b"renderer" => info.renderer = payload,
            b"version" => info.version = payload,
            b"glsl" => info.glsl_version = payload,
            b"error" => return Err(payload),
            b"pixel" => {
                let index: usize = std::str::from_utf8(index)
                    .ok()
                    .and_then(|i| i.parse().ok())
                    .ok_or("the GL child sent a bad pixel index")?;
                let values: Vec<f32> = payload.split(' ').filter_map(|v| v.parse().ok()).collect();
                match (pixels.get_mut(index), values.as_slice()) {
                    (Some(pixel), [a, b, c, d, depth]) => {
                        *pixel = [*a, *b, *c, *d, *depth];
                        seen += 1;
                    }
                    _ => return Err("the GL child sent a bad pixel".into()),
                }
            }
            _ => return Err("the GL child sent an unknown record".into()),
        }
    }
    if finished.code != Some(0) || seen != job.samples.len() {
        let said = finished
            .stderr
            .lines()
            .rev()
            .find(|l| !l.trim().is_empty())
            .unwrap_or("the GL child ended early")
            .trim()
            .to_owned();
        return Err(said);
    }
    Ok((info, pixels))
}

const RENDER: &[u8] = b"render";

/// A rendered pixel: the colour attachment's RGBA, then the depth
/// attachment's value (the fragment's depth, or what it wrote to
/// `gl_FragDepth`).
pub type Pixel = [f32; 5];

fn encode_render(job: &RenderJob) -> Vec<u8> {
    let mut out = Vec::new();
    frame(&mut out, RENDER);
    frame(&mut out, if job.core { b"core" } else { b"compatibility" });
    frame(&mut out, if job.points { b"points" } else { b"triangles" });
    frame(&mut out, job.vertex.as_bytes());
    frame(&mut out, job.fragment.as_bytes());
    frame(&mut out, job.width.to_string().as_bytes());
    frame(&mut out, job.textures.len().to_string().as_bytes());
    for (name, target) in &job.textures {
        frame(&mut out, name.as_bytes());
        frame(&mut out, target.as_bytes());
    }
    frame(&mut out, job.samples.len().to_string().as_bytes());
    for (index, sample) in job.samples.iter().enumerate() {
        for k in 0..job.textures.len() {
            let texel = job
                .texels
                .get(index)
                .and_then(|t| t.get(k))
                .copied()
                .unwrap_or([0; 4]);
            frame(&mut out, &texel);
        }
        frame(&mut out, sample.len().to_string().as_bytes());
        for (name, integer, values) in sample {
            frame(&mut out, name.as_bytes());
            frame(&mut out, if *integer { b"i" } else { b"f" });
            let text: Vec<String> = values.iter().map(|v| format!("{:?}", *v as f32)).collect();
            frame(&mut out, text.join(" ").as_bytes());
        }
    }
    out
}

/// A decoded render request (the child's side).
struct RequestedRender {
    core: bool,
    points: bool,
    vertex: String,
    fragment: String,
    width: usize,
    textures: Vec<(String, String)>,
    samples: Vec<Vec<(String, bool, Vec<f32>)>>,
    texels: Vec<Vec<[u8; 4]>>,
}

fn decode_render(mut input: &[u8]) -> Result<RequestedRender, String> {
    let bad = || "the GL render request is malformed".to_owned();
    let text = |field: &[u8]| String::from_utf8_lossy(field).into_owned();
    let number = |field: &[u8]| -> Result<usize, String> {
        std::str::from_utf8(field)
            .ok()
            .and_then(|c| c.parse().ok())
            .ok_or_else(bad)
    };
    if unframe(&mut input) != Some(RENDER) {
        return Err(bad());
    }
    let core = unframe(&mut input).ok_or_else(bad)? == b"core";
    let points = unframe(&mut input).ok_or_else(bad)? == b"points";
    let vertex = text(unframe(&mut input).ok_or_else(bad)?);
    let fragment = text(unframe(&mut input).ok_or_else(bad)?);
    let width = number(unframe(&mut input).ok_or_else(bad)?)?;
    let texture_count = number(unframe(&mut input).ok_or_else(bad)?)?;
    if texture_count > 16 {
        return Err(bad());
    }
    let mut textures = Vec::new();
    for _ in 0..texture_count {
        let name = text(unframe(&mut input).ok_or_else(bad)?);
        let target = text(unframe(&mut input).ok_or_else(bad)?);
        textures.push((name, target));
    }
    let count = number(unframe(&mut input).ok_or_else(bad)?)?;
    if width == 0 || count > 1 << 16 {
        return Err(bad());
    }
    let mut samples = Vec::new();
    let mut texels = Vec::new();
    for _ in 0..count {
        let mut sample_texels = Vec::new();
        for _ in 0..texture_count {
            match unframe(&mut input).ok_or_else(bad)? {
                [r, g, b, a] => sample_texels.push([*r, *g, *b, *a]),
                _ => return Err(bad()),
            }
        }
        texels.push(sample_texels);
        let uniforms = number(unframe(&mut input).ok_or_else(bad)?)?;
        let mut sample = Vec::new();
        for _ in 0..uniforms {
            let name = text(unframe(&mut input).ok_or_else(bad)?);
            let integer = unframe(&mut input).ok_or_else(bad)? == b"i";
            let values = text(unframe(&mut input).ok_or_else(bad)?)
                .split(' ')
                .filter(|v| !v.is_empty())
                .map(|v| v.parse::<f32>().map_err(|_| bad()))
                .collect::<Result<Vec<f32>, String>>()?;
            sample.push((name, integer, values));
        }
        samples.push(sample);
    }
    Ok(RequestedRender {
        core,
        points,
        vertex,
        fragment,
        width,
        textures,
        samples,
        texels,
    })
}

/// Appends one netstring, `LENGTH:BYTES,`.
fn frame(out: &mut Vec<u8>, field: &[u8]) {
    out.extend_from_slice(field.len().to_string().as_bytes());
    out.push(b':');
    out.extend_from_slice(field);
    out.push(b',');
}

/// Takes one netstring off the front of `input`; `None` when it is not one
/// (then `input` is left as it was).
fn unframe<'a>(input: &mut &'a [u8]) -> Option<&'a [u8]> {
    let colon = input.iter().take(20).position(|&b| b == b':')?;
    let digits = std::str::from_utf8(&input[..colon]).ok()?;
    if digits.is_empty() || !digits.bytes().all(|b| b.is_ascii_digit()) {
        return None;
    }
    let length: usize = digits.parse().ok()?;
    let rest = &input[colon + 1..];
    if rest.len() < length + 1 || rest[length] != b',' {
        return None;
    }
    let field = &rest[..length];
    *input = &rest[length + 1..];
    Some(field)
}

fn encode_request(jobs: &[GlJob]) -> Vec<u8> {
    use std::os::unix::ffi::OsStrExt;
    let mut out = Vec::new();
    for job in jobs {
        let profile = job.shaders.first().map_or("core", profile_word);
        frame(&mut out, if job.link { b"link" } else { b"compile" });
        frame(&mut out, profile.as_bytes());
        frame(&mut out, job.shaders.len().to_string().as_bytes());
        for shader in &job.shaders {
            frame(
                &mut out,
                shader.stage.map_or("unknown", stage_word).as_bytes(),
            );
            let path = if shader.path.is_absolute() {
                shader.path.clone()
            } else {
                std::env::current_dir()
                    .map(|cwd| cwd.join(&shader.path))
                    .unwrap_or_else(|_| shader.path.clone())
            };
            frame(&mut out, path.as_os_str().as_bytes());
        }
    }
    out
}

/// One job of a request, as the child reads it.
struct RequestedJob {
    link: bool,
    core: bool,
    shaders: Vec<(String, PathBuf)>,
}

fn decode_request(mut input: &[u8]) -> Result<Vec<RequestedJob>, String> {
    use std::os::unix::ffi::OsStrExt;
    let mut jobs = Vec::new();
    let text = |field: &[u8]| String::from_utf8_lossy(field).into_owned();
    while !input.is_empty() {
        let bad = || format!("the GL request is malformed at job {}", jobs.len());
        let kind = unframe(&mut input).ok_or_else(bad)?;
        let profile = unframe(&mut input).ok_or_else(bad)?;
        let count: usize = std::str::from_utf8(unframe(&mut input).ok_or_else(bad)?)
            .ok()
            .and_then(|c| c.parse().ok())
            .ok_or_else(bad)?;
        let mut shaders = Vec::new();
        for _ in 0..count {
            let stage = text(unframe(&mut input).ok_or_else(bad)?);
            let path = PathBuf::from(std::ffi::OsStr::from_bytes(
                unframe(&mut input).ok_or_else(bad)?,
            ));
            shaders.push((stage, path));
        }
        jobs.push(RequestedJob {
            link: kind == b"link",
            core: profile == b"core",
            shaders,
        });
    }
    Ok(jobs)
}

struct ChildOutput {
    info: Option<DriverInfo>,
    done: Vec<OracleReport>,
}

/// Reads the child's records (see the module documentation). Parsing stops
/// at the first record that is not whole, not known, or not about the job in
/// progress: the jobs finished before it keep their verdicts, the rest are
/// the caller's to run again.
fn parse_child_output(stdout: &str, jobs: &[GlJob]) -> ChildOutput {
    let mut info = DriverInfo::default();
    let mut have_info = false;
    let mut done = Vec::new();
    let mut log: Vec<String> = Vec::new();
    let mut started: Option<usize> = None;
    let mut input = stdout.as_bytes();
    loop {
        let mut record = input;
        let (Some(key), Some(index), Some(payload)) = (
            unframe(&mut record),
            unframe(&mut record),
            unframe(&mut record),
        ) else {
            break;
        };
        input = record;
        let payload = String::from_utf8_lossy(payload);
        let index: Option<usize> = std::str::from_utf8(index).ok().and_then(|i| i.parse().ok());
        match (key, index) {
            (b"renderer", _) if started.is_none() => {
                info.renderer = payload.into_owned();
                have_info = true;
            }
            (b"version", _) if started.is_none() => info.version = payload.into_owned(),
            (b"glsl", _) if started.is_none() => info.glsl_version = payload.into_owned(),
            (b"start", Some(index))
                if started.is_none() && index == done.len() && index < jobs.len() =>
            {
                started = Some(index);
                log.clear();
            }
            (b"log", Some(index)) if started == Some(index) => log.push(payload.into_owned()),
            (b"done", Some(index)) if started == Some(index) => {
                let verdict = match payload.as_ref() {
                    "accept" => OracleVerdict::Accept,
                    "reject" => OracleVerdict::Reject,
                    _ => break,
                };
                let job = jobs.get(index);
                let messages = log.iter().flat_map(|l| parse_info_log(l, job)).collect();
                done.push(OracleReport {
                    oracle: ORACLE,
                    verdict,
                    messages,
                    time_ms: 0.0,
                    detail: None,
                });
                log.clear();
                started = None;
            }
            _ => break,
        }
    }
    ChildOutput {
        info: have_info.then_some(info),
        done,
    }
}

/// One line of a driver's info log, `SHADER<TAB>TEXT` where SHADER is the
/// index of the job's shader (or `-` for the program's link log):
/// Mesa `0:12(7): error: ...`, NVIDIA `0(12) : error C0000: ...`,
/// AMD `ERROR: 0:12: ...`; anything else is kept as a note (or an error,
/// when it says `error`).
fn parse_info_log(line: &str, job: Option<&GlJob>) -> Option<OracleMessage> {
    let (shader, text) = line.split_once('\t').unwrap_or(("-", line));
    let file = shader
        .parse::<usize>()
        .ok()
        .and_then(|i| job.and_then(|j| j.shaders.get(i)))
        .map(|s| s.path.clone());
    let parsed = parse_log_line(text)?;
    Some(OracleMessage {
        file: if parsed.line.is_some() || file.is_some() {
            file
        } else {
            None
        },
        ..parsed
    })
}

/// A driver info log line without its file.
pub fn parse_log_line(text: &str) -> Option<OracleMessage> {
    let text = text.trim();
    if text.is_empty() {
        return None;
    }
    let severity_of = |word: &str| {
        let word = word.trim().to_ascii_lowercase();
        if word.starts_with("error") {
            MessageSeverity::Error
        } else if word.starts_with("warning") {
            MessageSeverity::Warning
        } else {
            MessageSeverity::Note
        }
    };
    // Mesa: `0:12(7): error: message`.
    if let Some((position, rest)) = text.split_once(": ") {
        if let Some((_, line_col)) = position.split_once(':') {
            let line = line_col.split('(').next().unwrap_or("");
            if let Ok(line) = line.parse::<u32>() {
                if let Some((severity, message)) = rest.split_once(": ") {
                    return Some(OracleMessage {
                        severity: severity_of(severity),
                        file: None,
                        line: Some(line),
                        text: message.trim().to_owned(),
                    });
                }
            }
        }
    }
    // NVIDIA: `0(12) : error C1008: message`.
    if let Some((position, rest)) = text.split_once(" : ") {
        if let Some(line) = position
            .split_once('(')
            .and_then(|(_, l)| l.strip_suffix(')'))
            .and_then(|l| l.parse::<u32>().ok())
        {
            let (severity, message) = rest.split_once(": ").unwrap_or((rest, ""));
            return Some(OracleMessage {
                severity: severity_of(severity),
                file: None,
                line: Some(line),
                text: message.trim().to_owned(),
            });
        }
    }
    // AMD: `ERROR: 0:12: message`.
    for (prefix, severity) in [
        ("ERROR: ", MessageSeverity::Error),
        ("WARNING: ", MessageSeverity::Warning),
    ] {
        if let Some(rest) = text.strip_prefix(prefix) {
            if let Some((position, message)) = rest.split_once(": ") {
                if let Some(line) = position
                    .split_once(':')
                    .and_then(|(_, l)| l.parse::<u32>().ok())
                {
                    return Some(OracleMessage {
                        severity,
                        file: None,
                        line: Some(line),
                        text: message.trim().to_owned(),
                    });
                }
            }
            return Some(OracleMessage {
                severity,
                file: None,
                line: None,
                text: rest.trim().to_owned(),
            });
        }
    }
    // A link log: `error: ...`, or free text.
    let severity = if text.to_ascii_lowercase().starts_with("error") {
        MessageSeverity::Error
    } else if text.to_ascii_lowercase().starts_with("warning") {
        MessageSeverity::Warning
    } else {
        MessageSeverity::Note
    };
    let message = text
        .split_once(": ")
        .filter(|_| severity != MessageSeverity::Note)
        .map_or(text, |(_, m)| m);
    Some(OracleMessage {
        severity,
        file: None,
        line: None,
        text: message.trim().to_owned(),
    })
}

/// The child: reads the request, runs every job on the driver and prints
/// the records described above. Exit 0 when every job ran, 3 when no driver
/// could be reached (the reason on stderr).
pub fn child_main(request: &Path) -> i32 {
    let bytes = match std::fs::read(request) {
        Ok(bytes) => bytes,
        Err(e) => {
            eprintln!("cannot read the GL request `{}`: {e}", request.display());
            return 2;
        }
    };
    let render = {
        let mut head = bytes.as_slice();
        unframe(&mut head) == Some(RENDER)
    };
    let jobs = if render {
        Vec::new()
    } else {
        match decode_request(&bytes) {
            Ok(jobs) => jobs,
            Err(why) => {
                eprintln!("{why}");
                return 2;
            }
        }
    };
    let mut answer = match answer_channel() {
        Ok(answer) => answer,
        Err(e) => {
            eprintln!("cannot set up the GL child's answer: {e}");
            return 2;
        }
    };
    let driver = match driver::Driver::open() {
        Ok(driver) => driver,
        Err(why) => {
            eprintln!("{why}");
            return 3;
        }
    };
    let mut record = |key: &str, index: usize, payload: &str| {
        let mut out = Vec::new();
        frame(&mut out, key.as_bytes());
        frame(&mut out, index.to_string().as_bytes());
        frame(&mut out, payload.as_bytes());
        let _ = answer.write_all(&out);
        let _ = answer.flush();
    };
    let info = driver.info();
    record("renderer", 0, &info.renderer);
    record("version", 0, &info.version);
    record("glsl", 0, &info.glsl_version);
    if render {
        match decode_render(&bytes).and_then(|job| {
            driver.render(
                (job.core, job.points),
                &job.vertex,
                &job.fragment,
                job.width,
                (&job.textures, &job.texels),
                &job.samples,
            )
        }) {
            Ok(pixels) => {
                for (index, pixel) in pixels.iter().enumerate() {
                    let text: Vec<String> = pixel.iter().map(|v| format!("{v:?}")).collect();
                    record("pixel", index, &text.join(" "));
                }
            }
            Err(why) => record("error", 0, &why),
        }
        return 0;
    }
    match std::env::var(CHILD_TEST_HOOK)
        .as_deref()
        .ok()
        .filter(|_| !jobs.is_empty())
    {
        Some("abort") => std::process::abort(),
        Some("hang") => loop {
            std::thread::sleep(std::time::Duration::from_secs(60));
        },
        _ => {}
    }
    for (index, job) in jobs.iter().enumerate() {
        record("start", index, "");
        let shaders: Vec<(&str, PathBuf)> = job
            .shaders
            .iter()
            .map(|(stage, path)| (stage.as_str(), path.clone()))
            .collect();
        let (accepted, log) = driver.run(job.core, &shaders, job.link);
        for (shader, text) in log {
            for line in text.lines().filter(|l| !l.trim().is_empty()) {
                record("log", index, &format!("{shader}\t{line}"));
            }
        }
        record("done", index, if accepted { "accept" } else { "reject" });
    }
    0
}

/// The child's answer goes to a duplicate of its stdout, and its stdout is
/// pointed at its stderr: whatever the driver prints cannot be read as an
/// answer.
fn answer_channel() -> std::io::Result<std::fs::File> {
    use std::os::fd::FromRawFd;
    // SAFETY: dup and dup2 on the process's own standard descriptors; the
    // duplicate is owned by the File from here on.
    unsafe {
        let answer = libc::dup(1);
        if answer < 0 || libc::dup2(2, 1) < 0 {
            return Err(std::io::Error::last_os_error());
        }
        Ok(std::fs::File::from_raw_fd(answer))
    }
}

mod driver {
    //! EGL and GL calls. Only the child process gets here.

    use std::path::PathBuf;

    use glow::HasContext;
    use khronos_egl as egl;

    use super::DriverInfo;

    /// The textures of a render (uniform name, texture target) and the texels of
    /// each sample.
    pub type Textures<'t> = (&'t [(String, String)], &'t [Vec<[u8; 4]>]);

    const PLATFORM_SURFACELESS_MESA: egl::Enum = 0x31DD;
    const PLATFORM_DEVICE_EXT: egl::Enum = 0x313F;

    type Egl = egl::DynamicInstance<egl::EGL1_4>;

    struct Current {
        context: egl::Context,
        gl: glow::Context,
    }

    pub struct Driver {
        egl: Egl,
        display: egl::Display,
        config: egl::Config,
        compat: std::cell::RefCell<Option<Current>>,
        core: std::cell::RefCell<Option<Current>>,
        info: DriverInfo,
    }

    fn display(egl: &Egl) -> Result<egl::Display, String> {
        if let Some(egl15) = egl.upcast::<egl::EGL1_5>() {
            // SAFETY: the surfaceless platform takes no native display.
            if let Ok(display) = unsafe {
                egl15.get_platform_display(
                    PLATFORM_SURFACELESS_MESA,
                    egl::DEFAULT_DISPLAY,
                    &[egl::ATTRIB_NONE],
                )
            } {
                if egl.initialize(display).is_ok() {
                    return Ok(display);
                }
            }
            if let Some(display) = device_display(egl, egl15) {
                return Ok(display);
            }
        }
        // SAFETY: EGL_DEFAULT_DISPLAY is always a valid argument.
        let display = unsafe { egl.get_display(egl::DEFAULT_DISPLAY) }
            .ok_or("EGL has no display (surfaceless, device and default all failed)")?;
        egl.initialize(display)
            .map_err(|e| format!("EGL cannot initialize a display: {e}"))?;
        Ok(display)
    }

    /// The first device of `EGL_EXT_device_enumeration`.
    fn device_display(
        egl: &Egl,
        egl15: &egl::DynamicInstance<egl::EGL1_5>,
    ) -> Option<egl::Display> {
        type QueryDevices =
            unsafe extern "system" fn(i32, *mut *mut std::ffi::c_void, *mut i32) -> u32;
        let query = egl.get_proc_address("eglQueryDevicesEXT")?;
        // SAFETY: eglQueryDevicesEXT has this signature (EGL_EXT_device_enumeration).
        let query: QueryDevices = unsafe { std::mem::transmute(query) };
        let mut device = std::ptr::null_mut();
        let mut count = 0;
        // SAFETY: room for one device is passed.
        if unsafe { query(1, &mut device, &mut count) } == 0 || count < 1 {
            return None;
        }
        // SAFETY: the device comes from the driver.
        let display =
            unsafe { egl15.get_platform_display(PLATFORM_DEVICE_EXT, device, &[egl::ATTRIB_NONE]) }
                .ok()?;
        egl.initialize(display).ok()?;
        Some(display)
    }

    impl Driver {
        pub fn open() -> Result<Driver, String> {
            // SAFETY: loading libEGL runs its initialisers; it is the system's EGL.
            let egl = unsafe { Egl::load_required() }.map_err(|e| {
                format!("cannot load libEGL ({e}): install `libegl1 libegl-mesa0 libgl1-mesa-dri`")
            })?;
            let display = display(&egl)?;
            egl.bind_api(egl::OPENGL_API)
                .map_err(|e| format!("EGL has no desktop OpenGL: {e}"))?;
            // Without a surface type EGL asks for window configs, which a
            // surfaceless display does not have.
            let config = [egl::PBUFFER_BIT, 0]
                .into_iter()
                .find_map(|surface| {
                    egl.choose_first_config(
                        display,
                        &[
                            egl::SURFACE_TYPE,
                            surface,
                            egl::RENDERABLE_TYPE,
                            egl::OPENGL_BIT,
                            egl::NONE,
                        ],
                    )
                    .ok()
                    .flatten()
                })
                .ok_or("EGL has no OpenGL config")?;
            let driver = Driver {
                egl,
                display,
                config,
                compat: std::cell::RefCell::new(None),
                core: std::cell::RefCell::new(None),
                info: DriverInfo::default(),
            };
            // The compatibility context answers for the driver.
            let info = driver.with_context(false, |gl| {
                // SAFETY: a current context.
                unsafe {
                    DriverInfo {
                        renderer: gl.get_parameter_string(glow::RENDERER),
                        version: gl.get_parameter_string(glow::VERSION),
                        glsl_version: gl.get_parameter_string(glow::SHADING_LANGUAGE_VERSION),
                    }
                }
            })?;
            Ok(Driver { info, ..driver })
        }

        pub fn info(&self) -> DriverInfo {
            self.info.clone()
        }

        fn create(&self, core: bool) -> Result<Current, String> {
            let attempts: &[(i32, i32)] = if core {
                &[(4, 5)]
            } else {
                &[(4, 6), (4, 5), (4, 3), (3, 3), (3, 0), (2, 1)]
            };
            let profile = if core {
                egl::CONTEXT_OPENGL_CORE_PROFILE_BIT
            } else {
                egl::CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT
            };
            for &(major, minor) in attempts {
                let attributes = [
                    egl::CONTEXT_MAJOR_VERSION,
                    major,
                    egl::CONTEXT_MINOR_VERSION,
                    minor,
                    egl::CONTEXT_OPENGL_PROFILE_MASK,
                    profile,
                    egl::NONE,
                ];
                let Ok(context) =
                    self.egl
                        .create_context(self.display, self.config, None, &attributes)
                else {
                    continue;
                };
                self.egl
                    .make_current(self.display, None, None, Some(context))
                    .map_err(|e| {
                        format!("EGL cannot make a context current without a surface: {e}")
                    })?;
                // SAFETY: the loader returns the driver's entry points for the current context.
                let gl = unsafe {
                    glow::Context::from_loader_function(|name| {
                        self.egl
                            .get_proc_address(name)
                            .map_or(std::ptr::null(), |f| f as *const std::ffi::c_void)
                    })
                };
                return Ok(Current { context, gl });
            }
            Err(format!(
                "the driver gives no {} context",
                if core { "core 4.5" } else { "compatibility" }
            ))
        }

        fn with_context<R>(
            &self,
            core: bool,
            job: impl FnOnce(&glow::Context) -> R,
        ) -> Result<R, String> {
            let cell = if core { &self.core } else { &self.compat };
            let mut slot = cell.borrow_mut();
            if slot.is_none() {
                *slot = Some(self.create(core)?);
            }
            let current = slot.as_ref().expect("just created");
            self.egl
                .make_current(self.display, None, None, Some(current.context))
                .map_err(|e| format!("EGL cannot make the context current: {e}"))?;
            Ok(job(&current.gl))
        }

        /// Draws each sample into its pixel of an RGBA32F framebuffer and
        /// reads the pixels back.
        pub fn render(
            &self,
            (core, points): (bool, bool),
            vertex: &str,
            fragment: &str,
            width: usize,
            (textures, texels): Textures<'_>,
            samples: &[Vec<(String, bool, Vec<f32>)>],
        ) -> Result<Vec<super::Pixel>, String> {
            let width = width.max(1);
            let height = samples.len().div_ceil(width).max(1);
            self.with_context(core, |gl| {
                // SAFETY: every call is on the current context; objects are
                // deleted before return.
                unsafe {
                    let compile = |kind: u32, source: &str| -> Result<glow::Shader, String> {
                        let shader = gl.create_shader(kind)?;
                        gl.shader_source(shader, source);
                        gl.compile_shader(shader);
                        if gl.get_shader_compile_status(shader) {
                            Ok(shader)
                        } else {
                            let log = gl.get_shader_info_log(shader);
                            gl.delete_shader(shader);
                            Err(format!(
                                "the driver rejects the {} shader: {}",
                                if kind == glow::VERTEX_SHADER {
                                    "generated vertex"
                                } else {
                                    "fragment"
                                },
                                log.trim()
                            ))
                        }
                    };
                    let vs = compile(glow::VERTEX_SHADER, vertex)?;
                    let fs = match compile(glow::FRAGMENT_SHADER, fragment) {
                        Ok(fs) => fs,
                        Err(e) => {
                            gl.delete_shader(vs);
                            return Err(e);
                        }
                    };
                    let program = gl.create_program()?;
                    gl.attach_shader(program, vs);
                    gl.attach_shader(program, fs);
                    gl.bind_attrib_location(program, 0, "glint_corner");
                    gl.link_program(program);
                    gl.delete_shader(vs);
                    gl.delete_shader(fs);
                    if !gl.get_program_link_status(program) {
                        let log = gl.get_program_info_log(program);
                        gl.delete_program(program);
                        return Err(format!(
                            "the driver does not link the program: {}",
                            log.trim()
                        ));
                    }
                    // A float texture of the framebuffer's size, attached at `attachment`.
                    let attached = |internal: u32, format: u32, attachment: u32| {
                        let texture = gl.create_texture()?;
                        gl.bind_texture(glow::TEXTURE_2D, Some(texture));
                        gl.tex_image_2d(
                            glow::TEXTURE_2D,
                            0,
                            internal as i32,
                            width as i32,
                            height as i32,
                            0,
                            format,
                            glow::FLOAT,
                            glow::PixelUnpackData::Slice(None),
                        );
                        gl.framebuffer_texture_2d(
                            glow::FRAMEBUFFER,
                            attachment,
                            glow::TEXTURE_2D,
                            Some(texture),
                            0,
                        );
                        Ok::<_, String>(texture)
                    };
                    let framebuffer = gl.create_framebuffer()?;
                    gl.bind_framebuffer(glow::FRAMEBUFFER, Some(framebuffer));
                    let texture = attached(glow::RGBA32F, glow::RGBA, glow::COLOR_ATTACHMENT0)?;
                    let depth = attached(
                        glow::DEPTH_COMPONENT32F,
                        glow::DEPTH_COMPONENT,
                        glow::DEPTH_ATTACHMENT,
                    )?;
                    let cleanup = |gl: &glow::Context| {
                        gl.bind_framebuffer(glow::FRAMEBUFFER, None);
                        gl.delete_framebuffer(framebuffer);
                        gl.delete_texture(texture);
                        gl.delete_texture(depth);
                        gl.delete_program(program);
                    };
                    if gl.check_framebuffer_status(glow::FRAMEBUFFER) != glow::FRAMEBUFFER_COMPLETE
                    {
                        cleanup(gl);
                        return Err("the driver has no RGBA32F framebuffer".into());
                    }
                    gl.clear_color(f32::NAN, f32::NAN, f32::NAN, f32::NAN);
                    gl.clear_depth_f64(1.0);
                    gl.enable(glow::DEPTH_TEST);
                    gl.depth_func(glow::ALWAYS);
                    gl.depth_mask(true);
                    gl.clear(glow::COLOR_BUFFER_BIT | glow::DEPTH_BUFFER_BIT);
                    let array = gl.create_vertex_array()?;
                    gl.bind_vertex_array(Some(array));
                    let buffer = gl.create_buffer()?;
                    gl.bind_buffer(glow::ARRAY_BUFFER, Some(buffer));
                    let corners: [f32; 6] = [-1.0, -1.0, 3.0, -1.0, -1.0, 3.0];
                    let bytes: Vec<u8> = corners.iter().flat_map(|c| c.to_ne_bytes()).collect();
                    gl.buffer_data_u8_slice(glow::ARRAY_BUFFER, &bytes, glow::STATIC_DRAW);
                    gl.enable_vertex_attrib_array(0);
                    gl.vertex_attrib_pointer_f32(0, 2, glow::FLOAT, false, 0, 0);
                    gl.use_program(Some(program));
                    if points && !core {
                        // A compatibility context defines `gl_PointCoord`
                        // only for point sprites (GL_POINT_SPRITE).
                        gl.enable(0x8861);
                    }
                    // Units from 1: unit 0 keeps the framebuffer's texture.
                    let mut bound = Vec::new();
                    for (unit, (name, target)) in textures.iter().enumerate() {
                        let target = match target.as_str() {
                            "1D" => glow::TEXTURE_1D,
                            "3D" => glow::TEXTURE_3D,
                            "Cube" => glow::TEXTURE_CUBE_MAP,
                            "Rect" => glow::TEXTURE_RECTANGLE,
                            _ => glow::TEXTURE_2D,
                        };
                        let texture = gl.create_texture()?;
                        gl.active_texture(glow::TEXTURE1 + unit as u32);
                        gl.bind_texture(target, Some(texture));
                        for (parameter, value) in [
                            (glow::TEXTURE_MIN_FILTER, glow::NEAREST),
                            (glow::TEXTURE_MAG_FILTER, glow::NEAREST),
                            (glow::TEXTURE_WRAP_S, glow::CLAMP_TO_EDGE),
                            (glow::TEXTURE_WRAP_T, glow::CLAMP_TO_EDGE),
                            (glow::TEXTURE_WRAP_R, glow::CLAMP_TO_EDGE),
                        ] {
                            gl.tex_parameter_i32(target, parameter, value as i32);
                        }
                        if let Some(location) = gl.get_uniform_location(program, name) {
                            gl.uniform_1_i32(Some(&location), unit as i32 + 1);
                        }
                        bound.push((target, texture));
                    }
                    for (index, sample) in samples.iter().enumerate() {
                        let (x, y) = ((index % width) as i32, (index / width) as i32);
                        gl.viewport(x, y, 1, 1);
                        for (unit, &(target, _)) in bound.iter().enumerate() {
                            let texel = texels
                                .get(index)
                                .and_then(|t| t.get(unit))
                                .copied()
                                .unwrap_or([0; 4]);
                            let data = glow::PixelUnpackData::Slice(Some(&texel));
                            gl.active_texture(glow::TEXTURE1 + unit as u32);
                            let rgba8 = glow::RGBA8 as i32;
                            match target {
                                glow::TEXTURE_1D => gl.tex_image_1d(
                                    target,
                                    0,
                                    rgba8,
                                    1,
                                    0,
                                    glow::RGBA,
                                    glow::UNSIGNED_BYTE,
                                    data,
                                ),
                                glow::TEXTURE_3D => gl.tex_image_3d(
                                    target,
                                    0,
                                    rgba8,
                                    1,
                                    1,
                                    1,
                                    0,
                                    glow::RGBA,
                                    glow::UNSIGNED_BYTE,
                                    data,
                                ),
                                glow::TEXTURE_CUBE_MAP => {
                                    for face in 0..6 {
                                        gl.tex_image_2d(
                                            glow::TEXTURE_CUBE_MAP_POSITIVE_X + face,
                                            0,
                                            rgba8,
                                            1,
                                            1,
                                            0,
                                            glow::RGBA,
                                            glow::UNSIGNED_BYTE,
                                            glow::PixelUnpackData::Slice(Some(&texel)),
                                        );
                                    }
                                }
                                _ => gl.tex_image_2d(
                                    target,
                                    0,
                                    rgba8,
                                    1,
                                    1,
                                    0,
                                    glow::RGBA,
                                    glow::UNSIGNED_BYTE,
                                    data,
                                ),
                            }
                        }
                        for (name, integer, values) in sample {
                            let location = gl.get_uniform_location(program, name);
                            let Some(location) = location.as_ref() else {
                                continue;
                            };
                            if *integer {
                                let v: Vec<i32> = values.iter().map(|x| *x as i32).collect();
                                match v.len() {
                                    1 => gl.uniform_1_i32_slice(Some(location), &v),
                                    2 => gl.uniform_2_i32_slice(Some(location), &v),
                                    3 => gl.uniform_3_i32_slice(Some(location), &v),
                                    _ => gl.uniform_4_i32_slice(Some(location), &v),
                                }
                            } else {
                                match values.len() {
                                    1 => gl.uniform_1_f32_slice(Some(location), values),
                                    2 => gl.uniform_2_f32_slice(Some(location), values),
                                    3 => gl.uniform_3_f32_slice(Some(location), values),
                                    _ => gl.uniform_4_f32_slice(Some(location), values),
                                }
                            }
                        }
                        if points {
                            gl.draw_arrays(glow::POINTS, 0, 1);
                        } else {
                            gl.draw_arrays(glow::TRIANGLES, 0, 3);
                        }
                    }
                    let mut bytes = vec![0u8; width * height * 16];
                    gl.read_pixels(
                        0,
                        0,
                        width as i32,
                        height as i32,
                        glow::RGBA,
                        glow::FLOAT,
                        glow::PixelPackData::Slice(Some(&mut bytes)),
                    );
                    let mut depth_bytes = vec![0u8; width * height * 4];
                    gl.read_pixels(
                        0,
                        0,
                        width as i32,
                        height as i32,
                        glow::DEPTH_COMPONENT,
                        glow::FLOAT,
                        glow::PixelPackData::Slice(Some(&mut depth_bytes)),
                    );
                    gl.disable(glow::DEPTH_TEST);
                    gl.delete_buffer(buffer);
                    gl.delete_vertex_array(array);
                    for (_, texture) in bound {
                        gl.delete_texture(texture);
                    }
                    gl.active_texture(glow::TEXTURE0);
                    cleanup(gl);
                    let floats: Vec<f32> = bytes
                        .chunks_exact(4)
                        .map(|b| f32::from_ne_bytes([b[0], b[1], b[2], b[3]]))
                        .collect();
                    let depths = depth_bytes
                        .chunks_exact(4)
                        .map(|b| f32::from_ne_bytes([b[0], b[1], b[2], b[3]]));
                    Ok(floats
                        .chunks_exact(4)
                        .zip(depths)
                        .take(samples.len())
                        .map(|(p, depth)| [p[0], p[1], p[2], p[3], depth])
                        .collect())
                }
            })?
        }

        /// Compiles the shaders (and links them when `link`): whether the
        /// driver accepted, and the info logs by shader index (`-` for the link log).
        pub fn run(
            &self,
            core: bool,
            shaders: &[(&str, PathBuf)],
            link: bool,
        ) -> (bool, Vec<(String, String)>) {
            let result = self.with_context(core, |gl| {
                let mut log = Vec::new();
                let mut accepted = true;
                let mut objects = Vec::new();
                // SAFETY: every call is on the current context; objects are deleted before return.
                unsafe {
                    for (index, (stage, path)) in shaders.iter().enumerate() {
                        let kind = match *stage {
                            "vertex" => glow::VERTEX_SHADER,
                            "tess-control" => glow::TESS_CONTROL_SHADER,
                            "tess-evaluation" => glow::TESS_EVALUATION_SHADER,
                            "geometry" => glow::GEOMETRY_SHADER,
                            "fragment" => glow::FRAGMENT_SHADER,
                            "compute" => glow::COMPUTE_SHADER,
                            other => {
                                log.push((index.to_string(), format!("error: glint cannot give the driver a shader of stage `{other}`")));
                                accepted = false;
                                continue;
                            }
                        };
                        let source = String::from_utf8_lossy(&std::fs::read(path).unwrap_or_default()).into_owned();
                        let Ok(shader) = gl.create_shader(kind) else {
                            log.push((index.to_string(), "error: the driver refused to create the shader".into()));
                            accepted = false;
                            continue;
                        };
                        gl.shader_source(shader, &source);
                        gl.compile_shader(shader);
                        if !gl.get_shader_compile_status(shader) {
                            accepted = false;
                        }
                        log.push((index.to_string(), gl.get_shader_info_log(shader)));
                        objects.push(shader);
                    }
                    if link && accepted {
                        if let Ok(program) = gl.create_program() {
                            for &shader in &objects {
                                gl.attach_shader(program, shader);
                            }
                            gl.link_program(program);
                            accepted = gl.get_program_link_status(program);
                            log.push(("-".into(), gl.get_program_info_log(program)));
                            gl.delete_program(program);
                        }
                    }
                    for shader in objects {
                        gl.delete_shader(shader);
                    }
                }
                (accepted, log)
            });
            match result {
                Ok(result) => result,
                Err(why) => (false, vec![("-".into(), format!("error: {why}"))]),
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn job(path: &str) -> GlJob {
        GlJob {
            shaders: vec![OracleShader {
                path: PathBuf::from(path),
                text: None,
                stage: Some(Stage::Fragment),
                version: ShaderVersion {
                    number: 330,
                    profile: Profile::Core,
                    source: crate::sema::version::VersionSource::Directive,
                },
                has_version_directive: true,
                defines: Vec::new(),
                include_roots: Vec::new(),
                vulkan: false,
            }],
            link: false,
        }
    }

    fn record(out: &mut Vec<u8>, key: &str, index: usize, payload: &str) {
        frame(out, key.as_bytes());
        frame(out, index.to_string().as_bytes());
        frame(out, payload.as_bytes());
    }

    use crate::sema::version::ShaderVersion;

    #[test]
    fn a_request_keeps_names_with_newlines_and_tabs() {
        let jobs = [job("/a\nb\tc.frag"), job("/plain.frag")];
        let decoded = decode_request(&encode_request(&jobs)).unwrap();
        assert_eq!(decoded.len(), 2);
        assert_eq!(decoded[0].shaders[0].1, PathBuf::from("/a\nb\tc.frag"));
        assert_eq!(decoded[1].shaders[0].0, "fragment");
        assert!(decode_request(b"7:compile,4:core,1:1,").is_err());
    }

    #[test]
    fn a_bad_record_ends_the_answer_and_never_moves_a_verdict() {
        let jobs = [job("/a.frag"), job("/b.frag"), job("/c.frag")];
        let mut out = Vec::new();
        record(&mut out, "renderer", 0, "llvmpipe");
        record(&mut out, "start", 0, "");
        record(&mut out, "done", 0, "reject");
        // A record for a job that is not in progress (job 2's verdict where
        // job 1's should be): the answer ends here.
        record(&mut out, "start", 1, "");
        record(&mut out, "done", 2, "accept");
        record(&mut out, "done", 1, "accept");
        let parsed = parse_child_output(std::str::from_utf8(&out).unwrap(), &jobs);
        assert_eq!(parsed.info.unwrap().renderer, "llvmpipe");
        let verdicts: Vec<_> = parsed.done.iter().map(|r| r.verdict).collect();
        assert_eq!(verdicts, vec![OracleVerdict::Reject]);
        // Stray text, a truncated record or an unknown verdict: the same.
        for tail in ["stray driver output\n", "5:sta", "4:done,1:1,5:maybe,"] {
            let mut out = Vec::new();
            record(&mut out, "start", 0, "");
            record(&mut out, "done", 0, "accept");
            record(&mut out, "start", 1, "");
            out.extend_from_slice(tail.as_bytes());
            record(&mut out, "done", 1, "reject");
            let parsed = parse_child_output(std::str::from_utf8(&out).unwrap(), &jobs);
            assert_eq!(parsed.done.len(), 1, "{tail:?}");
        }
    }

    #[test]
    fn mesa_nvidia_and_amd_lines_give_their_line() {
        let mesa = parse_log_line("0:8(2): error: `gl_FrontColorIn' undeclared").unwrap();
        assert_eq!(
            (mesa.severity, mesa.line, mesa.text.as_str()),
            (
                MessageSeverity::Error,
                Some(8),
                "`gl_FrontColorIn' undeclared"
            )
        );
        let nvidia = parse_log_line("0(12) : error C1008: undefined variable \"x\"").unwrap();
        assert_eq!(
            (nvidia.severity, nvidia.line),
            (MessageSeverity::Error, Some(12))
        );
        assert_eq!(nvidia.text, "undefined variable \"x\"");
        let amd = parse_log_line("ERROR: 0:5: 'x' : undeclared identifier").unwrap();
        assert_eq!((amd.severity, amd.line), (MessageSeverity::Error, Some(5)));
        let warning = parse_log_line("0:3(10): warning: extension `GL_FOO' unsupported").unwrap();
        assert_eq!(warning.severity, MessageSeverity::Warning);
    }

    #[test]
    fn a_mesa_link_log_line_is_an_error_without_a_line() {
        let link =
            parse_log_line("error: fragment shader varying position not written by vertex shader")
                .unwrap();
        assert_eq!(link.severity, MessageSeverity::Error);
        assert_eq!(link.line, None);
        assert_eq!(
            link.text,
            "fragment shader varying position not written by vertex shader"
        );
    }
}
