//! `glint migrate` on `corpus/migrate/`: every program migrates, the output
//! and the host report are snapshots, glint accepts the result at 4.00 and
//! links it clean, glslangValidator (`-l`) and the GL driver (Mesa, through the
//! GL oracle) compile and link it (where installed; CI installs both), and
//! migrating the result again changes nothing. A program folder's
//! `migrate.toml` holds the options a user would pass (the geometry
//! parameters the application set, `profile`, `clamp_colors`, `flat`).

mod common;

use std::process::Command;

use glint::lint::{Input, Settings};
use glint::migrate::{migrate_program, programs, render_host, Options};
use glint::oracle::gl::{self, GlJob};
use glint::oracle::{OracleOptions, OracleShader, OracleVerdict};
use glint::sema::version::{Profile, ShaderVersion, VersionSource};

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

/// The options of a corpus program, from its `migrate.toml`.
fn options_from_sidecar(dir: &std::path::Path) -> Options {
    let mut options = Options::default();
    let Ok(text) = std::fs::read_to_string(dir.join("migrate.toml")) else {
        return options;
    };
    let table: toml::Table = text.parse().expect("migrate.toml parses");
    let word = |key: &str| table.get(key).and_then(|v| v.as_str()).map(str::to_owned);
    options.geometry_input = word("geometry_input");
    options.geometry_output = word("geometry_output");
    options.max_vertices = table
        .get("max_vertices")
        .and_then(|v| v.as_integer())
        .map(|n| n as u32);
    if word("profile").as_deref() == Some("compatibility") {
        options.profile = Profile::Compatibility;
    }
    options.clamp_colors = table
        .get("clamp_colors")
        .and_then(|v| v.as_bool())
        .unwrap_or(false);
    options.flat = table
        .get("flat")
        .and_then(|v| v.as_array())
        .map(|a| {
            a.iter()
                .filter_map(|v| v.as_str().map(str::to_owned))
                .collect()
        })
        .unwrap_or_default();
    options
}

/// The GL driver's verdict on linking `files` (written migrated shaders).
fn driver_links(files: &[std::path::PathBuf], profile: Profile) -> (OracleVerdict, String) {
    let shaders = files
        .iter()
        .map(|path| OracleShader {
            path: path.clone(),
            text: None,
            stage: glint::syntax::Stage::from_path(path),
            version: ShaderVersion {
                number: 400,
                profile,
                source: VersionSource::Directive,
            },
            has_version_directive: true,
            defines: Vec::new(),
            include_roots: Vec::new(),
            vulkan: false,
        })
        .collect();
    let options = OracleOptions {
        glint_exe: Some(env!("CARGO_BIN_EXE_glint").into()),
        ..OracleOptions::default()
    };
    let (_, reports) = gl::check(
        &[GlJob {
            shaders,
            link: true,
        }],
        &options,
    );
    let report = reports.into_iter().next().expect("one report per job");
    let messages: Vec<String> = report.messages.iter().map(|m| m.text.clone()).collect();
    (report.verdict, messages.join("\n"))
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
    assert!(
        dirs.len() >= 20,
        "the migration corpus has {} programs",
        dirs.len()
    );
    let settings = Settings::default();
    let with_glslang = common::glslang_available();
    let with_gl = common::gl_available();
    let mut summary = Vec::new();
    for dir in dirs {
        let name = dir.file_name().unwrap().to_string_lossy().into_owned();
        let options = options_from_sidecar(&dir);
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
            let log = String::from_utf8_lossy(&out.stdout);
            // FIXME(glslang 12): at `#version 400 compatibility` glslang's own
            // gl_PerVertex declarations clash when a vertex shader writes
            // `gl_FrontColor` ("Anonymous member name used for global
            // variable ... TexCoord"); Mesa links these programs. Each shader
            // must still compile alone, and the driver must link them.
            let glslang_compat_bug = options.profile == Profile::Compatibility
                && log.contains("Anonymous member name used for global variable");
            if glslang_compat_bug {
                let alone = Command::new("glslangValidator")
                    .args(&written)
                    .output()
                    .unwrap();
                assert_eq!(
                    alone.status.code(),
                    Some(0),
                    "glslang rejects a migrated shader of {name}:\n{}",
                    String::from_utf8_lossy(&alone.stdout)
                );
            } else {
                assert_eq!(
                    out.status.code(),
                    Some(0),
                    "glslang rejects the migrated {name}:\n{log}"
                );
            }
        }
        if with_gl {
            let (verdict, log) = driver_links(&written, options.profile);
            assert_eq!(
                verdict,
                OracleVerdict::Accept,
                "the GL driver does not link the migrated {name}:\n{log}"
            );
        }
        summary.push(name);
    }
    // Every program migrated, and (with the tools) links in glslang and the driver.
    insta::assert_snapshot!(
        "migrate_corpus_summary",
        format!(
            "programs: {}\nmigrated: {}\nlinked (glint, glslang, gl): {}\n{}",
            summary.len(),
            summary.len(),
            summary.len(),
            summary.join("\n")
        )
    );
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

