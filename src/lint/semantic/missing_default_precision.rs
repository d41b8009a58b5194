use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::{Applicability, Diagnostic, Edit, Fix};
use crate::sema::resolve::node_span;
use crate::syntax::ast;
use crate::syntax::{Span, Stage};

declare_rule! {
    /// ## What it does
    /// Reports, in a GLSL ES fragment shader, a floating-point declaration that
    /// has no precision qualifier while no default float precision is in scope.
    ///
    /// ## Why is this bad?
    /// The ES fragment language has no default precision for floating-point
    /// types; a declaration without one is a compile error until a
    /// `precision mediump float;` (or `highp`) statement precedes it. Desktop
    /// drivers accept such shaders, so the error shows up on phones first.
    ///
    /// ## Example
    /// ```glsl
    /// #version 300 es
    /// out vec4 color;
    /// void main() { color = vec4(1.0); }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 300 es
    /// precision mediump float;
    /// out vec4 color;
    /// void main() { color = vec4(1.0); }
    /// ```
    ///
    /// ## References
    /// ESSL 1.00 §4.5.3 "Default Precision Qualifiers"; ESSL 3.00 §4.5.4 ("The fragment language has no
    /// default precision qualifier for floating point types").
    pub static MISSING_DEFAULT_PRECISION = {
        code: "GL0207",
        name: "missing-default-precision",
        category: Semantic,
        stages: Some(&[Stage::Fragment]),
        fix: Sometimes,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    if !context.version.is_es() {
        return;
    }
    let Some(unit) = &context.parse.unit else {
        return;
    };
    let mut walker = Walker {
        scopes: vec![false],
        found: Vec::new(),
    };
    for external in &unit.0 {
        match &external.content {
            ast::ExternalDeclarationData::Declaration(declaration) => {
                walker.declaration(declaration)
            }
            ast::ExternalDeclarationData::FunctionDefinition(definition) => {
                walker.prototype(&definition.prototype);
                walker.scopes.push(walker.current());
                for statement in &definition.statement.statement_list {
                    walker.statement(statement);
                }
                walker.scopes.pop();
            }
            ast::ExternalDeclarationData::Preprocessor(_) => {}
        }
    }
    // Insert the default right after `#version` (and its `#extension` lines).
    let insert_at = context
        .scan
        .extensions
        .iter()
        .filter(|e| !e.masked)
        .map(|e| e.span.end)
        .chain(context.scan.version.as_ref().map(|v| v.span.end))
        .max()
        .map(|end| {
            let text = context.text();
            text[end as usize..]
                .find('\n')
                .map_or(text.len(), |i| end as usize + i + 1)
        });
    for (index, (span, type_name)) in walker.found.into_iter().enumerate() {
        let mut diagnostic = Diagnostic::new(
            &MISSING_DEFAULT_PRECISION,
            span,
            format!("`{type_name}` has no precision qualifier and no default float precision is declared"),
        )
        .note("GLSL ES fragment shaders have no default precision for floating-point types")
        .help("add `precision mediump float;` after `#version` (or qualify the declaration: `mediump`)");
        if let (0, Some(at)) = (index, insert_at) {
            diagnostic = diagnostic.fix(Fix {
                applicability: Applicability::Safe,
                message: "declare `precision mediump float;`".into(),
                edits: vec![Edit {
                    span: Span::new(0, at, at),
                    replacement: "precision mediump float;\n".into(),
                }],
            });
        }
        out.push(diagnostic);
    }
}

struct Walker {
    /// Whether a default float precision is in scope, per scope.
    scopes: Vec<bool>,
    found: Vec<(Span, &'static str)>,
}

fn float_type_name(specifier: &ast::TypeSpecifier) -> Option<&'static str> {
    use ast::TypeSpecifierNonArrayData as T;
    Some(match specifier.ty.content {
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
    })
}

fn has_precision(qualifier: Option<&ast::TypeQualifier>) -> bool {
    qualifier.is_some_and(|q| {
        q.qualifiers
            .iter()
            .any(|s| matches!(s.content, ast::TypeQualifierSpecData::Precision(_)))
    })
}

impl Walker {
    fn current(&self) -> bool {
        *self.scopes.last().unwrap_or(&false)
    }

    fn check_type(
        &mut self,
        qualifier: Option<&ast::TypeQualifier>,
        specifier: &ast::TypeSpecifier,
    ) {
        if self.current() || has_precision(qualifier) {
            return;
        }
        if let Some(name) = float_type_name(specifier) {
            self.found.push((node_span(specifier), name));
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
                if matches!(specifier.ty.content, ast::TypeSpecifierNonArrayData::Float) {
                    if let Some(scope) = self.scopes.last_mut() {
                        *scope = true;
                    }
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
                self.scopes.push(self.current());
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
                    self.scopes.push(self.current());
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
