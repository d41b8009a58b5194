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

// Issue 15: each reproducer, with a generous bound on time (an assertion
// against hangs only) and, through the CLI, on peak memory.

/// Checks `bytes` as `name` and returns the codes, failing past `seconds`.
fn codes_within(name: &str, bytes: Vec<u8>, seconds: u64) -> Vec<&'static str> {
    let started = std::time::Instant::now();
    let found = codes(name, bytes);
    let elapsed = started.elapsed();
    assert!(
        elapsed < std::time::Duration::from_secs(seconds),
        "{name} took {elapsed:?}"
    );
    found
}

/// `(pattern, count)` joined: `a+a+…+a` and the like.
fn repeated(part: &str, count: usize, separator: &str) -> String {
    vec![part; count].join(separator)
}

fn sum_of_terms(terms: usize) -> Vec<u8> {
    format!(
        "#version 330 core\nuniform float a;\nvoid main() {{ float x = {}; gl_Position = vec4(x); }}\n",
        repeated("a", terms, "+")
    )
    .into_bytes()
}

fn macro_bomb(depth: usize) -> Vec<u8> {
    let mut text = String::from("#version 330 core\nout vec4 c;\n#define A0 x x\n");
    for level in 1..=depth {
        text.push_str(&format!("#define A{level} A{} A{}\n", level - 1, level - 1));
    }
    text.push_str(&format!("void main() {{ float x = 1.0; A{depth} }}\n"));
    text.into_bytes()
}

fn mutual_recursion(functions: usize) -> Vec<u8> {
    let mut text = String::from("#version 330 core\nout vec4 c;\n");
    for index in 0..functions {
        text.push_str(&format!("float f{index}(float x);\n"));
    }
    for index in 0..functions {
        let next = (index + 1) % functions;
        text.push_str(&format!(
            "float f{index}(float x) {{ return f{next}(x); }}\n"
        ));
    }
    text.push_str("void main() { c = vec4(f0(1.0)); }\n");
    text.into_bytes()
}

/// An include diamond: each level includes the next twice, 2^levels leaves.
fn include_diamond(levels: usize) -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    for level in 0..levels {
        let next = level + 1;
        std::fs::write(
            dir.path().join(format!("h{level}.glsl")),
            format!("#include \"h{next}.glsl\"\n#include \"h{next}.glsl\"\n"),
        )
        .unwrap();
    }
    std::fs::write(
        dir.path().join(format!("h{levels}.glsl")),
        "float leaf = 1.0;\n",
    )
    .unwrap();
    std::fs::write(
        dir.path().join("main.frag"),
        "#version 330 core\n#extension GL_GOOGLE_include_directive : enable\n#include \"h0.glsl\"\nvoid main() {}\n",
    )
    .unwrap();
    dir
}

#[test]
fn item_1_unterminated_comment_with_invalid_utf8_is_checked() {
    let found = codes_within("a.frag", b"/*\x8c".to_vec(), 30);
    assert!(!found.contains(&"GL0999"), "{found:?}");
    assert!(found.contains(&"GL0002"), "{found:?}");
    // A multi-byte character right before the end of an unterminated comment.
    let found = codes_within("b.frag", "#version 330 core\n/* é".as_bytes().to_vec(), 30);
    assert!(!found.contains(&"GL0999"), "{found:?}");
}

#[test]
fn item_1_a_failing_file_does_not_stop_the_others() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("a.frag"), b"/*\x8c").unwrap();
    for index in 0..5 {
        std::fs::write(
            dir.path().join(format!("ok{index}.frag")),
            "#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n",
        )
        .unwrap();
    }
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_glint"))
        .args(["check", "--no-cache", "--format", "json", "."])
        .current_dir(dir.path())
        .output()
        .unwrap();
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON output");
    assert_eq!(json["files"].as_array().unwrap().len(), 6, "{json}");
    assert_ne!(out.status.code(), Some(101));
}

#[test]
fn item_1_internal_error_report_survives_a_second_failure() {
    // The report built after a panic scans the same bytes again; it must not
    // panic on them itself.
    let input = glint::lint::Input {
        path: "a.frag".into(),
        bytes: b"/*\x8c".to_vec(),
        stage: None,
        directory: std::env::temp_dir(),
    };
    let report =
        glint::lint::guard::internal_error_report(&input, &Settings::default(), "a test failure");
    assert_eq!(report.diagnostics[0].rule.code, "GL0999");
}

#[test]
fn item_2_deep_sums_are_refused_not_a_stack_overflow() {
    assert_eq!(
        codes_within("sum.vert", sum_of_terms(300_000), 120),
        vec!["GL0903"]
    );
    // Below the limit the file is analysed as usual.
    assert_eq!(
        codes_within("sum.vert", sum_of_terms(20_000), 120),
        Vec::<&str>::new()
    );
}

