//! `glint migrate` on `corpus/migrate/`: every program migrates, the output
//! and the host report are snapshots, glint accepts the result at 4.00 core,
//! glslangValidator compiles and links it (where installed; CI installs it),
//! and migrating the result again changes nothing.

mod common;

use std::process::Command;

use glint::lint::{Input, Settings};
use glint::migrate::{migrate_program, programs, render_host, Options};

fn inputs(dir: &std::path::Path) -> Vec<Input> {
    let mut files: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .flatten()
        .map(|e| e.path())
        .filter(|p| glint::syntax::stage::is_shader_path(p))
        .collect();
    files.sort();
    files
        .into_iter()
        .map(|path| Input {
            bytes: std::fs::read(&path).unwrap(),
            directory: path.parent().unwrap().to_path_buf(),
            path,
            stage: None,
        })
        .collect()
}

/// The geometry parameters the application used to set (glProgramParameteriEXT):
/// what a user passes with `--geometry-output` / `--geometry-input`.
fn options_for(name: &str) -> Options {
    let mut options = Options::default();
    if name.contains("passthrough") || name.contains("normals") {
        options.geometry_output = Some("triangle_strip".into());
    }
    if name.contains("silhouette") {
        options.geometry_output = Some("line_strip".into());
    }
    if name.contains("passthrough") {
        options.geometry_input = Some("triangles".into());
    }
    options
}

#[test]
fn corpus_programs_migrate_to_400_core() {
    let root = common::root().join("corpus/migrate");
    let mut dirs: Vec<_> = std::fs::read_dir(&root)
        .unwrap()
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.is_dir())
        .collect();
    dirs.sort();
    assert!(dirs.len() >= 8);
    let settings = Settings::default();
    let with_glslang = common::glslang_available();
    for dir in dirs {
        let name = dir.file_name().unwrap().to_string_lossy().into_owned();
        let options = options_for(&name);
        let program = inputs(&dir);
        let result = migrate_program(&program, &settings, &options);
        assert!(result.refused.is_none(), "{name}: {:?}", result.refused);
        let mut snapshot = String::new();
        let scratch = tempfile::tempdir().unwrap();
        let mut written = Vec::new();
        for file in &result.files {
            let after = file.after.as_ref().unwrap();
            let file_name = file
                .path
                .file_name()
                .unwrap()
                .to_string_lossy()
                .into_owned();
            snapshot.push_str(&format!("=== {file_name}\n{after}\n"));
            let target = scratch.path().join(&file_name);
            std::fs::write(&target, after).unwrap();
            written.push(target);
        }
        snapshot.push_str("=== host report\n");
        snapshot.push_str(&render_host(&result.host));
        insta::assert_snapshot!(format!("migrate_{name}"), snapshot);

        // Migrating the result again changes nothing.
        let again = migrate_program(&inputs(scratch.path()), &settings, &options);
        assert!(
            again.refused.is_none(),
            "{name} (second run): {:?}",
            again.refused
        );
        for file in &again.files {
            assert_eq!(
                file.after.as_ref(),
                Some(&file.before),
                "{name}: a second run changed {}",
                file.path.display()
            );
        }

        if with_glslang {
            let out = Command::new("glslangValidator")
                .arg("-l")
                .args(&written)
                .output()
                .unwrap();
            assert_eq!(
                out.status.code(),
                Some(0),
                "glslang rejects the migrated {name}:\n{}",
                String::from_utf8_lossy(&out.stdout)
            );
        }
    }
}

#[test]
fn seed_listings_migrate_or_say_why() {
    let Some(shared) = common::shared() else {
        return;
    };
    let listings = shared.join("seed/listings");
    let settings = Settings::default();
    let mut lines = Vec::new();
    let with_glslang = common::glslang_available();
    let scratch = tempfile::tempdir().unwrap();
    for program in programs(inputs(&listings)) {
        let names: Vec<String> = program
            .iter()
            .map(|i| i.path.file_name().unwrap().to_string_lossy().into_owned())
            .collect();
        let result = migrate_program(&program, &settings, &options_for(&names.join(" ")));
        let verdict = match &result.refused {
            None => "migrated".to_owned(),
            Some(why) => format!(
                "not migrated: {}",
                why.replace("../shared/seed/listings/", "")
            ),
        };
        // A migrated listing with a `main` compiles with glslang at the target.
        for file in result.files.iter().filter(|_| with_glslang) {
            let Some(after) = file.after.as_ref().filter(|a| a.contains("void main")) else {
                continue;
            };
            let target = scratch.path().join(file.path.file_name().unwrap());
            std::fs::write(&target, after).unwrap();
            let out = Command::new("glslangValidator")
                .arg(&target)
                .output()
                .unwrap();
            assert_eq!(
                out.status.code(),
                Some(0),
                "glslang rejects the migrated {}:\n{}",
                target.display(),
                String::from_utf8_lossy(&out.stdout)
            );
        }
        lines.push(format!("{}: {verdict}", names.join(" + ")));
    }
    insta::assert_snapshot!(lines.join("\n"));
}
