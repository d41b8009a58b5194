use super::{describe, ranges, with_chain};
use crate::declare_rule;
use crate::flow::ranges::SiteKind;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;

declare_rule! {
    /// ## What it does
    /// Reports a division (`a / b` or `a /= b`) whose divisor's range
    /// contains 0: the range analysis shows the divisor may be zero, from the
    /// specification's bounds of a built-in input, from constants, from a
    /// `max(x, 0.0)`-style bound, or from a `glint: range` annotation. A
    /// divisor whose range glint does not know is never reported, and a test
    /// such as `if (len > 0.0)` before the division is taken into account.
    ///
    /// ## Why is this bad?
    /// A float division by zero gives infinity or NaN (GLSL 4.60 §4.7.1
    /// bounds the error of `a / b` only for |b| in [2^-126, 2^126]); an
    /// integer division by zero is undefined. Either spreads into the output
    /// as black, white or flickering pixels.
    ///
    /// ## Example
    /// ```glsl
    /// #version 330
    /// out vec4 color;
    /// void main() {
    ///     float r = length(gl_PointCoord - vec2(0.5));
    ///     color = vec4(vec3(0.1 / r), 1.0);
    /// }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 330
    /// out vec4 color;
    /// void main() {
    ///     float r = length(gl_PointCoord - vec2(0.5));
    ///     color = vec4(vec3(0.1 / max(r, 1e-4)), 1.0);
    /// }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §4.7.1 (the precision of `a / b`), §5.9 (operators), §8.1
    /// (a ratio whose divisor is 0 is undefined).
    pub static DIVISION_BY_ZERO = {
        code: "GL1002",
        name: "division-by-zero",
        category: Correctness,
        stages: None,
        fix: None,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let Some(analysis) = ranges(context, &DIVISION_BY_ZERO) else {
        return;
    };
    for site in &analysis.sites {
        if site.kind != SiteKind::Divide {
            continue;
        }
        let Some(divisor) = site.operands.get(1) else {
            continue;
        };
        let found = divisor
            .components
            .iter()
            .enumerate()
            .find(|(_, c)| c.may_reach_zero() || c.is_zero());
        let Some((index, num)) = found else {
            continue;
        };
        let message = if num.is_zero() {
            "division by zero".to_owned()
        } else {
            "division by a value that may be zero".to_owned()
        };
        let what = format!("the divisor may be 0 ({})", describe(divisor, index, num));
        let mut diagnostic = Diagnostic::new(&DIVISION_BY_ZERO, site.span, message)
            .note("a float division by zero gives infinity or NaN; an integer one is undefined");
        if let Some(span) = site.operand_spans.get(1) {
            diagnostic = diagnostic.label(*span, "the divisor");
        }
        let diagnostic = with_chain(context, analysis, diagnostic, &what, num);
        out.push(
            diagnostic.help(
                "bound the divisor away from zero (`max(x, 1e-4)`), or test it before dividing",
            ),
        );
    }
}
