//! `glint stress`: runs a shader's `main` on sampled inputs three times, in
//! f64 (the reference), in f32 (rounded after every operation) and in f16
//! (rounded to 11 significant bits and clamped to the format after every
//! operation, as WEBGL_debug_shader_precision emulates mediump), and
//! measures per output component how many bits of the f32 and f16 results
//! are wrong.
//!
//! The interpreter covers the subset listed in `docs/numeric.md`: float,
//! int and bool scalars and vectors, swizzles, arithmetic, control flow
//! (loops stop at a trip limit), user functions and the built-ins of the
//! numeric table. Anything else (matrices, arrays, structs, textures) makes
//! the shader unsupported, said so by name: never a guess.

use std::collections::HashMap;

use crate::flow::ranges::GivenRange;
use crate::sema::ids::NodeId;
use crate::sema::numeric::numeric_tables;
use crate::sema::qualifiers::Storage;
use crate::sema::resolve::{node_span, root_variable, Resolution};
use crate::sema::types::{Base, Ty};
use crate::syntax::ast;
use crate::syntax::keywords::Renames;
use crate::syntax::Span;

/// A precision the shader is run in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Precision {
    F64,
    F32,
    F16,
}

impl Precision {
    pub fn round(self, x: f64) -> f64 {
        match self {
            Precision::F64 => x,
            Precision::F32 => x as f32 as f64,
            Precision::F16 => round_f16(x),
        }
    }

    /// The gap between `x` and the next representable value of this format.
    fn ulp(self, x: f64) -> f64 {
        let (mantissa, min_exponent) = match self {
            Precision::F64 => (52, -1022),
            Precision::F32 => (23, -126),
            Precision::F16 => (10, -14),
        };
        let exponent = if x == 0.0 {
            min_exponent
        } else {
            (x.abs().log2().floor() as i32).max(min_exponent)
        };
        2f64.powi(exponent - mantissa)
    }
}

/// Rounds to the nearest binary16 value (ties to even), with overflow to infinity.
pub fn round_f16(x: f64) -> f64 {
    if x == 0.0 || !x.is_finite() {
        return x;
    }
    let exponent = (x.abs().log2().floor() as i32).max(-14);
    let quantum = 2f64.powi(exponent - 10);
    let rounded = (x / quantum).round_ties_even() * quantum;
    if rounded.abs() > 65504.0 {
        f64::INFINITY.copysign(x)
    } else {
        rounded
    }
}

/// Why a shader cannot be run.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Unsupported(pub String);

/// One input the sampler sets, with the range it is drawn from.
#[derive(Debug, Clone, PartialEq)]
pub struct InputRange {
    pub name: String,
    pub components: usize,
    pub lo: f64,
    pub hi: f64,
    /// Whether the range is given (table, annotation, config) or a default.
    pub given: bool,
    /// Values set by `--input` (every sample uses them).
    pub fixed: Option<Vec<f64>>,
    /// An `int`, `uint` or `bool` input: drawn values are truncated.
    pub integer: bool,
    /// The GLSL type (`vec3`), and the storage (`uniform`, `in`, `varying`,
    /// `attribute`; `builtin` for a built-in input).
    pub ty: String,
    pub storage: String,
    /// The interpolation qualifier written on the input (`flat`...).
    pub interpolation: Option<&'static str>,
    /// The variable the input is part of (`light` for `light.position`),
    /// and where in its flattened value.
    pub root: String,
    pub offset: usize,
    /// Part of a struct or array.
    pub aggregate: bool,
}

/// The statistics of one output component.
#[derive(Debug, Clone, PartialEq)]
pub struct OutputStats {
    /// `color.x`.
    pub name: String,
    pub f32_max_bits: f64,
    pub f32_mean_bits: f64,
    pub f16_max_bits: f64,
    pub f16_mean_bits: f64,
    /// Shares of samples whose result is NaN or infinite, per precision.
    pub f64_non_finite: f64,
    pub f32_non_finite: f64,
    pub f16_non_finite: f64,
    /// The input values of the sample with the worst f16 error, by input.
    pub witness: Vec<(String, Vec<f64>)>,
    /// The same for the worst f32 error.
    pub witness_f32: Vec<(String, Vec<f64>)>,
}

/// The error one source line's operations add when their inputs are exact
/// (Herbie's local error): each float operation of the f64 run is done
/// again in f32 and in f16 on its f64 operands rounded to that format, and
/// compared with its f64 result.
#[derive(Debug, Clone, PartialEq)]
pub struct LocalError {
    pub line: u32,
    /// The operation on the line with the largest mean error (`+`, `cos`).
    pub operation: String,
    /// Where it is.
    pub span: Span,
    /// How many operations were evaluated on the line (over all samples).
    pub evaluations: usize,
    pub f32_max_bits: f64,
    pub f32_mean_bits: f64,
    pub f16_max_bits: f64,
    pub f16_mean_bits: f64,
}

/// The operation where a NaN or an infinity first appears from finite
/// operands, the most frequent over the samples of one precision.
#[derive(Debug, Clone, PartialEq)]
pub struct FirstNonFinite {
    pub line: u32,
    pub operation: String,
    pub span: Span,
    /// Samples whose first non-finite value appears there.
    pub samples: usize,
}

#[derive(Debug, Clone, PartialEq)]
pub struct StressReport {
    pub samples: usize,
    pub seed: u64,
    pub inputs: Vec<InputRange>,
    pub outputs: Vec<OutputStats>,
    /// Samples whose run hit the trip limit of a loop, per precision (f64, f32, f16).
    pub trip_limited: [usize; 3],
    /// Samples `discard`ed in the reference run.
    pub discarded: usize,
    /// Local error per source line, worst first (by f32 mean, then f16 mean).
    pub local: Vec<LocalError>,
    /// Where a NaN or infinity first appears, per precision (f64, f32, f16).
    pub first_non_finite: [Option<FirstNonFinite>; 3],
}

/// What a run is for, beyond its outputs.
#[derive(Debug, Clone, Copy, Default)]
pub struct StressOptions {
    pub samples: usize,
    pub seed: u64,
    /// A fragment shader: the compatibility profile's fixed-function
    /// inputs (`gl_Color`, `gl_TexCoord[]`) are inputs to sample.
    pub fragment: bool,
}

/// Loop iterations per run before the loop is stopped.
const TRIP_LIMIT: usize = 4096;
/// Loop iterations of all loops of one run (nested loops multiply).
const TRIP_BUDGET: usize = 1 << 16;
/// Nested calls of user functions before the run is stopped.
const CALL_DEPTH: usize = 32;

/// Runs `main` on `samples` sampled inputs. `fixed` sets inputs by name for
/// every sample (`--input`, a witness pasted back); `line_of` maps a span to
/// its source line, for the local error and the first non-finite value.
#[allow(clippy::too_many_arguments)]
pub fn stress(
    unit: &ast::TranslationUnit,
    resolution: &Resolution,
    renames: &Renames,
    types: &crate::sema::ids::NodeMap<Ty>,
    given: &[GivenRange],
    fixed: &[(String, Vec<f64>)],
    options: StressOptions,
    line_of: &dyn Fn(Span) -> u32,
) -> Result<StressReport, Unsupported> {
    let StressOptions {
        samples,
        seed,
        fragment,
    } = options;
    let program = Program::new(unit, resolution, renames, types, fragment)?;
    let mut inputs = program.inputs(given)?;
    for (name, values) in fixed {
        let input = inputs.iter_mut().find(|i| &i.name == name).ok_or_else(|| {
            Unsupported(format!(
                "`--input {name}=...`: the shader has no input or uniform `{name}` to set"
            ))
        })?;
        if values.len() != input.components {
            return Err(Unsupported(format!(
                "`--input {name}=...` gives {} values; `{name}` has {} components",
                values.len(),
                input.components
            )));
        }
        input.fixed = Some(values.clone());
    }
    let outputs = program.outputs()?;
    if outputs.is_empty() {
        return Err(Unsupported(
            "the shader writes no output glint can read".into(),
        ));
    }
    let mut rng = Rng(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1);
    let mut stats: Vec<Accumulator> = outputs
        .iter()
        .flat_map(|(name, width, _)| {
            (0..*width).map(move |i| Accumulator::new(component_name(name, *width, i)))
        })
        .collect();
    let mut trip_limited = [0; 3];
    let mut discarded = 0;
    // Operations are told apart by node: the tokens of one macro expansion share a span.
    let mut local: crate::sema::ids::NodeMap<LocalStat> = Default::default();
    let mut first_bad: HashMap<(usize, NodeId), (Span, usize, String)> = HashMap::new();
    for sample in 0..samples {
        let values: Vec<Vec<f64>> = inputs
            .iter()
            .map(|input| {
                (0..input.components)
                    .map(|component| {
                        let x = draw(&mut rng, input, sample, component);
                        if input.integer {
                            x.trunc()
                        } else {
                            x
                        }
                    })
                    .collect()
            })
            .collect();
        // Each format's run is compared with an f64 run on the same inputs,
        // rounded to that format: the error is the computation's, not the inputs'.
        let mut results: Vec<Vec<f64>> = Vec::new();
        for (k, (precision, inputs_in)) in [
            (Precision::F64, Precision::F32),
            (Precision::F32, Precision::F32),
            (Precision::F64, Precision::F16),
            (Precision::F16, Precision::F16),
        ]
        .into_iter()
        .enumerate()
        {
            let rounded: Vec<Vec<f64>> = values
                .iter()
                .map(|v| v.iter().map(|x| inputs_in.round(*x)).collect())
                .collect();
            let texture_seed = seed ^ (sample as u64).wrapping_mul(0xD6E8_FEB8_6659_FD93);
            let run = program.run(
                precision,
                &inputs,
                &rounded,
                &outputs,
                (texture_seed, inputs_in),
                k == 0,
                None,
            )?;
            let slot = [0, 1, 0, 2][k];
            if k != 2 {
                if let Some((node, span, operation)) = &run.first_bad {
                    first_bad
                        .entry((slot, *node))
                        .or_insert((*span, 0, operation.clone()))
                        .1 += 1;
                }
            }
            for (node, stat) in run.local {
                local.entry(node).or_default().merge(stat);
            }
            if run.trip_limited && k != 2 {
                trip_limited[slot] += 1;
            }
            if k == 0 && run.discarded {
                discarded += 1;
            }
            results.push(run.outputs);
        }
        if results[0].is_empty() || results[2].is_empty() {
            continue;
        }
        for (i, accumulator) in stats.iter_mut().enumerate() {
            let at = |run: &Vec<f64>| run.get(i).copied().unwrap_or(f64::NAN);
            accumulator.add(
                [
                    at(&results[0]),
                    at(&results[1]),
                    at(&results[2]),
                    at(&results[3]),
                ],
                &inputs,
                &values,
            );
        }
    }
    // Per line: the worst operation's mean, the worst max.
    let mut by_line: HashMap<u32, LocalError> = HashMap::new();
    for stat in local.into_values() {
        let Some(span) = stat.span else { continue };
        let n = stat.count.max(1) as f64;
        let entry = LocalError {
            line: line_of(span),
            operation: stat.operation.clone(),
            span,
            evaluations: stat.count,
            f32_max_bits: stat.f32_max,
            f32_mean_bits: stat.f32_sum / n,
            f16_max_bits: stat.f16_max,
            f16_mean_bits: stat.f16_sum / n,
        };
        match by_line.get_mut(&entry.line) {
            Some(line) => {
                let evaluations = line.evaluations + entry.evaluations;
                let (f32_max, f16_max) = (
                    line.f32_max_bits.max(entry.f32_max_bits),
                    line.f16_max_bits.max(entry.f16_max_bits),
                );
                if (entry.f32_mean_bits, entry.f16_mean_bits)
                    > (line.f32_mean_bits, line.f16_mean_bits)
                {
                    *line = entry;
                }
                line.evaluations = evaluations;
                line.f32_max_bits = f32_max;
                line.f16_max_bits = f16_max;
            }
            None => {
                by_line.insert(entry.line, entry);
            }
        }
    }
    let mut local: Vec<LocalError> = by_line.into_values().collect();
    local.sort_by(|a, b| {
        (b.f32_mean_bits, b.f16_mean_bits)
            .partial_cmp(&(a.f32_mean_bits, a.f16_mean_bits))
            .unwrap_or(std::cmp::Ordering::Equal)
            .then(a.line.cmp(&b.line))
    });
    let mut first_non_finite: [Option<FirstNonFinite>; 3] = [None, None, None];
    for ((slot, _), (span, samples, operation)) in first_bad {
        let better = match &first_non_finite[slot] {
            Some(current) => {
                (samples, std::cmp::Reverse(span.start))
                    > (current.samples, std::cmp::Reverse(current.span.start))
            }
            None => true,
        };
        if better {
            first_non_finite[slot] = Some(FirstNonFinite {
                line: line_of(span),
                operation,
                span,
                samples,
            });
        }
    }
    Ok(StressReport {
        samples,
        seed,
        inputs,
        outputs: stats.into_iter().map(Accumulator::finish).collect(),
        trip_limited,
        discarded,
        local,
        first_non_finite,
    })
}

