use super::default_layouts;
use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::sema::effects::{closure, touches};
use crate::sema::resolve::node_span;
use crate::syntax::{ast, Stage};

declare_rule! {
    /// ## What it does
    /// Reports a fragment shader that declares `layout(early_fragment_tests)
    /// in;` and also writes `gl_FragDepth`.
    ///
    /// ## Why is this bad?
    /// With early fragment tests the depth test runs before the shader, on the
    /// rasterized depth: the depth the shader writes does not take part in the
    /// test, which is rarely what the author of the write wanted.
    ///
    /// ## Example
    /// ```glsl
    /// #version 420 core
    /// layout(early_fragment_tests) in;
    /// in float depth;
    /// out vec4 color;
    /// void main() {
    ///     gl_FragDepth = depth;
    ///     color = vec4(1.0);
    /// }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 420 core
    /// in float depth;
    /// out vec4 color;
    /// void main() {
    ///     gl_FragDepth = depth;
    ///     color = vec4(1.0);
    /// }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §4.4.1.3 "Fragment Shader Inputs" (`early_fragment_tests`
    /// requests that fragment tests be performed before fragment shader
    /// execution); OpenGL 4.6 §15.2.4 "Early Fragment Tests".
    pub static EARLY_TESTS_FRAG_DEPTH = {
        code: "GL0510",
        name: "early-tests-frag-depth",
        category: Correctness,
        stages: Some(&[Stage::Fragment]),
        fix: None,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let Some(unit) = &context.parse.unit else {
        return;
    };
    let Some(early) = default_layouts(unit)
        .into_iter()
        .find(|l| l.storage == "in" && l.id == "early_fragment_tests")
    else {
        return;
    };
    let renames = &context.parse.renames;
    let functions = closure(unit, renames);
    for external in &unit.0 {
        let ast::ExternalDeclarationData::FunctionDefinition(f) = &external.content else {
            continue;
        };
        if renames.original(&f.prototype.name.0) != "main" {
            continue;
        }
        let Some(write) = f
            .statement
            .statement_list
            .iter()
            .find(|s| touches(*s, renames, &functions, "gl_FragDepth"))
        else {
            continue;
        };
        out.push(
            Diagnostic::new(
                &EARLY_TESTS_FRAG_DEPTH,
                node_span(write),
                "`gl_FragDepth` is written, but the depth test runs before the shader",
            )
            .label(early.span, "early fragment tests requested here")
            .note("with early fragment tests the rasterized depth is tested, not the one written")
            .help("remove `layout(early_fragment_tests) in;`, or stop writing `gl_FragDepth`"),
        );
    }
}
