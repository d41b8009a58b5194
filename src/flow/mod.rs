//! The flow layer: analyses over the control flow of each function. It sits
//! between `sema` and `lint`, produces data and emits no diagnostics; the
//! rules under `lint/uniformity/` and `lint/cost/` turn its findings into
//! diagnostics, and `glint cost` renders the cost model.

pub mod cost;
pub mod ranges;
pub mod stress;
pub mod tables;
pub mod uniformity;

use glsl_lang::visitor::{Host, Visit, Visitor};

use crate::sema::ids::{NodeId, NodeMap};
use crate::syntax::{ast, Span};

/// The jumps inside each loop (nested loops' own `break`s included: a
/// conservative reading of "the loop may exit at different times").
#[derive(Default)]
struct Loops {
    stack: Vec<NodeId>,
    jumps: NodeMap<Vec<NodeId>>,
}

impl Visitor for Loops {
    fn visit_statement(&mut self, statement: &ast::Statement) -> Visit {
        match &statement.content {
            ast::StatementData::Iteration(iteration) => {
                let node = NodeId::of(statement);
                self.jumps.entry(node).or_default();
                self.stack.push(node);
                // Children are visited by hand so that the stack pops after them.
                match &iteration.content {
                    ast::IterationStatementData::While(_, body)
                    | ast::IterationStatementData::DoWhile(body, _)
                    | ast::IterationStatementData::For(_, _, body) => body.visit(self),
                }
                self.stack.pop();
                return Visit::Parent;
            }
            ast::StatementData::Jump(jump)
                if !matches!(jump.content, ast::JumpStatementData::Continue) =>
            {
                for loop_node in &self.stack {
                    self.jumps
                        .entry(*loop_node)
                        .or_default()
                        .push(NodeId::of(statement));
                }
            }
            _ => {}
        }
        Visit::Children
    }
}

/// For each `if`, `switch` and loop statement that the uniformity analysis
/// reached: `None` when it cannot diverge, or the cause chain that says why it
/// may. A loop may diverge when its condition may, or when a `break`,
/// `return` or `discard` inside it runs in non-uniform control flow (the loop
/// "runs as long as its slowest invocation"). Statements missing from the map
/// are unknown.
///
/// `analysis` must have been run with its per-statement facts.
pub fn branch_uniformity(
    unit: &ast::TranslationUnit,
    analysis: &uniformity::Analysis,
) -> NodeMap<Option<Vec<(Span, String)>>> {
    let facts: NodeMap<&uniformity::StatementFact> =
        analysis.statements.iter().map(|f| (f.node, f)).collect();
    let mut loops = Loops::default();
    unit.visit(&mut loops);
    let mut out = NodeMap::default();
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
                .get(&fact.node)
                .into_iter()
                .flatten()
                .find_map(|jump| facts.get(jump).and_then(|f| f.control));
        }
        out.insert(fact.node, cause.map(|c| analysis.chain(c)));
    }
    out
}
