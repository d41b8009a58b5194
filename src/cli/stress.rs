//! `glint stress`: runs a shader's `main` in f64, f32 and f16 on sampled
//! inputs (`flow::stress`) and reports the bits of error per output.

use std::path::PathBuf;
use std::process::ExitCode;

use clap::Args;

use super::{parse_stage, read_input, settings, CommonArgs, ListFormat, ToolError};
use crate::lint::{check_source, Verdict};

#[derive(Args, Debug, Clone)]
pub struct StressArgs {
    /// The shader.
    file: PathBuf,
    /// How many sampled inputs.
    #[arg(long, default_value_t = 10_000)]
    samples: usize,
    /// The seed of the sampler (the same seed gives the same samples).
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// `text` or `json` (`markdown` prints the text).
    #[arg(long, value_enum, default_value = "text")]
    format: ListFormat,
    /// The stage of the file.
    #[arg(long)]
    stage: Option<String>,
    #[command(flatten)]
    common: CommonArgs,
}

pub fn run(args: StressArgs) -> Result<ExitCode, ToolError> {
    let (settings, _) = settings(&args.common)?;
    let stage = parse_stage(args.stage.as_ref())?;
    let input = read_input(&args.file, stage)?;
    let shown = crate::syntax::parse::shown_path(&input.path);
    let result = crate::lint::guard::on_file_stack(|| -> Result<_, String> {
        let checked = check_source(&input, &settings);
        let first = checked.first().ok_or("the file was not checked")?;
        if first.verdict == Verdict::Reject {
            return Err("the shader does not compile (`glint check` shows why)".into());
        }
        let (parsed, resolution) =
            crate::lint::engine::analysis(&input, &settings).ok_or("the shader does not parse")?;
        let unit = parsed.unit.as_ref().ok_or("the shader does not parse")?;
        let types = crate::sema::typecheck::expression_types(
            unit,
            &resolution,
            &parsed.renames,
            first.version.number,
            first.version.is_es(),
        );
        let mut given = settings.ranges.clone();
        given.extend(crate::flow::ranges::annotations(
            &parsed.sources.main().text,
        ));
        crate::flow::stress::stress(
            unit,
            &resolution,
            &parsed.renames,
            &types,
            &given,
            args.samples,
            args.seed,
        )
        .map_err(|unsupported| format!("not supported by the evaluator: {}", unsupported.0))
    })
    .map_err(|what| ToolError::Io(format!("glint failed on `{shown}`: {what}")))?;
    let report = result.map_err(|why| ToolError::Usage(format!("`{shown}`: {why}")))?;
    match args.format {
        ListFormat::Json => print!("{}", crate::report::stress::render_json(&shown, &report)),
        _ => print!("{}", crate::report::stress::render_text(&shown, &report)),
    }
    Ok(ExitCode::SUCCESS)
}