/// `main`, ready to run in f32 on inputs the caller chooses: for the
/// cross-check against a driver (`glint stress --cross-check gl`).
pub struct Evaluator<'a> {
    program: Program<'a>,
    pub inputs: Vec<InputRange>,
    outputs: Vec<(String, usize, Option<usize>)>,
}

impl<'a> Evaluator<'a> {
    pub fn new(
        unit: &'a ast::TranslationUnit,
        resolution: &'a Resolution,
        renames: &'a Renames,
        types: &'a crate::sema::ids::NodeMap<Ty>,
        given: &[GivenRange],
    ) -> Result<Evaluator<'a>, Unsupported> {
        let program = Program::new(unit, resolution, renames, types, true)?;
        let inputs = program.inputs(given)?;
        let outputs = program.outputs()?;
        if outputs.is_empty() {
            return Err(Unsupported(
                "the shader writes no output glint can read".into(),
            ));
        }
        Ok(Evaluator {
            program,
            inputs,
            outputs,
        })
    }

    /// The outputs, by name and width, in the order `run_f32` gives them.
    pub fn outputs(&self) -> Vec<(String, usize)> {
        self.outputs
            .iter()
            .map(|(name, width, _)| (name.clone(), *width))
            .collect()
    }

    /// `samples` draws of every input, as `glint stress` draws them.
    pub fn draw(&self, samples: usize, seed: u64) -> Vec<Vec<Vec<f64>>> {
        let mut rng = Rng(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1);
        (0..samples)
            .map(|sample| {
                self.inputs
                    .iter()
                    .map(|input| {
                        (0..input.components)
                            .map(|component| {
                                let x = draw(&mut rng, input, sample, component);
                                if input.integer {
                                    x.trunc()
                                } else {
                                    Precision::F32.round(x)
                                }
                            })
                            .collect()
                    })
                    .collect()
            })
            .collect()
    }

    /// The samplers `main` may look up (uniforms), by name and type.
    pub fn samplers(&self) -> Vec<(String, String)> {
        let resolution = self.program.resolution;
        let mut samplers: Vec<(String, String)> = resolution
            .symbols
            .iter()
            .enumerate()
            .filter(|(index, symbol)| {
                symbol.depth == 0
                    && resolution.storage.get(index).copied() == Some(Storage::Uniform)
            })
            .filter_map(|(_, symbol)| match &symbol.ty {
                Ty::Opaque(ty) => Some((symbol.name.clone(), ty.clone())),
                _ => None,
            })
            .collect();
        samplers.sort();
        samplers
    }

    /// The f32 run on `values` (by input) with `texels` (one per sampler,
    /// returned by every lookup of it): the outputs' components in order,
    /// or `None` when the sample is discarded; and whether the run called
    /// a built-in where its result is undefined (`pow(0.0, -1.0)`).
    pub fn run_f32(
        &self,
        values: &[Vec<f64>],
        texels: &[(String, [f64; 4])],
    ) -> Result<Option<(Vec<f64>, bool)>, Unsupported> {
        let run = self.program.run(
            Precision::F32,
            &self.inputs,
            values,
            &self.outputs,
            (0, Precision::F32),
            false,
            Some(texels),
        )?;
        Ok((!run.discarded).then_some((run.outputs, run.undefined)))
    }
}

/// The local error of one operation, over the samples.
#[derive(Debug, Clone, Default)]
struct LocalStat {
    operation: String,
    span: Option<Span>,
    count: usize,
    f32_max: f64,
    f32_sum: f64,
    f16_max: f64,
    f16_sum: f64,
}

impl LocalStat {
    fn merge(&mut self, other: LocalStat) {
        if self.operation.is_empty() {
            self.operation = other.operation;
            self.span = other.span;
        }
        self.count += other.count;
        self.f32_max = self.f32_max.max(other.f32_max);
        self.f32_sum += other.f32_sum;
        self.f16_max = self.f16_max.max(other.f16_max);
        self.f16_sum += other.f16_sum;
    }

    fn add(&mut self, operation: &str, span: Span, f32_bits: f64, f16_bits: f64) {
        if self.operation.is_empty() {
            self.operation = operation.to_owned();
            self.span = Some(span);
        }
        self.count += 1;
        self.f32_max = self.f32_max.max(f32_bits);
        self.f32_sum += f32_bits;
        self.f16_max = self.f16_max.max(f16_bits);
        self.f16_sum += f16_bits;
    }
}

fn component_name(name: &str, width: usize, i: usize) -> String {
    if width == 1 {
        name.to_owned()
    } else {
        format!("{name}.{}", ["x", "y", "z", "w"][i.min(3)])
    }
}

/// Bits of error of `value` against `reference` in a format: log2 of one
/// plus the error in units in the last place of the reference.
pub fn error_bits(precision: Precision, reference: f64, value: f64) -> f64 {
    let total = match precision {
        Precision::F64 => 64.0,
        Precision::F32 => 32.0,
        Precision::F16 => 16.0,
    };
    match (reference.is_finite(), value.is_finite()) {
        (true, true) => {
            let ulps = (value - reference).abs() / precision.ulp(reference);
            (1.0 + ulps).log2().min(total)
        }
        (false, false)
            if reference.is_nan() == value.is_nan()
                && (reference.is_nan() || reference == value) =>
        {
            0.0
        }
        _ => total,
    }
}

struct Accumulator {
    name: String,
    count: usize,
    f32_max: f64,
    f32_sum: f64,
    f16_max: f64,
    f16_sum: f64,
    non_finite: [usize; 3],
    witness: Vec<(String, Vec<f64>)>,
    witness_f32: Vec<(String, Vec<f64>)>,
}

impl Accumulator {
    fn new(name: String) -> Accumulator {
        Accumulator {
            name,
            count: 0,
            f32_max: 0.0,
            f32_sum: 0.0,
            f16_max: 0.0,
            f16_sum: 0.0,
            non_finite: [0; 3],
            witness: Vec::new(),
            witness_f32: Vec::new(),
        }
    }

    /// `[reference for f32, f32, reference for f16, f16]`.
    fn add(&mut self, runs: [f64; 4], inputs: &[InputRange], values: &[Vec<f64>]) {
        self.count += 1;
        for (k, v) in [runs[0], runs[1], runs[3]].into_iter().enumerate() {
            if !v.is_finite() {
                self.non_finite[k] += 1;
            }
        }
        let e32 = error_bits(Precision::F32, runs[0], runs[1]);
        let e16 = error_bits(Precision::F16, runs[2], runs[3]);
        let named = || -> Vec<(String, Vec<f64>)> {
            inputs
                .iter()
                .zip(values)
                .map(|(input, v)| (input.name.clone(), v.clone()))
                .collect()
        };
        if e32 > self.f32_max || self.witness_f32.is_empty() {
            self.witness_f32 = named();
        }
        self.f32_max = self.f32_max.max(e32);
        self.f32_sum += e32;
        if e16 > self.f16_max || self.witness.is_empty() {
            self.witness = inputs
                .iter()
                .zip(values)
                .map(|(input, v)| (input.name.clone(), v.clone()))
                .collect();
        }
        self.f16_max = self.f16_max.max(e16);
        self.f16_sum += e16;
    }

    fn finish(self) -> OutputStats {
        let n = self.count.max(1) as f64;
        OutputStats {
            name: self.name,
            f32_max_bits: self.f32_max,
            f32_mean_bits: self.f32_sum / n,
            f16_max_bits: self.f16_max,
            f16_mean_bits: self.f16_sum / n,
            f64_non_finite: self.non_finite[0] as f64 / n,
            f32_non_finite: self.non_finite[1] as f64 / n,
            f16_non_finite: self.non_finite[2] as f64 / n,
            witness: self.witness,
            witness_f32: self.witness_f32,
        }
    }
}

