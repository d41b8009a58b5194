//! The builtin tables under `rules/builtins/`: types, variables (inputs, outputs,
//! uniform state, constants) and functions, each row with the versions, profiles,
//! stages and extensions in which it exists. Loaded once.

use std::collections::{HashMap, HashSet};
use std::sync::OnceLock;

use serde::Deserialize;

use super::tables::tables;
use super::version::{Profile, ShaderVersion};
use crate::syntax::Stage;

/// When a builtin exists: the columns every builtin table shares.
#[derive(Debug, Clone, Default, Deserialize)]
pub struct Presence {
    #[serde(default)]
    pub stages: Vec<String>,
    #[serde(default)]
    pub desktop: Option<u16>,
    #[serde(default)]
    pub desktop_until: Option<u16>,
    #[serde(default)]
    pub removed_in_core: Option<u16>,
    #[serde(default)]
    pub deprecated_in: Option<u16>,
    #[serde(default)]
    pub es: Option<u16>,
    #[serde(default)]
    pub es_until: Option<u16>,
    #[serde(default)]
    pub extensions: Vec<String>,
    #[serde(default)]
    pub spec: String,
}

#[derive(Debug, Clone, Deserialize)]
pub struct TypeRow {
    pub name: String,
    #[serde(default)]
    pub kind: String,
    #[serde(flatten)]
    pub presence: Presence,
}

#[derive(Debug, Clone, Deserialize)]
pub struct VariableRow {
    pub name: String,
    #[serde(rename = "type", default)]
    pub ty: String,
    #[serde(default)]
    pub storage: String,
    /// A constant's value (the minimum an implementation must give): a number or an array.
    #[serde(default)]
    pub value: Option<serde_json::Value>,
    #[serde(flatten)]
    pub presence: Presence,
}

#[derive(Debug, Clone, Deserialize)]
pub struct FunctionRow {
    pub name: String,
    #[serde(default)]
    pub returns: String,
    #[serde(default)]
    pub params: Vec<String>,
    #[serde(flatten)]
    pub presence: Presence,
}

impl FunctionRow {
    /// (reads the argument, writes it) for parameter `i`, from its `out ` or
    /// `inout ` prefix; `None` past the last parameter.
    pub fn parameter_direction(&self, i: usize) -> Option<(bool, bool)> {
        let param = self.params.get(i)?;
        Some(if param.starts_with("out ") {
            (false, true)
        } else if param.starts_with("inout ") {
            (true, true)
        } else {
            (true, false)
        })
    }
}

/// A `layout(...)` qualifier identifier and where it may appear (`rules/layout.toml`).
#[derive(Debug, Clone, Deserialize)]
pub struct LayoutRow {
    pub name: String,
    /// `none` (a bare word) or `int` (`name = value`).
    pub value: String,
    #[serde(default)]
    pub min: Option<i64>,
    #[serde(default)]
    pub max: Option<i64>,
    /// `in`, `out block`, `uniform member`, `in default`...; empty for a `const`.
    #[serde(default)]
    pub positions: Vec<String>,
    #[serde(default)]
    pub vulkan_only: bool,
    /// Only on a redeclaration of this builtin (`origin_upper_left` on `gl_FragCoord`).
    #[serde(default)]
    pub only_on: Option<String>,
    /// The implementation limits the value is checked against, by builtin constant.
    #[serde(default)]
    pub limits: Vec<LayoutLimit>,
    #[serde(default)]
    pub limits_spec: String,
    /// For an image format: the component type of the images it fits
    /// (`float`, `int`, `uint`).
    #[serde(default)]
    pub image_format: Option<String>,
    /// For an image format: GLSL ES lets an image of this format be read and
    /// written (`r32f`, `r32i`, `r32ui`); every other format needs `readonly`
    /// or `writeonly` there.
    #[serde(default)]
    pub es_read_write: bool,
    /// For a standalone stage layout: every declaration of it in one shader
    /// gives the same value (`invocations`, `num_views`).
    #[serde(default)]
    pub one_value: bool,
    /// Identifiers the same qualifier must also give (`index` needs
    /// `location`).
    #[serde(default)]
    pub requires: Vec<String>,
    /// For a standalone stage layout: the identifiers the same shader may not
    /// also declare.
    #[serde(default)]
    pub excludes: Vec<String>,
    /// For a compute stage layout: what each dimension of a fixed workgroup
    /// size must be a multiple of (x, y, z).
    #[serde(default)]
    pub local_size_multiple: Vec<i64>,
    /// For a compute stage layout: what the total of a fixed workgroup size
    /// must be a multiple of.
    #[serde(default)]
    pub local_size_total_multiple: Option<i64>,
    #[serde(flatten)]
    pub presence: Presence,
}

