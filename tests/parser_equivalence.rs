//! glint's recursive-descent parser (`syntax::descent`) against glsl-lang's
//! LALR parser on every shader of the shared suites and of `corpus/`: where
//! glsl-lang parses a file, the descent parser must build the same tree, spans
//! included (compared through `Debug`, which prints them); where glsl-lang
//! rejects it, the descent parser must reject it as well.

mod common;

use glint::lint::engine::parse_output;
use glint::lint::{Input, Settings};
use glint::sema::version::Profile;
use glint::syntax::parse::{with_parser, ParseOutput, ParserChoice};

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

/// The tree and the errors, as text.
fn outcome(output: &ParseOutput) -> (String, String) {
    (
        format!("{:?}", output.unit),
        format!("{:?} {:?}", output.errors, output.expansion_cap),
    )
}

/// `None` when the two parsers agree on `path`, else what differs.
fn difference(path: &std::path::Path, settings: &Settings) -> Option<String> {
    let input = Input {
        bytes: std::fs::read(path).ok()?,
        directory: path.parent()?.to_path_buf(),
        path: path.to_path_buf(),
        stage: None,
    };
    let reference = with_parser(ParserChoice::GlslLang, || parse_output(&input, settings));
    let (descent, beyond) = with_parser(ParserChoice::DescentOnly, || {
        let output = parse_output(&input, settings);
        (output, glint::syntax::descent::went_beyond_glsl_lang())
    });
    let (reference_tree, reference_errors) = outcome(&reference);
    let (descent_tree, descent_errors) = outcome(&descent);
    if reference.errors.is_empty() {
        // glsl-lang parsed the file at the first attempt.
        if !descent.errors.is_empty() {
            return Some(format!(
                "glsl-lang parses it, the descent parser does not: {descent_errors}"
            ));
        }
        if reference_tree != descent_tree {
            let at = reference_tree
                .bytes()
                .zip(descent_tree.bytes())
                .position(|(a, b)| a != b)
                .unwrap_or(reference_tree.len().min(descent_tree.len()));
            let from = at.saturating_sub(300);
            return Some(format!(
                "the trees differ at byte {at}:\n  glsl-lang: …{}…\n  descent:   …{}…",
                &reference_tree[from..(at + 300).min(reference_tree.len())],
                &descent_tree[from..(at + 300).min(descent_tree.len())],
            ));
        }
        return None;
    }
    // glsl-lang met an error (or an error came before the parse): the descent
    // parser must not build a tree with fewer errors, unless it took a piece
    // of GLSL's grammar that glsl-lang's lacks.
    if descent.unit.is_some()
        && !beyond
        && (descent_errors != reference_errors || descent_tree != reference_tree)
    {
        return Some(format!(
            "glsl-lang rejects it ({reference_errors}), the descent parser accepts it"
        ));
    }
    None
}

#[test]
fn the_descent_parser_builds_glsl_langs_tree_on_every_suite() {
    let mut suites: Vec<(std::path::PathBuf, Settings)> =
        vec![(common::root().join("corpus"), Settings::default())];
    if let Some(shared) = common::shared() {
        for suite in [
            "corpus-glslang",
            "corpus-piglit",
            "corpus-real",
            "corpus-libretro",
        ] {
            let settings = if suite == "corpus-glslang" {
                Settings {
                    default_version: (100, Profile::Es),
                    ..Settings::default()
                }
            } else {
                Settings::default()
            };
            suites.push((shared.join(suite), settings));
        }
    }
    let (checked, failures) = common::with_big_stack(move || {
        let mut checked = 0;
        let mut failures = Vec::new();
        for (dir, settings) in &suites {
            let files = shader_files(dir);
            assert!(!files.is_empty(), "no shaders under {}", dir.display());
            for path in files {
                checked += 1;
                if let Some(difference) = difference(&path, settings) {
                    failures.push(format!("{}: {difference}", path.display()));
                }
            }
        }
        (checked, failures)
    });
    // The five suites hold 4,633 shaders; fewer means a suite went missing.
    assert!(checked > 4_500, "only {checked} files");
    assert!(
        failures.is_empty(),
        "{} of {checked} files differ; the first:\n{}",
        failures.len(),
        failures[0]
    );
}
