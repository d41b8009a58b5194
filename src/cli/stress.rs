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
    /// The low precision the witness and the local-error ranking are for:
    /// `highp`/`f32` or `mediump`/`f16` (both are always measured).
    #[arg(long, default_value = "f16")]
    precision: String,
    /// Set an input for every sample: `NAME=V[,V...]`, repeated or joined
    /// with `;` (the witness line of a report, pasted back).
    #[arg(long)]
    input: Vec<String>,
    /// Check glint's f32 results against a driver instead (`gl`: render
    /// the fragment shader with the same inputs, one sample per pixel of an
    /// RGBA32F framebuffer, through headless EGL). Exit 1 when a component
    /// differs by more than `--ulps`.
    #[arg(long, value_name = "ORACLE")]
    cross_check: Option<String>,
    /// The ulp bound of `--cross-check`.
    #[arg(long, default_value_t = DEFAULT_ULPS)]
    ulps: f64,
    /// Also write a self-contained HTML report to this file: the error
    /// table, the witnesses, the local error ranked and shown against the
    /// source, and the first NaN or infinity.
    #[arg(long, value_name = "FILE")]
    html: Option<PathBuf>,
    /// The stage of the file.
    #[arg(long)]
    stage: Option<String>,
    #[command(flatten)]
    common: CommonArgs,
}

/// The bound of `--cross-check gl`, in f32 ulps of the larger value: what
/// llvmpipe and glint's evaluator were measured to stay within on the
/// corpus (docs/numeric.md).
pub const DEFAULT_ULPS: f64 = 512.0;

/// Pixels (samples) the driver cross-check renders, at most.
const CROSS_CHECK_SAMPLES: usize = 1024;
const CROSS_CHECK_WIDTH: usize = 32;

/// What the driver cross-check found.
struct CrossCheck {
    renderer: String,
    samples: usize,
    compared: usize,
    max_ulps: f64,
    /// The worst component: its output name, sample, glint's and the driver's value.
    worst: Option<(String, usize, f64, f64)>,
    /// Components above the bound.
    above: usize,
    /// Components NaN in glint's run where the driver gave a number: the
    /// specification does not require built-ins to propagate NaN (GLSL 4.60
    /// §4.7.1), so these are not compared.
    nan_in_glint_only: usize,
    /// Samples glint discards and the driver does not.
    discard_mismatch: usize,
    /// Samples not compared because they call a built-in where the
    /// specification leaves its result undefined (`pow(0.0, -1.0)`,
    /// `rules/numeric.toml`'s undefined cases).
    undefined: usize,
}

/// Magnitudes below this count as this much (one step of an 8-bit colour
/// channel): a difference that cancellation makes large relative to a
/// nearly zero result is not a difference a pixel shows.
const ULP_FLOOR: f64 = 1.0 / 256.0;

/// The distance in f32 ulps of the larger magnitude, at least `ULP_FLOOR`
/// (0 for equal values, two NaNs or equal infinities; infinite when only
/// one is finite).
fn ulps(glint: f64, driver: f64) -> f64 {
    if glint == driver || (glint.is_nan() && driver.is_nan()) {
        return 0.0;
    }
    if !glint.is_finite() || !driver.is_finite() {
        return f64::INFINITY;
    }
    let size = glint.abs().max(driver.abs()).max(ULP_FLOOR);
    let exponent = (size.log2().floor() as i32).max(-126);
    (glint - driver).abs() / 2f64.powi(exponent - 23)
}

/// Renders the fragment shader with the evaluator's inputs and compares.
/// Why a shader is not compared with the driver: something the evaluator
/// cannot run (met only while running the samples), or something the driver
/// cross-check cannot set up or read.
enum Refusal {
    Evaluator(String),
    Driver(String),
}

impl std::fmt::Display for Refusal {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Refusal::Evaluator(why) => write!(f, "not supported by the evaluator: {why}"),
            Refusal::Driver(why) => write!(f, "not supported by the driver cross-check: {why}"),
        }
    }
}

