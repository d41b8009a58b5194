//! Helpers shared by the integration tests.
#![allow(dead_code)]

use std::path::{Path, PathBuf};

use glint::lint::{check_source, FileReport, Input, Settings};

pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Checks a file as the CLI would, with a path shown relative to the repository.
pub fn check_file(path: &Path, settings: &Settings) -> Vec<FileReport> {
    let bytes = std::fs::read(path).expect("fixture readable");
    let shown = path.strip_prefix(root()).unwrap_or(path).to_path_buf();
    let input = Input {
        path: shown,
        bytes,
        stage: None,
        directory: path.parent().unwrap().to_path_buf(),
    };
    check_source(&input, settings)
}

/// Runs on a thread with room for deep trees, as the CLI's pool does.
pub fn with_big_stack<R: Send + 'static>(job: impl FnOnce() -> R + Send + 'static) -> R {
    std::thread::Builder::new()
        .stack_size(256 << 20)
        .spawn(job)
        .unwrap()
        .join()
        .unwrap()
}

/// The shared/ folder beside the checkout, when present. CI has it, so there a
/// missing folder fails the test instead of skipping it.
pub fn shared() -> Option<PathBuf> {
    let path = root().join("../shared");
    if path.is_dir() {
        return Some(path);
    }
    if std::env::var("CI").is_ok_and(|v| v == "true") {
        panic!("CI=true but ../shared is missing");
    }
    eprintln!("../shared not found: a test that reads it did not run");
    None
}

/// Whether `glslangValidator` is installed. CI installs it (`.ci/run`), so there
/// a missing tool is a failure, not a skipped cross-check.
pub fn glslang_available() -> bool {
    let available = std::process::Command::new("glslangValidator")
        .arg("--version")
        .output()
        .is_ok();
    if !available {
        if std::env::var("CI").is_ok_and(|v| v == "true") {
            panic!("CI=true but glslangValidator is missing (apt-get install glslang-tools)");
        }
        eprintln!("glslangValidator not found: the glslang cross-check did not run");
    }
    available
}

/// Whether an OpenGL driver is reachable through EGL, asked of glint's own GL
/// child (`glint __gl-oracle`, exit 0 when it created its contexts). CI
/// installs Mesa (`.ci/run`), so there a missing driver is a failure.
pub fn gl_available() -> bool {
    let empty = tempfile::NamedTempFile::new().unwrap();
    let available = std::process::Command::new(env!("CARGO_BIN_EXE_glint"))
        .arg("__gl-oracle")
        .arg(empty.path())
        .env("MESA_SHADER_CACHE_DISABLE", "true")
        .output()
        .is_ok_and(|o| o.status.success());
    if !available {
        if std::env::var("CI").is_ok_and(|v| v == "true") {
            panic!("CI=true but no OpenGL driver is reachable through EGL (apt-get install libegl1 libegl-mesa0 libgl1-mesa-dri)");
        }
        eprintln!("no OpenGL driver through EGL: the gl cross-check did not run");
    }
    available
}

/// The headless browser, when installed (`chromium`, installed by `.ci/run`;
/// a missing browser under `CI=true` is a failure).
#[allow(dead_code)]
pub fn chromium() -> Option<PathBuf> {
    for name in ["chromium", "chromium-browser", "google-chrome"] {
        let found = std::process::Command::new("which")
            .arg(name)
            .output()
            .ok()
            .filter(|o| o.status.success())
            .map(|o| PathBuf::from(String::from_utf8_lossy(&o.stdout).trim()));
        if found.is_some() {
            return found;
        }
    }
    if std::env::var("CI").is_ok_and(|v| v == "true") {
        panic!("CI=true but chromium is missing (apt-get install chromium)");
    }
    eprintln!("chromium not found: the HTML cost report was not checked in a browser");
    None
}

/// Whether headless Neovim is installed. CI installs it (`.ci/run`), so there
/// a missing editor is a failure, not a skipped test.
pub fn nvim_available() -> bool {
    let available = std::process::Command::new("nvim")
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success());
    if !available {
        if std::env::var("CI").is_ok_and(|v| v == "true") {
            panic!("CI=true but nvim is missing (apt-get install neovim)");
        }
        eprintln!("nvim not found: the editor test did not run");
    }
    available
}

/// Why `glint stress` (exit 2) refused a shader, from its stderr without the
/// path; asserts that the reason is one of `allowed` (prefixes).
pub fn stress_refusal<'a>(shown: &str, stderr: &'a str, allowed: &[&str]) -> &'a str {
    let reason = stderr
        .trim()
        .split_once("`: ")
        .map_or(stderr.trim(), |(_, why)| why);
    assert!(
        allowed.iter().any(|prefix| reason.starts_with(prefix)),
        "{shown}: {stderr}"
    );
    reason
}
