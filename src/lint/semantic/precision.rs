//! The walk shared by the GLSL ES precision rules: which declarations need a
//! precision, given the qualifiers they carry and the `precision` statements in
//! scope. Not a rule itself.

use std::collections::HashSet;

use crate::sema::resolve::node_span;
use crate::syntax::ast;
use crate::syntax::Span;

/// For a type specifier, the type as written and the name a `precision` statement
/// gives for it (`vec3` → `float`), when the rule asks for a precision.
pub type Needs = dyn Fn(&ast::TypeSpecifier) -> Option<(String, String)>;

pub struct Walker<'n> {
    /// The type names with a default precision in scope, innermost last.
    scopes: Vec<HashSet<String>>,
    needs: &'n Needs,
    found: Vec<(Span, String)>,
}

/// Floating-point scalars, vectors and matrices: their `precision` statement names `float`.
pub fn float_type(specifier: &ast::TypeSpecifier) -> Option<(String, String)> {
    use ast::TypeSpecifierNonArrayData as T;
    let written = match specifier.ty.content {
        T::Float => "float",
        T::Vec2 => "vec2",
        T::Vec3 => "vec3",
        T::Vec4 => "vec4",
        T::Mat2 | T::Mat22 => "mat2",
        T::Mat3 | T::Mat33 => "mat3",
        T::Mat4 | T::Mat44 => "mat4",
        T::Mat23 => "mat2x3",
        T::Mat24 => "mat2x4",
        T::Mat32 => "mat3x2",
        T::Mat34 => "mat3x4",
        T::Mat42 => "mat4x2",
        T::Mat43 => "mat4x3",
        _ => return None,
    };
    Some((written.to_owned(), "float".to_owned()))
}

fn has_precision(qualifier: Option<&ast::TypeQualifier>) -> bool {
    qualifier.is_some_and(|q| {
        q.qualifiers
            .iter()
            .any(|s| matches!(s.content, ast::TypeQualifierSpecData::Precision(_)))
    })
}

/// The name a `precision` statement's type stands for.
fn statement_key(specifier: &ast::TypeSpecifier) -> Option<String> {
    if matches!(specifier.ty.content, ast::TypeSpecifierNonArrayData::Float) {
        return Some("float".into());
    }
    match crate::sema::types::from_specifier(specifier) {
        crate::sema::types::Ty::Opaque(name) => Some(name),
        _ => None,
    }
}

impl<'n> Walker<'n> {
    /// The declarations of `unit` that need a precision and have none: (span, type as written).
    pub fn run(unit: &ast::TranslationUnit, needs: &'n Needs) -> Vec<(Span, String)> {
        let mut walker = Walker {
            scopes: vec![HashSet::new()],
            needs,
            found: Vec::new(),
        };
        for external in &unit.0 {
            match &external.content {
                ast::ExternalDeclarationData::Declaration(declaration) => {
                    walker.declaration(declaration)
                }
                ast::ExternalDeclarationData::FunctionDefinition(definition) => {
                    walker.prototype(&definition.prototype);
                    walker.push();
                    for statement in &definition.statement.statement_list {
                        walker.statement(statement);
                    }
                    walker.scopes.pop();
                }
                ast::ExternalDeclarationData::Preprocessor(_) => {}
            }
        }
        walker.found
    }

    fn push(&mut self) {
        let current = self.scopes.last().cloned().unwrap_or_default();
        self.scopes.push(current);
    }

    fn check_type(
        &mut self,
        qualifier: Option<&ast::TypeQualifier>,
        specifier: &ast::TypeSpecifier,
    ) {
        if has_precision(qualifier) {
            return;
        }
        if let Some((written, key)) = (self.needs)(specifier) {
            let covered = self.scopes.last().is_some_and(|scope| scope.contains(&key));
            if !covered {
                self.found.push((node_span(specifier), written));
            }
        }
    }

    fn prototype(&mut self, prototype: &ast::FunctionPrototype) {
        self.check_type(prototype.ty.qualifier.as_ref(), &prototype.ty.ty);
        for parameter in &prototype.parameters {
            match &parameter.content {
                ast::FunctionParameterDeclarationData::Named(qualifier, declarator) => {
                    self.check_type(qualifier.as_ref(), &declarator.ty)
                }
                ast::FunctionParameterDeclarationData::Unnamed(qualifier, specifier) => {
                    self.check_type(qualifier.as_ref(), specifier)
                }
            }
        }
    }

    fn declaration(&mut self, declaration: &ast::Declaration) {
        match &declaration.content {
            ast::DeclarationData::Precision(_, specifier) => {
                if let (Some(key), Some(scope)) = (statement_key(specifier), self.scopes.last_mut())
                {
                    scope.insert(key);
                }
            }
            ast::DeclarationData::InitDeclaratorList(list) => {
                let ty = &list.head.ty;
                // A struct declaration's members are checked where the struct is used.
                if !matches!(ty.ty.ty.content, ast::TypeSpecifierNonArrayData::Struct(_)) {
                    self.check_type(ty.qualifier.as_ref(), &ty.ty);
                }
            }
            ast::DeclarationData::FunctionPrototype(prototype) => self.prototype(prototype),
            _ => {}
        }
    }

    fn statement(&mut self, statement: &ast::Statement) {
        match &statement.content {
            ast::StatementData::Declaration(declaration) => self.declaration(declaration),
            ast::StatementData::Compound(compound) => {
                self.push();
                for statement in &compound.statement_list {
                    self.statement(statement);
                }
                self.scopes.pop();
            }
            ast::StatementData::Selection(selection) => match &selection.rest.content {
                ast::SelectionRestStatementData::Statement(then) => self.statement(then),
                ast::SelectionRestStatementData::Else(then, otherwise) => {
                    self.statement(then);
                    self.statement(otherwise);
                }
            },
            ast::StatementData::Iteration(iteration) => match &iteration.content {
                ast::IterationStatementData::For(init, _, body) => {
                    self.push();
                    if let ast::ForInitStatementData::Declaration(declaration) = &init.content {
                        self.declaration(declaration);
                    }
                    self.statement(body);
                    self.scopes.pop();
                }
                ast::IterationStatementData::While(_, body)
                | ast::IterationStatementData::DoWhile(body, _) => self.statement(body),
            },
            ast::StatementData::Switch(switch) => {
                for statement in &switch.body {
                    self.statement(statement);
                }
            }
            _ => {}
        }
    }
}