/// xorshift64*: deterministic for a seed, no dependency.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        let bits = self.0.wrapping_mul(0x2545_F491_4F6C_DD1D);
        (bits >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// One value of an input: the first samples are the edges (the ends of the
/// range, 0 and ±1 inside it), then log-uniform magnitudes inside the range.
fn draw(rng: &mut Rng, input: &InputRange, sample: usize, component: usize) -> f64 {
    if let Some(fixed) = &input.fixed {
        return fixed.get(component).copied().unwrap_or(f64::NAN);
    }
    let (lo, hi) = (input.lo, input.hi);
    let mut edges = vec![lo, hi];
    for x in [0.0, 1.0, -1.0] {
        if lo <= x && x <= hi {
            edges.push(x);
        }
    }
    if sample < edges.len() {
        return edges[sample];
    }
    let u = rng.next();
    if rng.next() < 0.5 || lo == hi {
        return lo + (hi - lo) * u;
    }
    // Log-uniform over the magnitudes the range allows.
    let top = lo.abs().max(hi.abs()).max(f64::MIN_POSITIVE);
    let bottom = if lo <= 0.0 && hi >= 0.0 {
        (top * 1e-6).max(f64::MIN_POSITIVE)
    } else {
        lo.abs().min(hi.abs()).max(f64::MIN_POSITIVE)
    };
    let magnitude = (bottom.ln() + (top.ln() - bottom.ln()) * u).exp();
    let negative = if lo >= 0.0 {
        false
    } else if hi <= 0.0 {
        true
    } else {
        rng.next() < 0.5
    };
    let x = if negative { -magnitude } else { magnitude };
    x.clamp(lo, hi)
}

/// The shader's functions and globals, ready to run.
struct Program<'a> {
    resolution: &'a Resolution,
    renames: &'a Renames,
    types: &'a crate::sema::ids::NodeMap<Ty>,
    functions: HashMap<String, &'a ast::FunctionDefinition>,
    main: &'a ast::FunctionDefinition,
    /// Global initializers, in order.
    globals: Vec<(usize, &'a ast::Initializer)>,
    /// Interpolation qualifiers of globals, by symbol index.
    interpolation: HashMap<usize, &'static str>,
    /// The compatibility-profile fragment inputs the shader reads, with
    /// their types (the typer leaves those whose type changed with the version unknown).
    builtin_types: Vec<(String, Ty)>,
}

/// What one run produced.
struct Run {
    outputs: Vec<f64>,
    trip_limited: bool,
    discarded: bool,
    undefined: bool,
    /// The first operation that gave a NaN or infinity from finite operands.
    first_bad: Option<(NodeId, Span, String)>,
    /// Local error per operation (tracked runs only).
    local: crate::sema::ids::NodeMap<LocalStat>,
}

/// How a statement ended.
enum Flow {
    Next,
    Break,
    Continue,
    Return(Option<Vec<f64>>),
    Discard,
}

struct Machine<'p, 'a> {
    program: &'p Program<'a>,
    precision: Precision,
    vars: HashMap<usize, Vec<f64>>,
    builtins: HashMap<String, Vec<f64>>,
    trip_limited: bool,
    /// Loop trips so far in this run.
    trips: usize,
    depth: usize,
    /// Texture lookups return unorm values drawn from this seed, the call's
    /// place and the lookup's count: the same in every precision's run.
    texture_seed: u64,
    /// Texels are inputs: rounded to the format the run is compared in.
    texel_format: Precision,
    lookups: u64,
    /// Measure the local error of every operation (the reference run).
    track_local: bool,
    local: crate::sema::ids::NodeMap<LocalStat>,
    first_bad: Option<(NodeId, Span, String)>,
    /// The matrix shape of the built-in call being evaluated (`transpose`).
    result_shape: Option<(usize, usize)>,
    /// For the driver cross-check: one texel per sampler for the whole run,
    /// whatever the coordinates (the driver binds a 1 x 1 texture of it).
    texels: Option<&'p [(String, [f64; 4])]>,
    /// A built-in was called where the specification leaves its result
    /// undefined (a row's undefined case in `rules/numeric.toml`).
    undefined: bool,
}

impl<'a> Program<'a> {
    fn new(
        unit: &'a ast::TranslationUnit,
        resolution: &'a Resolution,
        renames: &'a Renames,
        types: &'a crate::sema::ids::NodeMap<Ty>,
        fragment: bool,
    ) -> Result<Program<'a>, Unsupported> {
        let mut functions = HashMap::new();
        let mut globals = Vec::new();
        let mut interpolation = HashMap::new();
        for external in &unit.0 {
            match &external.content {
                ast::ExternalDeclarationData::FunctionDefinition(definition) => {
                    let name = renames.original(&definition.prototype.name.0).to_owned();
                    if functions.insert(name.clone(), definition).is_some() {
                        return Err(Unsupported(format!("`{name}` is overloaded")));
                    }
                }
                ast::ExternalDeclarationData::Declaration(declaration) => {
                    if let ast::DeclarationData::InitDeclaratorList(list) = &declaration.content {
                        let qualifier = list.head.ty.qualifier.as_ref().and_then(|q| {
                            q.qualifiers.iter().find_map(|spec| match &spec.content {
                                ast::TypeQualifierSpecData::Interpolation(i) => {
                                    Some(match i.content {
                                        ast::InterpolationQualifierData::Smooth => "smooth",
                                        ast::InterpolationQualifierData::Flat => "flat",
                                        ast::InterpolationQualifierData::NoPerspective => {
                                            "noperspective"
                                        }
                                    })
                                }
                                _ => None,
                            })
                        });
                        if let Some(qualifier) = qualifier {
                            for name in list
                                .head
                                .name
                                .iter()
                                .chain(list.tail.iter().map(|t| &t.ident.ident))
                            {
                                if let Some(index) = resolution.symbol_declared(name) {
                                    interpolation.insert(index, qualifier);
                                }
                            }
                        }
                        let mut declared = Vec::new();
                        if let Some(name) = &list.head.name {
                            declared.push((name, list.head.initializer.as_ref()));
                        }
                        for rest in &list.tail {
                            declared.push((&rest.ident.ident, rest.initializer.as_ref()));
                        }
                        for (name, initializer) in declared {
                            if let (Some(index), Some(init)) =
                                (resolution.symbol_declared(name), initializer)
                            {
                                globals.push((index, init));
                            }
                        }
                    }
                }
                _ => {}
            }
        }
        let main = *functions
            .get("main")
            .ok_or_else(|| Unsupported("the shader has no `main`".into()))?;
        // The compatibility inputs the shader reads, typed by their variable
        // rows: `gl_TexCoord` is `vec4[gl_MaxTextureCoords]`, at the minimum.
        let mut builtin_types = Vec::new();
        for row in &numeric_tables().compatibility_inputs {
            if !fragment || !resolution.unresolved.iter().any(|u| u.name == row.name) {
                continue;
            }
            let spelling = crate::sema::builtins::builtins()
                .variable_rows(&row.name)
                .find(|v| v.storage == "in" && v.presence.stages.iter().any(|s| s == "fragment"))
                .map(|v| v.ty.clone())
                .unwrap_or_default();
            builtin_types.push((
                row.name.clone(),
                compatibility_type(&spelling, row.size_limit.as_deref()),
            ));
        }
        Ok(Program {
            resolution,
            renames,
            types,
            functions,
            main,
            globals,
            interpolation,
            builtin_types,
        })
    }

    /// The inputs and uniforms to sample, with their ranges.
    fn inputs(&self, given: &[GivenRange]) -> Result<Vec<InputRange>, Unsupported> {
        let mut inputs = Vec::new();
        for (index, symbol) in self.resolution.symbols.iter().enumerate() {
            if symbol.depth > 0 {
                continue;
            }
            let storage = self.resolution.storage.get(&index).copied();
            if !matches!(
                storage,
                Some(Storage::In | Storage::Uniform | Storage::Varying | Storage::Attribute)
            ) {
                continue;
            }
            if matches!(symbol.ty, Ty::Opaque(_)) {
                continue; // samplers: their lookups return sampled texels
            }
            // A struct or array is sampled leaf by leaf, each by its GLSL name.
            let mut leaves = Vec::new();
            if self
                .leaves(symbol.name.clone(), &symbol.ty, 0, &mut leaves)
                .is_none()
            {
                return Err(Unsupported(format!(
                    "the input `{}` of type `{}`",
                    symbol.name, symbol.ty
                )));
            }
            for (name, ty, offset) in leaves {
                // A leaf's own range wins over its variable's.
                let range = given
                    .iter()
                    .rev()
                    .find(|g| g.name == name)
                    .or_else(|| given.iter().rev().find(|g| g.name == symbol.name));
                inputs.push(InputRange {
                    components: numeric_width(&ty).unwrap_or(1),
                    lo: range.map_or(-1.0, |r| r.lo),
                    hi: range.map_or(1.0, |r| r.hi),
                    given: range.is_some(),
                    fixed: None,
                    integer: matches!(ty.base(), Some(Base::Int | Base::UInt | Base::Bool)),
                    ty: ty.to_string(),
                    storage: storage.map_or("", Storage::keyword).to_owned(),
                    interpolation: self.interpolation.get(&index).copied(),
                    root: symbol.name.clone(),
                    offset,
                    aggregate: !matches!(
                        symbol.ty,
                        Ty::Scalar(_) | Ty::Vector(..) | Ty::Matrix(..)
                    ),
                    name,
                });
            }
        }
        // Built-in inputs the shader reads, with the table's bounds.
        let mut builtins: Vec<&str> = self
            .resolution
            .unresolved
            .iter()
            .map(|u| u.name.as_str())
            .filter(|name| numeric_tables().input(name).next().is_some())
            .collect();
        builtins.sort_unstable();
        builtins.dedup();
        for name in builtins {
            let rows: Vec<_> = numeric_tables().input(name).collect();
            let width = rows
                .iter()
                .flat_map(|r| r.components.chars())
                .filter_map(|c| "xyzw".find(c))
                .max()
                .map_or(1, |i| i + 1);
            let lo = rows
                .iter()
                .filter_map(|r| r.min)
                .fold(f64::INFINITY, f64::min);
            let hi = rows
                .iter()
                .filter_map(|r| r.max)
                .fold(f64::NEG_INFINITY, f64::max);
            let lo = if lo.is_finite() { lo } else { 0.0 };
            // Unbounded coordinates: a 1024-pixel window.
            let hi = if hi.is_finite() && rows.iter().all(|r| r.max.is_some()) {
                hi
            } else {
                1024.0
            };
            inputs.push(InputRange {
                name: name.to_owned(),
                components: width,
                lo,
                hi,
                given: true,
                fixed: None,
                integer: crate::sema::builtins::builtins()
                    .variable_rows(name)
                    .next()
                    .is_some_and(|row| {
                        !row.ty.contains("vec") && row.ty != "float"
                            || row.ty.starts_with("ivec")
                            || row.ty.starts_with("uvec")
                    }),
                ty: crate::sema::builtins::builtins()
                    .variable_rows(name)
                    .next()
                    .map(|row| row.ty.clone())
                    .unwrap_or_default(),
                storage: "builtin".to_owned(),
                interpolation: None,
                root: name.to_owned(),
                offset: 0,
                aggregate: false,
            });
        }
        // The fixed-function fragment inputs of the compatibility profile.
        for (name, ty) in &self.builtin_types {
            let row = numeric_tables()
                .compatibility_inputs
                .iter()
                .find(|row| &row.name == name);
            let range = given.iter().rev().find(|g| &g.name == name);
            let mut leaves = Vec::new();
            self.leaves(name.clone(), ty, 0, &mut leaves)
                .ok_or_else(|| Unsupported(format!("the built-in `{name}` of type `{ty}`")))?;
            for (leaf, leaf_ty, offset) in leaves {
                let (lo, hi, given) = match (range, row.and_then(|r| r.min.zip(r.max))) {
                    (Some(range), _) => (range.lo, range.hi, true),
                    (None, Some((lo, hi))) => (lo, hi, true),
                    (None, None) => (-1.0, 1.0, false),
                };
                inputs.push(InputRange {
                    name: leaf,
                    components: numeric_width(&leaf_ty).unwrap_or(1),
                    lo,
                    hi,
                    given,
                    fixed: None,
                    integer: false,
                    ty: leaf_ty.to_string(),
                    storage: "builtin".to_owned(),
                    interpolation: None,
                    root: name.clone(),
                    offset,
                    aggregate: matches!(ty, Ty::Array(..)),
                });
            }
        }
        Ok(inputs)
    }

    /// The outputs to read after `main`: `out` globals and written built-in outputs.
    fn outputs(&self) -> Result<Vec<(String, usize, Option<usize>)>, Unsupported> {
        let mut outputs = Vec::new();
        for (index, symbol) in self.resolution.symbols.iter().enumerate() {
            if symbol.depth == 0
                && self.resolution.storage.get(&index).copied() == Some(Storage::Out)
            {
                let width = numeric_width(&symbol.ty).ok_or_else(|| {
                    Unsupported(format!(
                        "the output `{}` of type `{}`",
                        symbol.name, symbol.ty
                    ))
                })?;
                outputs.push((symbol.name.clone(), width, Some(index)));
            }
        }
        for name in ["gl_FragColor", "gl_Position", "gl_FragDepth"] {
            if self.resolution.unresolved.iter().any(|u| u.name == name) {
                let width = if name == "gl_FragDepth" { 1 } else { 4 };
                outputs.push((name.to_owned(), width, None));
            }
        }
        Ok(outputs)
    }

    // The run's inputs and options are independent; a struct of them would
    // only be built here and taken apart again.
    #[allow(clippy::too_many_arguments)]
    fn run(
        &self,
        precision: Precision,
        inputs: &[InputRange],
        values: &[Vec<f64>],
        outputs: &[(String, usize, Option<usize>)],
        (texture_seed, texel_format): (u64, Precision),
        track_local: bool,
        texels: Option<&[(String, [f64; 4])]>,
    ) -> Result<Run, Unsupported> {
        let mut machine = Machine {
            program: self,
            precision,
            vars: HashMap::new(),
            builtins: HashMap::new(),
            trip_limited: false,
            trips: 0,
            depth: 0,
            texture_seed,
            texel_format,
            lookups: 0,
            track_local,
            local: Default::default(),
            first_bad: None,
            result_shape: None,
            texels,
            undefined: false,
        };
        for (input, value) in inputs.iter().zip(values) {
            let value: Vec<f64> = value.iter().map(|x| precision.round(*x)).collect();
            match self
                .resolution
                .symbols
                .iter()
                .position(|s| s.depth == 0 && s.name == input.root)
            {
                Some(index) if input.aggregate => {
                    let size = self
                        .size_of(&self.resolution.symbols[index].ty)
                        .unwrap_or(0);
                    let whole = machine
                        .vars
                        .entry(index)
                        .or_insert_with(|| vec![f64::NAN; size]);
                    for (k, x) in value.into_iter().enumerate() {
                        if let Some(slot) = whole.get_mut(input.offset + k) {
                            *slot = x;
                        }
                    }
                }
                Some(index) => {
                    machine.vars.insert(index, value);
                }
                None if input.aggregate => {
                    let whole = machine.builtins.entry(input.root.clone()).or_default();
                    if whole.len() < input.offset + value.len() {
                        whole.resize(input.offset + value.len(), f64::NAN);
                    }
                    whole[input.offset..input.offset + value.len()].copy_from_slice(&value);
                }
                None => {
                    let mut full = value.clone();
                    if input.name == "gl_FragCoord" {
                        // z in [0, 1], w = 1 / w_clip: a plain 1 for a flat quad.
                        full.resize(4, 1.0);
                    }
                    machine.builtins.insert(input.name.clone(), full);
                }
            }
        }
        for (index, initializer) in &self.globals {
            let value = machine.initializer(initializer)?;
            machine.vars.insert(*index, value);
        }
        let mut discarded = false;
        match machine.block(&self.main.statement.statement_list)? {
            Flow::Discard => discarded = true,
            Flow::Next | Flow::Return(_) => {}
            Flow::Break | Flow::Continue => {}
        }
        if discarded {
            return Ok(Run {
                outputs: Vec::new(),
                trip_limited: machine.trip_limited,
                discarded,
                undefined: machine.undefined,
                first_bad: machine.first_bad,
                local: machine.local,
            });
        }
        let mut out = Vec::new();
        for (name, width, index) in outputs {
            let value = match index {
                Some(index) => machine.vars.get(index).cloned(),
                None => machine.builtins.get(name).cloned(),
            }
            .unwrap_or_else(|| vec![f64::NAN; *width]);
            for i in 0..*width {
                out.push(value.get(i).copied().unwrap_or(f64::NAN));
            }
        }
        Ok(Run {
            outputs: out,
            trip_limited: machine.trip_limited,
            discarded,
            undefined: machine.undefined,
            first_bad: machine.first_bad,
            local: machine.local,
        })
    }
}

