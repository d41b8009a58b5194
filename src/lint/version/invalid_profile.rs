use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;

declare_rule! {
    /// ## What it does
    /// Reports a profile word that the version does not allow: `core` and
    /// `compatibility` exist only from GLSL 1.50, `es` is required with 300, 310
    /// and 320, and `#version 100` takes no profile word. Also reports extra words
    /// after the profile.
    ///
    /// ## Why is this bad?
    /// The specification makes a malformed `#version` directive a compile error.
    ///
    /// ## Example
    /// ```glsl
    /// #version 130 core
    /// void main() {}
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 130
    /// void main() {}
    /// ```
    ///
    /// ## References
    /// GLSL 1.50 §3.3 (profiles); ESSL 3.00 §3.4 (`es` required); ESSL 1.00 §3.4.
    pub static INVALID_PROFILE = {
        code: "GL0104",
        name: "invalid-profile",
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
    let Some(row) = super::row_of(directive) else {
        return;
    };
    let number = row.number;
    match &directive.profile {
        Some(profile) if !row.allows_profile(&profile.text) => {
            let allowed = if row.profiles.is_empty() {
                format!("`#version {number}` takes no profile word")
            } else {
                let words: Vec<String> = row.profiles.iter().map(|p| format!("`{p}`")).collect();
                format!("`#version {number}` allows {}", words.join(" or "))
            };
            let mut diagnostic = Diagnostic::new(
                &INVALID_PROFILE,
                profile.span,
                format!("`{}` is not a profile of GLSL {number}", profile.text),
            )
            .note(format!("{allowed} ({})", row.spec));
            diagnostic = if row.profiles.is_empty() {
                diagnostic.help(format!("write `#version {number}`"))
            } else {
                diagnostic.help(format!("write `#version {number} {}`", row.profiles[0]))
            };
            out.push(diagnostic);
        }
        None if row.profile_required => {
            let word = row.profiles.first().map(String::as_str).unwrap_or("es");
            out.push(
                Diagnostic::new(
                    &INVALID_PROFILE,
                    directive.span,
                    format!("`#version {number}` needs the `{word}` profile"),
                )
                .note(format!(
                    "GLSL ES {number} must be declared as `#version {number} {word}` ({})",
                    row.spec
                ))
                .help(format!("write `#version {number} {word}`")),
            );
        }
        _ => {}
    }
    if let Some(extra) = directive.extra.first() {
        out.push(
            Diagnostic::new(
                &INVALID_PROFILE,
                extra.span,
                format!("unexpected `{}` after the profile", extra.text),
            )
            .note(format!(
                "the directive is `#version number [profile]` ({})",
                row.spec
            )),
        );
    }
}
