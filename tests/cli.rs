//! Snapshot tests of real invocations: exit codes and every format.

mod common;

use std::io::Write;
use std::process::{Command, Stdio};

fn glint(args: &[&str], stdin: Option<&str>) -> (i32, String, String) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_glint"))
        .args(args)
        .current_dir(common::root())
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    if let Some(text) = stdin {
        // glint may exit before reading stdin (a usage error): ignore a broken pipe.
        let _ = child.stdin.take().unwrap().write_all(text.as_bytes());
    }
    drop(child.stdin.take());
    let out = child.wait_with_output().unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

const BAD: &str = "tests/fixtures/syntax/three_errors.frag";
const CLEAN: &str = "tests/fixtures/version/es300_valid.frag";

#[test]
fn exit_codes() {
    assert_eq!(glint(&["check", "--no-config", CLEAN], None).0, 0);
    assert_eq!(glint(&["check", "--no-config", BAD], None).0, 1);
    assert_eq!(
        glint(&["check", "--no-config", "--exit-zero", BAD], None).0,
        0
    );
    let warning = "tests/fixtures/extensions/unknown_enable.frag";
    assert_eq!(glint(&["check", "--no-config", warning], None).0, 0);
    assert_eq!(
        glint(
            &["check", "--no-config", "--fail-on", "warning", warning],
            None
        )
        .0,
        1
    );
    assert_eq!(
        glint(&["check", "--no-config", "--select", "NOPE", CLEAN], None).0,
        2
    );
}

#[test]
fn every_format() {
    for format in ["short", "json", "sarif", "github", "human"] {
        let (code, stdout, _) = glint(
            &[
                "check",
                "--no-config",
                "--color",
                "never",
                "--format",
                format,
                BAD,
            ],
            None,
        );
        assert_eq!(code, 1);
        insta::assert_snapshot!(
            format!("format_{format}"),
            stdout.replace(env!("CARGO_PKG_VERSION"), "VERSION")
        );
    }
}

#[test]
fn json_is_valid_and_lists_every_file() {
    let (_, stdout, _) = glint(
        &["check", "--no-config", "--format", "json", BAD, CLEAN],
        None,
    );
    let value: serde_json::Value = serde_json::from_str(&stdout).unwrap();
    assert_eq!(value["schema"], "glint/diagnostics/v1");
    assert_eq!(value["files"].as_array().unwrap().len(), 2);
    assert_eq!(value["files"][0]["verdict"], "reject");
    assert_eq!(value["files"][1]["verdict"], "accept");
}

