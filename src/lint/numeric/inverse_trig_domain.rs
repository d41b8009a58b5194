use super::{calls, describe, judge_row, ranges, with_chain};
use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;

declare_rule! {
    /// ## What it does
    /// Reports `asin(x)` or `acos(x)` where `x` may lie outside [-1, 1]. The
    /// classic case is `acos(dot(a, b))` of two normalised vectors: in exact
    /// arithmetic the dot product is in [-1, 1], but rounding can take it to
    /// 1.0000001 for nearly parallel vectors. Other arguments are reported
    /// when the range analysis has evidence that they may leave [-1, 1], or
    /// when they always do; an argument whose range glint does not know is
    /// never reported.
    ///
    /// ## Why is this bad?
    /// The specification leaves `asin` and `acos` undefined for |x| > 1;
    /// GPUs return NaN, which turns the pixels where the vectors are nearly
    /// parallel (the highlight, the view-aligned silhouette) black.
    ///
    /// ## Example
    /// ```glsl
    /// #version 330
    /// in vec3 normal;
    /// in vec3 toLight;
    /// out vec4 color;
    /// void main() {
    ///     float angle = acos(dot(normalize(normal), normalize(toLight)));
    ///     color = vec4(vec3(angle), 1.0);
    /// }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 330
    /// in vec3 normal;
    /// in vec3 toLight;
    /// out vec4 color;
    /// void main() {
    ///     float angle = acos(clamp(dot(normalize(normal), normalize(toLight)), -1.0, 1.0));
    ///     color = vec4(vec3(angle), 1.0);
    /// }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §8.1 (`asin` and `acos` are undefined if |x| > 1), §4.7.1
    /// (the rounding of `a * b` and `a + b`); `rules/numeric.toml`.
    pub static INVERSE_TRIG_DOMAIN = {
        code: "GL1005",
        name: "inverse-trig-domain",
        category: Correctness,
        stages: None,
        fix: None,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let Some(analysis) = ranges(context, &INVERSE_TRIG_DOMAIN) else {
        return;
    };
    for (name, site) in calls(analysis, &["asin", "acos"]) {
        let Some(x) = site.operands.first() else {
            continue;
        };
        if x.components.iter().any(|c| c.unit_dot) {
            let diagnostic = Diagnostic::new(
                &INVERSE_TRIG_DOMAIN,
                site.span,
                format!("`{name}` of the dot product of two normalised vectors"),
            )
            .note(format!(
                "the dot product is in [-1, 1] only in exact arithmetic: rounding can take it past 1 for nearly parallel vectors, and `{name}` is undefined for |x| > 1 (GLSL 4.60 §8.1)"
            ));
            let diagnostic = match site.operand_spans.first() {
                Some(span) => diagnostic.label(*span, "the dot product of two normalised vectors"),
                None => diagnostic,
            };
            let diagnostic = diagnostic.note("both vectors are results of `normalize`");
            out.push(diagnostic.help(format!(
                "clamp the dot product: `{name}(clamp(dot(a, b), -1.0, 1.0))`"
            )));
            continue;
        }
        let Some((_, finding)) = judge_row(name, site) else {
            continue;
        };
        let num = x.at(finding.component);
        let message = if finding.definite {
            format!("`{name}` of a value that is always outside [-1, 1]")
        } else {
            format!("`{name}` of a value that may be outside [-1, 1]")
        };
        let what = format!(
            "the argument may leave [-1, 1] ({})",
            describe(x, finding.component, &num)
        );
        let diagnostic = Diagnostic::new(&INVERSE_TRIG_DOMAIN, site.span, message).note(format!(
            "`{name}` is undefined for |x| > 1 (GLSL 4.60 §8.1); GPUs return NaN"
        ));
        let diagnostic = with_chain(context, analysis, diagnostic, &what, &num);
        out.push(diagnostic.help(format!("clamp the argument: `{name}(clamp(x, -1.0, 1.0))`")));
    }
}
