//! Cross-checks through the CLI: the known disagreements under
//! `tests/fixtures/oracle/` (one folder per case: one shader is checked, several
//! are linked as a program), each marked `// expect: GL0801` on the line the
//! disagreement points at, with a snapshot of every tool's verdict; and the
//! oracle's failure modes (a hanging validator, a missing one).

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};

fn glint() -> Command {
    let mut command = Command::new(env!("CARGO_BIN_EXE_glint"));
    command.current_dir(common::root());
    command
}

fn shaders_in(dir: &Path) -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| glint::syntax::stage::is_shader_path(p))
        .map(|p| p.strip_prefix(common::root()).unwrap().to_path_buf())
        .collect();
    files.sort();
    files
}

/// `(file, line)` of every `// expect: GL0801` marker.
fn expected(files: &[PathBuf]) -> Vec<(String, u64)> {
    let mut out = Vec::new();
    for file in files {
        let text = std::fs::read_to_string(common::root().join(file)).unwrap();
        for (index, line) in text.lines().enumerate() {
            if let Some(at) = line.find("// expect:") {
                for _ in line[at..].matches("GL0801") {
                    out.push((file.display().to_string(), index as u64 + 1));
                }
            }
        }
    }
    out
}

/// The GL0801 diagnostics of a JSON document's files or programs, and a
/// readable account of every verdict for the snapshot.
fn account(document: &serde_json::Value, key: &str) -> (Vec<(String, u64)>, String) {
    let mut found = Vec::new();
    let mut text = String::new();
    for item in document[key].as_array().unwrap() {
        let name = item
            .get("path")
            .or_else(|| item.get("name"))
            .and_then(|v| v.as_str())
            .unwrap();
        let glint_verdict = match key {
            "files" => item["verdict"].as_str().unwrap().to_owned(),
            _ => if item["links"].as_bool().unwrap() {
                "links"
            } else {
                "does not link"
            }
            .to_owned(),
        };
        text.push_str(&format!(
            "{name}: glint {glint_verdict}, glslang {}, gl {}\n",
            item["oracles"]["glslang"]["verdict"].as_str().unwrap(),
            item["oracles"]["gl"]["verdict"]
                .as_str()
                .unwrap_or_else(|| panic!("no gl verdict: {item}"))
        ));
        for diagnostic in item["diagnostics"].as_array().unwrap() {
            let code = diagnostic["code"].as_str().unwrap();
            let line = diagnostic["range"]["start"]["line"].as_u64().unwrap();
            let file = diagnostic["file"].as_str().unwrap_or(name).to_owned();
            if code == "GL0801" {
                found.push((file.clone(), line));
                text.push_str(&format!(
                    "  {file}:{line}: {code}: {}\n",
                    diagnostic["message"].as_str().unwrap()
                ));
                for note in diagnostic["notes"].as_array().unwrap() {
                    text.push_str(&format!("    note: {}\n", note.as_str().unwrap()));
                }
            } else if diagnostic["severity"] != "info" && diagnostic["severity"] != "hint" {
                text.push_str(&format!(
                    "  {file}:{line}: {code}: {}\n",
                    diagnostic["message"].as_str().unwrap()
                ));
            }
        }
    }
    (found, text)
}

#[test]
fn known_disagreements() {
    if !common::glslang_available() || !common::gl_available() {
        return;
    }
    let root = common::root().join("tests/fixtures/oracle");
    let mut cases: Vec<PathBuf> = std::fs::read_dir(&root)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.is_dir())
        .collect();
    cases.sort();
    assert!(cases.len() >= 3);
    for case in cases {
        let files = shaders_in(&case);
        let program = files.len() > 1;
        let mut command = glint();
        command.arg(if program { "link" } else { "check" });
        command.args([
            "--no-config",
            "--cross-check",
            "glslang,gl",
            "--format",
            "json",
        ]);
        if !program {
            command.arg("--no-cache");
        }
        command.args(&files);
        let output = command.output().unwrap();
        let document: serde_json::Value =
            serde_json::from_slice(&output.stdout).unwrap_or_else(|e| {
                panic!(
                    "{}: {e}\n{}",
                    case.display(),
                    String::from_utf8_lossy(&output.stderr)
                )
            });
        let (found, text) = account(&document, if program { "programs" } else { "files" });
        assert_eq!(found, expected(&files), "{}:\n{text}", case.display());
        let name = case.file_name().unwrap().to_string_lossy().into_owned();
        insta::assert_snapshot!(format!("known_disagreement__{name}"), text);
    }
}

