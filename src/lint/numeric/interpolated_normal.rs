use super::{calls, ranges};
use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::sema::numeric::numeric_tables;

declare_rule! {
    /// ## What it does
    /// Reports a fragment shader input (`in` or `varying`, a `vec3`, not
    /// `flat`) that is used as if it had length 1 without being normalised
    /// after interpolation: passed as the normal of `reflect` or `refract`,
    /// whose results the specification defines only for normalised vectors,
    /// or taken in a `dot` product with a normalised vector, which reads it as
    /// a cosine. Only the input as read is judged; once it goes through
    /// `normalize` (or any other arithmetic) it is not reported.
    ///
    /// ## Why is this bad?
    /// The rasterizer interpolates each component linearly across the
    /// primitive. Between two unit normals that differ, the interpolated
    /// vector is a chord, shorter than 1 (by 1 - cos(θ/2) for an angle θ
    /// between them): even when the vertex shader normalised it, the
    /// fragment shader receives a shorter vector. `dot(n, l)` is then a
    /// cosine times that length, so diffuse and specular terms darken towards
    /// the middle of each triangle (Gouraud-like banding on coarse meshes),
    /// and `reflect(I, N)` gives a direction of the wrong length and angle.
    ///
    /// ## Example
    /// ```glsl
    /// #version 330
    /// in vec3 normal;
    /// in vec3 toLight;
    /// out vec4 color;
    /// void main() {
    ///     float diffuse = max(dot(normal, normalize(toLight)), 0.0);
    ///     color = vec4(vec3(diffuse), 1.0);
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
    ///     vec3 n = normalize(normal);
    ///     float diffuse = max(dot(n, normalize(toLight)), 0.0);
    ///     color = vec4(vec3(diffuse), 1.0);
    /// }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §8.5 (`reflect`: "N must already be normalized in order to
    /// achieve the desired result"; `refract`: "the input parameters for the
    /// incident vector I and the surface normal N must already be
    /// normalized"), §4.5 (interpolation qualifiers: `smooth` inputs are
    /// interpolated in a perspective-correct manner); `rules/numeric.toml`.
    pub static INTERPOLATED_NORMAL = {
        code: "GL1011",
        name: "normal-not-renormalized",
        category: Suspicious,
        stages: Some(&[crate::syntax::stage::Stage::Fragment]),
        fix: None,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let Some(analysis) = ranges(context, &INTERPOLATED_NORMAL) else {
        return;
    };
    let tables = numeric_tables();
    for (name, site) in calls(analysis, &["reflect", "refract", "dot"]) {
        // The operand read as a unit vector, and why.
        let found = if name == "dot" {
            let [a, b] = [site.operands.first(), site.operands.get(1)];
            match (a, b) {
                (Some(a), Some(b)) if a.interpolated.is_some() && b.unit => Some((0, "cosine")),
                (Some(a), Some(b)) if b.interpolated.is_some() && a.unit => Some((1, "cosine")),
                _ => None,
            }
        } else {
            tables.function(name).and_then(|row| {
                row.unit_arguments
                    .iter()
                    .copied()
                    .find(|&i| {
                        site.operands
                            .get(i)
                            .is_some_and(|v| v.interpolated.is_some())
                    })
                    .map(|i| (i, "normal"))
            })
        };
        let Some((index, role)) = found else {
            continue;
        };
        let (Some(operand), Some(span)) = (site.operands.get(index), site.operand_spans.get(index))
        else {
            continue;
        };
        let text = context.text_at(*span);
        let shown = if text.is_empty() || text.len() > 40 {
            "the input".to_owned()
        } else {
            format!("`{text}`")
        };
        let message = match role {
            "cosine" => format!(
                "{shown} is interpolated and not normalised, but its `dot` with a unit vector is used as a cosine"
            ),
            _ => format!(
                "{shown} is interpolated and not normalised, but `{name}` expects a normalised vector"
            ),
        };
        let mut diagnostic = Diagnostic::new(&INTERPOLATED_NORMAL, site.span, message)
            .label(*span, "interpolated, not normalised")
            .note("interpolating unit vectors across a primitive gives vectors shorter than 1, even when the previous stage normalised them");
        if let Some(cause) = operand.interpolated {
            for (cause_span, cause_text) in analysis.chain(Some(cause)) {
                let line = context
                    .sources
                    .get(cause_span.file)
                    .line_col(cause_span.start as usize)
                    .line;
                diagnostic = diagnostic
                    .label(cause_span, cause_text.clone())
                    .note(format!("line {line}: {cause_text}"));
            }
        }
        let help = if text.is_empty() || text.len() > 40 {
            "normalise the input in the fragment shader, after interpolation (`normalize(n)`)"
                .to_owned()
        } else {
            format!("normalise it after interpolation: `normalize({text})`")
        };
        out.push(diagnostic.help(help));
    }
}