/// A builtin constant that bounds a layout value; the spec gives its minimum
/// value, which every implementation must allow.
#[derive(Debug, Clone, Deserialize)]
pub struct LayoutLimit {
    pub constant: String,
    /// The component, for array constants (`gl_MaxComputeWorkGroupSize`).
    #[serde(default)]
    pub index: usize,
    /// Only for declarations whose type name contains one of these.
    #[serde(default)]
    pub types: Vec<String>,
    /// The value must be less than the constant (a 0-based binding), not at most.
    #[serde(default)]
    pub exclusive: bool,
}

#[derive(Deserialize)]
struct LayoutFile {
    #[serde(rename = "layout", default)]
    layouts: Vec<LayoutRow>,
}

/// A builtin function argument that must be a constant expression
/// (`rules/builtins/constant_arguments.toml`).
#[derive(Debug, Clone, Deserialize)]
pub struct ConstantArgumentRow {
    pub name: String,
    /// 0-based; ignored when `last`.
    #[serde(default)]
    pub argument: usize,
    #[serde(default)]
    pub last: bool,
    #[serde(default)]
    pub min: Option<i64>,
    #[serde(default)]
    pub max: Option<i64>,
    #[serde(default)]
    pub power_of_two: bool,
    /// Only when the argument has one of these types (`int`, `ivec2[4]`):
    /// an optional argument that other overloads replace by another.
    #[serde(default)]
    pub types: Vec<String>,
    /// Extensions that let the argument be any expression.
    #[serde(default)]
    pub lifted_by: Vec<String>,
    pub spec: String,
}

#[derive(Deserialize)]
struct ConstantArgumentFile {
    #[serde(rename = "argument", default)]
    arguments: Vec<ConstantArgumentRow>,
}

/// A builtin function argument that must name a variable of some storage
/// (`rules/builtins/argument_storage.toml`).
#[derive(Debug, Clone, Deserialize)]
pub struct ArgumentStorageRow {
    pub name: String,
    pub argument: usize,
    pub storage: Vec<String>,
    #[serde(default)]
    pub es_no_selection: bool,
    pub spec: String,
}

/// A builtin function that reads or writes the memory of its image argument
/// (`rules/builtins/memory_access.toml`).
#[derive(Debug, Clone, Deserialize)]
pub struct MemoryAccessRow {
    pub name: String,
    pub reads: bool,
    pub writes: bool,
    /// The image must be declared with a format layout qualifier.
    pub format: bool,
    pub spec: String,
}

#[derive(Deserialize)]
struct MemoryAccessFile {
    #[serde(rename = "access", default)]
    access: Vec<MemoryAccessRow>,
}

#[derive(Deserialize)]
struct ArgumentStorageFile {
    #[serde(rename = "argument", default)]
    arguments: Vec<ArgumentStorageRow>,
}

/// What replaces deprecated builtins, qualifiers and extensions
/// (`rules/deprecations.toml`); when they were deprecated is in their own rows.
#[derive(Debug, Clone, Deserialize)]
pub struct DeprecationRow {
    pub names: Vec<String>,
    pub kind: String,
    pub replacement: String,
    /// `rename`, `stage-rename`, `migrate` or `none`.
    pub fix: String,
    pub spec: String,
}

#[derive(Deserialize)]
struct DeprecationFile {
    #[serde(rename = "deprecation", default)]
    deprecations: Vec<DeprecationRow>,
}

