use super::{calls, judge_row, ranges};
use crate::declare_rule;
use crate::flow::ranges::format_range;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;

declare_rule! {
    /// ## What it does
    /// Reports `clamp(x, minVal, maxVal)` where `minVal` may be greater than
    /// `maxVal`: constant bounds in the wrong order (`clamp(x, 1.0, 0.0)`),
    /// or bounds whose ranges, which the range analysis knows from constants
    /// or `glint: range` annotations, allow it. Bounds whose ranges glint
    /// does not know are never reported.
    ///
    /// ## Why is this bad?
    /// The specification leaves the result undefined if minVal > maxVal;
    /// `min(max(x, minVal), maxVal)` on one GPU and `max(min(x, maxVal),
    /// minVal)` on another give different answers.
    ///
    /// ## Example
    /// ```glsl
    /// #version 330
    /// in float light;
    /// out vec4 color;
    /// void main() {
    ///     color = vec4(vec3(clamp(light, 1.0, 0.0)), 1.0);
    /// }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 330
    /// in float light;
    /// out vec4 color;
    /// void main() {
    ///     color = vec4(vec3(clamp(light, 0.0, 1.0)), 1.0);
    /// }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §8.3 (`clamp` returns `min(max(x, minVal), maxVal)`; results
    /// are undefined if minVal > maxVal); `rules/numeric.toml`.
    pub static CLAMP_BOUNDS_REVERSED = {
        code: "GL1008",
        name: "clamp-bounds-reversed",
        category: Correctness,
        stages: None,
        fix: None,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let Some(analysis) = ranges(context, &CLAMP_BOUNDS_REVERSED) else {
        return;
    };
    for (name, site) in calls(analysis, &["clamp"]) {
        let Some((_, finding)) = judge_row(name, site) else {
            continue;
        };
        let (Some(low), Some(high)) = (site.operands.get(1), site.operands.get(2)) else {
            continue;
        };
        let (a, b) = (low.at(finding.component), high.at(finding.component));
        let message = if finding.definite {
            "`clamp` with `minVal` greater than `maxVal`".to_owned()
        } else {
            "`clamp` with `minVal` that may be greater than `maxVal`".to_owned()
        };
        let mut diagnostic = Diagnostic::new(&CLAMP_BOUNDS_REVERSED, site.span, message).note(
            format!(
                "`minVal` is in {} and `maxVal` in {}; the result is undefined if minVal > maxVal (GLSL 4.60 §8.3)",
                format_range(a.lo, a.hi),
                format_range(b.lo, b.hi)
            ),
        );
        for (span, text) in analysis
            .chain(a.cause)
            .into_iter()
            .chain(analysis.chain(b.cause))
        {
            diagnostic = diagnostic.label(span, text);
        }
        out.push(diagnostic.help("put the lower bound second and the upper bound third"));
    }
}
