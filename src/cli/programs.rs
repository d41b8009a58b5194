//! Programs from `[[program]]` in `glint.toml` and scenes (`[[scene.program]]`,
//! or a manifest given with `--scene`): their shader globs expanded against
//! the folder of the file that declares them, their define sets, and what the
//! host provides.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

use super::config::ProgramConfig;
use super::{files, ToolError};
use crate::lint::program::HostInterface;

/// A macro definition: name and optional value.
pub type Define = (String, Option<String>);

#[derive(Debug, Clone)]
pub struct ResolvedProgram {
    pub name: String,
    pub files: Vec<PathBuf>,
    /// Define sets to compile the program with (at least one).
    pub permutations: Vec<Vec<Define>>,
    pub host: Option<HostInterface>,
}

fn defines(map: &std::collections::BTreeMap<String, String>) -> Vec<Define> {
    map.iter()
        .map(|(name, value)| (name.clone(), (!value.is_empty()).then(|| value.clone())))
        .collect()
}

fn is_glob(pattern: &str) -> bool {
    pattern.contains(['*', '?', '[', '{'])
}

/// The files of a program, in the order its patterns name them.
fn expand(base: &Path, program: &ProgramConfig) -> Result<Vec<PathBuf>, ToolError> {
    let mut found: Vec<PathBuf> = Vec::new();
    let mut walked: Option<Vec<PathBuf>> = None;
    for pattern in &program.shaders {
        let before = found.len();
        if is_glob(pattern) {
            let matcher = globset::Glob::new(pattern)
                .map_err(|e| {
                    ToolError::Usage(format!(
                        "program `{}`: `{pattern}` is not a glob: {e}",
                        program.name
                    ))
                })?
                .compile_matcher();
            let all = match &walked {
                Some(all) => all,
                None => walked.insert(files::collect(base).map_err(ToolError::Io)?),
            };
            for file in all {
                let relative = file.strip_prefix(base).unwrap_or(file);
                if matcher.is_match(relative) && !found.contains(file) {
                    found.push(file.clone());
                }
            }
        } else {
            // A missing file is reported when the program's files are read.
            let file = base.join(pattern);
            if !found.contains(&file) {
                found.push(file);
            }
        }
        if found.len() == before && is_glob(pattern) {
            return Err(ToolError::Io(format!(
                "program `{}`: `{pattern}` matches no shader under `{}`",
                program.name,
                base.display()
            )));
        }
    }
    Ok(found)
}

/// Resolves the programs declared in a file whose folder is `base`.
pub fn resolve(base: &Path, configs: &[ProgramConfig]) -> Result<Vec<ResolvedProgram>, ToolError> {
    let mut names = BTreeSet::new();
    let mut out = Vec::new();
    for config in configs {
        if !names.insert(config.name.clone()) {
            return Err(ToolError::Usage(format!(
                "two programs are named `{}`",
                config.name
            )));
        }
        let files = expand(base, config)?;
        let common = defines(&config.defines);
        let permutations = if config.permutations.is_empty() {
            vec![common]
        } else {
            config
                .permutations
                .iter()
                .map(|set| {
                    let mut all = common.clone();
                    all.extend(defines(set));
                    all
                })
                .collect()
        };
        let known =
            config.uniforms.is_some() || config.attributes.is_some() || config.lights.is_some();
        let host = known.then(|| HostInterface {
            lights: config.lights,
            uniforms: config
                .uniforms
                .as_ref()
                .map(|u| u.iter().cloned().collect()),
            attributes: config
                .attributes
                .as_ref()
                .map(|a| a.iter().cloned().collect()),
        });
        out.push(ResolvedProgram {
            name: config.name.clone(),
            files,
            permutations,
            host,
        });
    }
    Ok(out)
}

/// `NAME=VALUE NAME2` for display.
pub fn describe(defines: &[Define]) -> String {
    if defines.is_empty() {
        return "no defines".into();
    }
    defines
        .iter()
        .map(|(name, value)| match value {
            Some(value) => format!("{name}={value}"),
            None => name.clone(),
        })
        .collect::<Vec<_>>()
        .join(" ")
}