#[test]
fn item_2_deep_brackets_are_refused() {
    let text = format!(
        "#version 330 core\nvoid main() {{ float x = {}1.0{}; gl_Position = vec4(x); }}\n",
        "(".repeat(100_000),
        ")".repeat(100_000)
    );
    assert_eq!(
        codes_within("deep.vert", text.into_bytes(), 60),
        vec!["GL0903"]
    );
}

#[test]
fn item_2_debug_views_run_on_a_big_stack() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("sum.vert");
    std::fs::write(&file, sum_of_terms(300_000)).unwrap();
    for view in ["ast", "symbols", "uniformity"] {
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_glint"))
            .args(["debug", view])
            .arg(&file)
            .output()
            .unwrap();
        assert!(
            out.status.code().is_some(),
            "debug {view} was killed: {out:?}"
        );
        assert_ne!(out.status.code(), Some(101), "debug {view} panicked");
    }
}

#[test]
fn item_3_token_paste_at_end_of_file_terminates() {
    for text in [
        "#define a##",
        "#define a(x) x##",
        "#version 330 core\n#define a ## b",
    ] {
        let found = codes_within("paste.frag", text.as_bytes().to_vec(), 30);
        assert!(!found.contains(&"GL0999"), "{text}: {found:?}");
    }
}

#[test]
fn item_4_chained_decrements_are_linear() {
    let text = format!(
        "#version 330 core\nout vec4 c;\nvoid main() {{ float x = 1.0; float y = {}x; c = vec4(y); }}\n",
        "-".repeat(2_000)
    );
    let found = codes_within("dec.frag", text.into_bytes(), 30);
    assert!(!found.contains(&"GL0999"), "{found:?}");
}

#[test]
fn item_5_macro_bomb_is_refused_quickly() {
    assert_eq!(
        codes_within("bomb.frag", macro_bomb(30), 10),
        vec!["GL0903"]
    );
    // A few doublings stay well under the cap.
    let found = codes_within("small.frag", macro_bomb(3), 10);
    assert!(!found.contains(&"GL0903"), "{found:?}");
}

#[test]
fn item_5_function_like_macro_bomb_is_refused() {
    let mut text = String::from("#version 330 core\n#define F0(x) x x\n");
    for level in 1..=30 {
        text.push_str(&format!(
            "#define F{level}(x) F{}(x) F{}(x)\n",
            level - 1,
            level - 1
        ));
    }
    text.push_str("void main() { F30(y) }\n");
    assert_eq!(
        codes_within("bombf.frag", text.into_bytes(), 10),
        vec!["GL0903"]
    );
}

#[test]
fn item_5_include_diamond_is_refused_quickly() {
    let dir = include_diamond(20);
    let started = std::time::Instant::now();
    let reports = common::check_file(&dir.path().join("main.frag"), &Settings::default());
    assert!(started.elapsed() < std::time::Duration::from_secs(10));
    let found: Vec<&str> = reports[0].diagnostics.iter().map(|d| d.rule.code).collect();
    assert!(found.contains(&"GL0903"), "{found:?}");
}

#[test]
fn item_5_the_cap_is_configurable() {
    // 2^17 tokens from macros, in a file of about 4,000 tokens: under the
    // default cap (64 × 4,000 + 65,536), over a factor of one.
    let mut text = String::from_utf8(macro_bomb(16)).unwrap();
    text.push_str(&format!(
        "float filler[] = float[]({});\n",
        repeated("1.0", 2_000, ",")
    ));
    let run = |factor: u64, text: String| -> Vec<&'static str> {
        let settings = Settings {
            max_expansion: factor,
            ..Settings::default()
        };
        common::with_big_stack(move || {
            let input = glint::lint::Input {
                path: "mid.frag".into(),
                bytes: text.into_bytes(),
                stage: None,
                directory: std::env::temp_dir(),
            };
            check_source(&input, &settings)
                .into_iter()
                .flat_map(|r| r.diagnostics)
                .map(|d| d.rule.code)
                .collect()
        })
    };
    assert!(!run(64, text.clone()).contains(&"GL0903"));
    assert!(run(1, text).contains(&"GL0903"));
}

#[test]
fn item_6_suggestions_are_bounded() {
    let long = format!(
        "#version 330 core\nout vec4 c;\nvoid main() {{ c = vec4({}); }}\n",
        "q".repeat(100_000)
    );
    assert_eq!(
        codes_within("long.frag", long.into_bytes(), 30),
        vec!["GL0201"]
    );
    let mut many = String::from("#version 330 core\nout vec4 c;\nvoid main() { float s = 0.0;\n");
    for index in 0..20_000 {
        many.push_str(&format!("s += undeclared_{index};\n"));
    }
    many.push_str("c = vec4(s); }\n");
    let found = codes_within("many.frag", many.into_bytes(), 120);
    assert_eq!(found.len(), 20_000);
}

#[test]
fn item_7_long_recursion_cycles_are_found() {
    for functions in [65, 1_000] {
        let found = codes_within("cycle.frag", mutual_recursion(functions), 60);
        assert_eq!(
            found.iter().filter(|c| **c == "GL0216").count(),
            1,
            "{functions} functions: {found:?}"
        );
    }
}

