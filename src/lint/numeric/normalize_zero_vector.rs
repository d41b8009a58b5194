use super::{calls, describe, ranges, with_chain};
use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;

declare_rule! {
    /// ## What it does
    /// Reports `normalize(v)` where the range analysis shows that `v` may be
    /// the zero vector: every component's range contains 0, and the ranges
    /// come from the specification's bounds of a built-in input, from
    /// constants, or from a `glint: range` annotation. A vector whose range
    /// glint does not know is never reported.
    ///
    /// ## Why is this bad?
    /// `normalize(v)` is `v / length(v)`; for the zero vector that divides by
    /// zero, which the specification leaves undefined. GPUs return NaN or
    /// infinity, which spreads through lighting and shows as black or white
    /// pixels (at the centre of a point sprite, for `gl_PointCoord - 0.5`).
    ///
    /// ## Example
    /// ```glsl
    /// #version 330
    /// out vec4 color;
    /// void main() {
    ///     vec2 d = normalize(gl_PointCoord - vec2(0.5));
    ///     color = vec4(d, 0.0, 1.0);
    /// }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 330
    /// out vec4 color;
    /// void main() {
    ///     vec2 offset = gl_PointCoord - vec2(0.5);
    ///     float len = length(offset);
    ///     vec2 d = len > 0.0 ? offset / len : vec2(0.0);
    ///     color = vec4(d, 0.0, 1.0);
    /// }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §8.5 (`normalize` returns `x / length(x)`) and §8.1 (a ratio
    /// whose divisor is 0 is undefined); `rules/numeric.toml`.
    pub static NORMALIZE_ZERO_VECTOR = {
        code: "GL1001",
        name: "normalize-zero-vector",
        category: Correctness,
        stages: None,
        fix: None,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let Some(analysis) = ranges(context, &NORMALIZE_ZERO_VECTOR) else {
        return;
    };
    for (_, site) in calls(analysis, &["normalize"]) {
        let Some(v) = site.operands.first() else {
            continue;
        };
        if v.components.len() < 2 || !v.may_be_zero_vector() {
            continue;
        }
        let zero = v.components.iter().all(|c| c.is_zero());
        let evidence = v.components.iter().all(|c| c.may_reach_zero());
        if !zero && !evidence {
            continue;
        }
        let message = if zero {
            "`normalize` of the zero vector".to_owned()
        } else {
            "`normalize` of a vector that may be zero".to_owned()
        };
        // The component whose range explains it best: the first with a cause.
        let (index, num) = v
            .components
            .iter()
            .enumerate()
            .find(|(_, c)| c.cause.is_some())
            .map(|(i, c)| (i, *c))
            .unwrap_or((0, v.components[0]));
        let what = format!(
            "every component may be 0 at once ({})",
            describe(v, index, &num)
        );
        let diagnostic = Diagnostic::new(&NORMALIZE_ZERO_VECTOR, site.span, message)
            .note("`normalize(v)` is `v / length(v)`: the result is undefined (NaN on most GPUs) when `v` is zero");
        let diagnostic = with_chain(context, analysis, diagnostic, &what, &num);
        out.push(diagnostic.help(
            "test the length first (`len > 0.0 ? v / len : fallback`), or make sure the vector cannot be zero",
        ));
    }
}
