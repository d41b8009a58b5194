use super::{calls, describe, judge_row, ranges, with_chain};
use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;

declare_rule! {
    /// ## What it does
    /// Reports `mod(x, y)` where `y` may be 0, as the range analysis shows
    /// from the specification's bounds of a built-in input, constants,
    /// `max(y, 0.0)` or a `glint: range` annotation, or where `y` is always
    /// 0. A divisor whose range glint does not know is never reported.
    ///
    /// ## Why is this bad?
    /// `mod(x, y)` is `x - y * floor(x / y)`: for y = 0 it divides by zero,
    /// and the result is NaN or undefined.
    ///
    /// ## Example
    /// ```glsl
    /// #version 330
    /// out vec4 color;
    /// void main() {
    ///     float cell = mod(gl_FragCoord.x, floor(gl_PointCoord.x * 4.0));
    ///     color = vec4(vec3(cell), 1.0);
    /// }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 330
    /// out vec4 color;
    /// void main() {
    ///     float cell = mod(gl_FragCoord.x, floor(gl_PointCoord.x * 4.0) + 1.0);
    ///     color = vec4(vec3(cell), 1.0);
    /// }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §8.3 (`mod` returns `x - y * floor(x / y)`), §8.1 (a ratio
    /// whose divisor is 0 is undefined); `rules/numeric.toml`.
    pub static MOD_BY_ZERO = {
        code: "GL1009",
        name: "mod-by-zero",
        category: Correctness,
        stages: None,
        fix: None,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let Some(analysis) = ranges(context, &MOD_BY_ZERO) else {
        return;
    };
    for (name, site) in calls(analysis, &["mod"]) {
        let Some((_, finding)) = judge_row(name, site) else {
            continue;
        };
        let Some(y) = site.operands.get(1) else {
            continue;
        };
        let num = y.at(finding.component);
        let message = if finding.definite {
            "`mod` by zero".to_owned()
        } else {
            "`mod` by a value that may be zero".to_owned()
        };
        let what = format!(
            "the divisor may be 0 ({})",
            describe(y, finding.component, &num)
        );
        let diagnostic = Diagnostic::new(&MOD_BY_ZERO, site.span, message).note(
            "`mod(x, y)` is `x - y * floor(x / y)`: undefined when y is 0 (GLSL 4.60 §8.1, §8.3)",
        );
        let diagnostic = with_chain(context, analysis, diagnostic, &what, &num);
        out.push(diagnostic.help("keep the divisor away from zero (`max(y, 1.0)` for a count)"));
    }
}