/// How `glint migrate` replaces a compatibility builtin (`rules/migrations.toml`).
#[derive(Debug, Clone, Deserialize)]
pub struct MigrationRow {
    pub name: String,
    pub stage: String,
    #[serde(rename = "as")]
    pub becomes: String,
    #[serde(rename = "type")]
    pub ty: String,
    pub rename: String,
    pub meaning: String,
    /// Why there is no mechanical migration (`as = "none"`).
    #[serde(default)]
    pub reason: String,
    /// A fixed-function colour output (clamped per vertex, shaded by `glShadeModel`).
    #[serde(default)]
    pub color: bool,
    pub spec: String,
}

#[derive(Deserialize)]
struct MigrationFile {
    #[serde(rename = "migration", default)]
    migrations: Vec<MigrationRow>,
}

/// A language feature that some versions have (`rules/language.toml`).
#[derive(Debug, Clone, Deserialize)]
pub struct FeatureRow {
    pub name: String,
    #[serde(flatten)]
    pub presence: Presence,
}

#[derive(Deserialize)]
struct FeatureFile {
    #[serde(rename = "feature", default)]
    features: Vec<FeatureRow>,
}

#[derive(Debug, Clone, Deserialize)]
pub struct QualifierRow {
    pub name: String,
    #[serde(flatten)]
    pub presence: Presence,
}

#[derive(Deserialize)]
struct QualifierFile {
    #[serde(rename = "qualifier", default)]
    qualifiers: Vec<QualifierRow>,
}

#[derive(Deserialize)]
struct TypeFile {
    #[serde(rename = "type", default)]
    types: Vec<TypeRow>,
}

#[derive(Deserialize)]
struct VariableFile {
    #[serde(rename = "variable", default)]
    variables: Vec<VariableRow>,
    #[serde(rename = "struct", default)]
    structs: Vec<StructRow>,
    #[serde(rename = "unsized_array", default)]
    unsized_arrays: Vec<UnsizedArrayRow>,
    #[serde(rename = "sized_array", default)]
    sized_arrays: Vec<UnsizedArrayRow>,
    #[serde(rename = "redeclared_before_use", default)]
    redeclared_before_use: Vec<RedeclaredBeforeUseRow>,
}

/// A builtin variable whose first redeclaration must come before any use of
/// it (`[[redeclared_before_use]]` in `rules/builtins/variables.toml`).
#[derive(Debug, Clone, Deserialize)]
pub struct RedeclaredBeforeUseRow {
    pub name: String,
    pub spec: String,
}

/// A builtin array predeclared without a size, and the builtin constant that
/// bounds the size a shader gives it (`[[unsized_array]]` in
/// `rules/builtins/variables.toml`); or one predeclared with that constant
/// as its size (`[[sized_array]]`).
#[derive(Debug, Clone, Deserialize)]
pub struct UnsizedArrayRow {
    pub name: String,
    pub limit: String,
    /// How many units of the limit one element covers: the size is then
    /// `ceil(limit / per_element)` (`gl_SampleMask`, a bit per sample).
    #[serde(default)]
    pub per_element: Option<i64>,
    pub spec: String,
}

impl UnsizedArrayRow {
    /// The array's size (its bound, for one predeclared without a size)
    /// with every limit `factor` times its minimum.
    pub fn size(&self, factor: i64) -> Option<i64> {
        let limit = super::consteval::ImplementationLimits { factor }.limit(&self.limit)?;
        Some(match self.per_element {
            Some(per) if per > 0 => (limit + per - 1) / per,
            _ => limit,
        })
    }

    /// The size as the specification writes it: `gl_MaxDrawBuffers`,
    /// `(gl_MaxSamples + 31) / 32`.
    pub fn size_text(&self) -> String {
        match self.per_element {
            Some(per) if per > 1 => format!("({} + {}) / {per}", self.limit, per - 1),
            _ => self.limit.clone(),
        }
    }
}

/// A builtin struct type (`gl_LightSourceParameters`) and its fields.
#[derive(Debug, Clone, Deserialize)]
pub struct StructRow {
    pub name: String,
    #[serde(default)]
    pub fields: Vec<StructField>,
    #[serde(flatten)]
    pub presence: Presence,
}

#[derive(Debug, Clone, Deserialize)]
pub struct StructField {
    pub name: String,
    #[serde(rename = "type")]
    pub ty: String,
}

