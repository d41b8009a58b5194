//! `glint cost`: the table, the annotated source and the JSON of the corpus'
//! divergence cases as snapshots; the three paths ordered; and the HTML
//! report checked in headless Chromium against the JSON.

mod common;

use std::process::Command;

const SHADERS: &[&str] = &[
    "corpus/divergence/ifelse_data.frag",
    "corpus/divergence/ifelse_uniform.frag",
    "corpus/divergence/nested.frag",
    "corpus/divergence/sample_in_branch.frag",
    "corpus/divergence/reduce_divergent_barrier.comp",
    "corpus/compute/reduce.comp",
    "corpus/fractal/fractal.frag",
    "corpus/phong-core/phong.frag",
    "corpus/silhouette/silhouette.geom",
];

fn glint(args: &[&str]) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_glint"))
        .args(args)
        .current_dir(common::root())
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

fn json(args: &[&str]) -> serde_json::Value {
    let mut all = vec!["cost", "--no-config", "--format", "json"];
    all.extend_from_slice(args);
    serde_json::from_str(&glint(&all)).unwrap()
}

#[test]
fn table_and_annotation_snapshots() {
    let mut args = vec!["cost", "--no-config", "--functions"];
    args.extend_from_slice(SHADERS);
    insta::assert_snapshot!("table", glint(&args));
    insta::assert_snapshot!(
        "annotated_fractal",
        glint(&[
            "cost",
            "--no-config",
            "--annotate",
            "corpus/fractal/fractal.frag"
        ])
    );
    let mut vec4 = vec!["cost", "--no-config", "--profile", "vec4"];
    vec4.extend_from_slice(SHADERS);
    insta::assert_snapshot!("table_vec4", glint(&vec4));
}

#[test]
fn json_paths_are_ordered_and_divergence_costs_both_sides() {
    let value = json(SHADERS);
    insta::assert_json_snapshot!("json", value);
    for file in value["files"].as_array().unwrap() {
        let main = &file["main"]["cost"];
        let (best, worst, divergent) = (
            main["best"]["total"].as_f64().unwrap(),
            main["worst"]["total"].as_f64().unwrap(),
            main["divergent"]["total"].as_f64().unwrap(),
        );
        assert!(best <= worst && worst <= divergent, "{}", file["path"]);
        for branch in file["branches"].as_array().unwrap() {
            let (u, d, e) = (
                branch["if_uniform"].as_f64().unwrap(),
                branch["if_divergent"].as_f64().unwrap(),
                branch["extra"].as_f64().unwrap(),
            );
            assert!((d - u - e).abs() < 0.11, "{branch}");
            if branch["uniformity"] == "uniform" {
                assert!(branch["cause"].as_array().unwrap().is_empty());
            }
        }
    }
    // The data-dependent if/else costs its two sides; the uniform one, one.
    let data = &value["files"][0]["branches"][0];
    let uniform = &value["files"][1]["branches"][0];
    assert_eq!(data["uniformity"], "divergent");
    assert_eq!(uniform["uniformity"], "uniform");
    assert!(data["extra"].as_f64().unwrap() > 0.0);
    let d = &value["files"][0]["main"]["cost"]["divergent"]["total"];
    let u = &value["files"][1]["main"]["cost"]["divergent"]["total"];
    assert!(d.as_f64() > u.as_f64(), "{d} vs {u}");
    // The fractal's 400-trip loop is multiplied; --static counts it once.
    let fractal = json(&["corpus/fractal/fractal.frag"]);
    let once = json(&["--static", "corpus/fractal/fractal.frag"]);
    let worst = |v: &serde_json::Value| {
        v["files"][0]["main"]["cost"]["worst"]["total"]
            .as_f64()
            .unwrap()
    };
    assert!(
        worst(&fractal) > 100.0 * worst(&once) / 2.0,
        "{} vs {}",
        worst(&fractal),
        worst(&once)
    );
}

#[test]
fn html_report_shows_the_json_numbers_in_a_browser() {
    let dir = std::env::temp_dir().join(format!("glint-cost-html-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let page = dir.join("report.html");
    let mut args = vec!["cost", "--no-config", "--html", page.to_str().unwrap()];
    args.extend_from_slice(SHADERS);
    glint(&args);
    let html = std::fs::read_to_string(&page).unwrap();
    assert!(html.starts_with("<!DOCTYPE html>") && !html.contains("<script src"));
    let Some(browser) = common::chromium() else {
        return;
    };
    let dom = Command::new(&browser)
        .args(["--headless", "--no-sandbox", "--disable-gpu", "--dump-dom"])
        .arg(format!("file://{}", page.display()))
        .output()
        .unwrap();
    let dom = String::from_utf8_lossy(&dom.stdout).into_owned();
    let value = json(SHADERS);
    for (n, file) in value["files"].as_array().unwrap().iter().enumerate() {
        let start = dom
            .find(&format!("id=\"shader-{n}\""))
            .unwrap_or_else(|| panic!("shader {n} is not on the page"));
        let section = &dom[start..];
        let shown = |class: &str| -> f64 {
            let at = section.find(&format!("class=\"{class}\">")).unwrap() + class.len() + 9;
            section[at..section[at..].find('<').unwrap() + at]
                .parse()
                .unwrap()
        };
        let main = &file["main"]["cost"];
        for path in ["best", "worst", "divergent"] {
            let expected = main[path]["total"].as_f64().unwrap();
            assert!(
                (shown(path) - expected).abs() < 0.051,
                "{path}: {} vs {expected}",
                shown(path)
            );
        }
    }
    // Keep a screenshot beside the test output.
    let shot = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("cost-report.png");
    let status = Command::new(&browser)
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--window-size=1200,1600",
        ])
        .arg(format!("--screenshot={}", shot.display()))
        .arg(format!("file://{}", page.display()))
        .output()
        .unwrap();
    assert!(
        status.status.success(),
        "{}",
        String::from_utf8_lossy(&status.stderr)
    );
    assert!(shot.is_file());
}
