//! `glint.toml`: found by walking up from the working directory, or given with
//! `--config`. A malformed file is a tool error (exit 2) that points into the TOML.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use serde::Deserialize;

use crate::lint::registry::RULES;
use crate::lint::settings::{selector_matches, CombinedStages, PathOverride, Selection, Settings};
use crate::lint::Severity;
use crate::sema::version::{parse_version_spec, Profile};
use crate::syntax::Stage;

pub const FILE_NAME: &str = "glint.toml";

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
pub struct ConfigFile {
    pub select: Option<Vec<String>>,
    #[serde(default)]
    pub extend_select: Vec<String>,
    #[serde(default)]
    pub ignore: Vec<String>,
    /// Rule code, name, prefix or category → severity.
    #[serde(default)]
    pub severity: BTreeMap<String, String>,
    /// `110`, `100es`, `330 core`.
    pub default_version: Option<String>,
    #[serde(default)]
    pub include: Vec<PathBuf>,
    /// Globs of files a folder walk skips.
    #[serde(default)]
    pub exclude: Vec<String>,
    #[serde(default)]
    pub allow_include_outside_roots: bool,
    /// The target supports `GL_ARB_compatibility` (matters for `#version 140`).
    #[serde(default)]
    pub arb_compatibility: bool,
    /// `opengl` (default) or `vulkan`: what the shaders are compiled for.
    pub target_env: Option<String>,
    /// Report each shader's minimum `#version` and needless extensions.
    #[serde(default)]
    pub min_version: bool,
    /// The cost profile for the cost rules: `scalar` (default) or `vec4`.
    pub cost_profile: Option<String>,
    /// `costly-divergence` threshold: the share of the shader's divergent cost
    /// a branch's divergence may add (default 0.25).
    pub cost_threshold: Option<f64>,
    /// The cap on preprocessed tokens, as a factor of the source's tokens (default 64).
    pub max_expansion: Option<u64>,
    /// Macro name → value (`""` for a plain `#define NAME`).
    #[serde(default)]
    pub defines: BTreeMap<String, String>,
    /// Glob → stage.
    #[serde(default)]
    pub stages: BTreeMap<String, String>,
    #[serde(default)]
    pub combined: Vec<CombinedConfig>,
    #[serde(default)]
    pub overrides: Vec<OverrideConfig>,
    /// Programs to link: `[[program]]`.
    #[serde(default)]
    pub program: Vec<ProgramConfig>,
    /// The programs the application uses: `[[scene.program]]`.
    pub scene: Option<SceneConfig>,
    /// Global name → `[low, high]`: the values a uniform or input takes, for
    /// the range analysis of the numeric rules (`ranges = { shininess = [1, 128] }`).
    #[serde(default)]
    pub ranges: BTreeMap<String, Vec<toml::Value>>,
}

/// A program: its shaders (paths or globs, relative to the config's folder),
/// the macros it is compiled with, and for scenes its permutations and what
/// the host provides.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
pub struct ProgramConfig {
    pub name: String,
    pub shaders: Vec<String>,
    /// Macro name → value (`""` for a plain `#define NAME`).
    #[serde(default)]
    pub defines: BTreeMap<String, String>,
    /// Define sets, each compiled on top of `defines`; none means one, empty.
    #[serde(default)]
    pub permutations: Vec<BTreeMap<String, String>>,
    /// The uniforms the host sets; absent when not known.
    pub uniforms: Option<Vec<String>>,
    /// The vertex attributes the host binds; absent when not known.
    pub attributes: Option<Vec<String>>,
    /// How many fixed-function lights (`gl_LightSource[i]`) the scene enables.
    pub lights: Option<u32>,
}

