//! Where names are used, in source order: what the order-dependent rules
//! (`used-before-layout`, `late-redeclaration`) compare declarations with.

use glsl_lang::visitor::{Host, Visit, Visitor};

use crate::sema::resolve::node_span;
use crate::syntax::keywords::Renames;
use crate::syntax::{ast, Span};

/// One use of a name: the variable itself, or `name.length()`.
pub struct Use {
    pub name: String,
    pub span: Span,
    pub length: bool,
}

struct Collector<'a> {
    renames: &'a Renames,
    found: Vec<Use>,
}

impl Visitor for Collector<'_> {
    fn visit_expr(&mut self, expr: &ast::Expr) -> Visit {
        match &expr.content {
            ast::ExprData::Variable(name) => self.found.push(Use {
                name: self.renames.original(&name.0).to_owned(),
                span: node_span(name),
                length: false,
            }),
            ast::ExprData::FunCall(function, _) => {
                if let ast::FunIdentifierData::Expr(callee) = &function.content {
                    if let ast::ExprData::Dot(object, method) = &callee.content {
                        if let (ast::ExprData::Variable(name), "length") =
                            (&object.content, method.0.as_str())
                        {
                            self.found.push(Use {
                                name: self.renames.original(&name.0).to_owned(),
                                span: node_span(callee),
                                length: true,
                            });
                        }
                    }
                }
            }
            _ => {}
        }
        Visit::Children
    }
}

/// Every variable use and `.length()` call of the shader, in source order.
pub fn uses(unit: &ast::TranslationUnit, renames: &Renames) -> Vec<Use> {
    let mut collector = Collector {
        renames,
        found: Vec::new(),
    };
    unit.visit(&mut collector);
    collector.found.sort_by_key(|u| (u.span.file, u.span.start));
    collector.found
}

/// Whether `a` comes before `b` in the same file.
pub fn before(a: Span, b: Span) -> bool {
    a.file == b.file && a.start < b.start
}
