//! Run time against error (`cargo bench --bench accuracy [-- SUITE_DIR...]`):
//! for each analysis mode, the files, wall time, time per file, the verdict
//! error rate against a labelled suite's `labels.jsonl`, and how often glint
//! disagrees with each oracle. Writes `docs/accuracy-bench.md` and
//! `docs/accuracy-bench.svg` (time per file against error, one point per
//! mode, and glslang's own point).
//!
//! A suite is a folder with a `labels.jsonl` in the format of
//! `../shared/corpus-glslang` (one object a line: `path`, `expect` for compile
//! and link, `expect_compile`; `excluded` rows are skipped); that suite is
//! the default. Files without `#version` are ES 1.00, as glslang reads them.
//!
//! The modes, each including the ones before it:
//! 1. syntax: the parse alone; a syntax error rejects;
//! 2. semantic: `glint check` (every rule); its verdict is the compile verdict;
//! 3. semantic + link: each shader that glslang's tests link is also linked
//!    alone (without `missing-vertex-stage`, as glslang links one stage), and
//!    judged against `expect`;
//! 4. plus glslang: rejected when glint or glslang rejects (what a user running
//!    both sees), against `expect`;
//! 5. plus gl: rejected when glint, glslang or the GL driver rejects.
//!
//! Everything runs on one thread, so the times add up as a user's would on one core.

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use glint::lint::{check_source, Input, Settings, Verdict};
use glint::oracle::gl::GlJob;
use glint::oracle::{glslang, OracleOptions, OracleShader, OracleVerdict};
use glint::sema::version::{Profile, VersionSource};

struct Labelled {
    input: Input,
    expect_compile: bool,
    expect_linked: bool,
    /// Whether glslang's tests link the file (else only its compile is labelled).
    linked: bool,
}

fn load(suite: &Path) -> Vec<Labelled> {
    let text = std::fs::read_to_string(suite.join("labels.jsonl")).expect("labels.jsonl");
    let mut out = Vec::new();
    for line in text.lines() {
        let label: serde_json::Value = serde_json::from_str(line).expect("a JSON line");
        if label["expect"] == "excluded" {
            continue;
        }
        let path = suite.join(label["path"].as_str().unwrap());
        out.push(Labelled {
            input: Input {
                bytes: std::fs::read(&path).unwrap(),
                directory: path.parent().unwrap().to_path_buf(),
                path,
                stage: None,
            },
            expect_compile: label["expect_compile"] == "pass",
            expect_linked: label["expect"] == "pass",
            linked: label["linked"] == true,
        });
    }
    out
}

/// A mode's row: time and verdicts (true = accepted), one per file.
struct Row {
    mode: &'static str,
    time: Duration,
    accepted: Vec<bool>,
    against_link: bool,
    /// The files the row is judged on: all for glint, the decided ones for an oracle alone.
    judged: Option<Vec<bool>>,
}

fn error_rate(row: &Row, files: &[Labelled]) -> (f64, usize) {
    let judged = |index: usize| row.judged.as_ref().is_none_or(|j| j[index]);
    let total = (0..files.len()).filter(|&i| judged(i)).count();
    let wrong = row
        .accepted
        .iter()
        .zip(files)
        .enumerate()
        .filter(|(index, _)| judged(*index))
        .map(|(_, pair)| pair)
        .filter(|(accepted, label)| {
            let expected = if row.against_link && label.linked {
                label.expect_linked
            } else {
                label.expect_compile
            };
            **accepted != expected
        })
        .count();
    (wrong as f64 / total.max(1) as f64, total)
}

fn disagreement_rate(ours: &[bool], theirs: &[Option<bool>]) -> String {
    let decided: Vec<(bool, bool)> = ours
        .iter()
        .zip(theirs)
        .filter_map(|(o, t)| t.map(|t| (*o, t)))
        .collect();
    if decided.is_empty() {
        return "-".into();
    }
    let differ = decided.iter().filter(|(o, t)| o != t).count();
    format!(
        "{:.1}% ({differ}/{})",
        differ as f64 * 100.0 / decided.len() as f64,
        decided.len()
    )
}

