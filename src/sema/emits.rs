//! A static upper bound of the `EmitVertex()` calls one invocation of a
//! geometry shader makes: branches take the larger side, `for` loops with
//! literal bounds (or `gl_VerticesIn`) multiply their body, calls count their
//! callee's bound, anything else (other loops, `switch`) has no bound.

use std::collections::HashMap;

use crate::syntax::ast;
use crate::syntax::keywords::Renames;

/// Geometry input primitives and the vertices each brings (GLSL 4.60 §4.4.1,
/// Geometry Shader Inputs: the size of the per-vertex input arrays).
pub const INPUT_PRIMITIVES: [(&str, i32); 5] = [
    ("points", 1),
    ("lines", 2),
    ("lines_adjacency", 4),
    ("triangles", 3),
    ("triangles_adjacency", 6),
];

/// The vertex count of an input primitive (`triangles` → 3).
pub fn primitive_vertices(name: &str) -> Option<i32> {
    INPUT_PRIMITIVES
        .iter()
        .find(|(n, _)| n.eq_ignore_ascii_case(name))
        .map(|&(_, count)| count)
}

/// The input primitive with `count` vertices (3 → `triangles`).
pub fn primitive_with(count: i32) -> Option<&'static str> {
    INPUT_PRIMITIVES
        .iter()
        .find(|&&(_, c)| c == count)
        .map(|&(name, _)| name)
}

type Bodies<'a> = HashMap<String, &'a ast::CompoundStatement>;

/// A static upper bound of `EmitVertex()` calls: branches take the larger side,
/// `for` loops with literal bounds multiply, calls count their callee's bound.
/// `vin` is the input primitive's vertex count, the value of `gl_VerticesIn`.
pub fn emit_bound(unit: &ast::TranslationUnit, renames: &Renames, vin: Option<i32>) -> Option<u32> {
    let mut bodies: Bodies<'_> = HashMap::new();
    for external in &unit.0 {
        if let ast::ExternalDeclarationData::FunctionDefinition(f) = &external.content {
            bodies.insert(
                renames.original(&f.prototype.name.0).to_owned(),
                &f.statement,
            );
        }
    }
    let main = bodies.get("main")?;
    compound_bound(main, &bodies, renames, 0, vin)
}

fn expr_bound(
    e: &ast::Expr,
    bodies: &Bodies<'_>,
    renames: &Renames,
    depth: u32,
    vin: Option<i32>,
) -> Option<u32> {
    if depth > 16 {
        return None;
    }
    let sub = |x: &ast::Expr| expr_bound(x, bodies, renames, depth, vin);
    match &e.content {
        ast::ExprData::FunCall(function, arguments) => {
            let mut total = 0u32;
            for argument in arguments {
                total += sub(argument)?;
            }
            if let ast::FunIdentifierData::Expr(callee) = &function.content {
                if let ast::ExprData::Variable(name) = &callee.content {
                    let name = renames.original(&name.0);
                    if name == "EmitVertex" || name == "EmitStreamVertex" {
                        return Some(total + 1);
                    }
                    if let Some(body) = bodies.get(name) {
                        return Some(
                            total + compound_bound(body, bodies, renames, depth + 1, vin)?,
                        );
                    }
                }
            }
            Some(total)
        }
        ast::ExprData::Assignment(a, _, b)
        | ast::ExprData::Binary(_, a, b)
        | ast::ExprData::Comma(a, b)
        | ast::ExprData::Bracket(a, b) => Some(sub(a)? + sub(b)?),
        ast::ExprData::Ternary(c, a, b) => Some(sub(c)? + sub(a)?.max(sub(b)?)),
        ast::ExprData::Unary(_, a)
        | ast::ExprData::PostInc(a)
        | ast::ExprData::PostDec(a)
        | ast::ExprData::Dot(a, _) => sub(a),
        _ => Some(0),
    }
}

fn compound_bound(
    c: &ast::CompoundStatement,
    bodies: &Bodies<'_>,
    renames: &Renames,
    depth: u32,
    vin: Option<i32>,
) -> Option<u32> {
    let mut total = 0;
    for s in &c.statement_list {
        total += statement_bound(s, bodies, renames, depth, vin)?;
    }
    Some(total)
}

fn statement_bound(
    s: &ast::Statement,
    bodies: &Bodies<'_>,
    renames: &Renames,
    depth: u32,
    vin: Option<i32>,
) -> Option<u32> {
    let sub = |x: &ast::Statement| statement_bound(x, bodies, renames, depth, vin);
    match &s.content {
        ast::StatementData::Compound(c) => compound_bound(c, bodies, renames, depth, vin),
        ast::StatementData::Expression(e) => {
            e.0.as_ref()
                .map_or(Some(0), |e| expr_bound(e, bodies, renames, depth, vin))
        }
        ast::StatementData::Declaration(_)
        | ast::StatementData::Jump(_)
        | ast::StatementData::CaseLabel(_) => Some(0),
        ast::StatementData::Selection(selection) => {
            let condition = expr_bound(&selection.cond, bodies, renames, depth, vin)?;
            let branches = match &selection.rest.content {
                ast::SelectionRestStatementData::Statement(then) => sub(then)?,
                ast::SelectionRestStatementData::Else(then, otherwise) => {
                    sub(then)?.max(sub(otherwise)?)
                }
            };
            Some(condition + branches)
        }
        ast::StatementData::Switch(_) => None,
        ast::StatementData::Iteration(iteration) => match &iteration.content {
            ast::IterationStatementData::For(init, rest, body) => {
                Some(literal_trips(init, rest, vin, renames)? * sub(body)?)
            }
            _ => None,
        },
    }
}

/// The trip count of `for (int i = A; i < B; ++i)` (or `i++`, `<=`) with literals
/// (or `gl_VerticesIn` for B, when the input primitive is known).
fn literal_trips(
    init: &ast::ForInitStatement,
    rest: &ast::ForRestStatement,
    vin: Option<i32>,
    renames: &Renames,
) -> Option<u32> {
    let ast::ForInitStatementData::Declaration(declaration) = &init.content else {
        return None;
    };
    let ast::DeclarationData::InitDeclaratorList(list) = &declaration.content else {
        return None;
    };
    let ast::InitializerData::Simple(start) = &list.head.initializer.as_ref()?.content else {
        return None;
    };
    let ast::ExprData::IntConst(start) = start.content else {
        return None;
    };
    let ast::ConditionData::Expr(condition) = &rest.condition.as_ref()?.content else {
        return None;
    };
    let ast::ExprData::Binary(op, _, bound) = &condition.content else {
        return None;
    };
    let bound = match &bound.content {
        ast::ExprData::IntConst(n) => *n,
        ast::ExprData::Variable(name) if renames.original(&name.0) == "gl_VerticesIn" => vin?,
        _ => return None,
    };
    let step_is_one = match rest.post_expr.as_deref().map(|e| &e.content) {
        Some(ast::ExprData::PostInc(_)) => true,
        Some(ast::ExprData::Unary(op, _)) => matches!(op.content, ast::UnaryOpData::Inc),
        _ => false,
    };
    if !step_is_one {
        return None;
    }
    let trips = match op.content {
        ast::BinaryOpData::Lt => bound - start,
        ast::BinaryOpData::Lte => bound - start + 1,
        _ => return None,
    };
    u32::try_from(trips.max(0)).ok()
}
