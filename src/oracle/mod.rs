//! Oracles: independent compilers that glint's verdicts are checked against.
//! This is the only layer that spawns processes or loads a driver (in a child).
//!
//! An oracle turns one shader (or one program) into an [`OracleReport`]: a
//! verdict, its messages mapped to our file and line, and the time it took.
//! A tool that cannot be run, that fails, or that does not finish within its
//! timeout gives a report with that verdict; it is never an `Err` of glint's
//! check, and never a stuck glint.

pub mod gl;
pub mod glslang;
pub mod naga;
pub mod process;

use std::path::PathBuf;
use std::time::Duration;

use serde::Serialize;

use crate::sema::version::ShaderVersion;
use crate::syntax::Stage;

/// The oracles glint knows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum OracleKind {
    Glslang,
    Gl,
    Naga,
}

impl OracleKind {
    pub const ALL: [OracleKind; 3] = [OracleKind::Glslang, OracleKind::Gl, OracleKind::Naga];

    pub fn name(self) -> &'static str {
        match self {
            OracleKind::Glslang => "glslang",
            OracleKind::Gl => "gl",
            OracleKind::Naga => "naga",
        }
    }

    pub fn parse(word: &str) -> Option<OracleKind> {
        OracleKind::ALL.into_iter().find(|o| o.name() == word)
    }
}

/// What an oracle said about a shader or a program.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum OracleVerdict {
    Accept,
    Reject,
    /// The tool did not finish within its timeout and was killed.
    Timeout,
    /// The tool could not be run, or its output made no sense.
    Failed,
    /// The tool does not handle this kind of shader; nothing is known.
    NotApplicable,
}

impl OracleVerdict {
    pub fn name(self) -> &'static str {
        match self {
            OracleVerdict::Accept => "accept",
            OracleVerdict::Reject => "reject",
            OracleVerdict::Timeout => "timeout",
            OracleVerdict::Failed => "failed",
            OracleVerdict::NotApplicable => "not-applicable",
        }
    }

    /// Whether the verdict says anything about the shader.
    pub fn is_decided(self) -> bool {
        matches!(self, OracleVerdict::Accept | OracleVerdict::Reject)
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum MessageSeverity {
    Error,
    Warning,
    Note,
}

/// One message of an oracle, mapped to our files.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct OracleMessage {
    pub severity: MessageSeverity,
    /// The shader the message is about, as the user gave it; `None` for
    /// messages about the whole run (a program's link errors).
    pub file: Option<PathBuf>,
    /// 1-based line in `file`.
    pub line: Option<u32>,
    /// The message as the tool printed it, without its severity and position.
    pub text: String,
}

/// An oracle's answer for one shader or one program.
#[derive(Debug, Clone, PartialEq)]
pub struct OracleReport {
    pub oracle: OracleKind,
    pub verdict: OracleVerdict,
    pub messages: Vec<OracleMessage>,
    /// The time spent on this shader; a batch's time is shared among its shaders.
    pub time_ms: f64,
    /// Why the verdict is `timeout`, `failed` or `not-applicable`.
    pub detail: Option<String>,
}

impl OracleReport {
    fn undecided(
        oracle: OracleKind,
        verdict: OracleVerdict,
        detail: impl Into<String>,
    ) -> OracleReport {
        OracleReport {
            oracle,
            verdict,
            messages: Vec::new(),
            time_ms: 0.0,
            detail: Some(detail.into()),
        }
    }

    pub fn first_error(&self) -> Option<&OracleMessage> {
        self.messages
            .iter()
            .find(|m| m.severity == MessageSeverity::Error)
    }
}

/// One shader for an oracle: where it is, and how glint read it.
#[derive(Debug, Clone)]
pub struct OracleShader {
    /// The path as the user gave it; the tool reads the file itself, so that
    /// `#include` resolves as it does for the user.
    pub path: PathBuf,
    /// The text, for inputs that are not files (stdin).
    pub text: Option<String>,
    pub stage: Option<Stage>,
    pub version: ShaderVersion,
    /// Whether the file has its own `#version` (else the oracle is told glint's default).
    pub has_version_directive: bool,
    pub defines: Vec<(String, Option<String>)>,
    pub include_roots: Vec<PathBuf>,
    /// Compiled for Vulkan (`--target-env vulkan`): glslang gets `--target-env vulkan1.0`.
    pub vulkan: bool,
}

/// How oracles are run.
#[derive(Debug, Clone)]
pub struct OracleOptions {
    /// Per call: a batch, one shader or one program.
    pub timeout: Duration,
    /// The glslang executable (`glslangValidator`, or `$GLINT_GLSLANG`).
    pub glslang: PathBuf,
    /// Shaders per glslang process, and jobs per GL child.
    pub batch: usize,
    /// The executable the GL child is started from (default: this one).
    pub glint_exe: Option<PathBuf>,
}

impl Default for OracleOptions {
    fn default() -> OracleOptions {
        OracleOptions {
            timeout: Duration::from_secs(20),
            glslang: program_path(
                std::env::var_os("GLINT_GLSLANG")
                    .map(PathBuf::from)
                    .unwrap_or_else(|| PathBuf::from("glslangValidator")),
            ),
            batch: 32,
            glint_exe: None,
        }
    }
}

/// A program named by a relative path with a folder (`./bin/glslang`) made
/// absolute: oracles run in a private working directory, where the relative
/// path would name nothing. A bare name is looked up on `PATH` as before.
pub fn program_path(path: PathBuf) -> PathBuf {
    if path.is_relative() && path.components().count() > 1 {
        if let Ok(cwd) = std::env::current_dir() {
            return cwd.join(path);
        }
    }
    path
}
