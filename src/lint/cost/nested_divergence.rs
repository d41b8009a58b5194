use super::{chain_of, with_causes};
use crate::declare_rule;
use crate::flow::cost::BranchKind;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;

declare_rule! {
    /// ## What it does
    /// Reports an `if`/`else` (or `switch`) on a possibly non-uniform value
    /// nested inside another branch that may diverge, when both of its sides
    /// do work.
    ///
    /// ## Why is this bad?
    /// Each level of divergent nesting can split the group again: the group
    /// runs every path through the nest, and nested conditionals are the most
    /// expensive case of divergence (the seed thesis, ch. 2.4).
    ///
    /// ## Example
    /// ```glsl
    /// #version 330 core
    /// in vec3 n;
    /// out vec4 color;
    /// void main() {
    ///     if (n.x > 0.0) {
    ///         if (n.y > 0.0) {
    ///             color = vec4(sqrt(n), 1.0);
    ///         } else {
    ///             color = vec4(exp(n), 1.0);
    ///         }
    ///     } else {
    ///         color = vec4(0.0);
    ///     }
    /// }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 330 core
    /// in vec3 n;
    /// out vec4 color;
    /// void main() {
    ///     vec4 lit = n.y > 0.0 ? vec4(sqrt(n), 1.0) : vec4(exp(n), 1.0);
    ///     color = n.x > 0.0 ? lit : vec4(0.0);
    /// }
    /// ```
    ///
    /// ## References
    /// The seed thesis, ch. 2.4 (nested conditionals are the worst case of
    /// divergence); GLSL 4.60 §3.9.2 "Uniform and Non-Uniform Control Flow".
    pub static NESTED_DIVERGENCE = {
        code: "GL0621",
        name: "nested-divergence",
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
        if branch.kind == BranchKind::Loop
            || branch.uniform != Some(false)
            || !branch.nested_in_divergent
            || branch.selectable
            || branch.sides.iter().filter(|s| **s > 0.0).count() < 2
        {
            continue;
        }
        let chain = chain_of(costing, branch);
        let diagnostic = Diagnostic::new(
            &NESTED_DIVERGENCE,
            branch.condition.unwrap_or(branch.span),
            format!(
                "a possibly divergent `{}` inside another possibly divergent branch",
                branch.kind.name()
            ),
        )
        .note(format!(
            "a group that splits here runs both sides ({:.0} instead of {:.0}) on top of the outer split",
            branch.if_divergent, branch.if_uniform
        ));
        out.push(with_causes(diagnostic, None, &chain).help(
            "flatten the nest: compute the inner sides and select, or move the inner test out",
        ));
    }
}
