use super::{report, Wording};
use crate::declare_rule;
use crate::flow::tables::OperationKind;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::syntax::Stage;

declare_rule! {
    /// ## What it does
    /// Reports a `barrier()` in a compute shader that some invocations of a
    /// work group may reach and others not: inside a branch or loop whose
    /// condition may differ between invocations, after a `return` or `break`
    /// that only some take, or in a function called from such a place. The
    /// labels follow the chain of causes back to its source.
    ///
    /// ## Why is this bad?
    /// A barrier waits until every invocation of the work group has reached
    /// it. The specification requires the controlling expressions that lead to
    /// a compute shader's barrier to be dynamically uniform, but leaves the
    /// check to the author: the invocations that skip it leave the others
    /// waiting, and the GPU may hang or the results be undefined.
    ///
    /// ## Example
    /// ```glsl
    /// // file: example.comp
    /// #version 430 core
    /// layout(local_size_x = 64) in;
    /// shared float partial[64];
    /// layout(std430, binding = 0) buffer Data { float values[]; };
    /// void main() {
    ///     uint i = gl_LocalInvocationID.x;
    ///     partial[i] = values[gl_GlobalInvocationID.x];
    ///     if (i < 32u) {
    ///         barrier();
    ///         partial[i] += partial[i + 32u];
    ///     }
    /// }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// // file: example.comp
    /// #version 430 core
    /// layout(local_size_x = 64) in;
    /// shared float partial[64];
    /// layout(std430, binding = 0) buffer Data { float values[]; };
    /// void main() {
    ///     uint i = gl_LocalInvocationID.x;
    ///     partial[i] = values[gl_GlobalInvocationID.x];
    ///     barrier();
    ///     if (i < 32u) {
    ///         partial[i] += partial[i + 32u];
    ///     }
    /// }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §8.16 "Shader Invocation Control Functions" ("For compute shaders, the
    /// barrier() function may be placed within control flow, but that control flow must be
    /// uniform control flow"); §3.8.2 "Dynamically Uniform Expressions and Uniform Control Flow".
    pub static NON_UNIFORM_BARRIER = {
        code: "GL0601",
        name: "non-uniform-barrier",
        category: Correctness,
        stages: Some(&[Stage::Compute]),
        fix: None,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let wording = Wording {
        direct: |name| format!("`{name}()` is called in non-uniform control flow"),
        through: |function, name| {
            format!("`{name}()` is reached in non-uniform control flow through this call of `{function}`")
        },
        note: "every invocation of a work group must reach the same `barrier()`; those that skip it leave the others waiting, and the GPU may hang",
        once_per_branch: false,
        help: "move the `barrier()` out of the branch, so that every invocation of the work group executes it",
    };
    report(
        context,
        &NON_UNIFORM_BARRIER,
        OperationKind::Barrier,
        &wording,
        out,
    );
}