/// A built-in variable row's type (`vec4[]`), an array sized by the
/// row's limit (`gl_MaxTextureCoords`) at its minimum value.
fn compatibility_type(spelling: &str, size_limit: Option<&str>) -> Ty {
    let element = crate::sema::types::from_table(spelling.split('[').next().unwrap_or(""));
    match spelling.split_once('[') {
        None => element,
        Some((_, size)) => {
            let size = size.trim_end_matches(']');
            let size = if size.is_empty() {
                size_limit.unwrap_or("")
            } else {
                size
            };
            let n = size
                .parse::<i64>()
                .ok()
                .or_else(|| crate::sema::consteval::ImplementationLimits { factor: 1 }.limit(size));
            match n.and_then(|n| u32::try_from(n).ok()) {
                Some(n) => Ty::Array(Box::new(element), Some(n)),
                None => Ty::Unknown,
            }
        }
    }
}

/// Components of a value: matrices are stored column by column.
fn numeric_width(ty: &Ty) -> Option<usize> {
    match ty {
        Ty::Scalar(_) => Some(1),
        Ty::Vector(_, n) => Some(usize::from(*n)),
        Ty::Matrix(columns, rows) => Some(usize::from(*columns) * usize::from(*rows)),
        _ => None,
    }
}

/// A matrix's columns and rows.
fn matrix_shape(ty: &Ty) -> Option<(usize, usize)> {
    match ty {
        Ty::Matrix(columns, rows) => Some((usize::from(*columns), usize::from(*rows))),
        _ => None,
    }
}

/// Components of one value at most: an array or struct past this is refused
/// (bad input never takes unbounded memory).
const VALUE_LIMIT: usize = 1 << 16;

impl Program<'_> {
    /// Components of a value of `ty`, flattened: arrays element after
    /// element, structs member after member, matrices column by column.
    /// `None` for a type without a size (an unsized array, a sampler).
    fn size_of(&self, ty: &Ty) -> Option<usize> {
        self.size_within(ty, 0).filter(|&n| n <= VALUE_LIMIT)
    }

    fn size_within(&self, ty: &Ty, depth: usize) -> Option<usize> {
        if depth > 16 {
            return None;
        }
        match ty {
            Ty::Array(element, Some(n)) => self
                .size_within(element, depth + 1)?
                .checked_mul(*n as usize)
                .filter(|&n| n <= VALUE_LIMIT),
            Ty::Named(name) => {
                let members = self.resolution.members.get(name)?;
                let mut total = 0usize;
                for (_, member) in members {
                    total = total.checked_add(self.size_within(member, depth + 1)?)?;
                }
                (total <= VALUE_LIMIT).then_some(total)
            }
            other => numeric_width(other),
        }
    }

    /// A struct member's offset in the flattened struct, and its type.
    fn member(&self, ty: &Ty, field: &str) -> Option<(usize, Ty)> {
        let Ty::Named(name) = ty else { return None };
        let mut offset = 0;
        for (member, member_ty) in self.resolution.members.get(name)? {
            if member == field {
                return Some((offset, member_ty.clone()));
            }
            offset += self.size_of(member_ty)?;
        }
        None
    }

    /// The scalars, vectors and matrices inside a value of `ty`, each with
    /// the name GLSL gives it (`light.position`, `weights[2]`) and its offset.
    fn leaves(
        &self,
        name: String,
        ty: &Ty,
        offset: usize,
        out: &mut Vec<(String, Ty, usize)>,
    ) -> Option<()> {
        match ty {
            Ty::Array(element, Some(n)) => {
                let size = self.size_of(element)?;
                for i in 0..*n as usize {
                    self.leaves(format!("{name}[{i}]"), element, offset + i * size, out)?;
                }
            }
            Ty::Named(struct_name) => {
                let mut at = offset;
                for (member, member_ty) in self.resolution.members.get(struct_name)? {
                    self.leaves(format!("{name}.{member}"), member_ty, at, out)?;
                    at += self.size_of(member_ty)?;
                }
            }
            other => {
                numeric_width(other)?;
                out.push((name, other.clone(), offset));
            }
        }
        Some(())
    }
}

impl Machine<'_, '_> {
    fn r(&self, x: f64) -> f64 {
        self.precision.round(x)
    }

    fn ty(&self, expr: &ast::Expr) -> Ty {
        let ty = self
            .program
            .types
            .get(&crate::sema::ids::NodeId::of(expr))
            .cloned()
            .unwrap_or(Ty::Unknown);
        if let (Ty::Unknown, ast::ExprData::Variable(name)) = (&ty, &expr.content) {
            if self.program.resolution.symbol_used(name).is_none() {
                let original = self.program.renames.original(&name.0);
                if let Some((_, ty)) = self
                    .program
                    .builtin_types
                    .iter()
                    .find(|(n, _)| n == original)
                {
                    return ty.clone();
                }
            }
        }
        ty
    }

    fn block(&mut self, statements: &[ast::Statement]) -> Result<Flow, Unsupported> {
        for statement in statements {
            match self.statement(statement)? {
                Flow::Next => {}
                other => return Ok(other),
            }
        }
        Ok(Flow::Next)
    }

    fn statement(&mut self, statement: &ast::Statement) -> Result<Flow, Unsupported> {
        match &statement.content {
            ast::StatementData::Compound(compound) => self.block(&compound.statement_list),
            ast::StatementData::Expression(expression) => {
                if let Some(expr) = &expression.0 {
                    self.expr(expr)?;
                }
                Ok(Flow::Next)
            }
            ast::StatementData::Declaration(declaration) => {
                self.declaration(declaration)?;
                Ok(Flow::Next)
            }
            ast::StatementData::Selection(selection) => {
                let condition = self.truth(&selection.cond)?;
                match &selection.rest.content {
                    ast::SelectionRestStatementData::Statement(then) => {
                        if condition {
                            self.statement(then)
                        } else {
                            Ok(Flow::Next)
                        }
                    }
                    ast::SelectionRestStatementData::Else(then, otherwise) => {
                        if condition {
                            self.statement(then)
                        } else {
                            self.statement(otherwise)
                        }
                    }
                }
            }
            ast::StatementData::Iteration(iteration) => self.iteration(iteration),
            ast::StatementData::Jump(jump) => Ok(match &jump.content {
                ast::JumpStatementData::Break => Flow::Break,
                ast::JumpStatementData::Continue => Flow::Continue,
                ast::JumpStatementData::Discard => Flow::Discard,
                ast::JumpStatementData::Return(value) => match value {
                    Some(value) => Flow::Return(Some(self.expr(value)?)),
                    None => Flow::Return(None),
                },
            }),
            ast::StatementData::Switch(_) | ast::StatementData::CaseLabel(_) => {
                Err(Unsupported("`switch`".into()))
            }
        }
    }

    fn iteration(&mut self, iteration: &ast::IterationStatement) -> Result<Flow, Unsupported> {
        if let ast::IterationStatementData::For(init, _, _) = &iteration.content {
            match &init.content {
                ast::ForInitStatementData::Expression(Some(expr)) => {
                    self.expr(expr)?;
                }
                ast::ForInitStatementData::Expression(None) => {}
                ast::ForInitStatementData::Declaration(declaration) => {
                    self.declaration(declaration)?;
                }
            }
        }
        let condition = |this: &mut Self| -> Result<bool, Unsupported> {
            let c = match &iteration.content {
                ast::IterationStatementData::While(c, _) => Some(c),
                ast::IterationStatementData::For(_, rest, _) => rest.condition.as_ref(),
                ast::IterationStatementData::DoWhile(..) => None,
            };
            match c.map(|c| &c.content) {
                None => Ok(true),
                Some(ast::ConditionData::Expr(expr)) => this.truth(expr),
                Some(ast::ConditionData::Assignment(..)) => {
                    Err(Unsupported("a declaration in a loop condition".into()))
                }
            }
        };
        let body = match &iteration.content {
            ast::IterationStatementData::While(_, body)
            | ast::IterationStatementData::For(_, _, body)
            | ast::IterationStatementData::DoWhile(body, _) => body,
        };
        let do_while = matches!(iteration.content, ast::IterationStatementData::DoWhile(..));
        for trip in 0.. {
            if trip >= TRIP_LIMIT || self.trips >= TRIP_BUDGET {
                self.trip_limited = true;
                break;
            }
            self.trips += 1;
            if !do_while && !condition(self)? {
                break;
            }
            match self.statement(body)? {
                Flow::Break => break,
                Flow::Next | Flow::Continue => {}
                other => return Ok(other),
            }
            match &iteration.content {
                ast::IterationStatementData::For(_, rest, _) => {
                    if let Some(post) = &rest.post_expr {
                        self.expr(post)?;
                    }
                }
                ast::IterationStatementData::DoWhile(_, c) => {
                    if !self.truth(c)? {
                        break;
                    }
                }
                ast::IterationStatementData::While(..) => {}
            }
        }
        Ok(Flow::Next)
    }

