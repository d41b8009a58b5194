//! `glint stress` output: a table per output component, and the JSON schema
//! `glint/stress/v1` (docs/json.md).

use crate::flow::stress::{LocalError, StressReport};

/// `NAME=V,V;NAME=V`, with values that read back to the same f64: what
/// `glint stress --input` takes.
pub fn input_argument(witness: &[(String, Vec<f64>)]) -> String {
    witness
        .iter()
        .map(|(name, values)| {
            let values: Vec<String> = values.iter().map(|v| format!("{v:?}")).collect();
            format!("{name}={}", values.join(","))
        })
        .collect::<Vec<_>>()
        .join(";")
}

/// Lines of local error, worst first for the chosen precision.
fn ranked(report: &StressReport, by_f32: bool) -> Vec<&LocalError> {
    let mut lines: Vec<&LocalError> = report.local.iter().collect();
    if !by_f32 {
        lines.sort_by(|a, b| {
            (b.f16_mean_bits, b.f32_mean_bits)
                .partial_cmp(&(a.f16_mean_bits, a.f32_mean_bits))
                .unwrap_or(std::cmp::Ordering::Equal)
                .then(a.line.cmp(&b.line))
        });
    }
    lines
}

/// Lines shown in the text report.
const SHOWN_LINES: usize = 10;

pub fn render_text(path: &str, report: &StressReport, by_f32: bool) -> String {
    let mut out = format!(
        "{path}: {} samples (seed {}), main run in f64, f32 and f16\n",
        report.samples, report.seed
    );
    out.push_str("inputs:\n");
    for input in &report.inputs {
        if let Some(fixed) = &input.fixed {
            let values: Vec<String> = fixed.iter().map(|v| format!("{v:?}")).collect();
            out.push_str(&format!(
                "  {:<20} = {} (--input)\n",
                input.name,
                values.join(", ")
            ));
            continue;
        }
        out.push_str(&format!(
            "  {:<20} [{}, {}]{}\n",
            input.name,
            crate::flow::ranges::format_number(input.lo),
            crate::flow::ranges::format_number(input.hi),
            if input.given {
                ""
            } else {
                " (no range given: default)"
            }
        ));
    }
    out.push_str(&format!(
        "{:<20} {:>9} {:>9} {:>9} {:>9} {:>8} {:>8} {:>8}\n",
        "output", "f32 max", "f32 mean", "f16 max", "f16 mean", "f64 nan", "f32 nan", "f16 nan"
    ));
    for output in &report.outputs {
        out.push_str(&format!(
            "{:<20} {:>9.2} {:>9.2} {:>9.2} {:>9.2} {:>7.1}% {:>7.1}% {:>7.1}%\n",
            output.name,
            output.f32_max_bits,
            output.f32_mean_bits,
            output.f16_max_bits,
            output.f16_mean_bits,
            output.f64_non_finite * 100.0,
            output.f32_non_finite * 100.0,
            output.f16_non_finite * 100.0,
        ));
    }
    out.push_str(
        "error in bits: log2(1 + ulps of the output's format); nan: NaN or infinite results\n",
    );
    let bits = |o: &crate::flow::stress::OutputStats| {
        if by_f32 {
            o.f32_max_bits
        } else {
            o.f16_max_bits
        }
    };
    let worst = report.outputs.iter().fold(
        None,
        |best: Option<&crate::flow::stress::OutputStats>, o| match best {
            Some(b) if bits(b) >= bits(o) => Some(b),
            _ if bits(o) > 0.0 => Some(o),
            other => other,
        },
    );
    let format = if by_f32 { "f32" } else { "f16" };
    if let Some(worst) = worst {
        let witness = if by_f32 {
            &worst.witness_f32
        } else {
            &worst.witness
        };
        if !witness.is_empty() {
            out.push_str(&format!(
                "worst {format} sample for `{}` ({:.2} bits): --input '{}'\n",
                worst.name,
                bits(worst),
                input_argument(witness)
            ));
        }
    }
    let lines = ranked(report, by_f32);
    if !lines.is_empty() {
        out.push_str(&format!(
            "local error (the error each line adds when its inputs are exact), worst first by {format}:\n"
        ));
        out.push_str(&format!(
            "  {:>6} {:<14} {:>9} {:>9} {:>9} {:>9}\n",
            "line", "operation", "f32 mean", "f32 max", "f16 mean", "f16 max"
        ));
        for line in lines.iter().take(SHOWN_LINES) {
            out.push_str(&format!(
                "  {:>6} {:<14} {:>9.2} {:>9.2} {:>9.2} {:>9.2}\n",
                line.line,
                format!("`{}`", line.operation),
                line.f32_mean_bits,
                line.f32_max_bits,
                line.f16_mean_bits,
                line.f16_max_bits
            ));
        }
        if lines.len() > SHOWN_LINES {
            out.push_str(&format!(
                "  ... {} more lines (--format json lists them all)\n",
                lines.len() - SHOWN_LINES
            ));
        }
    }
    for (name, first) in ["f64", "f32", "f16"].iter().zip(&report.first_non_finite) {
        if let Some(first) = first {
            out.push_str(&format!(
                "first NaN or infinity in {name}: line {} (`{}`), in {} samples\n",
                first.line, first.operation, first.samples
            ));
        }
    }
    if report.discarded > 0 {
        out.push_str(&format!("{} samples were discarded\n", report.discarded));
    }
    let [a, b, c] = report.trip_limited;
    if a + b + c > 0 {
        out.push_str(&format!(
            "a loop reached the trip limit in {a} (f64), {b} (f32), {c} (f16) samples\n"
        ));
    }
    out
}

