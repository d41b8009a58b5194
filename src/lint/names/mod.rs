//! Rules about names: identifiers and functions that nothing declares, and
//! builtins that exist, but not in this version, profile or stage.

pub mod reserved_name;
pub mod type_not_available;
pub mod undeclared_function;
pub mod undeclared_identifier;

use std::collections::HashSet;

use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::sema::builtins::{Missing, Target};
use crate::sema::tables::tables;

/// An enabled extension whose builtins glint does not catalogue: a name glint
/// does not know may come from it, so glint does not call it undeclared.
pub fn uncatalogued_extension(extensions: &HashSet<String>) -> Option<&str> {
    let mut names: Vec<&String> = extensions.iter().collect();
    names.sort();
    names.into_iter().map(String::as_str).find(|name| {
        tables()
            .extension(name)
            .is_none_or(|row| !matches!(row.builtins.as_deref(), Some("none" | "complete")))
    })
}

/// What a rule must judge about the unresolved uses of `kind`: each use with
/// `Some(reasons)` when the builtin exists elsewhere, or `None` when nothing of
/// the name exists. Uses that recovery explains, that resolve to an available
/// builtin, or that an uncatalogued extension may provide are left out.
pub fn to_judge<'r>(
    context: &LintContext<'r>,
    kind: crate::sema::resolve::UseKind,
    lookup: impl Fn(&str, &Target<'_>) -> crate::sema::builtins::Lookup,
) -> Vec<(&'r crate::sema::resolve::Unresolved, Option<Vec<Missing>>)> {
    use crate::sema::builtins::Lookup;
    let Some(resolution) = context.resolution else {
        return Vec::new();
    };
    let extensions = &context.enabled_extensions;
    let target = target(context, extensions);
    let mut out = Vec::new();
    for unresolved in resolution.unresolved.iter().filter(|u| u.kind == kind) {
        // Declared in a region that syntax-error recovery removed.
        if context.parse.recovered_names.contains(&unresolved.name) {
            continue;
        }
        // A word an enabled extension makes a keyword (`demote;`), which the
        // parser reads as a name.
        if extension_keyword(&unresolved.name, extensions).is_some() {
            continue;
        }
        match lookup(&unresolved.name, &target) {
            Lookup::Available => {}
            Lookup::Unavailable(reasons) => {
                if !extension_may_provide(Some(&reasons), extensions) {
                    out.push((unresolved, Some(reasons)));
                }
            }
            Lookup::Unknown => {
                if !extension_may_provide(None, extensions) {
                    out.push((unresolved, None));
                }
            }
        }
    }
    out
}

/// The enabled extension that makes `name` a keyword, if any (the first by
/// name, so that output does not depend on the set's order).
pub fn extension_keyword<'e>(name: &str, extensions: &'e HashSet<String>) -> Option<&'e String> {
    extensions
        .iter()
        .filter(|e| {
            tables()
                .extension(e)
                .is_some_and(|row| row.keywords.iter().any(|k| k == name))
        })
        .min()
}

/// Whether a lookup's failure could be explained by an uncatalogued extension.
pub fn extension_may_provide(reasons: Option<&[Missing]>, extensions: &HashSet<String>) -> bool {
    let version_lacks = reasons.is_none_or(|reasons| {
        reasons.iter().any(|r| {
            matches!(
                r,
                Missing::TooOld { .. } | Missing::NotInFamily | Missing::WrongStage { .. }
            )
        })
    });
    version_lacks && uncatalogued_extension(extensions).is_some()
}

pub fn target<'a>(context: &LintContext<'_>, extensions: &'a HashSet<String>) -> Target<'a> {
    Target {
        version: context.version,
        stage: context.stage,
        extensions,
        arb_compatibility: context.settings.arb_compatibility,
    }
}

