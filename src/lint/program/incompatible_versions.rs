use crate::declare_rule;
use crate::lint::diagnostic::Diagnostic;
use crate::lint::program::ProgramContext;
use crate::sema::tables::tables;

declare_rule! {
    /// ## What it does
    /// Reports shaders of one program whose `#version`s may not be linked
    /// together: ES with desktop shaders, ES shaders of different versions,
    /// 1.30 with any other version, and 1.10/1.20 with 1.40 or later. The
    /// groups come from `link_group` in `rules/versions.toml`.
    ///
    /// ## Why is this bad?
    /// The specification makes linking across these groups a link error;
    /// drivers that accept it do so as an extension of their own.
    ///
    /// ## Example
    /// ```glsl
    /// // file: example.vert
    /// #version 120
    /// varying vec3 c;
    /// void main() { c = vec3(1.0); gl_Position = vec4(0.0); }
    /// // file: example.frag
    /// #version 330 core
    /// in vec3 c;
    /// out vec4 color;
    /// void main() { color = vec4(c, 1.0); }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// // file: example.vert
    /// #version 330 core
    /// out vec3 c;
    /// void main() { c = vec3(1.0); gl_Position = vec4(0.0); }
    /// // file: example.frag
    /// #version 330 core
    /// in vec3 c;
    /// out vec4 color;
    /// void main() { color = vec4(c, 1.0); }
    /// ```
    ///
    /// ## References
    /// GLSL 1.20 §3.3, GLSL 1.30 §3.3 ("must be the same version"), GLSL 1.50
    /// to 4.20 §3.3 (earlier versions "cannot be linked with" them), GLSL 4.60
    /// §3.3 ("es profile shaders cannot be linked with non-es profile shaders
    /// or with es profile shaders of a different version").
    pub static INCOMPATIBLE_VERSIONS = {
        code: "GL0708",
        name: "incompatible-versions",
        category: Link,
        fix: None,
        program_check: check,
    }
}

fn check(context: &ProgramContext<'_>, out: &mut Vec<Diagnostic>) {
    let row = |s: &crate::lint::program::ProgramShader| {
        tables().version(s.version.number, s.version.is_es())
    };
    let Some(first) = context.shaders.first() else {
        return;
    };
    let Some(first_row) = row(first) else {
        return;
    };
    for shader in &context.shaders[1..] {
        let Some(other) = row(shader) else {
            continue;
        };
        if other.link_group == first_row.link_group {
            continue;
        }
        out.push(
            Diagnostic::new(
                &INCOMPATIBLE_VERSIONS,
                shader.start(),
                format!(
                    "`{}` is GLSL {}, which cannot be linked with the GLSL {} of `{}`",
                    shader.shown,
                    shader.version.spelled(),
                    first.version.spelled(),
                    first.shown
                ),
            )
            .note(format!("{}: {}", other.spec, other.link_spec))
            .help("give every shader of the program a version of one link group"),
        );
        return;
    }
}