    fn declaration(&mut self, declaration: &ast::Declaration) -> Result<(), Unsupported> {
        let ast::DeclarationData::InitDeclaratorList(list) = &declaration.content else {
            return Ok(());
        };
        let mut declared = Vec::new();
        if let Some(name) = &list.head.name {
            declared.push((name, list.head.initializer.as_ref()));
        }
        for rest in &list.tail {
            declared.push((&rest.ident.ident, rest.initializer.as_ref()));
        }
        for (name, initializer) in declared {
            let Some(index) = self.program.resolution.symbol_declared(name) else {
                continue;
            };
            let ty = &self.program.resolution.symbols[index].ty;
            let width = self.program.size_of(ty);
            let value = match initializer {
                Some(initializer) => self.initializer(initializer)?,
                None => vec![
                    0.0;
                    width.ok_or_else(|| Unsupported(format!(
                        "the local `{}` of type `{ty}`",
                        name.0
                    )))?
                ],
            };
            // An array declared without a size takes its initializer's.
            let fits = match (width, ty) {
                (Some(width), _) => value.len() == width,
                (None, Ty::Array(element, None)) => self
                    .program
                    .size_of(element)
                    .is_some_and(|e| e > 0 && value.len() % e == 0),
                _ => false,
            };
            if !fits {
                return Err(Unsupported(format!(
                    "the local `{}` of type `{ty}`",
                    name.0
                )));
            }
            self.vars.insert(index, value);
        }
        Ok(())
    }

    /// `= e` or `= { a, b }` (GLSL 4.60 §4.1.11), flattened.
    fn initializer(&mut self, initializer: &ast::Initializer) -> Result<Vec<f64>, Unsupported> {
        match &initializer.content {
            ast::InitializerData::Simple(expr) => self.expr(expr),
            ast::InitializerData::List(items) => {
                let mut flat = Vec::new();
                for item in items {
                    flat.extend(self.initializer(item)?);
                }
                Ok(flat)
            }
        }
    }

    fn truth(&mut self, expr: &ast::Expr) -> Result<bool, Unsupported> {
        let value = self.expr(expr)?;
        Ok(value.first().copied().unwrap_or(0.0) != 0.0)
    }

    fn read(&mut self, name: &ast::Identifier) -> Result<Vec<f64>, Unsupported> {
        match self.program.resolution.symbol_used(name) {
            Some(index) => self.vars.get(&index).cloned().ok_or_else(|| {
                match &self.program.resolution.symbols[index].ty {
                    Ty::Opaque(ty) => Unsupported(format!("`{}` (a `{ty}`)", name.0)),
                    ty if numeric_width(ty).is_none() => {
                        Unsupported(format!("`{}` of type `{ty}`", name.0))
                    }
                    _ => Unsupported(format!("`{}` is read before it has a value", name.0)),
                }
            }),
            None => {
                let original = self.program.renames.original(&name.0);
                self.builtins
                    .get(original)
                    .cloned()
                    .ok_or_else(|| Unsupported(format!("the built-in `{original}`")))
            }
        }
    }

    fn store(&mut self, name: &ast::Identifier, value: Vec<f64>) {
        match self.program.resolution.symbol_used(name) {
            Some(index) => {
                self.vars.insert(index, value);
            }
            None => {
                let original = self.program.renames.original(&name.0).to_owned();
                self.builtins.insert(original, value);
            }
        }
    }

    fn write(&mut self, target: &ast::Expr, value: Vec<f64>) -> Result<(), Unsupported> {
        let (name, positions) = self.place(target)?;
        let Some(positions) = positions else {
            self.store(name, value);
            return Ok(());
        };
        let size = match self.program.resolution.symbol_used(name) {
            Some(index) => self
                .program
                .size_of(&self.program.resolution.symbols[index].ty),
            None => None,
        };
        let mut old = match self.read(name) {
            Ok(old) => old,
            Err(_) => vec![f64::NAN; size.unwrap_or(4)],
        };
        for (k, &p) in positions.iter().enumerate() {
            if p >= old.len() {
                if p >= VALUE_LIMIT {
                    continue;
                }
                old.resize(p + 1, f64::NAN);
            }
            old[p] = value.get(k).or(value.first()).copied().unwrap_or(f64::NAN);
        }
        self.store(name, old);
        Ok(())
    }

