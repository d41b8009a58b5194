use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::syntax::Span;

declare_rule! {
    /// ## What it does
    /// Tells that glint could not find out which stage a shader is for, so only
    /// the stage-independent rules ran on it.
    ///
    /// ## Why is this bad?
    /// Many checks depend on the stage: which builtins exist, whether `discard`
    /// is allowed, what `in` and `out` mean. Without it they cannot run.
    ///
    /// ## Example
    /// ```glsl
    /// // file: helper.glsl
    /// #version 330 core
    /// void helper() {}
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// // file: helper.glsl
    /// #version 330 core
    /// #pragma shader_stage(fragment)
    /// void helper() {}
    /// ```
    ///
    /// ## References
    /// glslang and shaderc's `#pragma shader_stage(...)`; glint's stage rules (README, "Stages").
    pub static UNKNOWN_STAGE = {
        code: "GL0902",
        name: "unknown-stage",
        category: Notice,
        stages: None,
        fix: None,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    if context.stage.is_some() {
        return;
    }
    out.push(
        Diagnostic::new(&UNKNOWN_STAGE, Span::new(0, 0, 0), "the shader's stage is unknown")
            .note("only the rules that do not depend on the stage ran")
            .help(
                "name the file with a stage extension (`.vert`, `.frag`, ...), add \
                 `#pragma shader_stage(fragment)`, or set `[stages]` in `glint.toml` (or pass `--stage`)",
            ),
    );
}
