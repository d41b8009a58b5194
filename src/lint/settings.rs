//! Resolved settings for one run: what the config file and the command line said.
//! The CLI builds them; the engine only reads them.

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use super::diagnostic::Severity;
use super::rule::Rule;
use crate::sema::version::Profile;
use crate::syntax::Stage;

/// Which rules run: by code (`GL0101`), code prefix (`GL01`), name or category.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Selection {
    /// When set, only these run (plus `extend_select`); otherwise every rule enabled by default.
    pub select: Option<Vec<String>>,
    pub extend_select: Vec<String>,
    pub ignore: Vec<String>,
    pub severity: HashMap<String, Severity>,
}

pub fn selector_matches(selector: &str, rule: &Rule) -> bool {
    selector == "ALL"
        || selector == rule.name
        || selector == rule.category.name()
        || rule.code.starts_with(selector) && selector.starts_with("GL")
}

impl Selection {
    pub fn enabled(&self, rule: &Rule) -> bool {
        let selected = match &self.select {
            Some(select) => select.iter().any(|s| selector_matches(s, rule)),
            None => rule.category.enabled_by_default(),
        } || self.extend_select.iter().any(|s| selector_matches(s, rule));
        selected && !self.ignore.iter().any(|s| selector_matches(s, rule))
    }

    pub fn severity(&self, rule: &Rule) -> Severity {
        // The most specific selector wins: code, then name, then prefix, then category.
        let mut best: Option<(usize, Severity)> = None;
        for (selector, severity) in &self.severity {
            if !selector_matches(selector, rule) {
                continue;
            }
            let rank = if selector == rule.code {
                4
            } else if selector == rule.name {
                3
            } else if selector.starts_with("GL") {
                2
            } else {
                1
            };
            if best.is_none_or(|(r, _)| rank > r) {
                best = Some((rank, *severity));
            }
        }
        best.map_or(rule.default_severity(), |(_, s)| s)
    }

    /// Applies an override on top of this selection.
    pub fn merged(&self, other: &Selection) -> Selection {
        let mut merged = self.clone();
        if other.select.is_some() {
            merged.select = other.select.clone();
        }
        merged
            .extend_select
            .extend(other.extend_select.iter().cloned());
        merged.ignore.extend(other.ignore.iter().cloned());
        merged
            .severity
            .extend(other.severity.iter().map(|(k, v)| (k.clone(), *v)));
        merged
    }
}

/// Settings for files whose path matches a glob.
#[derive(Debug, Clone)]
pub struct PathOverride {
    pub pattern: globset::GlobMatcher,
    pub selection: Selection,
}

/// Lint a file once per stage, with a macro defined: `#if defined(VERTEX)` ... `#elif defined(FRAGMENT)`.
#[derive(Debug, Clone)]
pub struct CombinedStages {
    pub pattern: globset::GlobMatcher,
    pub stages: Vec<(Stage, String)>,
}

#[derive(Debug, Clone)]
pub struct Settings {
    pub selection: Selection,
    pub overrides: Vec<PathOverride>,
    /// The version of a shader without `#version`.
    pub default_version: (u16, Profile),
    /// Whether `default_version` came from the config or the command line.
    pub default_version_configured: bool,
    pub include_roots: Vec<PathBuf>,
    pub allow_include_outside_roots: bool,
    pub defines: Vec<(String, Option<String>)>,
    pub stage_patterns: Vec<(globset::GlobMatcher, Stage)>,
    pub combined: Vec<CombinedStages>,
    pub max_syntax_errors: usize,
    /// The target supports `GL_ARB_compatibility`, so `#version 140` keeps the
    /// compatibility builtins.
    pub arb_compatibility: bool,
    /// Shaders are compiled to SPIR-V for Vulkan (GL_KHR_vulkan_glsl), which
    /// allows `set`, `push_constant`, `constant_id`, `input_attachment_index`.
    pub vulkan: bool,
    /// Compute each shader's minimum version and needless extensions
    /// (`check --min-version`); costs a check per candidate version.
    pub min_version: bool,
    /// The cost profile of `rules/cost.toml` for the cost rules (`scalar`, `vec4`).
    pub cost_profile: String,
    /// `costly-divergence` reports a branch whose divergence adds more than
    /// this share of the shader's divergent cost.
    pub cost_threshold: f64,
    /// A file may preprocess to this many times its own tokens (and its
    /// includes'), plus `lint::limits::EXPANSION_ALLOWANCE`; past it, a
    /// `resource-limit` diagnostic ends the file's check.
    pub max_expansion: u64,
    /// `exclude`: files a folder walk skips (a file named on the command line is checked).
    pub exclude: Vec<globset::GlobMatcher>,
    /// `ranges`: the values globals (uniforms, inputs) take, by name, for the
    /// range analysis (`flow::ranges`).
    pub ranges: Vec<crate::flow::ranges::GivenRange>,
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            selection: Selection::default(),
            overrides: Vec::new(),
            default_version: (110, Profile::Compatibility),
            default_version_configured: false,
            include_roots: Vec::new(),
            allow_include_outside_roots: false,
            defines: Vec::new(),
            stage_patterns: Vec::new(),
            combined: Vec::new(),
            max_syntax_errors: 20,
            arb_compatibility: false,
            vulkan: false,
            min_version: false,
            cost_profile: "scalar".into(),
            cost_threshold: 0.25,
            max_expansion: crate::lint::limits::DEFAULT_EXPANSION_FACTOR,
            exclude: Vec::new(),
            ranges: Vec::new(),
        }
    }
}

impl Settings {
    /// The target's name in `rules/extensions.toml` (`target_env`).
    pub fn target_env(&self) -> &'static str {
        if self.vulkan {
            "vulkan"
        } else {
            "opengl"
        }
    }

    /// The selection in force for `path`, after per-path overrides.
    pub fn selection_for(&self, path: &Path) -> Selection {
        let mut selection = self.selection.clone();
        for path_override in &self.overrides {
            if path_override.pattern.is_match(path) {
                selection = selection.merged(&path_override.selection);
            }
        }
        selection
    }

    pub fn stage_for(&self, path: &Path) -> Option<Stage> {
        self.stage_patterns
            .iter()
            .find(|(pattern, _)| pattern.is_match(path))
            .map(|(_, stage)| *stage)
    }

    pub fn combined_for(&self, path: &Path) -> Option<&CombinedStages> {
        self.combined.iter().find(|c| c.pattern.is_match(path))
    }
}