fn shader_of(input: &Input, settings: &Settings) -> OracleShader {
    let report = check_source(input, settings).remove(0);
    OracleShader {
        path: input.path.clone(),
        text: None,
        stage: report.stage,
        version: report.version,
        has_version_directive: report.version.source == VersionSource::Directive,
        defines: Vec::new(),
        include_roots: Vec::new(),
        vulkan: false,
    }
}

fn main() {
    if !std::env::args().any(|a| a == "--bench") {
        println!("benchmark: run with `cargo bench --bench accuracy`");
        return;
    }
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let mut suites: Vec<PathBuf> = std::env::args()
        .skip(1)
        .filter(|a| !a.starts_with('-'))
        .map(PathBuf::from)
        .collect();
    if suites.is_empty() {
        suites.push(root.join("../shared/corpus-glslang"));
    }
    let settings = Settings {
        default_version: (100, Profile::Es),
        ..Settings::default()
    };
    let mut files = Vec::new();
    for suite in &suites {
        files.extend(load(suite));
    }
    let count = files.len();
    // The work runs on a thread with room for deep trees, as the CLI's pool does.
    let (rows, oracle_rows, disagreements) = std::thread::Builder::new()
        .stack_size(256 << 20)
        .spawn(move || measure(&files, &settings))
        .unwrap()
        .join()
        .unwrap();
    let mut table = format!(
        "<!-- Generated by `cargo bench --bench accuracy`; refresh when the numbers move. -->\n\
         # Run time against error\n\n\
         {count} labelled files ({}); one thread; {}.\n\n\
         | mode | files | wall time | time per file | verdict error | disagrees with glslang | disagrees with gl |\n\
         |---|---|---|---|---|---|---|\n",
        suites
            .iter()
            .map(|s| s.file_name().unwrap().to_string_lossy().into_owned())
            .collect::<Vec<_>>()
            .join(", "),
        std::env::consts::ARCH
    );
    let mut points = Vec::new();
    for (row, (glslang, gl)) in rows.iter().zip(&disagreements) {
        let per_file = row.time.as_secs_f64() * 1000.0 / count.max(1) as f64;
        let (error, _) = error_rate(row, &oracle_rows.1);
        table.push_str(&format!(
            "| {} | {count} | {:.2} s | {per_file:.2} ms | {:.1}% | {glslang} | {gl} |\n",
            row.mode,
            row.time.as_secs_f64(),
            error * 100.0
        ));
        points.push((row.mode, per_file, error));
    }
    for row in &oracle_rows.0 {
        let (error, judged) = error_rate(row, &oracle_rows.1);
        let per_file = row.time.as_secs_f64() * 1000.0 / judged.max(1) as f64;
        table.push_str(&format!(
            "| {} (alone) | {judged} | {:.2} s | {per_file:.2} ms | {:.1}% | | |\n",
            row.mode,
            row.time.as_secs_f64(),
            error * 100.0
        ));
        points.push((row.mode, per_file, error));
    }
    table.push_str(
        "\nThe error is the share of files whose verdict differs from the label \
         (`expect_compile` for the first two modes; after them `expect` for the files glslang's tests link, `expect_compile` for the others). The labels come \
         from glslang's own test expectations, made by the glslang of its test suite: \
         the installed glslang alone shows how far another build of it is from them, \
         and the GL driver's point shows an independent compiler. An oracle alone is judged on the files it decided (the driver gets only files with a `#version`).\n",
    );
    print!("{table}");
    std::fs::write(root.join("docs/accuracy-bench.md"), &table).unwrap();
    std::fs::write(root.join("docs/accuracy-bench.svg"), svg(&points)).unwrap();
}

type Measured = (Vec<Row>, (Vec<Row>, Vec<Labelled>), Vec<(String, String)>);

