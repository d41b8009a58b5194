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
    assert!(
        text.contains("\ndefault-version = \"330 core\"\n"),
        "{text}"
    );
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
    assert!(
        stderr.contains("exists; pass `--force` to replace it"),
        "{stderr}"
    );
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
    // `std430` is Vulkan-only on uniform blocks, not on buffers: OpenGL.
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("r.comp"),
        "#version 430 core\nlayout(local_size_x = 64) in;\nlayout(std430, binding = 0) buffer Data { float v[]; };\nvoid main() { v[gl_GlobalInvocationID.x] = 0.0; }\n",
    )
    .unwrap();
    let (code, stdout, _) = glint_in(dir.path(), &["init", "--stdout"]);
    assert_eq!(code, 0);
    assert!(stdout.contains("\ntarget-env = \"opengl\"\n"), "{stdout}");
}

/// The README's quick start: the corpus has shaders wrong on purpose, so
/// `check` exits 1 without `--exit-zero` and 0 with it.
#[test]
fn the_quick_start_exits_as_documented() {
    let readme = std::fs::read_to_string(common::root().join("README.md")).unwrap();
    assert!(readme.contains("cargo run --release -- check --exit-zero corpus/"));
    let root = common::root();
    assert_eq!(
        glint_in(&root, &["check", "--no-cache", "--exit-zero", "corpus/"]).0,
        0
    );
    assert_eq!(glint_in(&root, &["check", "--no-cache", "corpus/"]).0, 1);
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
            for name in [
                "a.vert",
                "a.TESC",
                "a.tese",
                "a.geom",
                "a.frag",
                "a.comp",
                "a.vs",
                "a.fsh",
                "a.frag.glsl",
            ] {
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
            assert!(
                stdout.contains("\nbad.frag:1:16: error[GL0001]: "),
                "{stdout}"
            );
            std::fs::remove_file(root.join("bad.frag")).unwrap();
        }
    }
}

/// `docs/cli.md` is generated from the clap definitions; `GLINT_BLESS=1` rewrites it.
#[test]
fn the_cli_reference_is_current() {
    let path = common::root().join("docs/cli.md");
    let generated = glint::cli::reference::markdown();
    if std::env::var("GLINT_BLESS").is_ok() {
        std::fs::write(&path, &generated).unwrap();
    }
    let written = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        written == generated,
        "docs/cli.md is stale: run `GLINT_BLESS=1 cargo test --test workflow`"
    );
}

/// The fenced blocks of the README in `language`.
fn readme_blocks(language: &str) -> Vec<String> {
    let text = std::fs::read_to_string(common::root().join("README.md")).unwrap();
    let mut blocks = Vec::new();
    let mut current: Option<String> = None;
    for line in text.lines() {
        match &mut current {
            Some(block) if line.trim_start().starts_with("```") => {
                blocks.push(std::mem::take(block));
                current = None;
            }
            Some(block) => {
                block.push_str(line);
                block.push('\n');
            }
            None if line.trim_start() == format!("```{language}") => current = Some(String::new()),
            None => {}
        }
    }
    blocks
}

/// Runs a recipe's shell line with the glint under test first on the PATH.
fn shell(dir: &Path, line: &str) -> (i32, String) {
    let bin = Path::new(env!("CARGO_BIN_EXE_glint")).parent().unwrap();
    let path = format!(
        "{}:{}",
        bin.display(),
        std::env::var("PATH").unwrap_or_default()
    );
    let out = Command::new("sh")
        .args(["-c", line])
        .current_dir(dir)
        .env("PATH", path)
        .output()
        .unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
    )
}

#[test]
fn the_github_actions_recipe_runs_and_exits_as_documented() {
    let block = readme_blocks("yaml")
        .into_iter()
        .find(|b| b.contains("upload-sarif"))
        .expect("the GitHub Actions recipe");
    let workflow: serde_yaml::Value = serde_yaml::from_str(&block).unwrap();
    let steps = workflow["jobs"]["glint"]["steps"].as_sequence().unwrap();
    let glint_steps: Vec<&str> = steps
        .iter()
        .filter_map(|s| s["run"].as_str())
        .filter(|run| run.starts_with("glint "))
        .collect();
    assert_eq!(glint_steps.len(), 2, "{glint_steps:?}");
    let upload = steps
        .iter()
        .find(|s| {
            s["uses"]
                .as_str()
                .is_some_and(|u| u.starts_with("github/codeql-action/upload-sarif@"))
        })
        .expect("an upload-sarif step");
    let sarif_file = upload["with"]["sarif_file"].as_str().unwrap();
    assert_eq!(upload["if"].as_str(), Some("always()"));

    let dir = tempfile::tempdir().unwrap();
    let root = dir.path();
    std::fs::create_dir_all(root.join("shaders")).unwrap();
    std::fs::write(
        root.join("shaders/ok.frag"),
        "#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n",
    )
    .unwrap();
    // Clean shaders: both steps pass.
    for line in &glint_steps {
        assert_eq!(shell(root, line).0, 0, "{line}");
    }
    std::fs::write(
        root.join("shaders/bad.frag"),
        "#version 330 core\nvoid main() { x }\n",
    )
    .unwrap();
    let (code, stdout) = shell(root, glint_steps[0]);
    assert_eq!(code, 1, "{stdout}");
    assert!(
        stdout.contains("::error file=shaders/bad.frag,line=2,"),
        "{stdout}"
    );
    let (code, _) = shell(root, glint_steps[1]);
    assert_eq!(code, 0);
    let sarif: serde_json::Value =
        serde_json::from_slice(&std::fs::read(root.join(sarif_file)).unwrap()).unwrap();
    assert_eq!(sarif["version"], "2.1.0");
    let results = sarif["runs"][0]["results"].as_array().unwrap();
    assert!(
        results.iter().any(|r| r["ruleId"] == "GL0001"),
        "{results:#?}"
    );
}