/// The thesis's programs, paired as its chapters pair them: the share of them
/// that migrates, and of those the share that glslang (`-l`) and the GL driver
/// link. The snapshot is the measurement.
#[test]
fn seed_programs_migrate_and_link() {
    let Some(shared) = common::shared() else {
        return;
    };
    let listings = shared.join("seed/listings");
    let pairs: &[(&str, &[&str])] = &[
        (
            "simple",
            &["listing_3_04_simple.vert", "listing_3_06_simple.frag"],
        ),
        (
            "passthrough",
            &[
                "listing_3_04_simple.vert",
                "listing_3_11_passthrough.geom",
                "listing_3_06_simple.frag",
            ],
        ),
        (
            "gouraud",
            &[
                "listing_4_06_gouraud.vert",
                "listing_4_05_applylight_ffp_lib.vert",
                "listing_3_06_simple.frag",
            ],
        ),
        (
            "phong",
            &["listing_4_08_phong.vert", "listing_4_09_phong.frag"],
        ),
        (
            "normals",
            &[
                "listing_4_11_normals.vert",
                "listing_4_12_normals.geom",
                "listing_4_10_computenormal_lib.geom",
                "listing_3_06_simple.frag",
            ],
        ),
        (
            "bump",
            &["listing_4_13_bump.vert", "listing_4_16_bump.frag"],
        ),
        (
            "reflection",
            &[
                "listing_4_18_reflection.vert",
                "listing_4_19_reflection.frag",
            ],
        ),
        (
            "silhouette",
            &[
                "listing_4_21_silhouette.vert",
                "listing_4_23_silhouette.geom",
                "listing_4_10_computenormal_lib.geom",
                "listing_4_22_silhouette.frag",
            ],
        ),
        (
            "fractal",
            &["listing_4_25_fractal.vert", "listing_4_24_fractal.frag"],
        ),
    ];
    let settings = Settings::default();
    let with_glslang = common::glslang_available();
    let with_gl = common::gl_available();
    let (mut migrated, mut linked) = (0, 0);
    let mut lines = Vec::new();
    for (name, files) in pairs {
        let program: Vec<Input> = files
            .iter()
            .map(|f| {
                let path = listings.join(f);
                Input {
                    bytes: std::fs::read(&path).unwrap(),
                    directory: listings.clone(),
                    path,
                    stage: None,
                }
            })
            .collect();
        let result = migrate_program(&program, &settings, &options_for(name));
        if let Some(why) = &result.refused {
            lines.push(format!(
                "{name}: not migrated: {}",
                why.replace("../shared/seed/listings/", "")
            ));
            continue;
        }
        migrated += 1;
        let scratch = tempfile::tempdir().unwrap();
        let written: Vec<_> = result
            .files
            .iter()
            .map(|file| {
                let target = scratch.path().join(file.path.file_name().unwrap());
                std::fs::write(&target, file.after.as_ref().unwrap()).unwrap();
                target
            })
            .collect();
        let glslang = !with_glslang
            || Command::new("glslangValidator")
                .arg("-l")
                .args(&written)
                .output()
                .unwrap()
                .status
                .success();
        let driver = !with_gl || driver_links(&written, Profile::Core).0 == OracleVerdict::Accept;
        if glslang && driver {
            linked += 1;
        }
        lines.push(format!(
            "{name}: migrated; glslang {}; gl {}",
            if glslang { "links" } else { "rejects" },
            if driver { "links" } else { "rejects" }
        ));
    }
    insta::assert_snapshot!(format!(
        "programs: {}\nmigrated: {migrated}\nlink in glslang and gl: {linked}\n{}",
        pairs.len(),
        lines.join("\n")
    ));
}