pub fn render_json(path: &str, report: &StressReport) -> String {
    let finite = |x: f64| {
        if x.is_finite() {
            serde_json::json!(x)
        } else {
            serde_json::json!(x.to_string())
        }
    };
    let first = |f: &Option<crate::flow::stress::FirstNonFinite>| match f {
        Some(f) => {
            serde_json::json!({ "line": f.line, "operation": f.operation, "samples": f.samples })
        }
        None => serde_json::Value::Null,
    };
    let witness = |w: &[(String, Vec<f64>)]| {
        w.iter()
            .map(|(name, values)| {
                serde_json::json!({
                    "name": name,
                    "values": values.iter().map(|v| finite(*v)).collect::<Vec<_>>(),
                })
            })
            .collect::<Vec<_>>()
    };
    let value = serde_json::json!({
        "schema": "glint/stress/v1",
        "file": path,
        "samples": report.samples,
        "seed": report.seed,
        "discarded": report.discarded,
        "trip_limited": { "f64": report.trip_limited[0], "f32": report.trip_limited[1], "f16": report.trip_limited[2] },
        "inputs": report.inputs.iter().map(|i| serde_json::json!({
            "name": i.name,
            "components": i.components,
            "range": [finite(i.lo), finite(i.hi)],
            "given": i.given,
            "fixed": i.fixed.as_ref().map(|v| v.iter().map(|x| finite(*x)).collect::<Vec<_>>()),
        })).collect::<Vec<_>>(),
        "local": report.local.iter().map(|l| serde_json::json!({
            "line": l.line,
            "operation": l.operation,
            "evaluations": l.evaluations,
            "f32": { "max_bits": l.f32_max_bits, "mean_bits": l.f32_mean_bits },
            "f16": { "max_bits": l.f16_max_bits, "mean_bits": l.f16_mean_bits },
        })).collect::<Vec<_>>(),
        "first_non_finite": {
            "f64": first(&report.first_non_finite[0]),
            "f32": first(&report.first_non_finite[1]),
            "f16": first(&report.first_non_finite[2]),
        },
        "outputs": report.outputs.iter().map(|o| serde_json::json!({
            "name": o.name,
            "f32": { "max_bits": o.f32_max_bits, "mean_bits": o.f32_mean_bits, "non_finite": o.f32_non_finite },
            "f16": { "max_bits": o.f16_max_bits, "mean_bits": o.f16_mean_bits, "non_finite": o.f16_non_finite },
            "f64": { "non_finite": o.f64_non_finite },
            "witness": witness(&o.witness),
            "witness_f32": witness(&o.witness_f32),
            "input": input_argument(&o.witness),
        })).collect::<Vec<_>>(),
    });
    format!(
        "{}\n",
        serde_json::to_string_pretty(&value).expect("JSON values serialize")
    )
}
