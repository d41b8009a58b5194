//! `cargo bench --bench numeric`: the throughput of `glint stress` (samples
//! per second, one thread) on every `corpus/` shader the evaluator runs,
//! and the cost of the range analysis as a share of a plain check on
//! `../shared/corpus-real` (the check with every rule against the same check
//! with the numeric rules, which alone ask for the analysis, left out).
//! Exits 1 when the analysis costs more than 25 % of the check. Times are
//! this thread's CPU time (the check runs on the calling thread).

use std::path::{Path, PathBuf};
use std::time::Instant;

use glint::lint::{check_source, Input, Settings};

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

fn input(path: &Path) -> Input {
    Input {
        bytes: std::fs::read(path).unwrap(),
        directory: path.parent().unwrap().to_path_buf(),
        path: path.to_path_buf(),
        stage: None,
    }
}

/// Samples per second of one stress run, or `None` when the evaluator
/// does not run the shader.
fn stress_rate(input: &Input, settings: &Settings, samples: usize) -> Option<f64> {
    let checked = check_source(input, settings);
    let first = checked.first()?;
    if first.verdict == glint::lint::Verdict::Reject {
        return None;
    }
    let (parsed, resolution) = glint::lint::engine::analysis(input, settings)?;
    let unit = parsed.unit.as_ref()?;
    let types = glint::sema::typecheck::expression_types(
        unit,
        &resolution,
        &parsed.renames,
        first.version.number,
        first.version.is_es(),
    );
    let given = glint::flow::ranges::annotations(&parsed.sources.main().text);
    let start = Instant::now();
    let report = glint::flow::stress::stress(
        unit,
        &resolution,
        &parsed.renames,
        &types,
        &given,
        &[],
        glint::flow::stress::StressOptions {
            samples,
            seed: 1,
            fragment: first.stage == Some(glint::syntax::Stage::Fragment),
        },
        &|_| 0,
    )
    .ok()?;
    std::hint::black_box(report);
    Some(samples as f64 / start.elapsed().as_secs_f64())
}

/// This thread's CPU time, in seconds: the machine is shared, and wall
/// time counts the other processes' work.
fn thread_cpu() -> f64 {
    let mut time = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: a valid clock id and a pointer to a timespec we own.
    unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut time) };
    time.tv_sec as f64 + time.tv_nsec as f64 * 1e-9
}

fn check_time(inputs: &[Input], settings: &Settings, rounds: u32) -> f64 {
    let start = thread_cpu();
    for _ in 0..rounds {
        for input in inputs {
            std::hint::black_box(check_source(input, settings));
        }
    }
    (thread_cpu() - start) / f64::from(rounds)
}

fn main() {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let settings = Settings::default();
    println!("glint stress, one thread, 1,000 samples (f64, f32 and f16 runs each):");
    let mut rates = Vec::new();
    for path in shaders(&root.join("corpus")) {
        let input = input(&path);
        if let Some(rate) = stress_rate(&input, &settings, 1000) {
            let shown = path.strip_prefix(&root).unwrap().display();
            println!("  {shown:<48} {rate:>10.0} samples/s");
            rates.push(rate);
        }
    }
    if !rates.is_empty() {
        let log_mean = rates.iter().map(|r| r.ln()).sum::<f64>() / rates.len() as f64;
        println!(
            "  {} shaders: geometric mean {:.0} samples/s per core",
            rates.len(),
            log_mean.exp()
        );
    }
    let real = root.join("../shared/corpus-real");
    if !real.is_dir() {
        println!("../shared/corpus-real is missing: no analysis overhead measured");
        return;
    }
    let inputs: Vec<Input> = shaders(&real).iter().map(|p| input(p)).collect();
    let mut without = Settings::default();
    without.selection.ignore = vec!["GL10".to_owned()];
    // Interleaved rounds, the best of each: the machine is shared.
    let mut best_with = f64::INFINITY;
    let mut best_without = f64::INFINITY;
    for _ in 0..3 {
        best_without = best_without.min(check_time(&inputs, &without, 1));
        best_with = best_with.min(check_time(&inputs, &settings, 1));
    }
    let share = (best_with - best_without) / best_with;
    println!(
        "corpus-real ({} files): check {:.3} s CPU, without the numeric rules {:.3} s: the range analysis is {:.1} % of the check",
        inputs.len(),
        best_with,
        best_without,
        share * 100.0
    );
    if share > 0.25 {
        println!("the range analysis costs more than 25 % of the check");
        std::process::exit(1);
    }
}
