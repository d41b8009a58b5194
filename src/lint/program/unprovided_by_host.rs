use crate::declare_rule;
use crate::lint::diagnostic::Diagnostic;
use crate::lint::program::{is_block_member, ProgramContext};
use crate::sema::qualifiers::Storage;
use crate::syntax::Stage;

declare_rule! {
    /// ## What it does
    /// In a scene whose manifest lists the uniforms (`uniforms = [...]`) or
    /// vertex attributes (`attributes = [...]`) the host provides to a
    /// program, reports a uniform or attribute the program reads that the host
    /// does not provide.
    ///
    /// ## Why is this bad?
    /// A uniform the host never sets keeps its initializer or zero; an
    /// attribute it never binds reads the current generic attribute value.
    /// Either way the shader computes with a constant it did not mean.
    ///
    /// ## Example
    /// ```glsl
    /// // file: example.vert
    /// // host: uniforms = mvp; attributes = position
    /// #version 330 core
    /// uniform mat4 mvp;
    /// uniform float scale;
    /// in vec3 position;
    /// void main() { gl_Position = mvp * vec4(position * scale, 1.0); }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// // file: example.vert
    /// // host: uniforms = mvp, scale; attributes = position
    /// #version 330 core
    /// uniform mat4 mvp;
    /// uniform float scale;
    /// in vec3 position;
    /// void main() { gl_Position = mvp * vec4(position * scale, 1.0); }
    /// ```
    ///
    /// ## References
    /// OpenGL 4.6 core profile §7.6 "Uniform Variables" (uniforms are
    /// initialized to their initializer or zero at link time) and §10.2
    /// "Current Vertex Attribute Values".
    pub static UNPROVIDED_BY_HOST = {
        code: "GL0715",
        name: "unprovided-by-host",
        category: Correctness,
        fix: None,
        program_check: check,
    }
}

fn check(context: &ProgramContext<'_>, out: &mut Vec<Diagnostic>) {
    let Some(host) = context.host else {
        return;
    };
    let mut reported = std::collections::BTreeSet::new();
    for shader in context.shaders {
        for (index, storage) in shader.globals() {
            let symbol = &shader.resolution.symbols[index];
            if symbol.name.starts_with("gl_") || !shader.used.contains(&index) {
                continue;
            }
            let (provided, what) = match storage {
                Storage::Uniform if !is_block_member(&shader.resolution, &symbol.name) => {
                    (host.uniforms.as_ref(), "uniform")
                }
                Storage::In | Storage::Attribute if shader.stage == Stage::Vertex => {
                    (host.attributes.as_ref(), "attribute")
                }
                _ => continue,
            };
            let Some(provided) = provided else {
                continue;
            };
            if provided.contains(&symbol.name) || !reported.insert((what, symbol.name.clone())) {
                continue;
            }
            out.push(
                Diagnostic::new(
                    &UNPROVIDED_BY_HOST,
                    shader.span(symbol.span),
                    format!(
                        "the program reads the {what} `{}`, which the host does not provide",
                        symbol.name
                    ),
                )
                .note(format!(
                    "the scene's {what}s for program `{}`: {}",
                    context.name,
                    crate::lint::program::listing(&provided.iter().cloned().collect::<Vec<_>>())
                ))
                .help(format!(
                    "provide `{}` from the host, or list it in the scene manifest",
                    symbol.name
                )),
            );
        }
    }
}
