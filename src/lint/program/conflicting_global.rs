use crate::declare_rule;
use crate::lint::diagnostic::Diagnostic;
use crate::lint::program::ProgramContext;

declare_rule! {
    /// ## What it does
    /// Reports a global declared by two shaders of a program with different
    /// types: a shared global of one stage, or a uniform (read in both
    /// stages) of the same name in two stages; and uniforms of the same name
    /// with different `location`s.
    ///
    /// ## Why is this bad?
    /// The shaders of a stage share one global name space, and every stage
    /// shares one uniform name space: such globals are one variable, and the
    /// specification makes a type mismatch a link error.
    ///
    /// ## Example
    /// ```glsl
    /// // file: example.vert
    /// #version 330 core
    /// uniform vec3 tint;
    /// out vec3 c;
    /// void main() { c = tint; gl_Position = vec4(0.0); }
    /// // file: example.frag
    /// #version 330 core
    /// uniform vec4 tint;
    /// in vec3 c;
    /// out vec4 color;
    /// void main() { color = tint * vec4(c, 1.0); }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// // file: example.vert
    /// #version 330 core
    /// uniform vec3 tint;
    /// out vec3 c;
    /// void main() { c = tint; gl_Position = vec4(0.0); }
    /// // file: example.frag
    /// #version 330 core
    /// uniform vec3 tint;
    /// in vec3 c;
    /// out vec4 color;
    /// void main() { color = vec4(tint * c, 1.0); }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §4.2 "Scoping" (shared globals "must be declared with the same
    /// type"); GLSL 4.60 §4.3.5 "Uniform Variables" ("the types, initializers,
    /// and any location specifiers of all statically used uniform variables
    /// with the same name must match across all shaders").
    pub static CONFLICTING_GLOBAL = {
        code: "GL0704",
        name: "conflicting-global",
        category: Link,
        fix: None,
        program_check: check,
    }
}

fn check(context: &ProgramContext<'_>, out: &mut Vec<Diagnostic>) {
    // (shader, symbol, storage) of every global with a storage qualifier.
    let globals: Vec<_> = context
        .shaders
        .iter()
        .flat_map(|s| {
            let r = &s.resolution;
            r.symbols
                .iter()
                .enumerate()
                .filter(|(_, symbol)| {
                    symbol.depth == 0
                        && symbol.kind == crate::sema::resolve::SymbolKind::Variable
                        && !symbol.name.starts_with("gl_")
                })
                .map(move |(i, _)| (s, i, r.storage.get(&i).copied().unwrap_or("")))
        })
        .collect();
    for (n, (a, ai, a_storage)) in globals.iter().enumerate() {
        for (b, bi, b_storage) in &globals[n + 1..] {
            let (sa, sb) = (&a.resolution.symbols[*ai], &b.resolution.symbols[*bi]);
            if sa.name != sb.name || a.file == b.file || a_storage != b_storage {
                continue;
            }
            let uniform = *a_storage == "uniform";
            let same_stage = a.stage == b.stage;
            let both_read = uniform && a.used.contains(ai) && b.used.contains(bi);
            if !(same_stage || both_read) {
                continue;
            }
            let name = &sa.name;
            if sa.ty.is_known() && sb.ty.is_known() && sa.ty != sb.ty {
                out.push(
                    Diagnostic::new(
                        &CONFLICTING_GLOBAL,
                        b.span(sb.span),
                        format!(
                            "`{name}` is a `{}` here but a `{}` in `{}`",
                            sb.ty, sa.ty, a.shown
                        ),
                    )
                    .label(a.span(sa.span), format!("declared `{}` here", sa.ty))
                    .note(if uniform {
                        "uniforms of one name are one variable across the program's stages"
                    } else {
                        "globals of one name are one variable across the shaders of a stage"
                    })
                    .help("declare it with the same type everywhere, or rename one"),
                );
            } else if uniform {
                let (la, lb) = (a.locations.get(name), b.locations.get(name));
                if let (Some(la), Some(lb)) = (la, lb) {
                    if la != lb {
                        out.push(
                            Diagnostic::new(
                                &CONFLICTING_GLOBAL,
                                b.span(sb.span),
                                format!(
                                    "the uniform `{name}` has location {lb} here but {la} in `{}`",
                                    a.shown
                                ),
                            )
                            .label(a.span(sa.span), format!("location {la} here"))
                            .help("give the uniform one location, or declare it in one place"),
                        );
                    }
                }
            }
        }
    }
}
