use crate::declare_rule;

declare_rule! {
    /// ## What it does
    /// Reports a `glint-disable` comment that suppresses no diagnostic.
    ///
    /// ## Why is this bad?
    /// A stale suppression hides the next real problem on its line, and names a
    /// rule that no longer fires (or never existed, after a typo).
    ///
    /// ## Example
    /// ```glsl
    /// #version 330 core
    /// out vec4 color;
    /// // glint-disable-next-line syntax-error
    /// void main() { color = vec4(1.0); }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 330 core
    /// out vec4 color;
    /// void main() { color = vec4(1.0); }
    /// ```
    ///
    /// ## References
    /// glint's suppression comments (README, "Suppressions").
    pub static UNUSED_SUPPRESSION = {
        code: "GL0901",
        name: "unused-suppression",
        category: Suspicious,
        stages: None,
        fix: None,
        reported_by: "the suppression pass (`lint::suppression`)",
    }
}
