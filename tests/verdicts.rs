//! The verdict of every file of every shared suite, against the list stored in
//! `tests/data/verdicts/`: speed work (recovery, laziness, threads) must not
//! change what glint accepts. The lists were first written by the build before
//! the performance work (issue 13), from `glint check --format json`; a change
//! of verdict that is meant (a rule fixed) is re-blessed with `GLINT_BLESS=1`,
//! and the diff of the list is reviewed like a snapshot.

mod common;

use rayon::prelude::*;

use glint::lint::{check_source, Input, Settings, Verdict};
use glint::sema::version::Profile;

const SUITES: &[&str] = &[
    "corpus-glslang",
    "corpus-piglit",
    "corpus-real",
    "corpus-libretro",
];

fn verdict_lines(root: &std::path::Path, settings: &Settings) -> Vec<String> {
    let mut files: Vec<std::path::PathBuf> = ignore::WalkBuilder::new(root)
        .build()
        .flatten()
        .map(|entry| entry.into_path())
        .filter(|path| path.is_file() && glint::syntax::stage::is_shader_path(path))
        .collect();
    files.sort();
    let pool = rayon::ThreadPoolBuilder::new()
        .stack_size(glint::lint::guard::FILE_STACK_BYTES)
        .build()
        .unwrap();
    let mut lines: Vec<String> = pool.install(|| {
        files
            .par_iter()
            .flat_map_iter(|path| {
                let input = Input {
                    bytes: std::fs::read(path).unwrap(),
                    directory: path.parent().unwrap().to_path_buf(),
                    path: path.strip_prefix(root).unwrap().to_path_buf(),
                    stage: None,
                };
                check_source(&input, settings)
                    .into_iter()
                    .map(|report| {
                        let verdict = match report.verdict {
                            Verdict::Accept => "accept",
                            Verdict::Reject => "reject",
                        };
                        let stage = report.stage.map_or("-".to_owned(), |s| s.to_string());
                        format!("{} {stage} {verdict}", report.path.display())
                    })
                    .collect::<Vec<_>>()
            })
            .collect()
    });
    lines.sort();
    lines
}

#[test]
fn every_shared_suite_keeps_its_verdicts() {
    let Some(shared) = common::shared() else {
        return;
    };
    let bless = std::env::var_os("GLINT_BLESS").is_some();
    let mut changed = Vec::new();
    for suite in SUITES {
        let settings = if *suite == "corpus-glslang" {
            Settings {
                default_version: (100, Profile::Es),
                ..Settings::default()
            }
        } else {
            Settings::default()
        };
        let ours = verdict_lines(&shared.join(suite), &settings);
        let stored_path = common::root()
            .join("tests/data/verdicts")
            .join(format!("{suite}.txt"));
        if bless {
            std::fs::write(&stored_path, ours.join("\n") + "\n").unwrap();
            continue;
        }
        let stored = std::fs::read_to_string(&stored_path).unwrap();
        let stored: Vec<&str> = stored.lines().collect();
        assert_eq!(
            ours.len(),
            stored.len(),
            "{suite}: {} reports, {} stored",
            ours.len(),
            stored.len()
        );
        for (line, expected) in ours.iter().zip(&stored) {
            if line != expected {
                changed.push(format!("{suite}: {expected} -> {line}"));
            }
        }
    }
    assert!(
        changed.is_empty(),
        "verdicts changed (re-bless with GLINT_BLESS=1 only if the change is meant):\n{}",
        changed.join("\n")
    );
}
