//! `glint check --watch` on a real folder: the binary is started, files are
//! changed, and its output is read line by line, each wait bounded.

use std::io::{BufRead, BufReader};
use std::process::{Child, Command, Stdio};
use std::sync::mpsc;
use std::time::{Duration, Instant};

/// Long enough for a debug build on a busy machine; a wait ends as soon as
/// its line arrives.
const WAIT: Duration = Duration::from_secs(120);

struct Watching {
    child: Child,
    lines: mpsc::Receiver<String>,
    seen: Vec<String>,
}

impl Watching {
    fn start(dir: &std::path::Path, args: &[&str]) -> Watching {
        let mut child = Command::new(env!("CARGO_BIN_EXE_glint"))
            .args(["check", "--watch", "--no-config", "--color", "never"])
            .args(args)
            .current_dir(dir)
            .stdin(Stdio::null())
            .stdout(Stdio::piped())
            .stderr(Stdio::null())
            .spawn()
            .unwrap();
        let stdout = child.stdout.take().unwrap();
        let (sender, lines) = mpsc::channel();
        std::thread::spawn(move || {
            for line in BufReader::new(stdout).lines().map_while(Result::ok) {
                if sender.send(line).is_err() {
                    break;
                }
            }
        });
        Watching {
            child,
            lines,
            seen: Vec::new(),
        }
    }

    /// The lines up to and including the first that starts with `prefix`.
    fn until(&mut self, prefix: &str) -> Vec<String> {
        let deadline = Instant::now() + WAIT;
        let mut got = Vec::new();
        loop {
            let left = deadline.saturating_duration_since(Instant::now());
            match self.lines.recv_timeout(left) {
                Ok(line) => {
                    self.seen.push(line.clone());
                    let done = line.starts_with(prefix);
                    got.push(line);
                    if done {
                        return got;
                    }
                }
                Err(_) => panic!(
                    "no line starting with `{prefix}` within {WAIT:?}; output so far:\n{}",
                    self.seen.join("\n")
                ),
            }
        }
    }
}

impl Drop for Watching {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

const MAIN: &str = "#version 330 core\n#extension GL_GOOGLE_include_directive : require\n#include \"lib.glsl\"\nout vec4 color;\nvoid main() { color = shade(); }\n";
const OTHER: &str = "#version 330 core\nout vec4 c;\nvoid main() { c = vec4(0.0); }\n";

#[test]
fn a_change_rechecks_what_depends_on_it_and_prints_only_what_changed() {
    let dir = tempfile::tempdir().unwrap();
    let root = dir.path();
    std::fs::write(root.join("main.frag"), MAIN).unwrap();
    std::fs::write(
        root.join("lib.glsl"),
        "vec4 shade() { return vec4(1.0); }\n",
    )
    .unwrap();
    std::fs::write(root.join("other.frag"), OTHER).unwrap();
    let mut watching = Watching::start(root, &["."]);
    let first = watching.until("watching ");
    assert_eq!(
        first,
        [
            "checked 2 shaders: 0 errors, 0 warnings, 0 infos",
            "watching 2 shaders for changes (Ctrl-C to stop)"
        ]
    );

    // The include changes: only its includer is checked again.
    std::fs::write(
        root.join("lib.glsl"),
        "vec4 shade() { return vec3(1.0); }\n",
    )
    .unwrap();
    let round = watching.until("checked ");
    assert_eq!(
        round,
        [
            "re-checked 1 shader: 1 file changed",
            "./main.frag: 1 new, 0 fixed",
            "+ lib.glsl:1:23: error[GL0210]: returns a `vec3` from a function that returns `vec4`",
            "checked 2 shaders: 1 error, 0 warnings, 0 infos",
        ]
    );

    // A new error above the old one: the old one moved, it is not "fixed".
    std::fs::write(
        root.join("lib.glsl"),
        "float broken() { return true; }\nvec4 shade() { return vec3(1.0); }\n",
    )
    .unwrap();
    let round = watching.until("checked ");
    assert_eq!(
        round,
        [
            "re-checked 1 shader: 1 file changed",
            "./main.frag: 2 new, 0 fixed",
            "+ lib.glsl:1:7: warning[GL0305]: `broken` is never called from `main`",
            "+ lib.glsl:1:25: error[GL0210]: returns a `bool` from a function that returns `float`",
            "checked 2 shaders: 2 errors, 1 warning, 0 infos",
        ]
    );

    // A file saved unchanged is a cache hit and prints no diagnostic.
    std::fs::write(root.join("other.frag"), OTHER).unwrap();
    let round = watching.until("checked ");
    assert_eq!(
        round,
        [
            "re-checked 1 shader (1 from the cache): no change",
            "checked 2 shaders: 2 errors, 1 warning, 0 infos",
        ]
    );

    // A fix is reported as fixed; a removed file takes its diagnostics along.
    std::fs::write(
        root.join("lib.glsl"),
        "vec4 shade() { return vec4(1.0); }\n",
    )
    .unwrap();
    let round = watching.until("checked ");
    assert_eq!(round[1], "./main.frag: 0 new, 3 fixed", "{round:#?}");
    assert_eq!(
        round.last().unwrap(),
        "checked 2 shaders: 0 errors, 0 warnings, 0 infos"
    );
    std::fs::write(root.join("bad.vert"), "void main() { x }\n").unwrap();
    let round = watching.until("checked ");
    assert!(round[0].starts_with("re-checked 1 shader"), "{round:#?}");
    assert_eq!(round[1], "./bad.vert: 2 new, 0 fixed", "{round:#?}");
    std::fs::remove_file(root.join("bad.vert")).unwrap();
    let round = watching.until("checked ");
    assert!(
        round.iter().any(|l| l == "./bad.vert: removed (2 fixed)"),
        "{round:#?}"
    );
    assert_eq!(
        round.last().unwrap(),
        "checked 2 shaders: 0 errors, 0 warnings, 0 infos"
    );
}

#[test]
fn watch_refuses_machine_formats() {
    let out = Command::new(env!("CARGO_BIN_EXE_glint"))
        .args(["check", "--watch", "--format", "json", "--no-config", "."])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("`--watch` prints changes as text"));
}

