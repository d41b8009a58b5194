//! naga (wgpu's shader translator) as a third opinion, in-process: its GLSL
//! front end and its validator. naga reads the Vulkan flavour of GLSL 4.40 to
//! 4.60 core for the vertex, fragment and compute stages; for any other
//! shader it does not apply, which says nothing about the shader. What naga
//! reports as not implemented is likewise "does not apply", not a rejection.
//! Also the translation behind `glint translate --to wgsl|spirv`.

use std::time::Instant;

use naga::front::glsl::{ErrorKind, Frontend, Options, ParseErrors};
use naga::valid::{Capabilities, ValidationFlags, Validator};

use super::{
    MessageSeverity, OracleKind, OracleMessage, OracleReport, OracleShader, OracleVerdict,
};
use crate::sema::version::Profile;
use crate::syntax::Stage;

const ORACLE: OracleKind = OracleKind::Naga;

/// The naga stage for a shader naga reads, or why it does not apply.
pub fn applies(shader: &OracleShader) -> Result<naga::ShaderStage, String> {
    let version = shader.version;
    if !(440..=460).contains(&version.number) || version.profile != Profile::Core {
        return Err(format!(
            "naga reads GLSL 4.40 to 4.60 core, not {} {}",
            version.number,
            version.profile.name()
        ));
    }
    match shader.stage {
        Some(Stage::Vertex) => Ok(naga::ShaderStage::Vertex),
        Some(Stage::Fragment) => Ok(naga::ShaderStage::Fragment),
        Some(Stage::Compute) => Ok(naga::ShaderStage::Compute),
        Some(other) => Err(format!("naga has no {} stage", other.name())),
        None => Err("the shader's stage is unknown".into()),
    }
}

/// A module naga parsed and validated.
pub struct Translated {
    module: naga::Module,
    info: naga::valid::ModuleInfo,
}

enum Failure {
    NotApplicable(String),
    Rejected(Vec<OracleMessage>),
}

fn source_of(shader: &OracleShader) -> Result<String, String> {
    match &shader.text {
        Some(text) => Ok(text.clone()),
        None => std::fs::read(&shader.path)
            .map(|b| String::from_utf8_lossy(&b).into_owned())
            .map_err(|e| format!("cannot read `{}`: {e}", shader.path.display())),
    }
}

fn parse_and_validate(shader: &OracleShader, source: &str) -> Result<Translated, Failure> {
    let stage = applies(shader).map_err(Failure::NotApplicable)?;
    let mut options = Options::from(stage);
    for (name, value) in &shader.defines {
        options
            .defines
            .insert(name.clone(), value.clone().unwrap_or_default());
    }
    // naga panics on some inputs; a panic is naga's failure, not glint's.
    let parsed = std::panic::catch_unwind(|| Frontend::default().parse(&options, source))
        .map_err(|_| Failure::NotApplicable("naga's GLSL front end panicked".into()))?;
    let module = match parsed {
        Ok(module) => module,
        Err(errors) => return Err(parse_failure(&errors, shader, source)),
    };
    let mut validator = Validator::new(ValidationFlags::all(), Capabilities::all());
    match validator.validate(&module) {
        Ok(info) => Ok(Translated { module, info }),
        Err(error) => Err(Failure::Rejected(vec![OracleMessage {
            severity: MessageSeverity::Error,
            file: Some(shader.path.clone()),
            line: error.location(source).map(|l| l.line_number),
            text: format!("validation: {}", error.as_inner()),
        }])),
    }
}

fn parse_failure(errors: &ParseErrors, shader: &OracleShader, source: &str) -> Failure {
    if let Some(missing) = errors.errors.iter().find_map(|e| match &e.kind {
        ErrorKind::NotImplemented(what) => Some(*what),
        _ => None,
    }) {
        return Failure::NotApplicable(format!("naga does not implement {missing}"));
    }
    // naga reads Vulkan-style GLSL only: a block without a binding is an
    // OpenGL shader, outside what naga is for.
    if let Some(error) = errors
        .errors
        .iter()
        .find(|e| e.kind.to_string().contains("require layout(binding"))
    {
        return Failure::NotApplicable(format!(
            "naga reads Vulkan-style GLSL only ({})",
            error.kind
        ));
    }
    Failure::Rejected(
        errors
            .errors
            .iter()
            .map(|e| OracleMessage {
                severity: MessageSeverity::Error,
                file: Some(shader.path.clone()),
                line: e.location(source).map(|l| l.line_number),
                text: e.kind.to_string(),
            })
            .collect(),
    )
}

