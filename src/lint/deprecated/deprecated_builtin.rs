use super::{deprecated_row, dotted, replacement_help, target};
use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::{Applicability, Diagnostic, Edit, Fix};
use crate::sema::builtins::{builtins, Lookup, Presence};
use crate::sema::resolve::{node_span, UseKind};
use crate::syntax::{ast, Span, Stage};

declare_rule! {
    /// ## What it does
    /// Reports a builtin variable, builtin function or qualifier that the
    /// shader's version marks deprecated but still accepts: `gl_FragColor`,
    /// `gl_ModelViewMatrix`, `gl_Vertex`, `texture2D`, `ftransform()`,
    /// `attribute`, `varying` from GLSL 1.30, the `noise` functions from 4.40.
    /// The diagnostic says when the core profile removes it and what replaces
    /// it (`rules/deprecations.toml`); renames that keep the meaning
    /// (`texture2D` → `texture`, `attribute` → `in`) come with a safe fix.
    ///
    /// Where the core profile has removed the construct, it is an error of the
    /// name rules instead (`undeclared-identifier`, `undeclared-function`),
    /// with the same replacement.
    ///
    /// ## Why is this bad?
    /// Deprecated features may be removed from a later version and are absent
    /// from core contexts; code that uses them does not move forward, and
    /// some drivers warn or refuse.
    ///
    /// ## Example
    /// ```glsl
    /// #version 130
    /// uniform sampler2D tex;
    /// in vec2 uv;
    /// out vec4 color;
    /// void main() { color = texture2D(tex, uv); }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 130
    /// uniform sampler2D tex;
    /// in vec2 uv;
    /// out vec4 color;
    /// void main() { color = texture(tex, uv); }
    /// ```
    ///
    /// ## References
    /// GLSL 1.30 §1 (change list: "deprecated"), §4.3.4, §4.3.6, §7.1–§7.6, §8.4, §8.7;
    /// GLSL 1.40 §1 (removals); GLSL 4.40 §8.14. Each row of `rules/deprecations.toml` cites its own.
    pub static DEPRECATED_BUILTIN = {
        code: "GL0401",
        name: "deprecated-builtin",
        category: Deprecated,
        stages: None,
        fix: Sometimes,
        check: check,
    }
}

fn report(
    context: &LintContext<'_>,
    out: &mut Vec<Diagnostic>,
    name: &str,
    span: Span,
    presence: &Presence,
    replacement_available: impl Fn(&str) -> bool,
) {
    let Some(since) = presence.deprecated_in else {
        return;
    };
    let mut diagnostic = Diagnostic::new(
        &DEPRECATED_BUILTIN,
        span,
        format!("`{name}` is deprecated since GLSL {}", dotted(since)),
    );
    diagnostic = diagnostic.note(match presence.removed_in_core {
        Some(removed) => format!(
            "it remains in the compatibility profile; the core profile removes it from GLSL {}",
            dotted(removed)
        ),
        None => "it is still accepted, but may be removed from a later version".to_owned(),
    });
    if let Some((help, row)) = replacement_help(name) {
        diagnostic = diagnostic.help(help);
        let new_name = match row.fix.as_str() {
            "rename" => Some(row.replacement.clone()),
            "stage-rename" => match context.stage {
                Some(Stage::Vertex) => Some("out".to_owned()),
                Some(Stage::Fragment) => Some("in".to_owned()),
                _ => None,
            },
            _ => None,
        };
        if let Some(new_name) = new_name.filter(|n| replacement_available(n)) {
            diagnostic = diagnostic.fix(Fix {
                applicability: Applicability::Safe,
                message: format!("replace `{name}` with `{new_name}`"),
                edits: vec![Edit {
                    span,
                    replacement: new_name,
                }],
            });
        }
    }
    out.push(diagnostic);
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    if context.version.is_es() {
        return;
    }
    let target = target(context, &context.enabled_extensions);
    let tables = builtins();
    if let Some(resolution) = context.resolution {
        for unresolved in &resolution.unresolved {
            let name = unresolved.name.as_str();
            let row = match unresolved.kind {
                UseKind::Variable => {
                    deprecated_row(tables.variable_rows(name).map(|r| &r.presence), &target)
                }
                UseKind::Function => {
                    deprecated_row(tables.function_rows(name).map(|r| &r.presence), &target)
                }
            };
            let Some(row) = row else { continue };
            let kind = unresolved.kind;
            report(context, out, name, unresolved.span, row, |new| match kind {
                UseKind::Variable => tables.variable(new, &target) == Lookup::Available,
                UseKind::Function => tables.function(new, &target) == Lookup::Available,
            });
        }
    }
    let Some(unit) = &context.parse.unit else {
        return;
    };
    for external in &unit.0 {
        let ast::ExternalDeclarationData::Declaration(declaration) = &external.content else {
            continue;
        };
        let qualifier = match &declaration.content {
            ast::DeclarationData::InitDeclaratorList(list) => list.head.ty.qualifier.as_ref(),
            ast::DeclarationData::Block(block) => Some(&block.qualifier),
            _ => None,
        };
        for spec in qualifier.into_iter().flat_map(|q| q.qualifiers.iter()) {
            let word = match &spec.content {
                ast::TypeQualifierSpecData::Storage(s) => match s.content {
                    ast::StorageQualifierData::Attribute => "attribute",
                    ast::StorageQualifierData::Varying => "varying",
                    _ => continue,
                },
                _ => continue,
            };
            let rows = tables
                .qualifiers
                .iter()
                .filter(|q| q.name == word)
                .map(|q| &q.presence);
            if let Some(row) = deprecated_row(rows, &target) {
                report(context, out, word, node_span(spec), row, |new| {
                    tables.qualifier(new, &target) == Lookup::Available
                });
            }
        }
    }
}
