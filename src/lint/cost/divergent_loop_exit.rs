use super::{chain_of, with_causes};
use crate::declare_rule;
use crate::flow::cost::{BranchKind, Trips};
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;

declare_rule! {
    /// ## What it does
    /// Reports a loop whose exit may differ between invocations: its
    /// condition is possibly non-uniform, or a `break`, `return` or `discard`
    /// inside it runs in non-uniform control flow. The cause chain says why.
    ///
    /// ## Why is this bad?
    /// A group keeps running the loop until its last invocation leaves: the
    /// invocations that exit early wait, so the loop runs as long as its
    /// slowest invocation (the fractal case: points inside the set run every
    /// iteration, and their neighbours pay for it).
    ///
    /// ## Example
    /// ```glsl
    /// #version 330 core
    /// in vec2 z0;
    /// out vec4 color;
    /// void main() {
    ///     vec2 z = z0;
    ///     int i = 0;
    ///     for (; i < 100; i++) {
    ///         z = vec2(z.x * z.x - z.y * z.y, 2.0 * z.x * z.y) + z0;
    ///         if (dot(z, z) > 4.0) break;
    ///     }
    ///     color = vec4(float(i) / 100.0);
    /// }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 330 core
    /// in vec2 z0;
    /// uniform int iterations;
    /// out vec4 color;
    /// void main() {
    ///     vec2 z = z0;
    ///     float escaped = 0.0;
    ///     for (int i = 0; i < iterations; i++) {
    ///         z = vec2(z.x * z.x - z.y * z.y, 2.0 * z.x * z.y) + z0;
    ///         escaped += step(dot(z, z), 4.0);
    ///     }
    ///     color = vec4(escaped / float(iterations));
    /// }
    /// ```
    ///
    /// ## References
    /// The seed thesis, ch. 2.4 (an early exit does not shorten the group);
    /// GLSL 4.60 §3.9.2 "Uniform and Non-Uniform Control Flow".
    pub static DIVERGENT_LOOP_EXIT = {
        code: "GL0622",
        name: "divergent-loop-exit",
        category: Perf,
        stages: None,
        fix: None,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let Some(costing) = context.cost() else {
        return;
    };
    for branch in &costing.cost.branches {
        if branch.kind != BranchKind::Loop || branch.uniform != Some(false) {
            continue;
        }
        let chain = chain_of(costing, branch);
        let trips = match branch.trips {
            Some(Trips::Known(n)) => format!(
                "up to {n} trips of {:.0} each",
                branch.sides.first().copied().unwrap_or(0.0)
            ),
            _ => format!(
                "an unknown number of trips of {:.0} each",
                branch.sides.first().copied().unwrap_or(0.0)
            ),
        };
        let diagnostic = Diagnostic::new(
            &DIVERGENT_LOOP_EXIT,
            branch.condition.unwrap_or(branch.span),
            "this loop may exit at a different trip in each invocation",
        )
        .note(format!(
            "a group runs the loop until its slowest invocation leaves: {trips}"
        ));
        out.push(with_causes(diagnostic, None, &chain).help(
            "bound the work by a uniform count, or make neighbouring invocations exit together",
        ));
    }
}