/// naga's verdict on one shader.
pub fn check(shader: &OracleShader) -> OracleReport {
    let start = Instant::now();
    let outcome = source_of(shader)
        .map_err(Failure::NotApplicable)
        .and_then(|source| parse_and_validate(shader, &source));
    let time_ms = start.elapsed().as_secs_f64() * 1000.0;
    let (verdict, messages, detail) = match outcome {
        Ok(_) => (OracleVerdict::Accept, Vec::new(), None),
        Err(Failure::Rejected(messages)) => (OracleVerdict::Reject, messages, None),
        Err(Failure::NotApplicable(why)) => (OracleVerdict::NotApplicable, Vec::new(), Some(why)),
    };
    OracleReport {
        oracle: ORACLE,
        verdict,
        messages,
        time_ms,
        detail,
    }
}

/// What `glint translate` writes.
pub enum Target {
    Wgsl,
    Spirv,
}

/// Translates a shader naga accepts; the error says why it cannot.
pub fn translate(shader: &OracleShader, target: Target) -> Result<Vec<u8>, String> {
    let source = source_of(shader)?;
    let translated = parse_and_validate(shader, &source).map_err(|failure| match failure {
        Failure::NotApplicable(why) => format!("naga does not apply: {why}"),
        Failure::Rejected(messages) => {
            let first = messages.first();
            format!(
                "naga rejects the shader: {}{}",
                first
                    .and_then(|m| m.line)
                    .map_or(String::new(), |l| format!("line {l}: ")),
                first.map_or("", |m| m.text.as_str())
            )
        }
    })?;
    match target {
        Target::Wgsl => naga::back::wgsl::write_string(
            &translated.module,
            &translated.info,
            naga::back::wgsl::WriterFlags::empty(),
        )
        .map(String::into_bytes)
        .map_err(|e| format!("naga cannot write WGSL: {e}")),
        Target::Spirv => naga::back::spv::write_vec(
            &translated.module,
            &translated.info,
            &naga::back::spv::Options::default(),
            None,
        )
        .map(|words| words.iter().flat_map(|w| w.to_le_bytes()).collect())
        .map_err(|e| format!("naga cannot write SPIR-V: {e}")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sema::version::{ShaderVersion, VersionSource};

    fn shader(number: u16, stage: Stage, text: &str) -> OracleShader {
        OracleShader {
            path: "test.glsl".into(),
            text: Some(text.to_owned()),
            stage: Some(stage),
            version: ShaderVersion {
                number,
                profile: Profile::Core,
                source: VersionSource::Directive,
            },
            has_version_directive: true,
            defines: Vec::new(),
            include_roots: Vec::new(),
            vulkan: false,
        }
    }

    #[test]
    fn a_vulkan_style_fragment_shader_is_accepted_and_translates() {
        let text = "#version 450\nlayout(location = 0) out vec4 color;\nvoid main() { color = vec4(1.0); }\n";
        let shader = shader(450, Stage::Fragment, text);
        assert_eq!(check(&shader).verdict, OracleVerdict::Accept);
        let wgsl = String::from_utf8(translate(&shader, Target::Wgsl).unwrap()).unwrap();
        assert!(wgsl.contains("@fragment"), "{wgsl}");
        let spirv = translate(&shader, Target::Spirv).unwrap();
        assert_eq!(&spirv[..4], &0x0723_0203u32.to_le_bytes());
    }

    #[test]
    fn an_error_is_a_rejection_with_its_line() {
        let text = "#version 450\nlayout(location = 0) out vec4 color;\nvoid main() { color = undeclared; }\n";
        let report = check(&shader(450, Stage::Fragment, text));
        assert_eq!(report.verdict, OracleVerdict::Reject);
        assert_eq!(report.messages[0].line, Some(3));
    }

    #[test]
    fn an_opengl_style_block_does_not_apply() {
        let text = "#version 450\nuniform Block { vec4 tint; };\nlayout(location = 0) out vec4 color;\nvoid main() { color = tint; }\n";
        let report = check(&shader(450, Stage::Fragment, text));
        assert_eq!(report.verdict, OracleVerdict::NotApplicable, "{report:?}");
    }

    #[test]
    fn older_versions_and_other_stages_do_not_apply() {
        let text = "#version 330\nvoid main() {}\n";
        let report = check(&shader(330, Stage::Fragment, text));
        assert_eq!(report.verdict, OracleVerdict::NotApplicable);
        let report = check(&shader(
            450,
            Stage::Geometry,
            "#version 450\nvoid main() {}\n",
        ));
        assert_eq!(report.verdict, OracleVerdict::NotApplicable);
    }
}
