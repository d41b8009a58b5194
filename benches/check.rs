//! A plain benchmark harness (`cargo bench --bench check`): time per file for the
//! parse alone and for the whole check, over `corpus/` and, when present,
//! the shared suites (glslang's tests, piglit, real and libretro shaders).
//! The semantic layers should stay within twice the parse; the check of a
//! big generated file must stay linear in its size, or the bench exits 1.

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
    // glsl-lang-pp panics on some invalid input, which the parse catches; as
    // in the CLI, those are not printed.
    let default_hook = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        if !glint::syntax::parse::IN_PARSER.with(|flag| flag.get()) {
            default_hook(info);
        }
    }));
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
    for suite in ["corpus-real", "corpus-piglit", "corpus-libretro"] {
        let dir = root.join("../shared").join(suite);
        if dir.is_dir() {
            suites.push((suite, dir, Settings::default()));
        }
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
    if !linear_in_size() {
        std::process::exit(1);
    }
}

/// A fragment shader of about `size` bytes: many small functions, each calling
/// the one before (as `benches/compare.py` generates them).
fn generated_shader(size: usize) -> String {
    let mut text = String::from(
        "#version 450\nlayout(location = 0) out vec4 color;\nfloat f0(float x) { return x; }\n",
    );
    let mut index = 1;
    while text.len() + 120 < size {
        text.push_str(&format!(
            "float f{index}(float x) {{ float y = x * 1.5 + {}.0; return f{}(y) * 0.5; }}\n",
            index % 97,
            index - 1
        ));
        index += 1;
    }
    text.push_str(&format!(
        "void main() {{ color = vec4(f{}(gl_FragCoord.x)); }}\n",
        index - 1
    ));
    text
}

/// The regression guard for big files: the whole check of a generated shader
/// four times bigger must cost less than eight times as much (linear, with
/// room for noise). A quadratic pass (issue 13: 1 MB took 4.9 s, 8 MB 45 s)
/// fails it.
fn linear_in_size() -> bool {
    let settings = Settings::default();
    let mut per_byte = Vec::new();
    for size in [250_000, 1_000_000] {
        let bytes = generated_shader(size).into_bytes();
        let input = Input {
            path: PathBuf::from(format!("generated-{size}.frag")),
            directory: PathBuf::from("."),
            bytes,
            stage: None,
        };
        let parse = time(
            &format!("generated {size} B: parse only"),
            std::slice::from_ref(&input),
            &settings,
            1,
            true,
        );
        let check = time(
            &format!("generated {size} B: check"),
            std::slice::from_ref(&input),
            &settings,
            1,
            false,
        );
        println!(
            "generated {size} B: parse {:.1} MB/s, check {:.1} MB/s",
            size as f64 / 1e6 / parse.as_secs_f64(),
            size as f64 / 1e6 / check.as_secs_f64()
        );
        per_byte.push(check.as_secs_f64() / size as f64);
    }
    let growth = per_byte[1] / per_byte[0];
    println!("cost per byte, 1 MB against 250 KB: {growth:.2} (must stay below 2)");
    growth < 2.0
}
