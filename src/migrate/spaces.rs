//! `rules/spaces.toml`: in which coordinate space fixed-function GL kept the
//! state behind each compatibility uniform, so that the host report can say
//! in which space the application must now supply it.

use std::sync::OnceLock;

use serde::Deserialize;

const SPACES: &str = include_str!(concat!(env!("OUT_DIR"), "/spaces.json"));

#[derive(Debug, Clone, Deserialize)]
pub struct SpaceRow {
    pub name: String,
    /// For a struct uniform, the field; empty for the whole uniform.
    #[serde(default)]
    pub field: String,
    pub space: String,
}

#[derive(Deserialize)]
struct SpaceFile {
    space: Vec<SpaceRow>,
}

pub fn rows() -> &'static [SpaceRow] {
    static ROWS: OnceLock<Vec<SpaceRow>> = OnceLock::new();
    ROWS.get_or_init(|| {
        serde_json::from_str::<SpaceFile>(SPACES)
            .expect("rules/spaces.toml is checked at build time")
            .space
    })
}

/// What the host report adds to a uniform's meaning: the space of the whole
/// uniform, or of each of the `fields` read that has one.
pub fn describe(builtin: &str, fields: &[&str]) -> Option<String> {
    if let Some(row) = rows()
        .iter()
        .find(|row| row.name == builtin && row.field.is_empty())
    {
        return Some(row.space.clone());
    }
    let parts: Vec<String> = fields
        .iter()
        .filter_map(|field| {
            rows()
                .iter()
                .find(|row| row.name == builtin && row.field == *field)
                .map(|row| format!("`{field}` in {}", row.space))
        })
        .collect();
    (!parts.is_empty()).then(|| parts.join("; "))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_row_names_a_migrated_uniform_and_cites_the_specification() {
        let migrations = &crate::sema::builtins::builtins().migrations;
        let table: serde_json::Value = serde_json::from_str(SPACES).unwrap();
        let cited = table["space"].as_array().unwrap();
        assert_eq!(cited.len(), rows().len());
        for (row, raw) in rows().iter().zip(cited) {
            let spec = raw["spec"].as_str().unwrap_or_default();
            assert!(
                spec.starts_with("OpenGL 3.1 compatibility §"),
                "{}: `{spec}`",
                row.name
            );
            assert!(
                migrations.iter().any(|m| m.name == row.name
                    && (m.becomes == "uniform" || m.becomes == "struct-uniform")),
                "{} is not a migrated uniform",
                row.name
            );
        }
    }

    #[test]
    fn the_light_position_is_in_eye_space() {
        let text = describe("gl_LightSource", &["diffuse", "position"]).unwrap();
        assert_eq!(
            text,
            "`position` in eye space (glLight's position times the model-view matrix at the call)"
        );
        assert_eq!(describe("gl_LightSource", &["diffuse"]), None);
        assert!(describe("gl_ModelViewMatrix", &[])
            .unwrap()
            .contains("eye space"));
    }
}
