//! The uniformity analysis as matrices, after Tint's uniformity tests: every
//! source kind crossed with every operation that needs uniform control flow,
//! with the expected verdict computed from the row and the column; one row per
//! built-in input of `rules/uniformity.toml`; and the cause chains of the
//! uniformity fixtures, as a snapshot.

mod common;

use std::collections::BTreeSet;

use glint::lint::{check_source, Input, Settings};

/// The operations that need uniform control flow, and the rule that reports each.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Operation {
    Barrier,
    Derivative,
    ImplicitLod,
}

impl Operation {
    const ALL: [Operation; 3] = [
        Operation::Barrier,
        Operation::Derivative,
        Operation::ImplicitLod,
    ];

    fn code(self) -> &'static str {
        match self {
            Operation::Barrier => "GL0601",
            Operation::Derivative => "GL0602",
            Operation::ImplicitLod => "GL0603",
        }
    }

    fn fragment(self) -> bool {
        self != Operation::Barrier
    }

    fn statement(self) -> &'static str {
        match self {
            Operation::Barrier => "barrier();",
            Operation::Derivative => "result += vec4(dFdx(vCoord.x));",
            Operation::ImplicitLod => "result += texture(image, vCoord);",
        }
    }
}

/// Values a condition can be computed from, per stage, and whether the
/// invocations that run together see the same value.
fn sources(operation: Operation) -> Vec<(&'static str, bool)> {
    if operation.fragment() {
        vec![
            ("uLimit", true),
            ("0.25", true),
            ("float(uCount)", true),
            ("vValue", false),
            ("gl_FragCoord.x", false),
            ("(gl_FrontFacing ? 1.0 : 0.0)", false),
            ("texture(image, vCoord).r", false),
        ]
    } else {
        vec![
            ("uLimit", true),
            ("float(gl_WorkGroupID.x)", true),
            ("float(gl_NumWorkGroups.y)", true),
            ("limit", true),
            ("float(gl_LocalInvocationID.x)", false),
            ("float(gl_GlobalInvocationID.x)", false),
            ("values[0]", false),
            ("float(atomicAdd(counter, 1u))", false),
        ]
    }
}

/// How the value reaches the operation's control flow.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Path {
    /// `if (SOURCE > 0.5) { OP }`.
    Direct,
    /// The condition is the result of a helper function.
    HelperValue,
    /// The operation is in a helper called from the branch (reported at the call).
    HelperOperation,
    /// The branch's condition is computed from a helper's `out` parameter.
    OutParameter,
    /// The value reaches the condition around a loop's back edge.
    LoopCarried,
    /// A `break` on the value, before the operation in the loop.
    Break,
    /// A `return` on the value, before the operation.
    Return,
    /// A `discard` on the value, before the operation (fragment shaders only).
    Discard,
}

impl Path {
    const ALL: [Path; 8] = [
        Path::Direct,
        Path::HelperValue,
        Path::HelperOperation,
        Path::OutParameter,
        Path::LoopCarried,
        Path::Break,
        Path::Return,
        Path::Discard,
    ];

    /// Whether the path evaluates the source again after some invocations left.
    fn reruns_source(self) -> bool {
        self == Path::Break
    }

    fn applies_to(self, operation: Operation) -> bool {
        self != Path::Discard || operation.fragment()
    }