    /// What an assignment writes: the variable, and the positions in its
    /// flattened value (`None`: all of it). An index past the end writes
    /// nothing (GLSL 4.60 §5.9 leaves it undefined).
    fn place<'e>(
        &mut self,
        target: &'e ast::Expr,
    ) -> Result<(&'e ast::Identifier, Option<Vec<usize>>), Unsupported> {
        let pick = |base: &Option<Vec<usize>>, i: usize| -> Option<usize> {
            match base {
                Some(positions) => positions.get(i).copied(),
                None => Some(i),
            }
        };
        match &target.content {
            ast::ExprData::Variable(name) => Ok((name, None)),
            ast::ExprData::Dot(base, field) => {
                let base_ty = self.ty(base);
                let (name, outer) = self.place(base)?;
                if let Some((offset, member_ty)) = self.program.member(&base_ty, &field.0) {
                    let size = self
                        .program
                        .size_of(&member_ty)
                        .ok_or_else(|| Unsupported(format!("the member `{}`", field.0)))?;
                    let positions = (offset..offset + size)
                        .filter_map(|i| pick(&outer, i))
                        .collect();
                    return Ok((name, Some(positions)));
                }
                let indices = swizzle(&field.0)
                    .ok_or_else(|| Unsupported(format!("the member `{}`", field.0)))?;
                let positions = indices
                    .into_iter()
                    .filter_map(|i| pick(&outer, i))
                    .collect();
                Ok((name, Some(positions)))
            }
            ast::ExprData::Bracket(base, index) => {
                let base_ty = self.ty(base);
                let i = self.expr(index)?.first().copied().unwrap_or(0.0);
                let (name, outer) = self.place(base)?;
                let (start, size) = match &base_ty {
                    Ty::Array(element, _) => {
                        let size = self
                            .program
                            .size_of(element)
                            .ok_or_else(|| Unsupported("an array of this type".into()))?;
                        let length = match &base_ty {
                            Ty::Array(_, Some(n)) => Some(*n as f64),
                            _ => None,
                        };
                        if i < 0.0 || length.is_some_and(|n| i >= n) {
                            return Ok((name, Some(Vec::new())));
                        }
                        (i as usize * size, size)
                    }
                    Ty::Matrix(columns, rows) => {
                        if i < 0.0 || i >= f64::from(*columns) {
                            return Ok((name, Some(Vec::new())));
                        }
                        (i as usize * usize::from(*rows), usize::from(*rows))
                    }
                    _ => {
                        if !(0.0..4.0).contains(&i) {
                            return Ok((name, Some(Vec::new())));
                        }
                        (i as usize, 1)
                    }
                };
                let positions = (start..start + size)
                    .filter_map(|k| pick(&outer, k))
                    .collect();
                Ok((name, Some(positions)))
            }
            _ => Err(Unsupported("an assignment to this expression".into())),
        }
    }

    fn expr(&mut self, expr: &ast::Expr) -> Result<Vec<f64>, Unsupported> {
        let integer = matches!(self.ty(expr).base(), Some(Base::Int | Base::UInt));
        match &expr.content {
            ast::ExprData::Variable(name) => self.read(name),
            ast::ExprData::IntConst(n) => Ok(vec![f64::from(*n)]),
            ast::ExprData::UIntConst(n) => Ok(vec![f64::from(*n)]),
            ast::ExprData::BoolConst(b) => Ok(vec![f64::from(u8::from(*b))]),
            ast::ExprData::FloatConst(x) => Ok(vec![self.r(f64::from(*x))]),
            ast::ExprData::DoubleConst(x) => Ok(vec![*x]),
            ast::ExprData::Unary(op, operand) => {
                let value = self.expr(operand)?;
                match op.content {
                    ast::UnaryOpData::Minus => Ok(value.iter().map(|x| -x).collect()),
                    ast::UnaryOpData::Add => Ok(value),
                    ast::UnaryOpData::Not => Ok(value
                        .iter()
                        .map(|x| f64::from(u8::from(*x == 0.0)))
                        .collect()),
                    ast::UnaryOpData::Inc | ast::UnaryOpData::Dec => {
                        let step = if matches!(op.content, ast::UnaryOpData::Inc) {
                            1.0
                        } else {
                            -1.0
                        };
                        let new: Vec<f64> = value.iter().map(|x| self.r(x + step)).collect();
                        self.write(operand, new.clone())?;
                        Ok(new)
                    }
                    ast::UnaryOpData::Complement => Err(Unsupported("`~`".into())),
                }
            }
            ast::ExprData::PostInc(operand) | ast::ExprData::PostDec(operand) => {
                let value = self.expr(operand)?;
                let step = if matches!(expr.content, ast::ExprData::PostInc(_)) {
                    1.0
                } else {
                    -1.0
                };
                let new: Vec<f64> = value.iter().map(|x| self.r(x + step)).collect();
                self.write(operand, new)?;
                Ok(value)
            }
            ast::ExprData::Binary(op, left, right) => {
                use ast::BinaryOpData as B;
                match op.content {
                    B::And => {
                        let l = self.truth(left)?;
                        Ok(vec![f64::from(u8::from(l && self.truth(right)?))])
                    }
                    B::Or => {
                        let l = self.truth(left)?;
                        Ok(vec![f64::from(u8::from(l || self.truth(right)?))])
                    }
                    B::Equal | B::NonEqual => {
                        // Any two values of one type, component by component (§5.9).
                        let a = self.expr(left)?;
                        let b = self.expr(right)?;
                        self.binary(&op.content, &a, &b, integer)
                    }
                    _ => {
                        let (lt, rt) = (self.ty(left), self.ty(right));
                        if !algebraic(&lt) || !algebraic(&rt) {
                            return Err(Unsupported("an operator on arrays or structs".into()));
                        }
                        let a = self.expr(left)?;
                        let b = self.expr(right)?;
                        if matches!(op.content, ast::BinaryOpData::Mult) {
                            if let Some(product) = self.linear_product(&lt, &a, &rt, &b) {
                                return Ok(product);
                            }
                        }
                        let result = self.binary(&op.content, &a, &b, integer)?;
                        if !integer {
                            self.observe(expr, binary_symbol(&op.content), &[&a, &b], &result);
                        }
                        Ok(result)
                    }
                }
            }
            ast::ExprData::Ternary(condition, then, otherwise) => {
                if self.truth(condition)? {
                    self.expr(then)
                } else {
                    self.expr(otherwise)
                }
            }
            ast::ExprData::Assignment(target, op, value) => {
                let right = self.expr(value)?;
                let new = match op.content {
                    ast::AssignmentOpData::Equal => right,
                    ref other => {
                        let left = self.expr(target)?;
                        let binary = match other {
                            ast::AssignmentOpData::Add => ast::BinaryOpData::Add,
                            ast::AssignmentOpData::Sub => ast::BinaryOpData::Sub,
                            ast::AssignmentOpData::Mult => ast::BinaryOpData::Mult,
                            ast::AssignmentOpData::Div => ast::BinaryOpData::Div,
                            _ => return Err(Unsupported("this compound assignment".into())),
                        };
                        let (lt, rt) = (self.ty(target), self.ty(value));
                        if !algebraic(&lt) || !algebraic(&rt) {
                            return Err(Unsupported("an operator on arrays or structs".into()));
                        }
                        let integer =
                            matches!(self.ty(target).base(), Some(Base::Int | Base::UInt));
                        let product = if matches!(binary, ast::BinaryOpData::Mult) {
                            self.linear_product(&lt, &left, &rt, &right)
                        } else {
                            None
                        };
                        let result = match product {
                            Some(product) => product,
                            None => self.binary(&binary, &left, &right, integer)?,
                        };
                        if !integer {
                            self.observe(expr, binary_symbol(&binary), &[&left, &right], &result);
                        }
                        result
                    }
                };
                self.write(target, new.clone())?;
                Ok(new)
            }
            ast::ExprData::Bracket(base, index) => {
                let b = self.expr(base)?;
                let base_ty = self.ty(base);
                if let Some((_, rows)) = matrix_shape(&base_ty) {
                    let i = self.expr(index)?.first().copied().unwrap_or(0.0) as usize;
                    return Ok((0..rows)
                        .map(|k| b.get(i * rows + k).copied().unwrap_or(f64::NAN))
                        .collect());
                }
                if let Ty::Array(element, length) = &base_ty {
                    let size = self
                        .program
                        .size_of(element)
                        .ok_or_else(|| Unsupported(format!("an array of `{element}`")))?;
                    let i = self.expr(index)?.first().copied().unwrap_or(0.0);
                    let length = length.map_or(b.len() / size.max(1), |n| n as usize);
                    // Past the end: undefined (GLSL 4.60 §5.9), NaN here.
                    if i < 0.0 || i as usize >= length {
                        return Ok(vec![f64::NAN; size]);
                    }
                    let start = i as usize * size;
                    return Ok((start..start + size)
                        .map(|k| b.get(k).copied().unwrap_or(f64::NAN))
                        .collect());
                }
                if !matches!(base_ty, Ty::Vector(..)) {
                    return Err(Unsupported(format!("indexing a value of type `{base_ty}`")));
                }
                let i = self.expr(index)?.first().copied().unwrap_or(0.0);
                Ok(vec![b.get(i as usize).copied().unwrap_or(f64::NAN)])
            }
            ast::ExprData::Dot(base, field) => {
                let b = self.expr(base)?;
                let base_ty = self.ty(base);
                if let Some((offset, member_ty)) = self.program.member(&base_ty, &field.0) {
                    let size = self
                        .program
                        .size_of(&member_ty)
                        .ok_or_else(|| Unsupported(format!("the member `{}`", field.0)))?;
                    return Ok((offset..offset + size)
                        .map(|k| b.get(k).copied().unwrap_or(f64::NAN))
                        .collect());
                }
                let indices = swizzle(&field.0)
                    .filter(|_| plain(&self.ty(base)) || base_is_builtin(base))
                    .ok_or_else(|| Unsupported(format!("the member `{}`", field.0)))?;
                indices
                    .iter()
                    .map(|&i| {
                        b.get(i)
                            .copied()
                            .ok_or_else(|| Unsupported(format!("the swizzle `{}`", field.0)))
                    })
                    .collect()
            }
            ast::ExprData::Comma(first, second) => {
                self.expr(first)?;
                self.expr(second)
            }
            ast::ExprData::FunCall(function, arguments) => self.call(expr, function, arguments),
        }
    }

    fn binary(
        &mut self,
        op: &ast::BinaryOpData,
        a: &[f64],
        b: &[f64],
        integer: bool,
    ) -> Result<Vec<f64>, Unsupported> {
        use ast::BinaryOpData as B;
        let width = a.len().max(b.len());
        let at = |v: &[f64], i: usize| {
            if v.len() == 1 {
                v[0]
            } else {
                v.get(i).copied().unwrap_or(f64::NAN)
            }
        };
        let compare = |f: fn(f64, f64) -> bool| -> Vec<f64> {
            vec![f64::from(u8::from(f(at(a, 0), at(b, 0))))]
        };
        let result = match op {
            B::Equal => vec![f64::from(u8::from(
                (0..width).all(|i| at(a, i) == at(b, i)),
            ))],
            B::NonEqual => vec![f64::from(u8::from(
                (0..width).any(|i| at(a, i) != at(b, i)),
            ))],
            B::Lt => compare(|x, y| x < y),
            B::Gt => compare(|x, y| x > y),
            B::Lte => compare(|x, y| x <= y),
            B::Gte => compare(|x, y| x >= y),
            B::Xor => compare(|x, y| (x != 0.0) != (y != 0.0)),
            B::Add | B::Sub | B::Mult | B::Div | B::Mod => (0..width)
                .map(|i| {
                    let (x, y) = (at(a, i), at(b, i));
                    let v = match op {
                        B::Add => x + y,
                        B::Sub => x - y,
                        B::Mult => x * y,
                        B::Div if integer => {
                            if y == 0.0 {
                                0.0
                            } else {
                                (x / y).trunc()
                            }
                        }
                        B::Div => x / y,
                        _ => {
                            if y == 0.0 {
                                0.0
                            } else {
                                x % y
                            }
                        }
                    };
                    if integer {
                        v
                    } else {
                        self.r(v)
                    }
                })
                .collect(),
            _ => return Err(Unsupported("bitwise operators".into())),
        };
        Ok(result)
    }

    fn call(
        &mut self,
        expr: &ast::Expr,
        function: &ast::FunIdentifier,
        arguments: &[ast::Expr],
    ) -> Result<Vec<f64>, Unsupported> {
        let name = match &function.content {
            ast::FunIdentifierData::TypeSpecifier(_) => {
                let ty = self.ty(expr);
                if matches!(ty, Ty::Array(..) | Ty::Named(_)) {
                    // An array or struct constructor: its arguments in order (§5.4.3, §5.4.4).
                    let size = self
                        .program
                        .size_of(&ty)
                        .ok_or_else(|| Unsupported(format!("the constructor of `{ty}`")))?;
                    let mut flat = Vec::new();
                    for argument in arguments {
                        flat.extend(self.expr(argument)?);
                    }
                    if flat.len() != size {
                        return Err(Unsupported(format!("the constructor of `{ty}`")));
                    }
                    return Ok(flat);
                }
                let width = numeric_width(&ty)
                    .ok_or_else(|| Unsupported(format!("the constructor of `{ty}`")))?;
                if let Some((columns, rows)) = matrix_shape(&ty) {
                    return self.matrix_constructor(columns, rows, arguments);
                }
                let mut flat = Vec::new();
                for argument in arguments {
                    if !plain(&self.ty(argument)) {
                        return Err(Unsupported("a constructor from a matrix or struct".into()));
                    }
                    flat.extend(self.expr(argument)?);
                }
                let convert = |x: f64| match ty.base() {
                    Some(Base::Int | Base::UInt) => x.trunc(),
                    Some(Base::Bool) => f64::from(u8::from(x != 0.0)),
                    _ => self.r(x),
                };
                return Ok(match flat.len() {
                    1 => vec![convert(flat[0]); width],
                    n if n >= width => flat.into_iter().take(width).map(convert).collect(),
                    _ => return Err(Unsupported(format!("the constructor of `{ty}`"))),
                });
            }
            ast::FunIdentifierData::Expr(callee) => match &callee.content {
                ast::ExprData::Variable(name) => self.program.renames.original(&name.0).to_owned(),
                ast::ExprData::Dot(object, method)
                    if self.program.renames.original(&method.0) == "length" =>
                {
                    return self.length_method(object);
                }
                _ => return Err(Unsupported("a method call".into())),
            },
        };
        if let Some(definition) = self.program.functions.get(&name).copied() {
            return self.user_call(definition, arguments);
        }
        if numeric_tables().is_lookup(&name) {
            return self.lookup(expr, &name, arguments);
        }
        let values: Vec<Vec<f64>> = arguments
            .iter()
            .map(|a| self.expr(a))
            .collect::<Result<_, _>>()?;
        self.result_shape = matrix_shape(&self.ty(expr)).or_else(|| match arguments {
            // The typer may leave `transpose`'s result unknown: its argument's shape, swapped.
            [argument] if name == "transpose" => {
                matrix_shape(&self.ty(argument)).map(|(columns, rows)| (rows, columns))
            }
            _ => None,
        });
        let result = self
            .builtin(&name, &values)
            .ok_or_else(|| Unsupported(format!("the built-in `{name}`")))?;
        if !self.undefined && undefined_case(&name, &values) {
            self.undefined = true;
        }
        let floats = !matches!(
            self.ty(expr).base(),
            Some(Base::Int | Base::UInt | Base::Bool)
        );
        if floats {
            let operands: Vec<&Vec<f64>> = values.iter().collect();
            let operands: Vec<&[f64]> = operands.iter().map(|v| v.as_slice()).collect();
            if self.track_local && self.precision == Precision::F64 {
                self.local_of_builtin(expr, &name, &values, &result);
            }
            self.note_non_finite(expr, &name, &operands, &result);
        }
        Ok(result)
    }

    /// `a.length()`: an array's elements, a vector's components, a matrix's
    /// columns (GLSL 4.60 §5.9); a runtime-sized array's from its value.
    fn length_method(&mut self, object: &ast::Expr) -> Result<Vec<f64>, Unsupported> {
        let n = match self.ty(object) {
            Ty::Array(_, Some(n)) => n as usize,
            Ty::Array(element, None) => {
                let size = self.program.size_of(&element).unwrap_or(0).max(1);
                self.expr(object)?.len() / size
            }
            Ty::Vector(_, n) => usize::from(n),
            Ty::Matrix(columns, _) => usize::from(columns),
            other => return Err(Unsupported(format!("`length()` of a `{other}`"))),
        };
        Ok(vec![n as f64])
    }

    /// `matN(...)`: a scalar on the diagonal, a matrix resized (identity
    /// outside it), or scalars and vectors column by column.
    fn matrix_constructor(
        &mut self,
        columns: usize,
        rows: usize,
        arguments: &[ast::Expr],
    ) -> Result<Vec<f64>, Unsupported> {
        let shape = |c: usize, r: usize| c * rows + r;
        if let [only] = arguments {
            let ty = self.ty(only);
            let value = self.expr(only)?;
            if let Some((from_columns, from_rows)) = matrix_shape(&ty) {
                let mut out = vec![0.0; columns * rows];
                for c in 0..columns {
                    for r in 0..rows {
                        out[shape(c, r)] = if c < from_columns && r < from_rows {
                            value.get(c * from_rows + r).copied().unwrap_or(f64::NAN)
                        } else if c == r {
                            1.0
                        } else {
                            0.0
                        };
                    }
                }
                return Ok(out);
            }
            if value.len() == 1 {
                let mut out = vec![0.0; columns * rows];
                for i in 0..columns.min(rows) {
                    out[shape(i, i)] = self.r(value[0]);
                }
                return Ok(out);
            }
        }
        let mut flat = Vec::new();
        for argument in arguments {
            if !plain(&self.ty(argument)) {
                return Err(Unsupported(
                    "a matrix constructor from a matrix among others".into(),
                ));
            }
            flat.extend(self.expr(argument)?);
        }
        if flat.len() < columns * rows {
            return Err(Unsupported(format!(
                "the constructor of `mat{columns}x{rows}`"
            )));
        }
        Ok(flat
            .into_iter()
            .take(columns * rows)
            .map(|x| self.r(x))
            .collect())
    }

    /// `m * v`, `v * m` and `m * n` (linear algebra, each dot product
    /// rounded like `dot`); `None` for a component-wise product.
    fn linear_product(&self, lt: &Ty, a: &[f64], rt: &Ty, b: &[f64]) -> Option<Vec<f64>> {
        // A built-in's matrix result the typer leaves unknown (`transpose`):
        // square, from its size beside a vector or matrix of the right one.
        let square = |ty: &Ty, len: usize, other: usize| -> Ty {
            let n = (len as f64).sqrt() as usize;
            if matches!(ty, Ty::Unknown) && n * n == len && n >= 2 && (other == n || other == len) {
                Ty::Matrix(n as u8, n as u8)
            } else {
                ty.clone()
            }
        };
        let (lt, rt) = (&square(lt, a.len(), b.len()), &square(rt, b.len(), a.len()));
        let rt = &if matches!(rt, Ty::Unknown) && b.len() >= 2 && b.len() <= 4 {
            Ty::Vector(Base::Float, b.len() as u8)
        } else {
            rt.clone()
        };
        let lt = &if matches!(lt, Ty::Unknown)
            && a.len() >= 2
            && a.len() <= 4
            && matrix_shape(rt).is_some()
        {
            Ty::Vector(Base::Float, a.len() as u8)
        } else {
            lt.clone()
        };
        let r = |x: f64| self.r(x);
        let sum = |terms: &mut dyn Iterator<Item = (f64, f64)>| {
            terms.fold(0.0, |acc, (x, y)| r(acc + r(x * y)))
        };
        match (matrix_shape(lt), matrix_shape(rt)) {
            // m (c x r) * v (c): r components.
            (Some((columns, rows)), None) if matches!(rt, Ty::Vector(..)) => {
                if b.len() != columns || a.len() != columns * rows {
                    return None;
                }
                Some(
                    (0..rows)
                        .map(|i| sum(&mut (0..columns).map(|k| (a[k * rows + i], b[k]))))
                        .collect(),
                )
            }
            // v (r) * m (c x r): c components.
            (None, Some((columns, rows))) if matches!(lt, Ty::Vector(..)) => {
                if a.len() != rows || b.len() != columns * rows {
                    return None;
                }
                Some(
                    (0..columns)
                        .map(|j| sum(&mut (0..rows).map(|k| (a[k], b[j * rows + k]))))
                        .collect(),
                )
            }
            // a (k x r) * b (c x k): c x r.
            (Some((inner, rows)), Some((columns, inner_b)))
                if inner == inner_b && a.len() == inner * rows && b.len() == columns * inner =>
            {
                let mut out = vec![0.0; columns * rows];
                for j in 0..columns {
                    for i in 0..rows {
                        out[j * rows + i] =
                            sum(&mut (0..inner).map(|k| (a[k * rows + i], b[j * inner + k])));
                    }
                }
                Some(out)
            }
            _ => None,
        }
    }

    /// A texel lookup: unorm values (k / 255), drawn per sample, call and
    /// lookup; the coordinates are evaluated (they may be NaN) but not used.
    fn lookup(
        &mut self,
        expr: &ast::Expr,
        function: &str,
        arguments: &[ast::Expr],
    ) -> Result<Vec<f64>, Unsupported> {
        for argument in arguments.iter().skip(1) {
            if plain(&self.ty(argument)) {
                self.expr(argument)?;
            }
        }
        let width = numeric_width(&self.ty(expr)).unwrap_or(4);
        if let Some(texels) = self.texels {
            if function.starts_with("texelFetch") || function.starts_with("textureGather") {
                // The driver's result depends on the coordinates or on
                // four texels, not on the one texel bound.
                return Err(Unsupported(format!(
                    "`{function}` (the driver cross-check binds one texel per sampler)"
                )));
            }
            let name = match arguments.first().map(|a| &a.content) {
                Some(ast::ExprData::Variable(name)) => self
                    .program
                    .resolution
                    .symbol_used(name)
                    .map(|index| self.program.resolution.symbols[index].name.clone()),
                _ => None,
            };
            let texel = name
                .and_then(|name| texels.iter().find(|(n, _)| *n == name))
                .ok_or_else(|| {
                    Unsupported("a lookup of a sampler glint binds no texel to".into())
                })?;
            self.lookups += 1;
            return Ok(texel.1.iter().take(width).copied().collect());
        }
        let place = u64::from(node_span(expr).start);
        self.lookups += 1;
        let mut state = self.texture_seed
            ^ place.wrapping_mul(0x9E37_79B9_7F4A_7C15)
            ^ self.lookups.wrapping_mul(0xBF58_476D_1CE4_E5B9);
        Ok((0..width)
            .map(|_| {
                // splitmix64
                state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
                let mut z = state;
                z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
                z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
                z ^= z >> 31;
                self.texel_format.round((z % 256) as f64 / 255.0)
            })
            .collect())
    }

    /// After a float operator: its local error (reference run) and whether
    /// it made the first NaN or infinity.
    fn observe(&mut self, expr: &ast::Expr, symbol: &str, operands: &[&[f64]], result: &[f64]) {
        if !matches!(symbol, "+" | "-" | "*" | "/") {
            return;
        }
        if self.track_local && self.precision == Precision::F64 {
            let span = node_span(expr);
            let at = |v: &[f64], i: usize| {
                if v.len() == 1 {
                    v[0]
                } else {
                    v.get(i).copied().unwrap_or(f64::NAN)
                }
            };
            let (mut e32, mut e16) = (0.0f64, 0.0f64);
            for (i, exact) in result.iter().enumerate() {
                let (x, y) = (at(operands[0], i), at(operands[1], i));
                for (format, worst) in [(Precision::F32, &mut e32), (Precision::F16, &mut e16)] {
                    let (a, b) = (format.round(x), format.round(y));
                    let v = match symbol {
                        "+" => a + b,
                        "-" => a - b,
                        "*" => a * b,
                        _ => a / b,
                    };
                    *worst = worst.max(error_bits(format, *exact, format.round(v)));
                }
            }
            self.local
                .entry(NodeId::of(expr))
                .or_default()
                .add(symbol, span, e32, e16);
        }
        self.note_non_finite(expr, symbol, operands, result);
    }

    fn note_non_finite(
        &mut self,
        expr: &ast::Expr,
        operation: &str,
        operands: &[&[f64]],
        result: &[f64],
    ) {
        if self.first_bad.is_none()
            && result.iter().any(|x| !x.is_finite())
            && operands.iter().all(|v| v.iter().all(|x| x.is_finite()))
        {
            self.first_bad = Some((NodeId::of(expr), node_span(expr), operation.to_owned()));
        }
    }

    /// The local error of a built-in: run again in f32 and f16 on the f64
    /// arguments rounded to each.
    fn local_of_builtin(
        &mut self,
        expr: &ast::Expr,
        name: &str,
        values: &[Vec<f64>],
        exact: &[f64],
    ) {
        let mut worst = [0.0f64; 2];
        for (k, format) in [Precision::F32, Precision::F16].into_iter().enumerate() {
            let rounded: Vec<Vec<f64>> = values
                .iter()
                .map(|v| v.iter().map(|x| format.round(*x)).collect())
                .collect();
            self.precision = format;
            let approx = self.builtin(name, &rounded);
            self.precision = Precision::F64;
            let Some(approx) = approx else { return };
            for (e, a) in exact.iter().zip(&approx) {
                worst[k] = worst[k].max(error_bits(format, *e, *a));
            }
        }
        self.local.entry(NodeId::of(expr)).or_default().add(
            name,
            node_span(expr),
            worst[0],
            worst[1],
        );
    }

    fn user_call(
        &mut self,
        definition: &ast::FunctionDefinition,
        arguments: &[ast::Expr],
    ) -> Result<Vec<f64>, Unsupported> {
        if self.depth >= CALL_DEPTH {
            return Err(Unsupported("calls nested too deep (recursion)".into()));
        }
        let mut bound = Vec::new();
        for (parameter, argument) in definition.prototype.parameters.iter().zip(arguments) {
            let ast::FunctionParameterDeclarationData::Named(qualifier, declarator) =
                &parameter.content
            else {
                continue;
            };
            let Some(index) = self
                .program
                .resolution
                .symbol_declared(&declarator.ident.ident)
            else {
                continue;
            };
            let (reads, writes) = crate::sema::definite::parameter_direction(qualifier.as_ref());
            let value = if reads {
                self.expr(argument)?
            } else {
                let ty = &self.program.resolution.symbols[index].ty;
                let width = self
                    .program
                    .size_of(ty)
                    .ok_or_else(|| Unsupported(format!("an `out` parameter of type `{ty}`")))?;
                vec![0.0; width]
            };
            bound.push((index, value, writes.then_some(argument)));
        }
        let saved: Vec<(usize, Option<Vec<f64>>)> = bound
            .iter()
            .map(|(index, _, _)| (*index, self.vars.get(index).cloned()))
            .collect();
        for (index, value, _) in &bound {
            self.vars.insert(*index, value.clone());
        }
        self.depth += 1;
        let flow = self.block(&definition.statement.statement_list);
        self.depth -= 1;
        let flow = flow?;
        let outs: Vec<(Vec<f64>, &ast::Expr)> = bound
            .iter()
            .filter_map(|(index, _, out)| {
                out.map(|arg| (self.vars.get(index).cloned().unwrap_or_default(), arg))
            })
            .collect();
        for (index, old) in saved {
            match old {
                Some(old) => self.vars.insert(index, old),
                None => self.vars.remove(&index),
            };
        }
        for (value, argument) in outs {
            if root_variable(argument).is_some() {
                self.write(argument, value)?;
            }
        }
        match flow {
            Flow::Return(Some(value)) => Ok(value),
            Flow::Discard => Err(Unsupported("`discard` in a function".into())),
            _ => Ok(Vec::new()),
        }
    }

    /// A built-in of the numeric table, component-wise where it is.
    fn builtin(&mut self, name: &str, values: &[Vec<f64>]) -> Option<Vec<f64>> {
        let width = values.iter().map(Vec::len).max().unwrap_or(1);
        let at = |v: &Vec<f64>, i: usize| {
            if v.len() == 1 {
                v[0]
            } else {
                v.get(i).copied().unwrap_or(f64::NAN)
            }
        };
        let per = |this: &Self, f: &dyn Fn(&[f64]) -> f64| -> Vec<f64> {
            (0..width)
                .map(|i| {
                    let args: Vec<f64> = values.iter().map(|v| at(v, i)).collect();
                    this.r(f(&args))
                })
                .collect()
        };
        let r = |x: f64| self.r(x);
        let dot = |a: &[f64], b: &[f64]| -> f64 {
            a.iter().zip(b).fold(0.0, |acc, (x, y)| r(acc + r(x * y)))
        };
        Some(match (name, values.len()) {
            ("sin", 1) => per(self, &|a| a[0].sin()),
            ("cos", 1) => per(self, &|a| a[0].cos()),
            ("tan", 1) => per(self, &|a| a[0].tan()),
            ("asin", 1) => per(self, &|a| a[0].asin()),
            ("acos", 1) => per(self, &|a| a[0].acos()),
            ("atan", 1) => per(self, &|a| a[0].atan()),
            ("atan", 2) => per(self, &|a| a[0].atan2(a[1])),
            ("exp", 1) => per(self, &|a| a[0].exp()),
            ("exp2", 1) => per(self, &|a| a[0].exp2()),
            ("log", 1) => per(self, &|a| a[0].ln()),
            ("log2", 1) => per(self, &|a| a[0].log2()),
            ("sqrt", 1) => per(self, &|a| a[0].sqrt()),
            ("inversesqrt", 1) => per(self, &|a| 1.0 / a[0].sqrt()),
            ("pow", 2) => per(self, &|a| a[0].powf(a[1])),
            ("abs", 1) => per(self, &|a| a[0].abs()),
            ("sign", 1) => per(self, &|a| {
                if a[0] > 0.0 {
                    1.0
                } else if a[0] < 0.0 {
                    -1.0
                } else {
                    0.0
                }
            }),
            ("floor", 1) => per(self, &|a| a[0].floor()),
            ("ceil", 1) => per(self, &|a| a[0].ceil()),
            ("fract", 1) => per(self, &|a| a[0] - a[0].floor()),
            ("mod", 2) => per(self, &|a| a[0] - a[1] * (a[0] / a[1]).floor()),
            ("min", 2) => per(self, &|a| if a[1] < a[0] { a[1] } else { a[0] }),
            ("max", 2) => per(self, &|a| if a[0] < a[1] { a[1] } else { a[0] }),
            ("clamp", 3) => per(self, &|a| {
                let m = if a[0] < a[1] { a[1] } else { a[0] };
                if a[2] < m {
                    a[2]
                } else {
                    m
                }
            }),
            ("mix", 3) => per(self, &|a| a[0] * (1.0 - a[2]) + a[1] * a[2]),
            ("step", 2) => per(self, &|a| if a[1] < a[0] { 0.0 } else { 1.0 }),
            ("smoothstep", 3) => per(self, &|a| {
                let t = ((a[2] - a[0]) / (a[1] - a[0])).clamp(0.0, 1.0);
                t * t * (3.0 - 2.0 * t)
            }),
            ("radians", 1) => per(self, &|a| a[0].to_radians()),
            ("degrees", 1) => per(self, &|a| a[0].to_degrees()),
            ("dot", 2) => vec![dot(&values[0], &values[1])],
            ("length", 1) => vec![r(dot(&values[0], &values[0]).sqrt())],
            ("distance", 2) => {
                let d: Vec<f64> = values[0]
                    .iter()
                    .zip(&values[1])
                    .map(|(a, b)| r(a - b))
                    .collect();
                vec![r(dot(&d, &d).sqrt())]
            }
            ("normalize", 1) => {
                let length = r(dot(&values[0], &values[0]).sqrt());
                values[0].iter().map(|x| r(x / length)).collect()
            }
            ("matrixCompMult", 2) => per(self, &|a| a[0] * a[1]),
            ("transpose", 1) => {
                // The result's shape from the typer; a square one from the size.
                let n = (values[0].len() as f64).sqrt() as usize;
                let (columns, rows) = self.result_shape.unwrap_or((n, n));
                if columns * rows != values[0].len() {
                    return None;
                }
                // Result (column c, row r) is the argument's (column r, row c).
                (0..columns * rows)
                    .map(|i| values[0][(i % rows) * columns + i / rows])
                    .collect()
            }
            ("outerProduct", 2) => {
                // c * r^T: column j is c scaled by r[j] (GLSL 4.60 §8.6).
                let (c, rr) = (&values[0], &values[1]);
                rr.iter()
                    .flat_map(|y| c.iter().map(move |x| (x, y)))
                    .map(|(x, y)| r(x * y))
                    .collect()
            }
            ("determinant", 1) => {
                let n = (values[0].len() as f64).sqrt() as usize;
                if n * n != values[0].len() || !(2..=4).contains(&n) {
                    return None;
                }
                vec![determinant(&values[0], n, &r)]
            }
            ("inverse", 1) => {
                // The adjugate over the determinant, each cofactor a
                // determinant of a minor (GLSL 4.60 §8.6 leaves a singular
                // matrix's inverse undefined: here infinite or NaN).
                let n = (values[0].len() as f64).sqrt() as usize;
                if n * n != values[0].len() || !(2..=4).contains(&n) {
                    return None;
                }
                let m = &values[0];
                let d = determinant(m, n, &r);
                let mut out = vec![0.0; n * n];
                for row in 0..n {
                    for column in 0..n {
                        // inverse(row, column) = cofactor(column, row) / det.
                        let minor: Vec<f64> = (0..n)
                            .filter(|&c| c != row)
                            .flat_map(|c| {
                                (0..n).filter(|&w| w != column).map(move |w| m[c * n + w])
                            })
                            .collect();
                        let sign = if (row + column) % 2 == 0 { 1.0 } else { -1.0 };
                        let cofactor = if n == 2 {
                            sign * minor[0]
                        } else {
                            sign * determinant(&minor, n - 1, &r)
                        };
                        out[column * n + row] = r(cofactor / d);
                    }
                }
                out
            }
            ("sinh", 1) => per(self, &|a| a[0].sinh()),
            ("cosh", 1) => per(self, &|a| a[0].cosh()),
            ("tanh", 1) => per(self, &|a| a[0].tanh()),
            ("asinh", 1) => per(self, &|a| a[0].asinh()),
            ("acosh", 1) => per(self, &|a| a[0].acosh()),
            ("atanh", 1) => per(self, &|a| a[0].atanh()),
            ("trunc", 1) => per(self, &|a| a[0].trunc()),
            // The direction of a half is the implementation's (§8.3): to even, as Mesa.
            ("round" | "roundEven", 1) => per(self, &|a| a[0].round_ties_even()),
            ("lessThan", 2) => per(self, &|a| f64::from(u8::from(a[0] < a[1]))),
            ("lessThanEqual", 2) => per(self, &|a| f64::from(u8::from(a[0] <= a[1]))),
            ("greaterThan", 2) => per(self, &|a| f64::from(u8::from(a[0] > a[1]))),
            ("greaterThanEqual", 2) => per(self, &|a| f64::from(u8::from(a[0] >= a[1]))),
            ("equal", 2) => per(self, &|a| f64::from(u8::from(a[0] == a[1]))),
            ("notEqual", 2) => per(self, &|a| f64::from(u8::from(a[0] != a[1]))),
            ("not", 1) => per(self, &|a| f64::from(u8::from(a[0] == 0.0))),
            ("any", 1) => vec![f64::from(u8::from(values[0].iter().any(|x| *x != 0.0)))],
            ("all", 1) => vec![f64::from(u8::from(values[0].iter().all(|x| *x != 0.0)))],
            ("isnan", 1) => per(self, &|a| f64::from(u8::from(a[0].is_nan()))),
            ("isinf", 1) => per(self, &|a| f64::from(u8::from(a[0].is_infinite()))),
            ("reflect", 2) => {
                // I - 2 * dot(N, I) * N
                let d = dot(&values[1], &values[0]);
                let n = &values[1];
                values[0]
                    .iter()
                    .enumerate()
                    .map(|(i, x)| r(x - r(r(2.0 * d) * at(n, i))))
                    .collect()
            }
            ("faceforward", 3) => {
                // dot(Nref, I) < 0 ? N : -N
                if dot(&values[2], &values[1]) < 0.0 {
                    values[0].clone()
                } else {
                    values[0].iter().map(|x| -x).collect()
                }
            }
            ("refract", 3) => {
                let (i, n) = (&values[0], &values[1]);
                let eta = values[2].first().copied().unwrap_or(f64::NAN);
                let d = dot(n, i);
                let k = r(1.0 - r(r(eta * eta) * r(1.0 - r(d * d))));
                if k < 0.0 {
                    vec![0.0; i.len()]
                } else {
                    let scale = r(r(eta * d) + r(k.sqrt()));
                    i.iter()
                        .enumerate()
                        .map(|(c, x)| r(r(eta * x) - r(scale * at(n, c))))
                        .collect()
                }
            }
            ("cross", 2) if values[0].len() == 3 && values[1].len() == 3 => {
                let (a, b) = (&values[0], &values[1]);
                vec![
                    r(r(a[1] * b[2]) - r(b[1] * a[2])),
                    r(r(a[2] * b[0]) - r(b[2] * a[0])),
                    r(r(a[0] * b[1]) - r(b[0] * a[1])),
                ]
            }
            _ => return None,
        })
    }
}

