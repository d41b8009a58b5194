use std::collections::BTreeSet;

use crate::declare_rule;
use crate::lint::diagnostic::Diagnostic;
use crate::lint::program::{calls_of, ProgramContext};
use crate::sema::resolve::node_span;
use crate::syntax::ast;

declare_rule! {
    /// ## What it does
    /// Reports a function defined by a library shader (one without `main`)
    /// that no `main` of its stage in the program reaches through calls.
    /// Functions of the shader that defines `main` are `unused-function`'s.
    ///
    /// ## Why is this bad?
    /// The library is compiled and linked into the program for nothing: a
    /// scene needs only the functions its shaders call.
    ///
    /// ## Example
    /// ```glsl
    /// // file: example.frag
    /// #version 330 core
    /// out vec4 color;
    /// vec3 shade(vec3 n);
    /// void main() { color = vec4(shade(vec3(0.0, 0.0, 1.0)), 1.0); }
    /// // file: lib.frag
    /// #version 330 core
    /// vec3 shade(vec3 n) { return n * 0.5 + 0.5; }
    /// vec3 fog(vec3 c) { return c * 0.9; }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// // file: example.frag
    /// #version 330 core
    /// out vec4 color;
    /// vec3 shade(vec3 n);
    /// void main() { color = vec4(shade(vec3(0.0, 0.0, 1.0)), 1.0); }
    /// // file: lib.frag
    /// #version 330 core
    /// vec3 shade(vec3 n) { return n * 0.5 + 0.5; }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §6.1 "Function Definitions" (calls are resolved within the
    /// shaders of a stage at link time).
    pub static UNUSED_LIBRARY_FUNCTION = {
        code: "GL0716",
        name: "unused-library-function",
        category: Perf,
        fix: None,
        program_check: check,
    }
}

fn check(context: &ProgramContext<'_>, out: &mut Vec<Diagnostic>) {
    for stage in context.stages() {
        let shaders: Vec<_> = context.of_stage(stage).collect();
        // Every definition of the stage: (name, shader, definition).
        let mut definitions = Vec::new();
        for shader in &shaders {
            for external in &shader.unit.0 {
                if let ast::ExternalDeclarationData::FunctionDefinition(f) = &external.content {
                    let name = shader.renames.original(&f.prototype.name.0).to_owned();
                    definitions.push((name, *shader, f));
                }
            }
        }
        if !definitions.iter().any(|(n, _, _)| n == "main") {
            continue;
        }
        // Subroutine functions are called through subroutine uniforms, which
        // the calls do not show.
        if shaders
            .iter()
            .any(|s| context.sources.get(s.file).text.contains("subroutine"))
        {
            continue;
        }
        let mut reached = BTreeSet::new();
        let mut stack = vec!["main".to_owned()];
        while let Some(name) = stack.pop() {
            if !reached.insert(name.clone()) {
                continue;
            }
            for (_, shader, f) in definitions.iter().filter(|(n, _, _)| *n == name) {
                stack.extend(calls_of(f, &shader.renames));
            }
        }
        for (name, shader, f) in &definitions {
            let has_main = shader.definitions().iter().any(|(n, _, _)| n == "main");
            if has_main || reached.contains(name) {
                continue;
            }
            out.push(
                Diagnostic::new(
                    &UNUSED_LIBRARY_FUNCTION,
                    shader.span(node_span(&f.prototype.name)),
                    format!("`{name}` is never called from the {} stage's `main`", stage.name()),
                )
                .note(format!("`{}` is linked into the program, but this function is not reached", shader.shown))
                .help("remove it from the library, or leave the library out of programs that do not need it"),
            );
        }
    }
}
