use super::{float_format, format_magnitude, ranges, with_chain};
use crate::declare_rule;
use crate::flow::ranges::{format_range, Num, Site, SiteKind};
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::sema::numeric::Precision;

declare_rule! {
    /// ## What it does
    /// In GLSL ES, reports an operation computed at `mediump` or `lowp`
    /// precision (the highest precision of its operands, ESSL 3.00 §4.5.3)
    /// whose result, by the range analysis, may exceed the range that
    /// precision is guaranteed to hold: ±2^14 for `mediump`, ±2 for `lowp`.
    /// For `length` and `distance` it also reports a squared length past the
    /// range, since they are defined as the square root of a sum of squares
    /// (`length` of pixel coordinates overflows from about 128 pixels). The
    /// ranges must come from the specification's bounds of a built-in input,
    /// from constants, or from a `glint: range` annotation (the viewport:
    /// `// glint: range(gl_FragCoord.xy, 0.0, 1920.0)`); a value whose range
    /// glint does not know is never reported, and only the first operation
    /// of a chain that overflows is. `exp`, `exp2` and `pow` are left to
    /// `exp-overflow`.
    ///
    /// ## Why is this bad?
    /// GLSL ES guarantees a `mediump` float only in (-2^14, 2^14) and a `lowp`
    /// float only in (-2, 2). Desktop GPUs compute both in 32 bits, so the
    /// shader works there; mobile GPUs store `mediump` as 16-bit floats and
    /// give infinity past 65504 (or clamp, or wrap on some `lowp`
    /// implementations), so the same shader shows black or white pixels on
    /// phones only.
    ///
    /// ## Example
    /// ```glsl
    /// #version 300 es
    /// precision mediump float;
    /// // glint: range(gl_FragCoord.xy, 0.0, 1920.0)
    /// out vec4 color;
    /// void main() {
    ///     mediump vec2 pixel = gl_FragCoord.xy;
    ///     float r = length(pixel);
    ///     color = vec4(vec3(r / 1920.0), 1.0);
    /// }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 300 es
    /// precision mediump float;
    /// // glint: range(gl_FragCoord.xy, 0.0, 1920.0)
    /// out vec4 color;
    /// void main() {
    ///     highp vec2 pixel = gl_FragCoord.xy;
    ///     highp float r = length(pixel);
    ///     color = vec4(vec3(r / 1920.0), 1.0);
    /// }
    /// ```
    ///
    /// ## References
    /// ESSL 3.00 §4.5.1 (the minimum ranges of `mediump` and `lowp`), §4.5.3
    /// (the precision of an operation is the highest of its operands'), §8.5
    /// (`length` returns the square root of the sum of squares); ESSL 1.00
    /// §4.5.2; `rules/numeric.toml`.
    pub static LOW_PRECISION_OVERFLOW = {
        code: "GL1012",
        name: "low-precision-overflow",
        category: Portability,
        stages: None,
        fix: None,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    if !context.version.is_es() {
        return;
    }
    let Some(analysis) = ranges(context, &LOW_PRECISION_OVERFLOW) else {
        return;
    };
    for site in &analysis.sites {
        let what = match &site.kind {
            SiteKind::Operation(op) => format!("`{op}`"),
            SiteKind::Call(name) if !matches!(name.as_str(), "exp" | "exp2" | "pow") => {
                format!("`{name}`")
            }
            _ => continue,
        };
        let Some(precision @ (Precision::Mediump | Precision::Lowp)) = site.result.precision else {
            continue;
        };
        let Some(format) = float_format(context, Some(precision)) else {
            continue;
        };
        let limit = format.max;
        // Reported where the chain starts: not when an operand of this
        // precision (not a literal, not a `highp` value) is already past the limit.
        if site
            .operands
            .iter()
            .filter(|v| v.precision.is_some_and(|p| p <= precision))
            .flat_map(|v| v.components.iter())
            .any(|c| past(c, limit))
        {
            continue;
        }
        let keyword = precision.keyword();
        let section = format.spec.split(" (").next().unwrap_or(&format.spec);
        let found = site
            .result
            .components
            .iter()
            .enumerate()
            .find(|(_, c)| past(c, limit));
        let (message, note, num) = if let Some((index, num)) = found {
            let component = if site.result.components.len() > 1 {
                format!(" (its `{}` component)", ["x", "y", "z", "w"][index.min(3)])
            } else {
                String::new()
            };
            (
                format!(
                    "{what} at `{keyword}` may exceed the range `{keyword}` guarantees (±{})",
                    format_magnitude(limit)
                ),
                format!(
                    "the result{component} is in {}, past ±{} ({section})",
                    format_range(num.lo, num.hi),
                    format_magnitude(limit)
                ),
                *num,
            )
        } else if let Some(num) = squared_length_past(site, limit) {
            (
                format!(
                    "{what} at `{keyword}` may overflow: its sum of squares exceeds the range `{keyword}` guarantees (±{})",
                    format_magnitude(limit)
                ),
                format!(
                    "the length is in {}, so its square reaches {}, past ±{} ({section})",
                    format_range(num.lo, num.hi),
                    format_magnitude(num.hi * num.hi),
                    format_magnitude(limit)
                ),
                num,
            )
        } else {
            continue;
        };
        let diagnostic = Diagnostic::new(&LOW_PRECISION_OVERFLOW, site.span, message).note(
            "GPUs that store `mediump` as 16-bit floats give infinity past 65504; desktop GPUs compute it in 32 bits, so the overflow shows only on mobile",
        );
        // The operand with a cause explains the range best.
        let cause_num = site
            .operands
            .iter()
            .flat_map(|v| v.components.iter())
            .find(|c| c.cause.is_some() && c.known())
            .copied()
            .unwrap_or(num);
        let diagnostic = with_chain(context, analysis, diagnostic, &note, &cause_num);
        out.push(diagnostic.help(format!(
            "declare the values `highp`, or scale them into the `{keyword}` range before the operation (for pixel coordinates: divide by the resolution first)"
        )));
    }
}

/// A bound that is evidence lies past `±limit`, or every value does.
fn past(c: &Num, limit: f64) -> bool {
    !c.assumed
        && ((c.hi > limit && c.hi_known)
            || (c.lo < -limit && c.lo_known)
            || c.lo > limit
            || c.hi < -limit)
}

/// For `length` and `distance`: the result, when its square passes the limit.
fn squared_length_past(site: &Site, limit: f64) -> Option<Num> {
    let SiteKind::Call(name) = &site.kind else {
        return None;
    };
    if !matches!(name.as_str(), "length" | "distance") {
        return None;
    }
    let num = site.result.at(0);
    (!num.assumed && num.hi_known && num.hi.is_finite() && num.hi * num.hi > limit).then_some(num)
}
