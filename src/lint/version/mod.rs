//! Rules about the `#version` directive, driven by `rules/versions.toml`.

pub mod invalid_profile;
pub mod minimum_version;
pub mod missing_version;
pub mod repeated_version;
pub mod unknown_version;
pub mod version_not_first;

use crate::sema::tables::{tables, VersionRow};
use crate::sema::version::parse_version_spec;
use crate::syntax::directives::VersionDirective;

/// The table row the directive's number names, preferring the family its profile word implies.
fn row_of(directive: &VersionDirective) -> Option<&'static VersionRow> {
    let number = directive
        .number
        .as_ref()
        .and_then(|w| parse_version_spec(&w.text))?
        .0;
    let es = directive.profile.as_ref().is_some_and(|p| p.text == "es");
    tables()
        .version(number, es)
        .or_else(|| tables().version_by_number(number))
}
