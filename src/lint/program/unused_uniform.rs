use crate::declare_rule;
use crate::lint::diagnostic::Diagnostic;
use crate::lint::program::ProgramContext;
use crate::sema::qualifiers::Storage;
use crate::sema::resolve::SymbolKind;
use crate::sema::types::Ty;

declare_rule! {
    /// ## What it does
    /// Reports a uniform that a shader of the program declares but that no
    /// shader of the program reads. Members of uniform blocks are not judged:
    /// a block's layout is shared with the host whatever the shader reads.
    ///
    /// ## Why is this bad?
    /// The host keeps setting a value nobody reads, and `glGetUniformLocation`
    /// returns -1 for it (the linker drops inactive uniforms), which hides the
    /// real bug when a read was meant.
    ///
    /// ## Example
    /// ```glsl
    /// // file: example.vert
    /// #version 330 core
    /// uniform mat4 mvp;
    /// uniform float time;
    /// void main() { gl_Position = mvp * vec4(0.0, 0.0, 0.0, 1.0); }
    /// // file: example.frag
    /// #version 330 core
    /// out vec4 color;
    /// void main() { color = vec4(1.0); }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// // file: example.vert
    /// #version 330 core
    /// uniform mat4 mvp;
    /// void main() { gl_Position = mvp * vec4(0.0, 0.0, 0.0, 1.0); }
    /// // file: example.frag
    /// #version 330 core
    /// out vec4 color;
    /// void main() { color = vec4(1.0); }
    /// ```
    ///
    /// ## References
    /// OpenGL 4.6 core profile §7.6 "Uniform Variables" (a uniform is active
    /// only if the linker determines it may be accessed).
    pub static UNUSED_UNIFORM = {
        code: "GL0713",
        name: "unused-uniform",
        category: Perf,
        fix: None,
        program_check: check,
    }
}

fn check(context: &ProgramContext<'_>, out: &mut Vec<Diagnostic>) {
    // The uniform names some shader reads, collected once.
    let read: std::collections::HashSet<&str> = context
        .shaders
        .iter()
        .flat_map(|s| {
            s.globals()
                .into_iter()
                .filter(move |(i, storage)| *storage == Storage::Uniform && s.used.contains(i))
                .map(move |(i, _)| s.resolution.symbols[i].name.as_str())
        })
        .collect();
    let mut reported = std::collections::BTreeSet::new();
    for shader in context.shaders {
        let blocks: std::collections::HashSet<&str> = shader
            .resolution
            .symbols
            .iter()
            .filter(|s| s.kind == SymbolKind::Block)
            .map(|s| s.name.as_str())
            .collect();
        let members: std::collections::HashSet<&str> = blocks
            .iter()
            .filter_map(|b| shader.resolution.members.get(*b))
            .flatten()
            .map(|(m, _)| m.as_str())
            .collect();
        for (index, storage) in shader.globals() {
            let symbol = &shader.resolution.symbols[index];
            if storage != Storage::Uniform
                || symbol.kind != SymbolKind::Variable
                || symbol.name.starts_with("gl_")
                || members.contains(symbol.name.as_str())
                || matches!(&symbol.ty, Ty::Named(n) if blocks.contains(n.as_str()))
                || read.contains(symbol.name.as_str())
                || !reported.insert(symbol.name.clone())
            {
                continue;
            }
            out.push(
                Diagnostic::new(
                    &UNUSED_UNIFORM,
                    shader.span(symbol.span),
                    format!("the uniform `{}` is never read by the program", symbol.name),
                )
                .note("the linker drops it: its location is -1 and setting it does nothing")
                .help("remove it, or read it where it was meant to be used"),
            );
        }
    }
}
