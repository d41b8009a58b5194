//! `rules/numeric.toml`: what the specification says about the values of the
//! built-in functions and inputs: where a function's result is undefined
//! (GLSL 4.60 §8.1–8.3, §8.5), the range of its result, its monotonicity, and
//! the bounds of built-in inputs (§7.1). The range analysis (`flow::ranges`)
//! and the numeric hazard rules read it.

use std::collections::HashMap;
use std::sync::OnceLock;

use serde::Deserialize;

/// How a result component follows its argument.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Monotonic {
    Increasing,
    Decreasing,
    None,
}

/// Argument values for which the specification leaves the result undefined.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case")]
pub enum Undefined {
    /// `argument < bound`.
    Below { argument: usize, bound: f64 },
    /// `argument <= bound`.
    AtMost { argument: usize, bound: f64 },
    /// `argument >= bound`.
    AtLeast { argument: usize, bound: f64 },
    /// `|argument| > bound`.
    MagnitudeAbove { argument: usize, bound: f64 },
    /// `argument = 0` (the divisor of a ratio).
    Zero { argument: usize },
    /// The vector argument has length 0.
    ZeroLength { argument: usize },
    /// `arguments[0] = 0` and `arguments[1] <= bound`.
    ZeroAndAtMost { arguments: [usize; 2], bound: f64 },
    /// `arguments[0] = 0` and `arguments[1] = 0`.
    BothZero { arguments: [usize; 2] },
    /// `arguments[0] > arguments[1]`.
    Greater { arguments: [usize; 2] },
    /// `arguments[0] >= arguments[1]`.
    NotLess { arguments: [usize; 2] },
}

#[derive(Debug, Clone, Deserialize)]
pub struct FunctionRow {
    pub name: String,
    /// Bounds of every result component, whatever the arguments.
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub monotonic: Monotonic,
    #[serde(default)]
    pub undefined: Vec<Undefined>,
    /// The result grows past every bound for large arguments (`exp`, `pow`).
    #[serde(default)]
    pub overflows: bool,
    /// The arguments the specification expects normalised (`reflect`'s `N`).
    #[serde(default)]
    pub unit_arguments: Vec<usize>,
    pub spec: String,
}

#[derive(Debug, Clone, Deserialize)]
pub struct InputRow {
    pub name: String,
    /// The components the bounds hold for (`xy`); empty for a scalar.
    pub components: String,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub spec: String,
}

#[derive(Debug, Clone, Deserialize)]
pub struct TextureRow {
    pub names: Vec<String>,
    pub min: f64,
    pub max: f64,
    pub spec: String,
}

/// A float precision qualifier (GLSL ES; desktop floats are all `highp`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Precision {
    Lowp,
    Mediump,
    Highp,
}

impl Precision {
    pub fn keyword(self) -> &'static str {
        match self {
            Precision::Lowp => "lowp",
            Precision::Mediump => "mediump",
            Precision::Highp => "highp",
        }
    }
}

/// The largest magnitude a float of a precision is guaranteed to hold.
#[derive(Debug, Clone, Deserialize)]
pub struct FormatRow {
    /// `glsl` (every desktop version) or `essl`.
    pub language: String,
    /// The ES versions the row holds for (empty for `glsl`: all).
    pub versions: Vec<u16>,
    pub precision: Precision,
    pub max: f64,
    /// Relative precision (absolute for `lowp`).
    pub relative: f64,
    pub spec: String,
}

/// A precision GLSL ES predeclares for a stage.
#[derive(Debug, Clone, Deserialize)]
pub struct DefaultPrecisionRow {
    pub stage: String,
    /// `float` or `int`.
    #[serde(rename = "type")]
    pub ty: String,
    pub precision: Precision,
    pub spec: String,
}

/// The precision GLSL ES gives a built-in input.
#[derive(Debug, Clone, Deserialize)]
pub struct EsInputRow {
    pub name: String,
    pub versions: Vec<u16>,
    pub precision: Precision,
    pub spec: String,
}