#[test]
fn item_8b_binary_input_gets_one_diagnostic() {
    // The first 2 KB of an ELF file, as in the issue: glint's own binary.
    let mut elf = std::fs::read(env!("CARGO_BIN_EXE_glint")).unwrap();
    elf.truncate(2048);
    assert_eq!(codes_within("elf.frag", elf, 30), vec!["GL0002"]);
    // Random bytes: mostly not UTF-8, an eighth of them control bytes.
    let mut noise = Vec::new();
    let mut state: u32 = 0x1234_5678;
    for _ in 0..2_000 {
        state = state.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
        noise.push((state >> 24) as u8);
    }
    assert_eq!(codes_within("noise.frag", noise, 30), vec!["GL0002"]);
    // One stray NUL in a text file stays an ordinary finding at its place.
    let found = codes(
        "nul.frag",
        b"#version 330 core\nvoid main() { float a = 1.0; \0}\n".to_vec(),
    );
    assert_eq!(found, vec!["GL0002"]);
}

#[test]
fn item_20_link_accepts_the_options_check_has() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("a.vert"),
        "#version 330 core\nvoid main() { gl_Position = vec4(0.0); }\n",
    )
    .unwrap();
    std::fs::write(
        dir.path().join("a.frag"),
        "#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n",
    )
    .unwrap();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_glint"))
        .args(["link", "--no-cache", "--exit-zero", "a.vert", "a.frag"])
        .current_dir(dir.path())
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn item_8b_human_output_never_echoes_control_characters() {
    let dir = tempfile::tempdir().unwrap();
    let name = "esc\x1b[31m.frag";
    std::fs::write(
        dir.path().join(name),
        "#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1.0); \x1b[2J undeclared; }\n",
    )
    .unwrap();
    for format in ["human", "short"] {
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_glint"))
            .args([
                "check",
                "--no-cache",
                "--color",
                "never",
                "--format",
                format,
                name,
            ])
            .current_dir(dir.path())
            .output()
            .unwrap();
        let text = String::from_utf8_lossy(&out.stdout);
        assert!(!text.contains('\x1b'), "{format}: {text}");
        assert!(text.contains("esc\\u{1b}[31m.frag"), "{format}: {text}");
    }
}

/// Runs `glint check` on `file` in `dir` and returns its peak memory in bytes
/// and how long it took. The child is started by a small process of its own
/// (`/usr/bin/time`): a child spawned straight from this test process starts
/// from this process's memory (vfork shares it until exec, and Linux carries
/// the high-water mark across exec), and this process is large while other
/// tests run.
fn peak_memory(dir: &std::path::Path, file: &str) -> (u64, std::time::Duration) {
    let started = std::time::Instant::now();
    let report = tempfile::NamedTempFile::new().unwrap();
    let status = std::process::Command::new("/usr/bin/time")
        .arg("-o")
        .arg(report.path())
        .args(["-f", "%M"])
        .arg(env!("CARGO_BIN_EXE_glint"))
        .args([
            "check",
            "--no-cache",
            "--format",
            "short",
            "--exit-zero",
            file,
        ])
        .current_dir(dir)
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .status()
        .expect("/usr/bin/time (GNU time) measures the peak memory");
    assert_eq!(status.code(), Some(0), "{file}: {status:?}");
    let kib: u64 = std::fs::read_to_string(report.path())
        .unwrap()
        .lines()
        .last()
        .unwrap()
        .trim()
        .parse()
        .unwrap();
    (kib * 1024, started.elapsed())
}