/// Every builtin variable a 1.10/1.20 (or EXT/ARB_geometry_shader4) shader can
/// use and 4.00 core lacks has a row in `rules/migrations.toml`, for each stage
/// it exists in: a migration, or (`as = "none"`) the reason there is none.
#[test]
fn every_removed_builtin_has_a_migration_or_a_reason() {
    use glint::sema::builtins::{builtins, Lookup, Target};
    use glint::syntax::Stage;
    let tables = builtins();
    let no_extensions = std::collections::HashSet::new();
    let mut missing = Vec::new();
    for row in &tables.variables {
        let legacy_geometry = row
            .presence
            .extensions
            .iter()
            .any(|e| e.ends_with("_geometry_shader4"));
        if !(row.presence.desktop.is_some_and(|d| d <= 120) || legacy_geometry) {
            continue;
        }
        for stage in [Stage::Vertex, Stage::Geometry, Stage::Fragment] {
            if !row.presence.stages.iter().any(|s| s == stage.name()) {
                continue;
            }
            let target = Target {
                version: ShaderVersion {
                    number: 400,
                    profile: Profile::Core,
                    source: VersionSource::Directive,
                },
                stage: Some(stage),
                extensions: &no_extensions,
                arb_compatibility: false,
            };
            let removed = tables.variable(&row.name, &target) != Lookup::Available
                || row.presence.removed_in_core.is_some_and(|v| v <= 400);
            let covered = tables
                .migrations
                .iter()
                .any(|m| m.name == row.name && (m.stage == stage.name() || m.stage == "any"));
            let reasoned = tables
                .migrations
                .iter()
                .filter(|m| m.name == row.name && m.becomes == "none")
                .all(|m| !m.reason.is_empty());
            if removed && (!covered || !reasoned) {
                missing.push(format!("{} ({})", row.name, stage.name()));
            }
        }
    }
    missing.sort();
    missing.dedup();
    assert!(
        missing.is_empty(),
        "no migration row: {}",
        missing.join(", ")
    );
}

fn program_of(files: &[(&str, &str)]) -> Vec<Input> {
    files
        .iter()
        .map(|(name, text)| Input {
            path: std::path::PathBuf::from(name),
            bytes: text.as_bytes().to_vec(),
            directory: std::path::PathBuf::from("."),
            stage: None,
        })
        .collect()
}

const PASS_VERTEX: &str =
    "#version 120\nvoid main()\n{\n    gl_TexCoord[0] = gl_MultiTexCoord0;\n    gl_Position = ftransform();\n}\n";

/// A builtin in a macro body that cannot be rewritten as a token sequence
/// (`gl_FragData[n]` becomes one output per index) refuses the program, naming the macro.
#[test]
fn a_macro_body_that_cannot_be_rewritten_is_named() {
    let program = program_of(&[
        ("m.vert", PASS_VERTEX),
        (
            "m.frag",
            "#version 120\n#define TARGET(n) gl_FragData[n]\nvoid main()\n{\n    TARGET(0) = gl_TexCoord[0];\n}\n",
        ),
    ]);
    let result = migrate_program(&program, &Settings::default(), &Options::default());
    let why = result.refused.expect("refused");
    assert!(why.contains("the macro `TARGET`"), "{why}");
    assert!(result.files.iter().all(|f| f.after.is_none()));
}

