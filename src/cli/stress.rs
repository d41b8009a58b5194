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
    #[arg(long, value_enum, default_value = "text")]
    format: ListFormat,
    /// The low precision the witness and the local-error ranking are for:
    /// `highp`/`f32` or `mediump`/`f16` (both are always measured).
    #[arg(long, default_value = "f16")]
    precision: String,
    /// Set an input for every sample: `NAME=V[,V...]`, repeated or joined
    /// with `;` (the witness line of a report, pasted back).
    #[arg(long)]
    input: Vec<String>,
    /// The stage of the file.
    #[arg(long)]
    stage: Option<String>,
    #[command(flatten)]
    common: CommonArgs,
}

/// `c=0.25;v=1,2,3` (or several `--input`s) as named values.
pub fn parse_inputs(texts: &[String]) -> Result<Vec<(String, Vec<f64>)>, String> {
    let mut out = Vec::new();
    for text in texts {
        for part in text.split(';').map(str::trim).filter(|p| !p.is_empty()) {
            let (name, values) = part
                .split_once('=')
                .ok_or_else(|| format!("`--input {part}`: expected NAME=V[,V...]"))?;
            let values: Result<Vec<f64>, _> =
                values.split(',').map(|v| v.trim().parse::<f64>()).collect();
            let values =
                values.map_err(|_| format!("`--input {part}`: a value is not a number"))?;
            out.push((name.trim().to_owned(), values));
        }
    }
    Ok(out)
}

pub fn run(args: StressArgs) -> Result<ExitCode, ToolError> {
    let (settings, _) = settings(&args.common)?;
    let low_f32 = match args.precision.as_str() {
        "highp" | "f32" => true,
        "mediump" | "f16" => false,
        other => {
            return Err(ToolError::Usage(format!(
                "`--precision {other}`: expected highp, mediump, f32 or f16"
            )))
        }
    };
    let fixed = parse_inputs(&args.input).map_err(ToolError::Usage)?;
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
        let line_of = |span: crate::syntax::Span| {
            parsed
                .sources
                .get(span.file)
                .line_col(span.start as usize)
                .line
        };
        crate::flow::stress::stress(
            unit,
            &resolution,
            &parsed.renames,
            &types,
            &given,
            &fixed,
            crate::flow::stress::StressOptions {
                samples: args.samples,
                seed: args.seed,
            },
            &line_of,
        )
        .map_err(|unsupported| format!("not supported by the evaluator: {}", unsupported.0))
    })
    .map_err(|what| ToolError::Io(format!("glint failed on `{shown}`: {what}")))?;
    let report = result.map_err(|why| ToolError::Usage(format!("`{shown}`: {why}")))?;
    match args.format {
        ListFormat::Json => print!("{}", crate::report::stress::render_json(&shown, &report)),
        _ => print!(
            "{}",
            crate::report::stress::render_text(&shown, &report, low_f32)
        ),
    }
    Ok(ExitCode::SUCCESS)
}
