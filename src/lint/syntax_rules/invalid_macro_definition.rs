use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::syntax::parse::MacroDirectiveKind;
use crate::syntax::Span;

declare_rule! {
    /// ## What it does
    /// Reports `#define` lines the preprocessor must reject:
    /// - a macro defined again, while still defined, with other parameters or
    ///   another replacement list (white space apart);
    /// - the `#` (stringizing) operator in a replacement list, which GLSL does
    ///   not have;
    /// - the `##` (token pasting) operator where the version lacks it (GLSL
    ///   1.10 and 1.20, and every GLSL ES version; the `token-pasting` row of
    ///   `rules/language.toml`).
    ///
    /// Only the lines the preprocessor acts on count: a `#define` in an
    /// inactive `#if` region is not looked at.
    ///
    /// ## Why is this bad?
    /// GLSL's `#define` is "as is standard for C++ preprocessors", where a
    /// redefinition must repeat the first definition exactly, and the
    /// specification lists no number-sign operators besides `##`. Compilers
    /// reject these lines; some only warn about a redefinition, so a shader that
    /// relies on it is not portable.
    ///
    /// ## Example
    /// ```glsl
    /// #version 330
    /// #define SAMPLES 4
    /// #define SAMPLES 8
    /// out vec4 color;
    /// void main() { color = vec4(float(SAMPLES)); }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 330
    /// #define SAMPLES 4
    /// #undef SAMPLES
    /// #define SAMPLES 8
    /// out vec4 color;
    /// void main() { color = vec4(float(SAMPLES)); }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §3.4 "Preprocessor" ("#define and #undef functionality are
    /// defined as is standard for C++ preprocessors"; "There are no other
    /// number sign based operators (e.g. no # or #@)"; token pasting from GLSL
    /// 1.30); GLSL 1.10 §3.3 ("no #, #@, ##"); ESSL 3.00 §3.4 ("no ## operator");
    /// C++ [cpp.replace] (a redefinition must be identical).
    pub static INVALID_MACRO_DEFINITION = {
        code: "GL0010",
        name: "invalid-macro-definition",
        category: Syntax,
        stages: None,
        fix: None,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let target = crate::lint::names::target(context, &context.enabled_extensions);
    let pasting = crate::sema::builtins::builtins().feature("token-pasting", &target);
    // The definitions in force: parameters, replacement list and line.
    let mut defined: std::collections::HashMap<&str, (&Option<Vec<String>>, &str, Span)> =
        std::collections::HashMap::new();
    for directive in &context.parse.macros {
        let name = directive.name.as_str();
        let span = line_only(context, directive.span);
        let (parameters, body) = match &directive.kind {
            MacroDirectiveKind::Undef => {
                defined.remove(name);
                continue;
            }
            MacroDirectiveKind::Define { parameters, body } => (parameters, body.as_str()),
        };
        if let Some(&(first_parameters, first_body, first_span)) = defined.get(name) {
            if first_parameters != parameters || first_body != body {
                out.push(
                    Diagnostic::new(
                        &INVALID_MACRO_DEFINITION,
                        span,
                        format!("`{name}` is defined again differently"),
                    )
                    .label(first_span, "first defined here")
                    .note("a macro may be defined again only with the same parameters and replacement list, as in C++")
                    .help(format!("`#undef {name}` before defining it again, or give it another name")),
                );
            }
        }
        defined.insert(name, (parameters, body, span));
        let (single, double) = number_signs(body);
        if single {
            out.push(
                Diagnostic::new(
                    &INVALID_MACRO_DEFINITION,
                    span,
                    format!("the replacement list of `{name}` uses the `#` operator"),
                )
                .note("GLSL has no stringizing `#` operator: it has no strings")
                .help("remove the `#`"),
            );
        }
        if double && !pasting {
            out.push(
                Diagnostic::new(
                    &INVALID_MACRO_DEFINITION,
                    span,
                    format!("the replacement list of `{name}` uses the `##` operator"),
                )
                .note(format!(
                    "token pasting is not available in {}",
                    crate::lint::names::spelled(context)
                ))
                .help("write the pasted name out, or use GLSL 1.30 or later"),
            );
        }
    }
}

/// The directive's span without the line break that ends it.
fn line_only(context: &LintContext<'_>, span: Span) -> Span {
    let Some(text) = context.parse.parsed_texts.get(span.file as usize) else {
        return span;
    };
    let mut end = span.end as usize;
    while end > span.start as usize
        && text
            .as_bytes()
            .get(end - 1)
            .is_some_and(|b| b.is_ascii_whitespace())
    {
        end -= 1;
    }
    Span::new(span.file, span.start as usize, end)
}

/// Whether a replacement list holds a lone `#` and a `##`.
fn number_signs(body: &str) -> (bool, bool) {
    let bytes = body.as_bytes();
    let (mut single, mut double) = (false, false);
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'#' {
            let mut run = 1;
            while i + run < bytes.len() && bytes[i + run] == b'#' {
                run += 1;
            }
            if run == 2 {
                double = true;
            } else {
                single = true;
            }
            i += run;
        } else {
            i += 1;
        }
    }
    (single, double)
}