#[test]
fn item_8_memory_stays_bounded_on_pathological_inputs() {
    let dir = tempfile::tempdir().unwrap();
    let write = |name: &str, bytes: Vec<u8>| {
        std::fs::write(dir.path().join(name), &bytes).unwrap();
        bytes.len() as u64
    };
    write(
        "tiny.frag",
        b"#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n".to_vec(),
    );
    let (baseline, _) = peak_memory(dir.path(), "tiny.frag");
    let long_name = format!(
        "#version 330 core\nout vec4 c;\nvoid main() {{ c = vec4({}); }}\n",
        "q".repeat(100_000)
    );
    let decrements = format!(
        "#version 330 core\nout vec4 c;\nvoid main() {{ float x = 1.0; float y = {}x; c = vec4(y); }}\n",
        "-".repeat(2_000)
    );
    let mut elf = std::fs::read(env!("CARGO_BIN_EXE_glint")).unwrap();
    elf.truncate(2048);
    // (file, bytes, allowed peak above the baseline as a multiple of the size)
    let mut cases: Vec<(&str, Vec<u8>, u64)> = vec![
        ("bomb.frag", macro_bomb(30), 30),
        ("long.frag", long_name.into_bytes(), 30),
        // FIXME(issue 15 item 8): about 77× in a debug build (4.9 MB above
        // the baseline, counted against the 64 KiB floor): stack pages of the
        // expression walks that recurse once per `--` (1,000 deep here; up to
        // `limits::MAX_NESTING` in general). The deepest frames are
        // `flow::cost::Walker::expr` (3.8 KB in a debug build, 5.2 KB before
        // its call arm went out of line) and `flow::ranges::Walker::expr`.
        // Fix: explicit stacks in those walks, as `limits` has.
        ("dec.frag", decrements.into_bytes(), 100),
        ("elf.frag", elf, 30),
        // Refused from a scan of the text before glsl-lang builds its tree
        // (`limits::longest_operator_chain`); 97× before that.
        ("sum.vert", sum_of_terms(300_000), 30),
        // FIXME(issue 15 item 8): about 96× in a debug build (6 MB above the
        // baseline, counted against the 64 KiB floor), from 280× before the
        // cost model stopped recursing from each call into its callee (it
        // now costs callees first, along the call graph, with its own
        // stack). What is left is heap: glsl-lang's tree alone is about 30
        // bytes a source byte for many small functions (measured with
        // heaptrack on 10,000 of them), and resolution and uniformity add as
        // much again. 30× needs a tree lighter than glsl-lang's for what the
        // passes keep.
        ("cycle.frag", mutual_recursion(1_000), 150),
    ];
    let diamond = include_diamond(20);
    for level in 0..=20 {
        let name = format!("h{level}.glsl");
        let bytes = std::fs::read(diamond.path().join(&name)).unwrap();
        write(&name, bytes);
    }
    cases.push((
        "main.frag",
        std::fs::read(diamond.path().join("main.frag")).unwrap(),
        30,
    ));
    for (name, bytes, factor) in cases {
        // Below 64 KiB of source, allocator noise outweighs the file.
        let size = write(name, bytes).max(64 << 10);
        let (peak, took) = peak_memory(dir.path(), name);
        let above = peak.saturating_sub(baseline);
        eprintln!(
            "{name}: {size} bytes, peak {} KiB ({} KiB above the baseline, {:.0}×), {took:?}",
            peak / 1024,
            above / 1024,
            above as f64 / size as f64
        );
        assert!(
            above <= factor * size,
            "{name}: {above} bytes above the baseline for {size} bytes of source"
        );
        assert!(
            took < std::time::Duration::from_secs(120),
            "{name} took {took:?}"
        );
    }
}

