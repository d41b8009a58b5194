//! The flow layer: analyses over the control flow of each function. It sits
//! between `sema` and `lint`, produces data and emits no diagnostics; the
//! rules under `lint/uniformity/` and `lint/cost/` turn its findings into
//! diagnostics, and `glint cost` renders the cost model.

pub mod cost;
pub mod ranges;
pub mod stress;
pub mod tables;
pub mod uniformity;

use std::collections::HashMap;

use glsl_lang::visitor::{Host, Visit, Visitor};

use crate::sema::resolve::node_span;
use crate::syntax::{ast, Span};

/// The jumps inside each loop (nested loops' own `break`s included: a
/// conservative reading of "the loop may exit at different times").
struct Loops {
    stack: Vec<Span>,
    jumps: HashMap<Span, Vec<Span>>,
}

impl Visitor for Loops {
    fn visit_statement(&mut self, statement: &ast::Statement) -> Visit {
        match &statement.content {
            ast::StatementData::Iteration(_) => {
                let span = node_span(statement);
                self.jumps.entry(span).or_default();
                self.stack.push(span);
                // Children are visited by hand so that the stack pops after them.
                if let ast::StatementData::Iteration(iteration) = &statement.content {
                    match &iteration.content {
                        ast::IterationStatementData::While(_, body)
                        | ast::IterationStatementData::DoWhile(body, _)
                        | ast::IterationStatementData::For(_, _, body) => body.visit(self),
                    }
                }
                self.stack.pop();
                return Visit::Parent;
            }
            ast::StatementData::Jump(jump)
                if !matches!(jump.content, ast::JumpStatementData::Continue) =>
            {
                for loop_span in &self.stack {
                    self.jumps
                        .entry(*loop_span)
                        .or_default()
                        .push(node_span(statement));
                }
            }
            _ => {}
        }
        Visit::Children
    }
}

/// For each `if`, `switch` and loop statement (by span) that the uniformity
/// analysis reached: `None` when it cannot diverge, or the cause chain that
/// says why it may. A loop may diverge when its condition may, or when a
/// `break`, `return` or `discard` inside it runs in non-uniform control flow
/// (the loop "runs as long as its slowest invocation"). Statements missing
/// from the map are unknown.
///
/// `analysis` must have been run with its per-statement facts.
pub fn branch_uniformity(
    unit: &ast::TranslationUnit,
    analysis: &uniformity::Analysis,
) -> HashMap<Span, Option<Vec<(Span, String)>>> {
    let facts: HashMap<Span, &uniformity::StatementFact> =
        analysis.statements.iter().map(|f| (f.span, f)).collect();
    let mut loops = Loops {
        stack: Vec::new(),
        jumps: HashMap::new(),
    };
    unit.visit(&mut loops);
    let mut out = HashMap::new();
    for fact in &analysis.statements {
        let Some((name, value)) = fact.values.first() else {
            continue;
        };
        if name != "condition" && name != "selector" {
            continue;
        }
        let mut cause = *value;
        if cause.is_none() {
            // A loop whose exits are non-uniform.
            cause = loops
                .jumps
                .get(&fact.span)
                .into_iter()
                .flatten()
                .find_map(|jump| facts.get(jump).and_then(|f| f.control));
        }
        out.insert(fact.span, cause.map(|c| analysis.chain(c)));
    }
    out
}
