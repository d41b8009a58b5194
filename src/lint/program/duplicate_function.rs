use std::collections::BTreeMap;

use crate::declare_rule;
use crate::lint::diagnostic::Diagnostic;
use crate::lint::program::ProgramContext;

declare_rule! {
    /// ## What it does
    /// Reports a function (other than `main`, which `main-per-stage` covers)
    /// defined with the same parameter types by more than one shader of a
    /// stage.
    ///
    /// ## Why is this bad?
    /// A function may have one body per stage; the linker cannot choose
    /// between two. It usually means a library shader was linked twice, or its
    /// function was also pasted into the caller.
    ///
    /// ## Example
    /// ```glsl
    /// // file: example.frag
    /// #version 330 core
    /// out vec4 color;
    /// float lum(vec3 c) { return dot(c, vec3(0.3, 0.6, 0.1)); }
    /// void main() { color = vec4(lum(vec3(1.0))); }
    /// // file: lib.frag
    /// #version 330 core
    /// float lum(vec3 c) { return c.g; }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// // file: example.frag
    /// #version 330 core
    /// out vec4 color;
    /// float lum(vec3 c);
    /// void main() { color = vec4(lum(vec3(1.0))); }
    /// // file: lib.frag
    /// #version 330 core
    /// float lum(vec3 c) { return dot(c, vec3(0.3, 0.6, 0.1)); }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §4.2.7 "Redeclarations and Redefinitions Within the Same
    /// Scope" and §6.1 (one definition of a function per stage).
    pub static DUPLICATE_FUNCTION = {
        code: "GL0703",
        name: "duplicate-function",
        category: Link,
        fix: None,
        program_check: check,
    }
}

fn check(context: &ProgramContext<'_>, out: &mut Vec<Diagnostic>) {
    for stage in context.stages() {
        let mut by_signature: BTreeMap<(String, Vec<String>), Vec<_>> = BTreeMap::new();
        for shader in context.of_stage(stage) {
            for (name, params, span) in shader.definitions() {
                by_signature.entry((name, params)).or_default().push(span);
            }
        }
        for ((name, params), spans) in by_signature {
            // Within one shader the compile-time redefinition rules report it.
            if spans.len() < 2 || name == "main" || spans.iter().all(|s| s.file == spans[0].file) {
                continue;
            }
            let mut diagnostic = Diagnostic::new(
                &DUPLICATE_FUNCTION,
                spans[1],
                format!(
                    "`{name}({})` is defined {} times in the {} stage",
                    params.join(", "),
                    spans.len(),
                    stage.name()
                ),
            );
            for span in spans.iter().filter(|s| **s != spans[1]) {
                diagnostic = diagnostic.label(*span, "also defined here");
            }
            out.push(
                diagnostic
                    .help("keep one definition and declare the function by prototype elsewhere"),
            );
        }
    }
}
