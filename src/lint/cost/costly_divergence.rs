use super::{chain_of, with_causes};
use crate::declare_rule;
use crate::flow::cost::{select_limit, BranchKind};
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;

declare_rule! {
    /// ## What it does
    /// Reports an `if` or `switch` on a possibly non-uniform value whose
    /// divergence adds more than a share of the shader's cost (the
    /// `cost-threshold` of `glint.toml`, 25 % by default), with the cause
    /// chain of the condition. Costs are those of `glint cost` for the
    /// configured `cost-profile`.
    ///
    /// ## Why is this bad?
    /// On SIMD hardware the invocations of a group run in lockstep: when they
    /// disagree on a branch, the group runs both sides, so an `if`/`else`
    /// costs the sum of its sides instead of the dearer one.
    ///
    /// ## Example
    /// ```glsl
    /// #version 330 core
    /// in vec2 uv;
    /// uniform sampler2D a;
    /// uniform sampler2D b;
    /// out vec4 color;
    /// void main() {
    ///     if (uv.x > 0.5) {
    ///         color = textureLod(a, uv, 0.0) * textureLod(a, uv * 2.0, 0.0);
    ///     } else {
    ///         color = textureLod(b, uv, 0.0) * textureLod(b, uv * 2.0, 0.0);
    ///     }
    /// }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 330 core
    /// in vec2 uv;
    /// uniform sampler2D a;
    /// uniform sampler2D b;
    /// uniform bool useA;
    /// out vec4 color;
    /// void main() {
    ///     if (useA) {
    ///         color = textureLod(a, uv, 0.0) * textureLod(a, uv * 2.0, 0.0);
    ///     } else {
    ///         color = textureLod(b, uv, 0.0) * textureLod(b, uv * 2.0, 0.0);
    ///     }
    /// }
    /// ```
    ///
    /// ## References
    /// The seed thesis, ch. 2.4 (SIMD execution: a divergent branch costs both
    /// sides); GLSL 4.60 §3.9.2 "Uniform and Non-Uniform Control Flow";
    /// `docs/cost-model.md`.
    pub static COSTLY_DIVERGENCE = {
        code: "GL0620",
        name: "costly-divergence",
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
    let Some(main) = &costing.cost.main else {
        return;
    };
    let total = main.cost.divergent.total();
    if total <= 0.0 {
        return;
    }
    for branch in &costing.cost.branches {
        if branch.kind == BranchKind::Loop || branch.uniform != Some(false) || branch.selectable {
            continue;
        }
        let extra = branch.extra();
        if extra <= context.settings.cost_threshold * total {
            continue;
        }
        let share = 100.0 * extra / total;
        let sides: Vec<String> = branch.sides.iter().map(|s| format!("{s:.0}")).collect();
        let mut diagnostic = Diagnostic::new(
            &COSTLY_DIVERGENCE,
            branch.condition.unwrap_or(branch.span),
            format!(
                "divergence in this `{}` adds {extra:.0} to the shader's {total:.0} ({share:.0} %)",
                branch.kind.name()
            ),
        )
        .note(format!(
            "when invocations of a group disagree, the group runs every side: {} instead of the dearer one ({:.0}, {} profile)",
            sides.join(" + "),
            branch.if_uniform,
            costing.cost.profile
        ));
        let chain = chain_of(costing, branch);
        diagnostic = with_causes(diagnostic, None, &chain);
        let cheap = branch.sides.iter().all(|s| *s <= select_limit());
        diagnostic = diagnostic.help(if branch.samples {
            "move the texture fetches out of the branch (sample once before it), or branch on a uniform"
        } else if cheap {
            "both sides are cheap: compute both and select with `mix`, `step` or `?:`"
        } else {
            "hoist the code the sides share out of the branch, or branch on a uniform value"
        });
        out.push(diagnostic);
    }
}