/// `GLSL 1.50 core`, `GLSL ES 3.00`, `GLSL 1.20`.
pub fn spelled(context: &LintContext<'_>) -> String {
    let version = context.version;
    let number = format!("{}.{:02}", version.number / 100, version.number % 100);
    if version.is_es() {
        format!("GLSL ES {number}")
    } else if tables()
        .version(version.number, false)
        .is_some_and(|row| !row.profiles.is_empty())
    {
        format!("GLSL {number} {}", version.profile.name())
    } else {
        format!("GLSL {number}")
    }
}

fn capitalised(word: &str) -> String {
    let mut chars = word.chars();
    chars
        .next()
        .map(|c| c.to_uppercase().chain(chars).collect())
        .unwrap_or_default()
}

fn dotted(number: u16) -> String {
    format!("{}.{:02}", number / 100, number % 100)
}

/// "`name` is not available in GLSL x.yz", with where it does exist. `extensions`
/// are the extensions of the builtin's rows (or the qualifier's), in any order.
pub fn not_available(
    rule: &'static crate::lint::rule::Rule,
    span: crate::syntax::Span,
    name: &str,
    reasons: &[Missing],
    context: &LintContext<'_>,
    extensions: impl Iterator<Item = String>,
) -> Diagnostic {
    let mut extensions: Vec<String> = extensions.collect();
    extensions.sort();
    extensions.dedup();
    let wrong_stage = !reasons.is_empty()
        && reasons
            .iter()
            .all(|r| matches!(r, Missing::WrongStage { .. }));
    let place = match context.stage {
        Some(stage) if wrong_stage => format!("{} shaders", stage.name()),
        _ => spelled(context),
    };
    let diagnostic = Diagnostic::new(rule, span, format!("`{name}` is not available in {place}"));
    explain_missing(diagnostic, name, reasons, context, &extensions)
}

