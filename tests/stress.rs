//! `glint stress`: known cases of floating-point error, each checked through
//! the CLI's `glint/stress/v1` JSON.

use std::process::Command;

mod common;

fn stress(file: &str, extra: &[&str]) -> (i32, serde_json::Value, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_glint"))
        .args([
            "stress",
            "--no-config",
            "--format",
            "json",
            "--samples",
            "2000",
        ])
        .args(extra)
        .arg(format!("tests/data/stress/{file}"))
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("glint runs");
    let stdout = String::from_utf8_lossy(&out.stdout).into_owned();
    let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
    let json = serde_json::from_str(&stdout).unwrap_or(serde_json::Value::Null);
    (out.status.code().unwrap_or(-1), json, stderr)
}

fn output<'a>(report: &'a serde_json::Value, name: &str) -> &'a serde_json::Value {
    report["outputs"]
        .as_array()
        .expect("outputs")
        .iter()
        .find(|o| o["name"] == name)
        .unwrap_or_else(|| panic!("no output `{name}` in {report}"))
}

fn number(value: &serde_json::Value) -> f64 {
    value
        .as_f64()
        .unwrap_or_else(|| panic!("not a number: {value}"))
}

#[test]
fn cancellation_loses_every_bit_in_f32() {
    let (code, report, stderr) = stress("cancellation.frag", &[]);
    assert_eq!(code, 0, "{stderr}");
    assert_eq!(report["schema"], "glint/stress/v1");
    // (x + 1.0) - x for x in [1e7, 1e9]: x + 1.0 rounds back to x in f32.
    let difference = output(&report, "result.x");
    assert!(
        number(&difference["f32"]["max_bits"]) >= 20.0,
        "{difference}"
    );
    // sqrt(x + 1.0) - sqrt(x): the same cancellation after a square root.
    let roots = output(&report, "result.y");
    assert!(number(&roots["f32"]["max_bits"]) >= 20.0, "{roots}");
    // In f16 the input itself overflows: every result is NaN.
    assert_eq!(number(&difference["f16"]["non_finite"]), 1.0);
}

#[test]
fn exact_and_singly_rounded_results_stay_within_half_an_ulp() {
    let (code, report, stderr) = stress("exact.frag", &[]);
    assert_eq!(code, 0, "{stderr}");
    let exact = output(&report, "result.x");
    assert_eq!(number(&exact["f32"]["max_bits"]), 0.0, "{exact}");
    assert_eq!(number(&exact["f16"]["max_bits"]), 0.0, "{exact}");
    // One correctly rounded addition: at most half an ulp, log2(1.5) bits.
    let sum = output(&report, "result.y");
    for format in ["f32", "f16"] {
        let bits = number(&sum[format]["max_bits"]);
        assert!(
            bits > 0.0 && bits <= 1.5f64.log2() + 1e-9,
            "{format}: {sum}"
        );
    }
}

#[test]
fn normalize_of_an_interpolated_zero_is_nan_everywhere() {
    let (code, report, stderr) = stress("interpolated_zero.frag", &[]);
    assert_eq!(code, 0, "{stderr}");
    for component in ["normal.x", "normal.y", "normal.z"] {
        let o = output(&report, component);
        assert_eq!(number(&o["f64"]["non_finite"]), 1.0, "{o}");
        assert_eq!(number(&o["f16"]["non_finite"]), 1.0, "{o}");
    }
}

#[test]
fn mediump_length_of_pixel_coordinates_overflows() {
    let (code, report, stderr) = stress("mediump_length.frag", &[]);
    assert_eq!(code, 0, "{stderr}");
    let len = output(&report, "len");
    assert_eq!(number(&len["f32"]["non_finite"]), 0.0, "{len}");
    assert!(number(&len["f16"]["non_finite"]) > 0.5, "{len}");
    assert!(number(&len["f32"]["max_bits"]) < 3.0, "{len}");
}