/// A fixed-function fragment input `glint stress` samples (compatibility profile).
#[derive(Debug, Clone, Deserialize)]
pub struct CompatibilityInputRow {
    pub name: String,
    /// The limit an array declared without a size is sized by.
    pub size_limit: Option<String>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub spec: String,
}

#[derive(Deserialize)]
struct NumericFile {
    function: Vec<FunctionRow>,
    input: Vec<InputRow>,
    texture: TextureRow,
    format: Vec<FormatRow>,
    default_precision: Vec<DefaultPrecisionRow>,
    es_input: Vec<EsInputRow>,
    compatibility_input: Vec<CompatibilityInputRow>,
}

pub struct NumericTables {
    pub functions: Vec<FunctionRow>,
    pub inputs: Vec<InputRow>,
    pub texture: TextureRow,
    pub formats: Vec<FormatRow>,
    pub default_precisions: Vec<DefaultPrecisionRow>,
    pub es_inputs: Vec<EsInputRow>,
    pub compatibility_inputs: Vec<CompatibilityInputRow>,
    functions_by_name: HashMap<String, usize>,
}

impl NumericTables {
    pub fn function(&self, name: &str) -> Option<&FunctionRow> {
        self.functions_by_name
            .get(name)
            .map(|&i| &self.functions[i])
    }

    /// The rows that bound a built-in input's components.
    pub fn input(&self, name: &str) -> impl Iterator<Item = &InputRow> {
        let name = name.to_owned();
        self.inputs.iter().filter(move |row| row.name == name)
    }

    /// The format of a float of `precision`: in GLSL ES `version`, or in
    /// desktop GLSL (`es` false), where every float is `highp`.
    pub fn format(&self, es: bool, version: u16, precision: Precision) -> Option<&FormatRow> {
        let precision = if es { precision } else { Precision::Highp };
        self.formats.iter().find(|row| {
            row.precision == precision
                && if es {
                    row.language == "essl" && row.versions.contains(&version)
                } else {
                    row.language == "glsl"
                }
        })
    }

    /// The precision GLSL ES predeclares for `ty` (`float`, `int`) in `stage`.
    pub fn default_precision(&self, stage: &str, ty: &str) -> Option<Precision> {
        self.default_precisions
            .iter()
            .find(|row| row.stage == stage && row.ty == ty)
            .map(|row| row.precision)
    }

    /// The precision GLSL ES `version` gives the built-in input `name`.
    pub fn es_input_precision(&self, name: &str, version: u16) -> Option<Precision> {
        self.es_inputs
            .iter()
            .find(|row| row.name == name && row.versions.contains(&version))
            .map(|row| row.precision)
    }

    /// Whether a built-in is a texel lookup (its result takes the texture row's range).
    pub fn is_lookup(&self, name: &str) -> bool {
        self.texture.names.iter().any(|n| n == name)
    }
}

const NUMERIC: &str = include_str!(concat!(env!("OUT_DIR"), "/numeric.json"));

