//! Rules that report what expression typing (`sema::typecheck`) found.

pub mod argument_storage;
pub mod block_array_index;
pub mod constant_argument;
pub mod fragment_output_index;
pub mod index_out_of_range;
pub mod invalid_array_size;
pub mod invalid_constructor;
pub mod invalid_member;
pub mod invalid_operands;
pub mod invalid_switch;
pub mod lossy_conversion;
pub mod memory_access;
pub mod no_matching_overload;
pub mod non_constant_initializer;
pub mod opaque_array_index;
pub mod read_only_assignment;
pub mod type_mismatch;
pub mod unsized_array_use;

use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::lint::rule::Rule;
use crate::sema::typecheck::ProblemKind;

fn report(
    context: &LintContext<'_>,
    out: &mut Vec<Diagnostic>,
    rule: &'static Rule,
    kind: ProblemKind,
    help: &str,
) {
    for problem in context.type_problems.iter().filter(|p| p.kind == kind) {
        let mut diagnostic = Diagnostic::new(rule, problem.span, problem.message.clone());
        if let Some((span, why)) = &problem.label {
            diagnostic = diagnostic.label(*span, why.clone());
        }
        if let Some(note) = &problem.note {
            diagnostic = diagnostic.note(note.clone());
        }
        out.push(diagnostic.help(help));
    }
}