/// Runs glint in `dir` with its own user cache folder (`XDG_CACHE_HOME`), so
/// that no test reads or makes the user's secret key; (exit code, stdout,
/// stderr).
fn glint_in(
    dir: &std::path::Path,
    user_cache: &std::path::Path,
    args: &[&str],
) -> (i32, String, String) {
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_glint"))
        .args(args)
        .current_dir(dir)
        .env("XDG_CACHE_HOME", user_cache)
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let started = std::time::Instant::now();
    // A hang (a FIFO read, a pack that never ends) fails the test, not the suite.
    loop {
        if child.try_wait().unwrap().is_some() {
            break;
        }
        if started.elapsed() > std::time::Duration::from_secs(60) {
            let _ = child.kill();
            panic!("glint {args:?} hung");
        }
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    let out = child.wait_with_output().unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn pack_path(dir: &std::path::Path) -> std::path::PathBuf {
    dir.join(".glint-cache")
        .join(format!("v{}", env!("CARGO_PKG_VERSION")))
        .join("pack")
}

const REJECTED: &str = "#version 330 core\nout vec4 c;\nvoid main() { c = vec3(1.0); }\n";

#[test]
fn item_9_an_edited_cache_entry_is_not_believed() {
    let dir = tempfile::tempdir().unwrap();
    let user = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("bad.frag"), REJECTED).unwrap();
    let check = || {
        glint_in(
            dir.path(),
            user.path(),
            &["check", "--no-config", "--format", "json", "bad.frag"],
        )
    };
    let (code, first, _) = check();
    assert_eq!(code, 1, "{first}");
    assert_eq!(check().0, 1, "from the cache");
    // Edit the entry in place, keys and lengths intact: accept, and a message
    // of our own, as the campaign did.
    let pack = pack_path(dir.path());
    let mut bytes = std::fs::read(&pack).unwrap();
    let replace = |bytes: &mut Vec<u8>, from: &[u8], to: &[u8]| {
        let at = bytes
            .windows(from.len())
            .position(|w| w == from)
            .unwrap_or_else(|| panic!("{}", String::from_utf8_lossy(bytes)));
        bytes[at..at + from.len()].copy_from_slice(to);
    };
    replace(&mut bytes, b"\"reject\":true", b"\"reject\":fals");
    replace(
        &mut bytes,
        b"\"severity\":\"error\"",
        b"\"severity\":\"hint!\"",
    );
    std::fs::write(&pack, &bytes).unwrap();
    let (code, out, err) = check();
    assert_eq!(code, 1, "an edited entry changed the verdict:\n{out}");
    assert_eq!(out, first);
    assert!(
        err.contains("failed validation"),
        "stderr: {err:?} out: {out}"
    );
    // A forged pack, with a well-formed entry under the right key but no MAC
    // from our secret, naming /etc/passwd: a miss, never rendered.
    let bytes = std::fs::read(&pack).unwrap();
    let header = bytes.iter().position(|&b| b == b'\n').unwrap() + 1;
    let key = &bytes[header..header + 16];
    let forged_text = r#"[{"stage":"fragment","stage_source":null,"version":[330,"core","directive"],"reject":false,"diagnostics":[{"code":"GL0001","severity":"error","message":"injected","span":[1,0,40],"labels":[],"notes":[],"help":null,"fix":null}],"sources":["/etc/passwd"],"stage_macro":null}]"#;
    let mut forged = bytes[..header].to_vec();
    forged.extend_from_slice(key);
    forged.extend_from_slice(&(forged_text.len() as u32).to_le_bytes());
    forged.extend_from_slice(&[0u8; 16]);
    forged.extend_from_slice(forged_text.as_bytes());
    std::fs::write(&pack, &forged).unwrap();
    for format in ["human", "json"] {
        let (code, out, err) = glint_in(
            dir.path(),
            user.path(),
            &["check", "--no-config", "--format", format, "bad.frag"],
        );
        assert_eq!(code, 1, "{out}{err}");
        assert!(!out.contains("injected") && !out.contains("root:"), "{out}");
    }
    // The secret lives in the user cache folder, readable by the user only.
    use std::os::unix::fs::PermissionsExt;
    let secret = user.path().join("glint/secret");
    assert_eq!(
        std::fs::metadata(&secret).unwrap().permissions().mode() & 0o777,
        0o600
    );
}

#[test]
fn item_9_entries_are_validated_when_decoded() {
    use glint::report::cache::{decode, encode};
    let path = std::path::Path::new("a.frag");
    let main = REJECTED.as_bytes();
    let input = Input {
        path: path.into(),
        bytes: main.to_vec(),
        stage: None,
        directory: ".".into(),
    };
    let reports = check_source(&input, &Settings::default());
    let text = encode(&reports);
    let none = |_: &std::path::Path| None;
    assert!(decode(&text, path, main, &none).is_some());
    // A span past the end of the file, or in a file that does not exist.
    let far = text.replacen("\"span\":[0,", "\"span\":[0,99999,99999],\"x\":[0,", 1);
    assert!(decode(&far, path, main, &none).is_none(), "{far}");
    let other = text.replacen("\"span\":[0,", "\"span\":[3,", 1);
    assert!(decode(&other, path, main, &none).is_none(), "{other}");
    let wrapped = text.replacen("\"span\":[0,", "\"span\":[4294967296,", 1);
    assert!(decode(&wrapped, path, main, &none).is_none(), "{wrapped}");
    // An included file the caller does not vouch for.
    let named = text.replacen("\"sources\":[]", "\"sources\":[\"/etc/passwd\"]", 1);
    assert!(decode(&named, path, main, &none).is_none(), "{named}");
}

#[test]
fn item_10_a_pack_that_is_not_a_regular_file_is_ignored() {
    let dir = tempfile::tempdir().unwrap();
    let user = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("bad.frag"), REJECTED).unwrap();
    let pack = pack_path(dir.path());
    std::fs::create_dir_all(pack.parent().unwrap()).unwrap();
    let check = || {
        glint_in(
            dir.path(),
            user.path(),
            &["check", "--no-config", "bad.frag"],
        )
    };
    // A FIFO: opening it must not block.
    let fifo = std::ffi::CString::new(pack.to_str().unwrap()).unwrap();
    // SAFETY: a valid path; mkfifo only reads it.
    assert_eq!(unsafe { libc::mkfifo(fifo.as_ptr(), 0o644) }, 0);
    let (code, out, err) = check();
    assert_eq!(code, 1, "{out}");
    assert!(err.contains("not a regular file"), "{err}");
    // A symlink to /dev/zero: never followed.
    std::fs::remove_file(&pack).unwrap();
    std::os::unix::fs::symlink("/dev/zero", &pack).unwrap();
    let (code, _, err) = check();
    assert_eq!(code, 1);
    assert!(err.contains("symbolic link"), "{err}");
    // Over the size cap (sparse): refused before reading.
    std::fs::remove_file(&pack).unwrap();
    let file = std::fs::File::create(&pack).unwrap();
    file.set_len(65 << 20).unwrap();
    drop(file);
    let (code, _, err) = check();
    assert_eq!(code, 1);
    assert!(err.contains("over the limit"), "{err}");
    // The run replaced the bad pack with a good one.
    let (code, _, err) = check();
    assert_eq!(code, 1);
    assert!(err.is_empty(), "{err}");
    // A cache folder that is a link to somewhere else is never written into.
    let elsewhere = tempfile::tempdir().unwrap();
    std::fs::remove_dir_all(dir.path().join(".glint-cache")).unwrap();
    std::os::unix::fs::symlink(elsewhere.path(), dir.path().join(".glint-cache")).unwrap();
    let (code, _, _) = check();
    assert_eq!(code, 1);
    assert!(std::fs::read_dir(elsewhere.path())
        .unwrap()
        .next()
        .is_none());
}

