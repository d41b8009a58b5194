//! `glint cost`: the branch cost model for each shader (`flow::cost`).

use std::path::PathBuf;
use std::process::ExitCode;

use clap::Args;

use super::{collect_inputs, parse_stage, settings, CommonArgs, ListFormat, ToolError};
use crate::lint::{check_source, Verdict};

#[derive(Args, Debug, Clone)]
pub struct CostArgs {
    /// Files and folders.
    paths: Vec<PathBuf>,
    /// The weight profile of `rules/cost.toml`: `scalar` (default) or `vec4`.
    #[arg(long, default_value = "scalar")]
    profile: String,
    /// A row per function, not only `main`.
    #[arg(long)]
    functions: bool,
    /// Print the source with a cost column per line (divergent lines marked `!`).
    #[arg(long)]
    annotate: bool,
    /// `text` or `json` (`markdown` prints the text).
    #[arg(long, value_enum, default_value = "text")]
    format: ListFormat,
    /// Count every loop body once (the static cost, comparable with an
    /// instruction count), instead of multiplying by constant trip counts.
    #[arg(long = "static")]
    loops_once: bool,
    /// Also write a self-contained HTML heat map to this file.
    #[arg(long, value_name = "FILE")]
    html: Option<PathBuf>,
    /// The stage of every input.
    #[arg(long)]
    stage: Option<String>,
    #[command(flatten)]
    common: CommonArgs,
}

/// One shader's analysis, owned, for the renderers.
pub struct Costed {
    pub path: String,
    pub stage: Option<&'static str>,
    pub source: crate::syntax::SourceFile,
    pub cost: crate::flow::cost::ShaderCost,
    pub causes: Vec<Vec<(u32, String)>>,
}

/// The cost of one input, or why there is none.
pub fn cost_of(
    input: &crate::lint::Input,
    settings: &crate::lint::Settings,
    profile: &crate::flow::cost::Profile,
    loops_once: bool,
) -> Result<Costed, String> {
    let shown = crate::syntax::parse::shown_path(&input.path);
    let checked = check_source(input, settings);
    let Some(first) = checked.first() else {
        return Err(format!("`{shown}` was not checked"));
    };
    cost_of_checked(first, input, settings, profile, loops_once)
}

/// The cost of an input already checked (`first` is its first report), or why there is none.
pub fn cost_of_checked(
    first: &crate::lint::FileReport,
    input: &crate::lint::Input,
    settings: &crate::lint::Settings,
    profile: &crate::flow::cost::Profile,
    loops_once: bool,
) -> Result<Costed, String> {
    let shown = crate::syntax::parse::shown_path(&input.path);
    if let Some(refusal) = first
        .diagnostics
        .iter()
        .find(|d| matches!(d.rule.code, "GL0903" | "GL0999"))
    {
        return Err(format!("`{shown}` was not analysed: {}", refusal.message));
    }
    if first.verdict == Verdict::Reject {
        return Err(format!(
            "`{shown}` does not compile (`glint check` shows why)"
        ));
    }
    let Some((parsed, resolution)) = crate::lint::engine::analysis(input, settings) else {
        return Err(format!("`{shown}` does not parse"));
    };
    let Some(unit) = &parsed.unit else {
        return Err(format!("`{shown}` does not parse"));
    };
    let types = crate::sema::typecheck::expression_types(
        unit,
        &resolution,
        &parsed.renames,
        first.version.number,
        first.version.is_es(),
    );
    let analysis =
        crate::flow::uniformity::analyse(unit, &resolution, &parsed.renames, true, &types);
    let uniform = crate::flow::branch_uniformity(unit, &analysis);
    let dead = crate::sema::dead::analyse(unit, &resolution, &parsed.renames);
    let calls = crate::sema::calls::call_graph(unit, &parsed.renames);
    let cost = crate::flow::cost::analyse(
        unit,
        &resolution,
        &parsed.renames,
        &types,
        &crate::flow::cost::Options {
            profile,
            uniform: &|node| uniform.get(&node).map(|u| u.is_none()),
            loops_once,
            dead: &dead.statements,
            calls: &calls,
        },
    );
    let source = first.sources.main().clone();
    let causes = cost
        .branches
        .iter()
        .map(|b| {
            uniform
                .get(&b.node)
                .cloned()
                .flatten()
                .unwrap_or_default()
                .into_iter()
                .map(|(span, text)| (source.line_col(span.start as usize).line, text))
                .collect()
        })
        .collect();
    Ok(Costed {
        path: shown,
        stage: first.stage.map(|s| s.name()),
        source,
        cost,
        causes,
    })
}

pub fn run(args: CostArgs) -> Result<ExitCode, ToolError> {
    let (settings, _) = settings(&args.common)?;
    let stage = parse_stage(args.stage.as_ref())?;
    let profile = crate::flow::cost::profiles()
        .iter()
        .find(|p| p.name == args.profile)
        .ok_or_else(|| {
            let names: Vec<&str> = crate::flow::cost::profiles()
                .iter()
                .map(|p| p.name.as_str())
                .collect();
            ToolError::Usage(format!(
                "`{}` is not a cost profile (one of: {})",
                args.profile,
                names.join(", ")
            ))
        })?;
    let inputs = collect_inputs(&args.paths, stage, false)?;
    let results = super::run_parallel(&inputs, None, |input| {
        crate::lint::guard::catch(|| cost_of(input, &settings, profile, args.loops_once))
            .unwrap_or_else(|what| {
                Err(format!(
                    "glint failed on `{}`, which was not costed: {what}",
                    crate::syntax::parse::shown_path(&input.path)
                ))
            })
    });
    let mut costed = Vec::new();
    let mut skipped = Vec::new();
    for result in results {
        match result {
            Ok(c) => costed.push(c),
            Err(why) => skipped.push(why),
        }
    }
    let reports: Vec<crate::report::cost::CostReport<'_>> = costed
        .iter()
        .map(|c| crate::report::cost::CostReport {
            path: c.path.clone(),
            stage: c.stage,
            source: &c.source,
            cost: &c.cost,
            causes: c.causes.clone(),
        })
        .collect();
    match (args.format, args.annotate) {
        (ListFormat::Json, _) => print!("{}", crate::report::cost::render_json(&reports)),
        (_, true) => print!("{}", crate::report::cost::render_annotated(&reports)),
        _ => print!(
            "{}",
            crate::report::cost::render_text(&reports, args.functions)
        ),
    }
    for why in &skipped {
        eprintln!("note: not costed: {why}");
    }
    if let Some(path) = &args.html {
        let html = crate::report::cost::render_html(&reports);
        crate::fix::write::write_output(path, html.as_bytes(), Default::default())
            .map_err(|e| ToolError::Io(format!("cannot write `{}`: {e}", path.display())))?;
    }
    Ok(ExitCode::SUCCESS)
}
