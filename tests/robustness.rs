//! Bad input gets diagnostics, never a panic: generated nasty inputs, and every
//! external suite in `../shared` when it is present.

mod common;

use glint::lint::{check_source, Input, Settings};

fn codes(name: &str, bytes: Vec<u8>) -> Vec<&'static str> {
    let name = name.to_owned();
    common::with_big_stack(move || {
        let input = Input {
            path: name.into(),
            bytes,
            stage: None,
            directory: std::env::temp_dir(),
        };
        check_source(&input, &Settings::default())
            .into_iter()
            .flat_map(|r| r.diagnostics)
            .map(|d| d.rule.code)
            .collect()
    })
}

#[test]
fn ten_thousand_nested_parentheses() {
    let text = format!(
        "#version 330 core\nvoid main() {{ float x = {}1.0{}; gl_Position = vec4(x); }}\n",
        "(".repeat(10_000),
        ")".repeat(10_000)
    );
    assert_eq!(codes("deep.vert", text.into_bytes()), Vec::<&str>::new());
}

#[test]
fn ten_thousand_nested_blocks() {
    let text = format!(
        "#version 330 core\nvoid main() {}gl_Position = vec4(0.0);{}\n",
        "{".repeat(10_000),
        "}".repeat(10_000)
    );
    assert_eq!(codes("blocks.vert", text.into_bytes()), Vec::<&str>::new());
}

#[test]
fn unbalanced_deep_nesting_is_a_syntax_error() {
    let text = format!("#version 330 core\nvoid main() {}\n", "{".repeat(10_000));
    assert_eq!(codes("open.vert", text.into_bytes()), vec!["GL0001"]);
}

#[test]
fn fifty_megabyte_file() {
    let mut text = String::from("#version 330 core\n");
    let mut index = 0;
    while text.len() < 50_000_000 {
        text.push_str(&format!("float value_{index} = 1.0 + 2.0 * 3.0;\n"));
        index += 1;
    }
    text.push_str("void main() { gl_Position = vec4(value_0); }\n");
    assert_eq!(codes("big.vert", text.into_bytes()), Vec::<&str>::new());
}

#[test]
fn random_bytes_never_panic() {
    let mut state: u64 = 0x9e37_79b9_7f4a_7c15;
    for round in 0..60 {
        let mut bytes = Vec::new();
        let length = 1 + (round * 37) % 2000;
        for _ in 0..length {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            bytes.push(if round % 2 == 0 {
                (state & 0xff) as u8
            } else {
                b" {}();#\n\tabcfloat=1.0/*"[(state % 23) as usize]
            });
        }
        let found = codes("random.frag", bytes);
        assert!(!found.contains(&"GL0999"), "round {round}: glint failed");
    }
}

#[test]
fn empty_and_truncated_files() {
    assert_eq!(codes("empty.frag", Vec::new()), vec!["GL0101"]);
    let found = codes(
        "cut.frag",
        b"#version 330 core\nvoid main() { float a = ".to_vec(),
    );
    assert_eq!(found, vec!["GL0001"]);
    let found = codes(
        "comment.frag",
        b"#version 330 core\n/* never closed".to_vec(),
    );
    assert!(!found.contains(&"GL0999"));
}

fn shader_files(dir: &std::path::Path) -> Vec<std::path::PathBuf> {
    let mut files = Vec::new();
    for entry in ignore::WalkBuilder::new(dir).build().flatten() {
        if entry.file_type().is_some_and(|t| t.is_file())
            && glint::syntax::stage::is_shader_path(entry.path())
        {
            files.push(entry.into_path());
        }
    }
    files.sort();
    files
}

#[test]
fn external_suites_never_make_glint_fail() {
    let Some(shared) = common::shared() else {
        if std::env::var("CI").is_ok_and(|v| v == "true") {
            panic!("CI=true but ../shared is missing");
        }
        eprintln!("../shared not found: the external-suite test did not run");
        return;
    };
    let settings = Settings {
        default_version: (100, glint::sema::version::Profile::Es),
        ..Settings::default()
    };
    let mut checked = 0;
    for folder in [
        "corpus-glslang/files",
        "corpus-real",
        "seed/listings",
        "seed/listings-raw",
    ] {
        for file in shader_files(&shared.join(folder)) {
            let settings = settings.clone();
            let reports = common::with_big_stack(move || common::check_file(&file, &settings));
            for report in &reports {
                assert!(
                    !report.diagnostics.iter().any(|d| d.rule.code == "GL0999"),
                    "glint failed on {}",
                    report.path.display()
                );
            }
            checked += 1;
        }
    }
    assert!(checked > 1500, "only {checked} files found");
}

#[test]
fn raw_seed_listings_report_every_damage_mark() {
    let Some(shared) = common::shared() else {
        eprintln!("../shared not found: the raw-listing test did not run");
        return;
    };
    for file in shader_files(&shared.join("seed/listings-raw")) {
        let text = std::fs::read_to_string(&file).unwrap();
        let marks: Vec<(u32, u32)> = text
            .lines()
            .enumerate()
            .flat_map(|(line, content)| {
                content
                    .chars()
                    .enumerate()
                    .filter(|(_, c)| *c == '←')
                    .map(move |(column, _)| (line as u32 + 1, column as u32 + 1))
            })
            .collect();
        let reports = common::check_file(&file, &Settings::default());
        let report = &reports[0];
        let found: Vec<(u32, u32)> = report
            .diagnostics
            .iter()
            .filter(|d| d.rule.code == "GL0001")
            .map(|d| {
                let at = report.sources.main().line_col(d.span.start as usize);
                (at.line, at.column)
            })
            .collect();
        for mark in &marks {
            assert!(
                found.contains(mark),
                "{}: no diagnostic at the `←` at {mark:?}; found {found:?}",
                file.display()
            );
        }
    }
}