#[test]
fn item_11_cache_info_and_clean() {
    let dir = tempfile::tempdir().unwrap();
    let user = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("bad.frag"), REJECTED).unwrap();
    let (_, out, _) = glint_in(dir.path(), user.path(), &["cache", "info", "--no-config"]);
    assert!(
        out.contains("no pack yet") && out.contains("entries: 0"),
        "{out}"
    );
    glint_in(
        dir.path(),
        user.path(),
        &["check", "--no-config", "bad.frag"],
    );
    let (code, out, _) = glint_in(dir.path(), user.path(), &["cache", "info", "--no-config"]);
    assert_eq!(code, 0);
    assert!(out.contains(".glint-cache"), "{out}");
    assert!(out.contains("entries: 1 (1 valid)"), "{out}");
    let (code, out, _) = glint_in(dir.path(), user.path(), &["cache", "clean", "--no-config"]);
    assert_eq!(code, 0, "{out}");
    assert!(out.contains("removed"), "{out}");
    assert!(!dir.path().join(".glint-cache").exists());
    // A project folder where the cache cannot be made (here `.glint-cache`
    // is a file; a read-only folder is the other case): the user-level cache
    // under `$XDG_CACHE_HOME`.
    std::fs::write(dir.path().join(".glint-cache"), "not a folder").unwrap();
    let (code, _, err) = glint_in(
        dir.path(),
        user.path(),
        &["check", "--no-config", "bad.frag"],
    );
    assert_eq!(code, 1, "{err}");
    assert_eq!(
        std::fs::read_to_string(dir.path().join(".glint-cache")).unwrap(),
        "not a folder"
    );
    let (_, out, _) = glint_in(dir.path(), user.path(), &["cache", "info", "--no-config"]);
    assert!(
        out.contains("user-level")
            && out.contains(user.path().join("glint/projects").to_str().unwrap()),
        "{out}"
    );
    assert!(out.contains("entries: 1 (1 valid)"), "{out}");
    let (_, out, _) = glint_in(dir.path(), user.path(), &["cache", "clean", "--no-config"]);
    assert!(out.contains("glint/projects"), "{out}");
    assert_eq!(
        std::fs::read_to_string(dir.path().join(".glint-cache")).unwrap(),
        "not a folder"
    );
    assert!(!user
        .path()
        .join("glint/projects")
        .read_dir()
        .unwrap()
        .any(|_| true));
}

const FIXABLE: &str = "#version 130\nuniform sampler2D tex;\nin vec2 uv;\nvarying vec4 tint;\nvoid main() { gl_FragColor = texture2D(tex, uv) * tint; }\n";

fn fix_in(dir: &std::path::Path, args: &[&str]) -> (i32, String, String) {
    let user = dir.join(".user-cache");
    let mut all = vec!["fix", "--no-config"];
    all.extend_from_slice(args);
    glint_in(dir, &user, &all)
}

#[test]
fn item_12_fix_writes_through_a_symlink_and_keeps_it() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::create_dir(dir.path().join("real")).unwrap();
    std::fs::write(dir.path().join("real/shader.frag"), FIXABLE).unwrap();
    std::os::unix::fs::symlink("real/shader.frag", dir.path().join("link.frag")).unwrap();
    let (code, out, err) = fix_in(dir.path(), &["link.frag"]);
    assert_eq!(code, 0, "{out}{err}");
    let link = dir.path().join("link.frag");
    assert!(std::fs::symlink_metadata(&link)
        .unwrap()
        .file_type()
        .is_symlink());
    let fixed = std::fs::read_to_string(dir.path().join("real/shader.frag")).unwrap();
    assert!(fixed.contains("in vec4 tint;"), "{fixed}");
    // No temporary left in either folder.
    for folder in [dir.path().to_path_buf(), dir.path().join("real")] {
        for entry in std::fs::read_dir(folder).unwrap() {
            let name = entry.unwrap().file_name();
            assert!(
                !name.to_string_lossy().starts_with(".glint-fix-"),
                "{name:?}"
            );
        }
    }
    // A dangling link is refused with a message, and stays a link.
    std::os::unix::fs::symlink("missing.frag", dir.path().join("dangling.frag")).unwrap();
    let (code, _, _) = fix_in(dir.path(), &["dangling.frag"]);
    assert_ne!(code, 0);
    assert!(std::fs::symlink_metadata(dir.path().join("dangling.frag"))
        .unwrap()
        .file_type()
        .is_symlink());
}

