//! Registry invariants: every rule has a unique code and name, every doc section,
//! a fixture, and doc examples that behave (Example triggers, Use instead does not).

mod common;

use std::collections::HashSet;

use glint::lint::registry::RULES;
use glint::lint::{check_source, Input, Settings};

const SECTIONS: [&str; 5] = [
    "What it does",
    "Why is this bad?",
    "Example",
    "Use instead",
    "References",
];

#[test]
fn codes_and_names_are_unique_and_well_formed() {
    let mut codes = HashSet::new();
    let mut names = HashSet::new();
    for rule in RULES {
        assert!(codes.insert(rule.code), "duplicate code {}", rule.code);
        assert!(names.insert(rule.name), "duplicate name {}", rule.name);
        assert!(
            rule.code.len() == 6 && rule.code.starts_with("GL"),
            "{}",
            rule.code
        );
        assert!(
            rule.name
                .chars()
                .all(|c| c.is_ascii_lowercase() || c == '-'),
            "{}",
            rule.name
        );
    }
}

#[test]
fn every_rule_has_every_doc_section() {
    for rule in RULES {
        for section in SECTIONS {
            let body = rule.section(section).unwrap_or_default();
            assert!(
                !body.is_empty(),
                "{} ({}) lacks `## {section}`",
                rule.code,
                rule.name
            );
        }
        assert!(!rule.summary().is_empty(), "{} has no summary", rule.code);
    }
}

#[test]
fn every_rule_has_a_fixture() {
    let mut text = String::new();
    for entry in walk(&common::root().join("tests/fixtures")) {
        text.push_str(&String::from_utf8_lossy(&std::fs::read(entry).unwrap()));
    }
    for rule in RULES {
        if rule.code == "GL0999" {
            continue; // internal-error: no shader should trigger it
        }
        assert!(
            text.contains(rule.code),
            "{} ({}) has no fixture",
            rule.code,
            rule.name
        );
    }
}

fn walk(dir: &std::path::Path) -> Vec<std::path::PathBuf> {
    let mut out = Vec::new();
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            out.extend(walk(&path));
        } else {
            out.push(path);
        }
    }
    out
}

/// `\u{...}` in a doc example stands for a character a doc comment cannot hold.
fn unescape(text: &str) -> String {
    let mut out = String::new();
    let mut rest = text;
    while let Some(index) = rest.find("\\u{") {
        out.push_str(&rest[..index]);
        let after = &rest[index + 3..];
        let close = after.find('}').unwrap();
        let code = u32::from_str_radix(&after[..close], 16).unwrap();
        out.push(char::from_u32(code).unwrap());
        rest = &after[close + 1..];
    }
    out.push_str(rest);
    out
}

/// A program rule's example: files introduced by `// file: NAME` lines, linked
/// together; a `// host: uniforms = a, b; attributes = c` line says what the
/// host provides.
fn program_codes_for(example: &str) -> Vec<&'static str> {
    static COUNTER: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    let dir = std::env::temp_dir().join(format!(
        "glint-doc-program-{}-{}",
        std::process::id(),
        COUNTER.fetch_add(1, std::sync::atomic::Ordering::Relaxed)
    ));
    std::fs::create_dir_all(&dir).unwrap();
    let mut files: Vec<(String, String)> = Vec::new();
    let mut host = None;
    for line in unescape(example).lines() {
        if let Some(name) = line.strip_prefix("// file: ") {
            files.push((name.trim().to_owned(), String::new()));
            continue;
        }
        if let Some(spec) = line.strip_prefix("// host: ") {
            let mut interface = glint::lint::program::HostInterface::default();
            for part in spec.split(';') {
                let (key, names) = part.split_once('=').unwrap();
                let names: Vec<String> = names.split(',').map(|n| n.trim().to_owned()).collect();
                match key.trim() {
                    "uniforms" => interface.uniforms = Some(names.iter().cloned().collect()),
                    "attributes" => interface.attributes = Some(names.iter().cloned().collect()),
                    "lights" => interface.lights = names.first().and_then(|n| n.parse().ok()),
                    other => panic!("unknown host key {other}"),
                }
            }
            host = Some(interface);
            continue;
        }
        let (_, text) = files
            .last_mut()
            .expect("a program example starts with `// file:`");
        text.push_str(line);
        text.push('\n');
    }
    let inputs: Vec<Input> = files
        .iter()
        .map(|(name, text)| {
            let path = dir.join(name);
            std::fs::write(&path, text).unwrap();
            Input {
                path,
                bytes: text.clone().into_bytes(),
                stage: None,
                directory: dir.clone(),
            }
        })
        .collect();
    let mut settings = Settings::default();
    settings.selection.extend_select = vec!["ALL".to_owned()];
    let program = glint::link::Program {
        name: "example".into(),
        inputs,
        host,
    };
    glint::link::link_program(&program, &settings)
        .report
        .diagnostics
        .iter()
        .map(|d| d.rule.code)
        .collect()
}

