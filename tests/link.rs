//! `glint link` on real programs: the seed listings' programs give the verdicts
//! the specification decides, and every program of our corpus links.

mod common;

use glint::link::{link, render};
use glint::lint::{Input, Settings};

fn input(path: std::path::PathBuf) -> Input {
    Input {
        bytes: std::fs::read(&path).unwrap(),
        directory: path.parent().unwrap().to_path_buf(),
        path,
        stage: None,
    }
}

#[test]
fn seed_programs() {
    let Some(shared) = common::shared() else {
        return;
    };
    let listings = shared.join("seed/listings");
    let program =
        |names: &[&str]| -> Vec<Input> { names.iter().map(|n| input(listings.join(n))).collect() };
    let settings = Settings::default();
    let mut text = String::new();
    for (names, expected_errors) in [
        // The 5-parameter ApplyLight of 4_09 is defined nowhere.
        (
            &[
                "listing_4_08_phong.vert",
                "listing_4_07_applylight_uniforms_lib.vert",
                "listing_4_09_phong.frag",
            ][..],
            1,
        ),
        // The skybox reads `position`, which the reflection vertex shader does not write.
        (
            &["listing_4_18_reflection.vert", "listing_4_20_skybox.frag"][..],
            1,
        ),
        // Without the geometry shader, nothing writes gl_Position (required in 1.20).
        (
            &[
                "listing_4_21_silhouette.vert",
                "listing_4_22_silhouette.frag",
            ][..],
            1,
        ),
        // The full silhouette program, with the library that defines ComputeNormal.
        (
            &[
                "listing_4_21_silhouette.vert",
                "listing_4_23_silhouette.geom",
                "listing_4_10_computenormal_lib.geom",
                "listing_4_22_silhouette.frag",
            ][..],
            0,
        ),
    ] {
        let report = link(&program(names), &settings);
        assert_eq!(report.errors(), expected_errors, "{}", render(&report));
        text.push_str(&render(&report).replace("../shared/seed/listings/", ""));
        text.push('\n');
    }
    insta::assert_snapshot!(text);
}

#[test]
fn corpus_programs_link() {
    let root = common::root().join("corpus");
    let settings = Settings::default();
    for name in [
        "phong",
        "phong-core",
        "gouraud",
        "gouraud-core",
        "bump",
        "reflection",
        "normals",
        "silhouette",
        "tessellation",
        "fractal",
    ] {
        let mut files: Vec<_> = std::fs::read_dir(root.join(name))
            .unwrap()
            .flatten()
            .map(|e| e.path())
            .filter(|p| glint::syntax::stage::is_shader_path(p))
            .collect();
        files.sort();
        let report = link(&files.into_iter().map(input).collect::<Vec<_>>(), &settings);
        assert_eq!(report.errors(), 0, "{name}:\n{}", render(&report));
    }
}

/// One labelled program of `tests/data/link/labels.toml`.
#[derive(serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct Label {
    name: String,
    expect: String,
    spec: String,
    note: Option<String>,
    mesa: String,
    glslang: String,
}

fn labels() -> Vec<Label> {
    #[derive(serde::Deserialize)]
    struct File {
        program: Vec<Label>,
    }
    let path = common::root().join("tests/data/link/labels.toml");
    let file: File = toml::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    file.program
}

fn program_files(name: &str) -> Vec<std::path::PathBuf> {
    let folder = common::root().join("tests/data/link").join(name);
    let mut files: Vec<_> = std::fs::read_dir(&folder)
        .unwrap()
        .flatten()
        .map(|e| e.path())
        .filter(|p| glint::syntax::stage::is_shader_path(p))
        .collect();
    files.sort();
    assert!(!files.is_empty(), "{name} has no shaders");
    files
}

/// The labelled programs (each verdict from the specification text it cites)
/// link, or fail to, as labelled; the summary is a snapshot, so a change of
/// verdict or of the rules that decide it shows as a diff.
#[test]
fn labelled_programs_agree_with_the_specification() {
    let settings = Settings::default();
    let labels = labels();
    assert!(labels.len() >= 100, "labelled programs are missing");
    let mut summary = String::new();
    let mut disagreements = Vec::new();
    for label in &labels {
        assert!(
            matches!(label.expect.as_str(), "pass" | "fail") && !label.spec.is_empty(),
            "{}: a label needs an expectation and its citation",
            label.name
        );
        assert!(
            label.mesa == label.expect || label.note.is_some(),
            "{}: the label parts from Mesa's answer and needs a note saying why",
            label.name
        );
        let inputs: Vec<Input> = program_files(&label.name).into_iter().map(input).collect();
        let report = link(&inputs, &settings);
        let compiled = report
            .checks
            .iter()
            .all(|c| c.verdict != glint::lint::Verdict::Reject);
        let ours = if compiled && report.errors() == 0 {
            "pass"
        } else {
            "fail"
        };
        let mut codes: Vec<&str> = report
            .report
            .diagnostics
            .iter()
            .filter(|d| d.severity == glint::lint::Severity::Error)
            .map(|d| d.rule.code)
            .collect();
        codes.dedup();
        let line = format!("{:<55} {} {}", label.name, ours, codes.join(","));
        summary.push_str(line.trim_end());
        summary.push('\n');
        if ours != label.expect {
            disagreements.push(format!(
                "{}: expected {} ({}), glint says {ours}\n{}",
                label.name,
                label.expect,
                label.spec,
                render(&report)
            ));
        }
    }
    let agree = labels.len() - disagreements.len();
    summary.insert_str(0, &format!("agree {agree}/{}\n", labels.len()));
    assert!(disagreements.is_empty(), "{}", disagreements.join("\n"));
    insta::assert_snapshot!(summary);
}

/// Mesa (through the GL oracle) and glslangValidator still answer what the
/// labels record, so the notes about where they part from the specification
/// stay true.
#[test]
fn labelled_programs_oracles_answer_as_recorded() {
    let (glslang, gl) = (common::glslang_available(), common::gl_available());
    if !glslang && !gl {
        return;
    }
    let mut changed = Vec::new();
    for label in labels() {
        let mut command = std::process::Command::new(env!("CARGO_BIN_EXE_glint"));
        command.args([
            "link",
            "--no-cache",
            "--no-config",
            "--exit-zero",
            "--format",
            "json",
        ]);
        if glslang {
            command.args(["--cross-check", "glslang"]);
        }
        if gl {
            command.args(["--cross-check", "gl"]);
        }
        let output = command
            .args(program_files(&label.name))
            .env("MESA_SHADER_CACHE_DISABLE", "true")
            .output()
            .unwrap();
        let document: serde_json::Value = serde_json::from_slice(&output.stdout).unwrap();
        let oracles = &document["programs"][0]["oracles"];
        let verdict = |oracle: &str| match oracles[oracle]["verdict"].as_str() {
            Some("accept") => "pass",
            Some("reject") => "fail",
            other => panic!("{}: {oracle} gave {other:?}", label.name),
        };
        if glslang && verdict("glslang") != label.glslang {
            changed.push(format!(
                "{}: glslang now says {}",
                label.name,
                verdict("glslang")
            ));
        }
        if gl && verdict("gl") != label.mesa {
            changed.push(format!(
                "{}: the GL driver now says {}",
                label.name,
                verdict("gl")
            ));
        }
    }
    assert!(changed.is_empty(), "{}", changed.join("\n"));
}
