//! Numeric hazards from the value-range analysis (`flow::ranges`): calls of
//! built-ins whose result the specification leaves undefined for some
//! arguments (GLSL 4.60 §8.1–8.5) and divisions, reported only where the
//! analysis has evidence (a range from the specification's input bounds, a
//! literal, a constant, an annotation or the config) that the bad value may
//! occur, or where every value the operand may take is bad. An unknown
//! range is never reported.

pub mod atan_zero_zero;
pub mod catastrophic_cancellation;
pub mod clamp_bounds_reversed;
pub mod division_by_zero;
pub mod exp_overflow;
pub mod interpolated_normal;
pub mod inverse_trig_domain;
pub mod log_sqrt_domain;
pub mod low_precision_overflow;
pub mod mod_by_zero;
pub mod normalize_zero_vector;
pub mod pow_domain;
pub mod smoothstep_edges_reversed;

use crate::flow::ranges::{format_range, Analysis, Num, Site, SiteKind, Value};
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::lint::rule::Rule;
use crate::sema::numeric::{numeric_tables, FormatRow, Precision};

/// The analysis, when the rule is selected for this file: the analysis runs
/// only for the rules that will be shown.
fn ranges<'c>(context: &'c LintContext<'_>, rule: &Rule) -> Option<&'c Analysis> {
    if !context.settings.selection_for(context.path).enabled(rule) {
        return None;
    }
    context.ranges()
}

/// The float format a value of `precision` is computed in: GLSL ES's
/// guaranteed minimum for the shader's version, or binary32 for desktop GLSL
/// (and for an ES value whose precision the analysis does not know: the
/// widest, so that nothing is reported on a guess).
fn float_format(
    context: &LintContext<'_>,
    precision: Option<Precision>,
) -> Option<&'static FormatRow> {
    let es = context.version.is_es();
    let precision = if es {
        precision.unwrap_or(Precision::Highp)
    } else {
        Precision::Highp
    };
    numeric_tables().format(es, context.version.number, precision)
}

/// `16384`, `3.4028235e38`.
fn format_magnitude(x: f64) -> String {
    if x.abs() >= 1e6 {
        format!("{x:.3e}")
    } else if x.abs() >= 100.0 {
        format!("{x:.0}")
    } else {
        crate::flow::ranges::format_number(x)
    }
}

/// The precision's name as the report gives it: `mediump`, or `float` in
/// desktop GLSL, where qualifiers change nothing.
fn format_name(context: &LintContext<'_>, format: &FormatRow) -> String {
    if context.version.is_es() {
        format!("`{}` float", format.precision.keyword())
    } else {
        "float".to_owned()
    }
}

/// The calls of a built-in (by name) the analysis judged.
fn calls<'a>(
    analysis: &'a Analysis,
    names: &'a [&str],
) -> impl Iterator<Item = (&'a str, &'a Site)> {
    analysis
        .sites
        .iter()
        .filter_map(move |site| match &site.kind {
            SiteKind::Call(name) if names.contains(&name.as_str()) => Some((name.as_str(), site)),
            _ => None,
        })
}

/// "`x` is in [0, 1]", with the component named for a vector.
fn describe(value: &Value, index: usize, num: &Num) -> String {
    let range = format_range(num.lo, num.hi);
    if value.components.len() > 1 {
        format!(
            "its `{}` component is in {range}",
            ["x", "y", "z", "w"][index.min(3)]
        )
    } else {
        format!("it is in {range}")
    }
}

/// The cause chain as labels, and a note with the lines it came through.
fn with_chain(
    context: &LintContext<'_>,
    analysis: &Analysis,
    diagnostic: Diagnostic,
    what: &str,
    num: &Num,
) -> Diagnostic {
    let chain = analysis.chain(num.cause);
    let mut diagnostic = diagnostic;
    let mut steps = Vec::new();
    for (span, text) in chain.iter().rev() {
        let line = context
            .sources
            .get(span.file)
            .line_col(span.start as usize)
            .line;
        steps.push(format!("line {line}: {text}"));
    }
    for (span, text) in &chain {
        diagnostic = diagnostic.label(*span, text.clone());
    }
    if steps.is_empty() {
        diagnostic.note(format!("{what}, from the constants in the expression"))
    } else {
        diagnostic.note(format!("{what}: {}", steps.join("; then ")))
    }
}