#[test]
fn an_escape_count_diverges_in_f16_only() {
    let (code, report, stderr) = stress("loop.frag", &[]);
    assert_eq!(code, 0, "{stderr}");
    let escape = output(&report, "escape");
    assert_eq!(number(&escape["f32"]["max_bits"]), 0.0, "{escape}");
    assert!(number(&escape["f16"]["max_bits"]) > 1.0, "{escape}");
    // The witness is the input of the worst sample.
    let witness = &escape["witness"][0];
    assert_eq!(witness["name"], "c");
    let c = number(&witness["values"][0]);
    assert!((-2.0..=0.5).contains(&c), "{witness}");
}

#[test]
fn the_same_seed_gives_the_same_report() {
    let (_, first, _) = stress("loop.frag", &["--seed", "7"]);
    let (_, again, _) = stress("loop.frag", &["--seed", "7"]);
    assert_eq!(first, again);
    assert_eq!(first["seed"], 7);
}

#[test]
fn what_the_evaluator_does_not_model_is_named() {
    // Derivatives need the neighbouring fragments, which one run has not.
    let (code, _, stderr) = stress("derivative.frag", &[]);
    assert_eq!(code, 2, "{stderr}");
    assert!(
        stderr.contains("not supported by the evaluator"),
        "{stderr}"
    );
    assert!(stderr.contains("`fwidth`"), "{stderr}");
}

#[test]
fn a_struct_input_is_sampled_member_by_member() {
    let (code, report, stderr) = stress("struct.frag", &[]);
    assert_eq!(code, 0, "{stderr}");
    let names: Vec<&str> = report["inputs"]
        .as_array()
        .expect("inputs")
        .iter()
        .map(|i| i["name"].as_str().unwrap())
        .collect();
    assert_eq!(names, ["light.position", "light.power", "p"]);
    // The witness names the members, and pasted back runs that sample.
    let result = output(&report, "result");
    let input = result["input"].as_str().expect("input");
    assert!(input.contains("light.position="), "{input}");
    let (code, again, stderr) = stress_path(
        "tests/data/stress/struct.frag",
        &["--no-config", "--samples", "1", "--input", input],
    );
    assert_eq!(code, 0, "{stderr}");
    assert_eq!(
        number(&output(&again, "result")["f16"]["max_bits"]),
        number(&result["f16"]["max_bits"])
    );
}

#[test]
fn arrays_and_structs_are_evaluated() {
    // Constructors, indexing, members, assignment, `.length()`, arrays and
    // structs passed to functions; every value is a sum of products of
    // inputs, so nothing is NaN, and `w[1]` is 3 + 2 (+ 1: `copies[2] == one`).
    let (code, report, stderr) = stress("aggregates.frag", &[]);
    assert_eq!(code, 0, "{stderr}");
    let lengths = output(&report, "result.w");
    assert_eq!(number(&lengths["f32"]["max_bits"]), 0.0, "{lengths}");
    assert_eq!(number(&lengths["f16"]["max_bits"]), 0.0, "{lengths}");
    for component in ["result.x", "result.y", "result.z"] {
        let o = output(&report, component);
        assert_eq!(number(&o["f64"]["non_finite"]), 0.0, "{o}");
        assert!(number(&o["f32"]["max_bits"]) > 0.0, "{o}");
    }
    // One multiplication of two inputs: half an ulp at most.
    let (code, report, stderr) = stress("matrix_functions.frag", &[]);
    assert_eq!(code, 0, "{stderr}");
    let product = output(&report, "result.w");
    assert!(
        number(&product["f32"]["max_bits"]) <= 1.5f64.log2() + 1e-9,
        "{product}"
    );
}

/// `corpus/`'s shaders, every stage, in order.
fn corpus_shaders(dir: &std::path::Path, out: &mut Vec<std::path::PathBuf>) {
    let mut entries: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    entries.sort();
    for path in entries {
        if path.is_dir() {
            corpus_shaders(&path, out);
        } else if path.extension().is_some_and(|e| {
            ["vert", "frag", "comp", "geom", "tesc", "tese"]
                .iter()
                .any(|x| e == *x)
        }) {
            out.push(path);
        }
    }
}

