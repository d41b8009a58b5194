use super::{calls, describe, judge_row, ranges, with_chain};
use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::sema::numeric::Undefined;

declare_rule! {
    /// ## What it does
    /// Reports `pow(x, y)` where `x` may be negative, or where `x` may be 0
    /// while `y` may be 0 or negative, as the range analysis shows from the
    /// specification's bounds of a built-in input, constants, `max(x, 0.0)`
    /// or a `glint: range` annotation (`// glint: range(shininess, 1.0,
    /// 128.0)` says a uniform exponent is positive). Arguments whose ranges
    /// glint does not know are never reported.
    ///
    /// ## Why is this bad?
    /// The specification leaves `pow` undefined for x < 0 and for x = 0 with
    /// y ≤ 0. GPUs compute `exp2(y * log2(x))`, which gives NaN for a
    /// negative base (even with an integer exponent, `pow(-2.0, 2.0)` need
    /// not be 4) and infinity or NaN for `pow(0.0, 0.0)`.
    ///
    /// ## Example
    /// ```glsl
    /// #version 330
    /// out vec4 color;
    /// void main() {
    ///     float wave = pow(gl_PointCoord.x - 0.5, 2.0);
    ///     color = vec4(vec3(wave), 1.0);
    /// }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 330
    /// out vec4 color;
    /// void main() {
    ///     float d = gl_PointCoord.x - 0.5;
    ///     float wave = d * d;
    ///     color = vec4(vec3(wave), 1.0);
    /// }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §8.2 (`pow` is undefined if x < 0, and if x = 0 and y ≤ 0),
    /// §4.7.1 (`pow` is inherited from `exp2(y * log2(x))`); `rules/numeric.toml`.
    pub static POW_DOMAIN = {
        code: "GL1003",
        name: "pow-domain",
        category: Correctness,
        stages: None,
        fix: None,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let Some(analysis) = ranges(context, &POW_DOMAIN) else {
        return;
    };
    for (name, site) in calls(analysis, &["pow"]) {
        let Some((case, finding)) = judge_row(name, site) else {
            continue;
        };
        let (Some(x), Some(y)) = (site.operands.first(), site.operands.get(1)) else {
            continue;
        };
        let num = x.at(finding.component);
        let always = if finding.definite { "always" } else { "may be" };
        let (message, what, help) = match case {
            Undefined::Below { .. } => (
                format!("`pow` with a base that {} negative", if finding.definite { "is always" } else { "may be" }),
                format!("the base may be negative ({})", describe(x, finding.component, &num)),
                "make the base non-negative (`pow(abs(x), y)` or `pow(max(x, 0.0), y)`), or multiply it out for a small integer exponent (`x * x`)",
            ),
            _ => (
                format!("`pow` with a base that {always} 0 and an exponent that may be 0 or negative"),
                format!(
                    "the base may be 0 ({}) and the exponent is in {}",
                    describe(x, finding.component, &num),
                    crate::flow::ranges::format_range(
                        y.at(finding.component).lo,
                        y.at(finding.component).hi
                    )
                ),
                "keep the base positive (`max(x, 1e-6)`) or the exponent positive",
            ),
        };
        let diagnostic = Diagnostic::new(&POW_DOMAIN, site.span, message).note(
            "`pow(x, y)` is undefined for x < 0 and for x = 0 with y <= 0 (GLSL 4.60 §8.2); GPUs compute `exp2(y * log2(x))`, NaN there",
        );
        let diagnostic = with_chain(context, analysis, diagnostic, &what, &num);
        out.push(diagnostic.help(help));
    }
}