fn measure(files: &[Labelled], settings: &Settings) -> Measured {
    let options = OracleOptions {
        // The GL child is glint itself, not this benchmark.
        glint_exe: Some(PathBuf::from(env!("CARGO_BIN_EXE_glint"))),
        ..OracleOptions::default()
    };
    // 1. syntax
    let start = Instant::now();
    let syntax: Vec<bool> = files
        .iter()
        .map(|f| glint::lint::engine::parse_only(&f.input, settings) == 0)
        .collect();
    let syntax_time = start.elapsed();
    // 2. semantic
    let start = Instant::now();
    let semantic: Vec<bool> = files
        .iter()
        .map(|f| {
            check_source(&f.input, settings)
                .iter()
                .all(|r| r.verdict == Verdict::Accept)
        })
        .collect();
    let semantic_time = start.elapsed();
    // 3. semantic + link (the link checks each shader again, as `glint link` does)
    // Files glslang's tests do not link keep their compile verdict. A lone
    // shader is linked as glslang links one: no other stage is required.
    let start = Instant::now();
    let linked: Vec<bool> =
        files
            .iter()
            .zip(&semantic)
            .map(|(f, compiled)| {
                if !f.linked {
                    return *compiled;
                }
                let report = glint::link::link(std::slice::from_ref(&f.input), settings);
                report.report.verdict == Verdict::Accept
                    && !report.report.diagnostics.iter().any(|d| {
                        d.severity == glint::lint::Severity::Error && d.rule.code != "GL0709"
                    })
            })
            .collect();
    let link_time = semantic_time + start.elapsed();
    // glslang alone, batched as `--cross-check glslang` does.
    let shaders: Vec<OracleShader> = files
        .iter()
        .map(|f| shader_of(&f.input, settings))
        .collect();
    let start = Instant::now();
    let mut glslang_verdicts: Vec<Option<bool>> = vec![None; files.len()];
    for batch in glslang::plan_batches(&shaders, &options) {
        let members: Vec<&OracleShader> = batch.iter().map(|&i| &shaders[i]).collect();
        for (index, report) in batch.iter().zip(glslang::check_batch(&members, &options)) {
            glslang_verdicts[*index] = report
                .verdict
                .is_decided()
                .then_some(report.verdict == OracleVerdict::Accept);
        }
    }
    let glslang_time = start.elapsed();
    // The GL driver alone, on the files with a `#version` (a driver reads the
    // others as 1.10, the labels as ES 1.00), each linked alone.
    let given: Vec<usize> = (0..shaders.len())
        .filter(|&i| shaders[i].has_version_directive)
        .collect();
    let jobs: Vec<GlJob> = given
        .iter()
        .map(|&i| GlJob {
            shaders: vec![shaders[i].clone()],
            link: files[i].linked,
        })
        .collect();
    let start = Instant::now();
    let mut gl_verdicts: Vec<Option<bool>> = vec![None; files.len()];
    let results = jobs
        .chunks(options.batch)
        .flat_map(|chunk| glint::oracle::gl::check(chunk, &options).1);
    for (&index, report) in given.iter().zip(results) {
        gl_verdicts[index] = report
            .verdict
            .is_decided()
            .then_some(report.verdict == OracleVerdict::Accept);
    }
    let gl_time = start.elapsed();
    let both = |ours: &[bool], theirs: &[Option<bool>]| -> Vec<bool> {
        ours.iter()
            .zip(theirs)
            .map(|(o, t)| *o && t.unwrap_or(true))
            .collect()
    };
    let with_glslang = both(&linked, &glslang_verdicts);
    let with_gl = both(&with_glslang, &gl_verdicts);
    let rows = vec![
        Row {
            mode: "syntax",
            time: syntax_time,
            accepted: syntax.clone(),
            against_link: false,
            judged: None,
        },
        Row {
            mode: "semantic",
            time: semantic_time,
            accepted: semantic.clone(),
            against_link: false,
            judged: None,
        },
        Row {
            mode: "semantic + link",
            time: link_time,
            accepted: linked.clone(),
            against_link: true,
            judged: None,
        },
        Row {
            mode: "+ glslang",
            time: link_time + glslang_time,
            accepted: with_glslang,
            against_link: true,
            judged: None,
        },
        Row {
            mode: "+ gl",
            time: link_time + glslang_time + gl_time,
            accepted: with_gl,
            against_link: true,
            judged: None,
        },
    ];
    let disagreements = vec![
        (
            disagreement_rate(&syntax, &glslang_verdicts),
            disagreement_rate(&syntax, &gl_verdicts),
        ),
        (
            disagreement_rate(&semantic, &glslang_verdicts),
            disagreement_rate(&semantic, &gl_verdicts),
        ),
        (
            disagreement_rate(&linked, &glslang_verdicts),
            disagreement_rate(&linked, &gl_verdicts),
        ),
        (String::new(), String::new()),
        (String::new(), String::new()),
    ];
    let alone = |verdicts: &[Option<bool>]| verdicts.iter().map(|v| v.unwrap_or(true)).collect();
    let oracles = vec![
        Row {
            mode: "glslang",
            time: glslang_time,
            accepted: alone(&glslang_verdicts),
            against_link: true,
            judged: Some(glslang_verdicts.iter().map(Option::is_some).collect()),
        },
        Row {
            mode: "gl",
            time: gl_time,
            accepted: alone(&gl_verdicts),
            against_link: true,
            judged: Some(gl_verdicts.iter().map(Option::is_some).collect()),
        },
    ];
    let labels = files
        .iter()
        .map(|f| Labelled {
            input: f.input.clone(),
            expect_compile: f.expect_compile,
            expect_linked: f.expect_linked,
            linked: f.linked,
        })
        .collect();
    (rows, (oracles, labels), disagreements)
}

