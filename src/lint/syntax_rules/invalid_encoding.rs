use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::syntax::source::EncodingProblem;
use crate::syntax::Span;

declare_rule! {
    /// ## What it does
    /// Reports bytes that are not UTF-8, and NUL bytes, in a shader's source.
    ///
    /// ## Why is this bad?
    /// The GLSL character set is a subset of ASCII (UTF-8 from 4.20, in comments);
    /// other bytes are a compile error, and usually mean a binary or mis-encoded file.
    ///
    /// ## Example
    /// ```glsl
    /// #version 330 core
    /// void main() { float a = 1.0; \u{0}}
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 330 core
    /// void main() { float a = 1.0; }
    /// ```
    ///
    /// ## References
    /// GLSL 1.10 §3.1 "Character Set"; GLSL 4.60 §3.1 "Character Set and Phases of Compilation".
    pub static INVALID_ENCODING = {
        code: "GL0002",
        name: "invalid-encoding",
        category: Syntax,
        stages: None,
        fix: None,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    for (file_id, file) in context.sources.files().iter().enumerate() {
        for problem in &file.encoding_problems {
            let (span, message) = match problem {
                EncodingProblem::InvalidUtf8 { start, end } => (
                    Span::new(file_id as u32, *start, *end),
                    "the file is not valid UTF-8 here",
                ),
                EncodingProblem::Nul { offset } => (
                    Span::new(file_id as u32, *offset, offset + 1),
                    "a NUL byte in the source",
                ),
                EncodingProblem::ByteOrderMark => continue,
            };
            out.push(
                Diagnostic::new(&INVALID_ENCODING, span, message)
                    .help("save the file as UTF-8 (ASCII outside comments)"),
            );
        }
    }
}