#[test]
fn every_corpus_shader_runs_or_says_why() {
    let root = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let mut shaders = Vec::new();
    corpus_shaders(&root.join("corpus"), &mut shaders);
    let mut listing = String::new();
    let mut ran = 0;
    for path in &shaders {
        let shown = path.strip_prefix(&root).unwrap().display().to_string();
        let (code, report, stderr) = stress_path(&shown, &["--no-config", "--samples", "16"]);
        match code {
            0 => {
                ran += 1;
                assert!(!report["outputs"].as_array().unwrap().is_empty(), "{shown}");
                listing.push_str(&format!("{shown}: runs\n"));
            }
            2 => {
                let reason = common::stress_refusal(
                    &shown,
                    &stderr,
                    &[
                        "not supported by the evaluator",
                        "the shader does not compile",
                    ],
                );
                listing.push_str(&format!("{shown}: {reason}\n"));
            }
            _ => panic!("{shown}: exit {code}: {stderr}"),
        }
    }
    assert!(ran >= 36, "{listing}");
    insta::assert_snapshot!(listing);
}

fn stress_path(path: &str, extra: &[&str]) -> (i32, serde_json::Value, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_glint"))
        .args(["stress", "--format", "json"])
        .args(extra)
        .arg(path)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("glint runs");
    let stdout = String::from_utf8_lossy(&out.stdout).into_owned();
    let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
    let json = serde_json::from_str(&stdout).unwrap_or(serde_json::Value::Null);
    (out.status.code().unwrap_or(-1), json, stderr)
}

#[test]
fn local_error_ranks_the_cancelling_subtraction_first() {
    let (code, report, stderr) = stress("cancellation.frag", &[]);
    assert_eq!(code, 0, "{stderr}");
    let worst = &report["local"][0];
    assert_eq!(worst["line"], 6, "{}", report["local"]);
    assert_eq!(worst["operation"], "-", "{worst}");
    assert!(number(&worst["f32"]["mean_bits"]) >= 15.0, "{worst}");
}

#[test]
fn local_error_of_correctly_rounded_operations_is_at_most_half_an_ulp() {
    // With f32 operands, one f32 operation adds at most half an ulp:
    // log2(1.5) bits. (The f16 column also rounds the f32 operands to f16.)
    let (code, report, stderr) = stress("exact.frag", &[]);
    assert_eq!(code, 0, "{stderr}");
    let lines = report["local"].as_array().expect("local");
    assert!(!lines.is_empty());
    for line in lines {
        assert!(
            number(&line["f32"]["max_bits"]) <= 1.5f64.log2() + 1e-9,
            "{line}"
        );
    }
}

#[test]
fn the_first_nan_is_traced_to_its_statement() {
    let (code, report, stderr) = stress("interpolated_zero.frag", &[]);
    assert_eq!(code, 0, "{stderr}");
    for format in ["f64", "f32", "f16"] {
        let first = &report["first_non_finite"][format];
        assert_eq!(first["line"], 6, "{format}: {first}");
        assert_eq!(first["operation"], "normalize", "{format}: {first}");
        assert_eq!(first["samples"], 2000, "{format}: {first}");
    }
    // A shader without NaN has none.
    let (_, clean, _) = stress("exact.frag", &[]);
    assert!(clean["first_non_finite"]["f32"].is_null(), "{clean}");
}

#[test]
fn texture_lookups_return_unorm_values() {
    let (code, report, stderr) = stress("texture.frag", &[]);
    assert_eq!(code, 0, "{stderr}");
    // texel * 2 - 1 on unorm texels: exact, then one rounding.
    for component in ["color.x", "color.y", "color.z", "color.w"] {
        let o = output(&report, component);
        assert!(number(&o["f32"]["max_bits"]) <= 1.5f64.log2() + 1e-9, "{o}");
        assert_eq!(number(&o["f64"]["non_finite"]), 0.0, "{o}");
    }
    // The same seed draws the same texels.
    let (_, again, _) = stress("texture.frag", &[]);
    assert_eq!(report, again);
}

