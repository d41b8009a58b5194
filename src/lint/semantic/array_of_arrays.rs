use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::sema::builtins::builtins;

declare_rule! {
    /// ## What it does
    /// Reports an array of arrays (a type or a declaration with more than one
    /// array dimension, such as `float weights[4][3]` or `vec4[2] corners[2]`)
    /// in a version that has none: GLSL before 4.30 and GLSL ES before 3.10,
    /// unless `GL_ARB_arrays_of_arrays` is enabled. The versions come from the
    /// `arrays-of-arrays` row of `rules/language.toml`.
    ///
    /// ## Why is this bad?
    /// Those versions allow only one-dimensional arrays, and the
    /// specification makes declaring an array of arrays a compile error.
    ///
    /// ## Example
    /// ```glsl
    /// #version 330 core
    /// uniform float weights[4][3];
    /// out vec4 color;
    /// void main() { color = vec4(weights[1][2]); }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 330 core
    /// uniform float weights[12];
    /// out vec4 color;
    /// void main() { color = vec4(weights[1 * 3 + 2]); }
    /// ```
    ///
    /// ## References
    /// GLSL 4.20 §4.1.9 "Arrays" ("Only one-dimensional arrays may be declared");
    /// GLSL 4.30 §4.1.9; ESSL 3.00 §4.1.9; ESSL 3.10 §4.1.9; GL_ARB_arrays_of_arrays.
    pub static ARRAY_OF_ARRAYS = {
        code: "GL0234",
        name: "array-of-arrays",
        category: Semantic,
        stages: None,
        fix: None,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let target = crate::lint::names::target(context, &context.enabled_extensions);
    if builtins().feature("arrays-of-arrays", &target) {
        return;
    }
    let remedy = builtins().feature_remedy("arrays-of-arrays", &target);
    let es = context.version.is_es();
    let mut ways: Vec<String> = remedy
        .from
        .map(|v| format!("use `#version {v}{}` or later", if es { " es" } else { "" }))
        .into_iter()
        .collect();
    ways.extend(
        remedy
            .extensions
            .iter()
            .map(|e| format!("add `#extension {e} : enable`")),
    );
    let Some(placement) = context.placement() else {
        return;
    };
    for &span in &placement.arrays_of_arrays {
        let mut diagnostic = Diagnostic::new(
            &ARRAY_OF_ARRAYS,
            span,
            format!(
                "arrays of arrays are not available in {}",
                crate::lint::names::spelled(context)
            ),
        )
        .note("only one-dimensional arrays may be declared in this version");
        if !ways.is_empty() {
            diagnostic = diagnostic.help(ways.join(", or "));
        } else {
            diagnostic = diagnostic.help("flatten it to one dimension and compute the index");
        }
        out.push(diagnostic);
    }
}
