use super::{calls, describe, judge_row, ranges, with_chain};
use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::sema::numeric::Undefined;

declare_rule! {
    /// ## What it does
    /// Reports `sqrt(x)` with `x` that may be negative, and `inversesqrt(x)`,
    /// `log(x)` or `log2(x)` with `x` that may be zero or negative, where the
    /// range analysis has evidence for it (the specification's bounds of a
    /// built-in input, constants, `max(x, 0.0)`, a `glint: range`
    /// annotation), or where every value `x` may take is outside the domain.
    /// An argument whose range glint does not know is never reported.
    ///
    /// ## Why is this bad?
    /// The specification leaves these results undefined there; GPUs return
    /// NaN or infinity, which spreads into the output.
    ///
    /// ## Example
    /// ```glsl
    /// #version 330
    /// uniform float exposure;
    /// out vec4 color;
    /// void main() {
    ///     float e = log2(max(exposure, 0.0));
    ///     color = vec4(vec3(e), 1.0);
    /// }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 330
    /// uniform float exposure;
    /// out vec4 color;
    /// void main() {
    ///     float e = log2(max(exposure, 1e-6));
    ///     color = vec4(vec3(e), 1.0);
    /// }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §8.2: `sqrt` is undefined if x < 0; `inversesqrt`, `log` and
    /// `log2` if x ≤ 0; `rules/numeric.toml`.
    pub static LOG_SQRT_DOMAIN = {
        code: "GL1004",
        name: "log-sqrt-domain",
        category: Correctness,
        stages: None,
        fix: None,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let Some(analysis) = ranges(context, &LOG_SQRT_DOMAIN) else {
        return;
    };
    for (name, site) in calls(analysis, &["sqrt", "inversesqrt", "log", "log2"]) {
        let Some((case, finding)) = judge_row(name, site) else {
            continue;
        };
        let Some(x) = site.operands.get(finding.operand) else {
            continue;
        };
        let num = x.at(finding.component);
        let (bad, domain) = match case {
            Undefined::Below { .. } => ("negative", "x < 0"),
            _ => ("zero or negative", "x <= 0"),
        };
        let message = if finding.definite {
            format!("`{name}` of a value that is always {bad}")
        } else {
            format!("`{name}` of a value that may be {bad}")
        };
        let what = format!(
            "the argument may be {bad} ({})",
            describe(x, finding.component, &num)
        );
        let diagnostic = Diagnostic::new(&LOG_SQRT_DOMAIN, site.span, message).note(format!(
            "the specification leaves `{name}(x)` undefined for {domain} (GLSL 4.60 §8.2); GPUs return NaN or infinity"
        ));
        let diagnostic = with_chain(context, analysis, diagnostic, &what, &num);
        let help = match case {
            Undefined::Below { .. } => format!("clamp the argument first: `{name}(max(x, 0.0))`"),
            _ => format!("keep the argument positive: `{name}(max(x, 1e-6))`"),
        };
        out.push(diagnostic.help(help));
    }
}
