use glsl_lang::visitor::{Host, Visit, Visitor};

use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::sema::qualifiers::Storage;
use crate::sema::resolve::{node_span, root_variable, Resolution};
use crate::syntax::keywords::Renames;
use crate::syntax::{ast, Span, Stage};

declare_rule! {
    /// ## What it does
    /// Reports a fragment shader that statically writes both `gl_FragColor`
    /// and `gl_FragData`, or that writes one of them and also a fragment output
    /// it declares (`out vec4 color;`).
    ///
    /// ## Why is this bad?
    /// A fragment shader writes its colours through exactly one of these
    /// interfaces; the specification makes mixing them a compile error.
    /// glslang does not report it.
    ///
    /// ## Example
    /// ```glsl
    /// // file: example.frag
    /// #version 130
    /// out vec4 glow;
    /// void main() {
    ///     glow = vec4(1.0);
    ///     gl_FragColor = vec4(0.5);
    /// }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// // file: example.frag
    /// #version 130
    /// out vec4 color;
    /// out vec4 glow;
    /// void main() {
    ///     glow = vec4(1.0);
    ///     color = vec4(0.5);
    /// }
    /// ```
    ///
    /// ## References
    /// GLSL 1.30 §7.2 ("if user declared output variables are in use (statically assigned
    /// to), then the built-in variables gl_FragColor and gl_FragData may not be assigned to.
    /// These incorrect usages all generate compile time errors"); GLSL 1.10 §7.2 (either
    /// gl_FragColor or gl_FragData, "but not both").
    pub static FRAGMENT_OUTPUT_MIX = {
        code: "GL0403",
        name: "fragment-output-mix",
        category: Semantic,
        stages: Some(&[Stage::Fragment]),
        fix: None,
        check: check,
    }
}

/// The first static write of each kind of fragment output.
#[derive(Default)]
struct Writes {
    frag_color: Option<Span>,
    frag_data: Option<Span>,
    user: Option<(Span, String)>,
}

struct Finder<'a> {
    renames: &'a Renames,
    resolution: &'a Resolution,
    writes: Writes,
}

impl Finder<'_> {
    fn write(&mut self, target: &ast::Expr) {
        let Some(name) = root_variable(target) else {
            return;
        };
        let span = node_span(name);
        if let Some(index) = self.resolution.symbol_used(name) {
            let symbol = &self.resolution.symbols[index];
            if symbol.depth == 0 && self.resolution.storage.get(&index) == Some(&Storage::Out) {
                self.writes.user.get_or_insert((span, symbol.name.clone()));
            }
            return;
        }
        match self.renames.original(&name.0) {
            "gl_FragColor" => {
                self.writes.frag_color.get_or_insert(span);
            }
            "gl_FragData" => {
                self.writes.frag_data.get_or_insert(span);
            }
            _ => {}
        }
    }
}

impl Visitor for Finder<'_> {
    fn visit_expr(&mut self, expr: &ast::Expr) -> Visit {
        match &expr.content {
            ast::ExprData::Assignment(target, _, _) => self.write(target),
            ast::ExprData::Unary(op, operand)
                if matches!(op.content, ast::UnaryOpData::Inc | ast::UnaryOpData::Dec) =>
            {
                self.write(operand)
            }
            ast::ExprData::PostInc(operand) | ast::ExprData::PostDec(operand) => {
                self.write(operand)
            }
            _ => {}
        }
        Visit::Children
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let (Some(unit), Some(resolution)) = (&context.parse.unit, context.resolution) else {
        return;
    };
    let mut finder = Finder {
        renames: &context.parse.renames,
        resolution,
        writes: Writes::default(),
    };
    unit.visit(&mut finder);
    let writes = finder.writes;
    if let (Some(color), Some(data)) = (writes.frag_color, writes.frag_data) {
        let (first, second, a, b) = if color.start < data.start {
            (color, data, "gl_FragColor", "gl_FragData")
        } else {
            (data, color, "gl_FragData", "gl_FragColor")
        };
        out.push(
            Diagnostic::new(&FRAGMENT_OUTPUT_MIX, second, format!("`{b}` is written in a shader that also writes `{a}`"))
                .label(first, format!("`{a}` is written here"))
                .note("a fragment shader writes either `gl_FragColor` or `gl_FragData`, not both")
                .help("write every colour through `gl_FragData[n]` (or, from GLSL 1.30, through declared outputs)"),
        );
    }
    if let Some((user, name)) = writes.user {
        for (builtin, span) in [
            ("gl_FragColor", writes.frag_color),
            ("gl_FragData", writes.frag_data),
        ] {
            let Some(span) = span else { continue };
            out.push(
                Diagnostic::new(&FRAGMENT_OUTPUT_MIX, span, format!("`{builtin}` is written in a shader that writes the declared output `{name}`"))
                    .label(user, format!("`{name}` is written here"))
                    .note("once a declared fragment output is written, `gl_FragColor` and `gl_FragData` may not be")
                    .help("declare an output for this colour too (`out vec4 color;`) and write it instead"),
            );
        }
    }
}