/// Operands nested in a function-like macro body, and a builtin rewritten inside
/// an object-like macro, are typed as the expansion's own nodes (facts are keyed
/// by node, not by the invocation's span), so both programs migrate; they were
/// refused with a false GL0211 and GL0210 while types were keyed by span.
#[test]
fn nested_operands_in_function_like_macros_are_typed() {
    let program = program_of(&[
        ("t.vert", PASS_VERTEX),
        (
            "t.frag",
            "#version 120\nuniform sampler2D image;\nuniform vec2 direction;\n#define TAP(o, w) (texture2D(image, gl_TexCoord[0].st + direction * (o)) * (w))\nvoid main()\n{\n    gl_FragColor = TAP(1.0, 0.5) + TAP(-1.0, 0.5);\n}\n",
        ),
    ]);
    let result = migrate_program(&program, &Settings::default(), &Options::default());
    assert!(result.refused.is_none(), "{:?}", result.refused);
    // `gl_Color` in an object-like macro of a two-sided program becomes
    // `(gl_FrontFacing ? …FrontColor : …BackColor)`: its condition is a `bool`.
    let program = program_of(&[
        (
            "s.vert",
            "#version 120\nvoid main()\n{\n    gl_FrontColor = gl_Color;\n    gl_BackColor = gl_Color * 0.5;\n    gl_Position = ftransform();\n}\n",
        ),
        (
            "s.frag",
            "#version 120\n#define COLOR gl_Color\nvoid main()\n{\n    gl_FragColor = COLOR;\n}\n",
        ),
    ]);
    let result = migrate_program(&program, &Settings::default(), &Options::default());
    assert!(result.refused.is_none(), "{:?}", result.refused);
}

/// A geometry shader's plain `varying` is an output (EXT_geometry_shader4):
/// without its fragment reader the program would not link, and migrate says so
/// instead of writing it.
#[test]
fn a_program_that_would_not_link_is_not_written() {
    let program = program_of(&[
        ("g.vert", "#version 120\nvoid main()\n{\n    gl_Position = gl_Vertex;\n}\n"),
        (
            "g.geom",
            "#version 120\n#extension GL_EXT_geometry_shader4 : enable\nvarying float along;\nvoid main()\n{\n    for (int i = 0; i < 2; ++i)\n    {\n        along = float(i);\n        gl_Position = gl_PositionIn[i];\n        EmitVertex();\n    }\n}\n",
        ),
        (
            "g.frag",
            "#version 120\nvarying vec2 along;\nvoid main()\n{\n    gl_FragColor = vec4(along, 0.0, 1.0);\n}\n",
        ),
    ]);
    let options = Options {
        geometry_input: Some("lines".into()),
        geometry_output: Some("line_strip".into()),
        ..Options::default()
    };
    let result = migrate_program(&program, &Settings::default(), &options);
    let why = result.refused.expect("refused");
    assert!(why.contains("link"), "{why}");
}

/// `--flat` takes only the colours `glShadeModel` shaded.
#[test]
fn flat_names_only_colours() {
    let program = program_of(&[("f.vert", PASS_VERTEX)]);
    let options = Options {
        flat: vec!["gl_TexCoord".into()],
        ..Options::default()
    };
    let why = migrate_program(&program, &Settings::default(), &options)
        .refused
        .expect("refused");
    assert!(why.starts_with("`--flat gl_TexCoord`"), "{why}");
}

/// The position keeps fixed-function attribute 0 even when the shader reads
/// another attribute first, and the host report says in which space the light
/// position and the matrices are (`rules/spaces.toml`).
#[test]
fn the_position_is_attribute_zero_and_uniforms_say_their_space() {
    let program = program_of(&[
        (
            "lit.vert",
            "#version 120\nvarying float shade;\nvoid main()\n{\n    vec3 n = gl_NormalMatrix * gl_Normal;\n    vec3 l = normalize(gl_LightSource[0].position.xyz);\n    shade = max(dot(n, l), 0.0);\n    gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;\n}\n",
        ),
        (
            "lit.frag",
            "#version 120\nvarying float shade;\nvoid main()\n{\n    gl_FragColor = vec4(shade);\n}\n",
        ),
    ]);
    let result = migrate_program(&program, &Settings::default(), &Options::default());
    assert!(result.refused.is_none(), "{:?}", result.refused);
    let attributes: Vec<(&str, u32)> = result
        .host
        .attributes
        .iter()
        .map(|(name, location, _)| (name.as_str(), *location))
        .collect();
    assert_eq!(attributes, [("glint_Vertex", 0), ("glint_Normal", 1)]);
    let vertex = result.files[0].after.as_deref().unwrap();
    assert!(
        vertex.contains("layout(location = 0) in vec4 glint_Vertex;"),
        "{vertex}"
    );
    let report = glint::migrate::render_host(&result.host);
    assert!(
        report.contains("glint_LightSource: ") && report.contains("`position` in eye space"),
        "{report}"
    );
    assert!(report.contains("glint_NormalMatrix: transpose(inverse(mat3(model-view))); maps object-space normals to eye space"), "{report}");
}
