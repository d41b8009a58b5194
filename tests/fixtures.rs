//! The fixture harness: every file under `tests/fixtures/<domain>/` is checked
//! with the stage its extension gives. Expected hits are marked inline with
//! `// expect: CODE[, CODE]` on the line the diagnostic starts on; a file marked
//! `// glint: valid` must report nothing. The full output is an insta snapshot.

mod common;

use std::collections::BTreeMap;

use glint::lint::Settings;

fn expectations(text: &str) -> BTreeMap<(u32, String), usize> {
    let mut expected = BTreeMap::new();
    for (index, line) in text.lines().enumerate() {
        if let Some(position) = line.find("// expect:") {
            for code in line[position + "// expect:".len()..].split(',') {
                let code = code.split_whitespace().next().unwrap_or("").to_owned();
                *expected.entry((index as u32 + 1, code)).or_insert(0) += 1;
            }
        }
    }
    expected
}

/// A same-named `.toml` beside a fixture is a `glint.toml` for it.
fn sidecar_settings(path: &std::path::Path) -> Settings {
    let mut settings = Settings::default();
    let sidecar = path.with_extension("toml");
    if sidecar.is_file() {
        let (config, text) = glint::cli::config::load(&sidecar).expect("sidecar parses");
        glint::cli::config::apply(&config, &text, &sidecar, &mut settings)
            .expect("sidecar applies");
    }
    settings
}

#[test]
fn fixtures() {
    insta::glob!(
        "fixtures/*/*.{vert,tesc,tese,geom,frag,comp,glsl}",
        |path| {
            let bytes = std::fs::read(path).unwrap();
            let text = String::from_utf8_lossy(&bytes).into_owned();
            let reports = common::check_file(path, &sidecar_settings(path));
            let mut found = BTreeMap::new();
            for report in &reports {
                for diagnostic in &report.diagnostics {
                    if diagnostic.span.file != 0 {
                        continue;
                    }
                    let line = report
                        .sources
                        .main()
                        .line_col(diagnostic.span.start as usize)
                        .line;
                    *found
                        .entry((line, diagnostic.rule.code.to_owned()))
                        .or_insert(0) += 1;
                }
            }
            let valid = text.contains("// glint: valid");
            if valid {
                assert!(
                    reports.iter().all(|r| r.diagnostics.is_empty()),
                    "{} is marked valid but reports:\n{}",
                    path.display(),
                    glint::report::render_short(&reports)
                );
            } else {
                let expected = expectations(&text);
                assert!(
                    !expected.is_empty(),
                    "{} has no expectations and no valid marker",
                    path.display()
                );
                assert_eq!(
                    found,
                    expected,
                    "{}:\n{}",
                    path.display(),
                    glint::report::render_short(&reports)
                );
            }
            let mut snapshot = glint::report::render_short(&reports);
            for report in &reports {
                let stage = report.stage.map_or("unknown stage", |s| s.name());
                snapshot.push_str(&format!("{stage}: {:?}\n", report.verdict));
                for diagnostic in &report.diagnostics {
                    for note in &diagnostic.notes {
                        snapshot.push_str(&format!("  {}: note: {note}\n", diagnostic.rule.code));
                    }
                    if let Some(help) = &diagnostic.help {
                        snapshot.push_str(&format!("  {}: help: {help}\n", diagnostic.rule.code));
                    }
                }
            }
            insta::assert_snapshot!(snapshot);
        }
    );
}
