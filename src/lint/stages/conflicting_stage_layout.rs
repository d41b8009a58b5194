use super::{default_layouts, needs, DefaultLayout};
use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::syntax::Stage;

declare_rule! {
    /// ## What it does
    /// Reports standalone layout declarations of one shader that disagree:
    /// two primitive modes of a tessellation evaluation shader, two input or
    /// output primitives of a geometry shader, one setting (`vertices`,
    /// `max_vertices`, `local_size_x`, a geometry shader's `invocations`,
    /// `GL_OVR_multiview`'s `num_views`...) declared with two values, two settings that exclude each other
    /// (`local_size_variable` with `local_size_x`, the two derivative groups
    /// of `GL_NV_compute_shader_derivatives`), and a fixed workgroup size
    /// that a derivative group cannot divide.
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
    /// same", "only one of these is accepted"); ARB_compute_variable_group_size (§4.4.1.4 edit);
    /// GLSL_NV_compute_shader_derivatives (§4.4.1.4 edit); OVR_multiview.txt ("all those declarations must
    /// set num_views to the same value"). The settings with one value, the exclusions and the multiples
    /// are the `one_value`, `excludes`, `local_size_multiple` and `local_size_total_multiple` columns of
    /// `rules/layout.toml`.
    pub static CONFLICTING_STAGE_LAYOUT = {
        code: "GL0505",
        name: "conflicting-stage-layout",
        category: Semantic,
        stages: Some(&[Stage::Vertex, Stage::TessControl, Stage::TessEvaluation, Stage::Geometry, Stage::Compute]),
        fix: None,
        check: check,
    }
}

/// The setting as the table spells it (`derivative_group_quadsNV`; the
/// layout's id is lower case) with its value.
fn shown(l: &DefaultLayout) -> String {
    let name = crate::sema::builtins::builtins()
        .stage_layout(&l.id, l.storage)
        .map_or(l.id.as_str(), |row| row.name.as_str());
    match l.value {
        Some(v) => format!("{name} = {v}"),
        None => name.to_string(),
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
    // Settings a stage need not declare but must declare alike wherever it
    // does (`one_value` in `rules/layout.toml`: a geometry shader's
    // `invocations`, `num_views`).
    let table = crate::sema::builtins::builtins();
    let mut settings: Vec<(&'static str, Vec<&str>)> = Vec::new();
    for l in &layouts {
        let one_value = table
            .stage_layout(&l.id, l.storage)
            .is_some_and(|row| row.one_value);
        if one_value
            && !settings
                .iter()
                .any(|(s, w)| *s == l.storage && w[0] == l.id)
        {
            settings.push((l.storage, vec![l.id.as_str()]));
        }
    }
    let needed = needed.map(|(storage, words, one_of)| (*storage, words.to_vec(), *one_of));
    let settings = settings
        .into_iter()
        .map(|(storage, words)| (storage, words, false));
    for (storage, words, one_of) in needed.chain(settings) {
        let found: Vec<&DefaultLayout> = layouts
            .iter()
            .filter(|l| l.storage == storage && words.contains(&l.id.as_str()))
            .collect();
        for (i, other) in found.iter().enumerate() {
            let earlier = found[..i].iter().find(|first| {
                if one_of {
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
    exclusions(&layouts, out);
    if stage == Stage::Compute {
        workgroup_multiples(context, &layouts, out);
    }
}

/// Settings whose rows exclude each other (`excludes` in `rules/layout.toml`),
/// reported at the later one.
fn exclusions(layouts: &[DefaultLayout], out: &mut Vec<Diagnostic>) {
    let table = crate::sema::builtins::builtins();
    for (i, later) in layouts.iter().enumerate() {
        let earlier = layouts[..i].iter().find(|first| {
            first.storage == later.storage
                && [(*first, later), (later, *first)].iter().any(|(a, b)| {
                    table.stage_layout(&a.id, a.storage).is_some_and(|row| {
                        row.excludes.iter().any(|e| e.eq_ignore_ascii_case(&b.id))
                    })
                })
        });
        if let Some(first) = earlier {
            out.push(
                Diagnostic::new(
                    &CONFLICTING_STAGE_LAYOUT,
                    later.span,
                    format!(
                        "`{}` cannot be declared with `{}`",
                        shown(later),
                        shown(first)
                    ),
                )
                .label(first.span, "declared here first")
                .note("the specification makes declaring both in one shader a compile-time error")
                .help("keep one of the two"),
            );
        }
    }
}

/// A derivative group needs a fixed workgroup size of the row's multiples
/// (`local_size_multiple`, `local_size_total_multiple`). An undeclared
/// dimension is 1; a size from a specialization constant is not known here.
fn workgroup_multiples(
    context: &LintContext<'_>,
    layouts: &[DefaultLayout],
    out: &mut Vec<Diagnostic>,
) {
    const DIMENSIONS: [&str; 3] = ["local_size_x", "local_size_y", "local_size_z"];
    let value = |l: &DefaultLayout| {
        l.value.or_else(|| {
            l.expression
                .and_then(|id| context.folded.get(&id))
                .and_then(|v| v.integer())
        })
    };
    let mut size = [1i64; 3];
    let mut declared = None;
    for l in layouts.iter().filter(|l| l.storage == "in") {
        if l.id.starts_with("local_size_") && l.id.ends_with("_id") {
            return;
        }
        if let Some(d) = DIMENSIONS.iter().position(|d| *d == l.id) {
            let Some(v) = value(l) else { return };
            size[d] = v;
            declared.get_or_insert(l.span);
        }
    }
    let Some(size_span) = declared else { return };
    let table = crate::sema::builtins::builtins();
    for l in layouts.iter().filter(|l| l.storage == "in") {
        let Some(row) = table.stage_layout(&l.id, l.storage) else {
            continue;
        };
        let shown_size = format!("{} x {} x {}", size[0], size[1], size[2]);
        for (d, multiple) in row.local_size_multiple.iter().enumerate() {
            if *multiple > 1 && size[d] % multiple != 0 {
                out.push(
                    Diagnostic::new(
                        &CONFLICTING_STAGE_LAYOUT,
                        l.span,
                        format!(
                            "`{}` needs `{}` to be a multiple of {multiple}, and the workgroup is {shown_size}",
                            row.name, DIMENSIONS[d]
                        ),
                    )
                    .label(size_span, "workgroup size declared here")
                    .note("derivatives are taken over groups of invocations that must tile the workgroup; any other size is a compile-time error")
                    .help(format!("make `{}` a multiple of {multiple}", DIMENSIONS[d])),
                );
            }
        }
        if let Some(multiple) = row.local_size_total_multiple {
            let total = size[0].saturating_mul(size[1]).saturating_mul(size[2]);
            if multiple > 1 && total % multiple != 0 {
                out.push(
                    Diagnostic::new(
                        &CONFLICTING_STAGE_LAYOUT,
                        l.span,
                        format!(
                            "`{}` needs a workgroup whose size is a multiple of {multiple}, and it is {shown_size} = {total}",
                            row.name
                        ),
                    )
                    .label(size_span, "workgroup size declared here")
                    .note("derivatives are taken over groups of invocations that must tile the workgroup; any other size is a compile-time error")
                    .help(format!("make the total workgroup size a multiple of {multiple}")),
                );
            }
        }
    }
}