fn cross_check_gl(
    evaluator: &crate::flow::stress::Evaluator<'_>,
    resolution: &crate::sema::resolve::Resolution,
    text: &str,
    version: crate::sema::version::ShaderVersion,
    samples: usize,
    seed: u64,
    bound: f64,
) -> Result<CrossCheck, Refusal> {
    use crate::sema::version::Profile;
    if version.is_es() {
        return Err(Refusal::Driver(
            "GLSL ES (the driver cross-check uses a desktop GL context)".into(),
        ));
    }
    let outputs = evaluator.outputs();
    // Where each output's components start in the evaluator's results.
    let mut offsets = Vec::new();
    let mut offset = 0;
    for (_, width) in &outputs {
        offsets.push(offset);
        offset += width;
    }
    // `gl_FragDepth` is read from the depth attachment, the colour output
    // from the one colour attachment.
    let depth_at = outputs
        .iter()
        .position(|(name, _)| name == "gl_FragDepth")
        .map(|index| offsets[index]);
    let colours: Vec<usize> = (0..outputs.len())
        .filter(|&index| outputs[index].0 != "gl_FragDepth")
        .collect();
    let [colour] = colours.as_slice() else {
        return Err(Refusal::Driver(format!(
            "{} colour outputs (the driver cross-check reads one colour attachment, and the depth)",
            colours.len()
        )));
    };
    let ((output, width), colour_at) = (&outputs[*colour], offsets[*colour]);
    let legacy = version.number < 130;
    let version_line = text
        .lines()
        .map(str::trim)
        .find(|l| l.starts_with("#version"))
        .map_or_else(|| "#version 110".to_owned(), str::to_owned);
    let mut vertex = format!(
        "{version_line}\n{} vec2 glint_corner;\n",
        if legacy { "attribute" } else { "in" }
    );
    let mut body = String::new();
    let mut declared_roots: Vec<&str> = Vec::new();
    for input in &evaluator.inputs {
        if input.storage == "builtin" {
            // A fixed-function input (compatibility profile): the generated
            // vertex shader writes the outputs it is derived from.
            let pair = crate::sema::builtins::builtins()
                .varying_pairs
                .iter()
                .find(|pair| pair.input == input.root);
            if let Some(pair) = pair {
                if !declared_roots.contains(&input.root.as_str()) {
                    declared_roots.push(&input.root);
                    let leaves = evaluator
                        .inputs
                        .iter()
                        .filter(|i| i.root == input.root)
                        .count();
                    let array = if input.aggregate {
                        format!("[{leaves}]")
                    } else {
                        String::new()
                    };
                    vertex.push_str(&format!(
                        "uniform {} glint_in_{}{array};\n",
                        input.ty, input.root
                    ));
                }
                let suffix = &input.name[input.root.len()..];
                for output in &pair.outputs {
                    body.push_str(&format!(
                        "    {output}{suffix} = glint_in_{};\n",
                        input.name
                    ));
                }
                continue;
            }
        }
        if input.aggregate && matches!(input.storage.as_str(), "in" | "varying") {
            // The generated vertex shader declares the same block or array as
            // an output, and writes each leaf from a uniform of its own.
            if !declared_roots.contains(&input.root.as_str()) {
                declared_roots.push(&input.root);
                vertex.push_str(&aggregate_output(resolution, &input.root, legacy)?);
            }
            let uniform = input_uniform(&input.name);
            vertex.push_str(&format!("uniform {} {uniform};\n", input.ty));
            body.push_str(&format!("    {} = {uniform};\n", input.name));
            continue;
        }
        if input.aggregate && input.storage != "uniform" {
            return Err(Refusal::Driver(format!(
                "the input `{}`, part of an array or struct (the driver cross-check passes on scalars, vectors and matrices)",
                input.root
            )));
        }
        if input.ty.starts_with("mat") {
            return Err(Refusal::Driver(format!(
                "the matrix input `{}` (the driver cross-check sets vectors and scalars)",
                input.name
            )));
        }
        match input.storage.as_str() {
            "uniform" => {}
            "in" | "varying" => {
                let flat = match input.interpolation {
                    Some(qualifier) => format!("{qualifier} "),
                    None if input.integer => "flat ".to_owned(),
                    None => String::new(),
                };
                let out = if legacy { "varying" } else { "out" };
                vertex.push_str(&format!(
                    "uniform {ty} glint_in_{name};\n{flat}{out} {ty} {name};\n",
                    ty = input.ty,
                    name = input.name
                ));
                body.push_str(&format!("    {0} = glint_in_{0};\n", input.name));
            }
            "builtin"
                if matches!(
                    input.name.as_str(),
                    "gl_FragCoord" | "gl_FrontFacing" | "gl_PointCoord"
                ) => {}
            _ => {
                return Err(Refusal::Driver(format!(
                    "the input `{}` (the driver cross-check sets uniforms, inputs, `gl_FragCoord` and `gl_FrontFacing`)",
                    input.name
                )))
            }
        }
    }
    // A shader that reads `gl_PointCoord` is drawn as one point a pixel wide
    // per sample, placed so that the pixel's centre falls at the sample's
    // point coordinate.
    let points = evaluator.inputs.iter().any(|i| i.name == "gl_PointCoord");
    let position = if points {
        vertex.push_str("uniform vec2 glint_point;\n");
        "glint_point"
    } else {
        "glint_corner"
    };
    vertex.push_str(&format!(
        "void main() {{\n{body}    gl_Position = vec4({position}, 0.0, 1.0);\n}}\n"
    ));
    let samples = samples.clamp(1, CROSS_CHECK_SAMPLES);
    let mut drawn = evaluator.draw(samples, seed);
    let mut point_positions = vec![[0.0; 2]; drawn.len()];
    // The driver gives these: pixel centres, the depth of z = 0, a
    // counter-clockwise (front-facing) triangle or a point (front-facing).
    for (index, values) in drawn.iter_mut().enumerate() {
        let (x, y) = (index % CROSS_CHECK_WIDTH, index / CROSS_CHECK_WIDTH);
        for (input, value) in evaluator.inputs.iter().zip(values.iter_mut()) {
            match input.name.as_str() {
                "gl_PointCoord" => {
                    // A multiple of 1/64 inside the point, so that the point's
                    // position and the driver's arithmetic on it are exact:
                    // s = 0.5 + (pixel centre - point centre).x and, with the
                    // default upper-left origin, t = 0.5 - (…).y; the 1 x 1
                    // viewport maps NDC (1 - 2s, 2t - 1) to that centre.
                    for v in value.iter_mut() {
                        *v = (*v * 64.0).round().clamp(4.0, 60.0) / 64.0;
                    }
                    let (s, t) = (value[0], value.get(1).copied().unwrap_or(0.5));
                    point_positions[index] = [1.0 - 2.0 * s, 2.0 * t - 1.0];
                }
                "gl_FragCoord" => {
                    let centre = [x as f64 + 0.5, y as f64 + 0.5, 0.5, 1.0];
                    for (k, v) in value.iter_mut().enumerate() {
                        *v = centre[k.min(3)];
                    }
                }
                "gl_FrontFacing" => value.iter_mut().for_each(|v| *v = 1.0),
                _ => {}
            }
        }
    }
    // One texel per sampler and sample: a 1 x 1 texture on the driver's side.
    let mut textures = Vec::new();
    for (name, ty) in evaluator.samplers() {
        let target = match ty.as_str() {
            "sampler1D" => "1D",
            "sampler2D" => "2D",
            "sampler3D" => "3D",
            "samplerCube" => "Cube",
            "sampler2DRect" => "Rect",
            _ => {
                return Err(Refusal::Driver(format!(
                    "the sampler `{name}` of type `{ty}` (the driver cross-check binds 1D, 2D, 3D, cube and rectangle textures of unorm texels)"
                )))
            }
        };
        textures.push((name, target.to_owned()));
    }
    let texels: Vec<Vec<[u8; 4]>> = (0..drawn.len())
        .map(|sample| {
            (0..textures.len())
                .map(|unit| {
                    let mut state = seed
                        ^ (sample as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15)
                        ^ (unit as u64 + 1).wrapping_mul(0xD6E8_FEB8_6659_FD93);
                    let mut texel = [0u8; 4];
                    for byte in &mut texel {
                        // splitmix64
                        state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
                        let mut z = state;
                        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
                        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
                        *byte = ((z ^ (z >> 31)) % 256) as u8;
                    }
                    texel
                })
                .collect()
        })
        .collect();
    let mut expected = Vec::new();
    for (values, sample_texels) in drawn.iter().zip(&texels) {
        let bound: Vec<(String, [f64; 4])> = textures
            .iter()
            .zip(sample_texels)
            .map(|((name, _), texel)| {
                // The unorm8 value k is k / 255 (OpenGL 4.6 §2.3.5.1), in f32.
                let value = texel.map(|k| f64::from((f64::from(k) / 255.0) as f32));
                (name.clone(), value)
            })
            .collect();
        expected.push(
            evaluator
                .run_f32(values, &bound)
                .map_err(|u| Refusal::Evaluator(u.0))?,
        );
    }
    let job = crate::oracle::gl::RenderJob {
        core: version.number >= 140 && version.profile != Profile::Compatibility,
        points,
        vertex,
        fragment: text.to_owned(),
        width: CROSS_CHECK_WIDTH,
        samples: drawn
            .iter()
            .zip(&point_positions)
            .map(|(values, point)| {
                let position = points.then(|| ("glint_point".to_owned(), false, point.to_vec()));
                evaluator
                    .inputs
                    .iter()
                    .zip(values)
                    .filter_map(|(input, value)| {
                        let name = match input.storage.as_str() {
                            "uniform" => input.name.clone(),
                            "in" | "varying" => input_uniform(&input.name),
                            "builtin" if declared_roots.contains(&input.root.as_str()) => {
                                format!("glint_in_{}", input.name)
                            }
                            _ => return None,
                        };
                        Some((name, input.integer, value.clone()))
                    })
                    .chain(position)
                    .collect()
            })
            .collect(),
        textures,
        texels,
    };
    let (info, pixels) = crate::oracle::gl::render(&job, &crate::oracle::OracleOptions::default())
        .map_err(|why| Refusal::Driver(format!("the driver: {why}")))?;
    let mut check = CrossCheck {
        renderer: info.renderer,
        samples,
        compared: 0,
        max_ulps: 0.0,
        worst: None,
        above: 0,
        nan_in_glint_only: 0,
        discard_mismatch: 0,
        undefined: 0,
    };
    for (index, (glint, pixel)) in expected.iter().zip(&pixels).enumerate() {
        if let Some((_, true)) = glint {
            check.undefined += 1;
            continue;
        }
        let Some((glint, _)) = glint else {
            // The driver must have discarded it too: the pixel keeps the clear colour.
            if !pixel[..4].iter().all(|v| v.is_nan()) {
                check.above += 1;
                check.discard_mismatch += 1;
            }
            continue;
        };
        check.compared += 1;
        // The depth attachment holds depths in [0, 1]: a written
        // `gl_FragDepth` is clamped to the depth range.
        let depth = depth_at.map(|at| (glint[at].clamp(0.0, 1.0), pixel[4]));
        let colour_components = (0..*width).map(|component| {
            let name = if *width == 1 {
                output.clone()
            } else {
                format!("{output}.{}", ["x", "y", "z", "w"][component])
            };
            (name, glint[colour_at + component], pixel[component])
        });
        let depth_component = depth.map(|(g, d)| ("gl_FragDepth".to_owned(), g, d));
        for (name, g, d) in colour_components.chain(depth_component) {
            let d = f64::from(d);
            if g.is_nan() && !d.is_nan() {
                check.nan_in_glint_only += 1;
                continue;
            }
            let distance = ulps(g, d);
            if distance > bound {
                check.above += 1;
            }
            if check.worst.is_none() || distance > check.max_ulps {
                check.max_ulps = distance;
                check.worst = Some((name, index, g, d));
            }
        }
    }
    if check.compared == 0 && check.discard_mismatch == 0 && check.undefined > 0 {
        return Err(Refusal::Driver(
            "every sample calls a built-in where its result is undefined".into(),
        ));
    }
    if check.compared == 0 && check.discard_mismatch == 0 {
        return Err(Refusal::Driver(
            "every sample was discarded: nothing to compare".into(),
        ));
    }
    Ok(check)
}

