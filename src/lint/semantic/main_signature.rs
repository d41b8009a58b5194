use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::sema::resolve::node_span;
use crate::syntax::ast;

declare_rule! {
    /// ## What it does
    /// Reports a `main` that takes parameters or returns a value.
    ///
    /// ## Why is this bad?
    /// `main` is the entry point the pipeline calls: it takes no arguments and
    /// returns nothing. Any other prototype of `main` is a compile error.
    ///
    /// ## Example
    /// ```glsl
    /// #version 330 core
    /// out vec4 color;
    /// int main(float scale) { color = vec4(scale); return 0; }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 330 core
    /// out vec4 color;
    /// uniform float scale;
    /// void main() { color = vec4(scale); }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §6.1 "Function Definitions" (`main`: "takes no arguments, returns no value");
    /// GLSL 1.10 §6.1.
    pub static MAIN_SIGNATURE = {
        code: "GL0205",
        name: "main-signature",
        category: Semantic,
        stages: None,
        fix: None,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let Some(unit) = &context.parse.unit else {
        return;
    };
    for external in &unit.0 {
        let prototype = match &external.content {
            ast::ExternalDeclarationData::FunctionDefinition(definition) => &definition.prototype,
            ast::ExternalDeclarationData::Declaration(declaration) => match &declaration.content {
                ast::DeclarationData::FunctionPrototype(prototype) => prototype,
                _ => continue,
            },
            _ => continue,
        };
        if context.parse.renames.original(&prototype.name.0) != "main" {
            continue;
        }
        let returns_void = matches!(
            prototype.ty.ty.ty.content,
            ast::TypeSpecifierNonArrayData::Void
        ) && prototype.ty.ty.array_specifier.is_none();
        let has_parameters = prototype.parameters.iter().any(|parameter| {
            !matches!(
                &parameter.content,
                ast::FunctionParameterDeclarationData::Unnamed(None, specifier)
                    if matches!(specifier.ty.content, ast::TypeSpecifierNonArrayData::Void)
            )
        });
        if !returns_void {
            out.push(
                Diagnostic::new(
                    &MAIN_SIGNATURE,
                    node_span(&prototype.ty),
                    "`main` must return `void`",
                )
                .note("`main` is the entry point; nothing receives a value it returns")
                .help("declare it `void main()` and write results to outputs"),
            );
        }
        if has_parameters {
            let first = node_span(&prototype.parameters[0]);
            let last = node_span(prototype.parameters.last().expect("a parameter"));
            let span = crate::syntax::Span {
                end: last.end,
                ..first
            };
            out.push(
                Diagnostic::new(&MAIN_SIGNATURE, span, "`main` cannot take parameters")
                    .note("the pipeline calls `main` with no arguments")
                    .help("pass values in through `in` variables or uniforms"),
            );
        }
    }
}
