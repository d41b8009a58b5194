//! The SARIF output validates against the SARIF 2.1.0 JSON schema (the copy that
//! the serde-sarif crate ships), and deserializes into serde-sarif's types.

mod common;

use std::path::PathBuf;
use std::process::Command;

fn host_triple() -> String {
    let output = Command::new("rustc")
        .arg("-vV")
        .output()
        .expect("rustc -vV");
    String::from_utf8_lossy(&output.stdout)
        .lines()
        .find_map(|l| l.strip_prefix("host: "))
        .expect("rustc names its host")
        .to_owned()
}

fn schema_path() -> PathBuf {
    let output = Command::new(env!("CARGO"))
        .args([
            "metadata",
            "--format-version",
            "1",
            "--offline",
            "--filter-platform",
            &host_triple(),
        ])
        .current_dir(common::root())
        .output()
        .expect("cargo metadata");
    let metadata: serde_json::Value =
        serde_json::from_slice(&output.stdout).expect("metadata JSON");
    let package = metadata["packages"]
        .as_array()
        .unwrap()
        .iter()
        .find(|p| p["name"] == "serde-sarif")
        .expect("serde-sarif is a dev-dependency");
    PathBuf::from(package["manifest_path"].as_str().unwrap())
        .parent()
        .unwrap()
        .join("src/schema.json")
}

#[test]
fn sarif_output_matches_the_schema() {
    let output = Command::new(env!("CARGO_BIN_EXE_glint"))
        .args([
            "check",
            "--no-config",
            "--format",
            "sarif",
            "tests/fixtures",
            "corpus/invalid",
        ])
        .current_dir(common::root())
        .output()
        .unwrap();
    let document: serde_json::Value =
        serde_json::from_slice(&output.stdout).expect("SARIF is JSON");
    let schema: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(schema_path()).unwrap()).unwrap();
    let validator = jsonschema::validator_for(&schema).expect("the schema compiles");
    let errors: Vec<String> = validator
        .iter_errors(&document)
        .map(|e| format!("{} at {}", e, e.instance_path))
        .collect();
    assert!(
        errors.is_empty(),
        "SARIF schema violations:\n{}",
        errors.join("\n")
    );
    // The check can fail: a document with a wrong version or level is rejected.
    let mut broken = document.clone();
    broken["version"] = "2.0.0".into();
    broken["runs"][0]["results"][0]["level"] = "fatal".into();
    assert!(!validator.is_valid(&broken));
    let typed: serde_sarif::sarif::Sarif =
        serde_json::from_value(document.clone()).expect("serde-sarif reads it");
    assert_eq!(typed.runs.len(), 1);
    let results = document["runs"][0]["results"].as_array().unwrap();
    assert!(results.len() > 10, "expected findings in the fixtures");
    for result in results {
        let index = result["ruleIndex"].as_u64().unwrap() as usize;
        assert_eq!(
            document["runs"][0]["tool"]["driver"]["rules"][index]["id"],
            result["ruleId"]
        );
    }
}
