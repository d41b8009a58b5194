use crate::declare_rule;
use crate::lint::diagnostic::Diagnostic;
use crate::lint::program::ProgramShader;
use crate::lint::program::{producer_of, ProgramContext};
use crate::syntax::ast;

declare_rule! {
    /// ## What it does
    /// Reports an output of a stage that the next stage of the program does
    /// not declare as an input.
    ///
    /// ## Why is this bad?
    /// The producer computes and the hardware carries a value that nobody
    /// reads: interpolation and varying space spent for nothing. It is often
    /// a renamed or forgotten input on the other side.
    ///
    /// ## Example
    /// ```glsl
    /// // file: example.vert
    /// #version 330 core
    /// out vec3 normal;
    /// out vec2 uv;
    /// void main() { normal = vec3(0.0); uv = vec2(0.0); gl_Position = vec4(0.0); }
    /// // file: example.frag
    /// #version 330 core
    /// in vec3 normal;
    /// out vec4 color;
    /// void main() { color = vec4(normal, 1.0); }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// // file: example.vert
    /// #version 330 core
    /// out vec3 normal;
    /// void main() { normal = vec3(0.0); gl_Position = vec4(0.0); }
    /// // file: example.frag
    /// #version 330 core
    /// in vec3 normal;
    /// out vec4 color;
    /// void main() { color = vec4(normal, 1.0); }
    /// ```
    ///
    /// ## References
    /// OpenGL 4.6 §7.4.1 "Shader Interface Matching" (an output with no
    /// matching input is allowed; its value is discarded).
    pub static UNUSED_OUTPUT = {
        code: "GL0707",
        name: "unused-output",
        category: Perf,
        fix: None,
        program_check: check,
    }
}

fn check(context: &ProgramContext<'_>, out: &mut Vec<Diagnostic>) {
    // Each producer's cost model, computed once, when an output goes unread.
    let mut costs: std::collections::HashMap<u32, Option<crate::flow::cost::ShaderCost>> =
        std::collections::HashMap::new();
    for (producer, consumer) in context.pairs() {
        let outputs = context.interface(producer, true);
        let inputs = context.interface(consumer, false);
        for (index, output) in outputs.iter().enumerate() {
            let consumed = inputs.iter().any(|input| {
                producer_of(&outputs, input).is_some_and(|o| std::ptr::eq(o, &outputs[index]))
            });
            if consumed {
                continue;
            }
            out.push(
                Diagnostic::new(
                    &UNUSED_OUTPUT,
                    output.span,
                    format!(
                        "the {} output `{}` is never read by the {} stage",
                        producer.name(),
                        output.name,
                        consumer.name()
                    ),
                )
                .note(match write_cost(
                    output.shader,
                    &output.shader.resolution.symbols[output.symbol].name,
                    costs.entry(output.shader.file).or_insert_with(|| shader_cost(output.shader)).as_ref(),
                ) {
                    Some(cost) if cost > 0.0 => format!(
                        "it costs interpolation and varying space for nothing, and the statements that write it {cost:.0} slots per invocation (`glint cost`, scalar profile)"
                    ),
                    _ => "it costs interpolation and varying space for nothing".to_owned(),
                })
                .help(format!(
                    "remove it, or declare the matching input in the {} stage",
                    consumer.name()
                )),
            );
        }
    }
}

/// A shader's cost model (scalar profile, branches of unknown uniformity).
fn shader_cost(shader: &ProgramShader) -> Option<crate::flow::cost::ShaderCost> {
    let types = crate::sema::typecheck::expression_types(
        &shader.unit,
        &shader.resolution,
        &shader.renames,
        shader.version.number,
        shader.version.is_es(),
    );
    let profile = crate::flow::cost::profiles().first()?;
    let dead = crate::sema::ids::NodeSet::default();
    let calls = crate::sema::calls::call_graph(&shader.unit, &shader.renames);
    Some(crate::flow::cost::analyse(
        &shader.unit,
        &shader.resolution,
        &shader.renames,
        &types,
        &crate::flow::cost::Options {
            profile,
            uniform: &|_| None,
            loops_once: false,
            dead: &dead,
            calls: &calls,
        },
    ))
}

/// What the statements that assign `name` cost, once per run of their function.
fn write_cost(
    shader: &ProgramShader,
    name: &str,
    cost: Option<&crate::flow::cost::ShaderCost>,
) -> Option<f64> {
    let cost = cost?;
    // The spans of the expression statements that assign it.
    struct Writes<'a> {
        renames: &'a crate::syntax::keywords::Renames,
        name: &'a str,
        spans: Vec<crate::syntax::Span>,
    }
    impl glsl_lang::visitor::Visitor for Writes<'_> {
        fn visit_statement(&mut self, statement: &ast::Statement) -> glsl_lang::visitor::Visit {
            if let ast::StatementData::Expression(e) = &statement.content {
                if let Some(ast::ExprData::Assignment(target, _, _)) =
                    e.0.as_ref().map(|x| &x.content)
                {
                    if crate::sema::resolve::root_variable(target)
                        .is_some_and(|r| self.renames.original(&r.0) == self.name)
                    {
                        self.spans.push(crate::sema::resolve::node_span(statement));
                    }
                }
            }
            glsl_lang::visitor::Visit::Children
        }
    }
    let mut writes = Writes {
        renames: &shader.renames,
        name,
        spans: Vec::new(),
    };
    glsl_lang::visitor::Host::visit(&shader.unit, &mut writes);
    let total = writes
        .spans
        .iter()
        .map(|span| {
            cost.at
                .range(span.start as usize..span.end as usize)
                .map(|(_, c)| c)
                .sum::<f64>()
        })
        .sum();
    Some(total)
}
