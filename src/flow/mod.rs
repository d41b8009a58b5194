//! Control flow analyses over the syntax tree. They produce data; rules and
//! commands report it.

pub mod cost;

use std::collections::HashMap;

use crate::sema::resolve::Resolution;
use crate::syntax::keywords::Renames;
use crate::syntax::{ast, Span};

/// For each `if`, `switch` and loop statement (by span) whose uniformity is
/// known: `None` when its condition is uniform, or the cause chain that makes
/// it possibly non-uniform. Statements missing from the map are unknown.
pub fn branch_uniformity(
    _unit: &ast::TranslationUnit,
    _resolution: &Resolution,
    _renames: &Renames,
) -> HashMap<Span, Option<Vec<(Span, String)>>> {
    HashMap::new()
}
