use super::precision::{float_type, Walker};
use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::{Applicability, Diagnostic, Edit, Fix};
use crate::syntax::{Span, Stage};

declare_rule! {
    /// ## What it does
    /// Reports, in a GLSL ES fragment shader, a floating-point declaration that
    /// has no precision qualifier while no default float precision is in scope.
    ///
    /// ## Why is this bad?
    /// The ES fragment language has no default precision for floating-point
    /// types; a declaration without one is a compile error until a
    /// `precision mediump float;` (or `highp`) statement precedes it. Desktop
    /// drivers accept such shaders, so the error shows up on phones first.
    ///
    /// ## Example
    /// ```glsl
    /// #version 300 es
    /// out vec4 color;
    /// void main() { color = vec4(1.0); }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 300 es
    /// precision mediump float;
    /// out vec4 color;
    /// void main() { color = vec4(1.0); }
    /// ```
    ///
    /// ## References
    /// ESSL 1.00 §4.5.3 "Default Precision Qualifiers"; ESSL 3.00 §4.5.4 ("The fragment language has no
    /// default precision qualifier for floating point types").
    pub static MISSING_DEFAULT_PRECISION = {
        code: "GL0207",
        name: "missing-default-precision",
        category: Semantic,
        stages: Some(&[Stage::Fragment]),
        fix: Sometimes,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    if !context.version.is_es() {
        return;
    }
    let Some(unit) = &context.parse.unit else {
        return;
    };
    let found = Walker::run(unit, &float_type);
    // Insert the default right after `#version` (and its `#extension` lines).
    let insert_at = context
        .scan
        .extensions
        .iter()
        .filter(|e| !e.masked)
        .map(|e| e.span.end)
        .chain(context.scan.version.as_ref().map(|v| v.span.end))
        .max()
        .map(|end| {
            let text = context.text();
            text[end as usize..]
                .find('\n')
                .map_or(text.len(), |i| end as usize + i + 1)
        });
    for (index, (span, type_name)) in found.into_iter().enumerate() {
        let mut diagnostic = Diagnostic::new(
            &MISSING_DEFAULT_PRECISION,
            span,
            format!("`{type_name}` has no precision qualifier and no default float precision is declared"),
        )
        .note("GLSL ES fragment shaders have no default precision for floating-point types")
        .help("add `precision mediump float;` after `#version` (or qualify the declaration: `mediump`)");
        if let (0, Some(at)) = (index, insert_at) {
            diagnostic = diagnostic.fix(Fix {
                applicability: Applicability::Safe,
                message: "declare `precision mediump float;`".into(),
                edits: vec![Edit {
                    span: Span::new(0, at, at),
                    replacement: "precision mediump float;\n".into(),
                }],
            });
        }
        out.push(diagnostic);
    }
}