/// Whether a call of built-in `name` on `values` is one of its row's
/// undefined cases (`rules/numeric.toml`, GLSL 4.60 §8.1–8.3), in any component.
fn undefined_case(name: &str, values: &[Vec<f64>]) -> bool {
    use crate::sema::numeric::Undefined as U;
    let Some(row) = numeric_tables().function(name) else {
        return false;
    };
    let width = values.iter().map(Vec::len).max().unwrap_or(1);
    let at = |argument: usize, i: usize| -> f64 {
        match values.get(argument) {
            Some(v) if v.len() == 1 => v[0],
            Some(v) => v.get(i).copied().unwrap_or(f64::NAN),
            None => f64::NAN,
        }
    };
    row.undefined.iter().any(|case| match case {
        U::ZeroLength { argument } => values
            .get(*argument)
            .is_some_and(|v| v.iter().all(|x| *x == 0.0)),
        _ => (0..width).any(|i| match case {
            U::Below { argument, bound } => at(*argument, i) < *bound,
            U::AtMost { argument, bound } => at(*argument, i) <= *bound,
            U::AtLeast { argument, bound } => at(*argument, i) >= *bound,
            U::MagnitudeAbove { argument, bound } => at(*argument, i).abs() > *bound,
            U::Zero { argument } => at(*argument, i) == 0.0,
            U::ZeroAndAtMost { arguments, bound } => {
                at(arguments[0], i) == 0.0 && at(arguments[1], i) <= *bound
            }
            U::BothZero { arguments } => at(arguments[0], i) == 0.0 && at(arguments[1], i) == 0.0,
            U::Greater { arguments } => at(arguments[0], i) > at(arguments[1], i),
            U::NotLess { arguments } => at(arguments[0], i) >= at(arguments[1], i),
            U::ZeroLength { .. } => false,
        }),
    })
}

