//! Shader stages, and how a file's stage is told from its name.

use std::fmt;
use std::path::Path;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Stage {
    Vertex,
    TessControl,
    TessEvaluation,
    Geometry,
    Fragment,
    Compute,
}

impl Stage {
    pub const ALL: [Stage; 6] = [
        Stage::Vertex,
        Stage::TessControl,
        Stage::TessEvaluation,
        Stage::Geometry,
        Stage::Fragment,
        Stage::Compute,
    ];

    /// The name used in JSON, the config and `--stage`.
    pub fn name(self) -> &'static str {
        match self {
            Stage::Vertex => "vertex",
            Stage::TessControl => "tess-control",
            Stage::TessEvaluation => "tess-evaluation",
            Stage::Geometry => "geometry",
            Stage::Fragment => "fragment",
            Stage::Compute => "compute",
        }
    }

    /// The conventional file extension.
    pub fn extension(self) -> &'static str {
        match self {
            Stage::Vertex => "vert",
            Stage::TessControl => "tesc",
            Stage::TessEvaluation => "tese",
            Stage::Geometry => "geom",
            Stage::Fragment => "frag",
            Stage::Compute => "comp",
        }
    }

    /// Parses a stage name: the JSON names, the extensions and their aliases,
    /// and the spellings of `#pragma shader_stage(...)`.
    pub fn parse(word: &str) -> Option<Stage> {
        let word = word.trim().to_ascii_lowercase();
        Some(match word.as_str() {
            "vertex" | "vert" | "vs" | "vsh" => Stage::Vertex,
            "tess-control" | "tesscontrol" | "tess_control" | "tesc" | "tcs" => Stage::TessControl,
            "tess-evaluation" | "tessevaluation" | "tess_evaluation" | "tese" | "tes" => {
                Stage::TessEvaluation
            }
            "geometry" | "geom" | "gs" | "gsh" => Stage::Geometry,
            "fragment" | "frag" | "fs" | "fsh" | "pixel" => Stage::Fragment,
            "compute" | "comp" | "cs" => Stage::Compute,
            _ => return None,
        })
    }

    /// The stage named by a file name's extension: `x.frag`, `x.fs`, `x.frag.glsl`.
    pub fn from_path(path: &Path) -> Option<Stage> {
        let name = path.file_name()?.to_str()?;
        let mut parts: Vec<&str> = name.split('.').skip(1).collect();
        if parts.last().is_some_and(|last| is_generic_extension(last)) {
            parts.pop();
        }
        parts.last().and_then(|ext| Stage::from_extension(ext))
    }

    fn from_extension(ext: &str) -> Option<Stage> {
        match ext.to_ascii_lowercase().as_str() {
            "vert" | "vs" | "vsh" => Some(Stage::Vertex),
            "tesc" | "tcs" => Some(Stage::TessControl),
            "tese" | "tes" => Some(Stage::TessEvaluation),
            "geom" | "gs" | "gsh" => Some(Stage::Geometry),
            "frag" | "fs" | "fsh" => Some(Stage::Fragment),
            "comp" | "cs" => Some(Stage::Compute),
            _ => None,
        }
    }
}

fn is_generic_extension(ext: &str) -> bool {
    matches!(ext.to_ascii_lowercase().as_str(), "glsl" | "txt" | "in")
}

/// Whether a path looks like a shader: a stage extension, or a generic GLSL one.
pub fn is_shader_path(path: &Path) -> bool {
    if Stage::from_path(path).is_some() {
        return true;
    }
    matches!(
        path.extension()
            .and_then(|e| e.to_str())
            .map(|e| e.to_ascii_lowercase())
            .as_deref(),
        Some("glsl" | "glslv" | "glslf")
    )
}

impl fmt::Display for Stage {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// Where a file's stage came from, in order of precedence.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StageSource {
    CommandLine,
    Config,
    Pragma,
    Extension,
    /// Set by the combined-stage option of the config.
    Combined,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stage_from_compound_and_alias_extensions() {
        assert_eq!(Stage::from_path(Path::new("a.vert")), Some(Stage::Vertex));
        assert_eq!(
            Stage::from_path(Path::new("a.vert.glsl")),
            Some(Stage::Vertex)
        );
        assert_eq!(Stage::from_path(Path::new("a.fs")), Some(Stage::Fragment));
        assert_eq!(
            Stage::from_path(Path::new("dir.x/a.tcs")),
            Some(Stage::TessControl)
        );
        assert_eq!(Stage::from_path(Path::new("a.glsl")), None);
        assert!(is_shader_path(Path::new("a.glsl")));
        assert!(!is_shader_path(Path::new("a.txt")));
    }
}
