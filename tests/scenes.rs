//! Programs from the config, scenes with permutations, and the result cache,
//! through the CLI in a scratch project.

use std::path::{Path, PathBuf};
use std::process::Command;

fn project(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("glint-scene-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(dir.join("shaders/lib")).unwrap();
    dir
}

fn write(dir: &Path, path: &str, text: &str) {
    std::fs::write(dir.join(path), text).unwrap();
}

fn glint(dir: &Path, args: &[&str]) -> (i32, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_glint"))
        .args(args)
        .current_dir(dir)
        .output()
        .unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned() + &String::from_utf8_lossy(&out.stderr),
    )
}

const VERT: &str = "#version 330 core\nin vec3 position;\nout vec3 n;\nvoid main() { n = position; gl_Position = vec4(position, 1.0); }\n";
const FRAG: &str = "#version 330 core\nin vec3 n;\nout vec4 color;\nuniform float gain;\nvoid main() {\n#if LIGHTS > 1\n    color = vec4(n * gain, 1.0);\n#else\n    color = vec4(n, 1.0);\n#endif\n}\n";

#[test]
fn config_programs_are_linked_by_link_and_check() {
    let dir = project("config");
    write(&dir, "shaders/main.vert", VERT);
    write(&dir, "shaders/main.frag", "#version 330 core\nin vec3 normal;\nout vec4 color;\nvoid main() { color = vec4(normal, 1.0); }\n");
    write(
        &dir,
        "glint.toml",
        "[[program]]\nname = \"main\"\nshaders = [\"shaders/*.vert\", \"shaders/*.frag\"]\n",
    );
    let (code, out) = glint(&dir, &["link"]);
    assert_eq!(code, 1, "{out}");
    assert!(out.contains("GL0705/unmatched-input"), "{out}");
    assert!(out.contains("linked `main`"), "{out}");
    // `check` links the config's programs whose shaders it checks.
    let (code, out) = glint(&dir, &["check", "--format", "json", "."]);
    assert_eq!(code, 1, "{out}");
    let json: serde_json::Value = serde_json::from_str(&out).unwrap();
    let program = &json["programs"][0];
    assert_eq!(program["name"], "main");
    assert_eq!(program["links"], false);
    let unmatched = program["diagnostics"]
        .as_array()
        .unwrap()
        .iter()
        .find(|d| d["code"] == "GL0705")
        .expect("the unmatched input is reported");
    assert_eq!(unmatched["file"], "shaders/main.frag");
    assert_eq!(json["summary"]["link_errors"], 1);
    // Checking one file alone does not link the program.
    let (code, out) = glint(&dir, &["check", "shaders/main.vert"]);
    assert_eq!(code, 0, "{out}");
    // A file the program names that does not exist is a tool error.
    write(
        &dir,
        "glint.toml",
        "[[program]]\nname = \"main\"\nshaders = [\"shaders/main.vert\", \"shaders/gone.frag\"]\n",
    );
    let (code, out) = glint(&dir, &["check", "."]);
    assert_eq!(code, 2, "{out}");
    assert!(out.contains("program `main`: cannot read"), "{out}");
    let (code, out) = glint(&dir, &["link"]);
    assert_eq!(code, 2, "{out}");
    // A glob that matches nothing is a tool error.
    write(
        &dir,
        "glint.toml",
        "[[program]]\nname = \"main\"\nshaders = [\"shaders/*.tesc\"]\n",
    );
    let (code, out) = glint(&dir, &["link"]);
    assert_eq!(code, 2, "{out}");
    assert!(out.contains("matches no shader"), "{out}");
}

