//! Rules about `#extension` directives, driven by `rules/extensions.toml`.

pub mod extension_all_behavior;
pub mod extension_warn_use;
pub mod invalid_extension_behavior;
pub mod misplaced_extension;
pub mod needless_extension;
pub mod unknown_extension;
pub mod unknown_extension_required;

use crate::lint::diagnostic::Diagnostic;
use crate::sema::tables::tables;
use crate::syntax::directives::{ExtensionDirective, Word};

/// The active directives with a well-formed name and behaviour.
fn well_formed(
    directives: &[ExtensionDirective],
) -> impl Iterator<Item = (&Word, &Word, &ExtensionDirective)> {
    directives
        .iter()
        .filter(|d| !d.masked && d.has_colon)
        .filter_map(|d| {
            let name = d.name.as_ref()?;
            let behavior = d.behavior.as_ref()?;
            Some((name, behavior, d))
        })
}

/// An extension name that the table does not know (and is not `all`).
fn is_unknown(name: &str) -> bool {
    name != "all" && tables().extension(name).is_none()
}

fn with_suggestion(diagnostic: Diagnostic, name: &str) -> Diagnostic {
    match tables().closest_extension(name) {
        Some(closest) => diagnostic.help(format!("did you mean `{closest}`?")),
        None => diagnostic.help("check the name against the extension's specification"),
    }
}
