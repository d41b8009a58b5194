use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::sema::typecheck::ProblemKind;

declare_rule! {
    /// ## What it does
    /// Reports an array of uniform blocks or of shader storage blocks indexed
    /// by an expression that is not a constant expression, where the version
    /// allows only constant indices: arrays of uniform blocks in GLSL 1.50
    /// and 3.30 and in GLSL ES 3.00 and 3.10 (without a gpu_shader5
    /// extension), arrays of shader storage blocks in every GLSL ES version
    /// (the `dynamic-uniform-block-index` and `dynamic-buffer-block-index`
    /// rows of `rules/language.toml`). A label points at the part of the
    /// index that is not constant.
    ///
    /// ## Why is this bad?
    /// Each element of an array of blocks is backed by a buffer binding of
    /// its own. Where the version asks for constant indices, the compiler
    /// must know which binding an access uses, and a run-time choice is a
    /// compile error. Where it allows other indices, they must still be
    /// dynamically uniform.
    ///
    /// ## Example
    /// ```glsl
    /// // file: example.vert
    /// #version 330 core
    /// uniform Light { vec4 colour; } lights[4];
    /// uniform int which;
    /// out vec4 colour;
    /// void main() {
    ///     colour = lights[which].colour;
    ///     gl_Position = vec4(0.0);
    /// }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// // file: example.vert
    /// #version 330 core
    /// uniform Light { vec4 colour[4]; } lights;
    /// uniform int which;
    /// out vec4 colour;
    /// void main() {
    ///     colour = lights.colour[which];
    ///     gl_Position = vec4(0.0);
    /// }
    /// ```
    ///
    /// ## References
    /// GLSL 1.50 §4.3.7 and GLSL 3.30 §4.3.7 "Interface Blocks" ("All indexes
    /// used to index a uniform block array must be integral constant
    /// expressions"); GLSL 4.00 §4.3.7; ESSL 3.00 §4.3.7; ESSL 3.10 §4.3.9
    /// ("All indices used to index a uniform or shader storage block array
    /// must be constant integral expressions"); ESSL 3.20 §4.3.9;
    /// ARB_gpu_shader5.txt; EXT_gpu_shader5.txt.
    pub static BLOCK_ARRAY_INDEX = {
        code: "GL0256",
        name: "block-array-index",
        category: Semantic,
        stages: None,
        fix: None,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    super::report(
        context,
        out,
        &BLOCK_ARRAY_INDEX,
        ProblemKind::BlockIndex,
        "index the block array with a constant, or make the block one instance holding arrays",
    );
}
