//! The declarative tables under `rules/`, compiled into the binary and parsed once.
//! Rules query these; no version number is written in a rule.

use std::collections::{HashMap, HashSet};
use std::sync::OnceLock;

use serde::Deserialize;

use super::version::Profile;

#[derive(Debug, Deserialize)]
pub struct VersionRow {
    pub number: u16,
    pub es: bool,
    #[serde(default)]
    pub profiles: Vec<String>,
    #[serde(default)]
    pub profile_required: bool,
    pub default_profile: String,
    /// `first` (only comments and white space before it) or `first-line`.
    pub placement: String,
    pub placement_spec: String,
    pub spec: String,
    #[serde(default)]
    pub opengl: String,
    /// Shaders may be linked into one program only within one group (§3.3).
    pub link_group: String,
    pub link_spec: String,
    /// A vertex shader must write `gl_Position` (§7.1); later it is merely undefined.
    #[serde(default)]
    pub position_required: bool,
    #[serde(default)]
    pub position_spec: String,
    /// Interpolation qualifiers of matched outputs and inputs must be the same (§4.5).
    #[serde(default)]
    pub interpolation_must_match: bool,
    #[serde(default)]
    pub interpolation_spec: String,
    /// The auxiliary storage (`centroid`, `sample`) of matched outputs and
    /// inputs must be the same.
    #[serde(default)]
    pub auxiliary_must_match: bool,
    #[serde(default)]
    pub auxiliary_spec: String,
    /// The `invariant` qualification of matched outputs and inputs must be the same.
    #[serde(default)]
    pub invariance_must_match: bool,
    #[serde(default)]
    pub invariance_spec: String,
    /// Builtin inputs that may be declared `invariant` only if the previous
    /// stage's builtin output is: (input, output).
    #[serde(default)]
    pub invariant_builtin_pairs: Vec<(String, String)>,
    /// Same-named uniforms of the program must have the same precision.
    #[serde(default)]
    pub uniform_precision_must_match: bool,
    /// The members of matched blocks must have the same precisions.
    #[serde(default)]
    pub block_member_precision_must_match: bool,
    #[serde(default)]
    pub precision_spec: String,
    /// Uniforms must match when they are declared (GLSL ES), not only when
    /// statically used in both shaders (desktop GLSL).
    #[serde(default)]
    pub uniforms_match_when_declared: bool,
    #[serde(default)]
    pub uniforms_match_spec: String,
}

impl VersionRow {
    pub fn default_profile(&self) -> Profile {
        Profile::parse(&self.default_profile).unwrap_or(Profile::Compatibility)
    }

    pub fn allows_profile(&self, word: &str) -> bool {
        self.profiles.iter().any(|p| p == word)
    }
}

#[derive(Debug, Deserialize)]
pub struct ExtensionRow {
    pub name: String,
    pub spec: String,
    #[serde(default)]
    pub core_in: Option<u16>,
    #[serde(default)]
    pub es_core_in: Option<u16>,
    #[serde(default)]
    pub es_only: bool,
    #[serde(default)]
    pub min_version: Option<u16>,
    #[serde(default)]
    pub stages: Vec<String>,
    #[serde(default)]
    pub type_names: Vec<String>,
    /// Words the extension makes keywords (`patch` for tessellation).
    #[serde(default)]
    pub keywords: Vec<String>,
    /// `none` or `complete`; absent when glint does not catalogue its builtins.
    #[serde(default)]
    pub builtins: Option<String>,
    /// Desktop GLSL has it on without `#extension`, unless the shader disables it.
    #[serde(default)]
    pub implicit: bool,
    /// Enabling it brings the compatibility profile's builtins (`GL_ARB_compatibility`).
    #[serde(default)]
    pub compatibility_profile: bool,
    /// The target (`vulkan`) under which it is on without `#extension`.
    #[serde(default)]
    pub target_env: Option<String>,
    /// The macros it predefines, as (name, value).
    #[serde(default)]
    pub defines: Vec<(String, String)>,
    /// The function whose first argument may be a literal string
    /// (`debugPrintfEXT`, GL_EXT_debug_printf).
    #[serde(default)]
    pub string_argument: Option<String>,
}

#[derive(Debug, Deserialize)]
pub struct WordRow {
    pub text: String,
    #[serde(default)]
    pub desktop: Option<u16>,
    #[serde(default)]
    pub desktop_until: Option<u16>,
    #[serde(default)]
    pub es: Option<u16>,
    #[serde(default)]
    pub es_until: Option<u16>,
    /// Reserved at first, a keyword from this version on.
    #[serde(default)]
    pub desktop_keyword_from: Option<u16>,
    #[serde(default)]
    pub es_keyword_from: Option<u16>,
    #[serde(default = "yes")]
    pub glsl_lang: bool,
    pub spec: String,
}

fn yes() -> bool {
    true
}

impl WordRow {
    /// Whether the word is reserved at `version` but not (yet) a keyword:
    /// using it is an error there.
    pub fn only_reserved_at(&self, number: u16, es: bool) -> bool {
        let keyword_from = if es {
            self.es_keyword_from
        } else {
            self.desktop_keyword_from
        };
        self.reserved_at(number, es) && keyword_from.is_some_and(|from| number < from)
    }

    /// Whether the word is a keyword or a reserved word at `version`.
    pub fn reserved_at(&self, number: u16, es: bool) -> bool {
        let (from, until) = if es {
            (self.es, self.es_until)
        } else {
            (self.desktop, self.desktop_until)
        };
        match from {
            Some(from) => number >= from && until.is_none_or(|until| number < until),
            None => false,
        }
    }
}