/// Time per file (log scale) against verdict error, one labelled point per mode.
fn svg(points: &[(&str, f64, f64)]) -> String {
    let (width, height, margin) = (640.0, 400.0, 60.0);
    let min_t = points
        .iter()
        .map(|p| p.1)
        .fold(f64::MAX, f64::min)
        .max(1e-3);
    let max_t = points
        .iter()
        .map(|p| p.1)
        .fold(0.0, f64::max)
        .max(min_t * 10.0);
    let (low, high) = (min_t.log10().floor(), max_t.log10().ceil());
    let max_e = points.iter().map(|p| p.2).fold(0.0, f64::max).max(0.05) * 1.15;
    let x = |t: f64| margin + (t.log10() - low) / (high - low) * (width - 2.0 * margin);
    let y = |e: f64| height - margin - e / max_e * (height - 2.0 * margin);
    let mut out = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{width}\" height=\"{height}\" font-family=\"sans-serif\" font-size=\"12\">\n\
         <rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n\
         <line x1=\"{margin}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"black\"/>\n\
         <line x1=\"{margin}\" y1=\"{margin}\" x2=\"{margin}\" y2=\"{}\" stroke=\"black\"/>\n\
         <text x=\"{}\" y=\"{}\" text-anchor=\"middle\">time per file (ms, log scale)</text>\n\
         <text x=\"15\" y=\"{}\" transform=\"rotate(-90 15 {})\" text-anchor=\"middle\">verdict error (%)</text>\n",
        height - margin,
        width - margin,
        height - margin,
        height - margin,
        width / 2.0,
        height - 15.0,
        height / 2.0,
        height / 2.0
    );
    let mut decade = low;
    while decade <= high {
        let t = 10f64.powf(decade);
        out.push_str(&format!(
            "<text x=\"{:.1}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n",
            x(t),
            height - margin + 18.0,
            if t < 1.0 {
                format!("{t}")
            } else {
                format!("{t:.0}")
            }
        ));
        decade += 1.0;
    }
    for step in 0..=4 {
        let e = max_e * step as f64 / 4.0;
        out.push_str(&format!(
            "<text x=\"{}\" y=\"{:.1}\" text-anchor=\"end\">{:.0}</text>\n",
            margin - 6.0,
            y(e) + 4.0,
            e * 100.0
        ));
    }
    for (index, (mode, t, e)) in points.iter().enumerate() {
        let oracle = index >= points.len().saturating_sub(2);
        let colour = if oracle { "#c0392b" } else { "#2962ff" };
        out.push_str(&format!(
            "<circle cx=\"{:.1}\" cy=\"{:.1}\" r=\"5\" fill=\"{colour}\"/>\n<text x=\"{:.1}\" y=\"{:.1}\">{}{}</text>\n",
            x(*t),
            y(*e),
            x(*t) + 8.0,
            y(*e) - 6.0 - (index % 2) as f64 * 10.0,
            mode.replace('&', "&amp;"),
            if oracle { " alone" } else { "" }
        ));
    }
    out.push_str("</svg>\n");
    out
}
