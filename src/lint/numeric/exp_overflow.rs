use super::{calls, float_format, format_magnitude, format_name, ranges, with_chain};
use crate::declare_rule;
use crate::flow::ranges::format_range;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;

declare_rule! {
    /// ## What it does
    /// Reports `exp(x)`, `exp2(x)` and `pow(x, y)` whose result, by the range
    /// analysis, may exceed the largest value of the float format it is
    /// computed in: IEEE 754 binary32 in desktop GLSL (about 3.4e38, reached
    /// by `exp(88.8)`), and in GLSL ES the range the result's precision is
    /// guaranteed to hold (`mediump`: ±2^14, reached by `exp(9.71)`). The
    /// arguments' ranges must come from the specification's bounds of a
    /// built-in input, from constants or from a `glint: range` annotation: an
    /// argument whose range glint does not know is never reported.
    ///
    /// ## Why is this bad?
    /// A result past the format's largest value is infinity in IEEE 754
    /// arithmetic (GLSL 4.60 §4.7.1), and a `mediump` value beyond ±2^14 is
    /// not guaranteed at all (ESSL 3.00 §4.5.1): on GPUs that store `mediump`
    /// as 16-bit floats it becomes infinity past 65504. The infinity then
    /// turns into NaN at the next `0 * inf` or `inf - inf` (a tone-mapping
    /// division, a `mix`), and shows as black or white pixels.
    ///
    /// ## Example
    /// ```glsl
    /// #version 300 es
    /// precision mediump float;
    /// // glint: range(exposure, 0.0, 12.0)
    /// uniform float exposure;
    /// out vec4 color;
    /// void main() {
    ///     float gain = exp(exposure);
    ///     color = vec4(vec3(gain / (1.0 + gain)), 1.0);
    /// }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 300 es
    /// precision mediump float;
    /// // glint: range(exposure, 0.0, 12.0)
    /// uniform float exposure;
    /// out vec4 color;
    /// void main() {
    ///     // gain / (1 + gain) without the large intermediate.
    ///     float shaded = 1.0 / (1.0 + exp(-exposure));
    ///     color = vec4(vec3(shaded), 1.0);
    /// }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §8.2 (`exp`, `exp2`, `pow`), §4.7.1 (binary32 range and
    /// infinities); ESSL 1.00 §4.5.2 and ESSL 3.00 §4.5.1 (the minimum
    /// ranges of `highp`, `mediump` and `lowp`); `rules/numeric.toml`.
    pub static EXP_OVERFLOW = {
        code: "GL1010",
        name: "exp-overflow",
        category: Correctness,
        stages: None,
        fix: None,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let Some(analysis) = ranges(context, &EXP_OVERFLOW) else {
        return;
    };
    for (name, site) in calls(analysis, &["exp", "exp2", "pow"]) {
        let Some(format) = float_format(context, site.result.precision) else {
            continue;
        };
        let found =
            site.result.components.iter().enumerate().find(|(_, c)| {
                !c.assumed && ((c.hi > format.max && c.hi_known) || c.lo > format.max)
            });
        let Some((index, result)) = found else {
            continue;
        };
        // The argument that drives it: the exponent of `pow` when its range is evidence.
        let operand = if name == "pow" && site.operands.get(1).is_some_and(|y| y.at(index).known())
        {
            1
        } else {
            0
        };
        let Some(argument) = site.operands.get(operand) else {
            continue;
        };
        let num = argument.at(index);
        let definite = result.lo > format.max;
        let shown = format_name(context, format);
        let message = if definite {
            format!("`{name}` overflows the largest {shown}")
        } else {
            format!("`{name}` may overflow the largest {shown}")
        };
        let what = format!(
            "the result reaches {} ({}), past {} ({})",
            format_magnitude(result.hi),
            match name {
                "pow" if operand == 1 => format!("the exponent {}", describe_bare(argument, index)),
                "pow" => format!("the base {}", describe_bare(argument, index)),
                _ => format!("the argument {}", describe_bare(argument, index)),
            },
            format_magnitude(format.max),
            format.spec.split(" (").next().unwrap_or(&format.spec),
        );
        let diagnostic = Diagnostic::new(&EXP_OVERFLOW, site.span, message)
            .note("a float result past the format's largest value is infinity, which turns into NaN in later arithmetic");
        let diagnostic = with_chain(context, analysis, diagnostic, &what, &num);
        out.push(diagnostic.help(
            "bound the argument (`min(x, limit)`), or rewrite the expression so that the large intermediate cancels (`1.0 / (1.0 + exp(-x))` for `e / (1.0 + e)`)",
        ));
    }
}

/// "is in [0, 12]" (with the component for a vector).
fn describe_bare(value: &crate::flow::ranges::Value, index: usize) -> String {
    let num = value.at(index);
    if value.components.len() > 1 {
        format!(
            "has its `{}` component in {}",
            ["x", "y", "z", "w"][index.min(3)],
            format_range(num.lo, num.hi)
        )
    } else {
        format!("is in {}", format_range(num.lo, num.hi))
    }
}