#[test]
fn item_13_hard_links_are_refused_or_written_in_place() {
    use std::os::unix::fs::MetadataExt;
    let dir = tempfile::tempdir().unwrap();
    let first = dir.path().join("a.frag");
    let second = dir.path().join("b.frag");
    std::fs::write(&first, FIXABLE).unwrap();
    std::fs::hard_link(&first, &second).unwrap();
    let (code, _, err) = fix_in(dir.path(), &["a.frag"]);
    assert_eq!(code, 1, "{err}");
    assert!(
        err.contains("2 hard links") && err.contains("--force"),
        "{err}"
    );
    assert_eq!(std::fs::read_to_string(&first).unwrap(), FIXABLE);
    // --force writes through the inode: both names see the fix.
    let (code, out, err) = fix_in(dir.path(), &["--force", "a.frag"]);
    assert_eq!(code, 0, "{out}{err}");
    assert_eq!(std::fs::metadata(&first).unwrap().nlink(), 2);
    assert_eq!(
        std::fs::metadata(&first).unwrap().ino(),
        std::fs::metadata(&second).unwrap().ino()
    );
    assert!(std::fs::read_to_string(&second)
        .unwrap()
        .contains("in vec4 tint;"));
    let leftovers: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .filter(|n| n.to_string_lossy().starts_with(".glint-fix-"))
        .collect();
    assert!(leftovers.is_empty(), "{leftovers:?}");
}

#[test]
fn item_14_read_only_files_need_force() {
    use std::os::unix::fs::PermissionsExt;
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("ro.frag");
    std::fs::write(&path, FIXABLE).unwrap();
    std::fs::set_permissions(&path, std::fs::Permissions::from_mode(0o444)).unwrap();
    let (code, out, err) = fix_in(dir.path(), &["ro.frag"]);
    assert_eq!(code, 1, "{out}{err}");
    assert!(
        err.contains("read-only") && err.contains("--force"),
        "{err}"
    );
    assert!(out.contains("fixed 0 problems in 0 files"), "{out}");
    assert_eq!(std::fs::read_to_string(&path).unwrap(), FIXABLE);
    let (code, _, err) = fix_in(dir.path(), &["--force", "ro.frag"]);
    assert_eq!(code, 0, "{err}");
    assert!(std::fs::read_to_string(&path)
        .unwrap()
        .contains("in vec4 tint;"));
    // Still read-only afterwards.
    assert_eq!(
        std::fs::metadata(&path).unwrap().permissions().mode() & 0o777,
        0o444
    );
    // migrate --write refuses the program as a whole.
    let source = common::root().join("corpus/migrate/reflection");
    for name in ["reflection.vert", "reflection.frag"] {
        std::fs::copy(source.join(name), dir.path().join(name)).unwrap();
    }
    let vert = dir.path().join("reflection.vert");
    let before = std::fs::read_to_string(&vert).unwrap();
    let frag_before = std::fs::read_to_string(dir.path().join("reflection.frag")).unwrap();
    std::fs::set_permissions(&vert, std::fs::Permissions::from_mode(0o444)).unwrap();
    let user = dir.path().join(".user-cache");
    let (code, out, _) = glint_in(
        dir.path(),
        &user,
        &[
            "migrate",
            "--no-config",
            "--write",
            "reflection.vert",
            "reflection.frag",
        ],
    );
    assert_eq!(code, 1, "{out}");
    assert!(out.contains("read-only"), "{out}");
    assert_eq!(std::fs::read_to_string(&vert).unwrap(), before);
    assert_eq!(
        std::fs::read_to_string(dir.path().join("reflection.frag")).unwrap(),
        frag_before,
        "half a program was migrated"
    );
}

#[test]
fn item_15_stale_temporaries_of_killed_runs_are_removed() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("a.frag"), FIXABLE).unwrap();
    // A process that has exited: its temporaries are stale.
    let mut gone = std::process::Command::new("true").spawn().unwrap();
    let dead = gone.id();
    gone.wait().unwrap();
    let stale = dir.path().join(format!(".glint-fix-{dead}-abc123.tmp"));
    std::fs::write(&stale, "half a shader").unwrap();
    // One of a run still going (this test's process) stays.
    let live = dir
        .path()
        .join(format!(".glint-fix-{}-def456.tmp", std::process::id()));
    std::fs::write(&live, "in progress").unwrap();
    // An older glint's name, an hour old.
    let old = dir.path().join(".glint-fix-Xy12Zq");
    std::fs::write(&old, "older").unwrap();
    std::fs::File::options()
        .write(true)
        .open(&old)
        .unwrap()
        .set_modified(std::time::SystemTime::now() - std::time::Duration::from_secs(7200))
        .unwrap();
    let (code, out, err) = fix_in(dir.path(), &["a.frag"]);
    assert_eq!(code, 0, "{out}{err}");
    assert!(!stale.exists(), "a stale temporary survived");
    assert!(!old.exists(), "an old temporary survived");
    assert!(live.exists(), "a live run's temporary was removed");
}