    /// (helper functions, the body of `main`); the line the finding points at ends with `// HERE`.
    fn shader_parts(self, source: &str, op: &str) -> (String, String) {
        match self {
            Path::Direct => (
                String::new(),
                format!("    if ({source} > 0.5) {{\n        {op} // HERE\n    }}\n"),
            ),
            Path::HelperValue => (
                "float twice(float x) {\n    return x * 2.0;\n}\n".into(),
                format!("    if (twice({source}) > 1.0) {{\n        {op} // HERE\n    }}\n"),
            ),
            Path::HelperOperation => (
                format!("void work() {{\n    {op}\n}}\n"),
                format!("    if ({source} > 0.5) {{\n        work(); // HERE\n    }}\n"),
            ),
            Path::OutParameter => (
                "void copy(float x, out float y) {\n    y = x;\n}\n".into(),
                format!(
                    "    float y;\n    copy({source}, y);\n    if (y > 0.5) {{\n        {op} // HERE\n    }}\n"
                ),
            ),
            Path::LoopCarried => (
                String::new(),
                format!(
                    "    float t = 0.0;\n    for (int i = 0; i < 4; i++) {{\n        if (t > 0.5) {{\n            {op} // HERE\n        }}\n        t = {source};\n    }}\n"
                ),
            ),
            Path::Break => (
                String::new(),
                format!(
                    "    for (int i = 0; i < 4; i++) {{\n        if ({source} > 0.5) {{\n            break;\n        }}\n        {op} // HERE\n    }}\n"
                ),
            ),
            Path::Return => (
                String::new(),
                format!("    if ({source} > 0.5) {{\n        return;\n    }}\n    {op} // HERE\n"),
            ),
            Path::Discard => (
                String::new(),
                format!("    if ({source} > 0.5) {{\n        discard;\n    }}\n    {op} // HERE\n"),
            ),
        }
    }
}

fn shader(operation: Operation, path: Path, source: &str) -> String {
    let (helpers, body) = path.shader_parts(source, operation.statement());
    if operation.fragment() {
        format!(
            "#version 330 core\nin float vValue;\nin vec2 vCoord;\nuniform float uLimit;\nuniform int uCount;\nuniform sampler2D image;\nout vec4 result;\n{helpers}void main() {{\n    result = vec4(0.0);\n{body}}}\n"
        )
    } else {
        format!(
            "#version 430 core\nlayout(local_size_x = 64) in;\nuniform float uLimit;\nlayout(std430, binding = 0) buffer Data {{ uint counter; float values[]; }};\nlayout(std430, binding = 1) readonly buffer Params {{ float limit; }};\n{helpers}void main() {{\n{body}    values[gl_GlobalInvocationID.x] = 1.0;\n}}\n"
        )
    }
}

/// The uniformity findings of a shader: (line, code).
fn findings(name: &str, text: &str) -> BTreeSet<(u32, &'static str)> {
    let input = Input {
        path: name.into(),
        bytes: text.as_bytes().to_vec(),
        stage: None,
        directory: std::env::temp_dir(),
    };
    check_source(&input, &Settings::default())
        .iter()
        .flat_map(|report| {
            report
                .diagnostics
                .iter()
                .filter(|d| d.rule.code.starts_with("GL060"))
                .map(|d| {
                    let line = report.sources.main().line_col(d.span.start as usize).line;
                    (line, d.rule.code)
                })
        })
        .collect()
}

#[test]
fn sources_by_paths_by_operations() {
    let mut cells = 0;
    for operation in Operation::ALL {
        for path in Path::ALL.into_iter().filter(|p| p.applies_to(operation)) {
            for (source, uniform) in sources(operation) {
                let text = shader(operation, path, source);
                let name = if operation.fragment() {
                    "matrix.frag"
                } else {
                    "matrix.comp"
                };
                let here = text
                    .lines()
                    .position(|line| line.ends_with("// HERE"))
                    .expect("a marked line") as u32
                    + 1;
                // Every path makes the operation's control depend on the source:
                // the finding is expected exactly when the source is non-uniform.
                let mut expected: BTreeSet<(u32, &str)> = if uniform {
                    BTreeSet::new()
                } else {
                    [(here, operation.code())].into_iter().collect()
                };
                // A source that is itself a lookup runs again after a divergent
                // `break`, in the iterations only some invocations run.
                if path.reruns_source() && !uniform && source.starts_with("texture(") {
                    let line = text
                        .lines()
                        .position(|line| line.contains(&format!("if ({source}")))
                        .expect("the branch") as u32
                        + 1;
                    expected.insert((line, Operation::ImplicitLod.code()));
                }
                assert_eq!(
                    findings(name, &text),
                    expected,
                    "{operation:?} × {path:?} × `{source}`:\n{text}"
                );
                cells += 1;
            }
        }
    }
    // 7 fragment sources × 8 paths × 2 operations, 8 compute sources × 7 paths.
    assert_eq!(cells, 7 * 8 * 2 + 8 * 7);
}

