//! Rules over the uniformity analysis (`flow::uniformity`): operations that
//! need every invocation that runs together to reach them, reported with the
//! chain of causes that makes control flow non-uniform there.

pub mod divergent_emit;
pub mod divergent_patch_write;
pub mod non_uniform_barrier;
pub mod non_uniform_derivative;
pub mod non_uniform_texture;

use crate::flow::tables::OperationKind;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::lint::rule::Rule;

/// What a rule says about one of its operations.
struct Wording {
    /// The message for a call of the built-in itself, from its name.
    direct: fn(&str) -> String,
    /// The message for a call of a user function that reaches it: (function, built-in).
    through: fn(&str, &str) -> String,
    note: &'static str,
    help: &'static str,
    /// Report the first operation under each non-uniform condition, with the
    /// others as labels (for facts worth knowing once, not per call).
    once_per_branch: bool,
}

/// One diagnostic per operation of `kind` in non-uniform control flow, with
/// the cause chain as labels.
fn report(
    context: &LintContext<'_>,
    rule: &'static Rule,
    kind: OperationKind,
    wording: &Wording,
    out: &mut Vec<Diagnostic>,
) {
    let Some(analysis) = context.uniformity() else {
        return;
    };
    let mut reported: Vec<Diagnostic> = Vec::new();
    let mut branches: Vec<(crate::flow::uniformity::CauseId, usize)> = Vec::new();
    for operation in analysis.non_uniform(kind) {
        let Some(control) = operation.control else {
            continue;
        };
        if wording.once_per_branch {
            if let Some((_, previous)) = branches.iter().find(|(cause, _)| *cause == control) {
                let at = operation.span;
                reported[*previous].labels.insert(
                    0,
                    crate::lint::diagnostic::Label {
                        span: at,
                        message: format!("`{}()` is also called here", operation.name),
                    },
                );
                continue;
            }
            branches.push((control, reported.len()));
        }
        // A call that reaches several such operations is reported once, with a label for each.
        if let (Some((inner, function)), Some(previous)) = (
            &operation.inner,
            reported.iter_mut().find(|d| d.span == operation.span),
        ) {
            previous.labels.insert(
                1,
                crate::lint::diagnostic::Label {
                    span: *inner,
                    message: format!("`{}` is called here, in `{function}`", operation.name),
                },
            );
            continue;
        }
        let diagnostic = match &operation.inner {
            None => Diagnostic::new(rule, operation.span, (wording.direct)(&operation.name)),
            Some((inner, function)) => {
                let callee = operation.callee.as_deref().unwrap_or(function.as_str());
                Diagnostic::new(
                    rule,
                    operation.span,
                    (wording.through)(callee, &operation.name),
                )
                .label(
                    *inner,
                    format!("`{}` is called here, in `{function}`", operation.name),
                )
            }
        };
        let mut diagnostic = match operation.condition {
            Some(condition) => diagnostic.label(
                condition,
                "control flow here depends on a parameter".to_owned(),
            ),
            None => diagnostic,
        };
        for (span, text) in analysis.chain(control) {
            diagnostic = diagnostic.label(span, text);
        }
        reported.push(diagnostic.note(wording.note).help(wording.help));
    }
    out.extend(reported);
}