/// A default precision GLSL ES predeclares (`rules/precision.toml`).
#[derive(Debug, Deserialize)]
pub struct PrecisionDefault {
    #[serde(rename = "type")]
    pub ty: String,
    pub precision: String,
    /// `[]`: every stage.
    #[serde(default)]
    pub stages: Vec<String>,
    pub spec: String,
}

#[derive(Deserialize)]
struct PrecisionFile {
    default: Vec<PrecisionDefault>,
}

#[derive(Deserialize)]
struct VersionFile {
    version: Vec<VersionRow>,
}

#[derive(Deserialize)]
struct ExtensionFile {
    extension: Vec<ExtensionRow>,
}

#[derive(Deserialize)]
struct WordFile {
    word: Vec<WordRow>,
}

pub struct Tables {
    pub precision_defaults: Vec<PrecisionDefault>,
    pub versions: Vec<VersionRow>,
    pub extensions: Vec<ExtensionRow>,
    pub words: Vec<WordRow>,
    extension_index: HashMap<String, usize>,
    masked_words: OnceLock<HashMap<(u16, bool), HashSet<&'static str>>>,
}

const VERSIONS: &str = include_str!(concat!(env!("OUT_DIR"), "/versions.json"));
const EXTENSIONS: &str = include_str!(concat!(env!("OUT_DIR"), "/extensions.json"));
const KEYWORDS: &str = include_str!(concat!(env!("OUT_DIR"), "/keywords.json"));
const PRECISION: &str = include_str!(concat!(env!("OUT_DIR"), "/precision.json"));

/// The tables, parsed on first use. A malformed table is a bug in glint and is
/// caught by the test suite, so parsing here may panic.
pub fn tables() -> &'static Tables {
    static TABLES: OnceLock<Tables> = OnceLock::new();
    TABLES.get_or_init(|| {
        let versions: VersionFile = serde_json::from_str(VERSIONS).expect("rules/versions.toml");
        let extensions: ExtensionFile =
            serde_json::from_str(EXTENSIONS).expect("rules/extensions.toml");
        let words: WordFile = serde_json::from_str(KEYWORDS).expect("rules/keywords.toml");
        let precision: PrecisionFile =
            serde_json::from_str(PRECISION).expect("rules/precision.toml");
        let extension_index = extensions
            .extension
            .iter()
            .enumerate()
            .map(|(i, e)| (e.name.clone(), i))
            .collect();
        Tables {
            precision_defaults: precision.default,
            versions: versions.version,
            extensions: extensions.extension,
            words: words.word,
            extension_index,
            masked_words: OnceLock::new(),
        }
    })
}

impl Tables {
    pub fn version(&self, number: u16, es: bool) -> Option<&VersionRow> {
        self.versions
            .iter()
            .find(|v| v.number == number && v.es == es)
    }

    /// The row for a `#version` number, whichever family it belongs to.
    pub fn version_by_number(&self, number: u16) -> Option<&VersionRow> {
        self.versions.iter().find(|v| v.number == number)
    }

    pub fn extension(&self, name: &str) -> Option<&ExtensionRow> {
        self.extension_index.get(name).map(|&i| &self.extensions[i])
    }

    /// The extensions that are on without `#extension` for a target
    /// (`vulkan`, `opengl`).
    pub fn target_extensions<'s>(
        &'s self,
        target: &'s str,
    ) -> impl Iterator<Item = &'s ExtensionRow> {
        self.extensions
            .iter()
            .filter(move |row| row.target_env.as_deref() == Some(target))
    }

    /// Words that glsl-lang treats as keywords but that `version` leaves free as names.
    pub fn masked_words(&self, number: u16, es: bool) -> &HashSet<&'static str> {
        let all = self.masked_words.get_or_init(|| {
            let tables: &'static Tables = tables();
            let mut map = HashMap::new();
            for row in &tables.versions {
                let set = tables
                    .words
                    .iter()
                    .filter(|w| w.glsl_lang && !w.reserved_at(row.number, row.es))
                    .map(|w| w.text.as_str())
                    .collect();
                map.insert((row.number, row.es), set);
            }
            map
        });
        static EMPTY: OnceLock<HashSet<&'static str>> = OnceLock::new();
        all.get(&(number, es))
            .unwrap_or_else(|| EMPTY.get_or_init(HashSet::new))
    }

    /// The row of a keyword or reserved word.
    pub fn word(&self, text: &str) -> Option<&WordRow> {
        self.words.iter().find(|w| w.text == text)
    }

    /// Names closest to `name` among the known extensions, for suggestions.
    pub fn closest_extension(&self, name: &str) -> Option<&str> {
        crate::sema::suggest::closest(name, self.extensions.iter().map(|e| e.name.as_str()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tables_parse_and_cite() {
        let tables = tables();
        assert!(tables.versions.len() >= 17);
        assert!(!tables.extensions.is_empty());
        for row in &tables.versions {
            assert!(!row.spec.is_empty(), "{} has no citation", row.number);
        }
        for row in &tables.extensions {
            assert!(!row.spec.is_empty(), "{} has no citation", row.name);
        }
        for row in &tables.words {
            assert!(!row.spec.is_empty(), "{} has no citation", row.text);
        }
    }

    #[test]
    fn legacy_words_are_free_in_110() {
        let masked = tables().masked_words(110, false);
        for word in ["sample", "patch", "subroutine"] {
            assert!(
                masked.contains(word),
                "{word} should be a free name in 1.10"
            );
        }
        assert!(!tables().masked_words(400, false).contains("sample"));
    }
}