#[test]
fn programs_of_the_config_are_linked_again() {
    let dir = tempfile::tempdir().unwrap();
    let root = dir.path();
    std::fs::write(
        root.join("glint.toml"),
        "[[program]]\nname = \"lit\"\nshaders = [\"lit.vert\", \"lit.frag\"]\n",
    )
    .unwrap();
    std::fs::write(
        root.join("lit.vert"),
        "#version 330 core\nout vec3 normal;\nvoid main() { normal = vec3(0.0); gl_Position = vec4(0.0); }\n",
    )
    .unwrap();
    std::fs::write(
        root.join("lit.frag"),
        "#version 330 core\nin vec3 normal;\nout vec4 c;\nvoid main() { c = vec4(normal, 1.0); }\n",
    )
    .unwrap();
    let mut child = Command::new(env!("CARGO_BIN_EXE_glint"))
        .args(["check", "--watch", "--color", "never", "."])
        .current_dir(root)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let stdout = child.stdout.take().unwrap();
    let (sender, lines) = mpsc::channel();
    std::thread::spawn(move || {
        for line in BufReader::new(stdout).lines().map_while(Result::ok) {
            if sender.send(line).is_err() {
                break;
            }
        }
    });
    let mut watching = Watching {
        child,
        lines,
        seen: Vec::new(),
    };
    let first = watching.until("watching ");
    assert_eq!(
        first[0],
        "checked 2 shaders: 0 errors, 0 warnings, 0 infos; linked 1 program: 0 errors, 0 warnings"
    );
    // The vertex shader stops writing what the fragment shader reads.
    std::fs::write(
        root.join("lit.vert"),
        "#version 330 core\nvoid main() { gl_Position = vec4(0.0); }\n",
    )
    .unwrap();
    let round = watching.until("checked ");
    assert_eq!(
        round[0], "re-checked 1 shader: 1 file changed",
        "{round:#?}"
    );
    assert_eq!(round[1], "program `lit`: 1 new, 0 fixed", "{round:#?}");
    assert_eq!(
        round[2],
        "+ lit.frag:2:9: error[GL0705]: the fragment input `normal` has no matching vertex output"
    );
    assert!(
        round
            .last()
            .unwrap()
            .ends_with("; linked 1 program: 1 error, 0 warnings"),
        "{round:#?}"
    );
}

/// A file named on the command line, saved as editors often do (a new file
/// renamed over the old one), is still watched after the save.
#[test]
fn a_named_file_saved_by_rename_stays_watched() {
    let dir = tempfile::tempdir().unwrap();
    let root = dir.path();
    std::fs::write(root.join("other.frag"), OTHER).unwrap();
    let mut watching = Watching::start(root, &["other.frag"]);
    watching.until("watching ");
    let save = |text: &str| {
        std::fs::write(root.join(".other.frag.swp"), text).unwrap();
        std::fs::rename(root.join(".other.frag.swp"), root.join("other.frag")).unwrap();
    };
    save("#version 330 core\nout vec4 c;\nvoid main() { c = vec4(0.0) }\n");
    let round = watching.until("checked ");
    assert_eq!(round[1], "other.frag: 1 new, 0 fixed", "{round:#?}");
    save(OTHER);
    let round = watching.until("checked ");
    assert_eq!(round[1], "other.frag: 0 new, 1 fixed", "{round:#?}");
}
