use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::sema::suggest;

const BEHAVIORS: [&str; 4] = ["require", "enable", "warn", "disable"];

declare_rule! {
    /// ## What it does
    /// Reports a malformed `#extension` directive: a behaviour that is not one of
    /// `require`, `enable`, `warn` and `disable`, a missing `:`, or a missing name.
    ///
    /// ## Why is this bad?
    /// The directive's form is `#extension name : behavior`; the compiler rejects
    /// any other.
    ///
    /// ## Example
    /// ```glsl
    /// #version 330 core
    /// #extension GL_ARB_separate_shader_objects : enabled
    /// void main() {}
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 330 core
    /// #extension GL_ARB_separate_shader_objects : enable
    /// void main() {}
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §3.3; GLSL 1.10 §3.3.
    pub static INVALID_EXTENSION_BEHAVIOR = {
        code: "GL0114",
        name: "invalid-extension-behavior",
        category: Syntax,
        stages: None,
        fix: None,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    for directive in context.scan.extensions.iter().filter(|d| !d.masked) {
        let Some(name) = &directive.name else {
            out.push(
                Diagnostic::new(
                    &INVALID_EXTENSION_BEHAVIOR,
                    directive.span,
                    "`#extension` needs a name",
                )
                .help("write `#extension NAME : enable`"),
            );
            continue;
        };
        if !directive.has_colon {
            out.push(
                Diagnostic::new(
                    &INVALID_EXTENSION_BEHAVIOR,
                    directive.span,
                    format!("expected `:` after `{}`", name.text),
                )
                .note("the form is `#extension name : behavior`")
                .help(format!("write `#extension {} : enable`", name.text)),
            );
            continue;
        }
        match &directive.behavior {
            None => out.push(
                Diagnostic::new(
                    &INVALID_EXTENSION_BEHAVIOR,
                    directive.span,
                    format!("`#extension {}` needs a behaviour", name.text),
                )
                .help("add `require`, `enable`, `warn` or `disable` after the `:`"),
            ),
            Some(behavior) if !BEHAVIORS.contains(&behavior.text.as_str()) => {
                let mut diagnostic = Diagnostic::new(
                    &INVALID_EXTENSION_BEHAVIOR,
                    behavior.span,
                    format!("`{}` is not an extension behaviour", behavior.text),
                )
                .note("the behaviours are `require`, `enable`, `warn` and `disable`");
                if let Some(closest) = suggest::closest(&behavior.text, BEHAVIORS.into_iter()) {
                    diagnostic = diagnostic.help(format!("did you mean `{closest}`?"));
                }
                out.push(diagnostic);
            }
            Some(_) => {}
        }
    }
}
