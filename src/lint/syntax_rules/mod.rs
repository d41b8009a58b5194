//! Rules that turn the syntax layer's findings into diagnostics.

pub mod byte_order_mark;
pub mod include_cycle;
pub mod include_not_found;
pub mod include_outside_roots;
pub mod invalid_encoding;
pub mod invalid_macro_definition;
pub mod misplaced_pragma;
pub mod preprocessor_error;
pub mod syntax_error;

use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::lint::rule::Rule;
use crate::syntax::parse::SyntaxErrorKind;

/// Reports every syntax error of `kinds` under `rule`.
fn report_syntax_errors(
    context: &LintContext<'_>,
    out: &mut Vec<Diagnostic>,
    rule: &'static Rule,
    kinds: &[SyntaxErrorKind],
    help: Option<&str>,
) {
    for error in context
        .parse
        .errors
        .iter()
        .filter(|e| kinds.contains(&e.kind))
    {
        let mut diagnostic = Diagnostic::new(rule, error.span, error.message.clone());
        for note in &error.notes {
            diagnostic = diagnostic.note(note.clone());
        }
        if let Some(help) = help {
            diagnostic = diagnostic.help(help);
        }
        out.push(diagnostic);
    }
}
