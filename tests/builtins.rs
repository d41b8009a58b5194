//! The builtin tables against the specification text: every function prototype
//! the GLSL 1.20, 3.30 and 4.00 specs list in chapter 8 has a row available at
//! that version with that many parameters, and every table row cites its source.

mod common;

use glint::sema::builtins::builtins;

const RETURN_TYPES: &[&str] = &[
    "genType", "genIType", "genUType", "genBType", "genDType", "float", "int", "uint", "bool",
    "double", "void", "vec2", "vec3", "vec4", "ivec2", "ivec3", "ivec4", "uvec2", "uvec3", "uvec4",
    "bvec2", "bvec3", "bvec4", "dvec2", "dvec3", "dvec4", "mat2", "mat3", "mat4", "mat2x2",
    "mat2x3", "mat2x4", "mat3x2", "mat3x3", "mat3x4", "mat4x2", "mat4x3", "mat4x4", "dmat2",
    "dmat3", "dmat4", "mat", "dmat", "gvec4", "bvec", "ivec", "uvec", "vec", "dvec",
];

/// (name, arity) of each prototype line in chapter 8 of a `nolayout` spec text.
fn prototypes(text: &str) -> Vec<(String, usize)> {
    let lines: Vec<&str> = text.lines().collect();
    let start = lines
        .iter()
        .position(|l| l.trim() == "8 Built-in Functions")
        .expect("chapter 8");
    let end = lines[start..]
        .iter()
        .position(|l| l.starts_with("9 ") && l.contains("Grammar"))
        .map_or(lines.len(), |p| start + p);
    let mut found = Vec::new();
    for line in &lines[start..end] {
        let line = line.trim();
        let mut words = line.splitn(2, char::is_whitespace);
        let (Some(ty), Some(rest)) = (words.next(), words.next()) else {
            continue;
        };
        if !RETURN_TYPES.contains(&ty) {
            continue;
        }
        let rest = rest.trim_start();
        let name: String = rest
            .chars()
            .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
            .collect();
        let after = rest[name.len()..].trim_start();
        if name.is_empty() || !after.starts_with('(') {
            continue;
        }
        let Some(close) = after.find(')') else {
            continue;
        };
        let params = after[1..close].trim();
        let (required, optional) = match params.find('[') {
            Some(bracket) => (&params[..bracket], params[bracket..].matches(',').count()),
            None => (params, 0),
        };
        let required = required.trim().trim_end_matches(',');
        let arity = if required.is_empty() || required == "void" {
            0
        } else {
            required.split(',').count()
        };
        found.push((name.clone(), arity));
        if optional > 0 {
            found.push((name, arity + optional));
        }
    }
    found.sort();
    found.dedup();
    found
}

fn covered(name: &str, arity: usize, version: u16) -> bool {
    builtins().functions.iter().any(|row| {
        row.name == name
            && row.params.len() == arity
            && row.presence.desktop.is_some_and(|from| from <= version)
            && row
                .presence
                .desktop_until
                .is_none_or(|until| version < until)
    })
}

#[test]
fn every_spec_prototype_is_in_the_table() {
    let Some(shared) = common::shared() else {
        return;
    };
    let mut missing = Vec::new();
    let mut checked = 0;
    for (version, file) in [(120, "glsl-1.20"), (330, "glsl-3.30"), (400, "glsl-4.00")] {
        let path = shared.join(format!("specs/nolayout/{file}.nolayout.txt"));
        let text = std::fs::read_to_string(&path).unwrap();
        let found = prototypes(&text);
        assert!(
            found.len() > 50,
            "{file}: only {} prototypes found; the scan is broken",
            found.len()
        );
        // Names from the specs' example code and pseudocode, not builtins.
        const EXAMPLES: &[&str] = &["foo", "main", "ComputeAccessedLod"];
        for (name, arity) in found
            .into_iter()
            .filter(|(n, _)| !EXAMPLES.contains(&n.as_str()))
        {
            checked += 1;
            if !covered(&name, arity, version) {
                missing.push(format!("{version} {name}/{arity}"));
            }
        }
    }
    eprintln!("checked {checked} spec prototypes");
    assert!(
        missing.is_empty(),
        "prototypes missing from rules/builtins/functions.toml:\n{}",
        missing.join("\n")
    );
}

#[test]
fn every_row_cites_its_source() {
    let tables = builtins();
    for row in &tables.functions {
        assert!(
            !row.presence.spec.is_empty(),
            "function {} has no citation",
            row.name
        );
    }
    for row in &tables.variables {
        assert!(
            !row.presence.spec.is_empty(),
            "variable {} has no citation",
            row.name
        );
    }
    for row in &tables.types {
        assert!(
            !row.presence.spec.is_empty(),
            "type {} has no citation",
            row.name
        );
    }
    for row in &tables.migrations {
        assert!(
            !row.spec.is_empty(),
            "migration {} has no citation",
            row.name
        );
    }
    for row in &tables.deprecations {
        assert!(
            !row.spec.is_empty(),
            "deprecation {:?} has no citation",
            row.names
        );
    }
    for row in &tables.layouts {
        assert!(
            !row.presence.spec.is_empty(),
            "layout {} has no citation",
            row.name
        );
    }
    for row in &tables.features {
        assert!(
            !row.presence.spec.is_empty(),
            "feature {} has no citation",
            row.name
        );
    }
    assert!(
        tables.functions.len() > 500 && tables.variables.len() > 200 && tables.types.len() > 100
    );
}

