use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::sema::builtins::builtins;
use crate::sema::resolve::{SymbolKind, UseKind};
use crate::sema::suggest;

declare_rule! {
    /// ## What it does
    /// Reports a name that no declaration covers: a variable used before (or
    /// without) its declaration, a typo, or a builtin variable that does not exist
    /// in this version, profile or stage, with where it does exist. It also
    /// reports a function, structure or block name used as a value
    /// (`vec4 x = f;`): those names declare no variable; and a structure's
    /// name used as a type where a variable of an inner scope hides it.
    ///
    /// ## Why is this bad?
    /// The specification makes the use of an undeclared identifier a compile
    /// error. Builtins are declared by the version, profile and stage: a shader
    /// that writes `gl_FragColor` under `#version 420 core` does not compile
    /// (1.30–4.10 keep it, deprecated; 4.20 moves it to the compatibility profile).
    ///
    /// ## Example
    /// ```glsl
    /// #version 420 core
    /// void main() { gl_FragColor = vec4(1.0); }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 420 core
    /// out vec4 fragColor;
    /// void main() { fragColor = vec4(1.0); }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §4.2.2 "Scoping" (declare before use), §5.9 (an expression's names are variables), §4.3.9
    /// (a block name is used for nothing else), §7 "Built-in Variables"; GLSL 1.10 §4.2.
    pub static UNDECLARED_IDENTIFIER = {
        code: "GL0201",
        name: "undeclared-identifier",
        category: Semantic,
        stages: None,
        fix: None,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let Some(resolution) = context.resolution else {
        return;
    };
    let tables = builtins();
    let judged = super::to_judge(context, UseKind::Variable, |name, target| {
        tables.variable(name, target)
    });
    let target = super::target(context, &context.enabled_extensions);
    let mut suggester = suggest::Suggester::new(|| {
        let user = resolution.names_anywhere.iter().map(String::as_str);
        user.chain(tables.available_variables(&target)).collect()
    });
    // The first variable or parameter of each name, for "declared here".
    let mut declared_anywhere = std::collections::HashMap::new();
    for symbol in &resolution.symbols {
        if matches!(symbol.kind, SymbolKind::Variable | SymbolKind::Parameter) {
            declared_anywhere
                .entry(symbol.name.as_str())
                .or_insert(symbol);
        }
    }
    // Where functions have a name space of their own (GLSL 1.10), a value
    // use may resolve to a function of the same name as a variable.
    let shared = tables.feature("shared-function-namespace", &target);
    for &(span, index) in &resolution.use_sites {
        let symbol = &resolution.symbols[index];
        let what = match symbol.kind {
            // Unless a variable of the name exists for the use to mean.
            SymbolKind::Function
                if !shared && declared_anywhere.contains_key(symbol.name.as_str()) =>
            {
                continue
            }
            SymbolKind::Function => "a function",
            SymbolKind::Struct => "a structure type",
            SymbolKind::Block => "an interface block",
            SymbolKind::Variable | SymbolKind::Parameter => continue,
        };
        out.push(
            Diagnostic::new(
                &UNDECLARED_IDENTIFIER,
                span,
                format!("`{}` names {what}, not a variable", symbol.name),
            )
            .label(symbol.span, "declared here")
            .note("only variables and constants are values; a function is called, a type is constructed")
            .help(match symbol.kind {
                SymbolKind::Function => format!("call it: `{}(...)`", symbol.name),
                SymbolKind::Struct => format!("construct a value: `{}(...)`", symbol.name),
                _ => "name the block's instance, or its members directly".to_string(),
            }),
        );
    }
    for &(span, index) in &resolution.hidden_types {
        let symbol = &resolution.symbols[index];
        let what = if symbol.kind == SymbolKind::Parameter {
            "a parameter"
        } else {
            "a variable"
        };
        out.push(
            Diagnostic::new(
                &UNDECLARED_IDENTIFIER,
                span,
                format!("`{}` names {what} here, not a type", symbol.name),
            )
            .label(symbol.span, "declared here, hiding the structure")
            .note("a declaration hides every earlier declaration of its name, a structure's too, for the rest of its scope")
            .help("rename the variable, or use the structure outside its scope"),
        );
    }
    for (unresolved, reasons) in judged {
        let name = unresolved.name.as_str();
        let diagnostic = match reasons {
            Some(reasons) => {
                let extensions = tables
                    .variable_rows(name)
                    .flat_map(|row| row.presence.extensions.iter().cloned());
                super::not_available(
                    &UNDECLARED_IDENTIFIER,
                    unresolved.span,
                    name,
                    &reasons,
                    context,
                    extensions,
                )
            }
            None => {
                let mut diagnostic = Diagnostic::new(
                    &UNDECLARED_IDENTIFIER,
                    unresolved.span,
                    format!("`{name}` is not declared"),
                );
                let later = declared_anywhere.get(name).copied();
                if let Some(symbol) = later {
                    diagnostic = diagnostic
                        .label(symbol.span, "declared here")
                        .note("a name must be declared before it is used, in a scope that contains the use");
                } else {
                    // `gl.FragColor`: a damaged `gl_` reads as a member access on `gl`.
                    let spelled_with_dot = name == "gl"
                        && context
                            .text()
                            .get(unresolved.span.end as usize..)
                            .is_some_and(|rest| rest.starts_with('.'));
                    let closest = if spelled_with_dot {
                        let member: String = context.text()[unresolved.span.end as usize + 1..]
                            .chars()
                            .take_while(|c| c.is_alphanumeric() || *c == '_')
                            .collect();
                        let fixed = format!("gl_{member}");
                        let known = tables.available_variables(&target).any(|c| c == fixed);
                        known.then_some(fixed)
                    } else {
                        suggester.closest(name).map(str::to_owned)
                    };
                    if let Some(closest) = closest {
                        diagnostic = diagnostic.help(format!("did you mean `{closest}`?"));
                    }
                }
                diagnostic
            }
        };
        out.push(diagnostic);
    }
}
