use super::order::{self, before};
use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::sema::resolve::node_span;
use crate::syntax::{ast, Span};

declare_rule! {
    /// ## What it does
    /// Reports a redeclaration that comes after the use it would change: a
    /// built-in block (`in gl_PerVertex { ... } gl_in[];`, `out gl_PerVertex
    /// { ... };`) redeclared after one of its members or its instance is used,
    /// or redeclared twice; `gl_FragCoord` or `gl_FragDepth` redeclared after
    /// a use (the `[[redeclared_before_use]]` rows of
    /// `rules/builtins/variables.toml`); and an `invariant` declaration of a
    /// variable that is already used.
    ///
    /// ## Why is this bad?
    /// The specification makes both compile errors: a redeclaration must come
    /// before any use, so that every use sees the same declaration.
    ///
    /// ## Example
    /// ```glsl
    /// // file: example.vert
    /// #version 330 core
    /// in vec4 position;
    /// void main() { gl_Position = position; }
    /// invariant gl_Position;
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// // file: example.vert
    /// #version 330 core
    /// in vec4 position;
    /// invariant gl_Position;
    /// void main() { gl_Position = position; }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §7.1.1 ("If a built-in interface block is redeclared, it must appear in the
    /// shader before any use of any member ... It is also a compile-time error to redeclare
    /// the block more than once"); §4.4.1.3 and §4.4.2.3 (the first redeclarations of
    /// `gl_FragCoord` and `gl_FragDepth` "must appear before any use"); §4.8.1 (`invariant`
    /// "before any use of the variables").
    pub static LATE_REDECLARATION = {
        code: "GL0227",
        name: "late-redeclaration",
        category: Semantic,
        stages: None,
        fix: None,
        check: check,
    }
}

fn storage_of(qualifier: &ast::TypeQualifier) -> Option<&'static str> {
    qualifier.qualifiers.iter().find_map(|q| match &q.content {
        ast::TypeQualifierSpecData::Storage(s) => match s.content {
            ast::StorageQualifierData::In => Some("in"),
            ast::StorageQualifierData::Out => Some("out"),
            _ => None,
        },
        _ => None,
    })
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let Some(unit) = &context.parse.unit else {
        return;
    };
    let renames = &context.parse.renames;
    let uses = order::uses(unit, renames);
    let first_use = |names: &[String], at: Span| {
        uses.iter()
            .find(|u| names.contains(&u.name) && before(u.span, at))
            .map(|u| (u.name.clone(), u.span))
    };
    let mut seen: Vec<(&'static str, Span)> = Vec::new();
    let mut redeclared: Vec<String> = Vec::new();
    for external in &unit.0 {
        let ast::ExternalDeclarationData::Declaration(declaration) = &external.content else {
            continue;
        };
        let at = node_span(declaration);
        match &declaration.content {
            ast::DeclarationData::Block(block)
                if renames.original(&block.name.0) == "gl_PerVertex" =>
            {
                let Some(storage) = storage_of(&block.qualifier) else {
                    continue;
                };
                if let Some((_, previous)) = seen.iter().find(|(s, _)| *s == storage) {
                    out.push(
                        Diagnostic::new(
                            &LATE_REDECLARATION,
                            node_span(&block.name),
                            format!(
                                "the `{storage}` block `gl_PerVertex` is redeclared a second time"
                            ),
                        )
                        .label(*previous, "first redeclared here")
                        .help("keep one redeclaration, with every member the shader needs"),
                    );
                    continue;
                }
                seen.push((storage, at));
                let mut names: Vec<String> = match &block.identifier {
                    Some(instance) => vec![renames.original(&instance.ident.0).to_owned()],
                    None => block
                        .fields
                        .iter()
                        .flat_map(|f| f.identifiers.iter())
                        .map(|i| renames.original(&i.ident.0).to_owned())
                        .collect(),
                };
                names.retain(|n| n.starts_with("gl_"));
                if let Some((name, used)) = first_use(&names, at) {
                    out.push(
                        Diagnostic::new(
                            &LATE_REDECLARATION,
                            node_span(&block.name),
                            format!("`gl_PerVertex` is redeclared after `{name}` is used"),
                        )
                        .label(
                            used,
                            format!("`{name}` is used here, before the redeclaration"),
                        )
                        .help("move the redeclaration above the first use"),
                    );
                }
            }
            ast::DeclarationData::InitDeclaratorList(list) => {
                let Some(name) = &list.head.name else {
                    continue;
                };
                let shown = renames.original(&name.0).to_owned();
                let table = crate::sema::builtins::builtins();
                let Some(row) = table.redeclared_before_use.iter().find(|r| r.name == shown) else {
                    continue;
                };
                // Only the first redeclaration must precede the uses.
                if redeclared.contains(&shown) {
                    continue;
                }
                redeclared.push(shown.clone());
                if let Some((_, used)) = first_use(std::slice::from_ref(&shown), at) {
                    out.push(
                        Diagnostic::new(
                            &LATE_REDECLARATION,
                            node_span(name),
                            format!("`{shown}` is redeclared after it is used"),
                        )
                        .label(used, "used here first")
                        .note(format!(
                            "the first redeclaration must come before any use ({})",
                            row.spec
                        ))
                        .help("move the redeclaration above the first use"),
                    );
                }
            }
            // `precise x;` may follow uses (GLSL 4.00 §4.7 sets no order).
            ast::DeclarationData::Invariant(_)
                if context
                    .precise_redeclarations()
                    .contains(&crate::sema::ids::NodeId::of(declaration)) => {}
            ast::DeclarationData::Invariant(name) => {
                let shown = renames.original(&name.0).to_owned();
                if let Some((_, used)) = first_use(std::slice::from_ref(&shown), at) {
                    out.push(
                        Diagnostic::new(
                            &LATE_REDECLARATION,
                            node_span(name),
                            format!("`invariant {shown}` comes after `{shown}` is used"),
                        )
                        .label(used, "used here first")
                        .help("declare it invariant before its first use"),
                    );
                }
            }
            _ => {}
        }
    }
}
