use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::lint::names;
use crate::sema::builtins::{builtins, LayoutLimit, LayoutRow};
use crate::sema::consteval;
use crate::sema::resolve::node_span;
use crate::syntax::ast;

declare_rule! {
    /// ## What it does
    /// Reports a `layout` value above what every implementation must allow:
    /// `vertices` above `gl_MaxPatchVertices`, `max_vertices` above
    /// `gl_MaxGeometryOutputVertices`, `local_size_*` above
    /// `gl_MaxComputeWorkGroupSize`, a sampler, image or atomic-counter
    /// `binding` at or above its unit count. The limits are the `limits` of
    /// `rules/layout.toml`, and their minimum values come from the builtin
    /// constant table for the shader's version.
    ///
    /// ## Why is this bad?
    /// The specification makes a value above the implementation's maximum a
    /// compile-time error, and only the minimum maximum is guaranteed: the
    /// shader compiles on drivers that allow more and fails on those that do
    /// not.
    ///
    /// ## Example
    /// ```glsl
    /// // file: example.comp
    /// #version 430
    /// layout(local_size_x = 2048) in;
    /// void main() {}
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// // file: example.comp
    /// #version 430
    /// layout(local_size_x = 1024) in;
    /// void main() {}
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §7.3 "Built-In Constants" (the minimum values), §4.4.1,
    /// §4.4.2 and §4.4.6 (values above the implementation's maximum are
    /// errors).
    pub static BEYOND_MINIMUM_LIMIT = {
        code: "GL0513",
        name: "beyond-minimum-limit",
        category: Portability,
        stages: None,
        fix: None,
        check: check,
    }
}

fn storage_word(qualifier: &ast::TypeQualifier) -> Option<&'static str> {
    qualifier.qualifiers.iter().find_map(|q| match &q.content {
        ast::TypeQualifierSpecData::Storage(s) => match s.content {
            ast::StorageQualifierData::In => Some("in"),
            ast::StorageQualifierData::Out => Some("out"),
            ast::StorageQualifierData::Uniform => Some("uniform"),
            ast::StorageQualifierData::Buffer => Some("buffer"),
            _ => None,
        },
        _ => None,
    })
}

/// The minimum value of a limit's constant for the shader's target.
fn minimum(context: &LintContext<'_>, limit: &LayoutLimit) -> Option<i64> {
    let target = names::target(context, &context.enabled_extensions);
    builtins()
        .variable_rows(&limit.constant)
        .filter(|row| row.presence.available(&target).is_ok())
        .find_map(|row| match row.value.as_ref()? {
            serde_json::Value::Number(n) => n.as_i64(),
            serde_json::Value::Array(items) => items.get(limit.index)?.as_i64(),
            _ => None,
        })
}

fn judge(
    context: &LintContext<'_>,
    qualifier: &ast::TypeQualifier,
    position: &str,
    type_name: &str,
    out: &mut Vec<Diagnostic>,
) {
    let normal = |s: &str| s.replace('_', "").to_ascii_lowercase();
    for spec in &qualifier.qualifiers {
        let ast::TypeQualifierSpecData::Layout(layout) = &spec.content else {
            continue;
        };
        for id in &layout.ids {
            let ast::LayoutQualifierSpecData::Identifier(name, Some(value)) = &id.content else {
                continue;
            };
            let Some(n) = consteval::literal_integer(value) else {
                continue;
            };
            let rows: Vec<&LayoutRow> = builtins()
                .layouts
                .iter()
                .filter(|r| r.name.eq_ignore_ascii_case(&name.0) && !r.limits.is_empty())
                .filter(|r| r.positions.iter().any(|p| p == position))
                .collect();
            for row in rows {
                for limit in &row.limits {
                    if !limit.types.is_empty()
                        && !limit
                            .types
                            .iter()
                            .any(|t| normal(type_name).contains(&normal(t)))
                    {
                        continue;
                    }
                    let Some(max) = minimum(context, limit) else {
                        continue;
                    };
                    let beyond = if limit.exclusive { n >= max } else { n > max };
                    if !beyond {
                        continue;
                    }
                    let bound = if limit.exclusive {
                        format!("below {max}")
                    } else {
                        format!("at most {max}")
                    };
                    out.push(
                        Diagnostic::new(
                            &BEYOND_MINIMUM_LIMIT,
                            node_span(&**value),
                            format!(
                                "`{} = {n}` is beyond what every implementation allows",
                                row.name
                            ),
                        )
                        .note(format!(
                            "`{}` is at least {max} here, so only {bound} is portable ({})",
                            limit.constant, row.limits_spec
                        ))
                        .help(format!(
                            "keep `{}` {bound}, or check `{}` on the target",
                            row.name, limit.constant
                        )),
                    );
                    return;
                }
            }
        }
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let Some(unit) = &context.parse.unit else {
        return;
    };
    for external in &unit.0 {
        let ast::ExternalDeclarationData::Declaration(declaration) = &external.content else {
            continue;
        };
        match &declaration.content {
            ast::DeclarationData::InitDeclaratorList(list) => {
                let Some(qualifier) = &list.head.ty.qualifier else {
                    continue;
                };
                if let Some(word) = storage_word(qualifier) {
                    let type_name = format!("{:?}", list.head.ty.ty.ty.content);
                    judge(context, qualifier, word, &type_name, out);
                }
            }
            ast::DeclarationData::TypeOnly(qualifier) => {
                if let Some(word) = storage_word(qualifier) {
                    judge(context, qualifier, &format!("{word} default"), "", out);
                }
            }
            _ => {}
        }
    }
}
