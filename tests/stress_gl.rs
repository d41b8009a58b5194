//! `glint stress --cross-check gl`: glint's f32 evaluator against Mesa
//! (llvmpipe on CI) on every fragment shader of `corpus/`. Each shader is
//! either compared (within the default ulp bound) or listed with the reason
//! it is not: the list is a snapshot, so no shader is skipped silently.
//! Under `CI=true` a missing driver fails (`common::gl_available`).

mod common;

use std::path::Path;
use std::process::Command;

fn cross_check(path: &Path, extra: &[&str]) -> (i32, serde_json::Value, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_glint"))
        .args([
            "stress",
            "--no-config",
            "--cross-check",
            "gl",
            "--format",
            "json",
            "--samples",
            "256",
        ])
        .args(extra)
        .arg(path)
        .current_dir(common::root())
        .output()
        .expect("glint runs");
    let stdout = String::from_utf8_lossy(&out.stdout).into_owned();
    let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
    let json = serde_json::from_str(&stdout).unwrap_or(serde_json::Value::Null);
    (out.status.code().unwrap_or(-1), json, stderr)
}

fn fragment_shaders(dir: &Path, out: &mut Vec<std::path::PathBuf>) {
    let mut entries: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    entries.sort();
    for path in entries {
        if path.is_dir() {
            fragment_shaders(&path, out);
        } else if path.extension().is_some_and(|e| e == "frag") {
            out.push(path);
        }
    }
}

#[test]
fn every_corpus_fragment_shader_matches_llvmpipe_or_says_why() {
    if !common::gl_available() {
        return;
    }
    let root = common::root();
    let mut shaders = Vec::new();
    fragment_shaders(&root.join("corpus"), &mut shaders);
    let mut listing = String::new();
    let mut compared = 0;
    let mut worst: f64 = 0.0;
    for path in &shaders {
        let shown = path.strip_prefix(&root).unwrap().display().to_string();
        let (code, report, stderr) = cross_check(path, &[]);
        match code {
            0 => {
                compared += 1;
                let ulps = report["max_ulps"].as_f64().expect("max_ulps");
                assert!(report["compared"].as_u64().unwrap() > 0, "{report}");
                assert!(
                    report["renderer"].as_str().unwrap().contains("llvmpipe")
                        || std::env::var("CI").is_err(),
                    "{report}"
                );
                worst = worst.max(ulps);
                eprintln!("{shown}: {ulps} ulps");
                listing.push_str(&format!("{shown}: within the bound\n"));
            }
            2 => {
                let reason = common::stress_refusal(
                    &shown,
                    &stderr,
                    &["not supported by", "the shader does not compile"],
                );
                listing.push_str(&format!("{shown}: {reason}\n"));
            }
            _ => panic!("{shown}: exit {code}: {report} {stderr}"),
        }
    }
    eprintln!(
        "worst: {worst} ulps over {compared} shaders checked, {} refused",
        shaders.len() - compared
    );
    // Texture lookups (one bound texel per sampler) and the compatibility
    // profile's fragment inputs are checked too.
    assert!(compared >= 29, "{listing}");
    assert!(worst <= 384.0, "{worst}");
    insta::assert_snapshot!(listing);
}

#[test]
fn exact_arithmetic_agrees_to_the_bit() {
    if !common::gl_available() {
        return;
    }
    for file in ["exact.frag", "loop.frag"] {
        let path = common::root().join("tests/data/stress").join(file);
        let (code, report, stderr) = cross_check(&path, &["--ulps", "0"]);
        assert_eq!(code, 0, "{file}: {report} {stderr}");
        assert_eq!(report["max_ulps"], 0.0, "{file}: {report}");
        assert_eq!(report["compared"], 256, "{file}: {report}");
    }
}

#[test]
fn arrays_structs_and_matrix_built_ins_agree_with_the_driver() {
    if !common::gl_available() {
        return;
    }
    // Struct and array uniforms are set member by member (`taps[1].offset`).
    let path = common::root().join("tests/data/stress/aggregates.frag");
    let (code, report, stderr) = cross_check(&path, &["--ulps", "0"]);
    assert_eq!(code, 0, "{report} {stderr}");
    assert_eq!(report["compared"], 256, "{report}");
    // inverse, determinant, transpose, outerProduct, matrixCompMult: the
    // driver's formulas round differently from glint's cofactors.
    let path = common::root().join("tests/data/stress/matrix_functions.frag");
    let (code, report, stderr) = cross_check(&path, &["--ulps", "64"]);
    assert_eq!(code, 0, "{report} {stderr}");
    assert!(report["compared"].as_u64().unwrap() >= 250, "{report}");
}