/// A call whose arguments may fall where the specification leaves the result
/// undefined.
struct Finding {
    /// The component (of a vector call) where it happens.
    component: usize,
    /// Every value the operands may take is bad, not just some.
    definite: bool,
    /// The operand whose range explains it (for the chain).
    operand: usize,
}

/// Judges a call against one of its table's undefined cases.
fn judge(site: &Site, case: &crate::sema::numeric::Undefined) -> Option<Finding> {
    use crate::sema::numeric::Undefined as U;
    let width = site
        .operands
        .iter()
        .map(|v| v.components.len())
        .max()
        .unwrap_or(0);
    let operand = |i: usize| site.operands.get(i);
    for component in 0..width {
        let num = |i: usize| operand(i).map(|v| v.at(component));
        let (some, all, explained) = match *case {
            U::Below { argument, bound } => {
                let x = num(argument)?;
                (x.may_go_below(bound), x.hi < bound, argument)
            }
            U::AtMost { argument, bound } => {
                let x = num(argument)?;
                let positive = bound == 0.0 && x.nonzero && x.lo >= 0.0;
                (
                    x.may_go_below(bound)
                        || (x.lo == bound && x.lo_known && !x.assumed && !positive),
                    x.hi <= bound,
                    argument,
                )
            }
            U::AtLeast { argument, bound } => {
                let x = num(argument)?;
                (
                    x.may_go_above(bound) || (x.hi == bound && x.hi_known && !x.assumed),
                    x.lo >= bound,
                    argument,
                )
            }
            U::MagnitudeAbove { argument, bound } => {
                let x = num(argument)?;
                (
                    x.may_go_below(-bound) || x.may_go_above(bound),
                    x.hi < -bound || x.lo > bound,
                    argument,
                )
            }
            U::Zero { argument } => {
                let x = num(argument)?;
                (x.may_reach_zero(), x.is_zero(), argument)
            }
            U::ZeroLength { .. } => continue,
            U::ZeroAndAtMost {
                arguments: [a, b],
                bound,
            } => {
                let (x, y) = (num(a)?, num(b)?);
                (
                    x.may_reach_zero() && y.lo <= bound && y.lo_known && !y.assumed,
                    x.is_zero() && y.hi <= bound,
                    a,
                )
            }
            U::BothZero { arguments: [a, b] } => {
                let (x, y) = (num(a)?, num(b)?);
                (
                    x.may_reach_zero() && y.may_reach_zero(),
                    x.is_zero() && y.is_zero(),
                    a,
                )
            }
            U::Greater { arguments: [a, b] } => {
                let (x, y) = (num(a)?, num(b)?);
                (
                    x.hi > y.lo && x.hi_known && y.lo_known && !x.assumed && !y.assumed,
                    x.lo > y.hi,
                    a,
                )
            }
            U::NotLess { arguments: [a, b] } => {
                let (x, y) = (num(a)?, num(b)?);
                (
                    x.hi >= y.lo && x.hi_known && y.lo_known && !x.assumed && !y.assumed,
                    x.lo >= y.hi,
                    a,
                )
            }
        };
        if all || some {
            return Some(Finding {
                component,
                definite: all,
                operand: explained,
            });
        }
    }
    None
}

/// The first undefined case of the table's row for `name` that the call may hit.
fn judge_row(name: &str, site: &Site) -> Option<(crate::sema::numeric::Undefined, Finding)> {
    let row = crate::sema::numeric::numeric_tables().function(name)?;
    row.undefined
        .iter()
        .find_map(|case| judge(site, case).map(|finding| (case.clone(), finding)))
}