#[test]
fn bad_config_points_into_the_toml() {
    let dir = std::env::temp_dir().join(format!("glint-cfg-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let config = dir.join("glint.toml");
    std::fs::write(&config, "select = [\"syntax\"]\nunknown-key = 1\n").unwrap();
    let (code, _, stderr) = glint(
        &["check", "--config", config.to_str().unwrap(), CLEAN],
        None,
    );
    assert_eq!(code, 2);
    assert!(
        stderr.contains("unknown field") && stderr.contains("unknown-key"),
        "{stderr}"
    );
}

#[test]
fn empty_folder_is_exit_two() {
    let dir = std::env::temp_dir().join(format!("glint-empty-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (code, _, stderr) = glint(&["check", "--no-config", dir.to_str().unwrap()], None);
    assert_eq!(code, 2);
    assert!(stderr.contains("no shaders found"), "{stderr}");
}

#[test]
fn stdin_needs_a_stage() {
    let source = "#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1.0) }\n";
    assert_eq!(glint(&["check", "--no-config", "-"], Some(source)).0, 2);
    let (code, stdout, _) = glint(
        &[
            "check",
            "--no-config",
            "--stage",
            "fragment",
            "--format",
            "short",
            "-",
        ],
        Some(source),
    );
    assert_eq!(code, 1);
    insta::assert_snapshot!("stdin_short", stdout);
}

#[test]
fn rules_and_explain_read_the_same_record() {
    let (code, stdout, _) = glint(&["rules", "--format", "json"], None);
    assert_eq!(code, 0);
    let value: serde_json::Value = serde_json::from_str(&stdout).unwrap();
    let first = &value["rules"][0];
    let (code, explained, _) = glint(&["explain", first["code"].as_str().unwrap()], None);
    assert_eq!(code, 0);
    assert!(explained.contains(first["docs"].as_str().unwrap().lines().next().unwrap()));
    assert_eq!(glint(&["explain", "no-such-rule"], None).0, 2);
}

#[test]
fn glslang_agrees_on_the_invalid_corpus() {
    if !common::glslang_available() {
        return;
    }
    // Every shader in corpus/invalid is rejected by both tools.
    for entry in std::fs::read_dir(common::root().join("corpus/invalid")).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "md") {
            continue;
        }
        let glslang = Command::new("glslangValidator")
            .arg(&path)
            .output()
            .unwrap();
        let ours = glint(&["check", "--no-config", path.to_str().unwrap()], None).0;
        assert_ne!(
            glslang.status.code(),
            Some(0),
            "glslang accepts {}",
            path.display()
        );
        assert_eq!(ours, 1, "glint accepts {}", path.display());
    }
}

#[test]
fn config_show_prints_the_resolved_settings() {
    let dir = std::env::temp_dir().join(format!("glint-show-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let config = dir.join("glint.toml");
    std::fs::write(&config, "default-version = \"100es\"\nignore = [\"GL0101\"]\n[severity]\nunknown-extension = \"error\"\n").unwrap();
    let (code, stdout, _) = glint(
        &["config", "--show", "--config", config.to_str().unwrap()],
        None,
    );
    assert_eq!(code, 0);
    let shown = stdout.replace(config.to_str().unwrap(), "CONFIG");
    // What it prints is a valid `glint.toml`, without Rust debug formatting.
    assert!(
        !shown.contains("None") && !shown.contains("Some("),
        "{shown}"
    );
    let parsed: toml::Value = toml::from_str(&shown).expect("config --show prints TOML");
    assert_eq!(parsed["ignore"], toml::Value::Array(vec!["GL0101".into()]));
    assert_eq!(
        parsed["severity"]["unknown-extension"].as_str(),
        Some("error")
    );
    assert!(parsed.get("select").is_none());
    let reread = dir.join("shown.toml");
    std::fs::write(&reread, &stdout).unwrap();
    let (code, again, _) = glint(
        &["config", "--show", "--config", reread.to_str().unwrap()],
        None,
    );
    assert_eq!(code, 0);
    assert_eq!(again.replace(reread.to_str().unwrap(), "CONFIG"), shown);
    insta::assert_snapshot!("config_show", shown);
}

#[test]
fn output_does_not_depend_on_the_thread_count() {
    let one = glint(
        &[
            "check",
            "--no-config",
            "--format",
            "json",
            "--jobs",
            "1",
            "corpus",
            "tests/fixtures",
        ],
        None,
    );
    let two = glint(
        &[
            "check",
            "--no-config",
            "--format",
            "json",
            "--jobs",
            "2",
            "corpus",
            "tests/fixtures",
        ],
        None,
    );
    assert_eq!(one.0, two.0);
    assert!(
        one.1 == two.1,
        "JSON output differs between --jobs 1 and --jobs 2"
    );
    assert!(one.1.len() > 1000);
}

#[test]
fn target_env_switches_the_vulkan_layouts() {
    let vulkan = "tests/fixtures/semantic/layout_vulkan.frag";
    let (code, out, _) = glint(&["check", "--no-config", "--format", "short", vulkan], None);
    assert_eq!(code, 1, "{out}");
    assert!(out.contains("GL0221"), "{out}");
    let (code, out, _) = glint(
        &["check", "--no-config", "--target-env", "vulkan", vulkan],
        None,
    );
    assert_eq!(code, 0, "{out}");
    let (code, _, err) = glint(
        &["check", "--no-config", "--target-env", "metal", vulkan],
        None,
    );
    assert_eq!(code, 2);
    assert!(err.contains("not a target environment"), "{err}");
}

fn glint_in(dir: &std::path::Path, args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_glint"))
        .args(args)
        .current_dir(dir)
        .output()
        .unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn fix_applies_safe_fixes_atomically_and_refuses_broken_files() {
    let dir = tempfile::tempdir().unwrap();
    let legacy = "#version 130\n// a comment that must survive\nuniform sampler2D tex;\nin vec2 uv;\nvarying vec4 tint;   /* spacing too */\nvoid main() { gl_FragColor = texture2D(tex, uv) * tint; }\n";
    let broken = "#version 330\nvoid main() { x = ; }\n";
    std::fs::write(dir.path().join("legacy.frag"), legacy).unwrap();
    std::fs::write(dir.path().join("broken.frag"), broken).unwrap();

    // --diff writes nothing and exits 1 when there is something to fix.
    let (code, out, err) = glint_in(dir.path(), &["fix", "--no-config", "--diff", "."]);
    assert_eq!(code, 1, "{out}{err}");
    assert!(
        out.contains("-varying vec4 tint;") && out.contains("+in vec4 tint;"),
        "{out}"
    );
    assert!(
        err.contains("not fixing") && err.contains("broken.frag"),
        "{err}"
    );
    assert_eq!(
        std::fs::read_to_string(dir.path().join("legacy.frag")).unwrap(),
        legacy
    );

    let (_, out, _) = glint_in(dir.path(), &["fix", "--no-config", "legacy.frag"]);
    assert!(out.contains("fixed 2 problems in 1 file"), "{out}");
    let fixed = std::fs::read_to_string(dir.path().join("legacy.frag")).unwrap();
    assert_eq!(
        fixed,
        legacy
            .replace("varying vec4", "in vec4")
            .replace("texture2D(", "texture(")
    );
    // Nothing is left over: no temporary file, and a second run changes nothing.
    let names: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .flatten()
        .map(|e| e.file_name())
        .collect();
    assert_eq!(names.len(), 2, "{names:?}");
    let (code, out, _) = glint_in(dir.path(), &["fix", "--no-config", "legacy.frag"]);
    assert_eq!(code, 0, "{out}");
    assert!(out.contains("fixed 0 problems"), "{out}");
    // The broken file is untouched.
    let (code, _, _) = glint_in(dir.path(), &["fix", "--no-config", "broken.frag"]);
    assert_eq!(code, 1);
    assert_eq!(
        std::fs::read_to_string(dir.path().join("broken.frag")).unwrap(),
        broken
    );
}

#[test]
fn fix_never_edits_a_macro_invocation() {
    let dir = tempfile::tempdir().unwrap();
    let source = "#version 130\nuniform sampler2D s;\nin vec2 uv;\nout vec4 color;\n#define TEX texture2D\n#define SAMPLE(at) texture2D(s, at)\nvoid main() { color = TEX(s, uv) + SAMPLE(uv) + texture2D(s, uv); }\n";
    std::fs::write(dir.path().join("macro.frag"), source).unwrap();
    let (_, out, err) = glint_in(dir.path(), &["fix", "--no-config", "macro.frag"]);
    assert!(out.contains("fixed 1 problem"), "{out}{err}");
    // Only the call written out is fixed: `TEX` and `SAMPLE(uv)` stand for
    // the built-in, and replacing their text would rename the invocation.
    assert_eq!(
        std::fs::read_to_string(dir.path().join("macro.frag")).unwrap(),
        source.replace("+ texture2D(s, uv)", "+ texture(s, uv)")
    );
}

#[test]
fn migrate_diffs_by_default_and_writes_atomically() {
    let dir = tempfile::tempdir().unwrap();
    let source = common::root().join("corpus/migrate/reflection");
    for name in ["reflection.vert", "reflection.frag"] {
        std::fs::copy(source.join(name), dir.path().join(name)).unwrap();
    }
    let before = std::fs::read_to_string(dir.path().join("reflection.frag")).unwrap();
    let (code, out, err) = glint_in(dir.path(), &["migrate", "--no-config", "."]);
    assert_eq!(code, 0, "{out}{err}");
    assert!(
        out.contains("+#version 400 core") && out.contains("textureCube"),
        "{out}"
    );
    assert!(out.contains("uniforms to set:"), "{out}");
    assert_eq!(
        std::fs::read_to_string(dir.path().join("reflection.frag")).unwrap(),
        before
    );

    let (code, _, _) = glint_in(dir.path(), &["migrate", "--no-config", "--write", "."]);
    assert_eq!(code, 0);
    let after = std::fs::read_to_string(dir.path().join("reflection.frag")).unwrap();
    assert!(
        after.starts_with("#version 400 core") && after.contains("texture(environment"),
        "{after}"
    );
    let (code, out, _) = glint_in(dir.path(), &["check", "--no-config", "--no-cache", "."]);
    assert_eq!(code, 0, "{out}");
    // A second migration changes nothing.
    let (_, out, _) = glint_in(dir.path(), &["migrate", "--no-config", "."]);
    assert!(!out.contains("+++"), "{out}");
    let names: Vec<_> = std::fs::read_dir(dir.path()).unwrap().flatten().collect();
    assert_eq!(names.len(), 2);
}

#[test]
fn link_reports_the_program_and_exits_one_on_errors() {
    let (code, out, _) = glint(
        &[
            "link",
            "--no-config",
            "corpus/phong/phong.vert",
            "corpus/phong/phong.frag",
        ],
        None,
    );
    assert_eq!(code, 0, "{out}");
    assert!(out.contains("0 errors"), "{out}");
    let (code, out, _) = glint(
        &[
            "link",
            "--no-config",
            "--format",
            "json",
            "corpus/phong-core/phong.vert",
            "corpus/phong/phong.frag",
        ],
        None,
    );
    assert_eq!(code, 1, "{out}");
    let json: serde_json::Value = serde_json::from_str(&out).unwrap();
    let diagnostics = json["programs"][0]["diagnostics"].as_array().unwrap();
    assert!(
        diagnostics.iter().any(|d| d["message"]
            .as_str()
            .unwrap()
            .contains("has no matching vertex output")),
        "{out}"
    );
}

#[test]
fn debug_uniformity_prints_each_statement_and_the_cause_graph() {
    let file = "tests/fixtures/uniformity/phong_branch.frag";
    let (code, text, _) = glint(&["debug", "uniformity", file], None);
    assert_eq!(code, 0);
    insta::assert_snapshot!("debug_uniformity", text);
    let (code, dot, _) = glint(&["debug", "uniformity", "--dot", file], None);
    assert_eq!(code, 0);
    assert!(dot.starts_with("digraph uniformity {"));
    assert!(dot.contains("control flow depends on a possibly non-uniform value"));
    insta::assert_snapshot!("debug_uniformity_dot", dot);
}

#[test]
fn a_piped_stdin_with_a_stage_and_no_path_is_read() {
    let shader =
        "#version 330 core\nout vec4 color;\nvoid main() { color = vec4(missing_name); }\n";
    let (code, stdout, stderr) = glint(
        &[
            "check",
            "--no-config",
            "--no-cache",
            "--stage",
            "fragment",
            "--format",
            "short",
        ],
        Some(shader),
    );
    assert_eq!(code, 1, "{stdout}{stderr}");
    assert!(stdout.starts_with("<stdin>:3:"), "{stdout}");
    assert!(stdout.contains("missing_name"), "{stdout}");
    assert_eq!(stdout.lines().count(), 1, "only stdin is checked: {stdout}");
}

#[test]
fn config_errors_point_at_the_value_of_the_key() {
    let dir = tempfile::tempdir().unwrap();
    let config = dir.path().join("glint.toml");
    let run = |text: &str| {
        std::fs::write(&config, text).unwrap();
        let (code, _, stderr) = glint(
            &["config", "--show", "--config", config.to_str().unwrap()],
            None,
        );
        assert_eq!(code, 2, "{stderr}");
        stderr.replace(config.to_str().unwrap(), "CONFIG")
    };
    // The first `999` of the text is in a comment, the second in a define.
    let version = run("# not 999\n[defines]\nGL9999 = \"999\"\n\n[other]\n");
    assert!(version.contains("unknown field"), "{version}");
    let version = run("# not 999\ndefault-version = \"999\"\n");
    assert!(version.contains("`999` is not a GLSL version"), "{version}");
    assert!(version.contains("CONFIG:2:19"), "{version}");
    let ignore = run("# GL9999 is a typo\nignore = [\"GL0101\", \"GL9999\"]\n");
    assert!(ignore.contains("`GL9999` selects no rule"), "{ignore}");
    assert!(ignore.contains("CONFIG:2:21"), "{ignore}");
    let nested = run("[[overrides]]\nfiles = \"*.frag\"\n\n[[overrides]]\nfiles = \"*.vert\"\nselect = [\"no-such-rule\"]\n");
    assert!(
        nested.contains("`no-such-rule` selects no rule"),
        "{nested}"
    );
    assert!(nested.contains("CONFIG:6:11"), "{nested}");
    let severity = run("[severity]\n# \"loud\"\nunknown-extension = \"loud\"\n");
    assert!(severity.contains("`loud` is not a severity"), "{severity}");
    assert!(severity.contains("CONFIG:3:21"), "{severity}");
}

#[test]
fn excluded_and_include_only_files_are_not_checked_alone() {
    let dir = tempfile::tempdir().unwrap();
    let root = dir.path();
    std::fs::write(root.join("glint.toml"), "exclude = [\"vendor/**\"]\n").unwrap();
    std::fs::create_dir_all(root.join("vendor")).unwrap();
    std::fs::write(root.join("vendor/broken.frag"), "void main() { x }\n").unwrap();
    // Alone, the library has no `main` and uses what its includer declares.
    std::fs::write(root.join("lib.glsl"), "vec4 shade() { return tint; }\n").unwrap();
    std::fs::write(
        root.join("main.frag"),
        "#version 330 core\n#extension GL_GOOGLE_include_directive : require\nuniform vec4 tint;\n#include \"lib.glsl\"\nout vec4 color;\nvoid main() { color = shade(); }\n",
    )
    .unwrap();
    let run = |args: &[&str]| {
        let out = Command::new(env!("CARGO_BIN_EXE_glint"))
            .args(args)
            .current_dir(root)
            .output()
            .unwrap();
        let json: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        let paths: Vec<String> = json["files"]
            .as_array()
            .unwrap()
            .iter()
            .map(|f| f["path"].as_str().unwrap().to_owned())
            .collect();
        (out.status.code(), paths)
    };
    let (code, paths) = run(&["check", "--no-cache", "--format", "json", "."]);
    assert_eq!(paths, vec!["./main.frag".to_owned()]);
    assert_eq!(code, Some(0));
    // Named on the command line, a file is checked whatever the config says.
    let (code, paths) = run(&[
        "check",
        "--no-cache",
        "--format",
        "json",
        "lib.glsl",
        "vendor/broken.frag",
    ]);
    assert_eq!(paths.len(), 2, "{paths:?}");
    assert_eq!(code, Some(1));
}