pub fn numeric_tables() -> &'static NumericTables {
    static TABLES: OnceLock<NumericTables> = OnceLock::new();
    TABLES.get_or_init(|| {
        let file: NumericFile = serde_json::from_str(NUMERIC).expect("rules/numeric.toml");
        let functions_by_name = file
            .function
            .iter()
            .enumerate()
            .map(|(i, row)| (row.name.clone(), i))
            .collect();
        NumericTables {
            functions: file.function,
            inputs: file.input,
            texture: file.texture,
            formats: file.format,
            default_precisions: file.default_precision,
            es_inputs: file.es_input,
            compatibility_inputs: file.compatibility_input,
            functions_by_name,
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cites_a_section(spec: &str) -> bool {
        spec.starts_with("GLSL 4.60 §")
            && spec["GLSL 4.60 §".len()..].starts_with(|c: char| c.is_ascii_digit())
    }

    #[test]
    fn every_row_parses_and_cites_a_section() {
        let tables = numeric_tables();
        assert!(tables.functions.len() >= 30);
        for row in &tables.functions {
            assert!(cites_a_section(&row.spec), "{}: {}", row.name, row.spec);
            assert!(
                crate::sema::builtins::builtins()
                    .function_rows(&row.name)
                    .next()
                    .is_some(),
                "{} is not a built-in function glint knows",
                row.name
            );
            if let (Some(min), Some(max)) = (row.min, row.max) {
                assert!(min <= max, "{}", row.name);
            }
            // The undefined cases quote the specification's wording.
            if !row.undefined.is_empty() {
                assert!(
                    row.spec.contains("undefined"),
                    "{} has undefined cases but its citation does not say so",
                    row.name
                );
            }
        }
        for row in &tables.inputs {
            assert!(cites_a_section(&row.spec), "{}: {}", row.name, row.spec);
            assert!(
                crate::sema::builtins::builtins()
                    .variable_rows(&row.name)
                    .next()
                    .is_some(),
                "{} is not a built-in variable glint knows",
                row.name
            );
            assert!(row.components.chars().all(|c| "xyzw".contains(c)));
        }
        assert!(cites_a_section(&tables.texture.spec));
        // Precision rows cite the language they come from.
        for row in &tables.formats {
            let cites = if row.language == "glsl" {
                cites_a_section(&row.spec) && row.versions.is_empty()
            } else {
                row.spec.starts_with("ESSL ") && !row.versions.is_empty()
            };
            assert!(cites, "{:?}: {}", row.precision, row.spec);
            assert!(row.max > 0.0 && row.relative > 0.0 && row.relative < 1.0);
        }
        for spec in tables
            .default_precisions
            .iter()
            .map(|r| &r.spec)
            .chain(tables.es_inputs.iter().map(|r| &r.spec))
        {
            assert!(spec.starts_with("ESSL "), "{spec}");
        }
        for row in &tables.compatibility_inputs {
            assert!(cites_a_section(&row.spec), "{}: {}", row.name, row.spec);
            assert!(
                crate::sema::builtins::builtins()
                    .varying_pairs
                    .iter()
                    .any(|pair| pair.input == row.name),
                "{} is not a fixed-function fragment input",
                row.name
            );
        }
        for row in &tables.es_inputs {
            assert!(
                crate::sema::builtins::builtins()
                    .variable_rows(&row.name)
                    .next()
                    .is_some(),
                "{} is not a built-in variable glint knows",
                row.name
            );
        }
        // Every ES version glint knows has a row per precision.
        for version in [100, 300, 310, 320] {
            for precision in [Precision::Lowp, Precision::Mediump, Precision::Highp] {
                assert!(tables.format(true, version, precision).is_some());
            }
        }
        // Desktop GLSL: every float is binary32 (the TOML float may differ
        // from f32::MAX in its last f64 bit).
        let desktop = tables.format(false, 460, Precision::Mediump).unwrap();
        assert!((desktop.max / f64::from(f32::MAX) - 1.0).abs() < 1e-15);
        for name in &tables.texture.names {
            assert!(
                crate::sema::builtins::builtins()
                    .function_rows(name)
                    .next()
                    .is_some(),
                "{name} is not a built-in function glint knows"
            );
        }
    }

    #[test]
    fn the_issue_list_has_rows() {
        let tables = numeric_tables();
        for name in [
            "normalize",
            "length",
            "dot",
            "clamp",
            "mix",
            "smoothstep",
            "pow",
            "exp",
            "exp2",
            "log",
            "log2",
            "sqrt",
            "inversesqrt",
            "asin",
            "acos",
            "atan",
            "mod",
            "fract",
            "floor",
            "min",
            "max",
            "abs",
            "sin",
            "cos",
        ] {
            assert!(tables.function(name).is_some(), "{name}");
        }
        assert_eq!(
            tables.function("sqrt").unwrap().undefined,
            vec![Undefined::Below {
                argument: 0,
                bound: 0.0
            }]
        );
        assert!(tables.input("gl_PointCoord").next().is_some());
        assert!(tables.is_lookup("texture2D"));
        assert!(!tables.is_lookup("sqrt"));
    }
}
