//! Corpus tests: the whole tool over `corpus/` (our shaders) and over the seed's
//! listings. One summary snapshot per suite, then every diagnostic, so that a
//! change shows as a diff.

mod common;

use std::path::{Path, PathBuf};

use glint::lint::{FileReport, Settings, Verdict};

fn shaders(dir: &Path) -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = ignore::WalkBuilder::new(dir)
        .build()
        .flatten()
        .filter(|e| e.file_type().is_some_and(|t| t.is_file()))
        .map(|e| e.into_path())
        .filter(|p| glint::syntax::stage::is_shader_path(p))
        .collect();
    files.sort();
    files
}

fn summary(reports: &[FileReport]) -> String {
    let rejected = reports
        .iter()
        .filter(|r| r.verdict == Verdict::Reject)
        .count();
    let clean = reports.iter().filter(|r| r.diagnostics.is_empty()).count();
    format!(
        "files: {}\naccepted: {}\nrejected: {}\nclean: {}\n\n{}",
        reports.len(),
        reports.len() - rejected,
        rejected,
        clean,
        glint::report::render_short(reports)
    )
}

#[test]
fn our_corpus() {
    let root = common::root().join("corpus");
    let mut reports = Vec::new();
    for file in shaders(&root) {
        let text = String::from_utf8_lossy(&std::fs::read(&file).unwrap()).into_owned();
        let file_reports = common::check_file(&file, &Settings::default());
        for report in &file_reports {
            if text.contains("// glint: valid") {
                assert!(
                    report.diagnostics.is_empty(),
                    "{} is marked valid:\n{}",
                    file.display(),
                    glint::report::render_short(&file_reports)
                );
            }
            // `// expect: CODE[, CODE]` marks what a shader that is not valid
            // must report, on the line where each diagnostic starts.
            if text.contains("// expect:") && !file.starts_with(root.join("invalid")) {
                let mut expected = Vec::new();
                for (index, line) in text.lines().enumerate() {
                    if let Some(at) = line.find("// expect:") {
                        for code in line[at + "// expect:".len()..].split(',') {
                            expected.push((index as u32 + 1, code.trim().to_owned()));
                        }
                    }
                }
                let mut found: Vec<(u32, String)> = report
                    .diagnostics
                    .iter()
                    .filter(|d| d.span.file == 0)
                    .map(|d| {
                        (
                            report.sources.main().line_col(d.span.start as usize).line,
                            d.rule.code.to_owned(),
                        )
                    })
                    .collect();
                expected.sort();
                found.sort();
                assert_eq!(found, expected, "{}", file.display());
            }
            if file.starts_with(root.join("invalid")) {
                assert_eq!(
                    report.verdict,
                    Verdict::Reject,
                    "{} should be rejected",
                    file.display()
                );
            }
        }
        reports.extend(file_reports);
    }
    insta::assert_snapshot!(summary(&reports));
}

#[test]
fn seed_listings() {
    let Some(shared) = common::shared() else {
        return;
    };
    let mut reports = Vec::new();
    for folder in ["seed/listings", "seed/listings-raw"] {
        for file in shaders(&shared.join(folder)) {
            let mut file_reports = common::check_file(&file, &Settings::default());
            for report in &mut file_reports {
                report.path = PathBuf::from(folder).join(file.file_name().unwrap());
            }
            reports.extend(file_reports);
        }
    }
    // Every repaired listing parses but 4_05, which has one `}` too many as printed.
    for report in &reports {
        let broken = report.path.starts_with("seed/listings-raw")
            || report
                .path
                .ends_with("listing_4_05_applylight_ffp_lib.vert");
        assert_eq!(
            report.verdict == Verdict::Reject,
            broken,
            "{}",
            report.path.display()
        );
    }
    insta::assert_snapshot!(summary(&reports));
}
