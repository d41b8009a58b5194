use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::sema::suggest;
use crate::sema::tables::tables;
use crate::sema::version::parse_version_spec;

declare_rule! {
    /// ## What it does
    /// Reports a `#version` whose number is not a GLSL or GLSL ES version
    /// (for example `#version 200` or `#version 3.3`).
    ///
    /// ## Why is this bad?
    /// A compiler rejects a version it does not support; no compiler supports a
    /// version that does not exist. glint checks the rest of the file as the
    /// default version.
    ///
    /// ## Example
    /// ```glsl
    /// #version 340
    /// void main() {}
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 330
    /// void main() {}
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §3.3 (the versions a compiler accepts); ESSL 3.20 §3.3.
    pub static UNKNOWN_VERSION = {
        code: "GL0103",
        name: "unknown-version",
        category: Syntax,
        stages: None,
        fix: None,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let Some(directive) = &context.scan.version else {
        return;
    };
    let Some(number_word) = &directive.number else {
        out.push(
            Diagnostic::new(
                &UNKNOWN_VERSION,
                directive.span,
                "`#version` needs a version number",
            )
            .help("write the version, for example `#version 330 core`"),
        );
        return;
    };
    let number = parse_version_spec(&number_word.text).map(|(n, _)| n);
    if number.is_some_and(|n| tables().version_by_number(n).is_some()) {
        return;
    }
    let known: Vec<String> = tables()
        .versions
        .iter()
        .map(|v| v.number.to_string())
        .collect();
    let mut diagnostic = Diagnostic::new(
        &UNKNOWN_VERSION,
        number_word.span,
        format!("`{}` is not a GLSL version", number_word.text),
    )
    .note(format!("GLSL versions are {}", known.join(", ")));
    let digits: String = number_word
        .text
        .chars()
        .filter(char::is_ascii_digit)
        .collect();
    let closest = suggest::closest(&digits, known.iter().map(String::as_str)).map(str::to_owned);
    if let Some(closest) = closest {
        diagnostic = diagnostic.help(format!("did you mean `#version {closest}`?"));
    }
    out.push(diagnostic.note(format!(
        "the rest of the file is checked as GLSL {}",
        context.version.number
    )));
}
