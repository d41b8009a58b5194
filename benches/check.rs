//! A plain benchmark harness (`cargo bench --bench check`): time per file for the
//! parse alone and for the whole check, over `corpus/` and, when present,
//! glslang's test shaders. The semantic layers must stay within twice the parse.

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use glint::lint::{check_source, Input, Settings};
use glint::sema::version::Profile;

fn shaders(dir: &Path) -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = ignore::WalkBuilder::new(dir)
        .build()
        .flatten()
        .map(|e| e.into_path())
        .filter(|p| p.is_file() && glint::syntax::stage::is_shader_path(p))
        .collect();
    files.sort();
    files
}

fn time(
    label: &str,
    inputs: &[Input],
    settings: &Settings,
    rounds: u32,
    parse_only: bool,
) -> Duration {
    let start = Instant::now();
    for _ in 0..rounds {
        for input in inputs {
            if parse_only {
                std::hint::black_box(glint::lint::engine::parse_only(input, settings));
            } else {
                std::hint::black_box(check_source(input, settings));
            }
        }
    }
    let total = start.elapsed() / rounds;
    println!(
        "{label:<28} {:>5} files  {:>9.3} ms total  {:>8.1} µs/file",
        inputs.len(),
        total.as_secs_f64() * 1e3,
        total.as_secs_f64() * 1e6 / inputs.len().max(1) as f64
    );
    total
}

fn main() {
    // `cargo test --all-targets` runs this binary without `--bench`: do not time then.
    if !std::env::args().any(|a| a == "--bench") {
        println!("benchmark: run with `cargo bench --bench check`");
        return;
    }
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let mut suites = vec![("corpus", root.join("corpus"), Settings::default())];
    let glslang = root.join("../shared/corpus-glslang/files");
    if glslang.is_dir() {
        let settings = Settings {
            default_version: (100, Profile::Es),
            ..Settings::default()
        };
        suites.push(("corpus-glslang", glslang, settings));
    }
    let real = root.join("../shared/corpus-real");
    if real.is_dir() {
        suites.push(("corpus-real", real, Settings::default()));
    }
    for (name, dir, settings) in suites {
        let inputs: Vec<Input> = shaders(&dir)
            .into_iter()
            .map(|path| Input {
                bytes: std::fs::read(&path).unwrap(),
                directory: path.parent().unwrap().to_path_buf(),
                path,
                stage: None,
            })
            .collect();
        let rounds = if inputs.len() > 1000 { 1 } else { 5 };
        let parse = time(
            &format!("{name}: parse only"),
            &inputs,
            &settings,
            rounds,
            true,
        );
        let check = time(&format!("{name}: check"), &inputs, &settings, rounds, false);
        println!(
            "{name}: check / parse = {:.2}",
            check.as_secs_f64() / parse.as_secs_f64()
        );
    }
}