/// A built-in fragment input and the built-in outputs it is derived from
/// (`rules/builtins/varying_pairs.toml`).
#[derive(Debug, Clone, Deserialize)]
pub struct VaryingPairRow {
    pub input: String,
    pub outputs: Vec<String>,
    pub spec: String,
}

#[derive(Deserialize)]
struct VaryingPairFile {
    #[serde(rename = "pair", default)]
    pairs: Vec<VaryingPairRow>,
}

#[derive(Deserialize)]
struct FunctionFile {
    #[serde(rename = "function", default)]
    functions: Vec<FunctionRow>,
}

pub struct Builtins {
    pub qualifiers: Vec<QualifierRow>,
    pub features: Vec<FeatureRow>,
    pub layouts: Vec<LayoutRow>,
    pub deprecations: Vec<DeprecationRow>,
    pub migrations: Vec<MigrationRow>,
    pub constant_arguments: Vec<ConstantArgumentRow>,
    pub argument_storage: Vec<ArgumentStorageRow>,
    pub memory_access: Vec<MemoryAccessRow>,
    pub varying_pairs: Vec<VaryingPairRow>,
    pub types: Vec<TypeRow>,
    pub variables: Vec<VariableRow>,
    pub structs: Vec<StructRow>,
    pub unsized_arrays: Vec<UnsizedArrayRow>,
    pub sized_arrays: Vec<UnsizedArrayRow>,
    pub redeclared_before_use: Vec<RedeclaredBeforeUseRow>,
    pub functions: Vec<FunctionRow>,
    variables_by_name: HashMap<String, Vec<usize>>,
    functions_by_name: HashMap<String, Vec<usize>>,
}

const CONSTANT_ARGUMENTS: &str = include_str!(concat!(
    env!("OUT_DIR"),
    "/builtins_constant_arguments.json"
));
const ARGUMENT_STORAGE: &str =
    include_str!(concat!(env!("OUT_DIR"), "/builtins_argument_storage.json"));
const MEMORY_ACCESS: &str = include_str!(concat!(env!("OUT_DIR"), "/builtins_memory_access.json"));
const VARYING_PAIRS: &str = include_str!(concat!(env!("OUT_DIR"), "/builtins_varying_pairs.json"));
const MIGRATIONS: &str = include_str!(concat!(env!("OUT_DIR"), "/migrations.json"));
const DEPRECATIONS: &str = include_str!(concat!(env!("OUT_DIR"), "/deprecations.json"));
const LAYOUTS: &str = include_str!(concat!(env!("OUT_DIR"), "/layout.json"));
const FEATURES: &str = include_str!(concat!(env!("OUT_DIR"), "/language.json"));
const QUALIFIERS: &str = include_str!(concat!(env!("OUT_DIR"), "/qualifiers.json"));
const TYPES: &str = include_str!(concat!(env!("OUT_DIR"), "/builtins_types.json"));
const VARIABLES: &str = include_str!(concat!(env!("OUT_DIR"), "/builtins_variables.json"));
const FUNCTIONS: &str = include_str!(concat!(env!("OUT_DIR"), "/builtins_functions.json"));

