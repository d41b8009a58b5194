use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::{Applicability, Diagnostic, Edit, Fix};
use crate::syntax::source::EncodingProblem;
use crate::syntax::Span;

declare_rule! {
    /// ## What it does
    /// Reports a UTF-8 byte-order mark at the start of a shader.
    ///
    /// ## Why is this bad?
    /// The GLSL character set has no byte-order mark. glslang and most drivers skip
    /// it, but some drivers reject the shader, or report the `#version` as not first.
    ///
    /// ## Example
    /// ```glsl
    /// \u{feff}#version 330 core
    /// void main() {}
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 330 core
    /// void main() {}
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §3.1 "Character Set and Phases of Compilation".
    pub static BYTE_ORDER_MARK = {
        code: "GL0003",
        name: "byte-order-mark",
        category: Portability,
        stages: None,
        fix: Always,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let main = context.sources.main();
    if main
        .encoding_problems
        .contains(&EncodingProblem::ByteOrderMark)
    {
        let span = Span::new(0, 0, '\u{feff}'.len_utf8());
        out.push(
            Diagnostic::new(
                &BYTE_ORDER_MARK,
                span,
                "the file starts with a byte-order mark",
            )
            .note("some drivers do not skip it")
            .help("save the file as UTF-8 without a byte-order mark")
            .fix(Fix {
                applicability: Applicability::Safe,
                message: "remove the byte-order mark".into(),
                edits: vec![Edit {
                    span,
                    replacement: String::new(),
                }],
            }),
        );
    }
}