/// A path made absolute against the working directory and cleaned lexically
/// (`.` dropped, `..` applied): cheap identity for files found two ways.
pub fn normal(path: &Path) -> PathBuf {
    static CWD: std::sync::OnceLock<PathBuf> = std::sync::OnceLock::new();
    let absolute = if path.is_absolute() {
        path.to_path_buf()
    } else {
        CWD.get_or_init(|| std::env::current_dir().unwrap_or_default())
            .join(path)
    };
    let mut out = PathBuf::new();
    for component in absolute.components() {
        match component {
            std::path::Component::CurDir => {}
            std::path::Component::ParentDir => {
                out.pop();
            }
            other => out.push(other),
        }
    }
    out
}

/// How many permutations a run had, and how many were distinct.
#[derive(Debug, Clone, Copy, Default)]
pub struct PermutationCount {
    pub total: usize,
    pub distinct: usize,
}

/// The settings of one permutation.
pub fn with_defines(settings: &crate::lint::Settings, defines: &[Define]) -> crate::lint::Settings {
    let mut settings = settings.clone();
    settings.defines.extend(defines.iter().cloned());
    settings
}

/// Reads the files of the programs.
pub fn read(files: &[PathBuf]) -> Result<Vec<crate::lint::Input>, ToolError> {
    files
        .iter()
        .map(|file| super::read_input(file, None))
        .collect()
}

/// One distinct permutation of a program: its label, settings and inputs.
pub struct Variant {
    pub program: usize,
    pub label: Option<String>,
    pub settings: crate::lint::Settings,
    pub inputs: Vec<crate::lint::Input>,
    /// The token hash of each input under these settings.
    pub hashes: Vec<u128>,
}

/// Expands every program into its permutations and keeps those whose
/// preprocessed token streams differ from every earlier one of the program.
/// A program with one permutation is not hashed: its inputs' identity is the
/// define set. `hash` gives an input's token hash (through the cache).
pub fn variants(
    programs: &[ResolvedProgram],
    settings: &crate::lint::Settings,
    jobs: Option<usize>,
    known: &std::collections::HashMap<PathBuf, &crate::lint::Input>,
    hash: impl Fn(&crate::lint::Input, &crate::lint::Settings) -> u128 + Sync + Send,
) -> Result<(Vec<Variant>, PermutationCount), ToolError> {
    let mut count = PermutationCount::default();
    let mut candidates = Vec::new();
    for (index, program) in programs.iter().enumerate() {
        let mut inputs = Vec::new();
        for file in &program.files {
            match known.get(&normal(file)) {
                Some(input) => inputs.push(crate::lint::Input {
                    path: file.clone(),
                    ..(*input).clone()
                }),
                None => inputs.extend(read(std::slice::from_ref(file))?),
            }
        }
        for permutation in &program.permutations {
            count.total += 1;
            let label = (program.permutations.len() > 1).then(|| describe(permutation));
            candidates.push((
                index,
                label,
                with_defines(settings, permutation),
                inputs.clone(),
            ));
        }
    }
    let hashed = super::run_parallel(&candidates, jobs, |(program, _, settings, inputs)| {
        if programs[*program].permutations.len() == 1 {
            let identity =
                xxhash_rust::xxh3::xxh3_128(format!("{:?}", settings.defines).as_bytes());
            return vec![identity; inputs.len()];
        }
        inputs
            .iter()
            .map(|input| hash(input, settings))
            .collect::<Vec<u128>>()
    });
    let mut seen = BTreeSet::new();
    let mut out = Vec::new();
    for ((program, label, settings, inputs), hashes) in candidates.into_iter().zip(hashed) {
        if !seen.insert((program, hashes.clone())) {
            continue;
        }
        count.distinct += 1;
        out.push(Variant {
            program,
            label,
            settings,
            inputs,
            hashes,
        });
    }
    Ok((out, count))
}
