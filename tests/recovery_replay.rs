//! Recovery from syntax errors over the recorded token stream
//! (`syntax::replay`) against recovery that preprocesses the blanked text
//! again for every attempt (`ParserChoice::DescentThenGlslLangFromText`, the
//! way recovery worked before the replay): on every shader of corpus-glslang
//! (most of whose error tests have syntax errors) and on every shader of
//! `corpus/` and the other shared suites with six statements broken, both must
//! report the same syntax errors, spans, messages and notes included, and
//! build the same tree.
//!
//! One difference is allowed, and it is the replay's gain: where the text's
//! recovery ran into glsl-lang-pp's panic at the end of the file (it panics
//! when glsl-lang's parser asks where the file ended after the last file was
//! closed), that attempt's error is "unexpected end of file" at the end of
//! the text, while the replay, which asks the preprocessor nothing, reports
//! the parser's own end-of-file error. Both stop recovery there.

mod common;

use rayon::prelude::*;

use glint::lint::engine::parse_output;
use glint::lint::{Input, Settings};
use glint::sema::version::Profile;
use glint::syntax::parse::{with_parser, ParseOutput, ParserChoice, SyntaxErrorKind};

fn shader_files(dir: &std::path::Path) -> Vec<std::path::PathBuf> {
    let mut files: Vec<std::path::PathBuf> = ignore::WalkBuilder::new(dir)
        .build()
        .flatten()
        .filter(|entry| entry.file_type().is_some_and(|t| t.is_file()))
        .map(|entry| entry.into_path())
        .filter(|path| glint::syntax::stage::is_shader_path(path))
        .collect();
    files.sort();
    files
}

/// The shader with six statements broken, spread over the file: a `;`
/// dropped, a stray token, an unbalanced parenthesis, twice each (as
/// `benches/compare.py` breaks its error-cost file).
fn broken(text: &str) -> String {
    let mut lines: Vec<String> = text.split('\n').map(str::to_owned).collect();
    let statement = |line: &str, strict: bool| {
        let trimmed = line.trim_start();
        line.trim_end().ends_with(';')
            && (!strict
                || line.contains('(')
                    && !["#", "//", "uniform", "in ", "out ", "layout"]
                        .iter()
                        .any(|p| trimmed.starts_with(p)))
    };
    let mut picks: Vec<usize> = (0..lines.len())
        .filter(|&i| statement(&lines[i], true))
        .collect();
    if picks.len() < 3 {
        picks = (0..lines.len())
            .filter(|&i| statement(&lines[i], false))
            .collect();
    }
    if picks.is_empty() {
        return text.to_owned();
    }
    for kind in 0..6 {
        let index = picks[picks.len() * (kind + 1) / 7];
        let line = &mut lines[index];
        match kind % 3 {
            0 => {
                let kept = line.trim_end();
                *line = kept[..kept.len() - 1].to_owned();
            }
            1 => line.push_str(" @ ;"),
            _ => *line = line.replacen('(', "((", 1),
        }
    }
    lines.join("\n")
}

/// The errors as text, without the end-of-file error of glsl-lang-pp's panic
/// (the reference's) or any end-of-file error the reference lacks (the
/// replay's own), and the tree.
fn outcome(output: &ParseOutput, reference: Option<&ParseOutput>) -> (Vec<String>, String) {
    let errors = output
        .errors
        .iter()
        .filter(|error| {
            let panic_end = error
                .notes
                .iter()
                .any(|note| note == "the file ends inside a macro call or a construct");
            let own_end = reference.is_some_and(|reference| {
                error.kind == SyntaxErrorKind::UnexpectedEnd && !reference.errors.contains(error)
            });
            !panic_end && !own_end
        })
        .map(|error| format!("{error:?}"))
        .collect();
    (errors, format!("{:?}", output.unit))
}

/// `None` when both recoveries agree on the file.
fn difference(input: &Input, settings: &Settings) -> Option<String> {
    let reference = with_parser(ParserChoice::DescentThenGlslLangFromText, || {
        parse_output(input, settings)
    });
    let replayed = with_parser(ParserChoice::DescentThenGlslLang, || {
        parse_output(input, settings)
    });
    let (reference_errors, reference_tree) = outcome(&reference, None);
    let (replayed_errors, replayed_tree) = outcome(&replayed, Some(&reference));
    if reference_errors != replayed_errors {
        return Some(format!(
            "the errors differ:\n  from the text: {reference_errors:#?}\n  replayed:      {replayed_errors:#?}"
        ));
    }
    (reference_tree != replayed_tree).then(|| "the trees differ".to_owned())
}

#[test]
fn recovery_over_the_recorded_stream_reports_what_recovery_from_the_text_reports() {
    let mut inputs: Vec<(Input, Settings)> = Vec::new();
    let mut add = |dir: std::path::PathBuf, settings: Settings, break_it: bool| {
        let files = shader_files(&dir);
        assert!(!files.is_empty(), "no shaders under {}", dir.display());
        for path in files {
            let bytes = std::fs::read(&path).unwrap();
            let bytes = match (break_it, std::str::from_utf8(&bytes)) {
                (true, Ok(text)) => broken(text).into_bytes(),
                _ => bytes,
            };
            let input = Input {
                bytes,
                directory: path.parent().unwrap().to_path_buf(),
                path: path.clone(),
                stage: None,
            };
            inputs.push((input, settings.clone()));
        }
    };
    add(common::root().join("corpus"), Settings::default(), true);
    if let Some(shared) = common::shared() {
        let es = Settings {
            default_version: (100, Profile::Es),
            ..Settings::default()
        };
        add(shared.join("corpus-glslang"), es, false);
        for suite in ["corpus-piglit", "corpus-real", "corpus-libretro"] {
            add(shared.join(suite), Settings::default(), true);
        }
    }
    let checked = inputs.len();
    let replayed_before = glint::syntax::parse::replayed_attempts();
    let failures: Vec<String> = common::with_big_stack(move || {
        let pool = rayon::ThreadPoolBuilder::new()
            .stack_size(glint::lint::guard::FILE_STACK_BYTES)
            .build()
            .unwrap();
        pool.install(|| {
            inputs
                .par_iter()
                .filter_map(|(input, settings)| {
                    difference(input, settings)
                        .map(|difference| format!("{}: {difference}", input.path.display()))
                })
                .collect()
        })
    });
    assert!(checked > 4_500, "only {checked} files");
    // The replay is what is compared: most attempts of recovery use it.
    let replayed = glint::syntax::parse::replayed_attempts() - replayed_before;
    eprintln!("{checked} files, {replayed} attempts replayed");
    assert!(replayed > 10_000, "only {replayed} attempts replayed");
    assert!(
        failures.is_empty(),
        "{} of {checked} files differ; the first:\n{}",
        failures.len(),
        failures[0]
    );
}