#[test]
fn scene_checks_each_distinct_permutation_once() {
    let dir = project("scene");
    write(&dir, "shaders/main.vert", VERT);
    write(&dir, "shaders/main.frag", FRAG);
    write(
        &dir,
        "shaders/unused.frag",
        "#version 330 core\nout vec4 color;\nvoid main() { color = vec4(1.0); }\n",
    );
    write(
        &dir,
        "scene.toml",
        "[[program]]\nname = \"main\"\nshaders = [\"shaders/main.vert\", \"shaders/main.frag\"]\npermutations = [{ LIGHTS = \"0\" }, { LIGHTS = \"1\" }, { LIGHTS = \"2\" }, { LIGHTS = \"3\" }]\nuniforms = [\"gain\"]\nattributes = [\"position\"]\n",
    );
    let (code, out) = glint(
        &dir,
        &[
            "check",
            "--no-config",
            "--scene",
            "scene.toml",
            "--no-cache",
        ],
    );
    assert_eq!(code, 0, "{out}");
    assert!(out.contains("4 permutations, 2 distinct"), "{out}");
    assert!(
        out.contains("`./shaders/unused.frag` is used by no program of the scene"),
        "{out}"
    );
    // Where LIGHTS <= 1 the program never reads `gain`.
    assert!(out.contains("main [LIGHTS=0]"), "{out}");
    assert!(out.contains("GL0713/unused-uniform"), "{out}");
    assert!(out.contains("linked 2 programs"), "{out}");
    let (_, out) = glint(
        &dir,
        &[
            "check",
            "--no-config",
            "--scene",
            "scene.toml",
            "--no-cache",
            "--format",
            "json",
        ],
    );
    let json: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(json["scene"]["permutations"], 4);
    assert_eq!(json["scene"]["distinct"], 2);
    assert_eq!(json["scene"]["unused_files"][0], "./shaders/unused.frag");
    assert!(
        !dir.join(".glint-cache").exists(),
        "--no-cache wrote a cache"
    );
    // The host does not provide `gain` in this scene: reported where it is read.
    write(
        &dir,
        "scene.toml",
        "[[program]]\nname = \"main\"\nshaders = [\"shaders/main.vert\", \"shaders/main.frag\"]\ndefines = { LIGHTS = \"2\" }\nuniforms = []\n",
    );
    let (_, out) = glint(
        &dir,
        &[
            "check",
            "--no-config",
            "--scene",
            "scene.toml",
            "--no-cache",
        ],
    );
    assert!(out.contains("GL0715/unprovided-by-host"), "{out}");
    // A broken manifest is a tool error that points into it.
    write(&dir, "scene.toml", "[[program]]\nname = 3\n");
    let (code, out) = glint(&dir, &["check", "--no-config", "--scene", "scene.toml"]);
    assert_eq!(code, 2, "{out}");
}

#[test]
fn cache_never_returns_a_stale_result() {
    let dir = project("cache");
    write(
        &dir,
        "shaders/main.frag",
        "#version 330 core\n#extension GL_GOOGLE_include_directive : require\n#include \"lib/color.glsl\"\nout vec4 color;\nvoid main() { color = base(); }\n",
    );
    write(
        &dir,
        "shaders/lib/color.glsl",
        "vec4 base() { return vec4(1.0); }\n",
    );
    let check = || glint(&dir, &["check", "--no-config", "shaders/main.frag"]);
    let (code, first) = check();
    assert_eq!(code, 0, "{first}");
    assert!(
        dir.join(".glint-cache").is_dir(),
        "the cache is on by default"
    );
    // Unchanged: the same result (from the cache).
    assert_eq!(check(), (0, first.clone()));
    // The included file changes: the result must change with it.
    write(
        &dir,
        "shaders/lib/color.glsl",
        "vec4 base() { return vec3(1.0); }\n",
    );
    let (code, second) = check();
    assert_eq!(code, 1, "stale result after the include changed:\n{second}");
    assert!(second.contains("color.glsl"), "{second}");
    // Back again, and a define on the command line is part of the key too.
    write(
        &dir,
        "shaders/lib/color.glsl",
        "vec4 base() { return vec4(COLOR); }\n",
    );
    assert_eq!(check().0, 1);
    assert_eq!(
        glint(
            &dir,
            &[
                "check",
                "--no-config",
                "-D",
                "COLOR=0.5",
                "shaders/main.frag"
            ]
        )
        .0,
        0
    );
    // A corrupt entry is a miss, not a failure.
    for entry in walk(&dir.join(".glint-cache")) {
        std::fs::write(entry, "not json").unwrap();
    }
    assert_eq!(check().0, 1);
}

fn walk(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            out.extend(walk(&path));
        } else {
            out.push(path);
        }
    }
    out
}
