//! Accuracy on a suite we did not write: glslang's labelled test shaders
//! (`../shared/corpus-glslang/labels.jsonl`), verdict against `expect_compile`.
//! Files without `#version` are judged as ES 1.00, as the labels were made.
//! The agreement must not fall below the floor; `docs/accuracy.md` lists the
//! disagreements and why.

mod common;

use glint::lint::{Settings, Verdict};
use glint::sema::version::Profile;

/// The agreement reached so far (307 of 328). Raise it as glint improves;
/// lower it only for a disagreement where glint follows the spec.
const FLOOR: f64 = 0.935;

/// Files glint rejects that the labels accept, each justified in `docs/accuracy.md`.
const KNOWN_FALSE_REJECTS: &[&str] = &[
    "files/330comp.frag",
    "files/GL_ARB_bindless_texture.frag",
    "files/cppMerge.frag",
    "files/glsl.es320.extTextureShadowLod.frag",
    "files/glsl.es320.subgroup.geom",
    "files/glsl.es320.subgroup.tesc",
    "files/glsl.es320.subgroup.tese",
    "files/glsl.es320.subgroup.vert",
    "files/glsl.nvgpushader5.frag",
    "files/glsl.nvgpushader5.vert",
    "files/include.vert",
    "files/link2.frag",
    "files/link3.frag",
    "files/stringToDouble.vert",
];

#[test]
fn glslang_labelled_suite() {
    let Some(shared) = common::shared() else {
        return;
    };
    let root = shared.join("corpus-glslang");
    let labels = std::fs::read_to_string(root.join("labels.jsonl")).unwrap();
    let settings = Settings {
        default_version: (100, Profile::Es),
        ..Settings::default()
    };
    let (mut total, mut agree) = (0, 0);
    let mut false_rejects = Vec::new();
    let mut missed = Vec::new();
    for line in labels.lines() {
        let label: serde_json::Value = serde_json::from_str(line).unwrap();
        if label["expect"] == "excluded" {
            continue;
        }
        let relative = label["path"].as_str().unwrap().to_owned();
        let path = root.join(&relative);
        let settings = settings.clone();
        let reports = common::with_big_stack(move || common::check_file(&path, &settings));
        let ours = if reports.iter().any(|r| r.verdict == Verdict::Reject) {
            "fail"
        } else {
            "pass"
        };
        total += 1;
        if ours == label["expect_compile"] {
            agree += 1;
        } else if ours == "fail" {
            false_rejects.push(relative);
        } else {
            missed.push(relative);
        }
    }
    let rate = agree as f64 / total as f64;
    eprintln!(
        "glslang labelled suite: {agree}/{total} agree ({:.1}%), {} false rejects, {} missed rejects",
        rate * 100.0,
        false_rejects.len(),
        missed.len()
    );
    assert_eq!(total, 328);
    assert!(rate >= FLOOR, "agreement {rate:.3} fell below {FLOOR}");
    for file in &false_rejects {
        assert!(
            KNOWN_FALSE_REJECTS.contains(&file.as_str()),
            "new false reject {file}: fix it, or justify it in docs/accuracy.md and list it here"
        );
    }
}

#[test]
fn shipped_shaders_have_no_errors() {
    let Some(shared) = common::shared() else {
        return;
    };
    let mut errors = Vec::new();
    let mut files = 0;
    for entry in ignore::WalkBuilder::new(shared.join("corpus-real"))
        .build()
        .flatten()
    {
        let path = entry.into_path();
        if !path.is_file() || !glint::syntax::stage::is_shader_path(&path) {
            continue;
        }
        files += 1;
        for report in common::check_file(&path, &Settings::default()) {
            if report.verdict == Verdict::Reject {
                errors.push(glint::report::render_short(&[report]));
            }
        }
    }
    assert_eq!(files, 486);
    assert!(
        errors.is_empty(),
        "false errors on shipped shaders:\n{}",
        errors.join("")
    );
}

/// The agreement on piglit's shared parser tests reached so far. Raise it as
/// glint improves; lower it only for a disagreement where glint follows the spec.
const PIGLIT_FLOOR: f64 = 0.988;

