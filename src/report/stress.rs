//! `glint stress` output: a table per output component, and the JSON schema
//! `glint/stress/v1` (docs/json.md).

use crate::flow::stress::StressReport;

pub fn render_text(path: &str, report: &StressReport) -> String {
    let mut out = format!(
        "{path}: {} samples (seed {}), main run in f64, f32 and f16\n",
        report.samples, report.seed
    );
    out.push_str("inputs:\n");
    for input in &report.inputs {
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
    let worst = report.outputs.iter().fold(
        None,
        |best: Option<&crate::flow::stress::OutputStats>, o| match best {
            Some(b) if b.f16_max_bits >= o.f16_max_bits => Some(b),
            _ if o.f16_max_bits > 0.0 => Some(o),
            other => other,
        },
    );
    if let Some(worst) = worst {
        let inputs: Vec<String> = worst
            .witness
            .iter()
            .map(|(name, values)| {
                let values: Vec<String> = values.iter().map(|v| format!("{v:e}")).collect();
                format!("{name}={}", values.join(","))
            })
            .collect();
        out.push_str(&format!(
            "worst f16 sample for `{}`: {}\n",
            worst.name,
            inputs.join(" ")
        ));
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
        })).collect::<Vec<_>>(),
        "outputs": report.outputs.iter().map(|o| serde_json::json!({
            "name": o.name,
            "f32": { "max_bits": o.f32_max_bits, "mean_bits": o.f32_mean_bits, "non_finite": o.f32_non_finite },
            "f16": { "max_bits": o.f16_max_bits, "mean_bits": o.f16_mean_bits, "non_finite": o.f16_non_finite },
            "f64": { "non_finite": o.f64_non_finite },
            "witness": o.witness.iter().map(|(name, values)| serde_json::json!({
                "name": name,
                "values": values.iter().map(|v| finite(*v)).collect::<Vec<_>>(),
            })).collect::<Vec<_>>(),
        })).collect::<Vec<_>>(),
    });
    format!(
        "{}\n",
        serde_json::to_string_pretty(&value).expect("JSON values serialize")
    )
}