#[test]
fn the_pre_commit_recipe_names_hooks_that_exist() {
    let block = readme_blocks("yaml")
        .into_iter()
        .find(|b| b.contains(".pre-commit-config.yaml"))
        .expect("the pre-commit recipe");
    let config: serde_yaml::Value = serde_yaml::from_str(&block).unwrap();
    let hooks: Vec<Hook> = serde_yaml::from_str(
        &std::fs::read_to_string(common::root().join(".pre-commit-hooks.yaml")).unwrap(),
    )
    .unwrap();
    let used = config["repos"][0]["hooks"].as_sequence().unwrap();
    assert!(!used.is_empty());
    for hook in used {
        let id = hook["id"].as_str().unwrap();
        assert!(hooks.iter().any(|h| h.id == id), "no hook `{id}`");
    }
    let readme = std::fs::read_to_string(common::root().join("README.md")).unwrap();
    for hook in &hooks {
        assert!(
            readme.contains(&format!("`{}`", hook.id)),
            "{} undocumented",
            hook.id
        );
    }
}

/// The editor snippets start `glint lsp`, a command that exists.
#[test]
fn the_editor_snippets_start_the_language_server() {
    let helix: toml::Value = toml::from_str(
        readme_blocks("toml")
            .iter()
            .find(|b| b.contains("[language-server.glint]"))
            .expect("the Helix snippet"),
    )
    .unwrap();
    assert_eq!(
        helix["language-server"]["glint"]["command"].as_str(),
        Some("glint")
    );
    assert_eq!(
        helix["language-server"]["glint"]["args"]
            .as_array()
            .unwrap(),
        &[toml::Value::String("lsp".into())]
    );
    assert_eq!(
        helix["language"][0]["language-servers"][0].as_str(),
        Some("glint")
    );
    let lua = readme_blocks("lua").concat();
    assert!(lua.contains("cmd = { \"glint\", \"lsp\" }"), "{lua}");
    let ts = readme_blocks("ts").concat();
    assert!(
        ts.contains("{ command: \"glint\", args: [\"lsp\"] }"),
        "{ts}"
    );
    let (code, stdout, _) = glint_in(&common::root(), &["lsp", "--help"]);
    assert_eq!(code, 0, "{stdout}");
}

/// Every `--option` the README names is one some command has, every
/// command appears in its Usage block, and the rule count is the registry's.
#[test]
fn the_readme_names_only_options_that_exist_and_the_right_counts() {
    use clap::CommandFactory;
    let readme = std::fs::read_to_string(common::root().join("README.md")).unwrap();
    let mut root = glint::cli::Cli::command();
    root.build();
    let mut longs = std::collections::BTreeSet::new();
    let mut stack = vec![&root];
    while let Some(command) = stack.pop() {
        longs.extend(command.get_arguments().filter_map(|a| a.get_long()));
        stack.extend(command.get_subcommands());
    }
    // Options of other tools in the README's commands.
    let others = [
        "release",
        "all-targets",
        "path",
        "example",
        "bench",
        "locked",
        "git",
        "test",
        "replot",
    ];
    let pattern = regex::Regex::new(r"(?:^|[^A-Za-z0-9-])--([a-z][a-z0-9-]*)").unwrap();
    let mut unknown = Vec::new();
    for captures in pattern.captures_iter(&readme) {
        let name = &captures[1];
        if !longs.contains(name) && !others.contains(&name) {
            unknown.push(name.to_owned());
        }
    }
    assert!(
        unknown.is_empty(),
        "the README names options no command has: {unknown:?}"
    );
    let usage = readme_section(&readme, "## Usage");
    for command in root.get_subcommands().filter(|c| !c.is_hide_set()) {
        let name = command.get_name();
        if name == "help" {
            continue;
        }
        assert!(
            usage.contains(&format!("glint {name}"))
                || (name == "check" && usage.contains("glint [check]")),
            "`glint {name}` is missing from the README's Usage"
        );
    }
    let count = glint::lint::registry::RULES.len();
    assert!(
        readme.contains(&format!("`glint rules` lists them ({count})")),
        "the README's rule count is not {count}"
    );
}

fn readme_section<'a>(readme: &'a str, heading: &str) -> &'a str {
    let start = readme.find(heading).unwrap();
    let rest = &readme[start + heading.len()..];
    let end = rest.find("\n## ").unwrap_or(rest.len());
    &rest[..end]
}

/// More files than the progress bar's threshold, stderr a pipe: nothing on
/// stderr, in the human format as in the machine ones.
#[test]
fn no_progress_bar_when_stderr_is_not_a_terminal() {
    let dir = tempfile::tempdir().unwrap();
    for index in 0..=glint::cli::progress::MANY_FILES {
        std::fs::write(
            dir.path().join(format!("s{index}.frag")),
            format!("#version 330 core\nout vec4 c;\nvoid main() {{ c = vec4({index}.0); }}\n"),
        )
        .unwrap();
    }
    for format in ["human", "json", "short"] {
        let (code, stdout, stderr) = glint_in(
            dir.path(),
            &[
                "check",
                "--no-cache",
                "--no-config",
                "--format",
                format,
                ".",
            ],
        );
        assert_eq!(code, 0, "{stdout}");
        assert_eq!(stderr, "", "--format {format}");
    }
}
