use std::collections::HashSet;

use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::lint::names;
use crate::sema::builtins::{builtins, Lookup};
use crate::sema::resolve::UseKind;

declare_rule! {
    /// ## What it does
    /// Reports each use of a builtin variable or function that the shader has
    /// only through an extension enabled with `#extension NAME : warn`: the
    /// behaviour asks the compiler to warn at every use of the extension.
    ///
    /// A use counts as the extension's when the builtin is available with the
    /// shader's extensions and not without that one (`rules/builtins`).
    ///
    /// ## Why is this bad?
    /// `warn` is how a shader author asks to be told where a portability
    /// dependency is used; glint honours it as the specification describes.
    ///
    /// ## Example
    /// ```glsl
    /// // file: example.frag
    /// #version 120
    /// #extension GL_EXT_gpu_shader4 : warn
    /// void main() { gl_FragColor = vec4(float(gl_PrimitiveID)); }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// // file: example.frag
    /// #version 150
    /// out vec4 color;
    /// void main() { color = vec4(float(gl_PrimitiveID)); }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §3.3 (`warn`: "Warn on any detectable use of the extension").
    pub static EXTENSION_WARN_USE = {
        code: "GL0117",
        name: "extension-warn-use",
        category: Portability,
        stages: None,
        fix: None,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let Some(resolution) = context.resolution else {
        return;
    };
    let warned: Vec<(String, crate::syntax::Span)> = context
        .scan
        .extensions
        .iter()
        .filter(|d| !d.masked && d.behavior.as_ref().is_some_and(|b| b.text == "warn"))
        .filter_map(|d| d.name.as_ref().map(|n| (n.text.clone(), d.span)))
        .filter(|(name, _)| name != "all")
        .collect();
    if warned.is_empty() {
        return;
    }
    let tables = builtins();
    let with = names::target(context, &context.enabled_extensions);
    for (extension, directive) in warned {
        let without_set: HashSet<String> = context
            .enabled_extensions
            .iter()
            .filter(|e| **e != extension)
            .cloned()
            .collect();
        let without = names::target(context, &without_set);
        for unresolved in &resolution.unresolved {
            let name = unresolved.name.as_str();
            let lookup = |target| match unresolved.kind {
                UseKind::Variable => tables.variable(name, target),
                UseKind::Function => tables.function(name, target),
            };
            if lookup(&with) == Lookup::Available && lookup(&without) != Lookup::Available {
                out.push(
                    Diagnostic::new(
                        &EXTENSION_WARN_USE,
                        unresolved.span,
                        format!("`{name}` comes from `{extension}`, enabled with `warn`"),
                    )
                    .label(directive, "the extension is enabled with `warn` here")
                    .help(format!("use a version that has `{name}`, or change the behaviour to `enable` once the dependency is intended")),
                );
            }
        }
    }
}
