//! `rules/uniformity.toml`: which built-in inputs are uniform, and which
//! built-in functions need uniform control flow.

use std::collections::HashMap;
use std::sync::OnceLock;

use serde::Deserialize;

/// A built-in input and whether the invocations that run together read the same value.
#[derive(Debug, Clone, Deserialize)]
pub struct InputRow {
    pub name: String,
    pub uniform: bool,
    /// Completes "`NAME` ...": why the value is (or is not) the same.
    pub why: String,
    pub spec: String,
}

/// What a restricted operation is, which decides the rule that reports it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum OperationKind {
    Barrier,
    Derivative,
    ImplicitLod,
    Emit,
}

#[derive(Debug, Clone, Deserialize)]
pub struct OperationRow {
    pub names: Vec<String>,
    pub kind: OperationKind,
    pub spec: String,
    /// Sampler types a lookup on which needs no uniform control flow (no mipmaps).
    #[serde(default)]
    pub except_samplers: Vec<String>,
    #[serde(default)]
    pub except_spec: Option<String>,
}

/// Built-in functions whose result may differ between invocations whatever the arguments.
#[derive(Debug, Clone, Deserialize)]
pub struct SourceRow {
    pub names: Vec<String>,
    /// Completes "`NAME` ...".
    pub why: String,
    pub spec: String,
}

#[derive(Deserialize)]
struct UniformityFile {
    input: Vec<InputRow>,
    operation: Vec<OperationRow>,
    source: Vec<SourceRow>,
}

pub struct UniformityTables {
    pub inputs: Vec<InputRow>,
    pub operations: Vec<OperationRow>,
    pub sources: Vec<SourceRow>,
    inputs_by_name: HashMap<String, usize>,
    operations_by_name: HashMap<String, OperationKind>,
    sources_by_name: HashMap<String, usize>,
}

impl UniformityTables {
    pub fn input(&self, name: &str) -> Option<&InputRow> {
        self.inputs_by_name.get(name).map(|&i| &self.inputs[i])
    }

    pub fn operation(&self, name: &str) -> Option<OperationKind> {
        self.operations_by_name.get(name).copied()
    }

    /// Why a built-in function's result may differ between invocations, if it may.
    pub fn source(&self, name: &str) -> Option<&SourceRow> {
        self.sources_by_name.get(name).map(|&i| &self.sources[i])
    }

    /// Whether a lookup on a sampler of this type needs no uniform control flow.
    pub fn exempt_sampler(&self, kind: OperationKind, sampler: &str) -> bool {
        self.operation_row(kind)
            .is_some_and(|row| row.except_samplers.iter().any(|s| s == sampler))
    }

    /// The row that lists a kind of operation (for citations).
    pub fn operation_row(&self, kind: OperationKind) -> Option<&OperationRow> {
        self.operations.iter().find(|row| row.kind == kind)
    }
}

const UNIFORMITY: &str = include_str!(concat!(env!("OUT_DIR"), "/uniformity.json"));

pub fn uniformity_tables() -> &'static UniformityTables {
    static TABLES: OnceLock<UniformityTables> = OnceLock::new();
    TABLES.get_or_init(|| {
        let file: UniformityFile = serde_json::from_str(UNIFORMITY).expect("rules/uniformity.toml");
        let inputs_by_name = file
            .input
            .iter()
            .enumerate()
            .map(|(i, row)| (row.name.clone(), i))
            .collect();
        let operations_by_name = file
            .operation
            .iter()
            .flat_map(|row| row.names.iter().map(|name| (name.clone(), row.kind)))
            .collect();
        let sources_by_name = file
            .source
            .iter()
            .enumerate()
            .flat_map(|(i, row)| row.names.iter().map(move |name| (name.clone(), i)))
            .collect();
        UniformityTables {
            inputs: file.input,
            operations: file.operation,
            sources: file.source,
            inputs_by_name,
            operations_by_name,
            sources_by_name,
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_cite_the_spec() {
        let tables = uniformity_tables();
        assert!(tables.input("gl_LocalInvocationID").is_some());
        for row in &tables.inputs {
            assert!(!row.spec.is_empty(), "{} has no citation", row.name);
            assert!(
                crate::sema::builtins::builtins()
                    .variable_rows(&row.name)
                    .next()
                    .is_some(),
                "{} is not a built-in variable glint knows",
                row.name
            );
        }
        for row in &tables.operations {
            assert!(!row.spec.is_empty());
        }
        for row in &tables.sources {
            assert!(!row.spec.is_empty());
        }
        assert!(tables.source("atomicAdd").is_some());
        assert_eq!(tables.operation("dFdx"), Some(OperationKind::Derivative));
        assert_eq!(tables.operation("textureLod"), None);
    }
}
