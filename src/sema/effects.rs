//! What a piece of the tree assigns and calls: the roots of the l-values it
//! writes and the functions it calls, directly and closed over the shader's
//! own functions. The stage rules that follow one builtin output through
//! `main`, and the program rules (calls and writes across shaders), ask it.

use std::collections::{BTreeMap, BTreeSet};

use glsl_lang::visitor::{Host, Visit, Visitor};

use crate::syntax::ast;
use crate::syntax::keywords::Renames;

/// Names a node assigns (roots of l-values) and the functions it calls.
#[derive(Default)]
pub struct Effects {
    pub assigns: BTreeSet<String>,
    pub calls: BTreeSet<String>,
}

struct Collect<'a> {
    renames: &'a Renames,
    effects: Effects,
}

impl Visitor for Collect<'_> {
    fn visit_expr(&mut self, expr: &ast::Expr) -> Visit {
        match &expr.content {
            ast::ExprData::Assignment(target, _, _) => {
                if let Some(name) = crate::sema::resolve::root_variable(target) {
                    self.effects
                        .assigns
                        .insert(self.renames.original(&name.0).to_owned());
                }
            }
            ast::ExprData::FunCall(function, _) => {
                if let ast::FunIdentifierData::Expr(callee) = &function.content {
                    if let ast::ExprData::Variable(name) = &callee.content {
                        self.effects
                            .calls
                            .insert(self.renames.original(&name.0).to_owned());
                    }
                }
            }
            _ => {}
        }
        Visit::Children
    }
}

pub fn effects<T: Host>(node: &T, renames: &Renames) -> Effects {
    let mut collect = Collect {
        renames,
        effects: Effects::default(),
    };
    node.visit(&mut collect);
    collect.effects
}

/// For each user function, everything it assigns and calls, closed over the
/// functions it calls (so a helper's writes count at the call).
pub fn closure(unit: &ast::TranslationUnit, renames: &Renames) -> BTreeMap<String, Effects> {
    let mut direct: BTreeMap<String, Effects> = BTreeMap::new();
    for external in &unit.0 {
        if let ast::ExternalDeclarationData::FunctionDefinition(f) = &external.content {
            let name = renames.original(&f.prototype.name.0).to_owned();
            let found = effects(&f.statement, renames);
            let entry = direct.entry(name).or_default();
            entry.assigns.extend(found.assigns);
            entry.calls.extend(found.calls);
        }
    }
    let names: Vec<String> = direct.keys().cloned().collect();
    let mut out = BTreeMap::new();
    for name in names {
        let mut total = Effects::default();
        let mut stack = vec![name.clone()];
        let mut seen = BTreeSet::new();
        while let Some(current) = stack.pop() {
            if !seen.insert(current.clone()) {
                continue;
            }
            if let Some(e) = direct.get(&current) {
                total.assigns.extend(e.assigns.iter().cloned());
                total.calls.extend(e.calls.iter().cloned());
                stack.extend(e.calls.iter().cloned());
            }
        }
        out.insert(name, total);
    }
    out
}

/// Whether a node assigns `target` or calls something that does, or calls
/// `function` (directly or through user functions).
pub fn touches<T: Host>(
    node: &T,
    renames: &Renames,
    functions: &BTreeMap<String, Effects>,
    target: &str,
) -> bool {
    let found = effects(node, renames);
    found.assigns.contains(target)
        || found.calls.contains(target)
        || found.calls.iter().any(|c| {
            functions
                .get(c)
                .is_some_and(|e| e.assigns.contains(target) || e.calls.contains(target))
        })
}

/// The body of `main`, when the shader defines it.
pub fn main_body<'u>(
    unit: &'u ast::TranslationUnit,
    renames: &Renames,
) -> Option<&'u ast::FunctionDefinition> {
    unit.0.iter().find_map(|e| match &e.content {
        ast::ExternalDeclarationData::FunctionDefinition(f)
            if renames.original(&f.prototype.name.0) == "main" =>
        {
            Some(f)
        }
        _ => None,
    })
}