#[test]
fn a_validator_that_hangs_is_a_timeout() {
    let dir = tempfile::tempdir().unwrap();
    let script = dir.path().join("slow-validator");
    std::fs::write(
        &script,
        "#!/bin/sh\nif [ \"$1\" = --version ]; then echo 'Glslang Version: fake'; exit 0; fi\nsleep 30\n",
    )
    .unwrap();
    use std::os::unix::fs::PermissionsExt;
    std::fs::set_permissions(&script, std::fs::Permissions::from_mode(0o755)).unwrap();
    let start = Instant::now();
    let output = glint()
        .env("GLINT_GLSLANG", &script)
        .args([
            "check",
            "--no-config",
            "--no-cache",
            "--cross-check",
            "glslang",
            "--oracle-timeout",
            "1",
            "--format",
            "json",
            "tests/fixtures/oracle/matrix_state_140/modelview.vert",
        ])
        .output()
        .unwrap();
    assert!(
        start.elapsed() < Duration::from_secs(20),
        "glint waited for the validator"
    );
    let document: serde_json::Value = serde_json::from_slice(&output.stdout).unwrap();
    let glslang = &document["files"][0]["oracles"]["glslang"];
    assert_eq!(glslang["verdict"], "timeout", "{glslang}");
    assert!(glslang["detail"]
        .as_str()
        .unwrap()
        .contains("did not finish within 1 s"));
    // A timeout is no disagreement.
    let codes: Vec<&str> = document["files"][0]["diagnostics"]
        .as_array()
        .unwrap()
        .iter()
        .map(|d| d["code"].as_str().unwrap())
        .collect();
    assert!(!codes.contains(&"GL0801"), "{codes:?}");
    assert_eq!(
        document["cross_check"]["oracles"]["glslang"]["files"]["timeout"],
        1
    );
}

#[test]
fn a_missing_validator_is_a_usage_error_naming_the_package() {
    let output = glint()
        .env("GLINT_GLSLANG", "/nonexistent/glslangValidator")
        .args([
            "check",
            "--no-config",
            "--cross-check",
            "glslang",
            "tests/fixtures/oracle/matrix_state_140/modelview.vert",
        ])
        .output()
        .unwrap();
    assert_eq!(output.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(stderr.contains("glslang-tools"), "{stderr}");
    let output = glint()
        .args(["check", "--cross-check", "nothing", "corpus"])
        .output()
        .unwrap();
    assert_eq!(output.status.code(), Some(2));
}

#[test]
fn disagreements_lists_only_the_files_that_disagree() {
    if !common::glslang_available() {
        return;
    }
    let output = glint()
        .args([
            "disagreements",
            "--no-config",
            "tests/fixtures/oracle/matrix_state_140",
            "tests/fixtures/oracle/geometry_shader4",
            "corpus/gouraud",
        ])
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&output.stdout).into_owned();
    assert_eq!(output.status.code(), Some(1), "{text}");
    assert!(!text.contains("corpus/gouraud"), "{text}");
    insta::assert_snapshot!(text
        .lines()
        .filter(|l| !l.contains(" ms") && !l.contains("Glslang Version"))
        .collect::<Vec<_>>()
        .join("\n"));
    let output = glint()
        .args([
            "disagreements",
            "--no-config",
            "--format",
            "json",
            "tests/fixtures/oracle/matrix_state_140",
            "corpus/gouraud",
        ])
        .output()
        .unwrap();
    let document: serde_json::Value = serde_json::from_slice(&output.stdout).unwrap();
    assert_eq!(document["schema"], "glint/disagreements/v1");
    assert_eq!(document["summary"]["disagreements"], 1);
    assert_eq!(
        document["groups"][0]["kind"],
        "glint rejects, glslang accepts"
    );
    assert_eq!(
        document["groups"][0]["items"][0]["name"],
        "tests/fixtures/oracle/matrix_state_140/modelview.vert"
    );
}

fn gl_check(hook: &str, timeout: &str) -> (serde_json::Value, Duration) {
    let start = Instant::now();
    let output = glint()
        .env("GLINT_GL_CHILD_TEST", hook)
        .args([
            "check",
            "--no-config",
            "--no-cache",
            "--cross-check",
            "gl",
            "--oracle-timeout",
            timeout,
            "--format",
            "json",
            "tests/fixtures/oracle/matrix_state_140/modelview.vert",
            "corpus/gouraud",
        ])
        .output()
        .unwrap();
    let elapsed = start.elapsed();
    let document = serde_json::from_slice(&output.stdout)
        .unwrap_or_else(|e| panic!("{e}: {}", String::from_utf8_lossy(&output.stderr)));
    (document, elapsed)
}

fn gl_verdicts(document: &serde_json::Value) -> Vec<String> {
    document["files"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| f["oracles"]["gl"]["verdict"].as_str().unwrap().to_owned())
        .collect()
}

