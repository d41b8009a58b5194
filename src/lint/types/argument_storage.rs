use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::sema::typecheck::ProblemKind;

declare_rule! {
    /// ## What it does
    /// Reports a builtin call whose argument must name a variable of a given
    /// storage and does not: the first argument of the atomic memory
    /// functions (`atomicAdd`, `atomicCompSwap`...) must be a `buffer` or
    /// `shared` variable, or an element or component of one; the first
    /// argument of `interpolateAtCentroid`, `interpolateAtSample` and
    /// `interpolateAtOffset` must be an input, and in GLSL ES it may not
    /// select a component or a field. The functions are listed in
    /// `rules/builtins/argument_storage.toml`.
    ///
    /// ## Why is this bad?
    /// The specification makes these compile errors: an atomic operation needs
    /// memory that other invocations share, and interpolation needs an input
    /// the rasterizer interpolates.
    ///
    /// ## Example
    /// ```glsl
    /// // file: example.comp
    /// #version 430 core
    /// layout(local_size_x = 64) in;
    /// int total;
    /// void main() { atomicAdd(total, 1); }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// // file: example.comp
    /// #version 430 core
    /// layout(local_size_x = 64) in;
    /// shared int total;
    /// void main() { atomicAdd(total, 1); }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §8.11 "Atomic Memory Functions" and §8.14.2 "Interpolation Functions";
    /// ESSL 3.10 §8.11; ESSL 3.20 §8.14.2.
    pub static ARGUMENT_STORAGE = {
        code: "GL0225",
        name: "argument-storage",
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
        &ARGUMENT_STORAGE,
        ProblemKind::ArgumentStorage,
        "pass the variable itself (or an element of it), declared with the storage the function needs",
    );
}