pub fn builtins() -> &'static Builtins {
    static BUILTINS: OnceLock<Builtins> = OnceLock::new();
    BUILTINS.get_or_init(|| {
        let qualifiers: QualifierFile =
            serde_json::from_str(QUALIFIERS).expect("rules/qualifiers.toml");
        let features: FeatureFile = serde_json::from_str(FEATURES).expect("rules/language.toml");
        let constant_arguments: ConstantArgumentFile = serde_json::from_str(CONSTANT_ARGUMENTS)
            .expect("rules/builtins/constant_arguments.toml");
        let argument_storage: ArgumentStorageFile =
            serde_json::from_str(ARGUMENT_STORAGE).expect("rules/builtins/argument_storage.toml");
        let memory_access: MemoryAccessFile =
            serde_json::from_str(MEMORY_ACCESS).expect("rules/builtins/memory_access.toml");
        let migrations: MigrationFile =
            serde_json::from_str(MIGRATIONS).expect("rules/migrations.toml");
        let varying_pairs: VaryingPairFile =
            serde_json::from_str(VARYING_PAIRS).expect("rules/builtins/varying_pairs.toml");
        let deprecations: DeprecationFile =
            serde_json::from_str(DEPRECATIONS).expect("rules/deprecations.toml");
        let layouts: LayoutFile = serde_json::from_str(LAYOUTS).expect("rules/layout.toml");
        let types: TypeFile = serde_json::from_str(TYPES).expect("rules/builtins/types.toml");
        let variables: VariableFile =
            serde_json::from_str(VARIABLES).expect("rules/builtins/variables.toml");
        let functions: FunctionFile =
            serde_json::from_str(FUNCTIONS).expect("rules/builtins/functions.toml");
        let mut variables_by_name: HashMap<String, Vec<usize>> = HashMap::new();
        for (index, row) in variables.variables.iter().enumerate() {
            variables_by_name
                .entry(row.name.clone())
                .or_default()
                .push(index);
        }
        let mut functions_by_name: HashMap<String, Vec<usize>> = HashMap::new();
        for (index, row) in functions.functions.iter().enumerate() {
            functions_by_name
                .entry(row.name.clone())
                .or_default()
                .push(index);
        }
        Builtins {
            qualifiers: qualifiers.qualifiers,
            features: features.features,
            layouts: layouts.layouts,
            deprecations: deprecations.deprecations,
            migrations: migrations.migrations,
            constant_arguments: constant_arguments.arguments,
            argument_storage: argument_storage.arguments,
            memory_access: memory_access.access,
            varying_pairs: varying_pairs.pairs,
            types: types.types,
            structs: variables.structs,
            unsized_arrays: variables.unsized_arrays,
            sized_arrays: variables.sized_arrays,
            redeclared_before_use: variables.redeclared_before_use,
            variables: variables.variables,
            functions: functions.functions,
            variables_by_name,
            functions_by_name,
        }
    })
}

/// What a shader has enabled and is compiled as: what availability depends on.
#[derive(Debug, Clone)]
pub struct Target<'a> {
    pub version: ShaderVersion,
    pub stage: Option<Stage>,
    pub extensions: &'a HashSet<String>,
    /// Whether the compatibility builtins are there under `#version 140`
    /// (`GL_ARB_compatibility` on the target; the config can say so).
    pub arb_compatibility: bool,
}

/// What brings a missing `rules/language.toml` feature (`feature_remedy`).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct FeatureRemedy {
    /// The first version of the target's family with the feature.
    pub from: Option<u16>,
    /// The extensions of the target's family that add it.
    pub extensions: Vec<String>,
}

/// Why a builtin is not available; the rules turn this into notes.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Missing {
    /// Not in this language family (desktop or ES) at all.
    NotInFamily,
    /// Arrives in a later version.
    TooOld { from: u16 },
    /// Gone from this version on.
    Gone { since: u16 },
    /// Not in the core profile from `since`.
    NotInCore { since: u16 },
    /// Not in this stage.
    WrongStage { stages: Vec<String> },
}

impl Presence {
    fn in_family(&self, target: &Target<'_>) -> Result<(), Missing> {
        let number = target.version.number;
        let (from, until) = if target.version.is_es() {
            (self.es, self.es_until)
        } else {
            (self.desktop, self.desktop_until)
        };
        let by_extension = self
            .extensions
            .iter()
            .any(|e| target.extensions.contains(e));
        match from {
            Some(from) if number >= from => {}
            Some(from) if !by_extension => return Err(Missing::TooOld { from }),
            None if !by_extension => return Err(Missing::NotInFamily),
            _ => {}
        }
        if let Some(until) = until {
            if number >= until {
                return Err(Missing::Gone { since: until });
            }
        }
        if !target.version.is_es() {
            if let Some(removed) = self.removed_in_core {
                let without_profiles = tables()
                    .version(number, false)
                    .is_some_and(|row| row.profiles.is_empty());
                let compatibility = target.arb_compatibility
                    || target
                        .extensions
                        .iter()
                        .filter_map(|name| tables().extension(name))
                        .any(|row| row.compatibility_profile);
                let core =
                    !compatibility && (target.version.profile == Profile::Core || without_profiles);
                if number >= removed && core {
                    return Err(Missing::NotInCore { since: removed });
                }
            }
        }
        Ok(())
    }