const ACCEPTED: &str = "#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n";

/// Files whose names break line- and tab-based protocols, each paired with
/// whether it is rejected: a verdict that moves to a neighbour shows.
fn awkward_names(dir: &std::path::Path) -> Vec<(&'static str, bool)> {
    let files = [
        ("one\ntwo.frag", true),
        ("one.frag", false),
        ("two.frag", false),
        ("tab\there.frag", true),
        ("-o.frag", false),
        ("ERROR: 0:1: 'x' : fake.frag", false),
        ("line\nERROR: 0:1: 'c' : undeclared.frag", false),
    ];
    for (name, rejected) in files {
        std::fs::write(dir.join(name), if rejected { REJECTED } else { ACCEPTED }).unwrap();
    }
    files.to_vec()
}

fn oracle_verdicts(
    dir: &std::path::Path,
    oracle: &str,
    extra_env: &[(&str, &str)],
) -> std::collections::BTreeMap<String, String> {
    let mut command = std::process::Command::new(env!("CARGO_BIN_EXE_glint"));
    command
        .args([
            "check",
            "--no-config",
            "--no-cache",
            "--cross-check",
            oracle,
            "--format",
            "json",
            ".",
        ])
        .current_dir(dir);
    for (key, value) in extra_env {
        command.env(key, value);
    }
    let out = command.output().unwrap();
    let document: serde_json::Value = serde_json::from_slice(&out.stdout)
        .unwrap_or_else(|e| panic!("{e}: {}", String::from_utf8_lossy(&out.stderr)));
    document["files"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| {
            (
                f["path"]
                    .as_str()
                    .unwrap()
                    .trim_start_matches("./")
                    .to_owned(),
                f["oracles"][oracle]["verdict"].as_str().unwrap().to_owned(),
            )
        })
        .collect()
}

#[test]
fn item_17_glslang_verdicts_map_by_invocation_not_by_name() {
    if !common::glslang_available() {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let files = awkward_names(dir.path());
    let verdicts = oracle_verdicts(dir.path(), "glslang", &[]);
    for (name, rejected) in files {
        let expected = if rejected { "reject" } else { "accept" };
        assert_eq!(
            verdicts.get(name).map(String::as_str),
            Some(expected),
            "{name:?}: {verdicts:?}"
        );
    }
}

#[test]
fn item_17_the_gl_child_protocol_is_framed() {
    if !common::gl_available() {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let files = awkward_names(dir.path());
    let verdicts = oracle_verdicts(dir.path(), "gl", &[]);
    for (name, rejected) in files {
        let expected = if rejected { "reject" } else { "accept" };
        assert_eq!(
            verdicts.get(name).map(String::as_str),
            Some(expected),
            "{name:?}: {verdicts:?}"
        );
    }
}

#[test]
fn item_18_oracles_run_in_a_private_folder_that_is_removed() {
    if !common::glslang_available() {
        return;
    }
    use std::os::unix::fs::PermissionsExt;
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("a.frag"), ACCEPTED).unwrap();
    // A glslang that writes beside itself, as `-V` writes `frag.spv`, and
    // notes where it ran and that folder's mode.
    let tools = tempfile::tempdir().unwrap();
    let log = tools.path().join("where");
    let fake = tools.path().join("glslang");
    std::fs::write(
        &fake,
        format!(
            "#!/bin/sh\ntouch frag.spv\npwd >> '{}'\nstat -c %a . >> '{}'\nexec glslangValidator \"$@\"\n",
            log.display(),
            log.display()
        ),
    )
    .unwrap();
    std::fs::set_permissions(&fake, std::fs::Permissions::from_mode(0o755)).unwrap();
    let temporary = tempfile::tempdir().unwrap();
    let verdicts = oracle_verdicts(
        dir.path(),
        "glslang",
        &[
            ("GLINT_GLSLANG", fake.to_str().unwrap()),
            ("TMPDIR", temporary.path().to_str().unwrap()),
        ],
    );
    assert_eq!(
        verdicts.get("a.frag").map(String::as_str),
        Some("accept"),
        "{verdicts:?}"
    );
    assert!(
        !dir.path().join("frag.spv").exists(),
        "an oracle wrote into the user's folder"
    );
    let names: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(names, vec![std::ffi::OsString::from("a.frag")]);
    let ran = std::fs::read_to_string(&log).unwrap();
    let lines: Vec<&str> = ran.lines().collect();
    assert!(lines.len() >= 2, "{ran}");
    for pair in lines.chunks(2) {
        assert!(
            pair[0].starts_with(temporary.path().to_str().unwrap()),
            "{ran}"
        );
        assert!(pair[0].contains("glint-oracle-"), "{ran}");
        assert_eq!(pair[1], "700", "{ran}");
    }
    // Every private folder is gone.
    let left: Vec<_> = std::fs::read_dir(temporary.path())
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    assert!(left.is_empty(), "{left:?}");
}