/// Every one of the 256 samples of `tests/data/stress/FILE` is compared, and
/// agrees with the driver to the bit.
fn agrees_to_the_bit(file: &str) {
    let path = common::root().join("tests/data/stress").join(file);
    let (code, report, stderr) = cross_check(&path, &["--ulps", "0"]);
    assert_eq!(code, 0, "{file}: {report} {stderr}");
    assert_eq!(report["compared"], 256, "{file}: {report}");
}

#[test]
fn block_and_array_inputs_reach_the_driver_leaf_by_leaf() {
    if common::gl_available() {
        agrees_to_the_bit("aggregate_inputs.frag");
    }
}

#[test]
fn a_written_frag_depth_is_read_from_the_depth_attachment() {
    // Some samples write depths outside [0, 1]: both sides clamp them.
    if common::gl_available() {
        agrees_to_the_bit("frag_depth.frag");
    }
}

#[test]
fn point_coordinates_are_drawn_as_points_where_the_sample_says() {
    if common::gl_available() {
        agrees_to_the_bit("point_coord.frag");
    }
}

#[test]
fn texture_lookups_see_the_texel_glint_binds() {
    if !common::gl_available() {
        return;
    }
    // The texel as looked up (a 2D and a cube texture): llvmpipe's unorm8
    // conversion is within one ulp of the correctly rounded k / 255.
    let path = common::root().join("tests/data/stress/texel.frag");
    let (code, report, stderr) = cross_check(&path, &["--ulps", "1"]);
    assert_eq!(code, 0, "{report} {stderr}");
    assert_eq!(report["compared"], 256, "{report}");
    // texel * 2 - 1: that ulp, doubled, is 2^-24 near 0 (128 ulps at the 2^-8 floor).
    let path = common::root().join("tests/data/stress/texture.frag");
    let (code, report, stderr) = cross_check(&path, &["--ulps", "128"]);
    assert_eq!(code, 0, "{report} {stderr}");
    assert_eq!(report["compared"], 256, "{report}");
}

#[test]
fn undefined_built_in_calls_are_not_compared() {
    if !common::gl_available() {
        return;
    }
    // `pow(max(0.0, d), shininess)` with a shininess sampled in [-1, 1]:
    // pow(0, y <= 0) is undefined (GLSL 4.60 §8.2), and those samples are
    // counted apart.
    let path = common::root().join("corpus/phong/phong.frag");
    let (code, report, stderr) = cross_check(&path, &[]);
    assert_eq!(code, 0, "{report} {stderr}");
    assert!(report["undefined"].as_u64().unwrap() > 0, "{report}");
    assert_eq!(
        report["compared"].as_u64().unwrap() + report["undefined"].as_u64().unwrap(),
        256,
        "{report}"
    );
}

#[test]
fn the_driver_folds_what_the_per_operation_model_rounds() {
    if !common::gl_available() {
        return;
    }
    // `(x + 1.0) - x`: glint rounds `x + 1.0` to x in f32 for large x and
    // gets 0; the driver's compiler simplifies the expression to 1.0 (GLSL
    // 4.60 §4.7.1 lets a compiler reorder operations not marked `precise`).
    let path = common::root().join("tests/data/stress/cancellation.frag");
    let (code, report, stderr) = cross_check(&path, &[]);
    assert_eq!(code, 1, "{report} {stderr}");
    assert_eq!(report["worst"]["glint"], 0.0, "{report}");
    assert_eq!(report["worst"]["driver"], 1.0, "{report}");
}

#[test]
fn a_vertex_shader_is_refused_with_the_reason() {
    let path = common::root().join("corpus/gouraud-core/gouraud.vert");
    let (code, _, stderr) = cross_check(&path, &[]);
    assert_eq!(code, 2, "{stderr}");
    assert!(stderr.contains("only fragment shaders"), "{stderr}");
}
