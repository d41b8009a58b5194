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

/// The characters HTML gives a meaning to, escaped.
fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            c => out.push(c),
        }
    }
    out
}

/// A cell's background for `bits` of error out of `total`: white for none,
/// red for all.
fn heat(bits: f64, total: f64) -> String {
    let share = (bits / total).clamp(0.0, 1.0);
    let fade = (255.0 - share * 160.0).round() as u8;
    format!("background:rgb(255,{fade},{fade})")
}

/// `glint stress --html`: one self-contained page (no script, no external
/// asset): the inputs, the per-output error table with the NaN and Inf
/// shares, the witness of each output, the local error of each line ranked
/// and shown against the source, and where the first NaN or infinity
/// appears. `source` is the text of the main file, which the lines number.
/// The same report gives the same bytes.
pub fn render_html(path: &str, report: &StressReport, by_f32: bool, source: &str) -> String {
    let format = if by_f32 { "f32" } else { "f16" };
    let total = if by_f32 { 32.0 } else { 16.0 };
    let source_lines: Vec<&str> = source.lines().collect();
    let line_text = |line: u32| -> String {
        source_lines
            .get((line as usize).wrapping_sub(1))
            .map_or(String::new(), |text| escape(text.trim_end()))
    };
    let number = |x: f64| escape(&crate::flow::ranges::format_number(x));
    let mut out = String::new();
    out.push_str("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n");
    out.push_str(&format!("<title>glint stress: {}</title>\n", escape(path)));
    out.push_str(
        "<style>\n\
         body { font-family: sans-serif; margin: 2em; color: #222; }\n\
         table { border-collapse: collapse; margin-bottom: 1.5em; }\n\
         th, td { border: 1px solid #ccc; padding: 0.2em 0.6em; text-align: right; }\n\
         th { background: #f0f0f0; }\n\
         td.name, td.code, th.name { text-align: left; }\n\
         code, td.code, pre { font-family: monospace; }\n\
         td.code { white-space: pre; }\n\
         .note { color: #666; font-size: 0.9em; }\n\
         </style>\n</head>\n<body>\n",
    );
    out.push_str(&format!(
        "<h1>glint stress: <code>{}</code></h1>\n<p>{} samples (seed {}); <code>main</code> run in f64, f32 and f16; witness and ranking by {format}.</p>\n",
        escape(path),
        report.samples,
        report.seed
    ));

    out.push_str("<h2>Inputs</h2>\n<table>\n<tr><th class=\"name\">input</th><th>components</th><th>range</th><th class=\"name\">from</th></tr>\n");
    for input in &report.inputs {
        let (range, from) = match &input.fixed {
            Some(fixed) => (
                fixed
                    .iter()
                    .map(|v| format!("{v:?}"))
                    .collect::<Vec<_>>()
                    .join(", "),
                "--input",
            ),
            None => (
                format!("[{}, {}]", number(input.lo), number(input.hi)),
                if input.given {
                    "given"
                } else {
                    "default (no range given)"
                },
            ),
        };
        out.push_str(&format!(
            "<tr><td class=\"name\"><code>{}</code></td><td>{}</td><td>{}</td><td class=\"name\">{}</td></tr>\n",
            escape(&input.name),
            input.components,
            escape(&range),
            from
        ));
    }
    out.push_str("</table>\n");

    out.push_str("<h2>Error per output</h2>\n<p class=\"note\">Bits of error: log2(1 + ulps of the output's format) against the f64 run on the same inputs. NaN/Inf: the share of samples whose result is NaN or infinite.</p>\n<table>\n<tr><th class=\"name\">output</th><th>f32 max</th><th>f32 mean</th><th>f16 max</th><th>f16 mean</th><th>f64 NaN/Inf</th><th>f32 NaN/Inf</th><th>f16 NaN/Inf</th></tr>\n");
    for o in &report.outputs {
        out.push_str(&format!(
            "<tr><td class=\"name\"><code>{}</code></td><td style=\"{}\">{:.2}</td><td style=\"{}\">{:.2}</td><td style=\"{}\">{:.2}</td><td style=\"{}\">{:.2}</td><td>{:.1}%</td><td>{:.1}%</td><td>{:.1}%</td></tr>\n",
            escape(&o.name),
            heat(o.f32_max_bits, 32.0),
            o.f32_max_bits,
            heat(o.f32_mean_bits, 32.0),
            o.f32_mean_bits,
            heat(o.f16_max_bits, 16.0),
            o.f16_max_bits,
            heat(o.f16_mean_bits, 16.0),
            o.f16_mean_bits,
            o.f64_non_finite * 100.0,
            o.f32_non_finite * 100.0,
            o.f16_non_finite * 100.0,
        ));
    }
    out.push_str("</table>\n");

    out.push_str(&format!(
        "<h2>Witnesses</h2>\n<p class=\"note\">The inputs of each output's worst {format} sample, as <code>glint stress --input</code> takes them: pasted back with <code>--samples 1</code>, they run that sample again.</p>\n<table>\n<tr><th class=\"name\">output</th><th>{format} max</th><th class=\"name\">--input</th></tr>\n"
    ));
    for o in &report.outputs {
        let (witness, bits) = if by_f32 {
            (&o.witness_f32, o.f32_max_bits)
        } else {
            (&o.witness, o.f16_max_bits)
        };
        out.push_str(&format!(
            "<tr><td class=\"name\"><code>{}</code></td><td>{bits:.2}</td><td class=\"code\">--input '{}'</td></tr>\n",
            escape(&o.name),
            escape(&input_argument(witness))
        ));
    }
    out.push_str("</table>\n");

    let lines = ranked(report, by_f32);
    out.push_str(&format!(
        "<h2>Local error, worst first by {format}</h2>\n<p class=\"note\">The error each line's operations add when their inputs are exact (each operation of the f64 run redone in f32 and f16 on its operands rounded to that format); the line's worst operation is named.</p>\n"
    ));
    if lines.is_empty() {
        out.push_str("<p>No float operation was evaluated.</p>\n");
    } else {
        out.push_str("<table>\n<tr><th>rank</th><th>line</th><th class=\"name\">operation</th><th>evaluations</th><th>f32 mean</th><th>f32 max</th><th>f16 mean</th><th>f16 max</th><th class=\"name\">source</th></tr>\n");
        for (rank, line) in lines.iter().enumerate() {
            let mean = if by_f32 {
                line.f32_mean_bits
            } else {
                line.f16_mean_bits
            };
            out.push_str(&format!(
                "<tr><td>{}</td><td><a href=\"#line-{}\">{}</a></td><td class=\"name\"><code>{}</code></td><td>{}</td><td>{:.2}</td><td>{:.2}</td><td>{:.2}</td><td>{:.2}</td><td class=\"code\" style=\"{}\">{}</td></tr>\n",
                rank + 1,
                line.line,
                line.line,
                escape(&line.operation),
                line.evaluations,
                line.f32_mean_bits,
                line.f32_max_bits,
                line.f16_mean_bits,
                line.f16_max_bits,
                heat(mean, total),
                line_text(line.line)
            ));
        }
        out.push_str("</table>\n");
    }

    out.push_str("<h2>First NaN or infinity</h2>\n<p class=\"note\">Per precision, the operation where a NaN or an infinity first appears from finite operands, the most frequent over the samples.</p>\n<table>\n<tr><th class=\"name\">run</th><th>line</th><th class=\"name\">operation</th><th>samples</th><th class=\"name\">source</th></tr>\n");
    for (name, first) in ["f64", "f32", "f16"].iter().zip(&report.first_non_finite) {
        match first {
            Some(first) => out.push_str(&format!(
                "<tr><td class=\"name\">{name}</td><td><a href=\"#line-{}\">{}</a></td><td class=\"name\"><code>{}</code></td><td>{}</td><td class=\"code\">{}</td></tr>\n",
                first.line,
                first.line,
                escape(&first.operation),
                first.samples,
                line_text(first.line)
            )),
            None => out.push_str(&format!(
                "<tr><td class=\"name\">{name}</td><td></td><td class=\"name\">none</td><td>0</td><td></td></tr>\n"
            )),
        }
    }
    out.push_str("</table>\n");
    let mut notes = Vec::new();
    if report.discarded > 0 {
        notes.push(format!("{} samples were discarded.", report.discarded));
    }
    let [a, b, c] = report.trip_limited;
    if a + b + c > 0 {
        notes.push(format!(
            "A loop reached the trip limit in {a} (f64), {b} (f32), {c} (f16) samples."
        ));
    }
    for note in notes {
        out.push_str(&format!("<p>{note}</p>\n"));
    }

    // The source, each line shaded by its local error.
    let by_line: std::collections::HashMap<u32, &LocalError> =
        report.local.iter().map(|l| (l.line, l)).collect();
    out.push_str(&format!(
        "<h2>Source</h2>\n<p class=\"note\">Each line shaded by the {format} mean local error of its worst operation.</p>\n<table>\n<tr><th>line</th><th>{format} mean</th><th class=\"name\">source</th></tr>\n"
    ));
    for (index, text) in source_lines.iter().enumerate() {
        let line = index as u32 + 1;
        let (bits, style) = match by_line.get(&line) {
            Some(l) => {
                let mean = if by_f32 {
                    l.f32_mean_bits
                } else {
                    l.f16_mean_bits
                };
                (format!("{mean:.2}"), heat(mean, total))
            }
            None => (String::new(), String::new()),
        };
        out.push_str(&format!(
            "<tr id=\"line-{line}\"><td>{line}</td><td>{bits}</td><td class=\"code\" style=\"{style}\">{}</td></tr>\n",
            escape(text.trim_end())
        ));
    }
    out.push_str("</table>\n</body>\n</html>\n");
    out
}
