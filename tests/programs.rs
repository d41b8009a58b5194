//! Program fixtures: every folder under `tests/fixtures/program/` is one
//! program (its shaders in name order; a `program.toml` may say which
//! `uniforms` and `attributes` the host provides). Expected diagnostics are
//! marked inline with `// expect: CODE` on the line where they start, in the
//! file they point into; a program with `// glint: valid` in any file must
//! report nothing. The rendered report is an insta snapshot.

mod common;

use std::collections::BTreeMap;

use glint::link::{link_program, render, Program};
use glint::lint::program::HostInterface;
use glint::lint::{Input, Settings};

#[derive(serde::Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct Manifest {
    uniforms: Option<Vec<String>>,
    attributes: Option<Vec<String>>,
    lights: Option<u32>,
}

#[test]
fn program_fixtures() {
    let root = common::root().join("tests/fixtures/program");
    let mut folders: Vec<_> = std::fs::read_dir(&root)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.is_dir())
        .collect();
    folders.sort();
    assert!(folders.len() >= 15, "program fixtures are missing");
    let mut failures = Vec::new();
    for folder in folders {
        let name = folder.file_name().unwrap().to_string_lossy().into_owned();
        let mut files: Vec<_> = std::fs::read_dir(&folder)
            .unwrap()
            .map(|e| e.unwrap().path())
            .filter(|p| glint::syntax::stage::is_shader_path(p))
            .collect();
        files.sort();
        let manifest: Manifest = std::fs::read_to_string(folder.join("program.toml"))
            .map(|t| toml::from_str(&t).unwrap())
            .unwrap_or_default();
        let known = manifest.uniforms.is_some()
            || manifest.attributes.is_some()
            || manifest.lights.is_some();
        let host = known.then(|| HostInterface {
            uniforms: manifest.uniforms.map(|u| u.into_iter().collect()),
            attributes: manifest.attributes.map(|a| a.into_iter().collect()),
            lights: manifest.lights,
        });
        let relative: Vec<_> = files
            .iter()
            .map(|f| f.strip_prefix(common::root()).unwrap().to_path_buf())
            .collect();
        let inputs: Vec<Input> = relative
            .iter()
            .map(|path| Input {
                bytes: std::fs::read(common::root().join(path)).unwrap(),
                directory: common::root().join(path).parent().unwrap().to_path_buf(),
                path: common::root().join(path),
                stage: None,
            })
            .collect();
        let report = link_program(
            &Program {
                name: name.clone(),
                inputs,
                host,
            },
            &Settings::default(),
        );
        // Expected: (file name, line, code).
        let mut expected = BTreeMap::new();
        let mut valid = false;
        for file in &files {
            let text = std::fs::read_to_string(file).unwrap();
            valid |= text.contains("// glint: valid");
            let shown = file.file_name().unwrap().to_string_lossy().into_owned();
            for (index, line) in text.lines().enumerate() {
                if let Some(at) = line.find("// expect:") {
                    for code in line[at + "// expect:".len()..].split(',') {
                        *expected
                            .entry((shown.clone(), index as u32 + 1, code.trim().to_owned()))
                            .or_insert(0) += 1;
                    }
                }
            }
        }
        let mut found = BTreeMap::new();
        for d in &report.report.diagnostics {
            let file = report.report.sources.get(d.span.file);
            let shown = file
                .path
                .file_name()
                .unwrap()
                .to_string_lossy()
                .into_owned();
            let line = file.line_col(d.span.start as usize).line;
            *found
                .entry((shown, line, d.rule.code.to_owned()))
                .or_insert(0) += 1;
        }
        let text = render(&report).replace(&format!("{}/", root.display()), "");
        if valid {
            assert!(found.is_empty(), "{name} is marked valid:\n{text}");
            // A suppression of a program rule is not unused in the file's own check.
            for file in &files {
                for report in common::check_file(file, &Settings::default()) {
                    assert!(
                        report.diagnostics.is_empty(),
                        "{} (of the valid program {name}) reports: {:?}",
                        file.display(),
                        report
                            .diagnostics
                            .iter()
                            .map(|d| d.rule.code)
                            .collect::<Vec<_>>()
                    );
                }
            }
        } else {
            assert!(
                !expected.is_empty(),
                "{name} expects nothing and is not marked valid"
            );
        }
        if found != expected {
            failures.push(format!(
                "{name}: found {found:?}, expected {expected:?}\n{text}"
            ));
        }
        insta::assert_snapshot!(name.clone(), text);
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