#[test]
fn glint_survives_a_gl_child_that_crashes_or_hangs() {
    if !common::gl_available() {
        return;
    }
    // The probe runs before the hook matters only for jobs: the child
    // aborts (as a crashing driver would) after it reported the driver.
    let (document, _) = gl_check("abort", "20");
    let verdicts = gl_verdicts(&document);
    assert!(!verdicts.is_empty());
    assert!(verdicts.iter().all(|v| v == "failed"), "{verdicts:?}");
    let detail = document["files"][0]["oracles"]["gl"]["detail"]
        .as_str()
        .unwrap();
    assert!(detail.contains("killed by a signal"), "{detail}");
    let (document, elapsed) = gl_check("hang", "2");
    let verdicts = gl_verdicts(&document);
    assert!(verdicts.iter().all(|v| v == "timeout"), "{verdicts:?}");
    // One batch, then each shader alone: a bounded number of timeouts.
    assert!(
        elapsed < Duration::from_secs(2 * (verdicts.len() as u64 + 2)),
        "{elapsed:?}"
    );
}

#[test]
fn gl_reports_the_driver() {
    if !common::gl_available() {
        return;
    }
    let (document, _) = gl_check("", "20");
    let driver = &document["cross_check"]["oracles"]["gl"]["driver"];
    for key in ["renderer", "version", "glsl_version"] {
        assert!(!driver[key].as_str().unwrap().is_empty(), "{driver}");
    }
    assert!(gl_verdicts(&document)
        .iter()
        .all(|v| v == "accept" || v == "reject"));
}

#[test]
fn translate_writes_wgsl_and_spirv_for_shaders_naga_reads() {
    let output = glint()
        .args([
            "translate",
            "--no-config",
            "--to",
            "wgsl",
            "tests/data/naga/tint.frag",
        ])
        .output()
        .unwrap();
    let wgsl = String::from_utf8_lossy(&output.stdout);
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    assert!(
        wgsl.contains("@fragment") && wgsl.contains("@group(0) @binding(0)"),
        "{wgsl}"
    );
    let dir = tempfile::tempdir().unwrap();
    let spirv = dir.path().join("tint.spv");
    let output = glint()
        .args(["translate", "--no-config", "--to", "spirv", "-o"])
        .arg(&spirv)
        .arg("tests/data/naga/tint.frag")
        .output()
        .unwrap();
    assert!(output.status.success());
    assert_eq!(
        &std::fs::read(&spirv).unwrap()[..4],
        &0x0723_0203u32.to_le_bytes()
    );
    // A 1.40 shader is outside naga: a usage error that says so.
    let output = glint()
        .args([
            "translate",
            "--no-config",
            "--to",
            "wgsl",
            "tests/fixtures/oracle/matrix_state_140/modelview.vert",
        ])
        .output()
        .unwrap();
    assert_eq!(output.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&output.stderr).contains("naga does not apply"));
}

#[test]
fn naga_judges_modern_shaders_and_skips_the_others() {
    let output = glint()
        .args([
            "check",
            "--no-config",
            "--no-cache",
            "--cross-check",
            "naga",
            "--format",
            "json",
            "tests/data/naga/tint.frag",
            "tests/fixtures/oracle/matrix_state_140/modelview.vert",
        ])
        .output()
        .unwrap();
    let document: serde_json::Value = serde_json::from_slice(&output.stdout).unwrap();
    let verdicts: Vec<&str> = document["files"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| f["oracles"]["naga"]["verdict"].as_str().unwrap())
        .collect();
    assert_eq!(verdicts, ["accept", "not-applicable"]);
}

#[test]
fn vulkan_shaders_go_to_glslang_for_vulkan_and_not_to_the_gl_driver() {
    if !common::glslang_available() || !common::gl_available() {
        return;
    }
    let dir = std::env::temp_dir().join(format!("glint-vulkan-oracle-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("vk.frag");
    std::fs::write(
        &file,
        "#version 450\nlayout(set = 0, binding = 1) uniform sampler2D t;\nlayout(location = 0) out vec4 c;\nvoid main() { c = texture(t, vec2(0.0)); }\n",
    )
    .unwrap();
    let out = glint()
        .args([
            "check",
            "--no-config",
            "--no-cache",
            "--target-env",
            "vulkan",
        ])
        .args(["--cross-check", "glslang,gl", "--format", "json"])
        .arg(&file)
        .output()
        .unwrap();
    let document: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let oracles = &document["files"][0]["oracles"];
    assert_eq!(oracles["glslang"]["verdict"], "accept", "{oracles}");
    assert_eq!(oracles["gl"]["verdict"], "not-applicable", "{oracles}");
}
