use super::{default_layouts, needs, DefaultLayout};
use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::syntax::Stage;

declare_rule! {
    /// ## What it does
    /// Reports standalone layout declarations of one shader that disagree:
    /// two primitive modes of a tessellation evaluation shader, two input or
    /// output primitives of a geometry shader, or one setting (`vertices`,
    /// `max_vertices`, `local_size_x`, a geometry shader's `invocations`...)
/// declared with two values.
    ///
    /// ## Why is this bad?
    /// A stage has one patch size, one primitive and one workgroup size; the
    /// specification makes disagreeing declarations a compile-time error.
    ///
    /// ## Example
    /// ```glsl
    /// // file: example.tesc
    /// #version 400 core
    /// layout(vertices = 3) out;
    /// layout(vertices = 4) out;
    /// void main() { gl_TessLevelOuter[0] = 1.0; }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// // file: example.tesc
    /// #version 400 core
    /// layout(vertices = 3) out;
    /// void main() { gl_TessLevelOuter[0] = 1.0; }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §4.4.1 and §4.4.2 (the tessellation, geometry and compute subsections: "must specify the
    /// same", "only one of these is accepted").
    pub static CONFLICTING_STAGE_LAYOUT = {
        code: "GL0505",
        name: "conflicting-stage-layout",
        category: Semantic,
        stages: Some(&[Stage::TessControl, Stage::TessEvaluation, Stage::Geometry, Stage::Compute]),
        fix: None,
        check: check,
    }
}

/// Settings a stage need not declare but must declare alike wherever it
/// does: a geometry shader's invocation count (GLSL 4.60 §4.4.1.2, "all
/// such declarations must specify the same count").
const SETTINGS: &[(Stage, &str, &[&str])] = &[(Stage::Geometry, "in", &["invocations"])];

fn shown(l: &DefaultLayout) -> String {
    match l.value {
        Some(v) => format!("{} = {v}", l.id),
        None => l.id.clone(),
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let (Some(unit), Some(stage)) = (&context.parse.unit, context.stage) else {
        return;
    };
    let mut layouts = default_layouts(unit);
    // Where a repeated name overrides the earlier ones in its declaration, only
    // the last occurrence of each name in a declaration counts.
    let target = crate::lint::names::target(context, &context.enabled_extensions);
    if crate::sema::builtins::builtins().feature("repeated-layout-overrides", &target) {
        let last: std::collections::HashMap<(usize, String), usize> = layouts
            .iter()
            .enumerate()
            .map(|(i, l)| ((l.declaration, l.id.clone()), i))
            .collect();
        let mut index = 0;
        layouts.retain(|l| {
            let keep = last[&(l.declaration, l.id.clone())] == index;
            index += 1;
            keep
        });
    }
    let needed = needs(stage)
        .iter()
        .map(|(storage, words, _, _, one_of)| (storage, words, one_of));
    let settings = SETTINGS
        .iter()
        .filter(|(s, _, _)| *s == stage)
        .map(|(_, storage, words)| (storage, words, &false));
    for (storage, words, one_of) in needed.chain(settings) {
        let found: Vec<&DefaultLayout> = layouts
            .iter()
            .filter(|l| l.storage == *storage && words.contains(&l.id.as_str()))
            .collect();
        for (i, other) in found.iter().enumerate() {
            let earlier = found[..i].iter().find(|first| {
                if *one_of {
                    first.id != other.id
                } else {
                    first.id == other.id && first.value != other.value
                }
            });
            if let Some(first) = earlier {
                out.push(
                    Diagnostic::new(
                        &CONFLICTING_STAGE_LAYOUT,
                        other.span,
                        format!(
                            "`{}` contradicts the earlier `{}`",
                            shown(other),
                            shown(first)
                        ),
                    )
                    .label(first.span, "declared here first")
                    .note("a stage has one primitive and one value for each of these settings")
                    .help("keep one declaration"),
                );
            }
        }
    }
}
