use super::{calls, describe, judge_row, ranges, with_chain};
use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;

declare_rule! {
    /// ## What it does
    /// Reports `atan(y, x)` where `y` and `x` may both be 0, as the range
    /// analysis shows from the specification's bounds of a built-in input,
    /// constants or a `glint: range` annotation (`atan(p.y, p.x)` of
    /// `p = gl_PointCoord - 0.5`, at the centre of the point). Arguments
    /// whose ranges glint does not know are never reported.
    ///
    /// ## Why is this bad?
    /// The specification leaves `atan(0, 0)` undefined: the angle of the
    /// zero vector has no meaning, and GPUs return 0, π or NaN.
    ///
    /// ## Example
    /// ```glsl
    /// #version 330
    /// out vec4 color;
    /// void main() {
    ///     vec2 p = gl_PointCoord - vec2(0.5);
    ///     float angle = atan(p.y, p.x);
    ///     color = vec4(vec3(angle), 1.0);
    /// }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 330
    /// out vec4 color;
    /// void main() {
    ///     vec2 p = gl_PointCoord - vec2(0.5);
    ///     float angle = 0.0;
    ///     if (abs(p.x) > 0.0) {
    ///         angle = atan(p.y, p.x);
    ///     }
    ///     color = vec4(vec3(angle), 1.0);
    /// }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §8.1 (`atan(y, x)`: results are undefined if x and y are
    /// both 0); `rules/numeric.toml`.
    pub static ATAN_ZERO_ZERO = {
        code: "GL1006",
        name: "atan-zero-zero",
        category: Correctness,
        stages: None,
        fix: None,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let Some(analysis) = ranges(context, &ATAN_ZERO_ZERO) else {
        return;
    };
    for (name, site) in calls(analysis, &["atan"]) {
        if site.operands.len() != 2 {
            continue;
        }
        let Some((_, finding)) = judge_row(name, site) else {
            continue;
        };
        let y = &site.operands[0];
        let num = y.at(finding.component);
        let message = if finding.definite {
            "`atan(y, x)` with both arguments 0".to_owned()
        } else {
            "`atan(y, x)` with arguments that may both be 0".to_owned()
        };
        let what = format!(
            "both arguments may be 0 (for `y`, {})",
            describe(y, finding.component, &num)
        );
        let diagnostic = Diagnostic::new(&ATAN_ZERO_ZERO, site.span, message).note(
            "the specification leaves `atan(0.0, 0.0)` undefined (GLSL 4.60 §8.1): GPUs return 0, pi or NaN",
        );
        let diagnostic = with_chain(context, analysis, diagnostic, &what, &num);
        out.push(diagnostic.help(
            "give the zero vector its own angle: test `x` or `y` (or the length) before calling `atan`",
        ));
    }
}
