//! Snapshot-testing your own shaders' diagnostics with insta: a complete
//! example. Copy this folder into your project, add to your Cargo.toml
//!
//! ```toml
//! [dev-dependencies]
//! glint = { git = "…" }   # or { path = "…" }
//! insta = { version = "1", features = ["glob"] }
//! ```
//!
//! and run `cargo test` (`cargo insta review` after a change). glint's own CI
//! runs it as the example `shader-snapshots` (`test = true` in glint's
//! Cargo.toml), so `cargo test --all-targets` runs these tests.
//!
//! Two ways, the same diagnostics:
//! - the library: `glint::lint::check_source` on each shader, rendered one
//!   line per diagnostic (`glint check --format short`'s lines);
//! - the CLI: `glint check --format json`, whose JSON is a stable contract
//!   (`glint/diagnostics/v1`, docs/json.md), for projects that do not build
//!   glint as a dependency.
//!
//! `cargo run --example shader-snapshots` prints what the library test snapshots.

use std::path::{Path, PathBuf};

/// The folder of this example (the shaders are in `shaders/`).
fn here() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/shader-snapshots")
}

/// A shader's diagnostics, one per line, with the path relative to this
/// folder so that the snapshot does not depend on where the project lives.
pub fn diagnostics(path: &Path) -> String {
    let input = glint::lint::Input {
        path: path.strip_prefix(here()).unwrap_or(path).to_path_buf(),
        bytes: std::fs::read(path).expect("a readable shader"),
        stage: None,
        directory: path.parent().expect("a file in a folder").to_path_buf(),
    };
    // Your project's glint.toml, if it has one; the defaults otherwise.
    let settings = match glint::cli::config::find(&here()) {
        Some(config) => glint::cli::config::load_settings(&config).expect("a valid glint.toml"),
        None => glint::lint::Settings::default(),
    };
    let reports = glint::lint::check_source(&input, &settings);
    let text = glint::report::render_short(&reports);
    if text.is_empty() {
        "no diagnostics\n".to_owned()
    } else {
        text
    }
}

fn main() {
    let mut shaders: Vec<PathBuf> = std::fs::read_dir(here().join("shaders"))
        .expect("the shaders folder")
        .flatten()
        .map(|entry| entry.path())
        .collect();
    shaders.sort();
    for shader in shaders {
        print!("{}", diagnostics(&shader));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// One snapshot per shader (`snapshots/shader_snapshots__tests__library@NAME.snap`).
    #[test]
    fn library() {
        insta::glob!("shaders/*.*", |path| {
            insta::assert_snapshot!(diagnostics(path));
        });
    }

    /// The glint to run: `$GLINT`, else the one cargo built beside this test
    /// (`cargo test --all-targets` builds it), else `glint` on the PATH.
    fn glint_binary() -> Option<PathBuf> {
        if let Some(path) = std::env::var_os("GLINT") {
            return Some(path.into());
        }
        let built = std::env::current_exe()
            .ok()?
            .parent()? // target/debug/examples
            .parent()? // target/debug
            .join("glint");
        if built.is_file() {
            return Some(built);
        }
        std::process::Command::new("glint")
            .arg("--version")
            .output()
            .ok()
            .filter(|out| out.status.success())
            .map(|_| PathBuf::from("glint"))
    }

    /// The CLI's JSON for every shader, as one snapshot: the codes, positions,
    /// severities and messages of `glint check --format json` (the whole JSON
    /// would pin glint's version and every note's wording too; snapshot it
    /// whole if you want that).
    #[test]
    fn cli_json() {
        let Some(glint) = glint_binary() else {
            assert!(
                std::env::var("CI").map_or(true, |ci| ci != "true"),
                "CI=true but no glint binary (set GLINT, or build it)"
            );
            eprintln!("skipped: no glint binary (set GLINT, or `cargo install --path .`)");
            return;
        };
        let out = std::process::Command::new(glint)
            .args(["check", "--format", "json", "--no-cache", "shaders"])
            .current_dir(here())
            .output()
            .expect("glint runs");
        // Exit 1: `broken.frag` has errors (2 would be a usage or I/O error).
        assert_eq!(
            out.status.code(),
            Some(1),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let json: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
        let mut lines = Vec::new();
        for file in json["files"].as_array().expect("files") {
            lines.push(format!(
                "{} ({})",
                file["path"].as_str().unwrap_or("?"),
                file["verdict"]
            ));
            for diagnostic in file["diagnostics"].as_array().into_iter().flatten() {
                lines.push(format!(
                    "  {}:{} {} {} {}",
                    diagnostic["range"]["start"]["line"],
                    diagnostic["range"]["start"]["column"],
                    diagnostic["severity"].as_str().unwrap_or("?"),
                    diagnostic["code"].as_str().unwrap_or("?"),
                    diagnostic["message"].as_str().unwrap_or("?"),
                ));
            }
        }
        insta::assert_snapshot!(lines.join("\n"));
    }
}