/// piglit's labelled parser tests (`../shared/corpus-piglit/labels.jsonl`): the
/// verdict piglit expects from a conforming OpenGL implementation. A file
/// without `#version` is GLSL 1.10; with `check_link`, piglit also links the
/// shader alone, so a link error counts as a reject.
#[test]
fn piglit_labelled_suite() {
    let Some(shared) = common::shared() else {
        return;
    };
    let root = shared.join("corpus-piglit");
    let labels = std::fs::read_to_string(root.join("labels.jsonl")).unwrap();
    let settings = Settings::default();
    let (mut total, mut agree) = (0, 0);
    let mut false_rejects = Vec::new();
    for line in labels.lines() {
        let label: serde_json::Value = serde_json::from_str(line).unwrap();
        let relative = label["path"].as_str().unwrap().to_owned();
        let path = root.join(&relative);
        let check_link = label["check_link"] == true;
        let settings = settings.clone();
        let rejected = common::with_big_stack(move || {
            let reports = common::check_file(&path, &settings);
            if reports.iter().any(|r| r.verdict == Verdict::Reject) {
                return true;
            }
            if !check_link {
                return false;
            }
            let input = glint::lint::Input {
                bytes: std::fs::read(&path).unwrap(),
                directory: path.parent().unwrap().to_path_buf(),
                path: path.clone(),
                stage: None,
            };
            glint::link::link(&[input], &settings).errors() > 0
        });
        let ours = if rejected { "fail" } else { "pass" };
        total += 1;
        if ours == label["expect"] {
            agree += 1;
        } else if rejected {
            false_rejects.push(relative);
        }
    }
    let rate = agree as f64 / total as f64;
    eprintln!(
        "piglit labelled suite: {agree}/{total} agree ({:.1}%), {} false rejects, {} missed rejects",
        rate * 100.0,
        false_rejects.len(),
        total - agree - false_rejects.len()
    );
    assert_eq!(total, 1671);
    assert!(
        rate >= PIGLIT_FLOOR,
        "agreement {rate:.3} fell below {PIGLIT_FLOOR}"
    );
    let known: std::collections::HashSet<&str> = include_str!("data/piglit_false_rejects.txt")
        .lines()
        .collect();
    for file in &false_rejects {
        assert!(
            known.contains(file.as_str()),
            "new false reject {file}: fix it, or justify it in docs/accuracy.md and list it in tests/data/piglit_false_rejects.txt"
        );
    }
}

/// libretro's shipped shaders (`../shared/corpus-libretro`), macro-heavy and
/// presumed valid: no file may get an error (of the compile or the link) that is not listed (and justified
/// in `docs/accuracy.md`).
#[test]
fn libretro_shaders_have_no_new_errors() {
    let Some(shared) = common::shared() else {
        return;
    };
    let root = shared.join("corpus-libretro");
    let index = std::fs::read_to_string(root.join("index.jsonl")).unwrap();
    let known: std::collections::HashSet<&str> =
        include_str!("data/libretro_rejects.txt").lines().collect();
    let (mut files, mut rejected) = (0, Vec::new());
    for line in index.lines() {
        let entry: serde_json::Value = serde_json::from_str(line).unwrap();
        let relative = entry["path"].as_str().unwrap().to_owned();
        let path = root.join(&relative);
        files += 1;
        let reports =
            common::with_big_stack(move || common::check_file(&path, &Settings::default()));
        // A link error (`recursion` on overloads that forward to one
        // another, once) is as false as a compile error here.
        let error = reports.iter().any(|r| {
            r.verdict == Verdict::Reject
                || r.diagnostics
                    .iter()
                    .any(|d| d.severity == glint::lint::diagnostic::Severity::Error)
        });
        if error {
            rejected.push((relative, glint::report::render_short(&reports)));
        }
    }
    eprintln!("libretro: {} of {files} files with errors", rejected.len());
    assert_eq!(files, 847);
    for (file, output) in &rejected {
        assert!(
            known.contains(file.as_str()),
            "new false error on a shipped shader {file}:\n{output}"
        );
    }
}
