//! `glint init`: writes a commented `glint.toml` for the shaders of a folder:
//! the stages found, the default version and target environment guessed
//! from the files, and a `[[program]]` example left commented out. Never
//! overwrites a config unless `--force`.

use std::collections::BTreeMap;
use std::path::PathBuf;
use std::process::ExitCode;

use clap::Args;

use super::{files, ToolError};
use crate::syntax::{directives, Stage};

#[derive(Args, Debug, Clone)]
pub struct InitArgs {
    /// The project folder: its shaders are scanned and `glint.toml` is written there.
    #[arg(default_value = ".")]
    folder: PathBuf,
    /// Replace an existing `glint.toml`.
    #[arg(long)]
    force: bool,
    /// Print the config instead of writing it.
    #[arg(long)]
    stdout: bool,
}

pub(super) fn run(args: InitArgs) -> Result<ExitCode, ToolError> {
    if !args.folder.is_dir() {
        return Err(ToolError::Usage(format!(
            "`{}` is not a folder",
            args.folder.display()
        )));
    }
    let path = args.folder.join("glint.toml");
    if !args.stdout && !args.force && std::fs::symlink_metadata(&path).is_ok() {
        return Err(ToolError::Usage(format!(
            "`{}` exists; pass `--force` to replace it",
            path.display()
        )));
    }
    let shaders = files::collect(&args.folder).map_err(ToolError::Io)?;
    let mut found = Vec::new();
    for file in &shaders {
        let bytes = std::fs::read(file)
            .map_err(|e| ToolError::Io(format!("cannot read `{}`: {e}", file.display())))?;
        found.push((file.clone(), String::from_utf8_lossy(&bytes).into_owned()));
    }
    let text = config_text(&found);
    if args.stdout {
        print!("{text}");
        return Ok(ExitCode::SUCCESS);
    }
    crate::fix::write::write_output(
        &path,
        text.as_bytes(),
        crate::fix::WriteOptions { force: args.force },
    )
    .map_err(|e| ToolError::Io(format!("cannot write `{}`: {e}", path.display())))?;
    println!(
        "wrote `{}` ({} shader{} found); `glint config --show` prints what it resolves to",
        path.display(),
        found.len(),
        if found.len() == 1 { "" } else { "s" }
    );
    Ok(ExitCode::SUCCESS)
}

/// What `init` writes for these shaders (path, text).
pub fn config_text(shaders: &[(PathBuf, String)]) -> String {
    let mut stages: BTreeMap<&'static str, usize> = BTreeMap::new();
    let mut versions: BTreeMap<String, usize> = BTreeMap::new();
    let mut without_version = 0;
    let mut vulkan = Vec::new();
    for (path, text) in shaders {
        let stage = Stage::from_path(path).map_or(
            "unknown (.glsl: from `#pragma shader_stage`, `[stages]` or `--stage`)",
            Stage::name,
        );
        *stages.entry(stage).or_default() += 1;
        match directives::scan(0, text).version {
            Some(version) => {
                let number = version.number.map(|n| n.text).unwrap_or_default();
                let spelled = match version.profile {
                    Some(profile) => format!("{number} {}", profile.text),
                    None => number,
                };
                *versions.entry(spelled).or_default() += 1;
            }
            None => without_version += 1,
        }
        if uses_vulkan_layouts(text) {
            vulkan.push(crate::report::display_path(path));
        }
    }
    // The most common `#version` in the project is the best guess for the
    // files that have none; ties go to the lowest, as glint sorts them.
    let guessed = versions
        .iter()
        .max_by(|a, b| a.1.cmp(b.1).then(b.0.cmp(a.0)))
        .map(|(spelled, _)| spelled.clone())
        .filter(|spelled| super::config::parse_default_version(spelled).is_some());

    let mut out = String::new();
    out.push_str("# glint.toml, written by `glint init`. Every key is optional; see the\n");
    out.push_str("# README (Configuration) and `glint config --show` for what it resolves to.\n\n");
    let plural = |n: usize| if n == 1 { "" } else { "s" };
    out.push_str(&format!(
        "# Found {} shader{}:\n",
        shaders.len(),
        plural(shaders.len())
    ));
    for (stage, count) in &stages {
        out.push_str(&format!("#   {stage}: {count}\n"));
    }
    if !versions.is_empty() {
        let list: Vec<String> = versions
            .iter()
            .map(|(spelled, count)| format!("`#version {spelled}` ({count})"))
            .collect();
        out.push_str(&format!("# Declared versions: {}.\n", list.join(", ")));
    }
    out.push('\n');
    out.push_str(&format!(
        "# The version of shaders without `#version` ({without_version} here).\n"
    ));
    match &guessed {
        Some(spelled) => {
            out.push_str("# Guessed: the version most of the project's shaders declare.\n");
            out.push_str(&format!(
                "default-version = {}\n",
                super::toml_string(spelled)
            ));
        }
        None => {
            out.push_str(
                "# No shader declares one: glint compiles such files as GLSL 1.10, as a GL\n",
            );
            out.push_str("# compiler does. Say what your loader prepends, e.g. \"330 core\" or \"300 es\".\n");
            out.push_str("# default-version = \"330 core\"\n");
        }
    }
    out.push('\n');
    out.push_str("# `opengl` or `vulkan` (GL_KHR_vulkan_glsl: `set`, `push_constant`...).\n");
    if vulkan.is_empty() {
        out.push_str("# Guessed: no shader uses a Vulkan-only layout.\n");
        out.push_str("target-env = \"opengl\"\n");
    } else {
        let shown: Vec<&str> = vulkan.iter().take(3).map(String::as_str).collect();
        out.push_str(&format!(
            "# Guessed: Vulkan-only layouts in {}{}.\n",
            shown.join(", "),
            if vulkan.len() > 3 { ", ..." } else { "" }
        ));
        out.push_str("target-env = \"vulkan\"\n");
    }
    out.push_str(
        "
# Rules: codes, names or categories (`glint rules`).
# extend-select = [\"pedantic\"]
# ignore = [\"GL0305\"]

# Folders `#include <...>` searches, and files never checked alone.
# include = [\"shaders/include\"]
# exclude = [\"vendor/**\"]

# Stages of files whose extension does not say (`.glsl`).
# [stages]
# \"shaders/*.vs.glsl\" = \"vertex\"

# A program: its shaders are linked together and checked across stages.
# [[program]]
# name = \"forward\"
# shaders = [\"shaders/forward.vert\", \"shaders/forward.frag\"]
",
    );
    out
}

/// Whether `text` has a `layout(...)` naming an identifier that exists only
/// for Vulkan: every row of `rules/layout.toml` with its name is `vulkan_only`
/// (`std430` is Vulkan-only on uniform blocks, not on buffers).
fn uses_vulkan_layouts(text: &str) -> bool {
    let layouts = &crate::sema::builtins::builtins().layouts;
    let vulkan_only = |word: &str| {
        let mut rows = layouts.iter().filter(|row| row.name == word).peekable();
        rows.peek().is_some() && rows.all(|row| row.vulkan_only)
    };
    let mut rest = text;
    while let Some(at) = rest.find("layout") {
        rest = &rest[at + "layout".len()..];
        let Some(open) = rest.trim_start().strip_prefix('(') else {
            continue;
        };
        let inside = open.split(')').next().unwrap_or("");
        let vulkan = inside
            .split(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
            .filter(|word| !word.is_empty())
            .any(vulkan_only);
        if vulkan {
            return true;
        }
    }
    false
}
