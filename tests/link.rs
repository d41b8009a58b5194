//! `glint link` on real programs: the seed listings' programs give the verdicts
//! the specification decides, and every program of our corpus links.

mod common;

use glint::link::{link, render};
use glint::lint::{Input, Settings};

fn input(path: std::path::PathBuf) -> Input {
    Input {
        bytes: std::fs::read(&path).unwrap(),
        directory: path.parent().unwrap().to_path_buf(),
        path,
        stage: None,
    }
}

#[test]
fn seed_programs() {
    let Some(shared) = common::shared() else {
        return;
    };
    let listings = shared.join("seed/listings");
    let program =
        |names: &[&str]| -> Vec<Input> { names.iter().map(|n| input(listings.join(n))).collect() };
    let settings = Settings::default();
    let mut text = String::new();
    for (names, expected_errors) in [
        // The 5-parameter ApplyLight of 4_09 is defined nowhere.
        (
            &[
                "listing_4_08_phong.vert",
                "listing_4_07_applylight_uniforms_lib.vert",
                "listing_4_09_phong.frag",
            ][..],
            1,
        ),
        // The skybox reads `position`, which the reflection vertex shader does not write.
        (
            &["listing_4_18_reflection.vert", "listing_4_20_skybox.frag"][..],
            1,
        ),
        // Without the geometry shader, nothing writes gl_Position (required in 1.20).
        (
            &[
                "listing_4_21_silhouette.vert",
                "listing_4_22_silhouette.frag",
            ][..],
            1,
        ),
        // The full silhouette program, with the library that defines ComputeNormal.
        (
            &[
                "listing_4_21_silhouette.vert",
                "listing_4_23_silhouette.geom",
                "listing_4_10_computenormal_lib.geom",
                "listing_4_22_silhouette.frag",
            ][..],
            0,
        ),
    ] {
        let report = link(&program(names), &settings);
        assert_eq!(report.errors(), expected_errors, "{}", render(&report));
        text.push_str(&render(&report).replace("../shared/seed/listings/", ""));
        text.push('\n');
    }
    insta::assert_snapshot!(text);
}

#[test]
fn corpus_programs_link() {
    let root = common::root().join("corpus");
    let settings = Settings::default();
    for name in [
        "phong",
        "phong-core",
        "gouraud",
        "gouraud-core",
        "bump",
        "reflection",
        "normals",
        "silhouette",
        "tessellation",
        "fractal",
    ] {
        let mut files: Vec<_> = std::fs::read_dir(root.join(name))
            .unwrap()
            .flatten()
            .map(|e| e.path())
            .filter(|p| glint::syntax::stage::is_shader_path(p))
            .collect();
        files.sort();
        let report = link(&files.into_iter().map(input).collect::<Vec<_>>(), &settings);
        assert_eq!(report.errors(), 0, "{name}:\n{}", render(&report));
    }
}
