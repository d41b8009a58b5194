use super::{float_format, ranges, with_chain};
use crate::declare_rule;
use crate::flow::ranges::{format_range, SiteKind};
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;

declare_rule! {
    /// ## What it does
    /// Reports a subtraction `a - b` whose operands the range analysis shows
    /// to be close: both ranges are evidence (the specification's bounds of a
    /// built-in input, constants, a `glint: range` annotation), have the same
    /// sign, at least one operand carries the rounding error of an operation
    /// (`cos(x)`, `x * y`), and every difference the ranges allow is smaller
    /// than the operands by at least half the bits of the format (12 of the
    /// 24 of a float, 5 of the 10 `mediump` guarantees). The classic case is
    /// `1.0 - cos(x)` for small x; its help gives the rewrite
    /// `2.0 * sin(x / 2.0) * sin(x / 2.0)`. The analysis keeps no relation
    /// between operands, so `(x + 1.0) - x` is not recognised: what it
    /// reports, it shows.
    ///
    /// ## Why is this bad?
    /// Subtracting close values is exact, but it keeps only the difference of
    /// their rounding errors: an operand rounded to 24 bits whose difference
    /// is 2^-14 of its size leaves about 10 correct bits, and fewer at
    /// `mediump`. `cos(x)` for x near 0 is 1 - x²/2, so `1.0 - cos(x)` loses
    /// everything below x ≈ 3e-4 in a float, and lighting or distance terms
    /// built on it are noise.
    ///
    /// ## Example
    /// ```glsl
    /// #version 330
    /// // glint: range(angle, 0.0, 0.01)
    /// uniform float angle;
    /// out vec4 color;
    /// void main() {
    ///     float sag = 1.0 - cos(angle);
    ///     color = vec4(vec3(sag * 1e4), 1.0);
    /// }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 330
    /// // glint: range(angle, 0.0, 0.01)
    /// uniform float angle;
    /// out vec4 color;
    /// void main() {
    ///     float half_sine = sin(angle / 2.0);
    ///     float sag = 2.0 * half_sine * half_sine;
    ///     color = vec4(vec3(sag * 1e4), 1.0);
    /// }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §4.7.1 (the precision of operations: `a - b` is correctly
    /// rounded, built-ins such as `cos` have an absolute or relative error
    /// bound), §8.1 (`sin`, `cos`); ESSL 3.00 §4.5.1 (the relative precision
    /// of `mediump`, 2^-10); `rules/numeric.toml`.
    pub static CATASTROPHIC_CANCELLATION = {
        code: "GL1013",
        name: "catastrophic-cancellation",
        category: Suspicious,
        stages: None,
        fix: None,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let Some(analysis) = ranges(context, &CATASTROPHIC_CANCELLATION) else {
        return;
    };
    for site in &analysis.sites {
        if site.kind != SiteKind::Subtract {
            continue;
        }
        let (Some(a), Some(b)) = (site.operands.first(), site.operands.get(1)) else {
            continue;
        };
        let Some(format) = float_format(context, site.result.precision) else {
            continue;
        };
        // Significant bits of the format (24 for binary32, 10 for mediump).
        let bits = (-format.relative.log2()).round();
        let threshold = (bits / 2.0).floor();
        let width = a.components.len().max(b.components.len());
        let found = (0..width).find_map(|i| {
            let (x, y, r) = (a.at(i), b.at(i), site.result.at(i));
            if !(x.evidence() && y.evidence()) || !(x.rounded || y.rounded) {
                return None;
            }
            let size = x.lo.abs().max(x.hi.abs()).max(y.lo.abs()).max(y.hi.abs());
            let difference = r.lo.abs().max(r.hi.abs());
            if !size.is_finite() || difference == 0.0 || !difference.is_finite() {
                return None;
            }
            let lost = (size / difference).log2();
            (lost >= threshold).then_some((i, lost, x, y, r))
        });
        let Some((index, lost, x, y, r)) = found else {
            continue;
        };
        let lost = lost.floor().min(bits);
        let message = format!(
            "subtraction of two close values loses about {lost} of the {bits} significant bits"
        );
        let component = if width > 1 {
            format!(" (the `{}` components)", ["x", "y", "z", "w"][index.min(3)])
        } else {
            String::new()
        };
        let shown = |n: &crate::flow::ranges::Num| {
            if n.lo == n.hi {
                crate::flow::ranges::format_number(n.lo)
            } else {
                format!("in {}", format_range(n.lo, n.hi))
            }
        };
        let what = format!(
            "the operands are {} and {}{component}, but their difference is at most {} in magnitude",
            shown(&x),
            shown(&y),
            crate::flow::ranges::format_number(r.lo.abs().max(r.hi.abs()))
        );
        let mut diagnostic = Diagnostic::new(&CATASTROPHIC_CANCELLATION, site.span, message)
            .note("the difference keeps the operands' rounding errors, not their bits: the result has only the bits the operands do not share");
        for (i, label) in ["close to the other operand", "close to the other operand"]
            .iter()
            .enumerate()
        {
            if let Some(span) = site.operand_spans.get(i) {
                diagnostic = diagnostic.label(*span, *label);
            }
        }
        let cause = if y.rounded { y } else { x };
        let diagnostic = with_chain(context, analysis, diagnostic, &what, &cause);
        let left = site
            .operand_spans
            .first()
            .map(|s| context.text_at(*s))
            .unwrap_or("");
        let right = site
            .operand_spans
            .get(1)
            .map(|s| context.text_at(*s))
            .unwrap_or("");
        out.push(diagnostic.help(rewrite_hint(left, right)));
    }
}

/// A rewrite for the known forms, else the general advice.
fn rewrite_hint(left: &str, right: &str) -> String {
    let inner = |text: &str, function: &str| -> Option<String> {
        let rest = text.trim().strip_prefix(function)?.trim_start();
        let body = rest.strip_prefix('(')?.strip_suffix(')')?;
        // One call, not `cos(a) * cos(b)`.
        let mut depth = 0i32;
        for ch in body.chars() {
            match ch {
                '(' => depth += 1,
                ')' => depth -= 1,
                _ => {}
            }
            if depth < 0 {
                return None;
            }
        }
        (depth == 0).then(|| body.trim().to_owned())
    };
    let is_one = matches!(left.trim(), "1.0" | "1." | "1" | "1.0f");
    if let (true, Some(x)) = (is_one, inner(right, "cos")) {
        let simple = x
            .chars()
            .all(|c| c.is_alphanumeric() || c == '_' || c == '.');
        let half = if simple {
            format!("{x} / 2.0")
        } else {
            format!("({x}) / 2.0")
        };
        return format!(
            "rewrite `1.0 - cos({x})` as `2.0 * sin({half}) * sin({half})`, which has no cancellation"
        );
    }
    if let (Some(a), Some(b)) = (inner(left, "sqrt"), inner(right, "sqrt")) {
        return format!(
            "rewrite `sqrt({a}) - sqrt({b})` as `(({a}) - ({b})) / (sqrt({a}) + sqrt({b}))`, which has no cancellation"
        );
    }
    "rewrite the expression so that the close values are not subtracted after rounding (subtract the exact inputs first, or use an identity)".to_owned()
}
