use super::{calls, judge_row, ranges};
use crate::declare_rule;
use crate::flow::ranges::format_range;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;

declare_rule! {
    /// ## What it does
    /// Reports `smoothstep(edge0, edge1, x)` where `edge0` may be greater
    /// than or equal to `edge1`: the edges are constants in the wrong order
    /// (`smoothstep(1.0, 0.0, x)` for a falling edge), or their ranges, which
    /// the range analysis knows from constants or `glint: range`
    /// annotations, overlap. Edges whose ranges glint does not know are
    /// never reported.
    ///
    /// ## Why is this bad?
    /// The specification leaves the result undefined if edge0 ≥ edge1. Many
    /// GPUs evaluate the Hermite formula anyway and give the mirrored curve,
    /// but others (and shader translators) may not, and equal edges divide
    /// by zero.
    ///
    /// ## Example
    /// ```glsl
    /// #version 330
    /// in float dist;
    /// out vec4 color;
    /// void main() {
    ///     float fade = smoothstep(1.0, 0.8, dist);
    ///     color = vec4(vec3(fade), 1.0);
    /// }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 330
    /// in float dist;
    /// out vec4 color;
    /// void main() {
    ///     float fade = 1.0 - smoothstep(0.8, 1.0, dist);
    ///     color = vec4(vec3(fade), 1.0);
    /// }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §8.3 (`smoothstep`: results are undefined if edge0 ≥
    /// edge1); `rules/numeric.toml`.
    pub static SMOOTHSTEP_EDGES_REVERSED = {
        code: "GL1007",
        name: "smoothstep-edges-reversed",
        category: Correctness,
        stages: None,
        fix: None,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let Some(analysis) = ranges(context, &SMOOTHSTEP_EDGES_REVERSED) else {
        return;
    };
    for (name, site) in calls(analysis, &["smoothstep"]) {
        let Some((_, finding)) = judge_row(name, site) else {
            continue;
        };
        let (Some(edge0), Some(edge1)) = (site.operands.first(), site.operands.get(1)) else {
            continue;
        };
        let (a, b) = (edge0.at(finding.component), edge1.at(finding.component));
        let message = if finding.definite {
            "`smoothstep` with `edge0` not below `edge1`".to_owned()
        } else {
            "`smoothstep` with `edge0` that may not be below `edge1`".to_owned()
        };
        let mut diagnostic = Diagnostic::new(&SMOOTHSTEP_EDGES_REVERSED, site.span, message)
            .note(format!(
                "`edge0` is in {} and `edge1` in {}; the result is undefined if edge0 >= edge1 (GLSL 4.60 §8.3)",
                format_range(a.lo, a.hi),
                format_range(b.lo, b.hi)
            ));
        for (span, text) in analysis
            .chain(a.cause)
            .into_iter()
            .chain(analysis.chain(b.cause))
        {
            diagnostic = diagnostic.label(span, text);
        }
        out.push(diagnostic.help(
            "for a falling edge, swap the edges and subtract: `1.0 - smoothstep(edge1, edge0, x)`",
        ));
    }
}