#[test]
fn known_facts() {
    use glint::sema::builtins::{Lookup, Missing, Target};
    use glint::sema::version::{Profile, ShaderVersion, VersionSource};
    use glint::syntax::Stage;
    let none = std::collections::HashSet::new();
    let at = |number, profile, stage| Target {
        version: ShaderVersion {
            number,
            profile,
            source: VersionSource::Directive,
        },
        stage: Some(stage),
        extensions: &none,
        arb_compatibility: false,
    };
    let tables = builtins();
    // gl_FragColor: deprecated but present through 4.10; compatibility only from 4.20 (GLSL 4.20 §7.1).
    assert_eq!(
        tables.variable("gl_FragColor", &at(150, Profile::Core, Stage::Fragment)),
        Lookup::Available
    );
    assert!(matches!(
        tables.variable("gl_FragColor", &at(420, Profile::Core, Stage::Fragment)),
        Lookup::Unavailable(_)
    ));
    assert_eq!(
        tables.variable(
            "gl_FragColor",
            &at(420, Profile::Compatibility, Stage::Fragment)
        ),
        Lookup::Available
    );
    // gl_ModelViewMatrix: removed by 1.40 (GLSL 1.40 §7.5), compatibility profile from 1.50.
    assert_eq!(
        tables.variable(
            "gl_ModelViewMatrix",
            &at(120, Profile::Compatibility, Stage::Vertex)
        ),
        Lookup::Available
    );
    assert!(matches!(
        tables.variable("gl_ModelViewMatrix", &at(140, Profile::Compatibility, Stage::Vertex)),
        Lookup::Unavailable(ref r) if r.contains(&Missing::NotInCore { since: 140 })
    ));
    // Derivatives are fragment-only (GLSL 4.60 §8.14).
    assert!(matches!(
        tables.function("dFdx", &at(330, Profile::Core, Stage::Vertex)),
        Lookup::Unavailable(_)
    ));
    assert_eq!(
        tables.function("dFdx", &at(330, Profile::Core, Stage::Fragment)),
        Lookup::Available
    );
    // inverse arrives in 1.40, transpose in 1.20 (GLSL 1.40 §8.5, 1.20 §8.5).
    assert!(matches!(
        tables.function("inverse", &at(130, Profile::Compatibility, Stage::Vertex)),
        Lookup::Unavailable(_)
    ));
    assert_eq!(
        tables.function("transpose", &at(120, Profile::Compatibility, Stage::Vertex)),
        Lookup::Available
    );
    // texture2D is gone from ES 3.00 (ESSL 3.00 §8.8).
    assert!(matches!(
        tables.function("texture2D", &at(300, Profile::Es, Stage::Fragment)),
        Lookup::Unavailable(_)
    ));
}

/// `functions.toml` and `spec_prototypes.txt` are generated from the spec texts;
/// the generator's `--check` mode fails when either is stale.
#[test]
fn generated_function_table_is_current() {
    let Some(shared) = common::shared() else {
        return;
    };
    let generator = common::root().join("rules/builtins/gen_functions.py");
    let output = match std::process::Command::new("python3")
        .arg(&generator)
        .arg("--check")
        .arg("--specs")
        .arg(shared.join("specs"))
        .output()
    {
        Ok(output) => output,
        Err(_) if std::env::var("CI").is_ok_and(|v| v == "true") => {
            panic!("CI=true but python3 is missing")
        }
        Err(_) => {
            eprintln!("python3 not found: the generated-table check did not run");
            return;
        }
    };
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
}

/// Every prototype the generator's own scan found in the 1.20, 3.30 and 4.00 texts
/// (`spec_prototypes.txt`, `version name arity`) has a row available at that version.
#[test]
fn generator_scan_is_covered_by_the_table() {
    let text =
        std::fs::read_to_string(common::root().join("rules/builtins/spec_prototypes.txt")).unwrap();
    let mut missing = Vec::new();
    for line in text.lines() {
        let fields: Vec<&str> = line.split_whitespace().collect();
        let (version, name, arity) = (
            fields[0].parse().unwrap(),
            fields[1],
            fields[2].parse().unwrap(),
        );
        if !covered(name, arity, version) {
            missing.push(line.to_owned());
        }
    }
    assert!(text.lines().count() > 300);
    assert!(
        missing.is_empty(),
        "scanned prototypes missing from the table:\n{}",
        missing.join("\n")
    );
}
