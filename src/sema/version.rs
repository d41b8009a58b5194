//! The version and profile a shader is compiled as, resolved from its `#version`
//! line, the config or the default.

use serde::Serialize;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Profile {
    Core,
    Compatibility,
    Es,
}

impl Profile {
    pub fn parse(word: &str) -> Option<Profile> {
        match word {
            "core" => Some(Profile::Core),
            "compatibility" => Some(Profile::Compatibility),
            "es" => Some(Profile::Es),
            _ => None,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Profile::Core => "core",
            Profile::Compatibility => "compatibility",
            Profile::Es => "es",
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum VersionSource {
    Directive,
    Default,
    Config,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct ShaderVersion {
    pub number: u16,
    pub profile: Profile,
    pub source: VersionSource,
}

impl ShaderVersion {
    pub fn is_es(&self) -> bool {
        self.profile == Profile::Es
    }

    /// `1.20`, `3.30`, `3.00 es`: the version as the specifications name it.
    pub fn spelled(&self) -> String {
        let base = format!("{}.{:02}", self.number / 100, self.number % 100);
        if self.is_es() {
            format!("{base} es")
        } else {
            base
        }
    }
}

/// A version written as on the command line or in the config: `110`, `100es`, `330core`, `300 es`.
pub fn parse_version_spec(text: &str) -> Option<(u16, Option<Profile>)> {
    let text = text.trim();
    let digits: String = text.chars().take_while(|c| c.is_ascii_digit()).collect();
    let number: u16 = digits.parse().ok()?;
    let rest = text[digits.len()..].trim();
    let profile = if rest.is_empty() {
        None
    } else {
        Some(Profile::parse(rest)?)
    };
    Some((number, profile))
}
