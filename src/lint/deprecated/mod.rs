//! Deprecated constructs: builtins and qualifiers marked deprecated by the
//! version (their rows in `rules/builtins`, `rules/qualifiers.toml`), with the
//! replacement from `rules/deprecations.toml`.

pub mod deprecated_builtin;
pub mod legacy_geometry_extension;

use crate::lint::names;
use crate::sema::builtins::{builtins, DeprecationRow, Presence, Target};

/// `1.30` from `130`.
pub fn dotted(number: u16) -> String {
    format!("{}.{:02}", number / 100, number % 100)
}

/// The first available row among `rows` that is deprecated at the target's version.
pub fn deprecated_row<'r>(
    rows: impl Iterator<Item = &'r Presence>,
    target: &Target<'_>,
) -> Option<&'r Presence> {
    if target.version.is_es() {
        return None;
    }
    let available: Vec<&Presence> = rows.filter(|p| p.available(target).is_ok()).collect();
    // Deprecated only if every row that makes it available here is deprecated.
    if available.is_empty()
        || !available
            .iter()
            .all(|p| p.deprecated_in.is_some_and(|d| target.version.number >= d))
    {
        return None;
    }
    available.first().copied()
}

/// The help for a deprecated or removed name: what to write instead.
pub fn replacement_help(name: &str) -> Option<(String, &'static DeprecationRow)> {
    let row = builtins().deprecation(name)?;
    let text = if row.replacement.contains(' ') || row.replacement.contains('`') {
        format!("use {} instead", row.replacement)
    } else {
        format!("use `{}` instead", row.replacement)
    };
    Some((text, row))
}

pub(crate) use names::target;
