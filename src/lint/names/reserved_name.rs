use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::sema::builtins::builtins;
use crate::sema::resolve::SymbolKind;
use crate::syntax::Stage;

declare_rule! {
    /// ## What it does
    /// Reports a declaration that uses the reserved `gl_` prefix: a function,
    /// a structure, a variable that is no builtin, or a redeclaration of a builtin variable
    /// with another storage or base type (`vec4 gl_TexCoord[2];` without
    /// `varying`, `uniform float gl_ClipDistance[2];`). Redeclaring a builtin
    /// with its own storage and type (to size it, to qualify it) is allowed.
    /// Also reports a declaration named by a word that an enabled extension
    /// makes a keyword (`demote` under GL_EXT_demote_to_helper_invocation;
    /// the `keywords` of `rules/extensions.toml`).
    ///
    /// ## Why is this bad?
    /// Names that begin with `gl_` belong to the implementation. The
    /// specification forbids declaring them, except the builtin redeclarations
    /// it lists, which keep the builtin's storage and type; a compiler rejects
    /// anything else.
    ///
    /// ## Example
    /// ```glsl
    /// #version 110
    /// uniform vec4 gl_TexCoord[2];
    /// void main() { gl_Position = gl_Vertex; }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 110
    /// varying vec4 gl_TexCoord[2];
    /// void main() { gl_Position = gl_Vertex; gl_TexCoord[0] = gl_MultiTexCoord0; }
    /// ```
    ///
    /// ## References
    /// GLSL 1.10 §3.7 "Identifiers" ("Identifiers starting with gl_ are reserved ... and
    /// may not be declared in a shader as either a variable or a function"); GLSL 4.60
    /// §3.7 and §7.1 (the redeclarations allowed); ESSL 1.00 §3.7; ESSL 3.00 §3.8;
    /// GLSL 4.60 §3.6 (keywords "cannot be used as identifiers") with each
    /// extension's "Add to section 3.6 Keywords".
    pub static RESERVED_NAME = {
        code: "GL0240",
        name: "reserved-name",
        category: Semantic,
        stages: None,
        fix: None,
        check: check,
    }
}

/// The builtin storage a declaration's storage keyword means in `stage`.
fn normalised(storage: &str, stage: Option<Stage>) -> &str {
    match storage {
        "varying" if stage == Some(Stage::Fragment) => "in",
        "varying" => "out",
        "attribute" => "in",
        other => other,
    }
}

fn element(ty: &str) -> &str {
    ty.split('[').next().unwrap_or(ty).trim()
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let Some(resolution) = context.resolution else {
        return;
    };
    let renames = &context.parse.renames;
    for symbol in &resolution.symbols {
        let name = renames.original(&symbol.name);
        if let Some(extension) =
            crate::lint::names::extension_keyword(name, &context.enabled_extensions)
        {
            out.push(
                Diagnostic::new(
                    &RESERVED_NAME,
                    symbol.span,
                    format!("`{name}` is a keyword under `{extension}`"),
                )
                .note(format!(
                    "`{extension}` makes `{name}` a keyword, and keywords cannot be used as names"
                ))
                .help("rename it"),
            );
        }
    }
    for (index, symbol) in resolution.symbols.iter().enumerate() {
        if !symbol.name.starts_with("gl_") {
            continue;
        }
        let name = &symbol.name;
        match symbol.kind {
            SymbolKind::Struct => out.push(
                Diagnostic::new(
                    &RESERVED_NAME,
                    symbol.span,
                    format!("the structure name `{name}` uses the reserved prefix `gl_`"),
                )
                .note("names that begin with `gl_` are reserved for the implementation")
                .help("rename the structure"),
            ),
            SymbolKind::Function => out.push(
                Diagnostic::new(
                    &RESERVED_NAME,
                    symbol.span,
                    format!("the function name `{name}` uses the reserved prefix `gl_`"),
                )
                .note("names that begin with `gl_` are reserved for the implementation")
                .help("rename the function"),
            ),
            SymbolKind::Variable if symbol.depth == 0 => {
                let rows: Vec<_> = builtins().variable_rows(name).collect();
                // An enabled extension whose builtins glint does not catalogue
                // may declare the name (`gl_FragStencilRefARB`).
                let catalogued =
                    crate::lint::names::uncatalogued_extension(&context.enabled_extensions)
                        .is_none();
                if rows.is_empty() && catalogued {
                    out.push(
                        Diagnostic::new(
                            &RESERVED_NAME,
                            symbol.span,
                            format!("`{name}` uses the reserved prefix `gl_` and is no builtin"),
                        )
                        .note("names that begin with `gl_` are reserved for the implementation")
                        .help("rename the variable"),
                    );
                    continue;
                }
                if rows.is_empty() {
                    continue;
                }
                // A builtin this version, profile or stage does not have: a
                // declaration of it declares a reserved name.
                let target = crate::lint::names::target(context, &context.enabled_extensions);
                if let (crate::sema::builtins::Lookup::Unavailable(reasons), true) =
                    (builtins().variable(name, &target), catalogued)
                {
                    let diagnostic = Diagnostic::new(
                        &RESERVED_NAME,
                        symbol.span,
                        format!(
                            "`{name}` is redeclared, but {} has no such builtin",
                            crate::lint::names::spelled(context)
                        ),
                    );
                    let extensions: Vec<String> = rows
                        .iter()
                        .flat_map(|row| row.presence.extensions.iter().cloned())
                        .collect::<std::collections::BTreeSet<_>>()
                        .into_iter()
                        .collect();
                    out.push(crate::lint::names::explain_missing(
                        diagnostic,
                        name,
                        &reasons,
                        context,
                        &extensions,
                    ));
                    continue;
                }
                // The rows of this stage: a builtin redeclared where it does not
                // exist is the availability rules' business.
                let here: Vec<_> = rows
                    .iter()
                    .filter(|row| {
                        row.presence.stages.is_empty()
                            || context.stage.is_none_or(|stage| {
                                row.presence.stages.iter().any(|s| s == stage.name())
                            })
                    })
                    .collect();
                // Members of a redeclared builtin block (`out gl_PerVertex { … }`)
                // are judged with the block.
                let in_builtin_block = resolution.members.iter().any(|(block, members)| {
                    block.starts_with("gl_") && members.iter().any(|(member, _)| member == name)
                });
                if here.is_empty() || !symbol.ty.is_known() || in_builtin_block {
                    continue;
                }
                let storage = resolution.storage.get(&index).map_or("", |s| s.keyword());
                let storage = normalised(storage, context.stage);
                let declared = symbol.ty.to_string();
                let matches = here
                    .iter()
                    .any(|row| row.storage == storage && element(&row.ty) == element(&declared));
                if matches {
                    continue;
                }
                let row = here[0];
                let written = if storage.is_empty() {
                    "no storage qualifier".to_owned()
                } else {
                    format!("`{storage}`")
                };
                out.push(
                    Diagnostic::new(
                        &RESERVED_NAME,
                        symbol.span,
                        format!("`{name}` is redeclared with another storage or type"),
                    )
                    .note(format!(
                        "the builtin is `{} {}`; this declaration has {written} and type `{declared}`",
                        row.storage, row.ty
                    ))
                    .help(format!(
                        "a redeclaration keeps the builtin's storage and type: `{} {} {name}…`",
                        row.storage,
                        element(&row.ty)
                    )),
                );
            }
            _ => {}
        }
    }
}
