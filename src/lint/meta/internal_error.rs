use crate::declare_rule;

declare_rule! {
    /// ## What it does
    /// Reports that glint itself failed on a shader (a bug in glint), so the shader
    /// was not checked. The message names the failure.
    ///
    /// ## Why is this bad?
    /// Nothing is known about the shader: it may be valid or not. Please report
    /// the file that triggers this.
    ///
    /// ## Example
    /// ```glsl
    /// // no shader triggers this on purpose
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// void main() {}
    /// ```
    ///
    /// ## References
    /// glint's issue tracker.
    pub static INTERNAL_ERROR = {
        code: "GL0999",
        name: "internal-error",
        category: Suspicious,
        stages: None,
        fix: None,
        reported_by: "the engine, when checking a file panics",
    }
}
