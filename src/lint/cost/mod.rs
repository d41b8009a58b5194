//! The cost rules: where divergence makes a shader pay for both sides of a
//! branch, read from the cost model and the uniformity analysis (`flow`).

pub mod costly_divergence;
pub mod divergent_loop_exit;
pub mod nested_divergence;

use crate::lint::diagnostic::Diagnostic;
use crate::syntax::Span;

/// The cause chain of a branch that may diverge (empty when none is recorded).
pub fn chain_of(
    costing: &crate::lint::context::Costing,
    branch: &crate::flow::cost::Branch,
) -> Vec<(Span, String)> {
    costing
        .uniformity
        .get(&branch.node)
        .cloned()
        .flatten()
        .unwrap_or_default()
}

/// Adds a cause chain as labels, the first step "control flow depends on
/// a possibly non-uniform value" at the condition.
pub fn with_causes(
    mut diagnostic: Diagnostic,
    condition: Option<Span>,
    chain: &[(Span, String)],
) -> Diagnostic {
    if let Some(condition) = condition {
        diagnostic = diagnostic.label(
            condition,
            "control flow depends on a possibly non-uniform value",
        );
    }
    for (span, text) in chain.iter().take(4) {
        if Some(*span) != condition {
            diagnostic = diagnostic.label(*span, text.clone());
        }
    }
    diagnostic
}