#[test]
fn the_seed_fractal_diverges_in_f16_and_its_witness_reproduces_it() {
    let listing = "../shared/seed/listings/listing_4_24_fractal.frag";
    let config = "tests/data/stress/seed_fractal.toml";
    let (code, report, stderr) = stress_path(listing, &["--config", config, "--samples", "300"]);
    assert_eq!(code, 0, "{stderr}");
    // Somewhere the f16 iteration escapes at another step than the f64 one
    // (or not at all): the colour is wrong in most of its bits.
    let worst = report["outputs"]
        .as_array()
        .expect("outputs")
        .iter()
        .max_by(|a, b| number(&a["f16"]["max_bits"]).total_cmp(&number(&b["f16"]["max_bits"])))
        .expect("an output");
    let bits = number(&worst["f16"]["max_bits"]);
    assert!(bits >= 10.0, "{worst}");
    // The witness, pasted back with --input, is that sample again.
    let input = worst["input"].as_str().expect("input");
    let (code, again, stderr) = stress_path(
        listing,
        &["--config", config, "--samples", "1", "--input", input],
    );
    assert_eq!(code, 0, "{stderr}");
    let name = worst["name"].as_str().unwrap();
    let replay = output(&again, name);
    assert_eq!(number(&replay["f16"]["max_bits"]), bits, "{replay}");
}

#[test]
fn an_input_the_shader_does_not_have_is_refused() {
    let (code, _, stderr) = stress("exact.frag", &["--input", "nothing=1"]);
    assert_eq!(code, 2, "{stderr}");
    assert!(stderr.contains("no input or uniform `nothing`"), "{stderr}");
    let (code, _, stderr) = stress("exact.frag", &["--input", "a=1,2"]);
    assert_eq!(code, 2, "{stderr}");
    assert!(stderr.contains("1 components"), "{stderr}");
}

#[test]
fn matrices_multiply_column_by_column() {
    let (code, report, stderr) = stress("matrix.frag", &[]);
    assert_eq!(code, 0, "{stderr}");
    // mat2(1.0) * v is v: exact in every precision.
    for component in ["result.x", "result.y"] {
        let o = output(&report, component);
        assert_eq!(number(&o["f32"]["max_bits"]), 0.0, "{o}");
        assert_eq!(number(&o["f16"]["max_bits"]), 0.0, "{o}");
    }
    // (m * 2) * p and 2 * (m * p) agree exactly: scaling by 2 is exact.
    let scaled = output(&report, "result.w");
    assert_eq!(number(&scaled["f32"]["max_bits"]), 0.0, "{scaled}");
    // transpose(R) * (R * v) - v is rounding noise only: f32 keeps none of
    // the f64 result's bits.
    let back = output(&report, "result.z");
    assert!(number(&back["f32"]["max_bits"]) >= 20.0, "{back}");
    assert_eq!(number(&back["f64"]["non_finite"]), 0.0, "{back}");
}

#[test]
fn the_html_report_is_self_contained_and_deterministic() {
    let dir = tempfile::tempdir().unwrap();
    let page = |name: &str| -> String {
        let out = dir.path().join(name);
        let (code, _, stderr) = stress_path(
            "corpus/normals/normals.frag",
            &[
                "--no-config",
                "--samples",
                "200",
                "--html",
                out.to_str().unwrap(),
            ],
        );
        assert_eq!(code, 0, "{stderr}");
        std::fs::read_to_string(out).unwrap()
    };
    let html = page("first.html");
    assert_eq!(html, page("again.html"));
    for external in ["<script", "<link", "src=", "http://", "https://", "url("] {
        assert!(!html.contains(external), "{external}");
    }
    // The error table, the ranked lines against the source, the NaN shares
    // and first statements, and the witness.
    for section in [
        "Error per output",
        "Local error, worst first by f16",
        "First NaN or infinity",
        "Witnesses",
        "--input 'lightPosition=",
    ] {
        assert!(html.contains(section), "{section}");
    }
    insta::assert_snapshot!(html);
}