/// A scene: the programs an application actually uses (`[scene]` in
/// `glint.toml`, or a file given with `--scene` holding `[[program]]` entries).
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
pub struct SceneConfig {
    #[serde(default)]
    pub program: Vec<ProgramConfig>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
pub struct CombinedConfig {
    pub files: String,
    /// Stage → the macro defined for it.
    pub stages: BTreeMap<String, String>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
pub struct OverrideConfig {
    pub files: String,
    pub select: Option<Vec<String>>,
    #[serde(default)]
    pub extend_select: Vec<String>,
    #[serde(default)]
    pub ignore: Vec<String>,
    #[serde(default)]
    pub severity: BTreeMap<String, String>,
}

/// A config problem, with the byte range in the TOML it points at.
#[derive(Debug, thiserror::Error)]
#[error("{message}")]
pub struct ConfigError {
    pub path: PathBuf,
    pub text: String,
    pub message: String,
    pub span: Option<std::ops::Range<usize>>,
}

pub fn find(start: &Path) -> Option<PathBuf> {
    let mut directory = Some(start);
    while let Some(dir) = directory {
        let candidate = dir.join(FILE_NAME);
        if candidate.is_file() {
            return Some(candidate);
        }
        directory = dir.parent();
    }
    None
}

/// The settings a `glint.toml` gives, on top of the defaults: the public way
/// to load a config (the CLI adds its command-line options on top).
pub fn load_settings(config: &Path) -> Result<Settings, ConfigError> {
    let (file, text) = load(config)?;
    let mut settings = Settings::default();
    apply(&file, &text, config, &mut settings)?;
    Ok(settings)
}

/// The settings for the shader at `shader`: those of the `glint.toml` found
/// from the shader's folder upwards (the defaults when there is none), and
/// the config's path.
pub fn discover_settings(shader: &Path) -> Result<(Settings, Option<PathBuf>), ConfigError> {
    let folder = shader.parent().unwrap_or(Path::new("."));
    match find(folder) {
        Some(config) => Ok((load_settings(&config)?, Some(config))),
        None => Ok((Settings::default(), None)),
    }
}

/// One step from a config's root to a value: a key, an index in an array of
/// tables, or the element of a string array equal to a text.
#[derive(Clone, Copy)]
enum Step<'a> {
    Key(&'a str),
    Index(usize),
    Element(&'a str),
}

/// Where values are in the config's text, from toml_edit's spans: an error
/// points at the value the user wrote, not at its first spelling in the file.
struct Locator {
    document: Option<toml_edit::ImDocument<String>>,
}

impl Locator {
    fn new(text: &str) -> Locator {
        Locator {
            document: toml_edit::ImDocument::parse(text.to_owned()).ok(),
        }
    }

    fn span(&self, path: &[Step<'_>]) -> Option<std::ops::Range<usize>> {
        let mut item = self.document.as_ref()?.as_item();
        for step in path {
            item = match *step {
                Step::Key(key) => item.get(key)?,
                Step::Index(index) => item.get(index)?,
                Step::Element(wanted) => {
                    return item
                        .as_array()?
                        .iter()
                        .find(|value| value.as_str() == Some(wanted))?
                        .span();
                }
            };
        }
        item.span()
    }

    /// The span of `path`, else the first spelling of `needle`.
    fn find(&self, text: &str, path: &[Step<'_>], needle: &str) -> Option<std::ops::Range<usize>> {
        self.span(path).or_else(|| locate(text, needle))
    }
}

fn locate(text: &str, needle: &str) -> Option<std::ops::Range<usize>> {
    text.find(needle).map(|start| start..start + needle.len())
}

pub fn load(path: &Path) -> Result<(ConfigFile, String), ConfigError> {
    let text = std::fs::read_to_string(path).map_err(|e| ConfigError {
        path: path.to_owned(),
        text: String::new(),
        message: format!("cannot read the config: {e}"),
        span: None,
    })?;
    match toml::from_str::<ConfigFile>(&text) {
        Ok(config) => Ok((config, text)),
        Err(error) => Err(ConfigError {
            path: path.to_owned(),
            message: error
                .message()
                .trim()
                .to_lowercase()
                .trim_end_matches('.')
                .to_owned(),
            span: error.span(),
            text,
        }),
    }
}

fn severity_map(
    map: &BTreeMap<String, String>,
    text: &str,
    path: &Path,
    locator: &Locator,
    table: &[Step<'_>],
) -> Result<std::collections::HashMap<String, Severity>, ConfigError> {
    let mut out = std::collections::HashMap::new();
    for (key, value) in map {
        let mut at = table.to_vec();
        at.push(Step::Key(key));
        let severity = Severity::parse(value).ok_or_else(|| ConfigError {
            path: path.to_owned(),
            text: text.to_owned(),
            message: format!("`{value}` is not a severity (use error, warning, info or hint)"),
            span: locator.find(text, &at, &format!("\"{value}\"")),
        })?;
        if !RULES.iter().any(|r| selector_matches(key, r)) {
            return Err(ConfigError {
                path: path.to_owned(),
                text: text.to_owned(),
                message: format!("`{key}` selects no rule (see `glint rules`)"),
                span: locator.find(text, &at, key),
            });
        }
        out.insert(key.clone(), severity);
    }
    Ok(out)
}

/// Every selector of `select`, `extend-select` and `ignore` must select a rule.
fn check_selectors(
    lists: [(&str, &[String]); 3],
    text: &str,
    path: &Path,
    locator: &Locator,
    table: &[Step<'_>],
) -> Result<(), ConfigError> {
    for (key, selectors) in lists {
        for selector in selectors {
            if RULES.iter().any(|r| selector_matches(selector, r)) {
                continue;
            }
            let mut at = table.to_vec();
            at.extend([Step::Key(key), Step::Element(selector)]);
            return Err(ConfigError {
                path: path.to_owned(),
                text: text.to_owned(),
                message: format!("`{selector}` selects no rule (see `glint rules`)"),
                span: locator.find(text, &at, &format!("\"{selector}\"")),
            });
        }
    }
    Ok(())
}

fn glob(
    pattern: &str,
    text: &str,
    path: &Path,
    span: Option<std::ops::Range<usize>>,
) -> Result<globset::GlobMatcher, ConfigError> {
    let original = pattern;
    let pattern = if pattern.contains('/') || pattern.starts_with("**") {
        pattern.to_owned()
    } else {
        format!("**/{pattern}")
    };
    globset::GlobBuilder::new(&pattern)
        .literal_separator(false)
        .build()
        .map(|g| g.compile_matcher())
        .map_err(|e| ConfigError {
            path: path.to_owned(),
            text: text.to_owned(),
            message: format!("bad glob: {e}"),
            span: span.or_else(|| locate(text, original)),
        })
}

pub fn parse_default_version(value: &str) -> Option<(u16, Profile)> {
    let (number, profile) = parse_version_spec(value)?;
    let tables = crate::sema::tables::tables();
    let row = match profile {
        Some(Profile::Es) => tables.version(number, true)?,
        _ => tables.version(number, false)?,
    };
    Some((number, profile.unwrap_or_else(|| row.default_profile())))
}

/// Applies a config file on top of `settings`. Relative paths are relative to the config's folder.
pub fn apply(
    config: &ConfigFile,
    text: &str,
    path: &Path,
    settings: &mut Settings,
) -> Result<(), ConfigError> {
    let base = path.parent().unwrap_or(Path::new("."));
    let locator = Locator::new(text);
    let error = |message: String, at: &[Step<'_>], needle: &str| ConfigError {
        path: path.to_owned(),
        text: text.to_owned(),
        message,
        span: locator.find(text, at, needle),
    };
    check_selectors(
        [
            ("select", config.select.as_deref().unwrap_or_default()),
            ("extend-select", &config.extend_select),
            ("ignore", &config.ignore),
        ],
        text,
        path,
        &locator,
        &[],
    )?;
    settings.selection = Selection {
        select: config.select.clone(),
        extend_select: config.extend_select.clone(),
        ignore: config.ignore.clone(),
        severity: severity_map(
            &config.severity,
            text,
            path,
            &locator,
            &[Step::Key("severity")],
        )?,
    };
    if let Some(version) = &config.default_version {
        settings.default_version = parse_default_version(version).ok_or_else(|| {
            error(
                format!("`{version}` is not a GLSL version"),
                &[Step::Key("default-version")],
                version,
            )
        })?;
        settings.default_version_configured = true;
    }
    settings
        .include_roots
        .extend(config.include.iter().map(|p| base.join(p)));
    settings.allow_include_outside_roots |= config.allow_include_outside_roots;
    settings.arb_compatibility |= config.arb_compatibility;
    settings.min_version |= config.min_version;
    if let Some(profile) = &config.cost_profile {
        if !crate::flow::cost::profiles()
            .iter()
            .any(|p| &p.name == profile)
        {
            return Err(error(
                format!("`{profile}` is not a cost profile (scalar or vec4)"),
                &[Step::Key("cost-profile")],
                profile,
            ));
        }
        settings.cost_profile = profile.clone();
    }
    if let Some(threshold) = config.cost_threshold {
        if !(0.0..=1.0).contains(&threshold) {
            return Err(error(
                "`cost-threshold` must be between 0 and 1".into(),
                &[Step::Key("cost-threshold")],
                "cost-threshold",
            ));
        }
        settings.cost_threshold = threshold;
    }
    for (name, bounds) in &config.ranges {
        let number = |v: &toml::Value| v.as_float().or_else(|| v.as_integer().map(|n| n as f64));
        match bounds
            .iter()
            .map(number)
            .collect::<Option<Vec<f64>>>()
            .as_deref()
        {
            Some(&[lo, hi]) if lo <= hi && lo.is_finite() && hi.is_finite() => {
                settings.ranges.push(crate::flow::ranges::GivenRange {
                    name: name.clone(),
                    lo,
                    hi,
                    origin: format!("`ranges` in `{}`", FILE_NAME),
                });
            }
            _ => {
                return Err(error(
                    format!("`ranges.{name}` must be `[low, high]`, two numbers with low <= high"),
                    &[Step::Key("ranges"), Step::Key(name)],
                    name,
                ))
            }
        }
    }
    if let Some(factor) = config.max_expansion {
        if factor == 0 {
            return Err(ConfigError {
                path: path.to_owned(),
                message: "`max-expansion` must be at least 1".into(),
                span: locate(text, "max-expansion"),
                text: text.to_owned(),
            });
        }
        settings.max_expansion = factor;
    }
    if let Some(env) = &config.target_env {
        settings.vulkan = parse_target_env(env).ok_or_else(|| {
            error(
                format!("`{env}` is not a target environment (opengl or vulkan)"),
                &[Step::Key("target-env")],
                env,
            )
        })?;
    }
    for pattern in &config.exclude {
        let at = [Step::Key("exclude"), Step::Element(pattern)];
        // A pattern with a `/` is relative to the config's folder; one without matches anywhere.
        let anchored = if pattern.contains('/') {
            let folder = crate::cli::programs::normal(base);
            format!("{}/{}", folder.display(), pattern.trim_start_matches("./"))
        } else {
            pattern.clone()
        };
        settings
            .exclude
            .push(glob(&anchored, text, path, locator.span(&at))?);
    }
    for (name, value) in &config.defines {
        let value = (!value.is_empty()).then(|| value.clone());
        settings.defines.push((name.clone(), value));
    }
    for (pattern, stage) in &config.stages {
        let at = [Step::Key("stages"), Step::Key(pattern)];
        let parsed = Stage::parse(stage)
            .ok_or_else(|| error(format!("`{stage}` is not a stage"), &at, stage))?;
        settings
            .stage_patterns
            .push((glob(pattern, text, path, None)?, parsed));
    }
    for (index, combined) in config.combined.iter().enumerate() {
        let mut stages = Vec::new();
        for (stage, name) in &combined.stages {
            let parsed = Stage::parse(stage)
                .ok_or_else(|| error(format!("`{stage}` is not a stage"), &[], stage))?;
            stages.push((parsed, name.clone()));
        }
        stages.sort();
        let at = [
            Step::Key("combined"),
            Step::Index(index),
            Step::Key("files"),
        ];
        settings.combined.push(CombinedStages {
            pattern: glob(&combined.files, text, path, locator.span(&at))?,
            stages,
        });
    }
    for (index, item) in config.overrides.iter().enumerate() {
        let table = [Step::Key("overrides"), Step::Index(index)];
        check_selectors(
            [
                ("select", item.select.as_deref().unwrap_or_default()),
                ("extend-select", &item.extend_select),
                ("ignore", &item.ignore),
            ],
            text,
            path,
            &locator,
            &table,
        )?;
        let mut files = table.to_vec();
        files.push(Step::Key("files"));
        let mut severity = table.to_vec();
        severity.push(Step::Key("severity"));
        settings.overrides.push(PathOverride {
            pattern: glob(&item.files, text, path, locator.span(&files))?,
            selection: Selection {
                select: item.select.clone(),
                extend_select: item.extend_select.clone(),
                ignore: item.ignore.clone(),
                severity: severity_map(&item.severity, text, path, &locator, &severity)?,
            },
        });
    }
    Ok(())
}

/// `opengl` or `vulkan`: whether shaders target Vulkan.
pub fn parse_target_env(text: &str) -> Option<bool> {
    match text {
        "opengl" | "gl" => Some(false),
        "vulkan" => Some(true),
        _ => None,
    }
}