/// Notes and help that say where a builtin does exist.
pub fn explain_missing(
    mut diagnostic: Diagnostic,
    name: &str,
    reasons: &[Missing],
    context: &LintContext<'_>,
    extensions: &[String],
) -> Diagnostic {
    let es = context.version.is_es();
    let family = if es { "GLSL ES " } else { "GLSL " };
    // A builtin of the target's own extensions (GL_KHR_vulkan_glsl): the
    // target is what is wrong, not the version.
    let targets: Vec<&str> = extensions
        .iter()
        .filter_map(|e| tables().extension(e))
        .filter_map(|row| row.target_env.as_deref())
        .collect();
    if !extensions.is_empty() && targets.len() == extensions.len() {
        let target = targets[0];
        return diagnostic
            .note(format!(
                "`{name}` exists only when compiling for {} ({})",
                capitalised(target),
                extensions.join(", ")
            ))
            .help(format!(
                "compile for it: `--target-env {target}`, or `target-env = \"{target}\"` in `glint.toml`"
            ));
    }
    // A builtin this version has in other stages: the stage is probably
    // wrong, and that is the one thing to say.
    let mut stages: Vec<&str> = reasons
        .iter()
        .filter_map(|r| match r {
            Missing::WrongStage { stages } => Some(stages.iter().map(String::as_str)),
            _ => None,
        })
        .flatten()
        .collect();
    if !stages.is_empty() {
        let order = |s: &&str| {
            crate::syntax::stage::Stage::parse(s).map_or(usize::MAX, |stage| stage as usize)
        };
        stages.sort_by_key(order);
        stages.dedup();
        let here = context
            .stage
            .map_or("shader of unknown stage", |s| s.name());
        if stages.len() >= 3 {
            // Everywhere but here: the stage is not what is wrong.
            return diagnostic
                .note(format!("`{name}` is not allowed in {here} shaders"))
                .help(format!(
                    "remove `{name}` here; it belongs to the other stages"
                ));
        }
        let first = stages[0];
        let extension = crate::syntax::stage::Stage::parse(first).map_or(first, |s| s.extension());
        return diagnostic
            .note(format!(
                "`{name}` exists only in {} shaders, and this one is checked as a {here} shader",
                stages.join(" and "),
            ))
            .help(format!(
                "if this is a {first} shader, name the file `.{extension}` or add `#pragma shader_stage({first})`"
            ));
    }
    let mut help: Option<String> = None;
    // "Only in GLSL ES" says nothing when a row of this family exists.
    let in_family = reasons.iter().any(|r| !matches!(r, Missing::NotInFamily));
    // Of several rows that arrive later, the earliest says it.
    let earliest = reasons
        .iter()
        .filter_map(|r| match r {
            Missing::TooOld { from } => Some(*from),
            _ => None,
        })
        .min();
    let reasons: Vec<&Missing> = reasons
        .iter()
        .filter(|r| !(in_family && matches!(r, Missing::NotInFamily)))
        .filter(|r| !matches!(r, Missing::TooOld { from } if Some(*from) != earliest))
        .collect();
    // An extension helps only where the version lacks the builtin, and only an
    // extension written for this family (no ES-only extension on desktop).
    let version_lacks = reasons
        .iter()
        .any(|r| matches!(r, Missing::TooOld { .. } | Missing::NotInFamily));
    let extensions: Vec<&String> = extensions
        .iter()
        .filter(|_| version_lacks)
        .filter(|name| es || !tables().extension(name).is_some_and(|row| row.es_only))
        // Nor one for other stages (GL_ARB_tessellation_shader in a vertex shader).
        .filter(|name| {
            let stages = tables().extension(name).map(|row| &row.stages);
            match (stages, context.stage) {
                (Some(stages), Some(stage)) if !stages.is_empty() => {
                    stages.iter().any(|s| s == stage.name())
                }
                _ => true,
            }
        })
        .collect();
    for reason in reasons {
        let note = match reason {
            Missing::NotInCore { since } => {
                if tables()
                    .version(context.version.number, false)
                    .is_some_and(|r| r.profiles.is_empty())
                {
                    help = Some(format!(
                        "under `#version {}` it exists only where the implementation supports `GL_ARB_compatibility` \
                         (set `arb-compatibility = true` in `glint.toml` if your target does), or use `#version 150 compatibility`",
                        context.version.number
                    ));
                    format!(
                        "GLSL {} removed `{name}` (it is part of `GL_ARB_compatibility`)",
                        dotted(*since)
                    )
                } else {
                    let instead = crate::lint::deprecated::replacement_help(name).map_or_else(
                        || "replace it with a declaration of your own".to_owned(),
                        |(help, _)| help,
                    );
                    help = Some(format!(
                        "use `#version {} compatibility`, or {instead}",
                        context.version.number
                    ));
                    format!("`{name}` exists in the compatibility profile, not in core (removed in GLSL {})", dotted(*since))
                }
            }
            Missing::TooOld { from } => {
                help.get_or_insert_with(|| {
                    format!(
                        "use `#version {from}{}` or later",
                        if es { " es" } else { "" }
                    )
                });
                format!("`{name}` exists from {family}{}", dotted(*from))
            }
            Missing::Gone { since } => {
                format!("`{name}` was removed in {family}{}", dotted(*since))
            }
            Missing::NotInFamily => {
                if es {
                    format!("`{name}` does not exist in GLSL ES")
                } else {
                    format!("`{name}` exists only in GLSL ES")
                }
            }
            Missing::WrongStage { stages } => {
                let list: Vec<String> = stages.to_vec();
                format!("`{name}` exists only in {} shaders", list.join(" and "))
            }
        };
        if !diagnostic.notes.contains(&note) {
            diagnostic = diagnostic.note(note);
        }
    }
    if !extensions.is_empty() {
        let list: Vec<String> = extensions
            .iter()
            .map(|e| format!("`#extension {e} : enable`"))
            .collect();
        let text = format!("or add {}", list.join(" or "));
        help = Some(match help {
            Some(existing) => format!("{existing}; {text}"),
            None => text.trim_start_matches("or ").to_owned(),
        });
    }
    match help {
        Some(help) => diagnostic.help(help),
        None => diagnostic,
    }
}