    fn in_stage(&self, target: &Target<'_>) -> Result<(), Missing> {
        match target.stage {
            Some(stage)
                if !self.stages.is_empty() && !self.stages.iter().any(|s| s == stage.name()) =>
            {
                Err(Missing::WrongStage {
                    stages: self.stages.clone(),
                })
            }
            _ => Ok(()),
        }
    }

    pub fn available(&self, target: &Target<'_>) -> Result<(), Missing> {
        self.in_family(target)?;
        self.in_stage(target)
    }
}

/// The answer for one name: some row available, or the reasons none is.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Lookup {
    Available,
    /// Known to the tables but not available here; one reason per row.
    Unavailable(Vec<Missing>),
    /// Not a builtin name at all.
    Unknown,
}

fn lookup<'r>(rows: impl Iterator<Item = &'r Presence>, target: &Target<'_>) -> Lookup {
    // The reasons of the rows for this stage, when some row is for it (the
    // version or profile is what is wrong); otherwise every row's reason, so
    // that a name of other stages only is reported as a stage problem.
    let mut reasons = Vec::new();
    let mut stage_reasons = Vec::new();
    let mut any_row = false;
    for presence in rows {
        any_row = true;
        match presence.available(target) {
            Ok(()) => return Lookup::Available,
            Err(missing) => {
                if presence.in_stage(target).is_ok() {
                    reasons.push(missing);
                } else {
                    stage_reasons.push(presence.in_stage(target).unwrap_err());
                }
            }
        }
    }
    if reasons.is_empty() {
        reasons = stage_reasons;
    }
    if !any_row {
        Lookup::Unknown
    } else {
        reasons.dedup();
        Lookup::Unavailable(reasons)
    }
}

impl Builtins {
    pub fn variable(&self, name: &str, target: &Target<'_>) -> Lookup {
        let rows = self
            .variables_by_name
            .get(name)
            .into_iter()
            .flatten()
            .map(|&i| &self.variables[i].presence);
        lookup(rows, target)
    }

    /// Whether builtin type `name` exists for the target; `Unknown` for a
    /// name the types table does not list.
    pub fn type_lookup(&self, name: &str, target: &Target<'_>) -> Lookup {
        lookup(
            self.types
                .iter()
                .filter(|row| row.name == name)
                .map(|row| &row.presence),
            target,
        )
    }