/// A condition on a built-in of the given type.
fn condition_on(name: &str, ty: &str) -> String {
    let element = ty.split('[').next().unwrap_or(ty);
    let indexed = if name == "gl_in" {
        "gl_in[0].gl_Position".to_owned()
    } else if ty.contains('[') {
        format!("{name}[0]")
    } else {
        name.to_owned()
    };
    let scalar = if element.starts_with("vec")
        || element.starts_with("ivec")
        || element.starts_with("uvec")
        || name == "gl_in"
    {
        format!("{indexed}.x")
    } else {
        indexed
    };
    if element == "bool" {
        scalar
    } else {
        format!("{scalar} > 0")
    }
}

#[test]
fn builtin_inputs_follow_the_table() {
    let tables = glint::flow::tables::uniformity_tables();
    assert!(tables.inputs.len() >= 30);
    for row in &tables.inputs {
        let variable = glint::sema::builtins::builtins()
            .variable_rows(&row.name)
            .next()
            .unwrap_or_else(|| panic!("{} is not in rules/builtins/variables.toml", row.name));
        let stage = variable.presence.stages[0].as_str();
        let extension = match stage {
            "vertex" => "vert",
            "tess-control" => "tesc",
            "tess-evaluation" => "tese",
            "geometry" => "geom",
            "fragment" => "frag",
            _ => "comp",
        };
        let condition = condition_on(&row.name, &variable.ty);
        let text = format!(
            "#version 460 compatibility\nvoid main() {{\n    int k = 0;\n    if ({condition}) {{\n        k = 1;\n    }}\n}}\n"
        );
        let input = Input {
            path: format!("table.{extension}").into(),
            bytes: text.as_bytes().to_vec(),
            stage: None,
            directory: std::env::temp_dir(),
        };
        let (parsed, resolution) = glint::lint::engine::analysis(&input, &Settings::default())
            .unwrap_or_else(|| panic!("{} does not parse:\n{text}", row.name));
        let unit = parsed.unit.as_ref().unwrap();
        let types = glint::sema::typecheck::expression_types(
            unit,
            &resolution,
            &parsed.renames,
            460,
            false,
        );
        let analysis =
            glint::flow::uniformity::analyse(unit, &resolution, &parsed.renames, true, &types);
        let fact = analysis
            .statements
            .iter()
            .find(|f| f.values.iter().any(|(n, _)| n == "condition"))
            .expect("the `if` has a fact");
        let condition_value = fact.values[0].1;
        assert_eq!(
            condition_value.is_none(),
            row.uniform,
            "{}: the table says uniform = {}, the analysis disagrees:\n{text}",
            row.name,
            row.uniform
        );
        // The assignment under the branch follows the condition.
        let assigned = analysis
            .statements
            .iter()
            .find(|f| f.values.iter().any(|(n, _)| n == "k") && f.control.is_some() != row.uniform);
        assert!(assigned.is_some(), "{}: the branch's control", row.name);
        if let Some(cause) = condition_value {
            let chain = analysis.chain(cause);
            assert!(
                chain
                    .last()
                    .is_some_and(|(_, text)| text.contains(&row.name)),
                "{}: the cause chain ends at the built-in: {chain:?}",
                row.name
            );
        }
    }
}

/// The cause chains the uniformity rules print, as labels, for every fixture of the domain.
#[test]
fn cause_chains() {
    insta::glob!("fixtures/uniformity/*.{frag,comp,geom}", |path| {
        let reports = common::check_file(path, &Settings::default());
        let mut out = String::new();
        for report in &reports {
            let main = report.sources.main();
            for diagnostic in &report.diagnostics {
                let at = main.line_col(diagnostic.span.start as usize);
                out.push_str(&format!(
                    "{}:{} {}: {}\n",
                    at.line, at.column, diagnostic.rule.code, diagnostic.message
                ));
                for label in &diagnostic.labels {
                    let at = main.line_col(label.span.start as usize);
                    out.push_str(&format!("  {}:{} {}\n", at.line, at.column, label.message));
                }
            }
        }
        insta::assert_snapshot!(out);
    });
}