/// The uniform that carries a fragment input's leaf (`fragmentIn.normal`,
/// `weights[1]`) into the generated vertex shader.
fn input_uniform(leaf: &str) -> String {
    format!("glint_in_{}", leaf.replace(['.', '[', ']'], "_"))
}

/// The output declaration, for the generated vertex shader, that matches the
/// fragment input `root`: an interface block (same block name, members,
/// member types and interpolation) or an array of scalars or vectors.
fn aggregate_output(
    resolution: &crate::sema::resolve::Resolution,
    root: &str,
    legacy: bool,
) -> Result<String, Refusal> {
    use crate::sema::resolve::SymbolKind;
    use crate::sema::types::{Base, Ty};
    let refused = |what: &str| {
        Refusal::Driver(format!(
            "the input `{root}`, {what} (the driver cross-check passes on blocks and arrays of scalars and vectors)"
        ))
    };
    let (index, symbol) = resolution
        .symbols
        .iter()
        .enumerate()
        .find(|(_, s)| s.depth == 0 && s.name == root && s.kind == SymbolKind::Variable)
        .ok_or_else(|| refused("not found"))?;
    let basic = |ty: &Ty| matches!(ty, Ty::Scalar(_) | Ty::Vector(..));
    let interpolation =
        |qualifier: Option<&crate::sema::qualifiers::Interpolation>, ty: &Ty| match qualifier {
            Some(q) => format!("{} ", q.keyword()),
            None if matches!(ty.base(), Some(Base::Int | Base::UInt)) => "flat ".to_owned(),
            None => String::new(),
        };
    let declarator = |name: &str, ty: &Ty| match ty {
        Ty::Array(element, Some(n)) if basic(element) => Some(format!("{element} {name}[{n}]")),
        ty if basic(ty) => Some(format!("{ty} {name}")),
        _ => None,
    };
    // The qualifier written on the declaration; a block's members add their own.
    let written = resolution.interpolation.get(&index);
    let out = if legacy { "varying" } else { "out" };
    match &symbol.ty {
        Ty::Named(block)
            if resolution
                .symbols
                .iter()
                .any(|s| s.kind == SymbolKind::Block && s.name == *block) =>
        {
            let members = resolution
                .members
                .get(block)
                .ok_or_else(|| refused("a block glint has no members for"))?;
            let outer = interpolation(written, &symbol.ty);
            let mut text = format!("{outer}{out} {block} {{\n");
            for (member, ty) in members {
                let declared = declarator(member, ty)
                    .ok_or_else(|| refused("a block with a struct or matrix member"))?;
                let qualifier = interpolation(
                    resolution
                        .member_interpolation
                        .get(&(block.clone(), member.clone())),
                    ty,
                );
                text.push_str(&format!("    {qualifier}{declared};\n"));
            }
            text.push_str(&format!("}} {root};\n"));
            Ok(text)
        }
        Ty::Array(element, Some(_)) if basic(element) => {
            let declared = declarator(root, &symbol.ty).ok_or_else(|| refused("an array"))?;
            // An integer array is `flat` even when nothing is written.
            let qualifier = interpolation(written, element);
            Ok(format!("{qualifier}{out} {declared};\n"))
        }
        Ty::Named(_) => Err(refused("a struct")),
        _ => Err(refused("part of an array or struct")),
    }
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

enum Checked {
    /// The report, and the main file's text (for `--html`).
    Stress(crate::flow::stress::StressReport, String),
    Driver(CrossCheck),
}

fn print_cross_check(shown: &str, check: &CrossCheck, args: &StressArgs) -> ExitCode {
    let finite = |x: f64| {
        if x.is_finite() {
            serde_json::json!(x)
        } else {
            serde_json::json!(x.to_string())
        }
    };
    match args.format {
        ListFormat::Json => {
            let worst = check.worst.as_ref().map(|(name, sample, g, d)| {
                serde_json::json!({
                    "output": name, "sample": sample, "glint": finite(*g), "driver": finite(*d),
                })
            });
            let value = serde_json::json!({
                "schema": "glint/stress-cross-check/v1",
                "file": shown,
                "oracle": "gl",
                "renderer": check.renderer,
                "samples": check.samples,
                "compared": check.compared,
                "bound_ulps": args.ulps,
                "max_ulps": finite(check.max_ulps),
                "above_bound": check.above,
                "nan_in_glint_only": check.nan_in_glint_only,
                "discard_mismatch": check.discard_mismatch,
                "undefined": check.undefined,
                "worst": worst,
            });
            println!(
                "{}",
                serde_json::to_string_pretty(&value).expect("JSON values serialize")
            );
        }
        _ => {
            println!(
                "{shown}: {} against glint's f32 evaluator: {} samples, {} compared, max {} ulps (bound {})",
                check.renderer,
                check.samples,
                check.compared,
                crate::flow::ranges::format_number(check.max_ulps),
                args.ulps
            );
            if let Some((name, sample, g, d)) = &check.worst {
                println!("  worst: `{name}` at sample {sample}: glint {g:?}, driver {d:?}");
            }
            if check.discard_mismatch > 0 {
                println!(
                    "  {} samples discarded by glint but not by the driver",
                    check.discard_mismatch
                );
            }
            if check.undefined > 0 {
                println!(
                    "  {} samples not compared: they call a built-in where its result is undefined",
                    check.undefined
                );
            }
            if check.nan_in_glint_only > 0 {
                println!(
                    "  {} components NaN in glint only (not compared: built-ins need not propagate NaN)",
                    check.nan_in_glint_only
                );
            }
        }
    }
    if check.above > 0 {
        ExitCode::from(1)
    } else {
        ExitCode::SUCCESS
    }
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
        if let Some(oracle) = &args.cross_check {
            if oracle != "gl" {
                return Err(format!("`--cross-check {oracle}`: only `gl` is known"));
            }
            if first.stage != Some(crate::syntax::Stage::Fragment) {
                return Err(
                    "not supported by the driver cross-check: only fragment shaders are rendered"
                        .into(),
                );
            }
            let evaluator = crate::flow::stress::Evaluator::new(
                unit,
                &resolution,
                &parsed.renames,
                &types,
                &given,
            )
            .map_err(|u| format!("not supported by the evaluator: {}", u.0))?;
            return cross_check_gl(
                &evaluator,
                &resolution,
                &parsed.sources.main().text,
                first.version,
                args.samples,
                args.seed,
                args.ulps,
            )
            .map(Checked::Driver)
            .map_err(|refusal| refusal.to_string());
        }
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
                fragment: first.stage == Some(crate::syntax::Stage::Fragment),
            },
            &line_of,
        )
        .map(|report| Checked::Stress(report, parsed.sources.main().text.clone()))
        .map_err(|unsupported| format!("not supported by the evaluator: {}", unsupported.0))
    })
    .map_err(|what| ToolError::Io(format!("glint failed on `{shown}`: {what}")))?;
    let (report, source) =
        match result.map_err(|why| ToolError::Usage(format!("`{shown}`: {why}")))? {
            Checked::Stress(report, source) => (report, source),
            Checked::Driver(check) => return Ok(print_cross_check(&shown, &check, &args)),
        };
    if let Some(html) = &args.html {
        let page = crate::report::stress::render_html(&shown, &report, low_f32, &source);
        std::fs::write(html, page)
            .map_err(|e| ToolError::Io(format!("cannot write `{}`: {e}", html.display())))?;
    }
    match args.format {
        ListFormat::Json => print!("{}", crate::report::stress::render_json(&shown, &report)),
        _ => print!(
            "{}",
            crate::report::stress::render_text(&shown, &report, low_f32)
        ),
    }
    Ok(ExitCode::SUCCESS)
}