/// The determinant of an n x n matrix stored column by column, by cofactor
/// expansion down the first column, each operation rounded by `r`.
fn determinant(m: &[f64], n: usize, r: &dyn Fn(f64) -> f64) -> f64 {
    if n == 2 {
        return r(r(m[0] * m[3]) - r(m[2] * m[1]));
    }
    let mut sum = 0.0;
    for row in 0..n {
        // The minor without `row` and column 0.
        let minor: Vec<f64> = (1..n)
            .flat_map(|c| (0..n).filter(|&w| w != row).map(move |w| m[c * n + w]))
            .collect();
        let term = r(m[row] * determinant(&minor, n - 1, r));
        sum = if row % 2 == 0 {
            r(sum + term)
        } else {
            r(sum - term)
        };
    }
    sum
}

fn binary_symbol(op: &ast::BinaryOpData) -> &'static str {
    use ast::BinaryOpData as B;
    match op {
        B::Add => "+",
        B::Sub => "-",
        B::Mult => "*",
        B::Div => "/",
        B::Mod => "%",
        _ => "?",
    }
}

/// A type the arithmetic operators take: scalars, vectors, matrices.
fn algebraic(ty: &Ty) -> bool {
    plain(ty) || matches!(ty, Ty::Matrix(..))
}

/// A scalar or vector, or a type the typer left unknown (a built-in's result):
/// the values' widths decide.
fn plain(ty: &Ty) -> bool {
    matches!(ty, Ty::Scalar(_) | Ty::Vector(..) | Ty::Unknown)
}

fn base_is_builtin(base: &ast::Expr) -> bool {
    matches!(&base.content, ast::ExprData::Variable(name) if name.0.starts_with("gl_"))
}

fn swizzle(field: &str) -> Option<Vec<usize>> {
    if field.is_empty() || field.len() > 4 {
        return None;
    }
    ["xyzw", "rgba", "stpq"]
        .iter()
        .find_map(|set| field.chars().map(|c| set.find(c)).collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn half_rounding_follows_binary16() {
        assert_eq!(round_f16(1.0), 1.0);
        assert_eq!(round_f16(1.0 + 1.0 / 4096.0), 1.0);
        assert_eq!(round_f16(1.0 + 1.0 / 1024.0), 1.0 + 1.0 / 1024.0);
        assert_eq!(round_f16(65504.0), 65504.0);
        assert_eq!(round_f16(70000.0), f64::INFINITY);
        assert_eq!(round_f16(-70000.0), f64::NEG_INFINITY);
        // Subnormals keep the quantum of 2^-24.
        assert_eq!(round_f16(2f64.powi(-24)), 2f64.powi(-24));
        assert_eq!(round_f16(2f64.powi(-26)), 0.0);
    }

    #[test]
    fn error_bits_count_ulps() {
        assert_eq!(error_bits(Precision::F32, 1.0, 1.0), 0.0);
        let one_ulp = 1.0 + 2f64.powi(-23);
        assert!((error_bits(Precision::F32, 1.0, one_ulp) - 1.0).abs() < 1e-9);
        assert_eq!(error_bits(Precision::F16, 1.0, f64::NAN), 16.0);
        assert_eq!(error_bits(Precision::F16, f64::NAN, f64::NAN), 0.0);
    }
}
