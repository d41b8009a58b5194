//! A user's first minutes: `glint init`, the pre-commit hook, the README's
//! recipes, the generated option reference and the progress bar.

mod common;

use std::path::Path;
use std::process::{Command, Stdio};

fn glint_in(dir: &Path, args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_glint"))
        .args(args)
        .current_dir(dir)
        .stdin(Stdio::null())
        .output()
        .unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn init_writes_a_config_the_loader_reads_and_never_overwrites_one() {
    let dir = tempfile::tempdir().unwrap();
    let root = dir.path();
    std::fs::create_dir_all(root.join("shaders")).unwrap();
    std::fs::write(
        root.join("shaders/a.vert"),
        "#version 330 core\nvoid main() { gl_Position = vec4(0.0); }\n",
    )
    .unwrap();
    std::fs::write(
        root.join("shaders/a.frag"),
        "#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n",
    )
    .unwrap();
    std::fs::write(
        root.join("shaders/b.frag"),
        "#version 330 core\nout vec4 c;\nvoid main() { c = vec4(0.5); }\n",
    )
    .unwrap();
    // No `#version`: glint would read it as 1.10, where `out` does not exist.
    std::fs::write(
        root.join("shaders/plain.frag"),
        "out vec4 c;\nvoid main() { c = vec4(0.0); }\n",
    )
    .unwrap();
    let (code, stdout, stderr) = glint_in(root, &["init"]);
    assert_eq!(code, 0, "{stderr}");
    assert!(stdout.contains("4 shaders found"), "{stdout}");
    let text = std::fs::read_to_string(root.join("glint.toml")).unwrap();
    assert!(text.contains("#   fragment: 3\n#   vertex: 1\n"), "{text}");
    assert!(text.contains("\ndefault-version = \"330 core\"\n"), "{text}");
    assert!(text.contains("\ntarget-env = \"opengl\"\n"), "{text}");
    assert!(text.contains("# [[program]]\n"), "{text}");

    // The config loader reads it, and it means what it says.
    let path = root.join("glint.toml");
    let (file, source) = glint::cli::config::load(&path).unwrap();
    let mut settings = glint::lint::Settings::default();
    glint::cli::config::apply(&file, &source, &path, &mut settings).unwrap();
    assert_eq!(
        settings.default_version,
        (330, glint::sema::version::Profile::Core)
    );
    assert!(!settings.vulkan);
    // Uncommented, the `[[program]]` example is a valid program too.
    let uncommented = text.replace("# [[program]]", "[[program]]").replace(
        "# name = \"forward\"\n# shaders = [\"shaders/forward.vert\", \"shaders/forward.frag\"]",
        "name = \"forward\"\nshaders = [\"shaders/a.vert\", \"shaders/a.frag\"]",
    );
    std::fs::write(&path, &uncommented).unwrap();
    let (file, _) = glint::cli::config::load(&path).unwrap();
    assert_eq!(file.program.len(), 1);
    std::fs::write(&path, &text).unwrap();

    // With the guessed default version, the file without `#version` is clean.
    let (code, stdout, _) = glint_in(root, &["check", "--no-cache", "."]);
    assert_eq!(code, 0, "{stdout}");

    // A second run refuses; `--force` replaces.
    std::fs::write(&path, "# mine\n").unwrap();
    let (code, _, stderr) = glint_in(root, &["init"]);
    assert_eq!(code, 2);
    assert!(stderr.contains("exists; pass `--force` to replace it"), "{stderr}");
    assert_eq!(std::fs::read_to_string(&path).unwrap(), "# mine\n");
    let (code, _, _) = glint_in(root, &["init", "--force"]);
    assert_eq!(code, 0);
    assert_eq!(std::fs::read_to_string(&path).unwrap(), text);
}

#[test]
fn init_guesses_vulkan_from_vulkan_only_layouts() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("v.frag"),
        "#version 450\nlayout(set = 0, binding = 1) uniform sampler2D t;\nlayout(location = 0) out vec4 c;\nvoid main() { c = texture(t, vec2(0.0)); }\n",
    )
    .unwrap();
    let (code, stdout, _) = glint_in(dir.path(), &["init", "--stdout"]);
    assert_eq!(code, 0);
    assert!(stdout.contains("\ntarget-env = \"vulkan\"\n"), "{stdout}");
    assert!(stdout.contains("\ndefault-version = \"450\"\n"), "{stdout}");
    assert!(!dir.path().join("glint.toml").exists());
}

#[derive(serde::Deserialize)]
struct Hook {
    id: String,
    entry: String,
    language: String,
    #[serde(default)]
    files: Option<String>,
    #[serde(default = "yes")]
    pass_filenames: bool,
}

fn yes() -> bool {
    true
}

/// pre-commit runs `entry` plus the staged files (unless `pass_filenames:
/// false`): every hook's arguments are ones the CLI accepts, on a clean and
/// on a broken shader, and `files` takes exactly the names whose extension
/// gives the stage.
#[test]
fn the_pre_commit_hooks_run_as_pre_commit_runs_them() {
    let text = std::fs::read_to_string(common::root().join(".pre-commit-hooks.yaml")).unwrap();
    let hooks: Vec<Hook> = serde_yaml::from_str(&text).unwrap();
    assert_eq!(
        hooks.iter().map(|h| h.id.as_str()).collect::<Vec<_>>(),
        ["glint", "glint-all"]
    );
    let dir = tempfile::tempdir().unwrap();
    let root = dir.path();
    // `glint-all` checks the library through its includer only.
    std::fs::write(
        root.join("ok.frag"),
        "#version 330 core\n#extension GL_GOOGLE_include_directive : require\nuniform vec4 tint;\n#include \"lib.glsl\"\nout vec4 c;\nvoid main() { c = shade(); }\n",
    )
    .unwrap();
    std::fs::write(root.join("lib.glsl"), "vec4 shade() { return tint; }\n").unwrap();
    for hook in &hooks {
        assert_eq!(hook.language, "rust");
        let words: Vec<&str> = hook.entry.split_whitespace().collect();
        assert_eq!(words[0], "glint", "{}", hook.entry);
        let mut args: Vec<&str> = words[1..].to_vec();
        if hook.pass_filenames {
            args.push("ok.frag");
        }
        let (code, stdout, stderr) = glint_in(root, &args);
        assert_eq!(code, 0, "{}: {stdout}{stderr}", hook.entry);
        assert!(!root.join(".glint-cache").exists());
        if hook.pass_filenames {
            let pattern = regex::Regex::new(hook.files.as_deref().unwrap()).unwrap();
            for name in ["a.vert", "a.TESC", "a.tese", "a.geom", "a.frag", "a.comp", "a.vs", "a.fsh", "a.frag.glsl"] {
                assert!(pattern.is_match(name), "{name}");
                assert!(glint::syntax::Stage::from_path(Path::new(name)).is_some());
            }
            for name in ["lib.glsl", "a.txt", "frag", "a.frag.bak", "README.md"] {
                assert!(!pattern.is_match(name), "{name}");
            }
            std::fs::write(root.join("bad.frag"), "void main() { x }\n").unwrap();
            let mut args: Vec<&str> = words[1..].to_vec();
            args.push("bad.frag");
            let (code, stdout, _) = glint_in(root, &args);
            assert_eq!(code, 1, "{stdout}");
            assert!(stdout.contains("\nbad.frag:1:16: error[GL0001]: "), "{stdout}");
            std::fs::remove_file(root.join("bad.frag")).unwrap();
        }
    }
}