    /// The extensions that bring builtin type `name`.
    pub fn type_extensions(&self, name: &str) -> impl Iterator<Item = String> + '_ {
        let name = name.to_owned();
        self.types
            .iter()
            .filter(move |row| row.name == name)
            .flat_map(|row| row.presence.extensions.iter().cloned())
    }

    pub fn function(&self, name: &str, target: &Target<'_>) -> Lookup {
        let rows = self
            .functions_by_name
            .get(name)
            .into_iter()
            .flatten()
            .map(|&i| &self.functions[i].presence);
        lookup(rows, target)
    }

    /// Every row of builtin function `name`, through the name index.
    /// The names of the builtin struct types (`gl_LightSourceParameters`) that
    /// exist for the target: the parser must know them as type names.
    pub fn available_struct_names<'s>(
        &'s self,
        target: &'s Target<'_>,
    ) -> impl Iterator<Item = &'s str> + 's {
        self.structs
            .iter()
            .filter(move |row| row.presence.available(target).is_ok())
            .map(|row| row.name.as_str())
    }

    pub fn function_rows(&self, name: &str) -> impl Iterator<Item = &FunctionRow> {
        self.functions_by_name
            .get(name)
            .into_iter()
            .flatten()
            .map(|&i| &self.functions[i])
    }

    pub fn variable_rows(&self, name: &str) -> impl Iterator<Item = &VariableRow> {
        self.variables_by_name
            .get(name)
            .into_iter()
            .flatten()
            .map(|&i| &self.variables[i])
    }

    /// Builtin variable names available to `target`, for suggestions.
    pub fn available_variables<'s>(
        &'s self,
        target: &'s Target<'_>,
    ) -> impl Iterator<Item = &'s str> {
        self.variables_by_name
            .keys()
            .filter(|name| self.variable(name, target) == Lookup::Available)
            .map(String::as_str)
    }

    pub fn available_functions<'s>(
        &'s self,
        target: &'s Target<'_>,
    ) -> impl Iterator<Item = &'s str> {
        self.functions_by_name
            .keys()
            .filter(|name| self.function(name, target) == Lookup::Available)
            .map(String::as_str)
    }

    /// A storage or interpolation qualifier of a global declaration; `Unknown` when
    /// the table does not judge it. An enabled extension of the row makes it available
    /// in any version and stage.
    pub fn qualifier(&self, name: &str, target: &Target<'_>) -> Lookup {
        let rows: Vec<&QualifierRow> = self.qualifiers.iter().filter(|q| q.name == name).collect();
        if rows.iter().any(|row| {
            row.presence
                .extensions
                .iter()
                .any(|e| target.extensions.contains(e))
        }) {
            return Lookup::Available;
        }
        lookup(rows.into_iter().map(|row| &row.presence), target)
    }

    /// The row of an image format layout qualifier (`rgba8`, `r32ui`...), if
    /// `name` is one. Desktop GLSL matches layout identifiers without case.
    pub fn image_format(&self, name: &str) -> Option<&LayoutRow> {
        self.layouts
            .iter()
            .find(|row| row.image_format.is_some() && row.name.eq_ignore_ascii_case(name))
    }

    /// The row of a standalone stage layout identifier (`layout(name) in;`),
    /// matched without case as desktop GLSL does.
    pub fn stage_layout(&self, name: &str, storage: &str) -> Option<&LayoutRow> {
        let position = format!("{storage} default");
        self.layouts
            .iter()
            .find(|row| row.name.eq_ignore_ascii_case(name) && row.positions.contains(&position))
    }

    /// How a builtin function touches the memory of its image argument, if it does.
    pub fn memory_access(&self, name: &str) -> Option<&MemoryAccessRow> {
        self.memory_access.iter().find(|row| row.name == name)
    }

    /// Whether `target` has a language feature of `rules/language.toml`. A name
    /// the table lacks is a bug in glint, caught by the table test.
    /// The migration facts of a deprecated name, if `rules/deprecations.toml` has them.
    pub fn deprecation(&self, name: &str) -> Option<&DeprecationRow> {
        self.deprecations
            .iter()
            .find(|row| row.names.iter().any(|n| n == name))
    }

    /// Why `target` lacks a feature of `rules/language.toml` (empty when it has it),
    /// and the extensions that bring it.
    pub fn feature_missing(&self, name: &str, target: &Target<'_>) -> (Vec<Missing>, Vec<String>) {
        let rows: Vec<&FeatureRow> = self.features.iter().filter(|r| r.name == name).collect();
        let extensions = rows
            .iter()
            .flat_map(|r| r.presence.extensions.iter().cloned())
            .collect();
        match lookup(rows.iter().map(|r| &r.presence), target) {
            Lookup::Unavailable(reasons) => (reasons, extensions),
            _ => (Vec::new(), extensions),
        }
    }

    /// What brings the feature `name` to a target that lacks it: the first
    /// version of the target's family that has it, and the extensions of
    /// that family that add it (sorted; an ES-only extension does not help a
    /// desktop shader, nor a desktop one an ES shader).
    pub fn feature_remedy(&self, name: &str, target: &Target<'_>) -> FeatureRemedy {
        let (reasons, mut extensions) = self.feature_missing(name, target);
        let es = target.version.is_es();
        extensions.retain(|e| {
            tables().extension(e).is_some_and(|row| {
                if es {
                    row.es_only || row.es_core_in.is_some()
                } else {
                    !row.es_only
                }
            })
        });
        extensions.sort();
        extensions.dedup();
        FeatureRemedy {
            from: reasons.iter().find_map(|r| match r {
                Missing::TooOld { from } => Some(*from),
                _ => None,
            }),
            extensions,
        }
    }

    pub fn feature(&self, name: &str, target: &Target<'_>) -> bool {
        debug_assert!(
            self.features.iter().any(|row| row.name == name),
            "rules/language.toml has no feature {name}"
        );
        self.features
            .iter()
            .filter(|row| row.name == name)
            .any(|row| row.presence.available(target).is_ok())
    }
}