fn codes_for(example: &str, min_version: bool) -> Vec<&'static str> {
    let dir = std::env::temp_dir().join(format!("glint-doc-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    // An example may name its file on its first line: `// file: NAME`.
    let name = example
        .lines()
        .next()
        .and_then(|l| l.strip_prefix("// file: "))
        .unwrap_or("example.frag");
    let path = dir.join(name.trim());
    std::fs::write(&path, unescape(example)).unwrap();
    let input = Input {
        path: path.clone(),
        bytes: std::fs::read(&path).unwrap(),
        stage: None,
        directory: dir,
    };
    // Every rule runs, so that off-by-default (pedantic) rules are judged too.
    let mut settings = Settings::default();
    settings.selection.extend_select = vec!["ALL".to_owned()];
    settings.min_version = min_version;
    check_source(&input, &settings)
        .into_iter()
        .flat_map(|r| r.diagnostics)
        .map(|d| d.rule.code)
        .collect()
}

/// A cross-check rule's example: checked by the CLI with `--cross-check
/// glslang`, because the rule needs the other tool's verdict.
fn cross_check_codes_for(example: &str) -> Vec<String> {
    let dir = tempfile::tempdir().unwrap();
    let name = example
        .lines()
        .next()
        .and_then(|l| l.strip_prefix("// file: "))
        .unwrap_or("example.frag");
    let path = dir.path().join(name.trim());
    std::fs::write(&path, unescape(example)).unwrap();
    let output = std::process::Command::new(env!("CARGO_BIN_EXE_glint"))
        .args([
            "check",
            "--no-config",
            "--no-cache",
            "--cross-check",
            "glslang",
            "--format",
            "json",
        ])
        .arg(&path)
        .output()
        .unwrap();
    let document: serde_json::Value = serde_json::from_slice(&output.stdout).unwrap();
    document["files"]
        .as_array()
        .unwrap()
        .iter()
        .flat_map(|f| f["diagnostics"].as_array().unwrap())
        .map(|d| d["code"].as_str().unwrap().to_owned())
        .collect()
}

#[test]
fn doc_examples_trigger_and_use_instead_does_not() {
    for rule in RULES {
        if rule.code == "GL0999" {
            continue;
        }
        if rule.docs.contains("--cross-check") {
            if !common::glslang_available() {
                continue;
            }
            let codes = |title: &str| cross_check_codes_for(&rule.example(title).unwrap());
            assert!(
                codes("Example").iter().any(|c| c == rule.code),
                "{}: Example does not trigger it",
                rule.code
            );
            assert!(
                !codes("Use instead").iter().any(|c| c == rule.code),
                "{}: Use instead triggers it",
                rule.code
            );
            continue;
        }
        // The minimum-version rules run only under `--min-version`.
        let min_version = rule.docs.contains("--min-version");
        let example = rule
            .example("Example")
            .unwrap_or_else(|| panic!("{} has no glsl example", rule.code));
        let fixed = rule
            .example("Use instead")
            .unwrap_or_else(|| panic!("{} has no glsl fix", rule.code));
        let codes = |text: &str| {
            if rule.check.is_program() {
                program_codes_for(text)
            } else {
                codes_for(text, min_version)
            }
        };
        assert!(
            codes(&example).contains(&rule.code),
            "{}: Example does not trigger it",
            rule.code
        );
        assert!(
            !codes(&fixed).contains(&rule.code),
            "{}: Use instead triggers it",
            rule.code
        );
    }
}

#[test]
fn messages_follow_house_style() {
    insta::glob!(
        "fixtures/*/*.{vert,tesc,tese,geom,frag,comp,glsl}",
        |path| {
            for report in common::check_file(path, &Settings::default()) {
                for diagnostic in &report.diagnostics {
                    let message = &diagnostic.message;
                    let first = message.chars().next().unwrap();
                    assert!(
                        !first.is_uppercase(),
                        "{}: message starts uppercase: {message}",
                        diagnostic.rule.code
                    );
                    assert!(
                        !message.ends_with('.'),
                        "{}: trailing period: {message}",
                        diagnostic.rule.code
                    );
                }
            }
        }
    );
}

#[test]
fn declared_fixes_are_made() {
    use glint::lint::rule::FixAvailability;
    for rule in RULES.iter().filter(|r| r.fix != FixAvailability::None) {
        let example = rule.example("Example").unwrap();
        let dir = std::env::temp_dir().join(format!("glint-fix-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let input = Input {
            path: dir.join("example.frag"),
            bytes: unescape(&example).into_bytes(),
            stage: None,
            directory: dir,
        };
        let fixed = check_source(&input, &Settings::default())
            .into_iter()
            .flat_map(|r| r.diagnostics)
            .any(|d| d.rule.code == rule.code && d.fix.is_some());
        assert!(
            fixed,
            "{} declares a fix but its example gets none",
            rule.code
        );
    }
}

/// `docs/rules.md` is generated from the registry; `GLINT_BLESS=1` rewrites it.
#[test]
fn generated_rule_docs_are_current() {
    let path = common::root().join("docs/rules.md");
    let generated = glint::report::rules_markdown();
    if std::env::var("GLINT_BLESS").is_ok() {
        std::fs::write(&path, &generated).unwrap();
    }
    let on_disk = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        on_disk == generated,
        "docs/rules.md is stale: run `GLINT_BLESS=1 cargo test --test rules`"
    );
}
